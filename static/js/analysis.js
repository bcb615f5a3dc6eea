// The set-up analysis tab: model.md section 9 for the selected set-up, from
// POST /v1/setup/analyze, as tables with units.

import { ApiError, Latest, isAbort, postJSON } from './api.js';
import * as U from './units.js';
import { showFieldErrors } from './errors.js';

const $ = (id) => document.getElementById(id);
const fmtN = (x) => U.fmt(x, 0);
const pct = (x) => (x == null ? '–' : U.fmt(100 * x, 1));

export class Analysis {
  /** `ctx`: `setup()` and `label()` of the selected set-up, `shown()` whether the tab is shown. */
  constructor(ctx) {
    this.ctx = ctx;
    this.timer = 0;
    this.dirty = true;
    this.generation = 0;
    this.latest = new Latest();
    /** The units the inputs' values are in (the page's defaults: km/h, m/s²). */
    this.units = new U.Units({ speed: 'kmh', acc: 'ms2' });
    $('analysis-form').addEventListener('submit', (ev) => {
      ev.preventDefault();
      this.run();
    });
    for (const id of ['analysis-speeds', 'analysis-ay']) $(id).addEventListener('input', () => this.schedule());
  }

  /** The display units of its inputs (speeds in km/h or m/s, a_y in m/s² or g). */
  setUnits(units) {
    const before = this.units;
    this.units = units;
    if (before.key === units.key) return;
    $('analysis-speeds-unit').textContent = units.speedLabel();
    $('analysis-ay-unit').textContent = units.accLabel();
    // The values typed keep their meaning: converted to the new units.
    const speeds = $('analysis-speeds').value.split(/[\s,;]+/).filter(Boolean).map(Number);
    if (speeds.every(Number.isFinite)) $('analysis-speeds').value = speeds.map((v) => U.compact(units.speed(before.speedSI(v)))).join(', ');
    const ay = $('analysis-ay').value.trim();
    if (ay !== '' && Number.isFinite(Number(ay))) $('analysis-ay').value = U.compact(units.acc(before.accSI(Number(ay))));
  }

  /** Recomputes soon (debounced) if the tab is shown, else when it is. */
  schedule() {
    this.dirty = true;
    clearTimeout(this.timer);
    if (this.ctx.shown()) this.timer = setTimeout(() => this.run(), 350);
  }

  shown() {
    if (this.dirty) this.run();
  }

  body() {
    const errs = [];
    const text = $('analysis-speeds').value.trim();
    const u = this.units || new U.Units();
    const speeds = text ? text.split(/[\s,;]+/).filter(Boolean).map(Number) : [];
    if (speeds.some((v) => !Number.isFinite(v))) errs.push({ path: 'speeds_kmh', message: `numbers in ${u.speedLabel()}, separated by commas` });
    const ay = $('analysis-ay').value.trim();
    // The API takes km/h and m/s²; the inputs are in the display units.
    const body = { setup: this.ctx.setup(), speeds_kmh: speeds.map((v) => Number.parseFloat((u.speedSI(v) * 3.6).toPrecision(12))) };
    if (ay !== '') {
      const a = Number(ay);
      if (Number.isFinite(a)) body.lateral_acceleration = Number.parseFloat(u.accSI(a).toPrecision(12));
      else errs.push({ path: 'lateral_acceleration', message: `a number in ${u.accLabel()}` });
    }
    return { body, errs };
  }

  async run() {
    clearTimeout(this.timer);
    this.dirty = false;
    const generation = ++this.generation;
    const { body, errs } = this.body();
    const form = $('analysis-form');
    if (errs.length) {
      showFieldErrors(form, errs);
      return;
    }
    const label = this.ctx.label();
    $('analysis-status').textContent = 'Computing…';
    document.body.dataset.analysis = 'computing';
    try {
      const result = await this.latest.run((signal) => postJSON('/v1/setup/analyze', body, signal));
      if (generation !== this.generation) return;
      showFieldErrors(form, []);
      $('analysis-errors').replaceChildren();
      this.render(result, body, label);
      $('analysis-status').textContent = '';
      document.body.dataset.analysis = 'ready';
    } catch (err) {
      if (generation !== this.generation || isAbort(err)) return;
      const fields = err instanceof ApiError && err.fields.length ? err.fields : [{ path: '', message: err.message }];
      const rest = showFieldErrors(form, fields);
      $('analysis-errors').replaceChildren(
        ...rest.map((f) => {
          const li = document.createElement('li');
          li.textContent = f.path ? `${f.path.replace(/^setup\./, 'set-up ')}: ${f.message}` : f.message;
          return li;
        }),
      );
      $('analysis-status').textContent = 'Not computed: see the errors.';
      document.body.dataset.analysis = 'error';
    }
  }

  render(a, body, label) {
    $('analysis-label').textContent = `set-up ${label} as the form holds it · model §9`;
    const s = a.static_loads;
    const sTot = s.front + s.rear;
    const unit = (u) => ` <span class="unit">${u}</span>`;
    const table = (cls, head, rows, attrs = []) =>
      `<table class="quant ${cls}"><thead><tr>${head.map((h) => `<th>${h}</th>`).join('')}</tr></thead><tbody>${rows
        .map((r, k) => `<tr${attrs[k] ? ` ${attrs[k]}` : ''}>${r.map((c, j) => (j === 0 ? `<th>${c}</th>` : `<td>${c}</td>`)).join('')}</tr>`)
        .join('')}</tbody></table>`;

    const loadHead = ['', `Z<sub>1</sub> total${unit('N')}`, `Z<sub>2</sub> total${unit('N')}`, `Z<sub>1</sub><sup>a</sup>${unit('N')}`, `Z<sub>2</sub><sup>a</sup>${unit('N')}`, `X<sub>a</sub> drag${unit('N')}`, `front${unit('%')}`, `aero front${unit('%')}`];
    const loadRows = [['static', fmtN(s.front), fmtN(s.rear), '–', '–', '–', pct(s.front / sTot), '–']];
    const attrs = ['data-row="static"'];
    for (const p of a.speeds || []) {
      const kmh = p.u * 3.6;
      loadRows.push([`u = ${U.fmt(kmh, 0)} km/h`, fmtN(p.total.front), fmtN(p.total.rear), fmtN(p.aero.front), fmtN(p.aero.rear), fmtN(p.drag), pct(p.front_balance), pct(p.aero_front_balance)]);
      attrs.push(`data-row="speed" data-speed-kmh="${Math.round(kmh)}"`);
    }
    const loads = `<div class="wide"><h3>Axle loads per speed</h3>${table('loads', loadHead, loadRows, attrs)}</div>`;

    const rs = a.roll_stiffness;
    const k = (x) => (x == null ? 'rigid' : U.fmt(x / 1000, 1));
    const rollRows = [
      ['front axle', k(rs.front.suspension), k(rs.front.tire), k(rs.front.total)],
      ['rear axle', k(rs.rear.suspension), k(rs.rear.tire), k(rs.rear.total)],
      ['car', '', '', k(rs.total)],
      ['car, rigid tyres', '', '', k(rs.total_rigid_tires)],
    ];
    const roll = `<div><h3>Roll stiffness (kN m/rad)</h3>${table('roll', ['', 'suspension k<sub>φ</sub><sup>s</sup>', 'tyres k<sub>φ</sub><sup>p</sup>', 'in series k<sub>φ</sub>'], rollRows)}</div>`;

    const xi = a.load_transfer_coefficients;
    const geo = `<div><h3>Load transfer coefficients</h3>${table('xi', ['ΔZ<sub>i</sub> = ξ<sub>i1</sub> Y<sub>1</sub> + ξ<sub>i2</sub> Y<sub>2</sub>', 'ξ<sub>i1</sub>', 'ξ<sub>i2</sub>'], [
      ['front, i = 1', U.fmt(xi.xi_11, 4), U.fmt(xi.xi_12, 4)],
      ['rear, i = 2', U.fmt(xi.xi_21, 4), U.fmt(xi.xi_22, 4)],
    ])}<table class="quant noroll"><tbody><tr><th>no-roll axis height q</th><td>${U.fmt(a.no_roll_axis_height * 1000, 1)}${unit('mm')}</td></tr></tbody></table></div>`;

    let lat = '';
    const l = a.lateral;
    if (l) {
      const axle = (x) => [fmtN(x.lateral_force), U.fmt(x.roll_suspension_deg, 3), U.fmt(x.roll_tire_deg, 3), fmtN(x.spring_moment), fmtN(x.load_transfer), fmtN(x.load_transfer_links), fmtN(x.load_transfer_springs)];
      lat = `<div class="wide"><h3>At a<sub>y</sub> = ${U.fmt(l.ay, 2)} m/s² (${U.fmt(l.ay / U.G, 3)} g): Y = ${fmtN(l.lateral_force)} N, body roll φ = ${U.fmt(l.roll_deg, 3)}°, front share of the load transfer ${pct(l.front_load_transfer_share)} %</h3>${table(
        'lateral',
        ['', `Y<sub>i</sub>${unit('N')}`, `roll φ<sub>i</sub><sup>s</sup> suspension${unit('deg')}`, `roll φ<sub>i</sub><sup>p</sup> tyres${unit('deg')}`, `spring moment${unit('N m')}`, `ΔZ<sub>i</sub>${unit('N')}`, `ΔZ<sub>i</sub><sup>Y</sup> links${unit('N')}`, `ΔZ<sub>i</sub><sup>L</sup> springs${unit('N')}`],
        [['front axle', ...axle(l.front)], ['rear axle', ...axle(l.rear)]],
      )}</div>`;
    }
    $('analysis-tables').innerHTML = loads + roll + geo + lat;
  }
}

/** The channels of /v1/kinematics: name, label, unit. */
