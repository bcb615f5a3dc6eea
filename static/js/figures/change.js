// The figures of the "What to change" tab: the tornado of elasticities at one speed,
// one field's effect across speeds, and a sweep (one field: a line per speed; two: a
// carpet, a line per value of the second field, or markers coloured by the limit).
// Data in SI (ã_y in m/s², speeds in m/s, field values in the form's units); ticks,
// hover and colour bars say the display units, so a unit toggle leaves data alone.

import * as F from './common.js';
import { SpeedScale, theme } from '../colors.js';
import { esc } from '../html.js';
import { fmt } from '../units.js';
import { perWhat } from '../change-data.js';

/** A number to 4 significant digits, in exponent form when very small or large. */
export function sig(x) {
  if (x == null || !Number.isFinite(x)) return '–';
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e-3 && a < 1e5 ? String(Number.parseFloat(x.toPrecision(4))) : x.toExponential(3).replace('e', '×10^');
}

/** sig as HTML: the exponent as a superscript (the text escaped first). */
export const sigHtml = (x) => esc(sig(x)).replace(/\^(-?\d+)$/, '<sup>$1</sup>');

/** Label width (px) that the tornado's names need, at most `share` of `width`. */
export function labelRoom(rows, width, share = 0.45) {
  const longest = Math.max(8, ...rows.map((r) => r.label.length));
  return Math.round(Math.min(longest * 6.3 + 12, width * share));
}

/** A label cut to `chars` characters. */
const cut = (s, chars) => (s.length <= chars ? s : `${s.slice(0, Math.max(3, chars - 1))}…`);

/** The tornado: one horizontal bar per field (`rows` of tornadoRows), largest at the top. */
export function tornado(rows, units, width) {
  const css = getComputedStyle(document.documentElement);
  const [good, bad] = ['--good', '--bad'].map((v) => css.getPropertyValue(v).trim());
  const left = labelRoom(rows, width);
  const chars = Math.floor((left - 12) / 6.3);
  const acc = esc(units.accLabel());
  const bar = {
    type: 'bar',
    orientation: 'h',
    x: rows.map((r) => r.elasticity ?? 0),
    y: rows.map((r) => cut(r.label, chars)),
    marker: { color: rows.map((r) => ((r.elasticity ?? 0) >= 0 ? good : bad)) },
    customdata: rows.map((r) => [
      esc(r.label), esc(r.path), `${sigHtml(r.value)} ${esc(r.unit)}`,
      `${sigHtml(units.acc(r.d))} ${acc} per ${esc(perWhat(r))}`, `${sigHtml(units.acc(r.onePercent))} ${acc}`,
    ]),
    hovertemplate: '<b>%{customdata[0]}</b> <i>%{customdata[1]}</i><br>value %{customdata[2]}'
      + '<br>elasticity %{x:.4f} (% of the limit per % of the field)'
      + '<br>d ã<sub>y</sub>/dp = %{customdata[3]}<br>+1 %: %{customdata[4]}<extra></extra>',
    meta: { role: 'tornado', paths: rows.map((r) => r.path) },
  };
  const lay = F.layout({
    // Room above the bars for the mode bar, which would cover the largest.
    margin: { ...F.MARGIN, l: left, r: 16, t: 30 },
    bargap: 0.25,
    xaxis: F.axis('elasticity of the limit ã<sub>y</sub> (% per % of the field)', { zeroline: true, zerolinewidth: 1.5 }),
    yaxis: { ...F.axis(''), autorange: 'reversed', tickfont: { size: 10.5 }, type: 'category', automargin: false },
    height: Math.max(220, 16 * rows.length + 30 + F.MARGIN.b),
  }, 'change-tornado');
  return { traces: [bar], layout: lay };
}

/** One field's effect on the limit across speeds: `quantity` 'one_percent' (m/s²) or 'd_limit_ay' (m/s² per form unit). */
export function effect(answer, field, words, quantity, units, perForm) {
  const t = theme();
  const ys = answer.limits.map((_, k) => {
    const list = quantity === 'one_percent' ? field.one_percent : field.d_limit_ay;
    const v = list[k];
    return v == null ? null : quantity === 'one_percent' ? v : perForm(v, words);
  });
  const us = answer.limits.map((l) => l.u);
  const acc = esc(units.accLabel());
  const what = quantity === 'one_percent' ? `+1 % of ${esc(words.label)} (${acc})` : `d ã<sub>y</sub>/dp (${acc} per ${esc(perWhat(words))})`;
  const trace = {
    type: 'scatter',
    mode: 'lines+markers',
    x: us,
    y: ys,
    connectgaps: false,
    line: { color: t.accent, width: 1.8 },
    marker: { size: 6, color: t.accent, symbol: answer.limits.map((l) => (l.kind === 'range' ? 'circle-open' : 'circle')) },
    customdata: answer.limits.map((l, k) => [fmt(units.speed(l.u), units.speedDigits()), sigHtml(units.acc(ys[k])), l.kind]),
    hovertemplate: `u = %{customdata[0]} ${esc(units.speedLabel())}: %{customdata[1]} ${quantity === 'one_percent' ? acc : `${acc} per ${esc(perWhat(words))}`}<br>limit: %{customdata[2]}<extra>${esc(words.label)}</extra>`,
    meta: { role: 'effect', path: field.path, quantity },
  };
  const lay = F.layout({
    xaxis: F.axis(`speed u (${esc(units.speedLabel())})`, F.unitTicks(us, units.speedFactor)),
    yaxis: F.axis(what, F.unitTicks(ys, units.accFactor, { toZero: true })),
  }, `change-effect-${units.key}`);
  return { traces: [trace], layout: lay };
}

/** Markers of the combinations not computed, at the bottom of the plot (y in paper units), their errors in the hover. */
function failedMarkers(failed, xOf, messages) {
  if (!failed.length) return null;
  const t = { bad: getComputedStyle(document.documentElement).getPropertyValue('--bad').trim() };
  return {
    type: 'scatter',
    mode: 'markers',
    x: failed.map(xOf),
    y: failed.map(() => 0.02),
    yaxis: 'y2',
    marker: { symbol: 'x-thin-open', size: 10, color: t.bad, line: { width: 2, color: t.bad } },
    customdata: failed.map((f) => [messages(f)]),
    hovertemplate: 'not computed:<br>%{customdata[0]}<extra></extra>',
    meta: { role: 'failed', n: failed.length },
    showlegend: false,
  };
}

/** An overlay axis in paper units for the failed markers (0 at the bottom, 1 at the top). */
const PAPER_Y = { overlaying: 'y', range: [0, 1], visible: false, fixedrange: true };

/** The hue ramp of the second field's lines (light to dark as its value grows). */
export function rampColor(k, n) {
  const s = n > 1 ? k / (n - 1) : 0.5;
  return `hsl(${Math.round(200 + 60 * s)}, 65%, ${Math.round(68 - 38 * s)}%)`;
}

/**
 * A sweep as a figure. `s`: sweepLines' answer; `words`: the fields' words; `mode`:
 * 'lines' (one field: a line per speed; two: a carpet) or 'markers' (two fields:
 * markers coloured by the limit); `own`: the set-up's own values (form units).
 */
export function sweepFigure(s, words, mode, units, own, messages) {
  const [w1, w2] = words;
  const acc = esc(units.accLabel());
  const x1 = (v) => v * w1.scale;
  const traces = [];
  const bars = [];
  const allY = [];
  const hoverX = `${esc(w1.label)} = %{customdata[0]} ${esc(w1.unit)}`;
  if (!w2) {
    const scale = new SpeedScale(s.lines.map((l) => l.u));
    for (const l of s.lines) {
      allY.push(...l.y);
      traces.push({
        type: 'scatter', mode: 'lines+markers', x: l.x.map(x1), y: l.y, connectgaps: false,
        line: { color: scale.color(l.u), width: 1.5 },
        marker: { size: 5, color: scale.color(l.u), symbol: l.kinds.map((k) => (k === 'range' ? 'circle-open' : 'circle')) },
        customdata: l.x.map((v, j) => [sig(x1(v)), fmt(units.acc(l.y[j]), units.accDigits() + 1), l.kinds[j]]),
        hovertemplate: `${hoverX}<br>u = ${fmt(units.speed(l.u), units.speedDigits())} ${esc(units.speedLabel())}: limit %{customdata[1]} ${acc} (%{customdata[2]})<extra></extra>`,
        meta: { role: 'sweep_speed', u: l.u },
      });
    }
    bars.push(F.speedColorbar(scale, units));
  } else if (mode === 'lines') {
    const n = s.lines.length;
    s.lines.forEach((l, k) => {
      allY.push(...l.y);
      const color = rampColor(k, n);
      traces.push({
        type: 'scatter', mode: 'lines+markers', x: l.x.map(x1), y: l.y, connectgaps: false,
        line: { color, width: 1.5 },
        marker: { size: 5, color, symbol: l.kinds.map((kk) => (kk === 'range' ? 'circle-open' : 'circle')) },
        customdata: l.x.map((v, j) => [sig(x1(v)), fmt(units.acc(l.y[j]), units.accDigits() + 1), l.kinds[j]]),
        hovertemplate: `${hoverX}<br>${esc(w2.label)} = ${sig(l.v2 * w2.scale)} ${esc(w2.unit)}: limit %{customdata[1]} ${acc} (%{customdata[2]})<extra></extra>`,
        meta: { role: 'sweep_carpet', v2: l.v2 },
      });
    });
    const v2s = s.lines.map((l) => l.v2 * w2.scale);
    const [lo, hi] = [Math.min(...v2s), Math.max(...v2s)];
    const ticks = F.ticksIn(lo, hi, 1, null, 4);
    bars.push({
      title: `${w2.label}${w2.unit ? ` (${w2.unit})` : ''}`,
      stops: Array.from({ length: 11 }, (_, k) => [k / 10, rampColor(k, 11)]),
      ticks: ticks.tickvals.map((v, k) => [hi > lo ? (v - lo) / (hi - lo) : 0.5, ticks.ticktext[k]]),
      y: 0,
      len: 1,
    });
  } else {
    const pts = s.points.filter((p) => p.limit != null);
    const lims = pts.map((p) => p.limit);
    const [lo, hi] = [Math.min(...lims), Math.max(...lims)];
    const scale = { lo, hi, t: (v) => (hi > lo ? (v - lo) / (hi - lo) : 0.5) };
    const stops = Array.from({ length: 11 }, (_, k) => [k / 10, rampColor(k, 11)]);
    traces.push({
      type: 'scatter', mode: 'markers', x: pts.map((p) => x1(p.x)), y: pts.map((p) => p.y * w2.scale),
      marker: { size: 11, symbol: 'square', color: lims, cmin: lo, cmax: hi, colorscale: stops, showscale: false },
      customdata: pts.map((p) => [sig(x1(p.x)), sig(p.y * w2.scale), fmt(units.acc(p.limit), units.accDigits() + 1), p.kind]),
      hovertemplate: `${hoverX}<br>${esc(w2.label)} = %{customdata[1]} ${esc(w2.unit)}<br>limit %{customdata[2]} ${acc} (%{customdata[3]})<extra></extra>`,
      meta: { role: 'sweep_markers' },
    });
    const ticks = F.ticksIn(lo, hi, units.accFactor, null, 5);
    bars.push({ title: `ã_y (${units.accLabel()})`, stops, ticks: ticks.tickvals.map((v, k) => [scale.t(v), ticks.ticktext[k]]), y: 0, len: 1 });
  }
  const fail = failedMarkers(s.failed, (f) => x1(f.values[0]), messages);
  if (fail && w2 && mode === 'markers') Object.assign(fail, { y: s.failed.map((f) => f.values[1] * w2.scale), yaxis: 'y' });
  if (fail) traces.push(fail);
  // The set-up's own values: dotted lines.
  const t = theme();
  const mark = { color: t.muted, width: 1, dash: 'dot' };
  const shapes = [{ type: 'line', xref: 'x', yref: 'paper', x0: own[0], x1: own[0], y0: 0, y1: 1, line: mark }];
  if (w2 && mode === 'markers') shapes.push({ type: 'line', xref: 'paper', yref: 'y', x0: 0, x1: 1, y0: own[1], y1: own[1], line: mark });
  const ytitle = w2 && mode === 'markers' ? `${esc(w2.label)}${w2.unit ? ` (${esc(w2.unit)})` : ''}` : `limit ã<sub>y</sub> (${acc})`;
  const yaxis = w2 && mode === 'markers' ? F.axis(ytitle) : F.axis(ytitle, F.unitTicks(allY, units.accFactor));
  const lay = F.layout({
    xaxis: F.axis(`${esc(w1.label)}${w1.unit ? ` (${esc(w1.unit)})` : ''}`),
    yaxis,
    yaxis2: PAPER_Y,
    shapes,
  }, `change-sweep-${units.key}`);
  return { traces, layout: lay, bars };
}
