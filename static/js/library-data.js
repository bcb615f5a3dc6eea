// The Library panel's pure pieces (no DOM, no fetch), tested under node: names and
// tags as the server accepts them, a version's address, the list's query, the rows
// of a diff in the form's words, the library's errors in words, and whether a set-up
// is still the version it was loaded from (then computed by its address, and the
// answer's provenance named).

import { WORDS } from './field-words.js';
import { compact } from './units.js';

/** The characters a name may have (issue 13: 1–100 of `A-Za-z0-9-_. `, not `diff`). */
export const NAME_RULE = 'letters A–Z a–z, digits 0–9, space, “-”, “_” and “.”, 1–100 characters';
const NAME = /^[A-Za-z0-9._ -]{1,100}$/;
const TAG = /^[A-Za-z0-9._:-]{1,50}$/;

/** Why `name` cannot be saved, in words; null when it can. */
export function nameProblem(name) {
  if (!name) return 'Give the set-up a name';
  if (!NAME.test(name)) return `A name may have ${NAME_RULE} (got “${name}”)`;
  if (name.toLowerCase() === 'diff') return '“diff” is kept for the diff endpoint: choose another name';
  return null;
}

/** Tags from a comma- or space-separated text; throws naming a tag the server would refuse. */
export function parseTags(text) {
  const tags = String(text || '').split(/[\s,]+/).filter(Boolean);
  for (const t of tags) if (!TAG.test(t)) throw new Error(`A tag may have letters, digits, “.”, “_”, “:” and “-”, 1–50 characters (got “${t}”)`);
  return [...new Set(tags)];
}

/** `name@3`. */
export const address = (name, version) => `${name}@${version}`;

/** Longest label of a compare entry (the server's, and the label input's maxlength). */
export const MAX_LABEL = 60;

/** An entry's label for a version: its address, the name cut short (`…`) to keep `@3` within MAX_LABEL. */
export function entryLabel(addr) {
  if (addr.length <= MAX_LABEL) return addr;
  const at = addr.lastIndexOf('@');
  const suffix = at > 0 ? addr.slice(at) : '';
  return `${addr.slice(0, MAX_LABEL - suffix.length - 1)}…${suffix}`;
}

/** JSON with every object's keys sorted: two equal set-ups give one text whatever their keys' order. */
export function canonicalJSON(value) {
  return JSON.stringify(value, (key, v) => (v && typeof v === 'object' && !Array.isArray(v) ? Object.fromEntries(Object.keys(v).sort().map((k) => [k, v[k]])) : v));
}

/** What an entry loaded from the library keeps: the version's address and its set-up as canonical JSON. */
export const loadedFrom = (addr, setup) => ({ address: addr, canon: canonicalJSON(setup) });

/**
 * The address `name@3` of the version `setup` still is (`loaded`: what `loadedFrom`
 * kept when it was loaded), or null once any field differs from it: the set-up is
 * then posted as it is.
 */
export function unmodifiedAddress(loaded, setup) {
  return loaded && setup && canonicalJSON(setup) === loaded.canon ? loaded.address : null;
}

/** `name@3` of a compute answer's `provenance.saved` (`{name, version, etag}`), or null. */
export function provenanceAddress(provenance) {
  const s = provenance && provenance.saved;
  return s && s.name && Number.isInteger(s.version) ? address(s.name, s.version) : null;
}

/**
 * The line under the page's status that says which saved versions the figures come
 * from: `list` holds [label, address or null] per entry; '' when none does.
 */
export function provenanceWords(list) {
  const from = list.filter(([, a]) => a);
  if (!from.length) return '';
  // An entry labelled by its address (as the panel labels it) is named once.
  const one = ([label, a]) => (list.length === 1 || sameAddress(label, a) ? a : `${label} = ${a}`);
  return `Figures from the library: ${from.map(one).join(', ')}`;
}

/** Whether two addresses name the same version (names regardless of case, as the server). */
export function sameAddress(a, b) {
  return Boolean(a && b) && a.toLowerCase() === b.toLowerCase();
}

/** The path of a set-up, a version, or its list (`/v1/setups/a%20b/versions/3`). */
export function setupPath(name, ...rest) {
  return ['/v1/setups', encodeURIComponent(name), ...rest.map((r) => encodeURIComponent(String(r)))].join('/');
}

/** `GET /v1/setups` with the filters given (empty ones left out). */
export function listPath({ prefix = '', tag = '', cursor = '', limit = 20 } = {}) {
  const q = new URLSearchParams();
  if (prefix) q.set('prefix', prefix);
  if (tag) q.set('tag', tag);
  if (cursor) q.set('cursor', cursor);
  q.set('limit', String(limit));
  return `/v1/setups?${q}`;
}

/** The version an ETag names (`"4-…"` → 4), or null. */
export function etagVersion(etag) {
  const m = /^(?:W\/)?"?(\d+)-/.exec(String(etag || ''));
  return m ? Number(m[1]) : null;
}

/** An RFC 3339 time as `2026-12-17 06:40` (UTC, said so: a team spans time zones). */
export function when(rfc3339) {
  const m = /^(\d{4}-\d\d-\d\d)T(\d\d:\d\d)/.exec(String(rfc3339 || ''));
  return m ? `${m[1]} ${m[2]} UTC` : String(rfc3339 || '');
}

/** A JSON path of a set-up (`rear.tire.friction`, `speeds[2]`) in the form's words: [label, unit, scale]. */
export function pathWords(path, unit) {
  const known = WORDS[String(path).replace(/\[\d+\]/g, '')];
  if (known) return known;
  return [path, unit || '', 1];
}

/** A diff value in the form's unit: numbers scaled and compact, texts cut short, null as “—”. */
export function diffValue(v, scale = 1) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return compact(v * scale);
  if (typeof v === 'string') return v.length > 60 ? `${v.slice(0, 57)}… (${v.length} characters)` : v;
  const text = JSON.stringify(v);
  return text.length > 60 ? `${text.slice(0, 57)}…` : text;
}

/** The rows of a `POST /v1/setups/diff` answer: {path, label, a, b, unit} in the form's words and units. */
export function diffRows(changes) {
  return (changes || []).map((c) => {
    const [label, unit, scale] = pathWords(c.path, c.unit);
    return { path: c.path, label, a: diffValue(c.a, scale), b: diffValue(c.b, scale), unit: unit || '' };
  });
}

/** “monza-fp2 was saved meanwhile”: what a 412 says, from the latest version read after it. */
export function conflictMessage(latest) {
  const who = latest.author ? `${latest.author} saved` : 'Someone saved';
  const note = latest.note ? ` (“${latest.note}”)` : '';
  return `${who} version ${latest.version} of ${latest.name} meanwhile${note} — load it, or save yours on top of it as version ${latest.version + 1}`;
}

/**
 * A library ApiError in words. `what` is what was asked for: `{name, version?}`.
 * Field errors of a 422 (the set-up fails validation) are left to the caller.
 */
export function libraryMessage(err, what = {}) {
  const ref = what.name ? (what.version ? address(what.name, what.version) : what.name) : 'the set-up';
  switch (err.code) {
    case 'unauthorized':
      // `withToken`: the request carried the tab's token (api.js has forgotten it).
      return err.withToken
        ? 'The library refused that token (mistyped, or revoked): paste a valid one in the token box'
        : 'The library needs a token: paste yours in the token box (it is kept for this tab only)';
    case 'insufficient_role': {
      // The server's message names the token and both roles: `token "ro" has role read; this needs write`.
      const m = /token "([^"]*)" has role (\w+); this needs (\w+)/.exec(err.message || '');
      const doing = what.action === 'save' ? 'saving' : what.action === 'admin' ? 'this' : 'reading';
      const need = m ? m[3] : what.action === 'save' ? 'write' : what.action === 'admin' ? 'admin' : 'read';
      return `Your token’s role is too low for this${m ? ` (“${m[1]}” is a ${m[2]} token)` : ''}: ${doing} needs a ${need} token — paste one in the token box`;
    }
    case 'library_locked':
      return `The library is locked: ${err.message}`;
    case 'setup_not_found':
      return `No saved set-up is called “${what.name || ''}”`;
    case 'version_not_found': {
      // The server's message gives the latest version: "… (its latest is 3)".
      const latest = /its latest is (\d+)/.exec(err.message || '');
      return `${ref} does not exist${latest ? `: the latest is ${address(what.name, latest[1])}` : ''}`;
    }
    case 'setup_gone':
      return `${what.name || 'The set-up'} was deleted (an admin can restore it)`;
    case 'setup_deleted':
      return `${what.name || 'The set-up'} was deleted: an admin must restore it before a new version is saved`;
    case 'invalid_path':
      return `A name may have ${NAME_RULE}`;
    case 'precondition_required':
      return `“${what.name}” already exists: save yours as its next version`;
    case 'too_many_failed_authentications':
      return 'Too many wrong tokens from this address: wait a minute, then try again';
    case 'library_unavailable':
      return 'The library’s database is not available on this server';
    default:
      return err.message || `request failed (${err.status})`;
  }
}
