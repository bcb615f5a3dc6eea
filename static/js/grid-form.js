// The grid of a MAP: speeds, the steer range of the constant-speed lines, the steer
// lines and the ã_y levels. Lists are typed as `from:to:step` (the order of the CLI
// and of the API's `{from, to, step}`) or as values separated by commas; the inputs
// take the display units of the toggles (speeds in m/s or km/h, ã_y levels in m/s²
// or g; the grid itself stays in the API's SI units). A field that cannot be read
// keeps its error, and blocks Compute, until it is corrected: it never falls back
// silently on the value it had.

import { G, Units, compact, fmt } from './units.js';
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

/** A value in SI from a display value (`factor` display per SI), rounded off the conversion's noise. */
const toSI = (v, factor) => (factor === 1 ? v : Number.parseFloat((v / factor).toPrecision(12)));
const scaled = (v, f) => (Array.isArray(v) ? v.map(f) : { from: f(v.from), to: f(v.to), step: f(v.step) });

/** The rows; `unit(units)` and `factor(units)` of a row in the display units. */
const ROWS = [
  { key: 'speeds', label: 'Speeds', unit: (u) => u.speedLabel(), factor: (u) => u.speedFactor, kind: 'list', keepRange: true },
  { key: 'steer_deg', label: 'Steer δ range', unit: () => '°', factor: () => 1, kind: 'range' },
  { key: 'steer_lines_deg', label: 'Constant-δ lines', unit: () => '°', factor: () => 1, kind: 'list' },
  { key: 'ay_levels', label: 'ã_y levels', unit: (u) => u.accLabel(), factor: (u) => u.accFactor, kind: 'list' },
];

/**
 * The grid form in `container`: `fill(grid, units)` shows a grid, each valid edit calls
 * `onEdit((grid) => …)`; the rows that cannot be read keep their text and error here.
 */
export class GridForm {
  constructor(container, { onEdit }) {
    this.container = container;
    this.onEdit = onEdit;
    this.units = new Units();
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
        el.innerHTML = `<label>${label} <span class="unit">${r.unit(this.units)}</span></label><div class="parts"><span>from</span><span>to</span><span>step</span></div>`;
        for (const part of ['from', 'to', 'step']) {
          const input = document.createElement('input');
          input.type = 'number';
          input.step = 'any';
          input.name = `${r.key}.${part}`;
          input.dataset.paths = `${r.key}.${part} ${r.key}`;
          input.setAttribute('aria-label', `${r.label} ${part}, ${r.unit(this.units)}`);
          input.addEventListener('change', () => this.editRange(r, el));
          el.append(input);
        }
      } else {
        el.className = 'row';
        el.innerHTML = `<label for="g-${r.key}">${label} <span class="unit">${r.unit(this.units)}</span></label>`;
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
    // In SI; the API takes a {from, to, step} range only for speeds: expand the others.
    const factor = r.factor(this.units);
    const si = scaled(v, (x) => toSI(x, factor));
    this.valid(r, el, Array.isArray(si) || r.keepRange ? si : expand(si));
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
    this.valid(r, el, { from, to, step });
  }

  invalid(r, el, message) {
    this.local.set(r.key, `${r.label}: ${message}`);
    this.clearError(el);
    this.setError(el, message);
    this.onEdit(() => {});
  }

  valid(r, el, value) {
    this.local.delete(r.key);
    this.clearError(el);
    this.onEdit((grid) => {
      grid[r.key] = value;
    });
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

  /** Shows the grid's values in `units`, except in inputs that cannot be read (they keep the text typed). */
  fill(grid, units = this.units) {
    const g = grid;
    this.grid = grid;
    this.units = units;
    for (const r of ROWS) {
      const el = this.rows.get(r.key);
      for (const u of el.querySelectorAll('label .unit')) u.textContent = r.unit(units);
      if (r.kind === 'range') el.querySelectorAll('input').forEach((i, k) => i.setAttribute('aria-label', `${r.label} ${['from', 'to', 'step'][k]}, ${r.unit(units)}`));
      if (this.local.has(r.key)) continue;
      const factor = r.factor(units);
      const v = g[r.key] && factor !== 1 ? scaled(g[r.key], (x) => x * factor) : g[r.key];
      if (r.kind === 'range') {
        const inputs = el.querySelectorAll('input');
        ['from', 'to', 'step'].forEach((p, k) => {
          inputs[k].value = v ? compact(v[p]) : '';
        });
      } else {
        el.querySelector('input').value = v ? formatList(v) : '';
      }
      el.querySelector('.derived').textContent = this.derived(r.key, g[r.key]);
    }
  }

  derived(key, v) {
    if (!v) return '';
    if (key === 'speeds') {
      const u = valuesOf(v);
      if (!u.length) return '';
      // In the other unit than the input's.
      const other = this.units.speedUnit === 'kmh' ? [1, 1, 'm/s'] : [3.6, 0, 'km/h'];
      return `${u.length} speeds, ${fmt(Math.min(...u) * other[0], other[1])}–${fmt(Math.max(...u) * other[0], other[1])} ${other[2]}`;
    }
    if (key === 'ay_levels') {
      const a = valuesOf(v);
      if (!a.length) return '';
      const other = this.units.accUnit === 'g' ? [1, 1, 'm/s²'] : [1 / G, 2, 'g'];
      return `${a.length} levels, ${fmt(Math.min(...a) * other[0], other[1])}–${fmt(Math.max(...a) * other[0], other[1])} ${other[2]}`;
    }
    if (key === 'steer_deg') return `${expand(v, 100000).length} steer values per speed`;
    return `${valuesOf(v).length} lines`;
  }

  /** Solves the grid asks for, as the API counts them. */
  solveCount() {
    const g = this.grid;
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
