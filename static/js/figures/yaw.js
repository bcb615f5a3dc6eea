// Yaw moment of the differential N_d (figures 7.24–7.33) per speed: versus ã_y
// (left) and versus steer δ (right). Zero throughout with an open differential.
// Unstable parts dashed and lighter, stability-loss points open diamonds.

import { axis, draw, drawOrder, layout, lossMarkers, markTrace, panels, right, speedColorbar, speedLines, unitAxes } from './common.js';

export function render(el, { entries, scale, mark, units }) {
  const traces = [];
  const hover = 'N<sub>d</sub> = %{y:.1f} N·m';
  for (const e of drawOrder(entries)) {
    traces.push(...speedLines(e, scale, 'ay', 'n_d', hover, units));
    traces.push(...speedLines(e, scale, 'delta_deg', 'n_d', hover, units).map(right));
    const lossAy = lossMarkers(e, scale, 'ay', 'n_d', units);
    const lossDelta = lossMarkers(e, scale, 'delta_deg', 'n_d', units);
    if (lossAy) traces.push(lossAy, right(lossDelta));
  }
  if (mark && Number.isFinite(mark.n_d)) traces.push(markTrace(mark.ay, mark.n_d), markTrace(mark.delta_deg, mark.n_d, { xaxis: 'x2', yaxis: 'y2' }));
  const open = entries.every((e) => (e.map.provenance?.setup?.driveline?.differential?.type ?? 'open') === 'open');
  // With an open differential N_d is numerically zero: do not zoom into the noise.
  const largest = Math.max(0, ...traces.flatMap((t) => (t.meta?.role === 'colorbar' ? [] : t.y.map((v) => Math.abs(v ?? 0)))));
  const flat = largest < 1 ? { range: [-10, 10] } : {};
  const p = panels();
  const lay = layout({
    // ã_y in m/s², on an axis in m/s² and its twin in g (unitAxes): a change of units leaves data and layout as they are.
    ...unitAxes('x', 'acc', (u) => `lateral acceleration ã<sub>y</sub> (${u.accLabel()})`, traces.filter((t) => !t.xaxis && t.meta?.role !== 'colorbar').flatMap((t) => t.x), { ...p.x, rangemode: 'tozero' }, { toZero: true }),
    yaxis: axis('yaw moment N<sub>d</sub> (N·m)', { ...p.y, ...flat }),
    xaxis2: axis('steer angle δ (deg)', { ...p.x2, rangemode: 'tozero' }),
    yaxis2: axis('yaw moment N<sub>d</sub> (N·m)', { ...p.y2, ...flat }),
    annotations: open
      ? [{ text: 'open differential: N<sub>d</sub> = 0', xref: 'paper', yref: 'paper', x: 0.5, y: 0.98, showarrow: false, font: { size: 11 } }]
      : [],
  });
  return draw(el, 'yaw-moment', traces, lay, [speedColorbar(scale, units)]);
}
