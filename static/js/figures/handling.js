// Handling curves (figure 7.40): δ − lρ versus ã_y, from constant-speed tests (left)
// and from constant-steer tests (right); the two are sections of one surface.

import * as U from '../units.js';
import { axis, draw, drawOrder, layout, markTrace, right, speedColorbar, speedLines, steerColorbar, steerLines, withAccX } from './common.js';

export function render(el, { entries, scale, mark, revision }) {
  const traces = [];
  const hover = 'δ − lρ = %{y:.3f}°';
  for (const e of drawOrder(entries)) {
    traces.push(...speedLines(e, scale, 'ay', 'handling_deg', hover).map(withAccX));
    traces.push(...steerLines(e, 'ay', 'handling_deg', hover).map(withAccX).map(right));
  }
  traces.push(speedColorbar(scale, { x: 0.455 }));
  const bar = steerColorbar(entries, 1.01);
  if (bar) traces.push(bar);
  if (mark) traces.push(markTrace(U.acc(mark.ay), mark.handling_deg), markTrace(U.acc(mark.ay), mark.handling_deg, { xaxis: 'x2', yaxis: 'y2' }));
  const acc = `lateral acceleration ã<sub>y</sub> (${U.accLabel()})`;
  const lay = layout({
    xaxis: axis(acc, { domain: [0, 0.44], rangemode: 'tozero' }),
    yaxis: axis('δ − lρ (deg)'),
    xaxis2: axis(acc, { domain: [0.56, 1], rangemode: 'tozero' }),
    yaxis2: axis('δ − lρ (deg)', { anchor: 'x2' }),
    annotations: [
      { text: 'constant-speed tests', xref: 'x domain', yref: 'y domain', x: 0.02, y: 0.98, showarrow: false, xanchor: 'left', font: { size: 11 } },
      { text: 'constant-steer tests', xref: 'x2 domain', yref: 'y2 domain', x: 0.02, y: 0.98, showarrow: false, xanchor: 'left', font: { size: 11 } },
    ],
  });
  return draw(el, 'handling-curves', traces, lay, revision);
}
