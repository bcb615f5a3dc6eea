// Errors in the form's words and units: "Weight on front axle must be 20–80 % (got
// 120 %)" instead of `front_weight_fraction … (got 1.2)`, built from the fields of a
// 422 (`{path, message, min?, max?, min_exclusive?, max_exclusive?, got?, unit?}`:
// bounds and value in the API's units, the two flags true when a bound is excluded). The JSON editor keeps the paths and the raw messages.

import { compact } from './units.js';

/** API path (below `setup.` or an entry) → [the form's label, the form's unit, scale from the API's unit]. */
export const WORDS = {
  mass: ['Mass, with driver', 'kg', 1],
  yaw_inertia: ['Yaw inertia', 'kg·m²', 1],
  front_weight_fraction: ['Weight on front axle', '%', 100],
  'aero.front_downforce_area': ['Front downforce area S·Cz', 'm²', 1],
  'aero.rear_downforce_area': ['Rear downforce area S·Cz', 'm²', 1],
  'aero.drag_area': ['Drag area S·Cx', 'm²', 1],
  'front.roll_stiffness': ['Front roll stiffness', 'kN·m/rad', 1e-3],
  'rear.roll_stiffness': ['Rear roll stiffness', 'kN·m/rad', 1e-3],
  'front.static_camber_deg': ['Front static camber', '°', 1],
  'rear.static_camber_deg': ['Rear static camber', '°', 1],
  'front.static_toe_deg': ['Front static toe', '°', 1],
  'rear.static_toe_deg': ['Rear static toe', '°', 1],
  'front.tire.friction': ['Front tyre friction μ', '', 1],
  'rear.tire.friction': ['Rear tyre friction μ', '', 1],
  'front.tire.pressure': ['Front tyre pressure', 'kPa', 1e-3],
  'rear.tire.pressure': ['Rear tyre pressure', 'kPa', 1e-3],
  'front.tire.tir': ['Front tyre file', '', 1],
  'rear.tire.tir': ['Rear tyre file', '', 1],
  'front.tire.tir_id': ['Front built-in tyre', '', 1],
  'rear.tire.tir_id': ['Rear built-in tyre', '', 1],
  'driveline.differential.efficiency': ['Diff. efficiency η_h', '', 1],
  'steering.ratio': ['Steering ratio (road wheel per hand wheel)', '', 1],
  longitudinal_acceleration: ['Longitudinal acceleration a_x', 'm/s²', 1],
  speeds: ['Speeds', 'm/s', 1],
  steer_deg: ['Steer δ range', '°', 1],
  steer_lines_deg: ['Constant-δ lines', '°', 1],
  ay_levels: ['ã_y levels', 'm/s²', 1],
};

/** The path without the request's prefix (`entries[1].setup.`, `setup.`) and list indexes. */
export function shortPath(path) {
  return String(path || '')
    .replace(/^entries\[\d+\]\./, '')
    .replace(/^setup\./, '')
    .replace(/\[\d+\]/g, '')
    .replace(/\.(from|to|step)$/, '');
}

/** A field error of a 422 as the form says it; `words` (`{label, unit}`) names a field of the form's own, its values in the form's unit. */
export function fieldMessage(f, words = null) {
  const known = words ? [words.label, words.unit, 1] : WORDS[shortPath(f.path)];
  const [label, unit, scale] = known || [shortPath(f.path) || 'the request', f.unit || '', 1];
  const u = unit ? (unit === '°' ? unit : ` ${unit}`) : '';
  const v = (x) => `${compact(x * scale)}${u}`;
  // `min`/`max` are the bounds (absent when unbounded); `min_exclusive`/`max_exclusive` say whether each is excluded.
  const lo = Number.isFinite(f.min) ? f.min : null;
  const hi = Number.isFinite(f.max) ? f.max : null;
  if (lo == null && hi == null) return `${label}: ${f.message}`;
  let rule;
  if (lo != null && hi != null && !f.min_exclusive && !f.max_exclusive) rule = `must be ${compact(lo * scale)}–${v(hi)}`;
  else {
    const parts = [];
    if (lo != null) parts.push(`${f.min_exclusive ? 'above' : 'at least'} ${v(lo)}`);
    if (hi != null) parts.push(`${f.max_exclusive ? 'below' : 'at most'} ${v(hi)}`);
    rule = `must be ${parts.join(' and ')}`;
  }
  const got = Number.isFinite(f.got) ? ` (got ${v(f.got)})` : '';
  return `${label} ${rule}${got}`;
}
