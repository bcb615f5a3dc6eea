// The "What to change" tab: which set-up change buys grip at a speed, for the selected
// set-up. One POST /v1/sensitivity (every default field, the MAP's speeds and steer
// range, or the tab's own speeds) gives the tornado of elasticities at a chosen speed,
// one field's effect across speeds and the table (CSV); /v1/sweep/stream computes the
// limit again over the values of one or two fields, with progress and cancel.

import * as F from './figures/common.js';
import * as C from './figures/change.js';
import { ApiError, Latest, isAbort, postJSON, postStream } from './api.js';
import { defaultSweep, errorWords, fieldRows, fieldWords, kindWords, perFormUnit, perWhat, sensitivityCsv, sweepLines, tornadoRows } from './change-data.js';
import { expand, formatList, parseList } from './grid-form.js';
import { fieldMessage } from './field-words.js';
import { boundsOf, within } from './bounds.js';
import { downloadText } from './export.js';
import { compact, fmt } from './units.js';
import { esc } from './html.js';

const $ = (id) => document.getElementById(id);

/** Display values → SI, rounded off the conversion's noise. */
const toSI = (v, factor) => (factor === 1 ? v : Number.parseFloat((v / factor).toPrecision(12)));

/** Shows `message` at the `.inline-field` of input `id` (none: clears it). */
function fieldError(id, message) {
  const box = $(id).closest('.inline-field');
  box.classList.toggle('has-error', Boolean(message));
  $(id).toggleAttribute('aria-invalid', Boolean(message));
  box.querySelector('.field-error').textContent = message || '';
}

/** A note under input `id` that does not block (values beyond the bounds). */
function fieldNote(id, message) {
  const note = $(id).closest('.inline-field').querySelector('.field-note');
  note.textContent = message || '';
  note.hidden = !message;
}

export class WhatToChange {
  /**
   * `ctx`: `setup()`, `ax()` (m/s²) and `grid()` of the selected set-up and the MAP,
   * `units()` the display units, `shown()` whether the tab is shown.
   */
  constructor(ctx) {
    this.ctx = ctx;
    this.answer = null; // the /v1/sensitivity answer shown
    this.body = null; // its request
    this.sweep = null; // the /v1/sweep answer shown, with `words` and `own`
    this.doc = null; // the OpenAPI document (bounds)
    this.speeds = null; // the tab's own speeds (m/s), null: the MAP's
    this.generated = new Map(); // input id → {text, values}: default sweep values, exact
    this.sensing = new Latest();
    this.sweeping = new Latest();
    this.unitsShown = ctx.units();
    $('change-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.compute();
    });
    $('change-speeds').addEventListener('change', () => this.readSpeeds());
    $('change-speed').addEventListener('change', () => {
      $('change-speed').dataset.chosen = '1';
      this.drawSpeed();
    });
    $('change-field').addEventListener('change', () => this.drawEffect());
    $('change-quantity').addEventListener('change', () => this.drawEffect());
    $('change-csv').addEventListener('click', () => this.downloadCsv());
    $('change-sweep-form').addEventListener('submit', (e) => {
      e.preventDefault();
      this.runSweep();
    });
    $('change-sweep-cancel').addEventListener('click', () => this.sweeping.abort());
    $('change-f1').addEventListener('change', () => this.prefill('change-f1', 'change-v1'));
    $('change-f2').addEventListener('change', () => this.prefill('change-f2', 'change-v2'));
    $('change-mode').addEventListener('change', () => this.drawSweep());
    $('change-speed').addEventListener('change', () => this.sweep && this.sweep.answer.fields.length === 2 && this.drawSweep());
    // The tornado's names take a share of its width: drawn again when the width changes.
    let pending = 0;
    window.addEventListener('resize', () => {
      clearTimeout(pending);
      pending = setTimeout(() => this.ctx.shown() && $('fig-change-tornado').clientWidth !== this.tornadoWidth && this.drawSpeed(), 150);
    });
  }

  /** The served OpenAPI document: the bounds of the swept values. */
  setBounds(doc) {
    this.doc = doc;
  }

  /** The tab is shown: computed when what it shows is not the form's, else redrawn. */
  shown() {
    if (this.answer && JSON.stringify(this.request()) === JSON.stringify(this.body)) this.draw();
    else this.compute();
  }

  /** The selected set-up (or the MAP's grid) changed: computed again when shown; an old sweep goes. */
  setupChanged() {
    this.sweeping.abort();
    if (this.ctx.shown()) this.compute();
  }

  /** The request of the form: every default field, at the tab's speeds or the MAP's, over the MAP's steer range. */
  request() {
    const grid = this.ctx.grid();
    return {
      setup: this.ctx.setup(),
      longitudinal_acceleration: this.ctx.ax(),
      speeds: this.speeds || grid.speeds,
      steer_deg: grid.steer_deg,
    };
  }

  /** Reads the tab's speeds (display units; empty: the MAP's); false when they cannot be read. */
  readSpeeds() {
    const text = $('change-speeds').value.trim();
    const u = this.ctx.units();
    if (text === '') {
      this.speeds = null;
      fieldError('change-speeds', null);
      return true;
    }
    try {
      const list = parseList(text);
      const values = Array.isArray(list) ? list : expand(list, 1000);
      this.speeds = values.map((v) => toSI(v, u.speedFactor));
      fieldError('change-speeds', null);
      return true;
    } catch (err) {
      fieldError('change-speeds', `Speeds: ${err.message}`);
      return false;
    }
  }

  async compute() {
    const started = performance.now();
    const status = $('change-status');
    if (!this.readSpeeds()) {
      status.textContent = 'Not computed: the speeds cannot be read.';
      document.body.dataset.change = 'error';
      return;
    }
    const body = this.request();
    status.textContent = 'Computing the sensitivities…';
    document.body.dataset.change = 'computing';
    $('change-errors').hidden = true;
    try {
      const answer = await this.sensing.run((signal) => postJSON('/v1/sensitivity', body, signal));
      if (JSON.stringify(body) !== JSON.stringify(this.body)) this.forgetSweep();
      this.answer = answer;
      this.body = body;
      this.fillControls();
      await this.draw();
      const seconds = ((performance.now() - started) / 1000).toFixed(2);
      status.textContent = `Done in ${seconds} s: ${answer.fields.length} fields at ${answer.limits.length} speeds (server ${fmt(answer.stats.time_ms, 0)} ms).`;
      document.body.dataset.change = 'ready';
    } catch (err) {
      if (isAbort(err)) return;
      this.fail(err);
    }
  }

  /** Why nothing could be computed: the speeds' errors at their input, the rest in the box. */
  fail(err) {
    const fields = err instanceof ApiError ? err.fields : [];
    const rest = [];
    for (const f of fields) {
      if (/^speeds/.test(f.path || '')) fieldError('change-speeds', fieldMessage(f));
      else rest.push(f.path ? errorWords(f) : f.message);
    }
    if (!fields.length) rest.push(err.message);
    const box = $('change-errors');
    box.replaceChildren(...rest.map((text) => Object.assign(document.createElement('p'), { textContent: text })));
    box.hidden = rest.length === 0;
    $('change-status').textContent = fields.length ? 'Not computed: the set-up or the speeds have errors, shown at their fields.' : '';
    document.body.dataset.change = 'error';
  }

  /** The speed and field choices of a new answer (keeping those still offered). */
  fillControls() {
    const a = this.answer;
    const u = this.ctx.units();
    const speed = $('change-speed');
    const before = Number(speed.value);
    speed.innerHTML = a.limits.map((l, k) => `<option value="${k}">${esc(fmt(u.speed(l.u), u.speedDigits()))} ${esc(u.speedLabel())}</option>`).join('');
    const middle = Math.floor((a.limits.length - 1) / 2);
    speed.value = String(speed.dataset.chosen === '1' && before >= 0 && before < a.limits.length ? before : middle);
    const byLabel = a.fields.map((f) => fieldWords(f.path, f.unit)).sort((x, y) => x.label.localeCompare(y.label));
    const options = (none) => (none ? '<option value="">none (one field)</option>' : '') + byLabel.map((w) => `<option value="${esc(w.path)}">${esc(w.label)}</option>`).join('');
    for (const [id, none] of [['change-field', false], ['change-f1', false], ['change-f2', true]]) {
      const select = $(id);
      const old = select.value;
      select.innerHTML = options(none);
      if (byLabel.some((w) => w.path === old) || (none && old === '')) select.value = old;
      else if (!none) select.value = tornadoRows(a, Number(speed.value))[0]?.path ?? byLabel[0]?.path ?? '';
    }
    this.prefill('change-f1', 'change-v1', { keep: true });
    this.prefill('change-f2', 'change-v2', { keep: true });
  }

  /** Index of the chosen speed. */
  k() {
    return Number($('change-speed').value) || 0;
  }

  /** Redraws what the result shows (a unit toggle, the tab shown again): no request. */
  async draw() {
    if (!this.answer || !this.ctx.shown()) return;
    const u = this.ctx.units();
    if (u.key !== this.unitsShown.key) this.relabel(u);
    this.unitsShown = u;
    await Promise.all([this.drawSpeed(), this.drawEffect(), this.sweep ? this.drawSweep() : null]);
  }

  /** The speed choices and the tab's speeds in new display units. */
  relabel(u) {
    for (const [k, o] of [...$('change-speed').options].entries()) o.textContent = `${fmt(u.speed(this.answer.limits[k].u), u.speedDigits())} ${u.speedLabel()}`;
    $('change-speeds-unit').textContent = u.speedLabel();
    if (this.speeds && !$('change-speeds').closest('.inline-field').classList.contains('has-error')) $('change-speeds').value = formatList(this.speeds.map((v) => Number.parseFloat(u.speed(v).toPrecision(10))));
  }

  /** The tornado, the limit's words and the table at the chosen speed. */
  async drawSpeed() {
    if (!this.answer) return;
    const u = this.ctx.units();
    const k = this.k();
    const limit = this.answer.limits[k];
    const rows = tornadoRows(this.answer, k);
    const bound = limit.kind === 'range' ? 'at least ' : '';
    $('change-limit').textContent = `At ${u.fmtSpeed(limit.u)} the limit is ${bound}${u.fmtAcc(limit.ay)}: ${kindWords(limit.kind)}. ${rows.length} of ${this.answer.fields.length} fields have a derivative there.`;
    $('change-limit').dataset.kind = limit.kind;
    const el = $('fig-change-tornado');
    this.tornadoWidth = el.clientWidth;
    const { traces, layout } = C.tornado(rows, u, el.clientWidth || 600);
    el.style.height = `${layout.height}px`;
    this.table(u, k);
    await F.draw(el, 'change-tornado', rows.length ? traces : [], layout);
    if (!el.dataset.clickBound) {
      el.dataset.clickBound = '1';
      el.on('plotly_click', (ev) => {
        const p = ev.points && ev.points[0];
        const path = p && p.data.meta?.paths?.[p.pointIndex];
        if (!path) return;
        $('change-field').value = path;
        this.drawEffect();
        $('change-f1').value = path;
        this.prefill('change-f1', 'change-v1');
      });
    }
  }

  /** The chosen field's one_percent or d_limit_ay against speed. */
  async drawEffect() {
    if (!this.answer) return;
    const u = this.ctx.units();
    const field = this.answer.fields.find((f) => f.path === $('change-field').value) || this.answer.fields[0];
    const words = fieldWords(field.path, field.unit);
    const { traces, layout } = C.effect(this.answer, field, words, $('change-quantity').value, u, perFormUnit);
    await F.draw($('fig-change-effect'), 'change-effect', traces, layout);
  }

  /** Every field at the chosen speed, in the form's words and units. */
  table(u, k) {
    const acc = esc(u.accLabel());
    const rows = fieldRows(this.answer, k);
    const num = (x, cls = '') => `<td class="${cls}">${C.sigHtml(x)}</td>`;
    const sign = (x) => (x == null ? 'none' : x > 0 ? 'pos' : x < 0 ? 'neg' : '');
    const unit = (text) => (text ? ` <span class="unit">${esc(text)}</span>` : '');
    const body = rows.map((r) => `<tr data-path="${esc(r.path)}"><th>${esc(r.label)}<br><code>${esc(r.path)}</code></th>`
      + `<td>${C.sigHtml(r.value)}${unit(r.unit)}</td>`
      + `<td class="${sign(r.d)}">${C.sigHtml(u.acc(r.d))}<br>${unit(`${u.accLabel()} per ${perWhat(r)}`)}</td>`
      + `${num(r.elasticity, sign(r.elasticity))}${num(u.acc(r.onePercent), sign(r.onePercent))}</tr>`).join('');
    const head = `<tr><th>field</th><th>value</th><th>d ã<sub>y</sub>/dp</th><th>elasticity</th><th>+1 % (${acc})</th></tr>`;
    $('change-table').innerHTML = `<table class="quant change-fields"><thead>${head}</thead><tbody>${body}</tbody></table>`;
    $('change-table-speed').textContent = u.fmtSpeed(this.answer.limits[k].u);
    $('change-csv').disabled = false;
  }

  downloadCsv() {
    if (!this.answer) return;
    const u = this.ctx.units();
    const k = this.k();
    const speed = fmt(u.speed(this.answer.limits[k].u), u.speedDigits());
    downloadText(`gripmap-sensitivity-${speed}${u.speedUnit}.csv`, 'text/csv', sensitivityCsv(this.answer, k, u));
  }

  // ---------- sweeps ----------

  /** The field chosen in `select` with its words, value and bounds; null for none. */
  chosen(select) {
    const path = $(select).value;
    const f = path && this.answer?.fields.find((x) => x.path === path);
    if (!f) return null;
    return { field: f, words: fieldWords(f.path, f.unit), bounds: this.doc ? boundsOf(this.doc, f.path) : null };
  }

  /** Fills the values input `input` with the default sweep of the field chosen in `select` (`keep`: unless typed). */
  prefill(select, input, { keep = false } = {}) {
    const c = this.chosen(select);
    const el = $(input);
    if (keep && el.value.trim() !== '' && this.generated.get(input)?.text !== el.value) return;
    if (!c) {
      el.value = '';
      this.generated.delete(input);
    } else {
      const { values, step } = defaultSweep(c.field.value, c.bounds);
      const w = c.words;
      const shown = (v) => compact(v * w.scale);
      const text = values.length > 2 ? `${shown(values[0])}:${shown(values[values.length - 1])}:${compact(step * w.scale)}` : values.map(shown).join(', ');
      el.value = text;
      this.generated.set(input, { text, values });
    }
    fieldError(input, null);
    fieldNote(input, null);
    $(input).disabled = !c;
    $(`${input}-unit`).textContent = c ? c.words.unit : '';
  }

  /** The values (API units) typed for a field, or null (its error shown at the input). */
  readValues(select, input) {
    const c = this.chosen(select);
    const el = $(input);
    const gen = this.generated.get(input);
    let values;
    if (gen && gen.text === el.value) values = gen.values;
    else {
      try {
        const list = parseList(el.value);
        values = (Array.isArray(list) ? list : expand(list, 100000)).map((v) => toSI(v, c.words.scale));
      } catch (err) {
        fieldError(input, `${c.words.label}: ${err.message}`);
        return null;
      }
    }
    fieldError(input, null);
    // Values beyond the server's bounds are sent (each such combination comes back
    // with its errors), but said at once, in the form's words.
    const beyond = values.filter((v) => !within(c.bounds, v));
    const b = c.bounds;
    const inForm = b && { ...b, min: b.min == null ? null : b.min * c.words.scale, max: b.max == null ? null : b.max * c.words.scale };
    fieldNote(input, beyond.length ? `${fieldMessage({ path: '', ...inForm, got: beyond[0] * c.words.scale }, { label: c.words.label, unit: c.words.unit })}: ${beyond.length} of ${values.length} values will not be computed` : null);
    return values;
  }

  async runSweep() {
    const started = performance.now();
    const status = $('change-sweep-status');
    if (!this.answer) return;
    const first = this.readValues('change-f1', 'change-v1');
    const two = this.chosen('change-f2');
    if (two && two.field.path === $('change-f1').value) {
      fieldError('change-f2', 'choose another field than field 1');
      status.textContent = 'Not swept: the same field twice.';
      return;
    }
    fieldError('change-f2', null);
    const second = two ? this.readValues('change-f2', 'change-v2') : [];
    if (!first || !second) {
      status.textContent = 'Not swept: the values cannot be read (see the field).';
      document.body.dataset.changeSweep = 'error';
      return;
    }
    const fields = [{ path: $('change-f1').value, values: first }, ...(two ? [{ path: two.field.path, values: second }] : [])];
    const body = { ...this.body, fields };
    const words = fields.map((f) => this.chosen(f.path === $('change-f1').value ? 'change-f1' : 'change-f2').words);
    const own = fields.map((f, j) => this.answer.fields.find((x) => x.path === f.path).value * words[j].scale);
    document.body.dataset.changeSweep = 'computing';
    $('change-sweep-cancel').disabled = false;
    const progress = $('change-sweep-progress');
    progress.hidden = false;
    progress.removeAttribute('value');
    status.textContent = 'Sweeping…';
    $('change-sweep-errors').replaceChildren();
    try {
      const answer = await this.sweeping.run((signal) => postStream('/v1/sweep/stream', body, {
        signal,
        onProgress: (done, total) => {
          progress.max = total;
          progress.value = done;
          status.textContent = `Sweeping: ${done} of ${total} lines…`;
        },
      }));
      this.sweep = { answer, words, own };
      await this.drawSweep();
      const failed = answer.results.filter((r) => r.errors).length;
      const seconds = ((performance.now() - started) / 1000).toFixed(2);
      status.textContent = `Done in ${seconds} s: ${answer.results.length} combinations × ${answer.speeds.length} speeds${failed ? `, ${failed} not computed (listed below)` : ''}.`;
      document.body.dataset.changeSweep = 'ready';
    } catch (err) {
      if (isAbort(err)) {
        status.textContent = 'Cancelled.';
        document.body.dataset.changeSweep = 'cancelled';
      } else {
        this.sweepFailed(err);
      }
    } finally {
      if (!this.sweeping.controller) {
        $('change-sweep-cancel').disabled = true;
        progress.hidden = true;
      }
    }
  }

  /** A refused sweep: each field's error at its input, in the form's words. */
  sweepFailed(err) {
    const fields = err instanceof ApiError ? err.fields : [];
    const rest = [];
    for (const f of fields) {
      const m = /^fields\[(\d)\]\.(path|values)/.exec(f.path || '');
      const input = m && (m[2] === 'path' ? ['change-f1', 'change-f2'] : ['change-v1', 'change-v2'])[Number(m[1])];
      const c = m && this.chosen(['change-f1', 'change-f2'][Number(m[1])]);
      if (input) fieldError(input, c ? `${c.words.label}: ${f.message}` : f.message);
      else rest.push(f.path ? errorWords(f) : f.message);
    }
    if (!fields.length) rest.push(err.message);
    $('change-sweep-errors').replaceChildren(...rest.map((text) => Object.assign(document.createElement('li'), { textContent: text })));
    $('change-sweep-status').textContent = 'Not swept.';
    document.body.dataset.changeSweep = 'error';
  }

  /** A failed combination's errors in the form's words. */
  messages(f) {
    return f.errors.map((e) => esc(errorWords(e))).join('<br>');
  }

  /** The sweep shown, at the chosen speed for two fields. */
  async drawSweep() {
    if (!this.sweep) return;
    const u = this.ctx.units();
    const { answer, words, own } = this.sweep;
    const s = sweepLines(answer, this.k());
    const mode = $('change-mode').value;
    const { traces, layout, bars } = C.sweepFigure(s, words, mode, u, own, (f) => this.messages(f));
    const el = $('fig-change-sweep');
    await F.draw(el, 'change-sweep', traces, layout, bars);
    const at = answer.fields.length === 2 ? ` at ${u.fmtSpeed(answer.speeds[this.k()])} (the speed chosen above)` : ', one line per speed';
    $('change-sweep-what').textContent = `${words.map((w) => w.label).join(' × ')}${at}`;
    // Every combination not computed, with the rules it breaks.
    const list = s.failed.map((f) => {
      const li = document.createElement('li');
      const vals = f.values.map((v, j) => `${words[j].label} ${C.sig(v * words[j].scale)} ${words[j].unit}`).join(', ');
      li.textContent = `${vals}: not computed: ${f.errors.map(errorWords).join('; ')}`;
      return li;
    });
    $('change-sweep-errors').replaceChildren(...list);
  }

  forgetSweep() {
    this.sweeping.abort();
    this.sweep = null;
    const el = $('fig-change-sweep');
    if (el.data) F.draw(el, 'change-sweep', [], F.layout());
    $('change-sweep-errors').replaceChildren();
    $('change-sweep-what').textContent = '';
    $('change-sweep-status').textContent = '';
  }
}

