// The Manoeuvre tab: the full model (7.30) driven through a manoeuvre from a steady
// turn of the selected set-up (POST /v1/simulate, model §17), drawn as time histories,
// the trajectory of G, the path (δ, ρ = r/u) over the ρ–δ MAP at the starting speed
// (a small MAP around it, POST /v1/map) coloured by time, and the frequency response
// at the starting steady state as a Bode plot (POST /v1/frequency-response).

import * as F from './figures/common.js';
import * as T from './transient.js';
import { ApiError, Latest, isAbort, postJSON } from './api.js';
import { ENTRY_COLORS, theme } from './colors.js';
import * as PathMap from './figures/path-map.js';
import { fieldMessage } from './field-words.js';
import { esc } from './html.js';
import { compact, fmt, thousands } from './units.js';
import { plotly2d } from './figures/plotly.js';
import { colorBars } from './figures/colorbar.js';

const $ = (id) => document.getElementById(id);
const FIGURES = ['fig-man-time', 'fig-man-map', 'fig-man-xy', 'fig-man-bode'];

export class Manoeuvre {
  /**
   * `ctx`: `setup()` and `ax()` (m/s²) of the selected set-up, `units()` the display
   * units, `shown()` whether the tab is shown.
   */
  constructor(ctx) {
    this.ctx = ctx;
    this.result = null; // the last run's {sim, freq, map, entries, type, u0, delta0}
    this.runs = 0; // runs started: a run's answer is shown only if no run started after it
    this.latest = new Latest();
    this.doc = null;
    this.units = ctx.units();
    this.dirty = true; // the figures do not show the form (or nothing ran yet)
    this.build();
    $('man-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.run(performance.now());
    });
    $('man-type').addEventListener('change', () => {
      // Each manoeuvre has its own usual length.
      $('man-duration').value = String(T.MANOEUVRES[this.type()].duration);
      this.showType();
      this.edited();
    });
  }

  type() {
    return $('man-type').value;
  }

  /** The inputs, from transient.js's list (one place says their labels, units and paths). */
  build() {
    const select = $('man-type');
    select.innerHTML = Object.entries(T.MANOEUVRES).map(([k, m]) => `<option value="${esc(k)}">${esc(m.label)}</option>`).join('');
    const box = $('man-fields');
    for (const def of T.INPUTS) {
      const el = document.createElement('div');
      el.className = 'inline-field';
      el.dataset.field = def.path;
      el.dataset.input = def.id;
      if (def.for) el.dataset.for = def.for.join(' ');
      el.innerHTML = `<label for="${esc(def.id)}">${esc(def.label)} <span class="unit">${esc(def.unit)}</span></label>`
        + `<input id="${esc(def.id)}" type="number" step="any" value="${esc(def.value)}" autocomplete="off">`
        + '<div class="field-error" role="alert"></div>';
      box.append(el);
      el.querySelector('input').addEventListener('change', () => {
        this.check(def);
        this.edited();
      });
    }
    this.showType();
    this.showUnits();
  }

  /** Shows the inputs of the selected manoeuvre only. */
  showType() {
    const type = this.type();
    for (const def of T.INPUTS) $(def.id).closest('.inline-field').hidden = !T.usedBy(def, type);
  }

  /** The labels' units and the inputs' bounds in the display units. */
  showUnits() {
    for (const def of T.INPUTS) {
      const input = $(def.id);
      input.closest('.inline-field').querySelector('label .unit').textContent = T.unitOf(def, this.units);
      const b = T.toDisplay(T.boundsFor(this.doc, def), def, this.units);
      const num = (x) => (x == null || !Number.isFinite(x) ? '' : String(Number.parseFloat(x.toPrecision(10))));
      input.min = num(b?.min);
      input.max = num(b?.max);
      const rule = T.ruleText(def, T.boundsFor(this.doc, def), this.units);
      input.title = rule ? `${rule}${def.rule ? '' : ' (the server\'s bounds)'}` : '';
    }
  }

  /** Takes the inputs' bounds from the served OpenAPI document (null: none known; the server still checks). */
  setBounds(doc) {
    this.doc = doc;
    this.showUnits();
  }

  /** The display units changed: the typed speed keeps its meaning (converted), the figures redraw. */
  setUnits(units) {
    const before = this.units;
    this.units = units;
    if (before.key !== units.key) {
      for (const def of T.INPUTS.filter((d) => d.speed)) {
        const input = $(def.id);
        const v = Number(input.value);
        if (input.value.trim() !== '' && Number.isFinite(v)) input.value = compact(units.speed(before.speedSI(v)));
      }
      this.showUnits();
    }
    this.draw();
  }

  /** Reads input `def`; shows its problem at it (or clears it); answers the value or null. */
  check(def) {
    const input = $(def.id);
    const got = T.readInput(def, input.value, { bad: input.validity.badInput, bounds: T.boundsFor(this.doc, def), units: this.units });
    this.mark(def.id, got.problem || '');
    return got;
  }

  /** Marks input `id` with `message` ('' clears it). */
  mark(id, message) {
    const el = $(id).closest('.inline-field');
    el.classList.toggle('has-error', message !== '');
    el.querySelector('.field-error').textContent = message;
    $(id).toggleAttribute('aria-invalid', message !== '');
  }

  /** An input changed: the figures no longer show the form. */
  edited() {
    this.dirty = true;
    this.outdated();
  }

  outdated() {
    const stale = this.result != null && this.dirty;
    $('man-plots').classList.toggle('outdated', stale);
    $('man-outdated').hidden = !stale;
  }

  /** The tab is shown: a first run, or the last one redrawn. */
  shown() {
    if (!this.result && this.dirty) this.run(performance.now());
    else this.draw();
  }

  /** The selected set-up changed: its manoeuvre runs again (now if shown, else when shown). */
  setupChanged() {
    this.dirty = true;
    if (this.result) this.outdated();
    if (this.ctx.shown()) this.run(performance.now());
    else this.result = null;
  }

  /** The values of the inputs of the selected manoeuvre (API units), or null with every problem shown. */
  read() {
    const type = this.type();
    const values = {};
    const problems = [];
    for (const def of T.INPUTS) {
      if (!T.usedBy(def, type)) {
        this.mark(def.id, '');
        continue;
      }
      const got = this.check(def);
      if (got.problem) problems.push(got.problem);
      else values[def.id] = got.value;
    }
    return problems.length ? { problems } : { values };
  }

  /** Runs the manoeuvre of the form; `started`: when the user asked (the status measures from there). */
  async run(started) {
    const status = $('man-status');
    const { values, problems } = this.read();
    if (problems) {
      this.latest.abort();
      $('man-errors').hidden = true;
      status.textContent = `Not run: ${problems.join('; ')}.`;
      status.classList.add('error');
      document.body.dataset.manoeuvre = 'error';
      return;
    }
    const type = this.type();
    const setup = this.ctx.setup();
    const ax = this.ctx.ax();
    const run = ++this.runs;
    status.textContent = 'Running the manoeuvre…';
    status.classList.remove('error');
    document.body.dataset.manoeuvre = 'computing';
    $('man-errors').hidden = true;
    try {
      const result = await this.latest.run((signal) => this.fetchAll(setup, ax, type, values, signal));
      if (run !== this.runs) return;
      this.result = result;
      this.dirty = false;
      this.outdated();
      const drawn = await this.draw();
      if (run !== this.runs) return;
      const s = result.sim;
      const seconds = ((performance.now() - started) / 1000).toFixed(2);
      status.textContent = `Done in ${seconds} s (click to the last figure drawn): ${thousands(s.series.t.length)} samples over ${fmt(s.series.t[s.series.t.length - 1], 2)} s, ${thousands(s.stats.steps)} steps (${s.stats.rejected_steps} rejected), ${fmt(s.stats.time_ms, 0)} ms on the server.`;
      document.body.dataset.manoeuvre = drawn ? 'ready' : 'hidden';
    } catch (err) {
      if (isAbort(err) || run !== this.runs) return;
      await this.fail(err, type);
    }
  }

  /**
   * The three answers of a run (and, for a power-on exit, the initial steady state's
   * ω_h first): all with the same signal, so a new run aborts every one of them.
   */
  async fetchAll(setup, ax, type, v, signal) {
    let omegaH0 = null;
    if (type === 'power_on') {
      const point = await postJSON('/v1/solve', { setup, longitudinal_acceleration: ax, u: v['man-u'], delta_deg: v['man-delta0'] }, signal);
      omegaH0 = point.omega_h;
    }
    const body = T.simulateBody(setup, ax, type, v, omegaH0);
    const speeds = T.speedsAround(v['man-u']);
    const steers = T.steerExtent(type, v);
    const [sim, freq, map] = await Promise.all([
      postJSON('/v1/simulate', body, signal),
      postJSON('/v1/frequency-response', T.frequencyBody(setup, ax, v['man-u'], v['man-delta0']), signal),
      postJSON('/v1/map', T.mapBody(setup, ax, speeds, steers), signal),
    ]);
    return { sim, freq, map, type, u0: v['man-u'], delta0: v['man-delta0'], entries: T.mapEntries(map, T.anyNegative(sim.series.delta_deg)) };
  }

  /** Why the run failed: each field's error at its input in the form's words, the rest below the form; no figures of another run. */
  async fail(err, type) {
    this.result = null;
    this.dirty = true;
    this.outdated();
    const fields = err instanceof ApiError ? err.fields : [];
    const rest = [];
    const at = new Map();
    for (const f of fields) {
      const id = T.inputOfError(f.path, type);
      const def = T.INPUTS.find((d) => d.id === id);
      if (!def) {
        rest.push(f.path ? `${f.path}: ${f.message}` : f.message);
        continue;
      }
      const text = fieldMessage(T.toDisplay(f, def, this.units), { label: def.label, unit: T.unitOf(def, this.units) });
      at.set(id, [...(at.get(id) || []), text]);
    }
    for (const [id, list] of at) this.mark(id, list.join('; '));
    if (!fields.length) rest.push(err.message);
    const box = $('man-errors');
    box.textContent = rest.length ? `The manoeuvre was not run. ${rest.join(' · ')}` : '';
    box.hidden = rest.length === 0;
    const status = $('man-status');
    status.textContent = at.size ? `Not run: ${[...at.values()].flat().join('; ')}.` : 'Not run: see the message below.';
    status.classList.add('error');
    await this.clear();
    document.body.dataset.manoeuvre = 'error';
  }

  /** Empty figures: those of an earlier run would pass for this one's. */
  async clear() {
    const Plotly = await plotly2d();
    for (const id of FIGURES) {
      const el = $(id);
      Plotly.purge(el);
      el.classList.add('empty');
      colorBars(el, [], theme(), F.MARGIN);
    }
  }

  /** Draws the four figures of the last run in the display units (the data stay SI); false when the tab is hidden. */
  async draw() {
    if (!this.result || !this.ctx.shown()) return false;
    const u = this.units;
    await Promise.all([this.drawTime(u), this.drawMap(u), this.drawXY(u), this.drawBode(u)]);
    return true;
  }

  async drawTime(u) {
    const s = this.result.sim.series;
    const t = theme();
    const rows = [
      ['steering_wheel_deg', 'δ<sub>v</sub> (deg)', 'δ_v = %{y:.2f}°'],
      ['r', 'r (rad/s)', 'r = %{y:.4f} rad/s'],
      ['beta_deg', 'β (deg)', 'β = %{y:.3f}°'],
      ['ay', `a<sub>y</sub> (${esc(u.accLabel())})`, 'a_y = %{text}'],
      ['u', `u (${esc(u.speedLabel())})`, 'u = %{text}'],
    ];
    const n = rows.length;
    const gap = 0.035;
    const lay = F.layout({ hovermode: 'x', margin: { l: 64, r: 14, t: 8, b: 40 } }, `man-time-${u.key}`);
    const traces = rows.map(([key, title, hover], k) => {
      const ax = k === 0 ? '' : String(k + 1);
      const ys = s[key];
      let lo = Infinity;
      let hi = -Infinity;
      for (const y of ys) {
        if (y < lo) lo = y;
        if (y > hi) hi = y;
      }
      const factor = key === 'ay' ? u.accFactor : key === 'u' ? u.speedFactor : 1;
      const ticks = factor !== 1 && hi > lo ? F.ticksIn(lo, hi, factor, null, 3) : { nticks: 4 };
      lay[`yaxis${ax}`] = F.axis(title, { domain: [Math.max(0, 1 - (k + 1) / n + gap / 2), Math.min(1, 1 - k / n - gap / 2)], anchor: 'x', ...ticks });
      const text = key === 'ay' ? ys.map((x) => `${fmt(u.acc(x), u.accDigits() + 1)} ${u.accLabel()}`)
        : key === 'u' ? ys.map((x) => `${fmt(u.speed(x), 2)} ${u.speedLabel()}`) : undefined;
      return {
        type: 'scatter', mode: 'lines', x: s.t, y: ys, yaxis: `y${ax}`, text,
        line: { color: t.accent, width: 1.5 },
        hovertemplate: `${hover}<extra>t = %{x:.3f} s</extra>`,
        meta: { role: 'series', channel: key },
      };
    });
    lay.xaxis = F.axis('t (s)', { anchor: `y${n}` });
    await F.draw($('fig-man-time'), 'manoeuvre-time', traces, lay);
  }

  drawMap(u) {
    const r = this.result;
    const s = r.sim.series;
    const path = { t: s.t, x: s.delta_deg, y: s.rho, u: s.u, beta: s.beta_deg };
    return PathMap.render($('fig-man-map'), 'manoeuvre-map', { plane: 'rho-delta', entries: r.entries, u0: r.u0, path, label: 'manoeuvre', units: u });
  }

  async drawXY(u) {
    const tr = this.result.sim.trajectory;
    const s = this.result.sim.series;
    const th = theme();
    const keep = T.pathIndices(s.t.length);
    const ts = keep.map((k) => s.t[k]);
    const traces = [
      { type: 'scatter', mode: 'lines', x: tr.x, y: tr.y, line: { color: th.muted, width: 1 }, hoverinfo: 'skip', meta: { role: 'trajectory-line' } },
      {
        type: 'scatter', mode: 'markers', x: keep.map((k) => tr.x[k]), y: keep.map((k) => tr.y[k]),
        customdata: keep.map((k) => [s.t[k], tr.psi_deg[k]]),
        marker: PathMap.byTime(ts, 4),
        hovertemplate: 'X = %{x:.1f} m, Y = %{y:.1f} m, ψ = %{customdata[1]:.1f}°<extra>t = %{customdata[0]:.2f} s</extra>',
        meta: { role: 'trajectory' },
      },
      { type: 'scatter', mode: 'markers', x: [tr.x[0]], y: [tr.y[0]], marker: { symbol: 'triangle-right', size: 11, color: th.fg }, hovertemplate: 'start<extra></extra>', meta: { role: 'start' } },
    ];
    const lay = F.layout({
      xaxis: F.axis('X (m)'),
      yaxis: F.axis('Y (m)', { scaleanchor: 'x', scaleratio: 1 }),
    }, 'man-xy');
    await F.draw($('fig-man-xy'), 'manoeuvre-trajectory', traces, lay, [PathMap.timeBar(ts[0], ts[ts.length - 1], { y: 0, len: 1 })]);
  }

  async drawBode(u) {
    const f = this.result.freq;
    const hz = f.frequency_hz;
    const [cr, ca, cb] = ENTRY_COLORS;
    // The legend above the plots: inside any of them it would cover a curve on a phone.
    const lay = F.layout({ hovermode: 'x', margin: { l: 64, r: 14, t: 30, b: 40 }, showlegend: true, legend: { orientation: 'h', x: 0, y: 1.005, yanchor: 'bottom', bgcolor: 'rgba(0,0,0,0)', font: { size: 11 } } }, `man-bode-${u.key}`);
    const parts = [
      ['yaw_rate', 'r/δ<sub>v</sub> (1/s)', cr, 1, 'yaw rate r'],
      ['ay', `a<sub>y</sub>/δ<sub>v</sub> (${esc(u.accLabel())}/rad)`, ca, u.accFactor, 'a<sub>y</sub> = v̇ + ur'],
      ['beta', 'β/δ<sub>v</sub> (rad/rad)', cb, 1, 'β'],
    ];
    const rows = parts.length + 1;
    const gap = 0.045;
    const domain = (k) => [Math.max(0, 1 - (k + 1) / rows + gap / 2), Math.min(1, 1 - k / rows - gap / 2)];
    const traces = [];
    parts.forEach(([key, title, color, factor, name], k) => {
      const ax = k === 0 ? '' : String(k + 1);
      const g = f[key].gain;
      const lo = Math.min(0, ...g);
      const hi = Math.max(...g);
      lay[`yaxis${ax}`] = F.axis(title, { domain: domain(k), anchor: 'x', ...(factor !== 1 && hi > lo ? F.ticksIn(lo, hi, factor, null, 3) : { nticks: 4, rangemode: 'tozero' }) });
      const unit = key === 'ay' ? `${u.accLabel()}/rad` : key === 'yaw_rate' ? '1/s' : 'rad/rad';
      const digits = key === 'ay' && u.accUnit === 'g' ? 3 : 4;
      traces.push({
        type: 'scatter', mode: 'lines', x: hz, y: g, yaxis: `y${ax}`, name: `|${name}| gain`, showlegend: false,
        text: g.map((x) => fmt(x * factor, digits)),
        line: { color, width: 1.8 },
        hovertemplate: `|${name}/δ<sub>v</sub>| = %{text} ${esc(unit)}<extra>%{x:.3f} Hz</extra>`,
        meta: { role: 'gain', of: key },
      });
    });
    const px = String(rows);
    lay[`yaxis${px}`] = F.axis('phase (deg)', { domain: domain(rows - 1), anchor: 'x', nticks: 5 });
    parts.forEach(([key, , color, , name]) => {
      traces.push({
        type: 'scatter', mode: 'lines', x: hz, y: f[key].phase_deg, yaxis: `y${px}`, name,
        line: { color, width: 1.6 },
        hovertemplate: `phase of ${name} = %{y:.1f}°<extra>%{x:.3f} Hz</extra>`,
        meta: { role: 'phase', of: key },
      });
    });
    lay.xaxis = F.axis('frequency f (Hz)', { type: 'log', anchor: `y${px}` });
    await F.draw($('fig-man-bode'), 'manoeuvre-bode', traces, lay);
  }
}
