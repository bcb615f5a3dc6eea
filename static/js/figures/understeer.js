// Understeer: the understeer gradient handling_ay (model.md section 14: ∂(δ − lρ)/∂ã_y
// at constant lρ), in deg/g, the engineer's unit, against ã_y for each speed line
// (left) and against speed at each ã_y level of the grid (right), with the set-up's
// characteristic speed (understeer) or critical speed (oversteer) marked on the right.
// Unstable parts dashed and lighter, as on the MAPs.

import * as U from '../units.js';
import { theme } from '../colors.js';
import { axis, ayLines, draw, drawOrder, layout, levelTexts, markTrace, panels, right, speedColorbar, speedLines, unitAxes, unitNotes } from './common.js';

/** The column the figure draws: handling_ay (rad per m/s²) in deg/g. */
export const COLUMN = 'understeer_deg_g';
export const DEG_PER_G = (180 / Math.PI) * U.G;

const derived = new WeakMap();

/**
 * The entry with the deg/g column added to the points of its constant-speed and
 * constant-ã_y lines: copies (the answer itself is left as the API sent it, for the
 * downloads), the same ones each time, so the figure's caches and Plotly.react see the
 * same arrays on a redraw.
 */
export function prepare(entry) {
  let map = derived.get(entry.map);
  if (!map) {
    const withColumn = (line) => ({
      ...line,
      points: { ...line.points, [COLUMN]: (line.points.handling_ay || []).map((x) => (x == null ? null : x * DEG_PER_G)) },
    });
    const lines = entry.map.lines;
    map = { ...entry.map, lines: { ...lines, constant_speed: lines.constant_speed.map(withColumn), constant_ay: lines.constant_ay.map(withColumn) } };
    derived.set(entry.map, map);
  }
  return { ...entry, map };
}

/**
 * The vertical marks of an entry's characteristic and critical speed (shapes on the
 * right subplot) and their labels, for the speeds up to `upTo` (m/s; the summary line
 * names those beyond); none when the answer has no summary.
 */
export function speedMarks(entry, t, annotate, upTo) {
  const s = entry.map.understeer;
  const shapes = [];
  const annotations = [];
  if (!s) return { shapes, annotations };
  const marks = [
    [s.characteristic_speed, 'characteristic speed', 'dash'],
    [s.critical_speed, 'critical speed', 'dot'],
  ];
  for (const [u, name, dash] of marks) {
    if (u == null || !(u <= upTo)) continue;
    shapes.push({ type: 'line', xref: 'x2', yref: 'y2 domain', x0: u, x1: u, y0: 0, y1: 1, line: { color: t.accent, width: 1.2, dash } });
    if (annotate) {
      annotations.push(...unitNotes('speed', (su) => ({ xref: 'x2', yref: 'y2 domain', x: u, y: 1, yanchor: 'top', xanchor: 'left', showarrow: false, font: { size: 11, color: t.accent }, text: ` ${name} ${su.fmtSpeed(u)}` })));
    }
  }
  return { shapes, annotations };
}

/** The words of the summary line: the characteristic or critical speed, or neither within the search. */
export function summaryWords(entry, units) {
  const s = entry.map.understeer;
  if (!s) return null;
  const words = [];
  if (s.characteristic_speed != null) words.push(`characteristic speed <b>${units.fmtSpeed(s.characteristic_speed)}</b>`);
  if (s.critical_speed != null) words.push(`critical speed <b>${units.fmtSpeed(s.critical_speed)}</b>`);
  if (!words.length) words.push(`no characteristic or critical speed up to ${units.fmtSpeed(s.search[1])}`);
  return words.join(', ');
}

const levelPlaces = new WeakMap();

/**
 * Labels of the ã_y levels at their high-speed end (at the low-speed end, near that
 * speed's limit, the gradient is beyond the axis); see common.js' levelTexts.
 */
function levelLabels(entry) {
  if (!levelPlaces.has(entry.map)) {
    const lines = entry.map.lines.constant_ay.filter((l) => l.points.u.length > 0 && l.points[COLUMN].at(-1) != null);
    levelPlaces.set(entry.map, {
      x: lines.map((l) => l.points.u.at(-1)),
      y: lines.map((l) => l.points[COLUMN].at(-1)),
      levels: lines.map((l) => l.ay),
    });
  }
  return levelTexts(levelPlaces.get(entry.map), { textposition: 'top left' });
}

/**
 * The range of the gradient axes (deg/g): the gradient of every point below 90 % of
 * its line's limit and before it (past the limit, where ã_y falls again, the gradient
 * comes back from minus infinity), with zero. Towards the limit the gradient grows without bound (the
 * handling curve turns vertical: at the limit ã_y and lρ both peak at the same steer),
 * so the lines leave the top of the plot there, as they do in the book's figures.
 */
export function gradientRange(entries) {
  let [lo, hi] = [0, 0];
  for (const e of entries) {
    for (const line of e.map.lines.constant_speed) {
      const top = line.limit ? 0.9 * Math.abs(line.limit.ay) : Infinity;
      const past = line.limit ? Math.abs(line.limit.delta_deg) : Infinity;
      const { ay, delta_deg: delta } = line.points;
      line.points[COLUMN].forEach((g, k) => {
        if (g == null || !Number.isFinite(g) || !(Math.abs(ay[k]) <= top) || !(Math.abs(delta[k]) <= past)) return;
        if (g < lo) lo = g;
        if (g > hi) hi = g;
      });
    }
  }
  const pad = 0.08 * (hi - lo || 1);
  return [lo - (lo < 0 ? pad : 0), hi + pad];
}

export function render(el, { entries, scale, mark, units }) {
  const t = theme();
  const traces = [];
  const shapes = [];
  const annotations = [];
  const hover = 'understeer gradient %{y:.3f} deg/g';
  for (const e of drawOrder(entries).map(prepare)) {
    traces.push(...speedLines(e, scale, 'ay', COLUMN, hover, units));
    traces.push(...ayLines(e, 'u', COLUMN, hover, units).map(right));
    if (e.index === 0) traces.push(...levelLabels(e).map(right));
    const upTo = 1.5 * Math.max(...e.map.lines.constant_speed.map((l) => l.u));
    const marks = speedMarks(e, t, e.index === 0, upTo);
    shapes.push(...marks.shapes);
    annotations.push(...marks.annotations);
  }
  if (mark && Number.isFinite(mark.handling_ay)) {
    const y = mark.handling_ay * DEG_PER_G;
    traces.push(markTrace(mark.ay, y), markTrace(mark.u, y, { xaxis: 'x2', yaxis: 'y2' }));
  }
  const left = traces.filter((tr) => !tr.xaxis && tr.meta?.role !== 'mark');
  const onRight = traces.filter((tr) => tr.xaxis === 'x2' && tr.meta?.role !== 'mark');
  const marked = shapes.map((sh) => sh.x0);
  const range = gradientRange(entries.map(prepare));
  const speeds = onRight.flatMap((tr) => tr.x);
  const p = panels();
  const lay = layout({
    ...unitAxes('x', 'acc', (u) => `lateral acceleration ã<sub>y</sub> (${u.accLabel()})`, left.flatMap((tr) => tr.x), { ...p.x, rangemode: 'tozero' }, { toZero: true }),
    yaxis: axis('understeer gradient (deg/g)', { ...p.y, zeroline: true, range }),
    ...unitAxes('x2', 'speed', (u) => `forward speed u (${u.speedLabel()})`, [...speeds, ...marked], p.x2),
    yaxis2: axis('understeer gradient (deg/g)', { ...p.y2, zeroline: true, range }),
    shapes,
    annotations,
  });
  return draw(el, 'understeer', traces, lay, [speedColorbar(scale, units)]);
}
