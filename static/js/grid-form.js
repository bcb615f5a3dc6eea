// The grid of a MAP: speeds, the steer range of the constant-speed lines, the steer
// lines and the ã_y levels. Lists are typed as `from:to:step` (the order of the CLI
// and of the API's `{from, to, step}`) or as values separated by commas; the inputs
// are in the API's units (m/s, deg, m/s²). A field that cannot be read keeps its
// error, and blocks Compute, until it is corrected: it never falls back silently on
// the value it had.

import { G, compact, fmt } from './units.js';
import { fieldMessage } from './field-words.js';

/** Refuses a range whose step is not positive or whose `to` is below its `from`. */
export function checkRange({ from, to, step }) {
  if (!(step > 0)) throw new Error(`the step must be above 0 (got ${step})`);
  if (to < from) throw new Error(`write from:to:step with to ≥ from (got from ${from}, to ${to})`);
}

/** `"20:80:2"` → {from, to, step}; `"1, 2, 5"` → [1, 2, 5]; throws on anything else. */
export function parseList(text) {
  const t = text.trim();
  if (t.includes(':')) {
    const raw = t.split(':').map((p) => p.trim());
    const parts = raw.map(Number);
    if (parts.length !== 3 || raw.some((p) => p === '') || !parts.every(Number.isFinite)) throw new Error('write from:to:step, e.g. 20:80:2');
    const [from, to, step] = parts;
    checkRange({ from, to, step });
    return { from, to, step };
  }
  const values = t.split(/[\s,;]+/).filter(Boolean).map(Number);
  if (!values.length || values.some((v) => !Number.isFinite(v))) throw new Error('write from:to:step or numbers separated by commas');
  return values;
}

/** The values of a {from, to, step} range (at most `max`), rounded to 1e-9. */
export function expand({ from, step, to }, max = 1000) {
  if (!(step > 0) || to < from) return [];
  const out = [];
  for (let k = 0; k < max; k++) {
    const v = Math.round((from + k * step) * 1e9) / 1e9;
    if (v > to + 1e-9) break;
    out.push(v);
  }
  return out;
}

/** A list as text: `from:to:step` when evenly spaced, else comma-separated. */
export function formatList(v) {
  if (!Array.isArray(v)) return `${compact(v.from)}:${compact(v.to)}:${compact(v.step)}`;
  if (v.length >= 3) {
    const step = v[1] - v[0];
    const even = step > 0 && v.every((x, k) => k === 0 || Math.abs(x - v[k - 1] - step) < 1e-9);
    if (even) return `${compact(v[0])}:${compact(v[v.length - 1])}:${compact(step)}`;
  }
  return v.map(compact).join(', ');
}

const valuesOf = (v) => (Array.isArray(v) ? v : expand(v, 100000));

const ROWS = [
  { key: 'speeds', label: 'Speeds', unit: 'm/s', kind: 'list', keepRange: true },
  { key: 'steer_deg', label: 'Steer δ range', unit: '°', kind: 'range' },
  { key: 'steer_lines_deg', label: 'Constant-δ lines', unit: '°', kind: 'list' },
  { key: 'ay_levels', label: 'ã_y levels', unit: 'm/s²', kind: 'list' },
];

/** The grid form in `container`; `onChange()` after each valid edit of `getGrid()`. */
export class GridForm {
  constructor(container, { getGrid, onChange }) {
    this.container = container;
    this.getGrid = getGrid;
    this.onChange = onChange;
    this.rows = new Map();
    /** Row key → the message of its input that cannot be read. */
    this.local = new Map();
    this.render();
  }

  render() {
    const frag = document.createDocumentFragment();
    for (const r of ROWS) {
      const el = document.createElement('div');
      el.dataset.key = r.key;
      const label = r.label.replace('ã_y', 'ã<sub>y</sub>');
      if (r.kind === 'range') {
        el.className = 'row triple';
        el.innerHTML = `<label>${label} <span class="unit">${r.unit}</span></label><div class="parts"><span>from</span><span>to</span><span>step</span></div>`;
        for (const part of ['from', 'to', 'step']) {
          const input = document.createElement('input');
          input.type = 'number';
          input.step = 'any';
          input.name = `${r.key}.${part}`;
          input.dataset.paths = `${r.key}.${part} ${r.key}`;
          input.setAttribute('aria-label', `${r.label} ${part}, ${r.unit}`);
          input.addEventListener('change', () => this.editRange(r, el));
          el.append(input);
        }
      } else {
        el.className = 'row';
        el.innerHTML = `<label for="g-${r.key}">${label} <span class="unit">${r.unit}</span></label>`;
        const input = document.createElement('input');
        input.type = 'text';
        input.id = `g-${r.key}`;
        input.name = r.key;
        input.placeholder = 'from:to:step';
        input.title = 'from:to:step (e.g. 20:80:2), or values separated by commas';
        input.dataset.paths = r.key;
        input.addEventListener('change', () => this.editList(r, input, el));
        el.append(input);
      }
      el.insertAdjacentHTML('beforeend', '<div class="derived"></div><div class="field-error" role="alert"></div>');
      this.rows.set(r.key, el);
      frag.append(el);
    }
    this.container.replaceChildren(frag);
  }

  editList(r, input, el) {
    let v;
    try {
      v = parseList(input.value);
    } catch (e) {
      this.invalid(r, el, e.message);
      return;
    }
    // The API takes a {from, to, step} range only for speeds; expand the others.
    this.getGrid()[r.key] = Array.isArray(v) || r.keepRange ? v : expand(v);
    this.valid(r, el);
  }

  editRange(r, el) {
    const [from, to, step] = [...el.querySelectorAll('input')].map((i) => i.valueAsNumber);
    if (![from, to, step].every(Number.isFinite)) {
      this.invalid(r, el, 'enter three numbers: from, to, step');
      return;
    }
    try {
      checkRange({ from, to, step });
    } catch (e) {
      this.invalid(r, el, e.message);
      return;
    }
    this.getGrid()[r.key] = { from, to, step };
    this.valid(r, el);
  }

  invalid(r, el, message) {
    this.local.set(r.key, `${r.label}: ${message}`);
    this.clearError(el);
    this.setError(el, message);
    this.onChange();
  }

  valid(r, el) {
    this.local.delete(r.key);
    this.clearError(el);
    this.onChange();
  }

  /** Messages of the inputs that cannot be read (Compute waits for them). */
  problems() {
    return [...this.local.values()];
  }

  /** Forgets the inputs that could not be read (the grid was replaced as a whole). */
  reset() {
    this.local.clear();
    for (const el of this.rows.values()) this.clearError(el);
  }

  /** Shows the grid's values, except in inputs that cannot be read (they keep the text typed). */
  fill() {
    const g = this.getGrid();
    for (const r of ROWS) {
      const el = this.rows.get(r.key);
      if (this.local.has(r.key)) continue;
      const v = g[r.key];
      if (r.kind === 'range') {
        const inputs = el.querySelectorAll('input');
        ['from', 'to', 'step'].forEach((p, k) => {
          inputs[k].value = v ? compact(v[p]) : '';
        });
      } else {
        el.querySelector('input').value = v ? formatList(v) : '';
      }
      el.querySelector('.derived').textContent = this.derived(r.key, v);
    }
  }

  derived(key, v) {
    if (!v) return '';
    if (key === 'speeds') {
      const u = valuesOf(v);
      if (!u.length) return '';
      return `${u.length} speeds, ${fmt(Math.min(...u) * 3.6, 0)}–${fmt(Math.max(...u) * 3.6, 0)} km/h`;
    }
    if (key === 'ay_levels') {
      const a = valuesOf(v);
      if (!a.length) return '';
      return `${a.length} levels, ${fmt(Math.min(...a) / G, 2)}–${fmt(Math.max(...a) / G, 2)} g`;
    }
    if (key === 'steer_deg') return `${expand(v, 100000).length} steer values per speed`;
    return `${valuesOf(v).length} lines`;
  }

  /** Solves the grid asks for, as the API counts them. */
  solveCount() {
    const g = this.getGrid();
    const n = (v) => (v ? valuesOf(v).length : 0);
    return n(g.speeds) * (n(g.steer_deg) + n(g.steer_lines_deg) + n(g.ay_levels));
  }

  setError(el, message) {
    el.classList.add('has-error');
    const box = el.querySelector('.field-error');
    box.textContent = box.textContent && !box.textContent.includes(message) ? `${box.textContent}; ${message}` : message;
  }

  clearError(el) {
    el.classList.remove('has-error');
    el.querySelector('.field-error').textContent = '';
  }

  /** Shows grid errors (paths of the request body); answers those it cannot place. */
  showErrors(errors) {
    for (const [key, el] of this.rows) {
      this.clearError(el);
      const local = this.local.get(key);
      if (local) this.setError(el, local.slice(local.indexOf(': ') + 2));
    }
    const elsewhere = [];
    for (const err of errors) {
      const key = /^[a-z_]+/.exec(err.path)?.[0];
      const el = this.rows.get(key);
      if (el) this.setError(el, fieldMessage(err));
      else elsewhere.push(err);
    }
    return elsewhere;
  }
}
