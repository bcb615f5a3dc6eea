// The YMD tab: the yaw moment diagram of the selected set-up at one speed
// (POST /v1/ymd, model §16): C_N = N/(m g l) against ã_y, lines of constant β (blues)
// and of constant δ (oranges), the trim points (N = 0, the steady states) joined and
// marked, and the key figures in a small table.

import * as F from './figures/common.js';
import { ApiError, Latest, isAbort, postJSON } from './api.js';
import { fmt } from './units.js';
import { theme } from './colors.js';
import { esc } from './html.js';

const $ = (id) => document.getElementById(id);

/** The inputs of the request: [element id, member, part of a range or null]. */
const INPUTS = [
  ['ymd-u', 'u', null],
  ['ymd-beta-from', 'beta_deg', 'from'], ['ymd-beta-to', 'beta_deg', 'to'], ['ymd-beta-step', 'beta_deg', 'step'],
  ['ymd-delta-from', 'steer_deg', 'from'], ['ymd-delta-to', 'steer_deg', 'to'], ['ymd-delta-step', 'steer_deg', 'step'],
];

/** The k-th of n lines of a colour family (hue, deg): light to dark as the angle grows. */
function shade(hue, k, n) {
  const t = n > 1 ? k / (n - 1) : 0.5;
  return `hsl(${hue}, 70%, ${Math.round(72 - 40 * t)}%)`;
}
const BETA_HUE = 212;
const DELTA_HUE = 24;

export class Ymd {
  /**
   * `ctx`: `setup()` and `ax()` (m/s²) of the selected set-up, `units()` the display
   * units, `shown()` whether the tab is shown.
   */
  constructor(ctx) {
    this.ctx = ctx;
    this.result = null;
    this.latest = new Latest();
    $('ymd-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.compute();
    });
  }

  /** The tab is shown: a first diagram, or the last one redrawn. */
  shown() {
    if (this.result) this.draw();
    else this.compute();
  }

  /** The selected set-up changed: its diagram is computed again when shown. */
  setupChanged() {
    this.result = null;
    if (this.ctx.shown()) this.compute();
  }

  /** The request body from the form (numbers as typed: the server checks them). */
  body() {
    const body = { setup: this.ctx.setup(), longitudinal_acceleration: this.ctx.ax() };
    for (const [id, member, part] of INPUTS) {
      const value = $(id).valueAsNumber;
      const v = Number.isFinite(value) ? value : null;
      if (part) body[member] = { ...body[member], [part]: v };
      else body[member] = v;
    }
    return body;
  }

  async compute() {
    const status = $('ymd-status');
    const errors = $('ymd-errors');
    for (const [id] of INPUTS) $(id).closest('.inline-field').classList.remove('has-error');
    status.textContent = 'Computing the yaw moment diagram…';
    document.body.dataset.ymd = 'computing';
    try {
      const result = await this.latest.run((signal) => postJSON('/v1/ymd', this.body(), signal));
      this.result = result;
      errors.hidden = true;
      errors.replaceChildren();
      const points = result.constant_beta.reduce((n, l) => n + l.points.ay.length, 0);
      status.textContent = `${points} points, ${result.trim.ay.length} trim points, ${fmt(result.stats.time_ms, 0)} ms.`;
      await this.draw();
      document.body.dataset.ymd = 'ready';
    } catch (err) {
      if (isAbort(err)) return;
      this.fail(err);
    }
  }

  /** Shows why the diagram could not be computed: each field's error at its input. */
  fail(err) {
    const fields = err instanceof ApiError ? err.fields : [];
    const lines = [];
    for (const f of fields) {
      const input = INPUTS.find(([, member, part]) => f.path === (part ? `${member}.${part}` : member) || f.path === member);
      if (input) $(input[0]).closest('.inline-field').classList.add('has-error');
      lines.push(`${f.path}: ${f.message}`);
    }
    const errors = $('ymd-errors');
    const head = document.createElement('p');
    head.textContent = fields.length ? 'The diagram cannot be computed:' : err.message;
    const list = document.createElement('ul');
    list.replaceChildren(...lines.map((l) => {
      const li = document.createElement('li');
      li.textContent = l;
      return li;
    }));
    errors.replaceChildren(head, list);
    errors.hidden = false;
    $('ymd-status').textContent = '';
    document.body.dataset.ymd = 'error';
  }

  /** The traces of the diagram in display units `u`. */
  traces(u) {
    const r = this.result;
    // x is ã_y in SI (m/s²), as in every figure: the axis ticks and the hover text
    // say the display unit, so a change of units leaves the data alone.
    const digits = u.accUnit === 'g' ? 3 : 2;
    const hover = 'β = %{customdata[0]:.2f}°, δ = %{customdata[1]:.2f}°<br>ã<sub>y</sub> = %{text} ' + esc(u.accLabel())
      + '<br>N = %{customdata[2]:.0f} N m (C<sub>N</sub> = %{y:.4f})<extra>%{meta}</extra>';
    const line = (l, color, meta, width) => ({
      type: 'scatter',
      mode: 'lines',
      x: l.points.ay,
      y: l.points.cn,
      text: F.cachedText(l.points.ay, digits, u),
      customdata: l.points.ay.map((_, k) => [l.points.beta_deg[k], l.points.delta_deg[k], l.points.yaw_moment[k]]),
      meta,
      line: { color, width },
      hovertemplate: hover,
    });
    const nb = r.constant_beta.length;
    const nd = r.constant_steer.length;
    const beta = r.constant_beta.map((l, k) => ({ ...line(l, shade(BETA_HUE, k, nb), `β = ${fmt(l.beta_deg, 2)}°`, 1.4), name: 'constant β', legendgroup: 'beta', showlegend: k === 0 }));
    const steer = r.constant_steer.map((l, k) => ({ ...line(l, shade(DELTA_HUE, k, nd), `δ = ${fmt(l.delta_deg, 2)}°`, 1.4), name: 'constant δ', legendgroup: 'delta', showlegend: k === 0 }));
    const t = r.trim;
    const fg = theme().fg;
    // The trim points joined in steer order (one per δ on the primary branch; a
    // second crossing past a fold is marked but joined apart).
    const order = t.ay.map((_, k) => k).sort((a, b) => t.delta_deg[a] - t.delta_deg[b] || t.beta_deg[a] - t.beta_deg[b]);
    const trim = {
      type: 'scatter',
      mode: 'lines+markers',
      x: order.map((k) => t.ay[k]),
      y: order.map(() => 0),
      text: order.map((k) => fmt(u.acc(t.ay[k]), digits + 1)),
      customdata: order.map((k) => [t.beta_deg[k], t.delta_deg[k], 0, t.dn_dbeta[k], t.dn_ddelta[k]]),
      meta: 'trim (N = 0)',
      name: 'trim (N = 0)',
      line: { color: fg, width: 1, dash: 'dot' },
      marker: { size: 7, color: fg, symbol: 'circle-open', line: { width: 1.6 } },
      hovertemplate: 'trim: β = %{customdata[0]:.3f}°, δ = %{customdata[1]:.2f}°<br>ã<sub>y</sub> = %{text} ' + esc(u.accLabel())
        + '<br>∂N/∂β = %{customdata[3]:.4s} N m/rad<br>∂N/∂δ = %{customdata[4]:.4s} N m/rad<extra></extra>',
    };
    return [...beta, ...steer, trim];
  }

  async draw() {
    if (!this.result || !this.ctx.shown()) return;
    const u = this.ctx.units();
    const all = this.result.constant_beta.flatMap((l) => l.points.ay);
    const [lo, hi] = [Math.min(0, ...all), Math.max(0, ...all)];
    const lay = F.layout({
      xaxis: F.axis(`lateral acceleration ã<sub>y</sub> (${esc(u.accLabel())})`, F.ticksIn(lo, hi, u.accFactor)),
      yaxis: F.axis('yaw moment coefficient C<sub>N</sub> = N/(m g l) (–)'),
      showlegend: true,
      legend: { x: 0.01, y: 0.01, yanchor: 'bottom', bgcolor: 'rgba(0,0,0,0)', font: { size: 11 } },
    }, `ymd-${u.key}`);
    await F.draw($('fig-ymd'), 'ymd', this.traces(u), lay);
    this.table(u);
  }

  /** The key figures: the largest ã_y, the largest trimmed ã_y, the derivatives at the trim of the smallest steer. */
  table(u) {
    const r = this.result;
    const acc = (a) => `${fmt(u.acc(a), u.accUnit === 'g' ? 3 : 2)} <span class="unit">${esc(u.accLabel())}</span>`;
    const deg = (d) => `${fmt(d, 2)}°`;
    const rows = [];
    if (r.max_ay) rows.push(['largest ã<sub>y</sub> of the grid', acc(r.max_ay.ay), `β ${deg(r.max_ay.beta_deg)}, δ ${deg(r.max_ay.delta_deg)}`]);
    if (r.max_trim_ay) {
      rows.push([`largest trimmed ã<sub>y</sub> (the MAP limit${r.max_trim_ay.limit_is_bound ? ', at least' : ''})`, acc(r.max_trim_ay.ay), `β ${deg(r.max_trim_ay.beta_deg)}, δ ${deg(r.max_trim_ay.delta_deg)}`]);
    }
    const t = r.trim;
    const nonzero = t.delta_deg.map((d, k) => k).filter((k) => t.delta_deg[k] !== 0);
    if (nonzero.length) {
      const k = nonzero.reduce((a, b) => (Math.abs(t.delta_deg[b]) < Math.abs(t.delta_deg[a]) ? b : a));
      const at = `trim at δ ${deg(t.delta_deg[k])} (β ${fmt(t.beta_deg[k], 3)}°)`;
      const sci = (x) => (x == null ? '–' : x.toExponential(4).replace('e+', ' × 10^').replace(/\^(\d+)/, '<sup>$1</sup>'));
      rows.push(['stability derivative ∂N/∂β', `${sci(t.dn_dbeta[k])} <span class="unit">N m/rad</span>`, at]);
      rows.push(['control derivative ∂N/∂δ', `${sci(t.dn_ddelta[k])} <span class="unit">N m/rad</span>`, at]);
    }
    rows.push(['trim points', String(t.ay.length), `at ${fmt(r.u, 1)} m/s`]);
    $('ymd-table').innerHTML = `<table class="quant ymd-key"><tbody>${rows.map(([a, b, c]) => `<tr><th>${a}</th><td>${b}</td><td>${c}</td></tr>`).join('')}</tbody></table>`;
  }
}
