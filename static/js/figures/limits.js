// Limits: the largest ã_y of each constant-speed line versus speed (open markers:
// lower bounds, the line reached the end of the steer range still climbing), with the
// physical-grip read-off: the ã_y every speed reaches, and the car without downforce.

import * as U from '../units.js';
import { entryColor, entrySymbol, theme } from '../colors.js';
import { CD_ACC, CD_SPEED, draw, drawOrder, layout, lineStyle, markTrace, pointDatum, speedColorbar, unitAxes, unitNotes } from './common.js';

/**
 * The limits of one set-up: coloured by speed when it is alone; in a comparison each
 * set-up has its own colour and marker (open: a lower bound).
 */
function limitTrace(e, scale, t, compare, units) {
  const lines = e.map.lines.constant_speed.filter((l) => l.limit);
  const color = compare ? entryColor(e.index) : lines.map((l) => scale.color(l.u));
  const shape = compare ? entrySymbol(e.index) : 'circle';
  return {
    type: 'scatter',
    mode: 'lines+markers',
    name: `limit ${e.label}`,
    // In SI (the ticks say the display unit): a change of units leaves the data as it is.
    x: lines.map((l) => l.u),
    y: lines.map((l) => l.limit.ay),
    customdata: lines.map((l) => [...pointDatum(l.u, l.limit.delta_deg, e.index, l.limit.ay), l.end, l.limit_is_bound ? ' (lower bound)' : '']),
    line: lineStyle(e.index, compare ? entryColor(e.index) : t.muted, 1.3),
    marker: {
      size: 7,
      color,
      symbol: lines.map((l) => (l.limit_is_bound ? `${shape}-open` : shape)),
      line: { width: 1.3, color },
    },
    hovertemplate:
      `u = %{customdata[${CD_SPEED(units)}]:.${units.speedDigits()}f} ${units.speedLabel()}<br>limit ã<sub>y</sub> = %{customdata[${CD_ACC(units)}]:.${units.accDigits()}f} ${units.accLabel()}%{customdata[7]}` +
      `<br>at δ = %{customdata[1]:.2f}°, line ends at %{customdata[6]}<extra>${e.label}</extra>`,
    meta: { role: 'limits', entry: e.index },
  };
}

function gripMarks(e, t, annotate, compare, units) {
  const own = compare ? entryColor(e.index) : t.accent;
  const g = e.map.physical_grip || {};
  const traces = [];
  const annotations = [];
  const shapes = [];
  if (g.reached_by_all) {
    const y = g.reached_by_all.ay;
    shapes.push({ type: 'line', xref: 'paper', x0: 0, x1: 1, y0: y, y1: y, line: { color: own, width: 1, dash: e.index ? 'dot' : 'dash' } });
    if (annotate) {
      annotations.push(...unitNotes('acc', (u) => ({
        xref: 'paper', x: 1, y, xanchor: 'right', yanchor: 'bottom', showarrow: false, font: { size: 11, color: t.accent },
        text: `reached at every speed: ${u.fmtAcc(g.reached_by_all.ay)}${g.reached_by_all.is_bound ? ' (at least)' : ''}`,
      })));
    }
  }
  if (g.no_downforce) {
    const nd = g.no_downforce;
    traces.push({
      type: 'scatter', mode: 'markers', name: `no downforce ${e.label}`,
      x: [nd.u], y: [nd.ay],
      marker: { symbol: 'star', size: 12, color: own, line: { width: 1, color: t.bg } },
      hovertemplate: `physical grip (both downforce areas zero)<br>u = ${units.fmtSpeed(nd.u)}<br>ã<sub>y</sub> = ${units.fmtAcc(nd.ay)} = ${U.fmt(nd.ay_g, 3)} g${nd.is_bound ? ' (at least)' : ''}<extra>${e.label}</extra>`,
      meta: { role: 'physical_grip', entry: e.index },
    });
    if (annotate) {
      annotations.push({
        x: nd.u, y: nd.ay, ax: 30, ay: 26, arrowcolor: t.accent, arrowwidth: 1, arrowhead: 0,
        font: { size: 11, color: t.accent }, xanchor: 'left',
        text: `physical grip (no downforce): ${U.fmt(nd.ay_g, 2)} g`,
      });
    }
  }
  return { traces, annotations, shapes };
}

export function render(el, { entries, scale, mark, units }) {
  const t = theme();
  const traces = [];
  const annotations = [];
  const shapes = [];
  const compare = entries.length > 1;
  for (const e of drawOrder(entries)) {
    traces.push(limitTrace(e, scale, t, compare, units));
    const marks = gripMarks(e, t, e.index === 0, compare, units);
    traces.push(...marks.traces);
    annotations.push(...marks.annotations);
    shapes.push(...marks.shapes);
  }
  if (mark) traces.push(markTrace(mark.u, mark.ay));
  const data = traces.filter((tr) => tr.meta?.role !== 'colorbar');
  const lay = layout({
    ...unitAxes('x', 'speed', (u) => `forward speed u (${u.speedLabel()})`, data.flatMap((tr) => tr.x)),
    ...unitAxes('y', 'acc', (u) => `limit lateral acceleration ã<sub>y</sub> (${u.accLabel()})`, data.flatMap((tr) => tr.y), { rangemode: 'tozero' }, { toZero: true }),
    annotations,
    shapes,
  });
  // In a comparison the limits take the set-ups' colours, not the speeds'.
  return draw(el, 'limits', traces, lay, compare ? [] : [speedColorbar(scale, units)]);
}
