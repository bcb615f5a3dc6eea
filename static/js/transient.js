// Pure helpers of the Manoeuvre tab and of telemetry over the MAP (no DOM, so node's
// test runner checks them): the form's inputs and how they read, the bodies of
// /v1/simulate, /v1/frequency-response and the small MAP around a speed, a path
// (δ, ρ = r/u) against time, a line's value at a steer, and the columns of a CSV log.

import { boundsOf, within } from './bounds.js';
import { fieldMessage } from './field-words.js';
import { compact } from './units.js';

/** The manoeuvres of the form (model §17), by the value of its select. */
export const MANOEUVRES = Object.freeze({
  ramp_steer: { label: 'Ramp steer', duration: 10 },
  step_steer: { label: 'Step steer', duration: 3 },
  sine_steer: { label: 'Sine steer', duration: 4 },
  power_on: { label: 'Power-on exit (ω_h rising)', duration: 3 },
});

/**
 * The inputs: element id, the API path whose bounds it takes (of `SimulateBody`) and
 * whose 422 lands on it, its label and unit as the form says them, its default, the
 * manoeuvres that use it (null: all), and `speed` when it is in the display speed unit.
 * The power-on exit is a `table` the page builds (t, δ, ω_h); its inputs have bounds
 * of the table's own rules (a rise, a time, a steer) or the page's (`rule`).
 */
export const INPUTS = Object.freeze([
  { id: 'man-u', path: 'initial.u', label: 'Initial speed', unit: 'm/s', value: 40, speed: true },
  { id: 'man-delta0', path: 'initial.delta_deg', label: 'Initial steer δ₀', unit: '°', value: 1 },
  { id: 'man-to', path: 'manoeuvre.to_deg', label: 'Steer at the end of the ramp', unit: '°', value: 2, for: ['ramp_steer'] },
  { id: 'man-ramp', path: 'manoeuvre.ramp_s', label: 'Ramp time', unit: 's', value: 10, for: ['ramp_steer'] },
  { id: 'man-step', path: 'manoeuvre.delta_deg', label: 'Step (added to δ₀)', unit: '°', value: 0.5, for: ['step_steer'] },
  { id: 'man-at', path: 'manoeuvre.at_s', label: 'Step at', unit: 's', value: 0.5, for: ['step_steer'] },
  { id: 'man-rise', path: 'manoeuvre.rise_s', label: 'Rise time', unit: 's', value: 0.1, for: ['step_steer'] },
  { id: 'man-amp', path: 'manoeuvre.amplitude_deg', label: 'Amplitude', unit: '°', value: 0.5, for: ['sine_steer'] },
  { id: 'man-freq', path: 'manoeuvre.frequency_hz', label: 'Frequency', unit: 'Hz', value: 1, for: ['sine_steer'] },
  { id: 'man-cycles', path: 'manoeuvre.cycles', label: 'Cycles', unit: '', value: 2, for: ['sine_steer'] },
  { id: 'man-power', path: 'manoeuvre.omega_h', label: 'Housing speed ω_h rise', unit: '%', value: 5, for: ['power_on'], rule: { min: -100, max: 100, min_exclusive: true, max_exclusive: false } },
  { id: 'man-power-at', path: 'manoeuvre.at_s', label: 'Power on at', unit: 's', value: 0.5, for: ['power_on'] },
  { id: 'man-power-rise', path: 'manoeuvre.rise_s', label: 'ω_h rise time', unit: 's', value: 2, for: ['power_on'] },
  { id: 'man-exit', path: 'manoeuvre.to_deg', label: 'Steer at the end of the rise', unit: '°', value: 1, for: ['power_on'] },
  { id: 'man-duration', path: 'duration_s', label: 'Duration', unit: 's', value: 10 },
  { id: 'man-dt', path: 'output_step_s', label: 'Output step', unit: 's', value: 0.02 },
]);

/** Whether input `def` belongs to manoeuvre `type`. */
export const usedBy = (def, type) => !def.for || def.for.includes(type);

/** The bounds of input `def` in the API's units: the served document's (`doc`), or its own rule. */
export function boundsFor(doc, def) {
  if (def.rule) return def.rule;
  return doc ? boundsOf(doc, def.path, 'SimulateBody') : null;
}

/** Bounds (or a field error's min, max, got) in the display unit of the input: speeds × factor. */
export function toDisplay(b, def, units) {
  if (!b || !def.speed) return b;
  const k = units.speedFactor;
  const scale = (x) => (Number.isFinite(x) ? x * k : x);
  return { ...b, min: scale(b.min), max: scale(b.max), got: scale(b.got) };
}

/** The unit the input shows (the display speed unit for a speed). */
export const unitOf = (def, units) => (def.speed ? units.speedLabel() : def.unit);

/**
 * Reads one input: `text` as typed, `bad` when the browser holds text that is not a
 * number, `bounds` in the API's units. Answers `{value}` (API units: m/s for a speed)
 * or `{problem}` in the form's words.
 */
export function readInput(def, text, { bad = false, bounds = null, units }) {
  const t = String(text ?? '').trim();
  if (bad) return { problem: `${def.label}: not a number` };
  if (t === '') return { problem: `${def.label}: enter a number (the field is empty)` };
  const shown = Number(t);
  if (!Number.isFinite(shown)) return { problem: `${def.label}: "${t}" is not a number` };
  const value = def.speed ? units.speedSI(shown) : shown;
  if (!within(bounds, value)) {
    return { problem: fieldMessage({ path: '', ...toDisplay({ ...bounds, got: value }, def, units) }, { label: def.label, unit: unitOf(def, units) }) };
  }
  return { value };
}

/** The rule of an input as its tooltip says it ("must be …"), or ''. */
export function ruleText(def, bounds, units) {
  if (!bounds) return '';
  return fieldMessage({ path: '', ...toDisplay(bounds, def, units) }, { label: '', unit: unitOf(def, units) }).replace(/^ ?must be /, '');
}

/**
 * The input a field error of /v1/simulate belongs to (`manoeuvre.t[1]` of a power-on
 * table to its rise, `manoeuvre.omega_h[2]` to its ω_h rise), or null.
 */
export function inputOfError(path, type) {
  const p = String(path || '');
  const base = p.replace(/\[\d+\]$/, '');
  if (type === 'power_on') {
    if (base === 'manoeuvre.omega_h') return 'man-power';
    if (base === 'manoeuvre.delta_deg') return /\[0\]$/.test(p) ? 'man-delta0' : 'man-exit';
    if (base === 'manoeuvre.t') return /\[1\]$/.test(p) ? 'man-power-at' : 'man-power-rise';
  }
  const def = INPUTS.find((d) => d.path === base && usedBy(d, type));
  return def ? def.id : null;
}

/**
 * The `manoeuvre` member of /v1/simulate from the values read (`v`: input id → API
 * value); a power-on exit needs `omegaH0`, the initial steady state's housing speed
 * (rad/s): δ held, then ω_h raised by the given % over its rise time while the steer
 * goes linearly to its end value.
 */
export function manoeuvreOf(type, v, omegaH0 = null) {
  switch (type) {
    case 'ramp_steer':
      return { type, to_deg: v['man-to'], ramp_s: v['man-ramp'] };
    case 'step_steer':
      return { type, delta_deg: v['man-step'], at_s: v['man-at'], rise_s: v['man-rise'] };
    case 'sine_steer':
      return { type, amplitude_deg: v['man-amp'], frequency_hz: v['man-freq'], cycles: v['man-cycles'] };
    case 'power_on': {
      const at = v['man-power-at'];
      const end = at + v['man-power-rise'];
      const d0 = v['man-delta0'];
      const w1 = omegaH0 * (1 + v['man-power'] / 100);
      const rows = at > 0 ? [[0, d0, omegaH0], [at, d0, omegaH0], [end, v['man-exit'], w1]] : [[0, d0, omegaH0], [end, v['man-exit'], w1]];
      return { type: 'table', t: rows.map((r) => r[0]), delta_deg: rows.map((r) => r[1]), omega_h: rows.map((r) => r[2]) };
    }
    default:
      throw new Error(`unknown manoeuvre ${type}`);
  }
}

/** The road-wheel steers (deg) a manoeuvre passes through, at least its two ends (the MAP must cover them). */
export function steerExtent(type, v) {
  const d0 = v['man-delta0'];
  switch (type) {
    case 'ramp_steer':
      return [d0, v['man-to']];
    case 'step_steer':
      return [d0, d0 + v['man-step']];
    case 'sine_steer':
      return [d0 - v['man-amp'], d0 + v['man-amp']];
    case 'power_on':
      return [d0, v['man-exit']];
    default:
      return [d0];
  }
}

/** The body of /v1/simulate. */
export function simulateBody(setup, ax, type, v, omegaH0 = null) {
  return {
    setup,
    longitudinal_acceleration: ax,
    initial: { u: v['man-u'], delta_deg: v['man-delta0'] },
    manoeuvre: manoeuvreOf(type, v, omegaH0),
    duration_s: v['man-duration'],
    output_step_s: v['man-dt'],
  };
}

/** Frequencies of the Bode plot, Hz (log-spaced). */
export const BODE_HZ = Object.freeze({ from: 0.05, to: 10, points: 61 });

/** The body of /v1/frequency-response at the initial steady state. */
export function frequencyBody(setup, ax, u, deltaDeg) {
  return { setup, longitudinal_acceleration: ax, u, delta_deg: deltaDeg, frequencies_hz: { ...BODE_HZ } };
}

/** Speed of the API's grid: (0, 150] m/s. */
const SPEED_MAX = 150;

/**
 * The speeds of the small MAP around `u0` (m/s): `u0` and up to `each` lines `gap`
 * apart on either side, within (0, 150], rounded to 1e-6 (the line at u0 exactly).
 */
export function speedsAround(u0, { gap = 5, each = 2 } = {}) {
  const out = [];
  for (let k = -each; k <= each; k++) {
    const u = k === 0 ? u0 : Number.parseFloat((u0 + k * gap).toFixed(6));
    if (u > 0 && u <= SPEED_MAX) out.push(u);
  }
  return out;
}

/**
 * The steer grid (deg) of a MAP that covers the steers `deltas` (either sign: the car is
 * mirror-symmetric, a negative steer is drawn on the mirrored line): from 0 to a
 * quarter past the largest |δ| (at least 1°, at most 45°) in 200 steps (the API's
 * smallest steer step is 45°/10000).
 */
export function steerRangeFor(deltas) {
  let top = 0;
  for (const d of deltas) if (Number.isFinite(d)) top = Math.max(top, Math.abs(d));
  const to = Math.min(45, Math.max(1, Number.parseFloat((1.25 * top).toPrecision(3))));
  return { from: 0, to, step: Number.parseFloat((to / 200).toPrecision(6)) };
}

/** The body of the small MAP (ρ–δ and β–ρ, constant-speed lines only). */
export function mapBody(setup, ax, speeds, deltas) {
  return { setup, longitudinal_acceleration: ax, speeds, steer_deg: steerRangeFor(deltas), steer_lines_deg: [], ay_levels: [] };
}

/** Whether any of `values` is below zero (the path needs the mirrored MAP lines). */
export const anyNegative = (values) => values.some((x) => Number.isFinite(x) && x < 0);

/** The points of a MAP line mirrored through the origin (−δ, −ρ, −β, −ã_y): the same car turning the other way. */
export function mirrored(points, keys = ['delta_deg', 'rho', 'beta_deg', 'ay']) {
  const out = { ...points };
  for (const k of keys) if (Array.isArray(points[k])) out[k] = points[k].map((x) => (x == null ? x : -x));
  return out;
}

/**
 * The MAP as entries the shared trace builders draw (figures/common.js): its lines as
 * computed and, with `mirror` (the path steers the other way too), the same lines
 * mirrored through the origin, their limits and stability losses with them.
 */
export function mapEntries(map, mirror, label = 'MAP') {
  const out = [{ label, ax: 0, map, index: 0 }];
  if (!mirror) return out;
  const flip = (p) => p && { ...p, delta_deg: -p.delta_deg, rho: -p.rho, beta_deg: -p.beta_deg, ay: -p.ay };
  const lines = map.lines.constant_speed.map((l) => ({
    ...l,
    points: mirrored(l.points),
    limit: flip(l.limit),
    stability_loss: l.stability_loss && { ...l.stability_loss, delta_deg: -l.stability_loss.delta_deg, ay: -l.stability_loss.ay },
  }));
  out.push({ label: `${label} (mirrored)`, ax: 0, map: { ...map, lines: { ...map.lines, constant_speed: lines } }, index: 0 });
  return out;
}

/**
 * The value of `ys` at `x` along a line (`xs` monotonic over the first part, as a
 * constant-speed line's δ is up to its fold), linearly interpolated between the two
 * points around `x`; null outside the line.
 */
export function valueAlong(xs, ys, x) {
  for (let k = 1; k < xs.length; k++) {
    const [a, b] = [xs[k - 1], xs[k]];
    if (a == null || b == null || ys[k - 1] == null || ys[k] == null) continue;
    if ((a <= x && x <= b) || (b <= x && x <= a)) {
      const s = b === a ? 0 : (x - a) / (b - a);
      return ys[k - 1] + s * (ys[k] - ys[k - 1]);
    }
  }
  return null;
}

/** ρ = r/u per sample (1/m); null where |u| < 0.5 m/s (the car nearly stopped: no curvature to read). */
export function curvature(r, u) {
  return r.map((rk, k) => (Math.abs(u[k]) < 0.5 || !Number.isFinite(rk) ? null : rk / u[k]));
}

/** The median of the finite values. */
export function median(values) {
  const v = values.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (!v.length) return null;
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

/** Most points a path over the MAP is drawn with (every `stride`-th sample beyond it, the last always). */
export const MAX_PATH_POINTS = 5000;

/** The indices of the samples of an `n`-sample path that are drawn. */
export function pathIndices(n, max = MAX_PATH_POINTS) {
  if (n <= max) return Array.from({ length: n }, (_, k) => k);
  const stride = Math.ceil(n / max);
  const out = [];
  for (let k = 0; k < n; k += stride) out.push(k);
  if (out[out.length - 1] !== n - 1) out.push(n - 1);
  return out;
}

/** The colour scale of time along a path (viridis, dark at the start to yellow at the end). */
export const TIME_STOPS = Object.freeze([
  [0, '#440154'], [0.25, '#3b528b'], [0.5, '#21918c'], [0.75, '#5ec962'], [1, '#e0c800'],
]);

/** `count`-ish nice ticks of time over [lo, hi] s as `[[t in 0..1, text]]` for a colour bar. */
export function timeTicks(lo, hi, count = 5) {
  const span = hi - lo;
  if (!(span > 0)) return [[0.5, `${compact(lo)}`]];
  const raw = span / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((m) => m >= raw) || 10 * mag;
  const out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) out.push([(v - lo) / span, compact(Number(v.toPrecision(6)))]);
  return out;
}

/**
 * The columns `names` of a CSV log with a header row (RFC 4180 quotes, LF or CRLF,
 * blank lines skipped, names and cells trimmed, as the server reads it): each a list of
 * numbers (NaN for a cell that is not one), or absent when the header lacks it.
 */
export function csvColumns(text, names) {
  const rows = csvRows(text);
  if (!rows.length) return {};
  const header = rows[0].map((h) => h.trim());
  const out = {};
  for (const name of names) {
    const at = header.indexOf(name);
    if (at < 0) continue;
    out[name] = rows.slice(1).map((r) => {
      const cell = (r[at] ?? '').trim();
      return cell === '' ? Number.NaN : Number(cell);
    });
  }
  return out;
}

/** The records of CSV text (fields as strings), blank lines skipped. */
function csvRows(text) {
  const rows = [];
  let row = [];
  let field = '';
  let quoted = false;
  let any = false; // the record has a character
  const endField = () => {
    row.push(field);
    field = '';
  };
  const endRow = () => {
    endField();
    if (any) rows.push(row);
    row = [];
    any = false;
  };
  for (let k = 0; k < text.length; k++) {
    const c = text[k];
    if (quoted) {
      if (c === '"' && text[k + 1] === '"') {
        field += '"';
        k++;
      } else if (c === '"') quoted = false;
      else field += c;
      continue;
    }
    if (c === '"') {
      quoted = true;
      any = true;
    } else if (c === ',') {
      endField();
      any = true;
    } else if (c === '\n') endRow();
    else if (c === '\r') {
      if (text[k + 1] !== '\n') endRow();
    } else {
      field += c;
      if (c.trim()) any = true;
    }
  }
  if (field !== '' || row.length) endRow();
  return rows;
}
