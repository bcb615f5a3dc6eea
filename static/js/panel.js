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
