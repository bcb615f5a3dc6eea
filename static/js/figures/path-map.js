// A path over a MAP (the chapter's way of reading transients, §7.6.2.4): the
// constant-speed lines of a small MAP around one speed (the line at that speed thick),
// and a manoeuvre's or a logged run's samples over them, one dot per sample coloured by
// time. Used by the Manoeuvre tab (ρ–δ) and the Telemetry tab (ρ–δ and β–ρ).

import { axis, draw, layout, limitMarkers, speedColorbar, speedLines } from './common.js';
import { SpeedScale, theme } from '../colors.js';
import { TIME_STOPS, pathIndices, timeTicks } from '../transient.js';
import { esc } from '../html.js';

/** What each MAP plane draws: its x and y quantities, axis titles and hover. */
export const PLANES = Object.freeze({
  'rho-delta': { x: 'delta_deg', y: 'rho', xTitle: 'steer angle δ (deg)', yTitle: 'curvature ρ = r/u (1/m)', hover: 'δ = %{x:.3f}°, ρ = %{y:.5f} 1/m', lineHover: 'ρ = %{y:.5f} 1/m' },
  'beta-rho': { x: 'rho', y: 'beta_deg', xTitle: 'curvature ρ = r/u (1/m)', yTitle: 'vehicle slip angle β (deg)', hover: 'ρ = %{x:.5f} 1/m, β = %{y:.3f}°', lineHover: 'ρ = %{x:.5f} 1/m, β = %{y:.2f}°' },
});

/** The colour bar of time over [t0, t1] s. */
export function timeBar(t0, t1, place = { y: 0.55, len: 0.45 }) {
  return { title: 't (s)', stops: TIME_STOPS, ticks: timeTicks(t0, t1, 4), ...place };
}

/** Marker colours by time: the data (t) and a Plotly colour scale of the same stops. */
export function byTime(t, size = 5) {
  return { color: t, colorscale: TIME_STOPS.map(([s, c]) => [s, c]), cmin: t[0], cmax: t[t.length - 1], size, showscale: false };
}

/**
 * Draws into `el` the plane `plane` of `PLANES`: the MAP `entries` (transient.js
 * mapEntries), the line at `u0` thick, and the path `path` (`{t, x, y, u, beta}`, one
 * value per sample, SI; null where undefined) coloured by time; `label` names it in
 * the hover. Everything drawn is SI: `units` changes ticks and hover only.
 */
export function render(el, name, { plane, entries, u0, path, label, units }) {
  const p = PLANES[plane];
  const th = theme();
  const speeds = entries.length ? entries[0].map.lines.constant_speed.map((l) => l.u) : [];
  const scale = new SpeedScale(speeds.length ? speeds : [u0]);
  const traces = [];
  for (const e of entries) {
    for (const tr of speedLines(e, scale, p.x, p.y, p.lineHover, units)) {
      if (tr.meta.u === u0) tr.line = { ...tr.line, width: 3 };
      traces.push(tr);
    }
    traces.push(limitMarkers(e, scale, p.x, p.y, units));
  }
  const keep = pathIndices(path.t.length);
  const ts = keep.map((k) => path.t[k]);
  const kmh = units.speedUnit === 'kmh';
  traces.push({
    type: 'scatter',
    mode: 'lines+markers',
    name: label,
    x: keep.map((k) => path.x[k]),
    y: keep.map((k) => path.y[k]),
    customdata: keep.map((k) => [path.t[k], path.u[k], path.u[k] == null ? null : path.u[k] * 3.6, path.beta[k]]),
    connectgaps: false,
    line: { color: th.muted, width: 1 },
    marker: byTime(ts, 5),
    hovertemplate: `t = %{customdata[0]:.2f} s<br>${p.hover}<br>u = %{customdata[${kmh ? 2 : 1}]:.${units.speedDigits()}f} ${esc(units.speedLabel())}<extra>${esc(label)}</extra>`,
    meta: { role: 'path', samples: path.t.length, drawn: keep.length },
  });
  traces.push({
    type: 'scatter', mode: 'markers', x: [path.x[0]], y: [path.y[0]], name: 'start',
    marker: { symbol: 'circle-open', size: 13, color: th.fg, line: { width: 2, color: th.fg } },
    hovertemplate: `start of the ${esc(label)}<extra></extra>`, meta: { role: 'start' },
  });
  const lay = layout({ xaxis: axis(p.xTitle), yaxis: axis(p.yTitle) }, `path-${plane}`);
  const bars = [ts.length ? timeBar(ts[0], ts[ts.length - 1]) : null, speedColorbar(scale, units, { y: 0, len: 0.4 })];
  return draw(el, name, traces, lay, bars);
}
