// What every figure shares: the themed layout, axes with units, the Plotly config
// (PNG export button), the speed colour bar and the data attached to clickable points.

import { entryDash, steerColor, steerColorscale, theme } from '../colors.js';
import * as U from '../units.js';
import { plotly2d } from './plotly.js';

/** Plotly config of a figure; `name` names its PNG export. */
export function config(name) {
  return {
    responsive: true,
    displaylogo: false,
    scrollZoom: false,
    modeBarButtonsToRemove: ['select2d', 'lasso2d'],
    toImageButtonOptions: { format: 'png', filename: `gripmap-${name}`, scale: 2 },
  };
}

/** An axis titled with its quantity and unit. */
export function axis(title, extra = {}) {
  const t = theme();
  return {
    title: { text: title, standoff: 6, font: { size: 12 } },
    gridcolor: t.grid,
    zerolinecolor: t.line,
    linecolor: t.line,
    tickfont: { size: 11 },
    automargin: true,
    ...extra,
  };
}

/** The base layout: theme colours, tight margins, hover on the nearest point. */
export function layout(extra = {}) {
  const t = theme();
  return {
    paper_bgcolor: t.bg,
    plot_bgcolor: t.bg,
    font: { color: t.fg, size: 12, family: 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif' },
    margin: { l: 56, r: 12, t: 14, b: 44 },
    hovermode: 'closest',
    hoverlabel: { font: { size: 12 } },
    showlegend: false,
    // Keeps zoom and camera across redraws, but not across a change of units.
    uirevision: `${U.units().speed}-${U.units().acc}`,
    ...extra,
  };
}

/**
 * Draws (or redraws in place) a figure. `revision` names the data drawn (result,
 * units, theme, mark): while it stays the same Plotly does not compute the data again,
 * which makes a redraw of the same data cheap; without one every redraw computes it.
 */
export async function draw(el, name, traces, lay, revision = null) {
  const Plotly = await plotly2d();
  el.classList.toggle('empty', traces.length === 0);
  return Plotly.react(el, traces, revision == null ? lay : { ...lay, datarevision: revision }, config(name));
}

/** An invisible trace whose only job is the colour bar of the speeds. */
export function speedColorbar(scale, { x = 1.01, len = 1, y = 0.5 } = {}) {
  const t = theme();
  return {
    type: 'scatter',
    mode: 'markers',
    x: [null],
    y: [null],
    hoverinfo: 'skip',
    meta: { role: 'colorbar' },
    marker: {
      color: [U.speed(scale.lo), U.speed(scale.hi)],
      cmin: U.speed(scale.lo),
      cmax: U.speed(scale.hi),
      colorscale: scale.colorscale(),
      showscale: true,
      size: 0.001,
      colorbar: {
        title: { text: `u (${U.speedLabel()})`, side: 'top', font: { size: 11 } },
        thickness: 9,
        len,
        y,
        x,
        xpad: 4,
        outlinewidth: 0,
        tickfont: { size: 10, color: t.muted },
      },
    },
  };
}

/**
 * Per-point data of a line: display speed, display ã_y, and what a click needs to
 * solve the point again (u in m/s, δ in deg, the entry's index); of the points `keep`
 * (indices) or of all.
 */
export function pointData(points, entry, keep = null) {
  const ks = keep || points.u.map((_, k) => k);
  return ks.map((k) => [U.speed(points.u[k]), U.acc(points.ay[k]), points.u[k], points.delta_deg[k], entry]);
}

/** Points per span a line is drawn with: finer than any screen shows. */
export const RESOLUTION = 2000;

/**
 * Indices of the points of a line (`xs`, `ys`) a screen can tell apart: the first and
 * the last, either side of a gap (null), and each point more than 1/RESOLUTION of the
 * spans `sx`, `sy` away from the last one kept. The points kept are points of the
 * line, so hover and clicks show real values; downloads use every point.
 */
export function thin(xs, ys, sx, sy) {
  const n = xs.length;
  if (n <= 2) return xs.map((_, k) => k);
  const tx = sx / RESOLUTION;
  const ty = sy / RESOLUTION;
  const keep = [0];
  let [lx, ly] = [xs[0], ys[0]];
  for (let k = 1; k < n - 1; k++) {
    const [x, y] = [xs[k], ys[k]];
    const gap = x == null || y == null || xs[k - 1] == null || ys[k - 1] == null || xs[k + 1] == null || ys[k + 1] == null;
    if (gap || lx == null || ly == null || Math.abs(x - lx) > tx || Math.abs(y - ly) > ty) {
      keep.push(k);
      [lx, ly] = [x, y];
    }
  }
  keep.push(n - 1);
  return keep;
}

const spans = new WeakMap();

/** The spans of the quantities `x` and `y` over an entry's constant-speed lines. */
export function spanOf(entry, x, y) {
  let byKey = spans.get(entry.map);
  if (!byKey) spans.set(entry.map, (byKey = new Map()));
  const key = `${x}|${y}`;
  if (!byKey.has(key)) {
    const range = (q) => {
      let [lo, hi] = [Infinity, -Infinity];
      for (const l of entry.map.lines.constant_speed) {
        for (const v of l.points[q]) {
          if (v == null) continue;
          if (v < lo) lo = v;
          if (v > hi) hi = v;
        }
      }
      return hi > lo ? hi - lo : 1;
    };
    byKey.set(key, [range(x), range(y)]);
  }
  return byKey.get(key);
}

/**
 * The drawn part of a line of `entry`: its points `x` against `y`, thinned to screen
 * resolution, with their pointData.
 */
export function lineXY(entry, points, x, y) {
  // The same arrays for the same line and units: Plotly.react then knows the data did
  // not change (it compares arrays by reference) and does not compute it again.
  let byKey = drawn.get(points);
  if (!byKey) drawn.set(points, (byKey = new Map()));
  const key = `${x}|${y}|${entry.index}|${U.units().speed}|${U.units().acc}`;
  if (!byKey.has(key)) {
    const [sx, sy] = spanOf(entry, x, y);
    const keep = thin(points[x], points[y], sx, sy);
    byKey.set(key, { x: keep.map((k) => points[x][k]), y: keep.map((k) => points[y][k]), customdata: pointData(points, entry.index, keep) });
  }
  return byKey.get(key);
}

const drawn = new WeakMap();

/** The line style of an entry (dash per entry) with a colour and width. */
export function lineStyle(entryIndex, color, width) {
  return { color, width, dash: entryDash(entryIndex) };
}

/** Hover lines shared by every MAP point (customdata of pointData). */
export function hoverPoint(label, extra) {
  const sp = `%{customdata[0]:.${U.speedDigits()}f} ${U.speedLabel()}`;
  const ay = `%{customdata[1]:.${U.accDigits()}f} ${U.accLabel()}`;
  return `${extra}<br>u = ${sp}, δ = %{customdata[3]:.2f}°<br>ã<sub>y</sub> = ${ay}<extra>${label}</extra>`;
}

/**
 * The steady state shown in the panel, marked on a figure at (`x`, `y`) of its
 * axes `xaxis`/`yaxis`; none when nothing is shown.
 */
export function markTrace(x, y, axes = {}) {
  const t = theme();
  return {
    type: 'scatter', mode: 'markers', x: [x], y: [y], ...axes, hoverinfo: 'skip',
    marker: { symbol: 'circle-open-dot', size: 15, color: t.fg, line: { width: 2, color: t.fg } },
    meta: { role: 'mark' },
  };
}

/** Entries whose lines a figure draws, the baseline last so it is on top. */
export function drawOrder(entries) {
  return [...entries].reverse();
}

/** Calls `onClick(u, deltaDeg, entryIndex)` when a point carrying pointData is clicked. */
export function onPointClick(el, onClick) {
  if (el.dataset.clickBound) return;
  el.dataset.clickBound = '1';
  el.on('plotly_click', (ev) => {
    const p = ev.points && ev.points[0];
    const cd = p && p.customdata;
    if (Array.isArray(cd) && cd.length >= 5 && Number.isFinite(cd[2]) && Number.isFinite(cd[3])) onClick(cd[2], cd[3], cd[4]);
  });
}

// ---------- trace builders shared by several figures ----------

export function speedLines(entry, scale, x, y, hoverExtra) {
  return entry.map.lines.constant_speed.map((line) => ({
    type: 'scatter',
    mode: 'lines',
    name: `u = ${U.fmtSpeed(line.u)}`,
    ...lineXY(entry, line.points, x, y),
    line: lineStyle(entry.index, scale.color(line.u), 1.6),
    hovertemplate: hoverPoint(entry.label, hoverExtra),
    meta: { role: 'constant_speed', entry: entry.index, u: line.u },
  }));
}

/**
 * The constant-ã_y lines of an entry as one trace (they share their style; one trace
 * instead of one per level draws faster), the lines apart by a null point.
 */
export function ayLines(entry, x, y, hoverExtra) {
  const t = theme();
  const xs = [];
  const ys = [];
  const cd = [];
  for (const line of entry.map.lines.constant_ay) {
    const part = lineXY(entry, line.points, x, y);
    const level = U.fmtAcc(line.ay);
    if (xs.length) {
      xs.push(null);
      ys.push(null);
      cd.push(null);
    }
    xs.push(...part.x);
    ys.push(...part.y);
    for (const c of part.customdata) cd.push([...c, level]);
  }
  return [{
    type: 'scatter',
    mode: 'lines',
    name: `ã_y levels ${entry.label}`,
    x: xs,
    y: ys,
    customdata: cd,
    connectgaps: false,
    line: lineStyle(entry.index, t.ayLine, 1),
    opacity: 0.9,
    hovertemplate: hoverPoint(entry.label, `constant ã<sub>y</sub> = %{customdata[5]}<br>${hoverExtra}`),
    meta: { role: 'constant_ay', entry: entry.index, levels: entry.map.lines.constant_ay.map((l) => l.ay) },
  }];
}

/** Markers at the limits of the constant-speed lines. */
export function limitMarkers(entry, scale, x, y) {
  const lines = entry.map.lines.constant_speed.filter((l) => l.limit);
  const limits = lines.map((l) => l.limit);
  return {
    type: 'scatter',
    mode: 'markers',
    name: `limits ${entry.label}`,
    x: limits.map((p) => p[x]),
    y: limits.map((p) => p[y]),
    customdata: limits.map((p) => [U.speed(p.u), U.acc(p.ay), p.u, p.delta_deg, entry.index]),
    marker: {
      size: 6,
      color: lines.map((l) => scale.color(l.u)),
      symbol: lines.map((l) => (l.limit_is_bound ? 'circle-open' : 'circle')),
      line: { width: 1.2, color: lines.map((l) => scale.color(l.u)) },
    },
    hovertemplate: hoverPoint(entry.label, 'limit of the line (largest ã<sub>y</sub>)'),
    meta: { role: 'limits', entry: entry.index },
  };
}

/**
 * Labels of the constant-ã_y lines at their low-speed end, skipping a label that
 * would sit on one already placed (within 4 % of both axis spans).
 */
export function ayLabels(entry, x, y) {
  const t = theme();
  const lines = entry.map.lines.constant_ay.filter((l) => l.points.u.length > 0);
  const all = entry.map.lines.constant_speed.flatMap((l) => l.points[x].map((v, k) => [v, l.points[y][k]]));
  const span = (k) => Math.max(1e-12, ...all.map((p) => p[k])) - Math.min(0, ...all.map((p) => p[k]));
  const [sx, sy] = [span(0), span(1)];
  const placed = [];
  const labels = [];
  for (const l of lines) {
    const px = l.points[x][0];
    const py = l.points[y][0];
    if (placed.some(([qx, qy]) => Math.abs(px - qx) < 0.04 * sx && Math.abs(py - qy) < 0.04 * sy)) continue;
    placed.push([px, py]);
    labels.push({
      x: px,
      y: py,
      text: U.fmt(U.acc(l.ay), U.units().acc === 'g' ? 2 : 0),
      showarrow: false,
      xanchor: 'left',
      yanchor: 'bottom',
      font: { size: 9, color: t.ayLine },
    });
  }
  return labels;
}

/** Constant-steer lines of an entry, coloured by δ. */
export function steerLines(entry, x, y, hoverExtra) {
  const lines = entry.map.lines.constant_steer;
  const deltas = lines.map((l) => l.delta_deg);
  const lo = Math.min(...deltas);
  const hi = Math.max(...deltas);
  return lines.map((line) => ({
    type: 'scatter',
    mode: 'lines',
    name: `δ = ${line.delta_deg}°`,
    ...lineXY(entry, line.points, x, y),
    line: lineStyle(entry.index, steerColor(line.delta_deg, lo, hi), 1),
    hovertemplate: hoverPoint(entry.label, `constant δ = ${line.delta_deg}°<br>${hoverExtra}`),
    meta: { role: 'constant_steer', entry: entry.index, delta_deg: line.delta_deg },
  }));
}

/** Moves a trace onto the second subplot. */
export const right = (t) => ({ ...t, xaxis: 'x2', yaxis: 'y2' });

/** Puts the display ã_y on x (the API gives it in m/s²). */
export const withAccX = (t) => ({ ...t, x: t.x.map(U.acc) });

/** An invisible trace carrying the colour bar of the steer lines. */
export function steerColorbar(entries, x) {
  const deltas = entries[0].map.lines.constant_steer.map((l) => l.delta_deg);
  if (!deltas.length) return null;
  const t = theme();
  return {
    type: 'scatter', mode: 'markers', x: [null], y: [null], xaxis: 'x2', yaxis: 'y2', hoverinfo: 'skip',
    meta: { role: 'colorbar' },
    marker: {
      color: [Math.min(...deltas), Math.max(...deltas)], colorscale: steerColorscale(), showscale: true, size: 0.001,
      colorbar: { title: { text: 'δ (deg)', side: 'top', font: { size: 11 } }, thickness: 9, x, xpad: 4, outlinewidth: 0, tickfont: { size: 10, color: t.muted } },
    },
  };
}
