// The telemetry tab: a CSV log turned into the math channels of model.md section 10
// by POST /v1/kinematics, plotted against time and as a trajectory, with marked samples.

import * as F from './figures/common.js';
import { theme } from './colors.js';
import { ApiError, Latest, isAbort, postCSV, postJSON } from './api.js';
import * as U from './units.js';
import { showFieldErrors } from './errors.js';
import { downloadChannelsCSV, sampleLogCsv } from './export.js';
import { esc } from './html.js';
import { plotly2d } from './figures/plotly.js';
import * as PathMap from './figures/path-map.js';
import { csvColumns, curvature, mapBody, mapEntries, anyNegative, median, speedsAround } from './transient.js';

const $ = (id) => document.getElementById(id);

const CHANNELS = [
  ['beta_deg', 'β', 'deg', 'β = v/u: vehicle slip angle at G'],
  ['path_radius', 'R<sub>G</sub>', 'm', 'R_G = V²/a_n: radius of curvature of the path of G'],
  ['a_t', 'a<sub>t</sub>', 'm/s²'],
  ['a_n', 'a<sub>n</sub>', 'm/s²'],
  ['r_dot', 'ṙ', 'rad/s²'],
  ['x_n', 'x<sub>N</sub>', 'm', 'x_N = J_z ṙ/(m a_y): how far ahead of G the lateral force acts (0 in a steady turn; needs mass and yaw inertia)'],
  ['v', 'v', 'm/s'],
  ['speed', 'V', 'm/s'],
  ['velocity_center_x', 'S (C<sub>x</sub>)', 'm', 'S = −v/r: where along the car the velocity centre C lies (the point the car turns about; behind G when S < 0)'],
  ['velocity_center_y', 'R (C<sub>y</sub>)', 'm', 'R = u/r: how far sideways the velocity centre C lies'],
  ['accel_center_x', 'x<sub>K</sub>', 'm', 'K, the acceleration centre: the point of the car with zero acceleration (x along the car)'],
  ['accel_center_y', 'y<sub>K</sub>', 'm', 'K, the acceleration centre: the point of the car with zero acceleration (y across the car)'],
  ['a_c_x', 'a<sub>Cx</sub>', 'm/s²'],
  ['a_c_y', 'a<sub>Cy</sub>', 'm/s²'],
  ['psi_deg', 'ψ', 'deg'],
  ['x', 'X', 'm'],
  ['y', 'Y', 'm'],
];
/** The figures of the log over the MAP (ρ–δ and β–ρ). */
const MAP_FIGURES = ['fig-tele-map-rd', 'fig-tele-map-br'];
const DEFAULT_CHANNELS = ['beta_deg', 'path_radius', 'a_t', 'a_n', 'r_dot', 'x_n'];
const plainLabel = (html) => html.replace(/<sub>(.*?)<\/sub>/g, '_$1').replace(/<[^>]+>/g, '');

/** A y range from the 2nd to the 98th percentile (radii and centres blow up on straights), or null for autorange. */
function robustRange(values) {
  const v = values.filter((x) => x != null && Number.isFinite(x)).sort((a, b) => a - b);
  if (v.length < 20) return null;
  const q = (p) => v[Math.min(v.length - 1, Math.max(0, Math.round(p * (v.length - 1))))];
  const lo = q(0.02);
  const hi = q(0.98);
  if (lo === v[0] && hi === v[v.length - 1]) return null;
  const pad = Math.max((hi - lo) * 0.1, 1e-6);
  return [lo - pad, hi + pad];
}

export class Telemetry {
  /**
   * `ctx`: `setup()` and `ax()` of the selected set-up (or null), `units()` the display
   * units, `shown()` whether the tab is shown.
   */
  constructor(ctx) {
    this.ctx = ctx;
    this.overlay = null; // the log's path over the MAP: {path, u0, entries} once its MAP is in
    this.mapping = new Latest();
    this.text = null;
    this.name = '';
    this.channels = null;
    this.marks = [];
    this.edited = new Set();
    this.selected = new Set(DEFAULT_CHANNELS);
    this.generation = 0;
    this.latest = new Latest();
    const box = $('tele-channels');
    for (const [key, label, unit, help] of CHANNELS) {
      const l = document.createElement('label');
      if (help) l.title = help;
      // `label` is this module's own markup (subscripts); the rest is escaped.
      l.innerHTML = `<input type="checkbox" value="${esc(key)}"${this.selected.has(key) ? ' checked' : ''}> ${label} <span class="hint">(${esc(unit)})</span>`;
      box.append(l);
    }
    box.addEventListener('change', (ev) => {
      const c = ev.target;
      if (c.checked) this.selected.add(c.value);
      else this.selected.delete(c.value);
      this.draw();
    });
    $('tele-file').addEventListener('change', async () => {
      const file = $('tele-file').files[0];
      if (!file) return;
      this.load(await file.text(), file.name);
    });
    $('tele-sample').addEventListener('click', () => {
      $('tele-file').value = '';
      this.load(sampleLogCsv(), 'sample figure-eight (synthetic, 100 Hz, 20 s)');
    });
    for (const [id, name] of [['tele-mass', 'mass'], ['tele-yaw', 'yaw_inertia'], ['tele-window', 'r_dot_window_s']]) {
      $(id).addEventListener('change', () => {
        this.edited.add(name);
        if (this.text) this.run();
      });
    }
    $('tele-clear').addEventListener('click', () => {
      this.marks = [];
      this.draw();
    });
    $('tele-download').addEventListener('click', () => this.channels && downloadChannelsCSV(this.channels));
  }

  plot(id) {
    return $(id);
  }

  /** Mass and yaw inertia from the set-up, unless typed in. */
  prefill(setup) {
    if (!setup) return;
    if (!this.edited.has('mass') && Number.isFinite(setup.mass)) $('tele-mass').value = U.compact(setup.mass);
    if (!this.edited.has('yaw_inertia') && Number.isFinite(setup.yaw_inertia)) $('tele-yaw').value = U.compact(setup.yaw_inertia);
  }

  shown() {
    this.prefill(this.ctx.setup());
    if (this.channels) this.draw();
    if (this.channels && this.mapDirty) {
      this.mapDirty = false;
      this.overMap();
    }
  }

  load(text, name) {
    this.text = text;
    this.name = name;
    this.marks = [];
    this.run();
  }

  query() {
    const q = new URLSearchParams();
    for (const [id, name] of [['tele-mass', 'mass'], ['tele-yaw', 'yaw_inertia'], ['tele-window', 'r_dot_window_s']]) {
      const v = $(id).value.trim();
      if (v !== '') q.set(name, v);
    }
    return q.toString();
  }

  async run() {
    const generation = ++this.generation;
    const status = $('tele-status');
    const error = $('tele-error');
    status.textContent = `Computing the channels of ${this.name}…`;
    document.body.dataset.telemetry = 'computing';
    try {
      const channels = await this.latest.run((signal) => postCSV(`/v1/kinematics?${this.query()}`, this.text, signal));
      if (generation !== this.generation) return;
      this.channels = channels;
      showFieldErrors($('tele-form'), []);
      error.hidden = true;
      const n = channels.t.length;
      const span = n ? channels.t[n - 1] - channels.t[0] : 0;
      status.textContent = `${this.name}: ${U.thousands(n)} samples over ${U.fmt(span, 2)} s.`;
      $('tele-download').disabled = false;
      this.overlay = null; // the MAP of the log before: computed again for this one
      await this.draw();
      document.body.dataset.telemetry = 'ready';
      this.overMap(generation);
    } catch (err) {
      if (generation !== this.generation || isAbort(err)) return;
      const fields = err instanceof ApiError && err.fields.length ? err.fields : [];
      const rest = showFieldErrors($('tele-form'), fields);
      const lines = fields.length ? rest.map((f) => (f.path ? `${f.path}: ${f.message}` : f.message)) : [err.message];
      // The plots of an earlier log would pass for this one's.
      await this.clear();
      error.textContent = `${this.name} was not read. ${lines.join(' · ')}`;
      error.hidden = lines.length === 0;
      status.textContent = '';
      document.body.dataset.telemetry = 'error';
    }
  }

  /** Forgets the channels shown: empty plots, no marks, nothing to download. */
  async clear() {
    this.channels = null;
    this.marks = [];
    $('tele-download').disabled = true;
    $('tele-clear').disabled = true;
    $('tele-marks').replaceChildren();
    this.overlay = null;
    this.mapping.abort();
    $('tele-map-status').textContent = '';
    document.body.dataset.teleMap = 'none';
    const Plotly = await plotly2d();
    for (const id of ['fig-tele-time', 'fig-tele-xy', ...MAP_FIGURES]) {
      const el = $(id);
      Plotly.purge(el); // also its click handler: bound again on the next draw
      delete el.dataset.teleBound;
      el.classList.add('empty');
    }
  }

  async draw() {
    const c = this.channels;
    if (!c || !this.ctx.shown()) return;
    await Promise.all([this.drawTime(), this.drawXY(), this.drawMap()]);
    this.table();
    $('tele-clear').disabled = this.marks.length === 0;
  }

  async drawTime() {
    const c = this.channels;
    const t = theme();
    const chosen = CHANNELS.filter(([key]) => this.selected.has(key));
    const n = Math.max(chosen.length, 1);
    const el = this.plot('fig-tele-time');
    el.style.height = `${Math.max(360, 110 * n + 60)}px`;
    const traces = [];
    const lay = F.layout({ hovermode: 'x', margin: { l: 64, r: 12, t: 10, b: 40 }, uirevision: 'telemetry' });
    const gap = 0.03;
    chosen.forEach(([key, label, unit], k) => {
      const ax = k === 0 ? '' : String(k + 1);
      const lo = 1 - (k + 1) / n + gap / 2;
      const hi = 1 - k / n - gap / 2;
      const range = robustRange(c[key]);
      lay[`yaxis${ax}`] = F.axis(`${label} (${unit})`, { domain: [Math.max(0, lo), Math.min(1, hi)], anchor: 'x', ...(range ? { range, autorange: false } : {}) });
      traces.push({
        type: 'scatter',
        mode: 'lines',
        x: c.t,
        y: c[key],
        yaxis: `y${ax}`,
        line: { color: t.accent, width: 1.3 },
        meta: { role: 'channel', channel: key },
        hovertemplate: `${plainLabel(label)} = %{y:.4g} ${unit}<extra>t = %{x:.2f} s</extra>`,
      });
      traces.push({
        type: 'scatter',
        mode: 'markers',
        x: this.marks.map((m) => c.t[m]),
        y: this.marks.map((m) => c[key][m]),
        yaxis: `y${ax}`,
        marker: { color: t.bg, size: 9, line: { color: '#e8590c', width: 2.5 } },
        meta: { role: 'mark' },
        hoverinfo: 'skip',
      });
    });
    lay.xaxis = F.axis('t (s)', { anchor: chosen.length > 1 ? `y${chosen.length}` : 'y' });
    await F.draw(el, 'telemetry-time', traces, lay);
    this.bindClick(el);
  }

  async drawXY() {
    const c = this.channels;
    const t = theme();
    const el = this.plot('fig-tele-xy');
    const traces = [
      {
        type: 'scatter',
        mode: 'lines',
        x: c.x,
        y: c.y,
        customdata: c.t,
        line: { color: t.accent, width: 1.6 },
        meta: { role: 'trajectory' },
        hovertemplate: 'X = %{x:.1f} m, Y = %{y:.1f} m<extra>t = %{customdata:.2f} s</extra>',
      },
      { type: 'scatter', mode: 'markers', x: [c.x[0]], y: [c.y[0]], marker: { symbol: 'triangle-up', size: 10, color: t.fg }, meta: { role: 'start' }, hovertemplate: 'start<extra></extra>' },
      {
        type: 'scatter',
        mode: 'markers+text',
        x: this.marks.map((m) => c.x[m]),
        y: this.marks.map((m) => c.y[m]),
        text: this.marks.map((_, k) => String(k + 1)),
        textposition: 'top right',
        textfont: { color: t.fg, size: 11 },
        marker: { color: t.bg, size: 10, line: { color: '#e8590c', width: 2.5 } },
        meta: { role: 'mark' },
        hoverinfo: 'skip',
      },
    ];
    const lay = F.layout({
      uirevision: 'telemetry-xy',
      xaxis: F.axis('X (m)'),
      yaxis: F.axis('Y (m)', { scaleanchor: 'x', scaleratio: 1 }),
    });
    await F.draw(el, 'telemetry-trajectory', traces, lay);
    this.bindClick(el);
  }

  /**
   * The log over the MAP: with a steer channel (`delta_deg`), the log's (δ, ρ = r/u) and
   * (ρ, β) against the ρ–δ and β–ρ MAPs of the selected set-up at the log's median
   * speed (and 5, 10 m/s either side), coloured by time. `generation`: the log's run.
   */
  async overMap(generation = this.generation) {
    const status = $('tele-map-status');
    const c = this.channels;
    if (!c) return;
    // The path of the log before (or of the set-up before) would pass for this one's.
    await this.clearMap();
    const log = csvColumns(this.text, ['u', 'r', 'delta_deg']);
    if (!log.delta_deg || !log.u || !log.r) {
      this.overlay = null;
      status.textContent = 'This log has no delta_deg (steer) column: no path over the MAP.';
      document.body.dataset.teleMap = 'none';
      return;
    }
    const u0 = Number.parseFloat(median(log.u).toFixed(3));
    const path = { t: c.t, x: log.delta_deg, y: curvature(log.r, log.u), u: log.u, beta: c.beta_deg };
    const setup = this.ctx.setup();
    const ax = this.ctx.ax ? this.ctx.ax() : 0;
    status.textContent = `Computing the MAP at the log's median speed, ${U.fmt(u0, 1)} m/s…`;
    document.body.dataset.teleMap = 'computing';
    try {
      const map = await this.mapping.run((signal) => postJSON('/v1/map', mapBody(setup, ax, speedsAround(u0), log.delta_deg), signal));
      if (generation !== this.generation) return;
      this.overlay = { u0, path, entries: mapEntries(map, anyNegative(log.delta_deg)), samples: c.t.length };
      await this.drawMap();
      status.textContent = '';
      this.mapStatus();
      document.body.dataset.teleMap = 'ready';
    } catch (err) {
      if (generation !== this.generation || isAbort(err)) return;
      this.overlay = null;
      status.textContent = `No MAP to draw the log over: ${err.message}`;
      document.body.dataset.teleMap = 'error';
    }
  }

  /** Empties the figures of the log over the MAP. */
  async clearMap() {
    this.overlay = null;
    const Plotly = await plotly2d();
    for (const id of MAP_FIGURES) {
      Plotly.purge($(id));
      $(id).classList.add('empty');
    }
  }

  /** Says what the MAP figures show, in the display units. */
  mapStatus() {
    if (!this.overlay) return;
    const u = this.ctx.units ? this.ctx.units() : new U.Units();
    $('tele-map-status').textContent = `${U.thousands(this.overlay.samples)} samples over the MAP of the selected set-up at the log's median speed, ${u.fmtSpeed(this.overlay.u0)} (the thick line).`;
  }

  /** The selected set-up changed: its MAP under the log again. */
  setupChanged() {
    if (!this.channels) return;
    this.overlay = null;
    this.mapDirty = !this.ctx.shown();
    if (!this.mapDirty) this.overMap();
  }

  async drawMap() {
    const o = this.overlay;
    if (!o || !this.ctx.shown()) return;
    const units = this.ctx.units ? this.ctx.units() : new U.Units();
    this.mapStatus();
    await Promise.all([
      PathMap.render($('fig-tele-map-rd'), 'telemetry-rho-delta', { plane: 'rho-delta', entries: o.entries, u0: o.u0, path: o.path, label: 'log', units }),
      PathMap.render($('fig-tele-map-br'), 'telemetry-beta-rho', { plane: 'beta-rho', entries: o.entries, u0: o.u0, path: { ...o.path, x: o.path.y, y: o.path.beta }, label: 'log', units }),
    ]);
  }

  bindClick(el) {
    if (el.dataset.teleBound === '1') return;
    el.dataset.teleBound = '1';
    el.on('plotly_click', (ev) => {
      const p = (ev.points || []).find((q) => ['channel', 'trajectory'].includes(q.data.meta?.role));
      if (!p) return;
      const k = p.pointIndex;
      if (!this.marks.includes(k)) this.marks.push(k);
      this.draw();
    });
  }

  table() {
    const c = this.channels;
    const wrap = $('tele-marks');
    if (!this.marks.length) {
      wrap.innerHTML = '<p class="hint">No marked sample yet.</p>';
      return;
    }
    const cols = [['t', 't', 's'], ...CHANNELS.filter(([key]) => key in c)];
    const head = `<tr><th>#</th><th>sample</th>${cols.map(([, label, unit]) => `<th>${label} <span class="unit">${unit}</span></th>`).join('')}<th>ṙ estimated</th></tr>`;
    const digits = (key) => (key === 't' ? 2 : ['path_radius', 'velocity_center_x', 'velocity_center_y', 'accel_center_x', 'accel_center_y', 'x', 'y'].includes(key) ? 1 : 3);
    const rows = this.marks
      .map((m, k) => `<tr data-sample="${m}"><td>${k + 1}</td><td>${m}</td>${cols.map(([key]) => `<td data-channel="${key}">${U.fmt(c[key][m], digits(key))}</td>`).join('')}<td>${c.r_dot_estimated?.[m] ? 'yes' : 'no'}</td></tr>`)
      .join('');
    wrap.innerHTML = `<table class="quant marks"><thead>${head}</thead><tbody>${rows}</tbody></table>`;
  }
}
