// The handling surface (figure 7.41): δ − lρ over (ã_y, lρ) as a 3-D mesh, with the
// constant-speed and constant-steer handling curves drawn on it (unstable parts dashed).

import { isDark, steerColor, theme } from '../colors.js';
import { UNSTABLE, config, layout } from './common.js';
import { hasUnstable, splitStable, valueAt } from './stability.js';
import { plotly3d } from './plotly.js';

function axis3d(title) {
  const t = theme();
  return {
    title: { text: title, font: { size: 11 } },
    gridcolor: t.grid,
    zerolinecolor: t.line,
    backgroundcolor: t.bg,
    showbackground: false,
    tickfont: { size: 10 },
  };
}

function curve(points, color, width, name, role, extra, units, loss = null) {
  const base = {
    type: 'scatter3d',
    mode: 'lines',
    name,
    x: points.ay.map((a) => units.acc(a)),
    y: points.l_over_r,
    z: points.handling_deg,
    line: { color, width },
    hovertemplate: `${extra}<br>ã<sub>y</sub> = %{x:.${units.accDigits()}f} ${units.accLabel()}<br>lρ = %{y:.4f}<br>δ − lρ = %{z:.3f}°<extra></extra>`,
    meta: { role },
  };
  if (!hasUnstable(points.stable)) return [base];
  // Its stable part as before, its unstable part dashed and lighter (as on the 2-D figures).
  const parts = splitStable(points.u.map((_, k) => k), points.stable, points.delta_deg, loss?.delta_deg ?? null);
  const xyz = (items) => ({
    x: items.map((it) => units.acc(valueAt(points, 'ay', it, loss))),
    y: items.map((it) => valueAt(points, 'l_over_r', it, loss)),
    z: items.map((it) => valueAt(points, 'handling_deg', it, loss)),
  });
  return [
    { ...base, ...xyz(parts.stable) },
    {
      ...base,
      ...xyz(parts.unstable),
      name: `${name} unstable`,
      line: { color, width, dash: UNSTABLE.dash },
      opacity: UNSTABLE.opacity,
      hovertemplate: `<b>unstable</b><br>${base.hovertemplate}`,
      meta: { role: 'unstable', of: role },
    },
  ];
}

export async function render(el, { entries, scale, surfaceEntry = 0, units }) {
  const e = entries[Math.min(surfaceEntry, entries.length - 1)];
  const s = e.map.handling_surface;
  const dark = isDark();
  const traces = [
    {
      type: 'mesh3d',
      name: `surface ${e.label}`,
      x: s.x.map((a) => units.acc(a)),
      y: s.y,
      z: s.z,
      i: s.i,
      j: s.j,
      k: s.k,
      intensity: s.z,
      colorscale: dark ? [[0, '#24344f'], [1, '#6d8fc7']] : [[0, '#dfe7f3'], [1, '#7f9cc9']],
      showscale: false,
      opacity: 0.62,
      flatshading: false,
      lighting: { ambient: 0.75, diffuse: 0.5, specular: 0.05, roughness: 0.9 },
      hovertemplate: `ã<sub>y</sub> = %{x:.${units.accDigits()}f} ${units.accLabel()}<br>lρ = %{y:.4f}<br>δ − lρ = %{z:.3f}°<extra>${e.label}</extra>`,
      meta: { role: 'surface' },
    },
  ];
  for (const line of e.map.lines.constant_speed) {
    traces.push(...curve(line.points, scale.color(line.u), 3, `u = ${units.fmtSpeed(line.u)}`, 'constant_speed', `constant u = ${units.fmtSpeed(line.u)}`, units, line.stability_loss));
  }
  const steer = e.map.lines.constant_steer;
  const deltas = steer.map((l) => l.delta_deg);
  for (const line of steer) {
    const c = steerColor(line.delta_deg, Math.min(...deltas), Math.max(...deltas));
    traces.push(...curve(line.points, c, 2, `δ = ${line.delta_deg}°`, 'constant_steer', `constant δ = ${line.delta_deg}°`, units));
  }
  const lay = layout({
    margin: { l: 0, r: 0, t: 0, b: 0 },
    scene: {
      xaxis: axis3d(`ã<sub>y</sub> (${units.accLabel()})`),
      yaxis: axis3d('lρ (–)'),
      zaxis: axis3d('δ − lρ (deg)'),
      // ã_y across the view, lρ into it, δ − lρ up.
      camera: { eye: { x: 0.3, y: -2.0, z: 0.6 }, center: { x: 0.05, y: 0, z: -0.08 } },
      aspectmode: 'manual',
      aspectratio: { x: 1.25, y: 1, z: 0.75 },
    },
  }, units.key);
  const Plotly = await plotly3d();
  el.classList.remove('empty');
  return Plotly.react(el, traces, lay, config('handling-surface', Plotly));
}
