// The side panel: one steady state in full (from /v1/solve), with the forces each
// tyre receives from the road drawn on a top view of the car (as figures 7.19–7.22).

import * as U from './units.js';
import { esc } from './html.js';

const WHEELS = [
  ['fl', 'front left'],
  ['fr', 'front right'],
  ['rl', 'rear left'],
  ['rr', 'rear right'],
];


export class Panel {
  constructor(root, { onClose = () => {} } = {}) {
    this.root = root;
    this.onClose = onClose;
    /** The display units (main sets them from the state). */
    this.units = new U.Units();
    this.title = root.querySelector('#panel-title');
    this.body = root.querySelector('#panel-body');
    root.querySelector('#panel-close').addEventListener('click', () => this.close());
    document.addEventListener('keydown', (ev) => {
      if (ev.key === 'Escape') this.close();
    });
  }

  close() {
    this.setOpen(false);
  }

  /** Shows or hides the panel; the figures make room for it (their width changes). */
  setOpen(open) {
    if (this.root.hidden === !open) return;
    this.root.hidden = !open;
    document.body.classList.toggle('panel-open', open);
    window.dispatchEvent(new Event('resize'));
    if (!open) this.onClose();
  }

  loading(label, u, delta) {
    this.setOpen(true);
    this.title.textContent = `Steady state · ${label}`;
    this.body.innerHTML = `<p class="loading">Solving u = ${esc(this.units.fmtSpeed(u))}, δ = ${U.fmt(delta, 2)}°…</p>`;
  }

  error(label, message) {
    this.setOpen(true);
    this.title.textContent = `Steady state · ${label}`;
    this.body.innerHTML = `<p class="warn">${esc(message)}</p>`;
  }

  /** Shows the last point again (after a change of units). */
  refresh() {
    if (this.last && !this.root.hidden) this.show(...this.last);
  }

  /** Shows a solved point of the set-up `setup`. */
  show(label, point, setup, ax) {
    this.last = [label, point, setup, ax];
    this.setOpen(true);
    this.title.textContent = `Steady state · ${label}`;
    const p = point;
    const rows = [
      ['ã<sub>y</sub>', this.units.fmtAcc(p.ay)],
      ['a<sub>x</sub>', this.units.fmtAcc(p.ax)],
      ['ρ', `${U.fmt(p.rho, 5)} 1/m`],
      ['R', p.radius == null ? '∞' : `${U.fmt(p.radius, 1)} m`],
      ['β', `${U.fmt(p.beta_deg, 3)}°`],
      ['δ − lρ', `${U.fmt(p.handling_deg, 3)}°`],
      ['r', `${U.fmt(p.r, 4)} rad/s`],
      ['v', `${U.fmt(p.v, 3)} m/s`],
      ['α<sub>1</sub>', `${U.fmt(p.alpha1_deg, 3)}°`],
      ['α<sub>2</sub>', `${U.fmt(p.alpha2_deg, 3)}°`],
      ['N<sub>d</sub>', `${U.fmt(p.n_d, 1)} N·m`],
      ['N<sub>f</sub>', `${U.fmt(p.n_f, 1)} N·m`],
      ['N<sub>X</sub>', `${U.fmt(p.n_x, 1)} N·m`],
      ['F<sub>x21</sub>+F<sub>x22</sub>', `${U.fmt(p.drive_force, 0)} N`],
      ['ω<sub>h</sub>', `${U.fmt(p.omega_h, 2)} rad/s`],
      ['Δω', `${U.fmt(p.delta_omega, 3)} rad/s`],
    ];
    const dl = rows.map(([k, v]) => `<dt>${k}</dt><dd>${esc(v)}</dd>`).join('');
    const w = p.wheels || {};
    const cell = (key, f, d) => `<td>${w[key] ? U.fmt(f(w[key]), d) : '–'}</td>`;
    const wheelRow = (name, f, d) => `<tr><td>${name}</td>${WHEELS.map(([k]) => cell(k, f, d)).join('')}</tr>`;
    const condition = ax > 0 ? `power-on, a<sub>x</sub><sup>p</sup> = ${ax} m/s²` : ax < 0 ? `power-off, a<sub>x</sub><sup>p</sup> = ${ax} m/s²` : 'steady state';
    this.body.innerHTML = `
      <div class="sub">u = ${esc(this.units.fmtSpeed(p.u))} · δ = ${U.fmt(p.delta_deg, 2)}° (steering wheel ${U.fmt(p.steering_wheel_deg, 1)}°) · ${condition}</div>
      ${p.wheel_lift ? '<p class="warn">A wheel has lifted off (Z &lt; 0).</p>' : ''}
      <dl>${dl}</dl>
      ${stabilityHtml(p)}
      ${gradientsHtml(p, this.units)}
      ${carSvg(p, setup)}
      <table class="wheels">
        <thead><tr><th></th>${WHEELS.map(([k, n]) => `<th title="${n}">${k.toUpperCase()}</th>`).join('')}</tr></thead>
        <tbody>
          ${wheelRow('Z (N)', (x) => x.z, 0)}
          ${wheelRow('F<sub>x</sub> (N)', (x) => x.fx, 0)}
          ${wheelRow('F<sub>y</sub> (N)', (x) => x.fy, 0)}
          ${wheelRow('σ<sub>x</sub>', (x) => x.sigma_x, 4)}
          ${wheelRow('σ<sub>y</sub>', (x) => x.sigma_y, 4)}
          ${wheelRow('γ (deg)', (x) => x.gamma_deg, 2)}
          ${wheelRow('δ (deg)', (x) => x.delta_deg, 2)}
        </tbody>
      </table>
      <div class="sub">Forces in each wheel's frame; the top view draws their sum per wheel, in the car's frame. Residual ${Number(p.residual ?? 0).toExponential(1)}.</div>`;
  }
}

const DEG = 180 / Math.PI;

/** An eigenvalue [re, im] (1/s, rad/s) as text: a pair's upper member as `−18.495 ± 6.290j`, a real one as `−8.227`. */
function eigenText([re, im]) {
  return im === 0 ? U.fmt(re, 3) : `${U.fmt(re, 3)} ± ${U.fmt(Math.abs(im), 3)}j`;
}

/**
 * The eigenvalues of one stability object (model.md section 13) as rows: a complex
 * pair once (±), with its frequency and damping ratio, a real one with its time
 * constant (1/|λ|: the time to grow or decay by e).
 */
function eigenRows(modes) {
  const rows = [];
  for (const [re, im] of modes.eigenvalues) {
    if (im < 0) continue; // the lower member of a pair, shown with its upper one
    const f = Math.hypot(re, im) / (2 * Math.PI);
    const what = im > 0
      ? `${U.fmt(f, 2)} Hz, damping ratio ${U.fmt(-re / Math.hypot(re, im), 3)}`
      : `${re < 0 ? 'decays' : 'grows'} with time constant ${U.fmt(1 / Math.abs(re), 3)} s`;
    const cls = re >= 0 ? ' class="warn"' : '';
    rows.push(`<tr><td${cls}>${esc(eigenText([re, im]))}</td><td>${esc(what)}</td></tr>`);
  }
  return rows.join('');
}

/** Whether the car holds the turn, and its eigenvalues at constant speed and with the housing speed held. */
function stabilityHtml(p) {
  const s = p.stability;
  if (!s || !s.constant_speed) return '';
  const cs = s.constant_speed;
  const hs = s.housing_speed;
  const verdict = cs.stable
    ? '<p class="verdict ok"><b>Stable</b>: the car holds this turn at constant speed (both eigenvalues have negative real parts).</p>'
    : '<p class="verdict warn"><b>Unstable</b>: at constant speed the car cannot hold this turn (an eigenvalue has a real part ≥ 0).</p>';
  const housing = hs
    ? `<tr><th colspan="2">housing speed held (ω<sub>h</sub> fixed): ${hs.stable ? 'stable' : '<span class="warn">unstable</span>'}</th></tr>${eigenRows(hs)}`
    : '';
  return `
    <section class="stability" aria-label="Stability">
      <h3>Stability</h3>
      ${verdict}
      <table class="eigen">
        <thead><tr><th>eigenvalue λ (1/s)</th><th>mode</th></tr></thead>
        <tbody>
          <tr><th colspan="2">constant speed (u held): ${cs.stable ? 'stable' : '<span class="warn">unstable</span>'}</th></tr>
          ${eigenRows(cs)}
          ${housing}
        </tbody>
      </table>
      <details class="how"><summary>How to read this</summary><p>Disturb the car a little from this steady turn, with the steer held: each <b>eigenvalue</b> λ of the linearised motion is one way it moves back or away, as e<sup>λt</sup>. A negative real part decays (the car returns to the turn), a positive one grows (it leaves it): the turn is <b>stable</b> when every real part is negative. A complex pair is an oscillation of the yaw and side-slip: its frequency |λ|/2π and damping ratio −Re λ/|λ| (1 is critically damped, near 0 a lightly damped wobble). A real eigenvalue reaching 0 is where the line folds (the limit). <i>Constant speed</i>: the driver holds u (two modes, as the MAP lines); <i>housing speed held</i>: the drive holds the differential housing speed instead, so the speed can change too (three modes). Model §13.</p></details>
    </section>`;
}

/** The six gradients of section 14, each with its unit and meaning. */
function gradientsHtml(p, units) {
  if (!('rho_ay' in p)) return '';
  const g = units.accUnit === 'g';
  const perAcc = (v) => (v == null ? null : g ? v * U.G : v);
  const accUnit = g ? 'g' : 'm/s²';
  // Four significant digits, in exponent form for the small and the large.
  const sci = (v) => {
    if (v == null || !Number.isFinite(v)) return '–';
    const a = Math.abs(v);
    return a === 0 || (a >= 1e-3 && a < 1e4) ? String(Number(v.toPrecision(4))) : v.toExponential(3);
  };
  const degPerG = (v) => (v == null ? '' : ` = ${U.fmt(v * DEG * U.G, 3)} deg/g`);
  const rows = [
    ['∂ρ/∂ã<sub>y</sub>', sci(perAcc(p.rho_ay)), `1/m per ${accUnit}`, 'curvature gained per unit of ã<sub>y</sub> at fixed steer (negative: the path opens as the car goes faster)'],
    ['∂ρ/∂δ<sub>v</sub>', sci(p.rho_delta_v), '1/m per rad of steering wheel', 'curvature per steering-wheel angle at fixed ã<sub>y</sub>: how readily the car answers the wheel'],
    ['∂β/∂ã<sub>y</sub>', sci(perAcc(p.beta_ay)), `rad per ${accUnit}${degPerG(p.beta_ay)}`, 'side-slip gained per unit of ã<sub>y</sub> at fixed steer'],
    ['∂β/∂δ<sub>v</sub>', sci(p.beta_delta_v), 'rad per rad', 'side-slip per steering-wheel angle at fixed ã<sub>y</sub>'],
    ['∂(δ − lρ)/∂ã<sub>y</sub>', sci(perAcc(p.handling_ay)), `rad per ${accUnit}${degPerG(p.handling_ay)}`, '<b>understeer gradient</b>: positive understeers, negative oversteers'],
    ['∂(δ − lρ)/∂(lρ)', sci(p.handling_lrho), '–', 'extra steer per unit of kinematic steer lρ at fixed ã<sub>y</sub>'],
  ];
  const undefinedHere = p.rho_ay == null;
  return `
    <section class="gradients" aria-label="Gradients">
      <h3>Gradients</h3>
      ${undefinedHere ? '<p class="sub">Undefined at δ = 0 and at a fold (the change of variables is singular there).</p>' : ''}
      <table class="grad">
        <thead><tr><th>gradient</th><th>value</th><th>unit</th></tr></thead>
        <tbody>${rows.map(([name, value, unit, meaning]) => `<tr title="${meaning.replace(/<[^>]+>/g, '')}"><td>${name}</td><td>${esc(value)}</td><td class="unit">${unit}</td></tr>`).join('')}</tbody>
      </table>
      <details class="how"><summary>How to read this</summary><p>How this steady state moves when you change one input and hold the other (exact, from the model's derivatives; model §14). <b>∂ρ/∂ã<sub>y</sub></b>: at a fixed steering wheel, the change of curvature per unit of lateral acceleration (as speed rises); <b>∂ρ/∂δ<sub>v</sub></b>: at fixed ã<sub>y</sub>, the curvature per radian of steering-wheel angle (the steering's gain). <b>∂β/∂…</b>: the same for the vehicle slip angle β. <b>∂(δ − lρ)/∂ã<sub>y</sub></b> is the <b>understeer gradient</b> engineers quote in deg/g: the steer beyond the kinematic lρ the car needs per unit of ã<sub>y</sub>, at fixed curvature; positive is understeer, negative oversteer. <b>∂(δ − lρ)/∂(lρ)</b>: the same per unit of kinematic steer at fixed ã<sub>y</sub>. Hover a row for its meaning.</p></details>
    </section>`;
}

/** Top view of the car (forward up, left to the left) with each tyre's force. */
function carSvg(p, setup) {
  const wheels = p.wheels;
  if (!wheels || !setup || !setup.wheelbase) return '';
  const W = 330;
  const H = 250;
  const l = setup.wheelbase;
  const a2 = setup.front_weight_fraction * l;
  const a1 = l - a2;
  const t1 = setup.front.track;
  const t2 = setup.rear.track;
  const s = Math.min((H - 70) / l, (W - 150) / Math.max(t1, t2));
  const cx = W / 2;
  const cy = H / 2 + ((a1 - a2) / 2) * s;
  const at = (x, y) => [cx - y * s, cy - x * s];
  const pos = { fl: [a1, t1 / 2], fr: [a1, -t1 / 2], rl: [-a2, t2 / 2], rr: [-a2, -t2 / 2] };
  const fmax = Math.max(1, ...Object.values(wheels).map((w) => Math.hypot(w.fx, w.fy)));
  const k = 60 / fmax;
  // A plan view of a single-seater: narrow nose, wider side pods, rear.
  const outline = [[a1 + 0.45, 0.1], [a1 - 0.2, 0.16], [0.2, 0.42], [-a2 + 0.3, 0.42], [-a2 - 0.25, 0.3]];
  const body = [...outline, ...outline.slice().reverse().map(([x, y]) => [x, -y])].map(([x, y]) => at(x, y));
  let out = `<svg class="car" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" role="img" aria-label="Top view with tyre forces">`;
  out += `<defs><marker id="arrow" viewBox="0 0 10 10" refX="8" refY="5" markerWidth="5" markerHeight="5" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" class="force"/></marker></defs>`;
  out += `<polygon class="body" points="${body.map((q) => q.join(',')).join(' ')}"/>`;
  out += `<line class="body" x1="${at(a1, t1 / 2)[0]}" y1="${at(a1, 0)[1]}" x2="${at(a1, -t1 / 2)[0]}" y2="${at(a1, 0)[1]}"/>`;
  out += `<line class="body" x1="${at(-a2, t2 / 2)[0]}" y1="${at(-a2, 0)[1]}" x2="${at(-a2, -t2 / 2)[0]}" y2="${at(-a2, 0)[1]}"/>`;
  for (const [key] of WHEELS) {
    const w = wheels[key];
    const [X, Y] = at(...pos[key]);
    const d = (w.delta_deg * Math.PI) / 180;
    // wheel frame → car frame: x along the wheel, y to its left
    const fxv = w.fx * Math.cos(d) - w.fy * Math.sin(d);
    const fyv = w.fx * Math.sin(d) + w.fy * Math.cos(d);
    const ex = X - fyv * k;
    const ey = Y - fxv * k;
    out += `<rect class="wheel" x="${X - 5}" y="${Y - 13}" width="10" height="26" rx="2" transform="rotate(${-w.delta_deg} ${X} ${Y})"/>`;
    if (Math.hypot(ex - X, ey - Y) > 2) out += `<line class="force" x1="${X}" y1="${Y}" x2="${ex}" y2="${ey}" marker-end="url(#arrow)"/>`;
    const left = pos[key][1] > 0;
    out += `<text x="${left ? X - 12 : X + 12}" y="${Y + 24}" text-anchor="${left ? 'end' : 'start'}">${key.toUpperCase()} Z ${Math.round(w.z)} N</text>`;
  }
  out += `<text x="${cx}" y="${H - 4}" text-anchor="middle">forward ↑ · ${p.rho >= 0 ? 'left' : 'right'} turn · arrows: tyre forces</text>`;
  out += '</svg>';
  return out;
}
