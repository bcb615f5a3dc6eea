// β–ρ MAP (figures 7.46–7.48): vehicle slip angle versus curvature, lines at
// constant speed, constant steer (blue, light to dark with δ) and constant ã_y;
// unstable parts dashed and lighter, stability-loss points open diamonds.

import { axis, ayLabels, ayLines, draw, drawOrder, layout, limitMarkers, lossMarkers, markTrace, speedColorbar, speedLines, steerLines } from './common.js';

export function render(el, { entries, scale, mark, units }) {
  const traces = [];
  const hover = 'ρ = %{x:.4f} 1/m, β = %{y:.2f}°';
  for (const e of drawOrder(entries)) {
    traces.push(...ayLines(e, 'rho', 'beta_deg', hover, units));
    traces.push(...steerLines(e, 'rho', 'beta_deg', hover, units));
    traces.push(...speedLines(e, scale, 'rho', 'beta_deg', hover, units));
    traces.push(limitMarkers(e, scale, 'rho', 'beta_deg', units));
    const loss = lossMarkers(e, scale, 'rho', 'beta_deg', units);
    if (loss) traces.push(loss);
  }
  traces.push(...ayLabels(entries[0], 'rho', 'beta_deg'));
  if (mark) traces.push(markTrace(mark.rho, mark.beta_deg));
  const lay = layout({
    xaxis: axis('curvature ρ (1/m)', { rangemode: 'tozero' }),
    yaxis: axis('vehicle slip angle β (deg)'),
  });
  return draw(el, 'beta-rho', traces, lay, [speedColorbar(scale, units)]);
}
