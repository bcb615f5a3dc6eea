// The "What to change" tab's pure part (no DOM, tested under node): the set-up fields
// in the form's words and units, the tornado's rows sorted by size, the table as CSV,
// the default values of a sweep, and a sweep's answer as lines. Values come from
// POST /v1/sensitivity and /v1/sweep in the API's units: d_limit_ay in m/s² per unit
// of the field (per radian for a `_deg` angle, model.md section 1).

import { WORDS, fieldMessage, shortPath } from './field-words.js';
import { within } from './bounds.js';
import { Units } from './units.js';

/**
 * The fields the set-up form does not show, named as an engineer would: path →
 * [label, unit, form units per API unit]. The form's own fields are field-words.js's.
 */
const MORE_WORDS = {
  'aero.air_density': ['Air density ρ', 'kg/m³', 1],
  cg_height: ['Centre of mass height', 'mm', 1000],
  wheelbase: ['Wheelbase', 'm', 1],
  'driveline.rolling_radius': ['Rolling radius', 'm', 1],
  'driveline.differential.sharpness': ['Diff. locking sharpness χ', 's', 1],
  'steering.ackermann': ['Ackermann share', '', 1],
};
const AXLE_WORDS = {
  track: ['track', 'm', 1],
  roll_center_height: ['roll centre height', 'mm', 1000],
  camber_arm: ['camber arm', 'm', 1],
  roll_steer: ['roll steer', 'rad/rad', 1],
  tire_radial_stiffness: ['tyre radial stiffness', 'kN/m', 1e-3],
  'tire.nominal_load': ['tyre nominal load F_z0', 'N', 1],
  'tire.friction_load_exponent': ['tyre friction load exponent', '', 1],
  'tire.slip_stiffness': ['tyre slip stiffness', 'N', 1],
  'tire.stiffness_peak_load_ratio': ['tyre stiffness peak-load ratio', '', 1],
  'tire.shape_factor': ['tyre shape factor', '', 1],
  'tire.curvature_factor': ['tyre curvature factor', '', 1],
  'tire.camber_slip_ratio': ['tyre camber slip ratio', '1/rad', 1],
  'tire.camber_grip_loss': ['tyre camber grip loss', '1/rad²', 1],
  'tire.scaling.LMUX': ['tyre λ_μx (LMUX)', '', 1],
  'tire.scaling.LMUY': ['tyre λ_μy (LMUY)', '', 1],
  'tire.scaling.LKX': ['tyre λ_Kx (LKX)', '', 1],
  'tire.scaling.LKY': ['tyre λ_Ky (LKY)', '', 1],
};

/**
 * A set-up field in the form's words: `{path, label, unit, scale, angle}`, `scale` the
 * form's units per API unit, `angle` whether the API differentiates it per radian (a
 * `_deg` field). A field no table names keeps its path and the API's unit.
 */
export function fieldWords(path, apiUnit = '') {
  let known = WORDS[path] || MORE_WORDS[path];
  const axle = /^(front|rear)\.(.+)$/.exec(path);
  if (!known && axle && AXLE_WORDS[axle[2]]) {
    const [label, unit, scale] = AXLE_WORDS[axle[2]];
    known = [`${axle[1] === 'front' ? 'Front' : 'Rear'} ${label}`, unit, scale];
  }
  const [label, unit, scale] = known || [path, apiUnit, 1];
  return { path, label, unit, scale, angle: /_deg$/.test(path) };
}

/**
 * A field error of the API (a sweep's combination, a refused request) in the form's
 * words and units, also for the set-up fields the form lacks (fieldWords').
 */
export function errorWords(e) {
  const path = shortPath(e.path);
  if (WORDS[path] || !e.path) return fieldMessage(e);
  const w = fieldWords(path, e.unit);
  const scaled = (x) => (Number.isFinite(x) ? x * w.scale : x);
  return fieldMessage({ ...e, min: scaled(e.min), max: scaled(e.max), got: scaled(e.got) }, { label: w.label, unit: w.unit });
}

/** The unit a field's derivative is per, in the form's units (° for an angle). */
export const perWhat = (w) => w.unit || '1';

/** d_limit_ay (m/s² per API unit, per radian for an angle) per form unit of the field. */
export function perFormUnit(d, w) {
  if (d == null) return null;
  return w.angle ? (d * Math.PI) / 180 : d / w.scale;
}

/** The k-th value of a per-speed list, null when absent. */
const at = (list, k) => (Array.isArray(list) && list[k] != null && Number.isFinite(list[k]) ? list[k] : null);

/**
 * Every field of a /v1/sensitivity answer at the speed of index `k`, in the form's
 * words: `{path, label, unit, value (form unit), d (m/s² per form unit), dApi,
 * elasticity, onePercent (m/s²)}`; sorted by the size of the elasticity, largest
 * first (ties by label), the fields without a derivative there last.
 */
export function fieldRows(answer, k) {
  const rows = answer.fields.map((f) => {
    const w = fieldWords(f.path, f.unit);
    const dApi = at(f.d_limit_ay, k);
    return {
      ...w,
      apiUnit: f.unit,
      apiValue: f.value,
      value: f.value * w.scale,
      dApi,
      d: perFormUnit(dApi, w),
      elasticity: at(f.elasticity, k),
      onePercent: at(f.one_percent, k),
    };
  });
  const size = (r) => (r.dApi == null ? -1 : Math.abs(r.elasticity ?? 0));
  return rows.sort((a, b) => size(b) - size(a) || a.label.localeCompare(b.label));
}

/** The tornado's bars: the fields with a derivative at speed `k`, largest elasticity first. */
export function tornadoRows(answer, k) {
  return fieldRows(answer, k).filter((r) => r.dApi != null);
}

/** What the limit at a speed is, in words (`limits[].kind` of the answer). */
export function kindWords(kind) {
  return {
    maximum: 'an interior maximum of ã_y (envelope theorem)',
    fold: 'a fold: the car cannot hold a larger steer (derivatives of the fold condition, at second order)',
    range: 'a bound: the steer range ended first, the limit is at least this (derivatives at fixed steer)',
    none: 'no limit to differentiate (no solution, or ã_y = 0): no derivatives',
  }[kind] || String(kind);
}

function csvValue(v) {
  if (v == null) return '';
  if (typeof v === 'string') return /[",\n]/.test(v) ? `"${v.replace(/"/g, '""')}"` : v;
  return String(v);
}

/**
 * The table of every field at the speed of index `k` as CSV: the API's paths, values
 * and units (as the Lines CSV), speeds and accelerations in the toggles' units; the
 * second row names each column's unit (`unit` and `d_limit_ay_per` name each row's).
 */
export function sensitivityCsv(answer, k, units = new Units()) {
  const round = (x) => (x == null ? null : Number.parseFloat(x.toPrecision(12)));
  const limit = answer.limits[k];
  const acc = units.accLabel();
  const header = ['field', 'path', 'u', 'limit_ay', 'limit_kind', 'value', 'unit', 'd_limit_ay', 'd_limit_ay_per', 'elasticity', 'one_percent'];
  const unitRow = ['unit', '', units.speedLabel(), acc, '', '(unit)', '', `${acc} per (d_limit_ay_per)`, '', '%/%', acc];
  const rows = fieldRows(answer, k).map((r) => [
    r.label, r.path, round(units.speed(limit.u)), round(units.acc(limit.ay)), limit.kind,
    r.apiValue, r.apiUnit, round(units.acc(r.dApi)), r.angle ? 'rad' : r.apiUnit || '1', r.elasticity, round(units.acc(r.onePercent)),
  ]);
  return [header, unitRow, ...rows].map((row) => row.map(csvValue).join(',')).join('\n') + '\n';
}

/** `x` rounded to 12 significant digits (off the noise of a step's multiples). */
const tidy = (x) => Number.parseFloat(x.toPrecision(12));

/**
 * The default values of a sweep of a field whose value is `value` (API units): eleven
 * values 10 % of it apart with the value itself in the middle (exactly), those beyond
 * `bounds` (API units) left out; a field at 0 steps by a twentieth of its bounds' span.
 */
export function defaultSweep(value, bounds = null) {
  let step = Math.abs(value) * 0.1;
  if (!(step > 0)) {
    const span = bounds && bounds.min != null && bounds.max != null ? bounds.max - bounds.min : 2;
    step = span / 20;
  }
  step = Number.parseFloat(step.toPrecision(3));
  const values = [];
  for (let k = -5; k <= 5; k++) {
    const v = k === 0 ? value : tidy(value + k * step);
    if (k === 0 || within(bounds, v)) values.push(v);
  }
  return { values, step };
}

/**
 * A sweep answer as lines. One field: one line per speed, `{u, x, y, kinds,
 * failed}` (x the field's values, y the limits, null where none). Two fields, at the
 * speed of index `k`: one line per value of the second field with any combination
 * computed (`{v2, x, y, kinds}`),
 * and `points` (`{x, y, limit}` for every combination). `failed`: the combinations
 * not computed, `{values, errors}`.
 */
export function sweepLines(sweep, k = 0) {
  const failed = sweep.results.filter((r) => r.errors).map((r) => ({ values: r.values, errors: r.errors }));
  if (sweep.fields.length === 1) {
    const ok = sweep.results.filter((r) => !r.errors);
    const lines = sweep.speeds.map((u, j) => ({
      u,
      x: ok.map((r) => r.values[0]),
      y: ok.map((r) => at(r.limits, j)),
      kinds: ok.map((r) => r.kinds[j]),
    }));
    return { lines, failed };
  }
  const [, second] = sweep.fields;
  const lines = second.values.map((v2) => {
    const rs = sweep.results.filter((r) => r.values[1] === v2 && !r.errors);
    return { v2, x: rs.map((r) => r.values[0]), y: rs.map((r) => at(r.limits, k)), kinds: rs.map((r) => r.kinds[k]) };
  }).filter((l) => l.x.length > 0); // a value whose every combination failed draws no line
  const points = sweep.results.filter((r) => !r.errors).map((r) => ({ x: r.values[0], y: r.values[1], limit: at(r.limits, k), kind: r.kinds[k] }));
  return { lines, points, failed };
}
