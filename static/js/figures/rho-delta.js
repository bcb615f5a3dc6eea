// ρ–δ MAP (figures 7.42–7.45): curvature versus steer, lines at constant speed
// (coloured by speed) and at constant ã_y (grey, labelled with their level), limits
// marked (open marker: the limit is a lower bound); unstable parts dashed and lighter,
// the point where a line loses stability an open diamond.

import { axis, ayLabels, ayLines, draw, drawOrder, layout, limitMarkers, lossMarkers, markTrace, speedColorbar, speedLines } from './common.js';

export function render(el, { entries, scale, mark, units }) {
  const traces = [];
  const hover = 'ρ = %{y:.4f} 1/m';
  for (const e of drawOrder(entries)) {
    traces.push(...ayLines(e, 'delta_deg', 'rho', hover, units));
    traces.push(...speedLines(e, scale, 'delta_deg', 'rho', hover, units));
    traces.push(limitMarkers(e, scale, 'delta_deg', 'rho', units));
    const loss = lossMarkers(e, scale, 'delta_deg', 'rho', units);
    if (loss) traces.push(loss);
  }
  traces.push(...ayLabels(entries[0], 'delta_deg', 'rho'));
  if (mark) traces.push(markTrace(mark.delta_deg, mark.rho));
  const lay = layout({
    xaxis: axis('steer angle δ (deg)', { rangemode: 'tozero' }),
    yaxis: axis('curvature ρ (1/m)', { rangemode: 'tozero' }),
  });
  return draw(el, 'rho-delta', traces, lay, [speedColorbar(scale, units)]);
}
