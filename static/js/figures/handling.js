// Handling curves (figure 7.40): δ − lρ versus ã_y, from constant-speed tests (left)
// and from constant-steer tests (right); the two are sections of one surface.
// Unstable parts dashed and lighter, stability-loss points open diamonds.

import { axis, draw, drawOrder, layout, lossMarkers, markTrace, panels, right, speedColorbar, speedLines, steerColorbar, steerLines, unitAxes } from './common.js';

export function render(el, { entries, scale, mark, units }) {
  const traces = [];
  const hover = 'δ − lρ = %{y:.3f}°';
  for (const e of drawOrder(entries)) {
    traces.push(...speedLines(e, scale, 'ay', 'handling_deg', hover, units));
    traces.push(...steerLines(e, 'ay', 'handling_deg', hover, units).map(right));
    const loss = lossMarkers(e, scale, 'ay', 'handling_deg', units);
    if (loss) traces.push(loss);
  }
  if (mark) traces.push(markTrace(mark.ay, mark.handling_deg), markTrace(mark.ay, mark.handling_deg, { xaxis: 'x2', yaxis: 'y2' }));
  // ã_y in m/s², on an axis in m/s² and its twin in g (unitAxes): a change of units leaves data and layout as they are.
  const acc = (u) => `lateral acceleration ã<sub>y</sub> (${u.accLabel()})`;
  const xs = (axes) => traces.filter((t) => (t.xaxis || 'x') === axes && t.meta?.role !== 'colorbar').flatMap((t) => t.x);
  const p = panels([0.45, 0.55]);
  const lay = layout({
    ...unitAxes('x', 'acc', acc, xs('x'), { ...p.x, rangemode: 'tozero' }, { toZero: true }),
    yaxis: axis('δ − lρ (deg)', p.y),
    ...unitAxes('x2', 'acc', acc, xs('x2'), { ...p.x2, rangemode: 'tozero' }, { toZero: true }),
    yaxis2: axis('δ − lρ (deg)', p.y2),
    annotations: [
      { text: 'constant-speed tests', xref: 'x domain', yref: 'y domain', x: 0.02, y: 0.98, showarrow: false, xanchor: 'left', font: { size: 11 } },
      { text: 'constant-steer tests', xref: 'x2 domain', yref: 'y2 domain', x: 0.02, y: 0.98, showarrow: false, xanchor: 'left', font: { size: 11 } },
    ],
  });
  // Both colour bars at the right, one above the other (between the subplots the
  // speed bar sat on the right subplot's axis title); stacked, each beside its subplot.
  const bars = p.stacked
    ? [speedColorbar(scale, units, p.bar(0)), steerColorbar(entries, p.bar(1))]
    : [speedColorbar(scale, units, { len: 0.46, y: 0.54 }), steerColorbar(entries, { len: 0.46, y: 0 })];
  return draw(el, 'handling-curves', traces, lay, bars);
}
