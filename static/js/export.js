// Downloads: the result as the API sent it (JSON), and every line point as CSV in the
// API's field names, speeds and accelerations in the toggles' units (a units row says).

import { Units } from './units.js';

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Downloads `text` as a file `name` of MIME type `type`. */
export const downloadText = download;

const stamp = () => new Date().toISOString().slice(0, 19).replace(/[:T]/g, '-');

export function downloadJSON(raw) {
  download(`gripmap-${stamp()}.json`, 'application/json', JSON.stringify(raw, null, 1));
}

const FAMILIES = [
  ['constant_speed', 'u'],
  ['constant_steer', 'delta_deg'],
  ['constant_ay', 'ay'],
];

function csvValue(v) {
  if (v == null) return '';
  if (typeof v === 'string') return /[",\n]/.test(v) ? `"${v.replace(/"/g, '""')}"` : v;
  return String(v);
}

/** Unit of each point column: 'speed' and 'acc' follow the toggles, the rest are the API's. */
const UNITS = {
  u: 'speed', ay: 'acc', ax: 'acc', delta_deg: 'deg', steering_wheel_deg: 'deg', r: 'rad/s', v: 'm/s', beta_deg: 'deg',
  rho: '1/m', radius: 'm', l_over_r: '-', handling_deg: 'deg', omega_h: 'rad/s', delta_omega: 'rad/s', n_x: 'N·m',
  n_d: 'N·m', n_f: 'N·m', alpha1_deg: 'deg', alpha2_deg: 'deg', drive_force: 'N', wheel_lift: '-', residual: '-',
};
/** What each family's line_value is. */
const LINE_VALUE = { constant_speed: 'speed', constant_steer: 'deg', constant_ay: 'acc', limit: 'speed' };

/**
 * One row per point of every line of every entry, then one `limit` row per
 * constant-speed line (its point of largest ã_y, with how the line ended and whether
 * the limit is a lower bound). Speeds and accelerations are in `units` (the toggles'),
 * the rest in the API's units; the second row names each column's unit.
 */
export function linesCsv(entries, units = new Units()) {
  // Converted values rounded off the conversion's noise (12 significant digits).
  const round = (x) => Number.parseFloat(x.toPrecision(12));
  const conv = { speed: (x) => round(units.speed(x)), acc: (x) => round(units.acc(x)) };
  const label = { speed: units.speedLabel(), acc: units.accLabel() };
  let fields = null;
  const rows = [];
  const value = (kind, x) => (conv[kind] && typeof x === 'number' ? conv[kind](x) : x);
  const row = (e, family, lineValue, point, extra) =>
    [e.label, conv.acc(e.ax), family, value(LINE_VALUE[family], lineValue), ...fields.map((f) => value(UNITS[f], point(f))), ...extra].map(csvValue).join(',');
  for (const e of entries) {
    for (const [family, key] of FAMILIES) {
      for (const line of e.map.lines[family]) {
        const cols = line.points;
        if (!fields) fields = Object.keys(cols).filter((k) => k !== 'wheels');
        const n = cols.u.length;
        for (let k = 0; k < n; k++) rows.push(row(e, family, line[key], (f) => cols[f][k], ['', '']));
      }
    }
  }
  for (const e of entries) {
    for (const line of e.map.lines.constant_speed) {
      if (line.limit && fields) rows.push(row(e, 'limit', line.u, (f) => line.limit[f], [line.end, line.limit_is_bound]));
    }
  }
  fields = fields || [];
  const header = ['entry', 'longitudinal_acceleration', 'line', 'line_value', ...fields, 'line_end', 'limit_is_bound'].join(',');
  const unitRow = ['unit', label.acc, '', `${label.speed} (constant_speed and limit) / deg / ${label.acc}`, ...fields.map((f) => label[UNITS[f]] ?? UNITS[f] ?? ''), '', ''].map(csvValue).join(',');
  return `${header}\n${unitRow}\n${rows.join('\n')}\n`;
}

export function downloadCSV(entries, units) {
  download(`gripmap-lines-${stamp()}.csv`, 'text/csv', linesCsv(entries, units));
}

// ---------- telemetry ----------

/** The channels of /v1/kinematics (columnar JSON) as CSV: one row per sample, empty cells for null. */
export function channelsCsv(channels) {
  const fields = Object.keys(channels).filter((k) => Array.isArray(channels[k]));
  const n = fields.length ? channels[fields[0]].length : 0;
  const rows = [fields.join(',')];
  for (let k = 0; k < n; k++) rows.push(fields.map((f) => csvValue(channels[f][k])).join(','));
  return `${rows.join('\n')}\n`;
}

export function downloadChannelsCSV(channels) {
  download(`gripmap-telemetry-${stamp()}.csv`, 'text/csv', channelsCsv(channels));
}

/**
 * A synthetic log to try the Telemetry tab without a file: a figure-eight at 100 Hz for
 * 20 s. The yaw rate has flat tops (a left loop, then a right one, ±2π of heading each),
 * the speed is lowest mid-corner (≈ 22 m/s) and highest between the loops (≈ 38 m/s);
 * a_y ≈ u r, a_x = du/dt, a small slip angle with the yaw rate, a little sensor noise.
 */
export function sampleLogCsv({ hz = 100, seconds = 20 } = {}) {
  let seed = 12345;
  const noise = (amp) => {
    seed = (seed * 1103515245 + 12345) % 2147483648;
    return amp * (seed / 2147483648 - 0.5) * 2;
  };
  const n = Math.round(hz * seconds) + 1;
  const w = (2 * Math.PI) / 10;
  // Peak yaw rate so that each 10 s loop turns by 2π: ∫ tanh(3 sin(π t/10)) dt over a loop ≈ 8.46 s.
  const r0 = (2 * Math.PI) / 8.46;
  const lines = ['t,u,beta_hat_deg,r,ax,ay,delta_deg'];
  for (let k = 0; k < n; k++) {
    const t = k / hz;
    const u = 30 + 8 * Math.cos(w * t);
    const du = -8 * w * Math.sin(w * t);
    const r = r0 * Math.tanh(3 * Math.sin((Math.PI * t) / 10));
    const beta = 0.8 * (r / r0);
    const delta = (180 / Math.PI) * ((3 * r) / u) + 0.4 * (r / r0); // l ρ (l = 3 m) plus a little understeer
    const row = [t, u + noise(0.02), beta + noise(0.03), r + noise(0.003), du + noise(0.05), u * r + noise(0.08), delta];
    lines.push(row.map((x, j) => (j === 0 ? x.toFixed(2) : x.toFixed(4))).join(','));
  }
  return `${lines.join('\n')}\n`;
}
