// The Tyres tab: a built-in tyre (GET /v1/tires) or an uploaded `.tir` file, parsed by
// the server, drawn as its curves (POST /v1/tires/curves: F_y–α at three loads, F_x–κ,
// the combined-slip envelope, μ_y against load), and put on the front, the rear or
// both axles of the set-up being edited.

import * as F from './figures/common.js';
import { ENTRY_COLORS } from './colors.js';
import { ApiError, Latest, getJSON, isAbort, postJSON } from './api.js';
import { compact } from './units.js';
import { esc } from './html.js';
import { plotly2d } from './figures/plotly.js';
import { isMagicFormula, tyreLabel } from './tyre-label.js';

const $ = (id) => document.getElementById(id);

const FIGURES = ['fig-tyre-fy', 'fig-tyre-fx', 'fig-tyre-ellipse', 'fig-tyre-mu'];

/** The colour of the k-th load. */
const loadColor = (k) => ENTRY_COLORS[k % ENTRY_COLORS.length];
const kN = (fz) => `F<sub>z</sub> = ${compact(Math.round(fz))} N`;

export class Tyres {
  /**
   * `ctx`: `setup()` of the selected set-up, `shown()` whether the tab is shown,
   * `use(sides, tire)` to put the tyre object `tire` on the axles `sides`
   * (['front'], ['rear'] or both), `restore()` to put the preset's tyres back (false:
   * the set-up started from no preset).
   */
  constructor(ctx) {
    this.ctx = ctx;
    /** Built-in tyres (GET /v1/tires), by id; null until loaded. */
    this.catalogue = null;
    /** Display names of the built-in tyres, by id (tyreLabel's `names`). */
    this.names = new Map();
    /** The uploaded files' names, by their text (the set-up holds the text only). */
    this.fileNames = new Map();
    /** The tyre object shown (what "use" puts on an axle), or null. */
    this.tire = null;
    this.curves = null;
    this.latest = new Latest();
    this.generation = 0;
    this.onNames = null;
    /** The request for the catalogue, once made. */
    this.loading = null;
    $('tyre-builtin').addEventListener('change', () => {
      const id = $('tyre-builtin').value;
      if (!id) return;
      $('tyre-file').value = '';
      this.show({ model: 'magic_formula', tir_id: id });
    });
    $('tyre-file').addEventListener('change', async () => {
      const file = $('tyre-file').files[0];
      if (!file) return;
      const text = await file.text();
      this.fileNames.set(text, file.name);
      $('tyre-builtin').value = '';
      this.show({ model: 'magic_formula', tir: text });
    });
    $('tyre-pressure').addEventListener('change', () => this.tire && this.show(this.tire));
    for (const [id, sides] of [['tyre-use-front', ['front']], ['tyre-use-rear', ['rear']], ['tyre-use-both', ['front', 'rear']]]) {
      $(id).addEventListener('click', () => {
        const tire = this.withPressure(this.tire);
        if (!tire) return;
        this.ctx.use(sides, tire);
        $('tyre-status').textContent = `${this.label(tire)} is now on the ${sides.length > 1 ? 'front and rear axles' : `${sides[0]} axle`} of the set-up (Compute to see its MAP).`;
      });
    }
    $('tyre-restore').addEventListener('click', () => {
      $('tyre-status').textContent = this.ctx.restore() ? "The preset's tyres are back on both axles." : 'This set-up started from no preset: there are no preset tyres to put back.';
    });
  }

  /** A tyre's label, with the file name of an uploaded one. */
  label(tire) {
    return tyreLabel(tire, this.names, tire && tire.tir != null ? this.fileNames.get(tire.tir) : null);
  }

  /** Loads the list of built-in tyres (once: callers meanwhile share the request; a failed one is asked again); `onNames(names)` hears of their names. */
  loadCatalogue() {
    if (!this.loading) {
      this.loading = this.fetchCatalogue();
      this.loading.catch(() => { this.loading = null; });
    }
    return this.loading;
  }

  async fetchCatalogue() {
    const list = await getJSON('/v1/tires');
    this.catalogue = new Map(list.map((t) => [t.id, t]));
    this.names = new Map(list.map((t) => [t.id, t.name]));
    const side = { left: 'left', right: 'right', symmetric: 'symmetric' };
    $('tyre-builtin').innerHTML = '<option value="">choose a built-in tyre…</option>' + list
      // FNOMIN once: some names hold it already.
      .map((t) => `<option value="${esc(t.id)}">${esc(t.name)} · MF ${esc(t.fittyp === 62 ? '6.2' : t.fittyp === 61 ? '6.1' : t.fittyp)}${/FNOMIN/.test(t.name) ? '' : ` · FNOMIN ${esc(compact(t.fnomin))} N`} · ${esc(side[t.side] || t.side)}</option>`)
      .join('');
    if (this.onNames) this.onNames(this.names);
    return this.catalogue;
  }

  /** The tab is shown: the list of tyres, and a first tyre (the front axle's, if it runs a Magic Formula tyre). */
  async shown() {
    try {
      await this.loadCatalogue();
    } catch (err) {
      $('tyre-status').textContent = `Cannot load the built-in tyres: ${err.message}`;
      return;
    }
    this.axles();
    if (this.tire) {
      if (this.curves) await this.draw();
      return;
    }
    const setup = this.ctx.setup();
    const front = setup && setup.front && setup.front.tire;
    const first = isMagicFormula(front) ? { ...front } : { model: 'magic_formula', tir_id: this.catalogue.keys().next().value };
    if (first.tir_id) $('tyre-builtin').value = first.tir_id;
    if (typeof first.pressure === 'number') $('tyre-pressure').value = compact(first.pressure / 1000);
    delete first.pressure;
    delete first.tir_sha256;
    this.show(first);
  }

  /** What each axle of the set-up being edited runs. */
  axles() {
    const setup = this.ctx.setup();
    if (!setup) return;
    $('tyre-axles').textContent = `This set-up runs: front ${this.label(setup.front?.tire)} · rear ${this.label(setup.rear?.tire)}.`;
  }

  /** `tire` with the pressure typed in (kPa → Pa), or as it is (none typed: the file's). */
  withPressure(tire) {
    if (!tire) return null;
    const input = $('tyre-pressure');
    const out = { ...tire };
    delete out.pressure;
    if (input.value.trim() !== '' && Number.isFinite(input.valueAsNumber)) out.pressure = input.valueAsNumber * 1000;
    return out;
  }

  /** Asks for the curves of `tire` and draws them; the file's problems, with their lines, if it cannot be read. */
  async show(tire) {
    const generation = ++this.generation;
    this.tire = tire;
    const input = $('tyre-pressure');
    const errors = $('tyre-errors');
    const status = $('tyre-status');
    if (input.value.trim() !== '' && !Number.isFinite(input.valueAsNumber)) {
      this.fail(`Pressure: "${input.value}" is not a number (kPa; empty: the file's).`);
      return;
    }
    const body = { tire: this.withPressure(tire) };
    status.textContent = `Reading ${this.label(tire)}…`;
    document.body.dataset.tyres = 'computing';
    try {
      const curves = await this.latest.run((signal) => postJSON('/v1/tires/curves', body, signal));
      if (generation !== this.generation) return;
      this.curves = curves;
      errors.replaceChildren();
      errors.hidden = true;
      for (const id of ['tyre-use-front', 'tyre-use-rear', 'tyre-use-both']) $(id).disabled = false;
      status.textContent = `${this.label(body.tire)}: curves at ${curves.fy_alpha.map((c) => `${compact(Math.round(c.fz))} N`).join(', ')}.`;
      await this.draw();
      document.body.dataset.tyres = 'ready';
    } catch (err) {
      if (generation !== this.generation || isAbort(err)) return;
      const fields = err instanceof ApiError ? err.fields : [];
      // The file's problems name their line ("line 212: PKY1 is not a number").
      const lines = fields.length ? fields.map((f) => `${fieldName(f.path)}${f.message}`) : [err.message];
      this.fail(`${this.label(tire)} cannot be used:`, lines);
    }
  }

  /** Shows why the tyre cannot be used; its curves, and "use", go (they would pass for another tyre's). */
  async fail(message, lines = []) {
    this.curves = null;
    this.tire = null;
    for (const id of ['tyre-use-front', 'tyre-use-rear', 'tyre-use-both']) $(id).disabled = true;
    const errors = $('tyre-errors');
    const head = document.createElement('p');
    head.textContent = message;
    const list = document.createElement('ul');
    list.replaceChildren(...lines.map((l) => {
      const li = document.createElement('li');
      li.textContent = l;
      return li;
    }));
    errors.replaceChildren(head, list);
    errors.hidden = false;
    $('tyre-status').textContent = '';
    document.body.dataset.tyres = 'error';
    const Plotly = await plotly2d();
    for (const id of FIGURES) {
      Plotly.purge($(id));
      $(id).classList.add('empty');
    }
  }

  async draw() {
    const c = this.curves;
    if (!c || !this.ctx.shown()) return;
    const hover = (x, y) => `${x}<br>${y}<extra>%{meta}</extra>`;
    const lines = (list, x, y) => list.map((curve, k) => ({
      type: 'scatter',
      mode: 'lines',
      x: curve[x],
      y: curve[y],
      name: kN(curve.fz),
      meta: `F_z = ${compact(Math.round(curve.fz))} N`,
      line: { color: loadColor(k), width: 1.8 },
    }));
    const legend = { showlegend: true, legend: { x: 0.02, y: 0.98, bgcolor: 'rgba(0,0,0,0)', font: { size: 11 } } };
    const fy = lines(c.fy_alpha, 'alpha_deg', 'fy').map((t) => ({ ...t, hovertemplate: hover('α = %{x:.2f}°', 'F<sub>y</sub> = %{y:.0f} N') }));
    const fx = lines(c.fx_kappa, 'kappa', 'fx').map((t) => ({ ...t, hovertemplate: hover('κ = %{x:.3f}', 'F<sub>x</sub> = %{y:.0f} N') }));
    const ellipse = lines(c.ellipse, 'fy', 'fx').map((t) => ({ ...t, hovertemplate: hover('F<sub>y</sub> = %{x:.0f} N', 'F<sub>x</sub> = %{y:.0f} N') }));
    const mu = [{
      type: 'scatter',
      mode: 'lines+markers',
      x: c.mu_y_load.fz,
      y: c.mu_y_load.mu_y,
      line: { color: ENTRY_COLORS[0], width: 1.8 },
      marker: { size: 5 },
      hovertemplate: 'F<sub>z</sub> = %{x:.0f} N<br>μ<sub>y</sub> = %{y:.3f}<extra></extra>',
    }];
    const lay = (x, y, extra = {}) => F.layout({ xaxis: F.axis(x), yaxis: F.axis(y), ...legend, ...extra }, 'tyre');
    await F.draw($('fig-tyre-fy'), 'tyre-fy-alpha', fy, lay('slip angle α (deg)', 'lateral force F<sub>y</sub> (N)'));
    await F.draw($('fig-tyre-fx'), 'tyre-fx-kappa', fx, lay('longitudinal slip κ (–)', 'longitudinal force F<sub>x</sub> (N)'));
    await F.draw($('fig-tyre-ellipse'), 'tyre-ellipse', ellipse, lay('lateral force F<sub>y</sub> (N)', 'longitudinal force F<sub>x</sub> (N)', {
      yaxis: { ...F.axis('longitudinal force F<sub>x</sub> (N)'), scaleanchor: 'x', scaleratio: 1 },
    }));
    await F.draw($('fig-tyre-mu'), 'tyre-mu-load', mu, lay('vertical load F<sub>z</sub> (N)', 'peak lateral friction μ<sub>y</sub> (–)', { showlegend: false }));
  }
}

/** The words before a field's message: none for the tyre's file (its message names the line), else the field. */
function fieldName(path) {
  if (!path || /^tire(\.tir|\.tir_id)?$/.test(path)) return '';
  return `${path.replace(/^tire\./, '')}: `;
}
