// The set-up form: the parameters engineers change most, in the units they think in
// (weight and aero balance in %, roll stiffness in kN·m/rad, steering as n:1). Each
// input names the set-up paths it writes, so API errors land at the right input.

import { compact, fmt } from './units.js';
import { fieldMessage } from './field-words.js';
import { boundsOf, within } from './bounds.js';
import { isMagicFormula, tyreLabel } from './tyre-label.js';

const num = (x) => (typeof x === 'number' ? x : null);
const round = (x) => Number.parseFloat(x.toPrecision(10));

/** Total downforce area S·Cz and its front share. */
function aero(s) {
  const f = num(s.aero?.front_downforce_area) ?? 0;
  const r = num(s.aero?.rear_downforce_area) ?? 0;
  return { total: f + r, balance: f + r > 0 ? f / (f + r) : null };
}

let lastBalance = 0.4;

function setAero(s, total, balance) {
  s.aero = s.aero || {};
  s.aero.front_downforce_area = round(total * balance);
  s.aero.rear_downforce_area = round(total * (1 - balance));
}

/** Bounds `b` (API units) in the form's: `k` form units per API unit; `invert` for a reciprocal (n : 1). */
function scaleBounds(b, k = 1, invert = false) {
  if (!b) return null;
  if (!invert) return { ...b, min: b.min == null ? null : b.min * k, max: b.max == null ? null : b.max * k };
  const inv = (x) => (x == null || x === 0 ? null : 1 / x);
  return { min: inv(b.max), max: inv(b.min), min_exclusive: b.max_exclusive, max_exclusive: b.min_exclusive };
}

/**
 * One input: where it sits, how it reads and writes the set-up, and its bounds in the
 * form's units from the OpenAPI document (`bounds(doc)`; by default those of its one
 * path times `k`); `optional`: empty is a value (`set(s, null)`: the default);
 * `enabled(s)`: whether the set-up has what the input edits.
 */
function field(id, { get, set, paths, step = 'any', digits = null, k = 1, bounds = null, optional = false, enabled = null, placeholder = '' }) {
  return { id, get, set, paths, step, digits, optional, enabled, placeholder, bounds: bounds || ((doc) => (paths.length === 1 ? scaleBounds(boundsOf(doc, paths[0]), k) : null)) };
}

const axle = (side, key, scale = 1) =>
  field(`${side}.${key}`, {
    get: (s) => (num(s[side]?.[key]) == null ? null : s[side][key] / scale),
    set: (s, v) => {
      s[side][key] = round(v * scale);
    },
    paths: [`${side}.${key}`],
    k: 1 / scale,
  });

/** The friction of a theoretical-slip tyre (a Magic Formula tyre has its file's instead). */
const tyre = (side) =>
  field(`${side}.tire.friction`, {
    get: (s) => (isMagicFormula(s[side]?.tire) ? null : num(s[side]?.tire?.friction)),
    set: (s, v) => {
      s[side].tire.friction = v;
    },
    paths: [`${side}.tire.friction`],
    step: 0.01,
    enabled: (s) => !isMagicFormula(s[side]?.tire),
  });

/** The inflation pressure of a Magic Formula tyre, kPa (empty: the file's INFLPRES). */
const pressure = (side) =>
  field(`${side}.tire.pressure`, {
    get: (s) => (isMagicFormula(s[side]?.tire) && num(s[side].tire.pressure) != null ? s[side].tire.pressure / 1000 : null),
    set: (s, v) => {
      if (v == null) delete s[side].tire.pressure;
      else s[side].tire.pressure = round(v * 1000);
    },
    paths: [`${side}.tire.pressure`],
    step: 1,
    k: 1 / 1000,
    optional: true,
    enabled: (s) => isMagicFormula(s[side]?.tire),
    placeholder: 'file',
  });

/** Rows of the form: a label, a unit and one input, or one per axle. */
const ROWS = [
  { legend: 'Mass and balance' },
  {
    label: 'Mass, with driver', unit: 'kg',
    fields: [field('mass', { get: (s) => num(s.mass), set: (s, v) => { s.mass = v; }, paths: ['mass'], step: 1 })],
  },
  {
    label: 'Weight on front axle', unit: '%',
    fields: [field('front_weight_fraction', {
      get: (s) => (num(s.front_weight_fraction) == null ? null : 100 * s.front_weight_fraction),
      set: (s, v) => { s.front_weight_fraction = round(v / 100); },
      paths: ['front_weight_fraction'], step: 0.5, digits: 1, k: 100,
    })],
  },
  { legend: 'Aerodynamics' },
  {
    label: 'Downforce area S·C_z', unit: 'm²',
    fields: [field('downforce_area', {
      get: (s) => aero(s).total,
      set: (s, v) => { setAero(s, v, aero(s).balance ?? lastBalance); },
      paths: ['aero.front_downforce_area', 'aero.rear_downforce_area'], step: 0.05, digits: 3,
      // The total of the two areas: from the sum of their lower to the sum of their upper bounds.
      bounds: (doc) => {
        const [f, r] = ['aero.front_downforce_area', 'aero.rear_downforce_area'].map((p) => boundsOf(doc, p));
        if (!f || !r || f.min == null || r.min == null) return null;
        return { min: f.min + r.min, max: f.max != null && r.max != null ? f.max + r.max : null, min_exclusive: false, max_exclusive: false };
      },
    })],
  },
  {
    label: 'Aero balance, front', unit: '%',
    fields: [field('aero_balance', {
      get: (s) => { const b = aero(s).balance; return b == null ? null : 100 * b; },
      set: (s, v) => { lastBalance = v / 100; setAero(s, aero(s).total, lastBalance); },
      paths: ['aero.front_downforce_area', 'aero.rear_downforce_area'], step: 0.5, digits: 1,
      // A share of the total: 0–100 % by its definition.
      bounds: () => ({ min: 0, max: 100, min_exclusive: false, max_exclusive: false }),
    })],
  },
  {
    label: 'Drag area S·C_x', unit: 'm²',
    fields: [field('drag_area', {
      get: (s) => num(s.aero?.drag_area) ?? 0,
      set: (s, v) => { s.aero = s.aero || {}; s.aero.drag_area = v; },
      paths: ['aero.drag_area'], step: 0.05,
    })],
  },
  { legend: 'Suspension and tyres', axles: true },
  { label: 'Roll stiffness', unit: 'kN·m/rad', fields: [axle('front', 'roll_stiffness', 1000), axle('rear', 'roll_stiffness', 1000)], derived: rollBalance },
  { label: 'Static camber', unit: '°', fields: [axle('front', 'static_camber_deg'), axle('rear', 'static_camber_deg')] },
  { label: 'Static toe (+ in)', unit: '°', fields: [axle('front', 'static_toe_deg'), axle('rear', 'static_toe_deg')] },
  { label: 'Tyre', tyres: true },
  { label: 'Tyre friction μ', unit: '', fields: [tyre('front'), tyre('rear')] },
  { label: 'Tyre pressure', unit: 'kPa', fields: [pressure('front'), pressure('rear')] },
  { legend: 'Driveline and steering' },
  { label: 'Differential', select: true },
  {
    label: 'Diff. efficiency η_h', unit: '',
    fields: [field('efficiency', {
      get: (s) => num(s.driveline?.differential?.efficiency),
      set: (s, v) => { s.driveline.differential.efficiency = v; },
      paths: ['driveline.differential.efficiency'], step: 0.01,
    })],
    derived: (s) => {
      const eta = num(s.driveline?.differential?.efficiency);
      return eta ? `torque bias ratio ${fmt(1 / eta, 2)}` : '';
    },
  },
  {
    label: 'Steering ratio (n : 1)', unit: ':1',
    fields: [field('steering_ratio', {
      get: (s) => { const r = num(s.steering?.ratio) ?? 1; return 1 / r; },
      set: (s, v) => { s.steering = s.steering || {}; s.steering.ratio = v === 0 ? 0 : round(1 / v); },
      paths: ['steering.ratio'], step: 0.5, digits: 2,
      bounds: (doc) => scaleBounds(boundsOf(doc, 'steering.ratio'), 1, true),
    })],
  },
];

function rollBalance(s) {
  const f = num(s.front?.roll_stiffness);
  const r = num(s.rear?.roll_stiffness);
  return f && r ? `roll stiffness balance ${fmt((100 * f) / (f + r), 1)} % front` : '';
}

const DIFFERENTIALS = [
  ['open', 'open'],
  ['locked', 'locked'],
  ['limited_slip', 'limited slip'],
];

/**
 * The set-up form in `container`. It holds no state of its own: `fill(setup, unread)`
 * shows a set-up and the text of its inputs that cannot be read (`unread`: field id →
 * `{text, message}`, kept per set-up by the store), and each edit calls
 * `onEdit((setup, unread) => …)`, which applies it to the selected set-up's.
 */
export class SetupForm {
  /** `label(tire)`: what to call an axle's tyre (default: tyreLabel without names). */
  constructor(container, { onEdit, label = (tire) => tyreLabel(tire) }) {
    this.container = container;
    this.onEdit = onEdit;
    this.label = label;
    this.tyreNames = [];
    this.inputs = new Map(); // field id -> {field, input, row}
    this.rows = [];
    this.unread = {};
    this.apiErrors = [];
    this.render();
  }

  render() {
    const frag = document.createDocumentFragment();
    let fieldset = null;
    for (const row of ROWS) {
      if (row.legend) {
        fieldset = document.createElement('fieldset');
        fieldset.innerHTML = `<legend>${row.legend}</legend>`;
        if (row.axles) fieldset.insertAdjacentHTML('beforeend', '<div class="pair-head"><span></span><span>front</span><span>rear</span></div>');
        frag.append(fieldset);
        continue;
      }
      fieldset.append(row.select ? this.differentialRow() : row.tyres ? this.tyreRow(row) : this.inputRow(row));
    }
    this.container.replaceChildren(frag);
  }

  inputRow(row) {
    const el = document.createElement('div');
    const pair = row.fields.length > 1;
    el.className = pair ? 'row pair' : 'row';
    el.dataset.unit = row.unit || '';
    const id = `f-${row.fields[0].id.replace(/\./g, '-')}`;
    const unit = row.unit ? ` <span class="unit">${row.unit}</span>` : '';
    el.innerHTML = `<label for="${id}">${row.label.replace(/_(\w)/, '<sub>$1</sub>')}${pair ? unit : ''}</label>`;
    row.fields.forEach((f, k) => {
      const input = document.createElement('input');
      input.type = 'number';
      input.step = f.step;
      input.id = k === 0 ? id : `${id}-${k}`;
      input.name = f.id;
      input.dataset.paths = f.paths.join(' ');
      if (pair) input.setAttribute('aria-label', `${row.label}, ${k === 0 ? 'front' : 'rear'}`);
      if (f.placeholder) input.placeholder = f.placeholder;
      input.addEventListener('change', () => this.edit(f, input));
      if (pair) {
        el.append(input);
      } else {
        const wrap = document.createElement('div');
        wrap.className = 'with-unit';
        wrap.append(input);
        if (row.unit) wrap.insertAdjacentHTML('beforeend', `<span class="unit">${row.unit}</span>`);
        el.append(wrap);
      }
      this.inputs.set(f.id, { field: f, input, row: el });
    });
    el.insertAdjacentHTML('beforeend', '<div class="derived"></div><div class="field-error" role="alert"></div>');
    this.rows.push({ el, row });
    return el;
  }

  /** Which tyre each axle runs (the Tyres tab changes it); the errors of a tyre's file show here. */
  tyreRow(row) {
    const el = document.createElement('div');
    el.className = 'row tyres';
    el.innerHTML = `<span class="label">${row.label}</span>`;
    for (const side of ['front', 'rear']) {
      const name = document.createElement('span');
      name.className = 'tyre-name';
      name.dataset.side = side;
      name.dataset.paths = ['tir', 'tir_id', 'tir_sha256', 'model', 'scaling', 'alpha_star'].map((k) => `${side}.tire.${k}`).join(' ');
      el.append(name);
      this.tyreNames.push(name);
    }
    el.insertAdjacentHTML('beforeend', '<div class="field-error" role="alert"></div>');
    this.rows.push({ el, row });
    return el;
  }

  differentialRow() {
    const el = document.createElement('div');
    el.className = 'row';
    el.innerHTML = '<label for="f-differential">Differential</label>';
    const select = document.createElement('select');
    select.id = 'f-differential';
    select.name = 'differential';
    select.dataset.paths = 'driveline.differential driveline.differential.type';
    select.innerHTML = DIFFERENTIALS.map(([v, t]) => `<option value="${v}">${t}</option>`).join('');
    select.addEventListener('change', () => {
      const type = select.value;
      this.onEdit((s) => {
        s.driveline = s.driveline || {};
        const old = s.driveline.differential || {};
        s.driveline.differential =
          type === 'limited_slip'
            ? { type: 'limited_slip', efficiency: old.efficiency ?? 0.4, ...(old.sharpness != null ? { sharpness: old.sharpness } : {}) }
            : { type };
      });
    });
    el.append(select);
    el.insertAdjacentHTML('beforeend', '<div class="field-error" role="alert"></div>');
    this.differential = select;
    this.rows.push({ el, row: { select: true } });
    return el;
  }

  /** An input changed: write it to the set-up, or keep its text and why it cannot be read. */
  edit(f, input) {
    const text = input.value;
    if (f.optional && text.trim() === '' && input.validity.valid) {
      // Empty is the default (badInput: the browser holds text that is not a number).
      this.onEdit((setup, unread) => {
        delete unread[f.id];
        f.set(setup, null);
      });
      return;
    }
    const v = input.valueAsNumber;
    const problem = !Number.isFinite(v)
      ? text.trim() === '' ? 'enter a number (the field is empty)' : `"${text}" is not a number`
      : this.outOfBounds(f, v);
    this.onEdit((setup, unread) => {
      if (problem) {
        unread[f.id] = { text, message: problem };
      } else {
        delete unread[f.id];
        f.set(setup, v);
      }
    });
  }

  /**
   * Takes the bounds of every input from the OpenAPI document `doc` (null: none
   * known; the server still checks): the inputs' min, max and tooltip, and the
   * message of a value beyond them.
   */
  setBounds(doc) {
    for (const { field: f, input, row } of this.inputs.values()) {
      const b = doc ? f.bounds(doc) : null;
      f.range = b;
      input.min = b?.min == null ? '' : String(Number.parseFloat(b.min.toPrecision(10)));
      input.max = b?.max == null ? '' : String(Number.parseFloat(b.max.toPrecision(10)));
      const rule = b ? fieldMessage({ path: '', ...b }, { label: '', unit: row.dataset.unit }).replace(/^ ?must be /, '') : '';
      input.title = rule ? `${rule} (the server's bounds)` : '';
    }
  }

  /** Why the value `v` of field `f` is refused (beyond its bounds), or null. */
  outOfBounds(f, v) {
    if (within(f.range, v)) return null;
    return fieldMessage({ path: '', ...f.range, got: v }, { label: this.labelOf(f.id), unit: this.inputs.get(f.id).row.dataset.unit });
  }

  /** The label of field `id`, as problems name it. */
  labelOf(id) {
    const { input, row } = this.inputs.get(id);
    return input.getAttribute('aria-label') || row.querySelector('label').textContent;
  }

  /** Shows `setup`, and the text and message of its inputs in `unread` (those keep what was typed). */
  fill(setup, unread = {}) {
    const s = setup;
    this.unread = unread;
    for (const { field: f, input } of this.inputs.values()) {
      input.disabled = f.enabled ? !f.enabled(s) : false;
      if (unread[f.id]) {
        input.value = unread[f.id].text;
        continue;
      }
      let v = null;
      try {
        v = f.get(s);
      } catch {
        v = null;
      }
      if (document.activeElement !== input || input.value === '') input.value = v == null ? '' : f.digits == null ? compact(v) : compact(Number(v.toFixed(f.digits)));
    }
    for (const name of this.tyreNames) {
      const tire = s[name.dataset.side]?.tire;
      name.textContent = `${name.dataset.side}: ${this.label(tire)}`;
      name.title = isMagicFormula(tire) ? 'A Magic Formula tyre: its friction is its file\'s; the Tyres tab shows its curves' : 'The theoretical-slip tyre of model §4; the Tyres tab puts a Magic Formula tyre on an axle';
    }
    const type = s.driveline?.differential?.type ?? 'open';
    this.differential.value = type;
    const eff = this.inputs.get('efficiency').input;
    eff.disabled = type !== 'limited_slip';
    for (const { el, row } of this.rows) {
      const d = el.querySelector('.derived');
      if (d) d.textContent = row.derived ? row.derived(s) : '';
    }
    this.paintErrors();
  }

  setError(row, inputs, message) {
    row.classList.add('has-error');
    for (const i of inputs) i.setAttribute('aria-invalid', 'true');
    const box = row.querySelector('.field-error');
    box.textContent = box.textContent && !box.textContent.includes(message) ? `${box.textContent}; ${message}` : message;
  }

  clearError(row) {
    row.classList.remove('has-error');
    row.querySelector('.field-error').textContent = '';
    for (const i of row.querySelectorAll('[aria-invalid]')) i.removeAttribute('aria-invalid');
  }

  /**
   * Shows set-up errors of the API (paths relative to the set-up) at their inputs, with
   * those of the unreadable inputs; answers the errors no input of the form names.
   */
  showErrors(errors) {
    this.apiErrors = errors;
    return this.paintErrors();
  }

  paintErrors() {
    for (const { el } of this.rows) this.clearError(el);
    for (const [id, { message }] of Object.entries(this.unread)) {
      const hit = this.inputs.get(id);
      if (hit) this.setError(hit.row, [hit.input], message);
    }
    const elsewhere = [];
    for (const err of this.apiErrors) {
      const hits = [...this.container.querySelectorAll('[data-paths]')].filter((input) =>
        input.dataset.paths.split(' ').some((p) => p === err.path || p.startsWith(`${err.path}.`) || err.path.startsWith(`${p}.`)),
      );
      if (!hits.length) {
        elsewhere.push(err);
        continue;
      }
      for (const input of hits) this.setError(input.closest('.row'), [input], fieldMessage(err));
    }
    return elsewhere;
  }
}
