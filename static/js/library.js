// The Library panel (issue 13): save the selected set-up as a named, versioned set-up
// of the team's library, find and load set-ups, a set-up's history, the diff of two
// versions, and a version into compare. Every request goes through api.js's
// `library` (which adds the tab's token); each kind aborts the one it supersedes.
// Saving over a name uses the ETag this page last read for it (If-Match), so a
// version somebody saved meanwhile is never overwritten: the 412 says who and offers
// to load theirs or to save on top of it. A 401 (no token, or one refused, which
// api.js then forgets) or a 403 of a role too low opens the token box, which says
// why; the request runs again once a token is given (the page's Compute too).

import { ApiError, Latest, isAbort, library, setLibraryToken } from './api.js';
import { esc } from './html.js';
import { fieldMessage } from './field-words.js';
import * as L from './library-data.js';

const $ = (id) => document.getElementById(id);

export class Library {
  /**
   * `selected()`: the selected entry's {setup, label}; `compare(address, setup)`: adds
   * an entry `name@3` beside it (false when there is no room); `load(address, setup)`:
   * puts a version into the selected entry. Both keep the address, so the page
   * computes the version by it while the set-up is unmodified.
   */
  constructor({ selected, compare, load }) {
    this.selected = selected;
    this.compare = compare;
    this.load = load;
    /** Lower-case name → the latest version this page read of it: {name, version, etag, author, note}. */
    this.read = new Map();
    this.listing = new Latest();
    this.history = new Latest();
    this.diffing = new Latest();
    this.fetching = new Latest();
    this.filters = { prefix: '', tag: '' };
    this.cursor = null;
    this.shownName = null; // whose history is shown
    this.versions = [];
    this.pending = null; // the latest version of a name a save collided with
    this.retry = null; // what to do again once a token is given
    this.bind();
    this.saveHint();
  }

  bind() {
    $('lib-name').addEventListener('input', () => this.saveHint());
    $('lib-save').addEventListener('click', () => this.save());
    $('lib-conflict-load').addEventListener('click', () => this.loadPending());
    $('lib-conflict-save').addEventListener('click', () => this.save({ onTop: true }));
    $('lib-search').addEventListener('click', () => this.search());
    $('lib-more').addEventListener('click', () => this.search({ more: true }));
    for (const id of ['lib-prefix', 'lib-tag', 'lib-address', 'lib-name', 'lib-tags', 'lib-note', 'lib-token-input']) {
      $(id).addEventListener('keydown', (ev) => {
        if (ev.key !== 'Enter') return;
        ev.preventDefault();
        ({ 'lib-address': () => this.byAddress(), 'lib-token-input': () => this.useToken(), 'lib-prefix': () => this.search(), 'lib-tag': () => this.search() }[id] || (() => this.save()))();
      });
    }
    $('lib-address-compare').addEventListener('click', () => this.byAddress());
    $('lib-token-use').addEventListener('click', () => this.useToken());
    $('lib-list').addEventListener('click', (ev) => {
      const b = ev.target.closest('button[data-act]');
      if (b) this.listAction(b.dataset.act, b.dataset.name);
    });
    $('lib-versions').addEventListener('click', (ev) => {
      const b = ev.target.closest('button[data-act]');
      if (b) this.versionAction(b.dataset.act, Number(b.dataset.version));
    });
    $('lib-diff').addEventListener('click', () => this.diff());
  }

  // ---------- status lines ----------

  say(id, text, kind = '') {
    const el = $(id);
    el.textContent = text;
    el.dataset.kind = kind;
  }

  /**
   * Shows an error of a library request in words. A 401 (no token, or one refused) or
   * a 403 of a role too low asks for a token, and `retry` runs once it is given.
   */
  fail(id, err, what, retry) {
    if (isAbort(err)) return;
    if (!(err instanceof ApiError)) {
      this.say(id, `The library did not answer: ${err.message}`, 'error');
      return;
    }
    if (err.code === 'unauthorized' || err.code === 'insufficient_role') {
      const text = L.libraryMessage(err, what);
      this.say(id, text, 'error');
      this.askToken(text, retry);
      return;
    }
    const fields = err.code === 'invalid_input' ? err.fields.map((f) => fieldMessage(f)) : [];
    this.say(id, fields.length ? `Not saved: ${fields.join('; ')}` : L.libraryMessage(err, what), 'error');
  }

  /**
   * Opens the panel at its token box, saying why (`text`); `retry` runs once a token
   * is given (also for the page's compute requests naming a saved version).
   */
  askToken(text, retry) {
    this.retry = retry;
    $('library-block').open = true;
    $('lib-token').hidden = false;
    this.say('lib-token-status', text, 'error');
    // Clear of the sticky Compute block, on a phone too.
    $('lib-token').scrollIntoView({ block: 'center' });
    $('lib-token-input').focus({ preventScroll: true });
  }

  useToken() {
    const token = $('lib-token-input').value.trim();
    if (!token) return;
    setLibraryToken(token);
    $('lib-token-input').value = '';
    $('lib-token').hidden = true;
    this.say('lib-token-status', '');
    const retry = this.retry;
    this.retry = null;
    if (retry) retry();
  }

  /** Remembers the latest version read of a name (its ETag is the next save's If-Match). */
  remember(v) {
    const known = this.read.get(v.name.toLowerCase());
    if (known && known.version > v.version) return;
    this.read.set(v.name.toLowerCase(), { name: v.name, version: v.version, etag: v.etag, author: v.author, note: v.note });
    this.saveHint();
  }

  saveHint() {
    const name = $('lib-name').value.trim();
    const known = this.read.get(name.toLowerCase());
    const problem = name ? L.nameProblem(name) : null;
    $('lib-save').textContent = known ? `Save as version ${known.version + 1}` : 'Save';
    $('lib-save-hint').textContent = problem || (known ? `on top of version ${known.version}, the last you read` : name ? 'a new name creates it' : '');
    $('lib-save-hint').dataset.kind = problem ? 'error' : '';
  }

  // ---------- save ----------

  /** Saves the selected set-up; `onTop`: on top of the version a save collided with. */
  async save({ onTop = false } = {}) {
    const name = onTop && this.pending ? this.pending.name : $('lib-name').value.trim();
    const problem = L.nameProblem(name);
    if (problem) return this.say('lib-save-status', problem, 'error');
    let tags;
    try {
      tags = L.parseTags($('lib-tags').value);
    } catch (err) {
      return this.say('lib-save-status', err.message, 'error');
    }
    const note = $('lib-note').value.trim();
    const base = onTop && this.pending ? this.pending : this.read.get(name.toLowerCase());
    const body = { setup: this.selected().setup };
    if (note) body.note = note;
    if (tags.length) body.tags = tags;
    $('lib-save').disabled = true;
    $('lib-conflict-save').disabled = true;
    this.say('lib-save-status', `Saving ${name}…`);
    try {
      const { body: saved, etag } = await library(L.setupPath(name), { method: 'PUT', body, ifMatch: base ? base.etag : undefined });
      const version = saved.version ?? L.etagVersion(etag);
      this.remember({ ...saved, name: saved.name || name, version, etag: saved.etag || etag });
      this.pending = null;
      $('lib-conflict').hidden = true;
      this.say('lib-save-status', `Saved ${L.address(saved.name || name, version)}`, 'ok');
      document.body.dataset.library = `saved ${L.address(saved.name || name, version)}`;
      if (this.shownName && this.shownName.toLowerCase() === name.toLowerCase()) this.showHistory(this.shownName);
    } catch (err) {
      if (err instanceof ApiError && (err.code === 'precondition_failed' || err.code === 'precondition_required')) await this.collided(name, err);
      else this.fail('lib-save-status', err, { name, action: 'save' }, () => this.save({ onTop }));
    } finally {
      $('lib-save').disabled = false;
      $('lib-conflict-save').disabled = false;
    }
  }

  /** A 412 (someone saved meanwhile) or 428 (the name exists): reads the latest and offers both ways on. */
  async collided(name, err) {
    try {
      const { body: latest, etag } = await library(L.setupPath(name));
      this.pending = { ...latest, etag: latest.etag || etag };
      this.remember(this.pending);
    } catch (e) {
      return this.fail('lib-save-status', e, { name, action: 'save' });
    }
    const p = this.pending;
    $('lib-conflict-text').textContent = err.code === 'precondition_failed'
      ? L.conflictMessage(p)
      : `“${p.name}” already exists (version ${p.version}, saved by ${p.author} ${L.when(p.saved_at)}) — load it, or save yours as version ${p.version + 1}`;
    $('lib-conflict-save').textContent = `Save mine as version ${p.version + 1}`;
    $('lib-conflict').hidden = false;
    // Clear of the sticky Compute block below it.
    $('lib-conflict').scrollIntoView({ block: 'center' });
    this.say('lib-save-status', err.code === 'precondition_failed' ? `Not saved: ${p.name} changed since you read it` : 'Not saved yet', 'error');
    document.body.dataset.library = err.code === 'precondition_failed' ? 'conflict' : 'exists';
  }

  loadPending() {
    const p = this.pending;
    if (!p) return;
    this.load(L.address(p.name, p.version), p.setup);
    $('lib-conflict').hidden = true;
    this.say('lib-save-status', `Loaded ${L.address(p.name, p.version)} into the selected set-up`, 'ok');
    this.pending = null;
  }

  // ---------- find ----------

  async search({ more = false } = {}) {
    if (!more) {
      this.filters = { prefix: $('lib-prefix').value.trim(), tag: $('lib-tag').value.trim() };
      this.cursor = null;
    }
    this.say('lib-list-status', 'Searching…');
    try {
      const { body } = await this.listing.run((signal) => library(L.listPath({ ...this.filters, cursor: more ? this.cursor : '' }), { signal }));
      this.cursor = body.next_cursor || null;
      const rows = body.items.map((s) => `<li class="lib-item" data-name="${esc(s.name)}">
        <div><b>${esc(s.name)}</b> <span class="lib-v">v${esc(s.latest_version)}</span>${s.tags.length ? ` <span class="lib-tags">${s.tags.map((t) => `<span class="tag">${esc(t)}</span>`).join(' ')}</span>` : ''}</div>
        <div class="hint">saved by ${esc(s.latest_author)} · ${esc(L.when(s.updated_at))}</div>
        ${s.latest_note ? `<div class="lib-note">${esc(s.latest_note)}</div>` : ''}
        <div class="lib-actions"><button type="button" data-act="load" data-name="${esc(s.name)}" title="Put its latest version into the selected set-up">Load</button><button type="button" data-act="compare" data-name="${esc(s.name)}" title="Add its latest version beside the selected set-up">Compare</button><button type="button" data-act="history" data-name="${esc(s.name)}">History</button></div>
      </li>`).join('');
      if (more) $('lib-list').insertAdjacentHTML('beforeend', rows);
      else $('lib-list').innerHTML = rows;
      $('lib-more').hidden = !this.cursor;
      const n = $('lib-list').children.length;
      this.say('lib-list-status', n ? `${n} set-up${n === 1 ? '' : 's'}${this.cursor ? ', more below' : ''}` : 'No saved set-up matches');
    } catch (err) {
      this.fail('lib-list-status', err, {}, () => this.search({ more }));
    }
  }

  async listAction(act, name) {
    if (act === 'history') return this.showHistory(name);
    this.say('lib-list-status', `Reading ${name}…`);
    try {
      const { body: v, etag } = await this.fetching.run((signal) => library(L.setupPath(name), { signal }));
      const latest = { ...v, etag: v.etag || etag };
      this.remember(latest);
      this.place(act, latest, 'lib-list-status');
    } catch (err) {
      this.fail('lib-list-status', err, { name }, () => this.listAction(act, name));
    }
  }

  /** A version into compare (a new entry `name@3`) or into the selected set-up. */
  place(act, v, statusId) {
    const label = L.address(v.name, v.version);
    if (act === 'compare') {
      if (this.compare(label, v.setup)) this.say(statusId, `Added ${label} to compare`, 'ok');
      else this.say(statusId, `No room for ${label}: remove a set-up from the comparison first`, 'error');
    } else {
      this.load(label, v.setup);
      $('lib-name').value = v.name;
      $('lib-tags').value = (v.tags || []).join(', ');
      this.saveHint();
      this.say(statusId, `Loaded ${label} into the selected set-up`, 'ok');
    }
  }

  /** `name@3` (or `name`, the latest) typed in: into compare; 404s name what is missing. */
  async byAddress() {
    const text = $('lib-address').value.trim();
    const m = /^(.*?)(?:@(\d+))?$/.exec(text);
    const [name, version] = [m[1].trim(), m[2] ? Number(m[2]) : null];
    const problem = L.nameProblem(name);
    if (problem) return this.say('lib-list-status', problem, 'error');
    try {
      const path = version ? L.setupPath(name, 'versions', version) : L.setupPath(name);
      const { body: v, etag } = await this.fetching.run((signal) => library(path, { signal }));
      if (!version) this.remember({ ...v, etag: v.etag || etag });
      this.place('compare', v, 'lib-list-status');
    } catch (err) {
      this.fail('lib-list-status', err, { name, version }, () => this.byAddress());
    }
  }

  // ---------- history and diff ----------

  async showHistory(name) {
    this.shownName = name;
    $('lib-history').hidden = false;
    $('lib-history-title').textContent = `History of ${name}`;
    this.say('lib-history-status', 'Reading…');
    try {
      const { body } = await this.history.run((signal) => library(L.setupPath(name, 'versions'), { signal }));
      this.shownName = body.name;
      this.versions = body.versions;
      $('lib-history-title').textContent = `History of ${body.name}`;
      const latest = body.versions[body.versions.length - 1];
      if (latest) this.remember(latest);
      $('lib-versions').innerHTML = body.versions.slice().reverse().map((v) => `<li data-version="${esc(v.version)}">
        <div><b>v${esc(v.version)}</b> <span class="hint">${esc(v.author)} · ${esc(L.when(v.saved_at))}</span></div>
        ${v.note ? `<div class="lib-note">${esc(v.note)}</div>` : ''}
        <div class="lib-actions"><button type="button" data-act="compare" data-version="${esc(v.version)}" title="Add ${esc(L.address(body.name, v.version))} beside the selected set-up">Compare</button><button type="button" data-act="load" data-version="${esc(v.version)}" title="Put ${esc(L.address(body.name, v.version))} into the selected set-up">Load</button></div>
      </li>`).join('');
      const options = body.versions.map((v) => `<option value="${esc(v.version)}">${esc(L.address(body.name, v.version))}</option>`).join('');
      $('lib-diff-a').innerHTML = options;
      $('lib-diff-b').innerHTML = `${options}<option value="selected">the selected set-up</option>`;
      const n = body.versions.length;
      $('lib-diff-a').value = String(Math.max(1, n - 1));
      $('lib-diff-b').value = String(n);
      $('lib-diff-out').innerHTML = '';
      this.say('lib-history-status', `${n} version${n === 1 ? '' : 's'}, newest first`);
    } catch (err) {
      this.fail('lib-history-status', err, { name }, () => this.showHistory(name));
    }
  }

  async versionAction(act, version) {
    const name = this.shownName;
    try {
      const { body: v } = await this.fetching.run((signal) => library(L.setupPath(name, 'versions', version), { signal }));
      this.place(act, v, 'lib-history-status');
    } catch (err) {
      this.fail('lib-history-status', err, { name, version }, () => this.versionAction(act, version));
    }
  }

  async diff() {
    const name = this.shownName;
    const [a, b] = [$('lib-diff-a').value, $('lib-diff-b').value];
    const side = (v) => (v === 'selected' ? this.selected().setup : L.address(name, v));
    const title = (v) => (v === 'selected' ? 'the selected set-up' : L.address(name, v));
    // Column heads short (the name is the history's title), the address in the tooltip.
    const head = (v) => (v === 'selected' ? 'selected' : `v${v}`);
    try {
      const { body } = await this.diffing.run((signal) => library('/v1/setups/diff', { method: 'POST', body: { a: side(a), b: side(b) }, signal }));
      const rows = L.diffRows(body.changes);
      const unit = (u) => (u ? (u === '°' ? u : ` ${esc(u)}`) : '');
      $('lib-diff-out').innerHTML = rows.length
        ? `<div class="lib-diff-wrap"><table class="lib-diff"><thead><tr><th>Field</th><th title="${esc(title(a))}">${esc(head(a))}</th><th title="${esc(title(b))}">${esc(head(b))}</th></tr></thead><tbody>${rows.map((r) => `<tr data-path="${esc(r.path)}"><th title="${esc(r.path)}">${esc(r.label)}</th><td>${esc(r.a)}${unit(r.unit)}</td><td>${esc(r.b)}${unit(r.unit)}</td></tr>`).join('')}</tbody></table></div>`
        : `<p class="hint">${esc(title(a))} and ${esc(title(b))} are the same set-up</p>`;
      this.say('lib-history-status', `${rows.length} field${rows.length === 1 ? '' : 's'} differ`);
    } catch (err) {
      this.fail('lib-history-status', err, { name }, () => this.diff());
    }
  }
}
