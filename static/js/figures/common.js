// What every figure shares: the themed layout, axes with units, the Plotly config
// (PNG export button), the speed colour bar and the data attached to clickable points.

import { entryDash, steerColor, steerColorscale, theme } from '../colors.js';
import * as U from '../units.js';
import { Units } from '../units.js';
import { plotly2d } from './plotly.js';
import { colorBars } from './colorbar.js';
import { hasUnstable, lossPlace, splitStable, valueAt } from './stability.js';

const configs = new Map();

/**
 * Plotly config of a figure; `name` names its PNG export. The same object for the
 * same name: Plotly.react starts the figure anew when its config changes, and the
 * export button's function would be a new one each time.
 */
export function config(name, Plotly = globalThis.Plotly) {
  if (!configs.has(name)) {
    const options = { format: 'png', filename: `gripmap-${name}`, scale: 2 };
    configs.set(name, {
      responsive: true,
      displaylogo: false,
      scrollZoom: false,
      // Plotly's own PNG button would export both sets of ã_y labels (see exportable).
      modeBarButtonsToRemove: ['select2d', 'lasso2d', 'toImage'],
      modeBarButtonsToAdd: [{
        name: 'Download plot as a PNG',
        icon: Plotly.Icons.camera,
        click: (gd) => Plotly.downloadImage(exportable(gd), options),
      }],
    });
  }
  return configs.get(name);
}

/**
 * The figure drawn in `gd` as Plotly's toImage and downloadImage take it: the data
 * without the ã_y labels of the unit not shown (the page hides them by CSS, see
 * levelTexts), copies that Plotly may write into.
 */
export function exportable(gd) {
  const shown = otherChosen('acc') ? 'g' : 'ms2';
  return {
    data: gd.data.filter((t) => t.meta?.role !== 'ay_labels' || t.meta.unit === shown).map((t) => ({ ...t })),
    layout: exportedAxes(structuredClone(gd.layout), gd.layout),
  };
}

/** Room around the plot area: tick labels and titles at left and below, a colour bar at right. */
export const MARGIN = Object.freeze({ l: 62, r: 74, t: 14, b: 44 });

/** An axis titled with its quantity and unit. */
export function axis(title, extra = {}) {
  const t = theme();
  return {
    title: { text: title, standoff: 6, font: { size: 12 } },
    gridcolor: t.grid,
    zerolinecolor: t.line,
    linecolor: t.line,
    tickfont: { size: 11 },
    // Fixed margins (MARGIN): with automargin Plotly draws, measures the labels and
    // draws again, and a change of units (other tick labels) redraws everything.
    automargin: false,
    ...extra,
  };
}

/**
 * The base layout: theme colours, tight margins, hover on the nearest point; keeps
 * zoom and camera across redraws (`uirevision`; `units.key` when the axes show a
 * quantity in a display unit, so a change of units resets their zoom).
 */
export function layout(extra = {}, uirevision = 'map') {
  const t = theme();
  return {
    paper_bgcolor: t.bg,
    plot_bgcolor: t.bg,
    font: { color: t.fg, size: 12, family: 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif' },
    margin: MARGIN,
    hovermode: 'closest',
    hoverlabel: { font: { size: 12 } },
    showlegend: false,
    uirevision,
    ...extra,
  };
}

/**
 * Draws (or redraws in place) a figure. Plotly.react compares the data arrays by
 * reference: the builders answer the same arrays for the same result (lineXY and its
 * kind cache them), so a redraw after a change of units or theme, which leaves the
 * data alone, skips computing it again. A redraw that changes nothing drawn, only
 * hover texts (a change of units on a figure whose axes do not show that unit: the
 * ã_y labels are both drawn, the page's CSS shows one, see levelTexts), draws its
 * colour bars at once and leaves Plotly's work, as long as drawing the figure, to
 * the browser's next idle moment (`settle` runs it at once).
 */
export async function draw(el, name, traces, lay, bars = []) {
  const call = {};
  calls.set(el, call);
  const Plotly = await plotly2d();
  el.classList.toggle('empty', traces.length === 0);
  // A trace without a uid takes the one of the trace drawn before at its place: the
  // ã_y labels' own (levelTexts) would then be another's, and Plotly give them others.
  traces.forEach((t, k) => { t.uid ??= `t${k}`; });
  // A figure not drawn with its pairs of unit axes yet (unitAxes) is drawn first in the
  // chosen units only, and with the pairs at the next idle moment: the twins' labels
  // cost the first screen about 45 ms of measuring and drawing.
  const pairs = twinsIn(lay);
  if (pairs.length && !el._fullLayout?.[axisKey(pairs[0].twin)]) {
    const [paired, full] = [[...traces], lay];
    const upgrade = () => {
      if (calls.get(el) !== call) { // a newer draw took over
        upgrades.delete(upgrade);
        return null;
      }
      if (!visible(el)) { // not while another tab hides it (see react): later
        setTimeout(() => idle().then(upgrade), 1000);
        return null;
      }
      upgrades.delete(upgrade);
      return withPairs(el, name, paired, full, bars, Plotly);
    };
    upgrades.add(upgrade);
    unitCss(el, {});
    const drawn = await react(el, name, traces, oneUnit(lay), bars, Plotly);
    idle().then(upgrade);
    return drawn;
  }
  return withPairs(el, name, traces, lay, bars, Plotly);
}

/** Draws a figure with its pairs of unit axes, if it has any (see draw). */
function withPairs(el, name, traces, lay, bars, Plotly) {
  if (traces.length) traces.push(...twinTraces(lay, traces));
  unitCss(el, lay);
  return react(el, name, traces, lay, bars, Plotly);
}

/** Each figure's latest draw() call (a pending upgrade of an earlier one does nothing). */
const calls = new WeakMap();
/** The figures' redraws with their unit axes paired that wait for an idle moment. */
const upgrades = new Set();

/** Whether `el` is shown (not in a hidden tab; checkVisibility needs the styles only, not the page laid out). */
export const visible = (el) => (el.checkVisibility ? el.checkVisibility() : el.getBoundingClientRect().width > 0);

/**
 * `lay` with each pair of unit axes (unitAxes) as one axis in the unit chosen, and of
 * its notes in two units (unitNotes) the chosen one's only.
 */
function oneUnit(lay) {
  const one = { ...lay };
  for (const { kind, id, twin } of twinsIn(lay)) {
    const [main, over] = [lay[axisKey(id)], lay[axisKey(twin)]];
    delete one[axisKey(twin)];
    if (otherChosen(kind)) one[axisKey(id)] = { ...main, title: over.title, tickvals: over.tickvals, ticktext: over.ticktext };
  }
  return withoutHiddenNotes(one, lay);
}

/** Draws the traces and layout of draw() (after its choice of axes): see draw. */
async function react(el, name, traces, lay, bars, Plotly) {
  keepSameArrays(el.data, traces);
  // The layout too: Plotly compares tick arrays by reference (new ones, equal in
  // value, draw the axes again). Plotly writes the ranges it found into the layout
  // it was given, so the old one has members the new lacks and is never taken whole.
  if (el.layout) reuse(el.layout, lay);
  lay.datarevision = dataRevision(el, traces, lay);
  const job = async () => {
    if (waiting.get(el) !== job) { // a newer draw took over
      pending.delete(job);
      return el;
    }
    // Not while another tab hides it (Plotly would lay it out at a default size): later.
    if (pending.has(job) && !visible(el)) {
      setTimeout(() => idle().then(job), 1000);
      return el;
    }
    pending.delete(job);
    waiting.delete(el);
    const started = performance.now();
    const drawn = await Plotly.react(el, traces, lay, config(name, Plotly));
    performance.measure(`react ${el.id}`, { start: started, end: performance.now() });
    return drawn;
  };
  waiting.set(el, job);
  const later = el._fullLayout && hoverOnly(el, traces, lay);
  if (later) {
    pending.add(job);
    idle().then(job);
  }
  const drawn = later ? el : await job();
  colorBars(el, bars.filter(Boolean), theme(), MARGIN);
  return drawn;
}

/** Each figure's latest draw (a later one makes an earlier one that waits do nothing). */
const waiting = new WeakMap();
/** The draws that wait for an idle moment. */
const pending = new Set();

/**
 * Once the frame that shows this draw's other figures is painted (a task queued from a
 * frame's callback runs after its paint), in the browser's next idle moment.
 */
const idle = () => new Promise((resolve) => {
  requestAnimationFrame(() => setTimeout(() => {
    if (window.requestIdleCallback) requestIdleCallback(() => resolve(), { timeout: 500 });
    else setTimeout(resolve, 50);
  }, 0));
});

/**
 * Runs the draws that wait for an idle moment now, the figures' first with their unit
 * axes paired included (before a download of figures, in tests).
 */
export async function settle() {
  await Promise.all([...upgrades].map((upgrade) => upgrade()));
  return Promise.all([...pending].map((job) => job()));
}

/** Whether `neu`'s members are `old`'s (the same objects, or objects whose members are), except `ignore`. */
function covered(old, neu, ignore = null) {
  for (const [k, v] of Object.entries(neu)) {
    if (k === ignore || v === old[k]) continue;
    const before = old[k];
    if (v === null || before == null || typeof v !== 'object' || typeof before !== 'object' || Array.isArray(v) || !covered(before, v)) return false;
  }
  return true;
}

/**
 * Whether `traces` and `lay`, after keepSameArrays and reuse, differ from what `el`
 * shows only in the traces' hover texts: the same traces, each member the same but
 * `hovertemplate`, and a layout of the same members (Plotly's own additions aside).
 */
function hoverOnly(el, traces, lay) {
  const old = el.data;
  if (!Array.isArray(old) || old.length !== traces.length) return false;
  for (let k = 0; k < traces.length; k++) {
    const [t, o] = [traces[k], old[k]];
    if (!covered(o, t, 'hovertemplate')) return false;
    // Nothing taken away (Plotly adds uid to each trace it is given).
    for (const key of Object.keys(o)) if (key !== 'uid' && !(key in t)) return false;
  }
  return covered(el.layout, lay);
}

const drawnArrays = new WeakMap();
const revisions = new WeakMap();

/** The arrays a trace holds (x, y, customdata, marker.color, ...), in a fixed order. */
function arraysOf(value, into, depth = 0) {
  for (const v of Object.values(value)) {
    if (Array.isArray(v)) into.push(v);
    else if (v !== null && typeof v === 'object' && depth < 3) arraysOf(v, into, depth + 1);
  }
  return into;
}

/**
 * The figure's `layout.datarevision`: the same number while its traces hold the same
 * arrays (after keepSameArrays), a new one when any array is new. Without a
 * datarevision Plotly.react takes every new array as new data, the layout's tick
 * arrays included: a change of units (new ticks, the same data) made it compute the
 * whole figure again (100–200 ms for the handling curves' 46 traces). With one, it
 * compares arrays only through the revision; a layout's new tick arrays then redraw
 * the axes only together with another change of that axis (its title, which names the
 * unit), so ticks that change alone, the title unchanged, take a new revision too.
 */
function dataRevision(el, traces, lay) {
  const arrays = traces.flatMap((t) => arraysOf(t, []));
  const before = drawnArrays.get(el);
  drawnArrays.set(el, arrays);
  const sameData = before !== undefined && before.length === arrays.length && arrays.every((a, k) => a === before[k]);
  const old = el.layout || {};
  const ticksAlone = Object.keys(lay).some((k) => /^[xy]axis\d*$/.test(k) && old[k]
    && (lay[k].tickvals !== old[k].tickvals || lay[k].ticktext !== old[k].ticktext)
    && lay[k].title?.text === old[k].title?.text);
  const revision = (revisions.get(el) ?? 0) + (sameData && !ticksAlone ? 0 : 1);
  revisions.set(el, revision);
  return revision;
}

/** Whether two arrays (of numbers, strings, or arrays of them) hold the same values. */
function sameValues(a, b) {
  if (a === b) return true;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  for (let k = 0; k < a.length; k++) {
    const [x, y] = [a[k], b[k]];
    if (x === y) continue;
    if (Array.isArray(x) && Array.isArray(y) && x.length === y.length && x.every((v, j) => v === y[j])) continue;
    return false;
  }
  return true;
}

/** Whether the arrays `old` and `neu` hold objects (a layout's annotations, shapes) each of the same members (see reuse). */
function sameObjects(old, neu) {
  if (!Array.isArray(old) || old.length !== neu.length) return false;
  return neu.every((v, k) => v !== null && typeof v === 'object' && !Array.isArray(v) && old[k] !== null && typeof old[k] === 'object' && reuse(old[k], v));
}

/**
 * In `neu` (an object), each member equal in value to `old`'s member of the same name
 * replaced by `old`'s: arrays of the same values or of objects of the same members,
 * and objects (a trace's `line`, `marker`, `meta`, ...) whose members are all the same. Answers whether every member
 * of `neu` is now `old`'s (and `old` has no other), so the caller can take `old` whole.
 */
function reuse(old, neu) {
  let same = Object.keys(old).length === Object.keys(neu).length;
  for (const [k, v] of Object.entries(neu)) {
    const before = old[k];
    if (v === before) continue;
    if (before != null && typeof v === 'object' && v !== null) {
      if (Array.isArray(v)) {
        if (sameValues(v, before) || sameObjects(before, v)) {
          neu[k] = before;
          continue;
        }
      } else if (typeof before === 'object' && !Array.isArray(before) && reuse(before, v)) {
        neu[k] = before;
        continue;
      }
    }
    same = false;
  }
  return same;
}

/**
 * Hands the arrays and objects of the traces drawn before (`old`) to the new `traces`
 * where they hold the same values: Plotly.react compares them by reference, and a new
 * `meta` or `line` object, even one equal in value, makes it draw the trace again; so
 * it sees unchanged what is unchanged (a change of units changes hover texts, names
 * and ticks only), and does not compute or draw it again.
 */
export function keepSameArrays(old, traces) {
  if (!Array.isArray(old) || old.length !== traces.length) return;
  traces.forEach((t, k) => reuse(old[k], t));
}

const labelText = new WeakMap();

/** The same array of label texts for the same values and units (see draw). */
export function cachedText(values, digits, units) {
  let byKey = labelText.get(values);
  if (!byKey) labelText.set(values, (byKey = new Map()));
  const key = `${units.key}|${digits}`;
  if (!byKey.has(key)) byKey.set(key, values.map((a) => U.fmt(units.acc(a), digits)));
  return byKey.get(key);
}

/**
 * Nice tick positions over [lo, hi] in display units (about `count` of them), as
 * `{tickvals, ticktext}` at their SI positions: an axis (or colour bar) drawn in SI
 * shows display units without its data changing.
 */
export function ticksIn(lo, hi, factor, digits = null, count = 6) {
  const [a, b] = [lo * factor, hi * factor];
  const span = b - a || Math.abs(a) || 1;
  const raw = span / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((m) => m >= raw) || 10 * mag;
  const decimals = digits ?? Math.max(0, -Math.floor(Math.log10(step) + 1e-9) + (step / mag === 2.5 ? 1 : 0));
  const tickvals = [];
  const ticktext = [];
  for (let v = Math.ceil(a / step - 1e-9) * step; v <= b + step * 1e-9; v += step) {
    tickvals.push(v / factor);
    ticktext.push(U.fmt(v, decimals));
  }
  return { tickvals, ticktext, tickmode: 'array' };
}

/**
 * The colour bar of the speeds (drawn by colorbar.js beside the figure, not by Plotly:
 * a Plotly colour bar whose ticks change, as they do with the units, makes Plotly
 * compute and draw the whole figure again); `y`, `len`: its place, as a share of the
 * plot's height from the bottom.
 */
export function speedColorbar(scale, units, { len = 1, y = 0 } = {}) {
  const ticks = ticksIn(scale.lo, scale.hi, units.speedFactor, null, 5);
  const at = (v) => scale.t(v);
  return {
    title: `u (${units.speedLabel()})`,
    stops: scale.colorscale(),
    ticks: ticks.tickvals.map((v, k) => [at(v), ticks.ticktext[k]]),
    y,
    len,
  };
}

/**
 * Per-point data of a line, the same in every unit (so a change of units leaves the
 * data as it is): what a click needs to solve the point again (u in m/s, δ in deg,
 * the entry's index), then u in km/h, ã_y in m/s² and in g for the hover text
 * (CD_SPEED and CD_ACC pick the unit's); of the points `keep` (indices) or of all.
 */
export function pointData(points, entry, keep = null) {
  const ks = keep || points.u.map((_, k) => k);
  return ks.map((k) => pointDatum(points.u[k], points.delta_deg[k], entry, points.ay[k]));
}

export function pointDatum(u, deltaDeg, entry, ay) {
  return [u, deltaDeg, entry, u == null ? null : u * 3.6, ay, ay == null ? null : ay / U.G];
}

/** customdata indices of the display speed and ã_y in `units`. */
export const CD_SPEED = (units) => (units.speedUnit === 'kmh' ? 3 : 0);
export const CD_ACC = (units) => (units.accUnit === 'g' ? 5 : 4);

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
  const key = `${x}|${y}|${entry.index}`;
  if (!byKey.has(key)) {
    const [sx, sy] = spanOf(entry, x, y);
    const keep = thin(points[x], points[y], sx, sy);
    byKey.set(key, { x: keep.map((k) => points[x][k]), y: keep.map((k) => points[y][k]), customdata: pointData(points, entry.index, keep) });
  }
  return byKey.get(key);
}

const drawn = new WeakMap();

/**
 * The drawn parts of a line with unstable points (see lineXY): `stable` and
 * `unstable`, each `{x, y, customdata}` with null between pieces; the segment where
 * the line loses stability (`loss`, its stability_loss, or null) is split at the loss.
 * The same arrays each time.
 */
export function lineParts(entry, points, x, y, loss = null) {
  let byKey = drawn.get(points);
  if (!byKey) drawn.set(points, (byKey = new Map()));
  const key = `${x}|${y}|${entry.index}|parts`;
  if (!byKey.has(key)) {
    const [sx, sy] = spanOf(entry, x, y);
    const keep = thin(points[x], points[y], sx, sy);
    const split = splitStable(keep, points.stable, points.delta_deg, loss?.delta_deg ?? null);
    const datum = (item) => {
      if (item == null) return null;
      if (typeof item === 'number') return pointDatum(points.u[item], points.delta_deg[item], entry.index, points.ay[item]);
      return pointDatum(points.u[item.a], valueAt(points, 'delta_deg', item, loss), entry.index, valueAt(points, 'ay', item, loss));
    };
    const part = (items) => ({
      x: items.map((it) => valueAt(points, x, it, loss)),
      y: items.map((it) => valueAt(points, y, it, loss)),
      customdata: items.map(datum),
    });
    byKey.set(key, { stable: part(split.stable), unstable: part(split.unstable) });
  }
  return byKey.get(key);
}

/** How the unstable parts of a line are drawn: dashed and lighter. */
export const UNSTABLE = Object.freeze({ dash: 'dash', opacity: 0.5 });

/** Hover words of a point on an unstable part. */
const UNSTABLE_WORDS = '<b>unstable</b>: the car cannot hold this turn';

/**
 * A line as traces: one as before when every point is stable (or unknown); else its
 * stable part and its unstable part (dashed, lighter, role `unstable`), so only the
 * lines with unstable points cost a second trace.
 */
function lineTraces(entry, points, x, y, loss, base, hover, meta) {
  if (!hasUnstable(points.stable)) {
    return [{ ...base, ...lineXY(entry, points, x, y), hovertemplate: hover(''), meta }];
  }
  const parts = lineParts(entry, points, x, y, loss);
  return [
    { ...base, ...parts.stable, connectgaps: false, hovertemplate: hover(''), meta },
    {
      ...base,
      name: `${base.name} unstable`,
      ...parts.unstable,
      connectgaps: false,
      line: { ...base.line, dash: UNSTABLE.dash },
      opacity: UNSTABLE.opacity,
      hovertemplate: hover(`${UNSTABLE_WORDS}<br>`),
      meta: { ...meta, role: 'unstable', of: meta.role },
    },
  ];
}

/** The line style of an entry (dash per entry) with a colour and width. */
export function lineStyle(entryIndex, color, width) {
  return { color, width, dash: entryDash(entryIndex) };
}

/** Hover lines shared by every MAP point (customdata of pointData). */
export function hoverPoint(label, extra, units) {
  const sp = `%{customdata[${CD_SPEED(units)}]:.${units.speedDigits()}f} ${units.speedLabel()}`;
  const ay = `%{customdata[${CD_ACC(units)}]:.${units.accDigits()}f} ${units.accLabel()}`;
  return `${extra}<br>u = ${sp}, δ = %{customdata[1]:.2f}°<br>ã<sub>y</sub> = ${ay}<extra>${label}</extra>`;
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
    if (Array.isArray(cd) && cd.length >= 3 && Number.isFinite(cd[0]) && Number.isFinite(cd[1])) onClick(cd[0], cd[1], cd[2]);
  });
}

// ---------- trace builders shared by several figures ----------

export function speedLines(entry, scale, x, y, hoverExtra, units) {
  return entry.map.lines.constant_speed.flatMap((line) => lineTraces(
    entry, line.points, x, y, line.stability_loss,
    {
      type: 'scatter',
      mode: 'lines',
      name: `u = ${line.u} m/s`, // the same in every unit (a new name redraws the trace)
      line: lineStyle(entry.index, scale.color(line.u), 1.6),
    },
    (words) => hoverPoint(entry.label, `${words}${hoverExtra}`, units),
    { role: 'constant_speed', entry: entry.index, u: line.u },
  ));
}

const lossData = new WeakMap();

/**
 * Markers where the constant-speed lines of an entry lose stability (their
 * stability_loss, on the line between its last stable and first unstable point); null
 * when no line does.
 */
export function lossMarkers(entry, scale, x, y, units) {
  let byKey = lossData.get(entry.map);
  if (!byKey) lossData.set(entry.map, (byKey = new Map()));
  const key = `${x}|${y}|${entry.index}`;
  if (!byKey.has(key)) {
    const d = { x: [], y: [], customdata: [], colors: [] };
    for (const line of entry.map.lines.constant_speed) {
      const loss = line.stability_loss;
      const place = loss && lossPlace(line.points.delta_deg, loss.delta_deg, line.points.stable || []);
      if (!place) continue;
      d.x.push(valueAt(line.points, x, place, loss));
      d.y.push(valueAt(line.points, y, place, loss));
      const kind = loss.kind === 'oscillatory' ? 'oscillatory (a growing oscillation)' : 'real (the car drifts off, no oscillation)';
      d.customdata.push([...pointDatum(line.u, loss.delta_deg, entry.index, loss.ay), kind]);
      d.colors.push(scale.color(line.u));
    }
    byKey.set(key, d.x.length ? d : null);
  }
  const d = byKey.get(key);
  if (!d) return null;
  const sp = `%{customdata[${CD_SPEED(units)}]:.${units.speedDigits()}f} ${units.speedLabel()}`;
  const ay = `%{customdata[${CD_ACC(units)}]:.${units.accDigits()}f} ${units.accLabel()}`;
  return {
    type: 'scatter',
    mode: 'markers',
    name: `stability lost ${entry.label}`,
    x: d.x,
    y: d.y,
    customdata: d.customdata,
    marker: { size: 11, symbol: 'diamond-open', color: d.colors, line: { width: 1.8, color: d.colors } },
    hovertemplate: `stability lost at δ = %{customdata[1]:.3f}°, ã<sub>y</sub> = ${ay}<br>u = ${sp}, %{customdata[6]}<extra>${entry.label}</extra>`,
    meta: { role: 'stability_loss', entry: entry.index },
  };
}

const merged = new WeakMap();

/** The constant-ã_y lines of an entry, `x` against `y`, in one set of arrays (null between lines); the same arrays each time. */
function ayLinesXY(entry, x, y) {
  let byKey = merged.get(entry.map);
  if (!byKey) merged.set(entry.map, (byKey = new Map()));
  const key = `${x}|${y}|${entry.index}`;
  if (!byKey.has(key)) {
    const xs = [];
    const ys = [];
    const cd = [];
    const levels = [new Units({ acc: 'ms2' }), new Units({ acc: 'g' })];
    for (const line of entry.map.lines.constant_ay) {
      const part = lineXY(entry, line.points, x, y);
      const words = levels.map((u) => u.fmtAcc(line.ay));
      if (xs.length) {
        xs.push(null);
        ys.push(null);
        cd.push(null);
      }
      xs.push(...part.x);
      ys.push(...part.y);
      for (const c of part.customdata) cd.push([...c, ...words]);
    }
    byKey.set(key, { x: xs, y: ys, customdata: cd });
  }
  return byKey.get(key);
}

/**
 * The constant-ã_y lines of an entry as one trace (they share their style; one trace
 * instead of one per level draws faster), the lines apart by a null point.
 */
export function ayLines(entry, x, y, hoverExtra, units) {
  const t = theme();
  const level = `%{customdata[${units.accUnit === 'g' ? 7 : 6}]}`;
  return [{
    type: 'scatter',
    mode: 'lines',
    name: `ã_y levels ${entry.label}`,
    ...ayLinesXY(entry, x, y),
    connectgaps: false,
    line: lineStyle(entry.index, t.ayLine, 1),
    opacity: 0.9,
    hovertemplate: hoverPoint(entry.label, `constant ã<sub>y</sub> = ${level}<br>${hoverExtra}`, units),
    meta: { role: 'constant_ay', entry: entry.index, levels: entry.map.lines.constant_ay.map((l) => l.ay) },
  }];
}

const limitData = new WeakMap();

/** Markers at the limits of the constant-speed lines. */
export function limitMarkers(entry, scale, x, y, units) {
  let byKey = limitData.get(entry.map);
  if (!byKey) limitData.set(entry.map, (byKey = new Map()));
  const key = `${x}|${y}|${entry.index}`;
  if (!byKey.has(key)) {
    const lines = entry.map.lines.constant_speed.filter((l) => l.limit);
    const limits = lines.map((l) => l.limit);
    byKey.set(key, {
      x: limits.map((p) => p[x]),
      y: limits.map((p) => p[y]),
      customdata: limits.map((p) => pointDatum(p.u, p.delta_deg, entry.index, p.ay)),
      colors: lines.map((l) => scale.color(l.u)),
      symbols: lines.map((l) => (l.limit_is_bound ? 'circle-open' : 'circle')),
    });
  }
  const d = byKey.get(key);
  return {
    type: 'scatter',
    mode: 'markers',
    name: `limits ${entry.label}`,
    x: d.x,
    y: d.y,
    customdata: d.customdata,
    marker: { size: 6, color: d.colors, symbol: d.symbols, line: { width: 1.2, color: d.colors } },
    hovertemplate: hoverPoint(entry.label, 'limit of the line (largest ã<sub>y</sub>)', units),
    meta: { role: 'limits', entry: entry.index },
  };
}

const labelPlaces = new WeakMap();

/**
 * Labels of the constant-ã_y lines at their low-speed end, skipping a label that
 * would sit on one already placed (within 4 % of both axis spans): text traces (not
 * annotations, whose change of text redraws the whole figure). Two of them, the
 * levels in m/s² and in g, of which the page shows one (see levelTexts).
 */
export function ayLabels(entry, x, y) {
  let byKey = labelPlaces.get(entry.map);
  if (!byKey) labelPlaces.set(entry.map, (byKey = new Map()));
  const key = `${x}|${y}`;
  if (!byKey.has(key)) {
    const lines = entry.map.lines.constant_ay.filter((l) => l.points.u.length > 0);
    const [sx, sy] = spanOf(entry, x, y);
    const placed = [];
    const levels = [];
    for (const l of lines) {
      const px = l.points[x][0];
      const py = l.points[y][0];
      if (placed.some(([qx, qy]) => Math.abs(px - qx) < 0.04 * sx && Math.abs(py - qy) < 0.04 * sy)) continue;
      placed.push([px, py]);
      levels.push(l.ay);
    }
    byKey.set(key, { x: placed.map((p) => p[0]), y: placed.map((p) => p[1]), levels });
  }
  return levelTexts(byKey.get(key), { textposition: 'top right', cliponaxis: false });
}

/**
 * Labels of ã_y levels at (`x`, `y`) (the same arrays each time, see cachedText): two
 * text traces, in m/s² and in g, both drawn, the page's CSS showing the one of the
 * chosen unit, so that a change of units changes nothing Plotly draws (a new text has
 * it compute the figure again, a new colour restyle every trace); exports leave the
 * other out (exportable). `extra`: their place (textposition, cliponaxis).
 */
export function levelTexts({ x, y, levels }, extra) {
  const t = theme();
  return ['ms2', 'g'].map((acc) => ({
    type: 'scatter',
    mode: 'text',
    x,
    y,
    text: cachedText(levels, acc === 'g' ? 2 : 0, new Units({ acc })),
    textfont: { size: 9, color: t.ayLine },
    hoverinfo: 'skip',
    ...extra,
    // Plotly names the trace's group `trace<uid>`: the page's CSS shows the group of
    // the unit chosen (html[data-acc]) and hides the other.
    uid: `ay-labels-${acc}`,
    meta: { role: 'ay_labels', unit: acc },
  }));
}

/** Constant-steer lines of an entry, coloured by δ. */
export function steerLines(entry, x, y, hoverExtra, units) {
  const lines = entry.map.lines.constant_steer;
  const deltas = lines.map((l) => l.delta_deg);
  const lo = Math.min(...deltas);
  const hi = Math.max(...deltas);
  return lines.flatMap((line) => lineTraces(
    entry, line.points, x, y, null,
    {
      type: 'scatter',
      mode: 'lines',
      name: `δ = ${line.delta_deg}°`,
      line: lineStyle(entry.index, steerColor(line.delta_deg, lo, hi), 1),
    },
    (words) => hoverPoint(entry.label, `${words}constant δ = ${line.delta_deg}°<br>${hoverExtra}`, units),
    { role: 'constant_steer', entry: entry.index, delta_deg: line.delta_deg },
  ));
}

/** Moves a trace onto the second subplot. */
export const right = (t) => ({ ...t, xaxis: 'x2', yaxis: 'y2' });

/**
 * Screens on which a figure of two subplots puts the second below the first (side by
 * side, each would be too narrow to read, and one's axis title runs into the other's);
 * the CSS makes those figures taller there (`.plot.two-panel`).
 */
export const STACKED = '(max-width: 699px)';

/**
 * The axes' places of a figure of two subplots: side by side, or (on a narrow screen,
 * STACKED) the first above the second, each the full width; merged into the axes of
 * `x`, `y` (first) and `x2`, `y2` (second). `bar(k)`: the `{y, len}` of a colour bar
 * beside subplot k (0 the first), or beside both when stacked is false and k is null.
 */
export function panels(split = [0.46, 0.54]) {
  if (window.matchMedia(STACKED).matches) {
    return {
      stacked: true,
      x: { domain: [0, 1], anchor: 'y' },
      y: { domain: [0.6, 1], anchor: 'x' },
      x2: { domain: [0, 1], anchor: 'y2' },
      y2: { domain: [0, 0.4], anchor: 'x2' },
      bar: (k) => (k === 1 ? { y: 0, len: 0.4 } : { y: 0.6, len: 0.4 }),
    };
  }
  return {
    stacked: false,
    x: { domain: [0, split[0]] },
    y: {},
    x2: { domain: [split[1], 1] },
    y2: { anchor: 'x2' },
    bar: () => ({ y: 0, len: 1 }),
  };
}

/** The colour bar of the steer lines (see speedColorbar). */
export function steerColorbar(entries, { len = 1, y = 0 } = {}) {
  const deltas = entries[0].map.lines.constant_steer.map((l) => l.delta_deg);
  if (!deltas.length) return null;
  const [lo, hi] = [Math.min(...deltas), Math.max(...deltas)];
  const ticks = ticksIn(lo, hi, 1, null, 4);
  return {
    title: 'δ (deg)',
    stops: steerColorscale(),
    ticks: ticks.tickvals.map((v, k) => [hi > lo ? (v - lo) / (hi - lo) : 0.5, ticks.ticktext[k]]),
    y,
    len,
  };
}

/**
 * The two units of each quantity the toggles choose, SI first; `attr`: the `<html>`
 * data attribute that names the chosen one (main.js), `other`: its value for the non-SI unit.
 */
const UNIT_CHOICES = Object.freeze({
  speed: { attr: 'speed', other: 'kmh', units: [new Units({ speed: 'ms' }), new Units({ speed: 'kmh' })], factor: (u) => u.speedFactor },
  acc: { attr: 'acc', other: 'g', units: [new Units({ acc: 'ms2' }), new Units({ acc: 'g' })], factor: (u) => u.accFactor },
});

/** Whether the toggles chose the non-SI unit of `kind` ('speed' or 'acc'). */
const otherChosen = (kind) => document.documentElement.dataset[UNIT_CHOICES[kind].attr] === UNIT_CHOICES[kind].other;

/** The CSS attribute selector of `<html>` when the non-SI unit of `kind` is chosen (see unitCss). */
const otherSelector = (kind) => `[data-${UNIT_CHOICES[kind].attr}="${UNIT_CHOICES[kind].other}"]`;

/** The id of the twin of axis `id` (see unitAxes): 'x' → 'x11', 'y2' → 'y12'. */
const twinOf = (id) => `${id[0]}${Number(id.slice(1) || 1) + 10}`;
/** The layout member of axis `id`: 'x' → 'xaxis', 'y2' → 'yaxis2'. */
const axisKey = (id) => `${id[0]}axis${id.slice(1)}`;

/** The twins unitAxes made, by their layout object: `{kind, id, twin}`. */
const twins = new WeakMap();

/**
 * The axis `id` ('x', 'y2', ...) of a quantity whose unit the toggles choose (`kind`:
 * 'speed' or 'acc'), as two axes: in SI, and overlaid on it with the same range (its
 * `matches`) in the other unit (id twinOf(id)). Plotly draws both; the page's CSS shows
 * the chosen one's title, tick labels and grid (unitCss, from `<html data-speed
 * data-acc>`). So a change of units changes nothing in the layout and Plotly draws
 * nothing again (a new axis title or ticks had it run its defaults over every trace and
 * redraw the axes: about 100 ms for the handling curves' 46 traces), and a zoom stays.
 * `title(units)`: the title in `units`; `values`: the SI data the ticks span; `extra`:
 * the axis' other members (domain, anchor, rangemode); `ticks`: unitTicks' options.
 * Answers both layout members, to spread into the layout.
 */
export function unitAxes(id, kind, title, values, extra = {}, ticks = {}) {
  const { units: [si, other], factor } = UNIT_CHOICES[kind];
  const twin = twinOf(id);
  const { domain, ...placed } = extra; // an overlaying axis takes the domain of the one it overlays
  const over = axis(title(other), { ...placed, ...unitTicks(values, factor(other), ticks), overlaying: id, matches: id, zeroline: false });
  const members = {
    [axisKey(id)]: axis(title(si), { ...extra, ...unitTicks(values, factor(si), ticks) }),
    [axisKey(twin)]: over,
  };
  twins.set(over, { kind, id, twin });
  return members;
}

/** The twins (see unitAxes) of layout `lay`. */
const twinsIn = (lay) => Object.values(lay).map((v) => v !== null && typeof v === 'object' && twins.get(v)).filter(Boolean);

/** No data: the axis of a trace without points is drawn, its twin's ticks kept apart. */
const NO_POINTS = Object.freeze([]);

/**
 * An empty trace on each twin axis of `lay` (Plotly draws an axis that no trace uses
 * only if it overlays none), paired with the axis that the traces of its SI axis use.
 */
function twinTraces(lay, traces) {
  return twinsIn(lay).map(({ id, twin }) => {
    const letter = id[0];
    const other = letter === 'x' ? 'y' : 'x';
    const user = traces.find((t) => (t[`${letter}axis`] || letter) === id);
    const counter = user?.[`${other}axis`] || lay[axisKey(id)]?.anchor || other;
    return {
      type: 'scatter', mode: 'markers', x: NO_POINTS, y: NO_POINTS,
      [`${letter}axis`]: twin, [`${other}axis`]: counter,
      hoverinfo: 'skip', showlegend: false, uid: `unit-axis-${twin}`, meta: { role: 'unit_axis' },
    };
  });
}

/** The annotations unitNotes made, by their object: `{kind, si}` (whether in SI). */
const notes = new WeakMap();

/**
 * An annotation that says a speed or an ã_y, as two: `make(units)` in SI and in the
 * other unit, both drawn, the CSS showing the chosen unit's (unitCss; a text that
 * changed with the units would have Plotly draw the figure again), the exports only it.
 */
export function unitNotes(kind, make) {
  const { units } = UNIT_CHOICES[kind];
  return units.map((u, k) => {
    const note = make(u);
    notes.set(note, { kind, si: k === 0 });
    return note;
  });
}

/** The annotations of `lay` that unitNotes made: `{k, kind, si}` (`k` the index). */
function notesIn(lay) {
  return (lay.annotations || []).flatMap((a, k) => {
    const note = a !== null && typeof a === 'object' ? notes.get(a) : undefined;
    return note ? [{ k, ...note }] : [];
  });
}

/** `copy` (a copy of `lay`, or `lay` itself) without the notes of `lay` (unitNotes) that the chosen units hide. */
function withoutHiddenNotes(copy, lay) {
  const hidden = new Set(notesIn(lay).filter((n) => n.si === otherChosen(n.kind)).map((n) => n.k));
  if (hidden.size) copy.annotations = copy.annotations.filter((a, k) => !hidden.has(k));
  return copy;
}

/** The style sheet of unitCss, and its rules by figure. */
let unitSheet = null;
const unitRules = new Map();

/**
 * Shows, in figure `el`, each axis pair's title, tick labels and grid in the unit chosen
 * (hidden by `visibility`, not `display`: Plotly places labels by their measured size).
 */
function unitCss(el, lay) {
  const parts = (a) => [`${a}tick`, `${a}grid`, `g-${a}title`].map((c) => `#${el.id} .${c}`).join(', ');
  const note = (k) => `#${el.id} .annotation[data-index="${k}"]`;
  const rules = twinsIn(lay).map(({ kind, id, twin }) => `html${otherSelector(kind)} :is(${parts(id)}), html:not(${otherSelector(kind)}) :is(${parts(twin)}) { visibility: hidden; }`)
    .concat(notesIn(lay).map(({ k, kind, si }) => `html${si ? otherSelector(kind) : `:not(${otherSelector(kind)})`} ${note(k)} { visibility: hidden; }`))
    .join('\n');
  if ((unitRules.get(el.id) ?? '') === rules) return;
  unitRules.set(el.id, rules);
  unitSheet ??= document.head.appendChild(document.createElement('style'));
  unitSheet.textContent = [...unitRules.values()].join('\n');
}

/** `copy`, a copy of the layout `drawn`, as exported: of each axis pair (unitAxes) the unit chosen only. */
function exportedAxes(copy, drawn) {
  for (const { kind, id, twin } of twinsIn(drawn)) {
    const hidden = otherChosen(kind) ? id : twin;
    copy[axisKey(hidden)] = { ...copy[axisKey(hidden)], showticklabels: false, showgrid: false, title: { text: '' } };
  }
  return withoutHiddenNotes(copy, drawn);
}

/** An axis of a quantity drawn in SI whose ticks read in the display unit (`factor` display per SI) over the data's [lo, hi]. */
export function unitTicks(values, factor, { toZero = false, digits = null } = {}) {
  let [lo, hi] = [Infinity, -Infinity];
  for (const v of values) {
    if (v == null || !Number.isFinite(v)) continue;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  if (!(hi >= lo)) return {};
  if (toZero) [lo, hi] = [Math.min(0, lo), Math.max(0, hi)];
  return ticksIn(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), factor, digits, 7);
}
