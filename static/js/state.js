// The page's state (set-ups to compare, grid, units) and its persistence: the URL's
// fragment (a shared link restores it) and local storage (a reload restores it).
// A set-up is stored as its differences from the preset it started from.

import { getJSON } from './api.js';

const STORAGE_KEY = 'gripmap.state.v1';
/** The k-th label: A, B, C, … */
export const letter = (k) => (k < 26 ? String.fromCharCode(65 + k) : `E${k + 1}`);

/** Preset details by id, loaded once: {id, name, description, setup, grid}. */
export const presets = new Map();
/** The preset list in the server's order. */
export let presetList = [];

export async function loadPresets() {
  presetList = await getJSON('/v1/presets');
  const details = await Promise.all(presetList.map((p) => getJSON(`/v1/presets/${encodeURIComponent(p.id)}`)));
  for (const d of details) presets.set(d.id, d);
}

export const clone = (x) => structuredClone(x);

/** A new entry from a preset. */
export function presetEntry(id, label = 'A', ax = 0) {
  const p = presets.get(id);
  return { label, base: id, setup: clone(p.setup), ax };
}

export function defaultState() {
  const first = presets.has(FIRST_PRESET) ? FIRST_PRESET : presetList[0].id;
  return {
    entries: [presetEntry(first)],
    active: 0,
    grid: clone(presets.get(first).grid),
    gridCustom: false,
    units: { speed: 'ms', acc: 'ms2' },
  };
}

/** The next free label (A, B, C, …). */
export function nextLabel(entries) {
  for (let k = 0; ; k++) if (!entries.some((e) => e.label === letter(k))) return letter(k);
}

// ---------- set-up differences ----------

/** `{path: value}` for every leaf of an object (arrays are leaves). */
export function flatten(obj, prefix = '', out = {}) {
  for (const [k, v] of Object.entries(obj)) {
    const path = prefix ? `${prefix}.${k}` : k;
    if (v && typeof v === 'object' && !Array.isArray(v)) flatten(v, path, out);
    else out[path] = v;
  }
  return out;
}

function setPath(obj, path, value) {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) {
    if (!o[k] || typeof o[k] !== 'object') o[k] = {};
    o = o[k];
  }
  o[keys[keys.length - 1]] = value;
}

function deletePath(obj, path) {
  const keys = path.split('.');
  let o = obj;
  for (const k of keys.slice(0, -1)) {
    if (!o || typeof o !== 'object') return;
    o = o[k];
  }
  if (o && typeof o === 'object') delete o[keys[keys.length - 1]];
}

/** What turns `base` into `setup`: changed leaves `d` and removed paths `r`. */
export function diff(base, setup) {
  const a = flatten(base);
  const b = flatten(setup);
  const d = {};
  for (const [k, v] of Object.entries(b)) if (JSON.stringify(a[k]) !== JSON.stringify(v)) d[k] = v;
  const r = Object.keys(a).filter((k) => !(k in b));
  return { d, r };
}

export function applyDiff(base, { d = {}, r = [] }) {
  const s = clone(base);
  for (const path of r) deletePath(s, path);
  for (const [path, v] of Object.entries(d)) setPath(s, path, v);
  return s;
}

// ---------- encoding ----------

function toBase64Url(text) {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s) {
  const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

/** The compact, JSON-able form of a state. */
export function serialise(state) {
  const out = {
    v: 1,
    e: state.entries.map((e) => {
      const base = presets.get(e.base);
      const item = { l: e.label, b: e.base, ax: e.ax };
      if (base) {
        const { d, r } = diff(base.setup, e.setup);
        if (Object.keys(d).length) item.d = d;
        if (r.length) item.r = r;
      } else {
        item.s = e.setup;
      }
      return item;
    }),
    a: state.active,
    u: [state.units.speed, state.units.acc],
  };
  if (state.gridCustom) out.g = state.grid;
  return out;
}

/** The state of a serialised form; throws on anything malformed. */
export function deserialise(raw) {
  if (!raw || raw.v !== 1 || !Array.isArray(raw.e) || raw.e.length < 1) throw new Error('not a gripmap state');
  const entries = raw.e.map((item, k) => {
    const base = presets.get(item.b);
    const setup = item.s ? item.s : applyDiff(base ? base.setup : {}, { d: item.d, r: item.r });
    return {
      label: String(item.l || letter(k)),
      base: base ? item.b : presetList[0].id,
      setup,
      ax: Number.isFinite(item.ax) ? item.ax : 0,
    };
  });
  const first = presets.get(entries[0].base);
  const [speedUnit, accUnit] = Array.isArray(raw.u) ? raw.u : [];
  return {
    entries,
    active: Math.min(Math.max(0, raw.a | 0), entries.length - 1),
    grid: raw.g ? raw.g : clone(first.grid),
    gridCustom: Boolean(raw.g),
    units: { speed: speedUnit === 'kmh' ? 'kmh' : 'ms', acc: accUnit === 'g' ? 'g' : 'ms2' },
  };
}

export function encode(state) {
  return toBase64Url(JSON.stringify(serialise(state)));
}

export function decode(text) {
  return deserialise(JSON.parse(fromBase64Url(text)));
}

/** Writes the state to the URL fragment and to local storage. */
export function save(state) {
  const text = encode(state);
  history.replaceState(null, '', `#s=${text}`);
  try {
    localStorage.setItem(STORAGE_KEY, text);
  } catch {
    // storage full or disabled: the URL still holds the state
  }
}

/** Whether the URL or local storage holds a saved state (restore then reads it). */
export function hasSaved() {
  if (/(?:^#|&)s=([^&]+)/.test(location.hash)) return true;
  try {
    return localStorage.getItem(STORAGE_KEY) != null;
  } catch {
    return false;
  }
}

/** The preset a first visit starts from (defaultState's). */
export const FIRST_PRESET = 'formula';

/**
 * The point quantities the MAP figures draw (of a line's columns): the first visit
 * asks for its MAP with these only (`GET /v1/presets/{id}/map?points=…`, which the
 * server keeps as it keeps the whole answer: its FIGURE_POINTS), and for the whole
 * answer when a download needs it.
 */
export const FIGURE_POINTS = Object.freeze(['u', 'delta_deg', 'rho', 'beta_deg', 'ay', 'l_over_r', 'handling_deg', 'n_d', 'stable', 'handling_ay']);

/** The state of the URL fragment, else of local storage, else null. */
export function restore() {
  const fromHash = /(?:^#|&)s=([^&]+)/.exec(location.hash);
  const candidates = [fromHash && fromHash[1]];
  try {
    candidates.push(localStorage.getItem(STORAGE_KEY));
  } catch {
    // no storage
  }
  for (const text of candidates) {
    if (!text) continue;
    try {
      return decode(text);
    } catch (e) {
      console.warn('ignoring a saved state that cannot be read:', e.message);
    }
  }
  return null;
}

/** A link that restores `state`. */
export function shareLink(state) {
  return `${location.origin}${location.pathname}#s=${encode(state)}`;
}
