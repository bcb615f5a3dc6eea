// The set-up form: the parameters engineers change most, in the units they think in
// (weight and aero balance in %, roll stiffness in kN·m/rad, steering as n:1). Each
// input names the set-up paths it writes, so API errors land at the right input.

import { compact, fmt } from './units.js';
import { fieldMessage } from './field-words.js';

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

/** One input: where it sits, how it reads and writes the set-up. */
function field(id, { get, set, paths, step = 'any', digits = null }) {
  return { id, get, set, paths, step, digits };
}

const axle = (side, key, scale = 1) =>
  field(`${side}.${key}`, {
    get: (s) => (num(s[side]?.[key]) == null ? null : s[side][key] / scale),
    set: (s, v) => {
      s[side][key] = round(v * scale);
    },
    paths: [`${side}.${key}`],
  });

const tyre = (side) =>
  field(`${side}.tire.friction`, {
    get: (s) => num(s[side]?.tire?.friction),
    set: (s, v) => {
      s[side].tire.friction = v;
    },
    paths: [`${side}.tire.friction`],
    step: 0.01,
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
      paths: ['front_weight_fraction'], step: 0.5, digits: 1,
    })],
  },
  { legend: 'Aerodynamics' },
  {
    label: 'Downforce area S·C_z', unit: 'm²',
    fields: [field('downforce_area', {
      get: (s) => aero(s).total,
      set: (s, v) => { setAero(s, v, aero(s).balance ?? lastBalance); },
      paths: ['aero.front_downforce_area', 'aero.rear_downforce_area'], step: 0.05, digits: 3,
    })],
  },
  {
    label: 'Aero balance, front', unit: '%',
    fields: [field('aero_balance', {
      get: (s) => { const b = aero(s).balance; return b == null ? null : 100 * b; },
      set: (s, v) => { lastBalance = v / 100; setAero(s, aero(s).total, lastBalance); },
      paths: ['aero.front_downforce_area', 'aero.rear_downforce_area'], step: 0.5, digits: 1,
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
  { label: 'Tyre friction μ', unit: '', fields: [tyre('front'), tyre('rear')] },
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

/** The set-up form in `container`; calls `onChange()` after each edit of `getSetup()`. */
export class SetupForm {
  constructor(container, { getSetup, onChange }) {
    this.container = container;
    this.getSetup = getSetup;
    this.onChange = onChange;
    this.inputs = new Map(); // field id -> {field, input, row}
    this.rows = [];
    /** Field id → the message of its input that cannot be read (Compute waits for it). */
    this.local = new Map();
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
      fieldset.append(row.select ? this.differentialRow() : this.inputRow(row));
    }
    this.container.replaceChildren(frag);
  }

  inputRow(row) {
    const el = document.createElement('div');
    const pair = row.fields.length > 1;
    el.className = pair ? 'row pair' : 'row';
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
      const s = this.getSetup();
      s.driveline = s.driveline || {};
      const old = s.driveline.differential || {};
      s.driveline.differential =
        select.value === 'limited_slip'
          ? { type: 'limited_slip', efficiency: old.efficiency ?? 0.4, ...(old.sharpness != null ? { sharpness: old.sharpness } : {}) }
          : { type: select.value };
      this.clearError(el);
      this.onChange();
    });
    el.append(select);
    el.insertAdjacentHTML('beforeend', '<div class="field-error" role="alert"></div>');
    this.differential = select;
    this.rows.push({ el, row: { select: true } });
    return el;
  }

  /** An input changed: write it to the set-up. */
  edit(f, input) {
    const v = input.valueAsNumber;
    const { row } = this.inputs.get(f.id);
    this.clearError(row);
    if (!Number.isFinite(v)) {
      this.local.set(f.id, input.value.trim() === '' ? 'enter a number (the field is empty)' : `"${input.value}" is not a number`);
    } else {
      this.local.delete(f.id);
      f.set(this.getSetup(), v);
    }
    this.showLocal(row);
    this.onChange();
  }

  /** Shows the unreadable inputs' messages of `row` (of every row without one). */
  showLocal(only = null) {
    for (const [id, message] of this.local) {
      const { input, row } = this.inputs.get(id);
      if (!only || only === row) this.setError(row, [input], message);
    }
  }

  /** Messages of the inputs that cannot be read, with their labels. */
  problems() {
    return [...this.local].map(([id, message]) => {
      const { input, row } = this.inputs.get(id);
      return `${input.getAttribute('aria-label') || row.querySelector('label').textContent}: ${message}`;
    });
  }

  /** Forgets the inputs that could not be read (another set-up is shown). */
  reset() {
    this.local.clear();
  }

  /** Shows the values of the current set-up. */
  fill() {
    const s = this.getSetup();
    for (const { field: f, input } of this.inputs.values()) {
      if (this.local.has(f.id)) continue; // keeps the text typed, and its error
      let v = null;
      try {
        v = f.get(s);
      } catch {
        v = null;
      }
      if (document.activeElement !== input || input.value === '') input.value = v == null ? '' : f.digits == null ? compact(v) : compact(Number(v.toFixed(f.digits)));
    }
    const type = s.driveline?.differential?.type ?? 'open';
    this.differential.value = type;
    const eff = this.inputs.get('efficiency').input;
    eff.disabled = type !== 'limited_slip';
    for (const { el, row } of this.rows) {
      const d = el.querySelector('.derived');
      if (d) d.textContent = row.derived ? row.derived(s) : '';
    }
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
   * Shows set-up errors (paths relative to the set-up) at their inputs; answers the
   * errors no input of the form names.
   */
  showErrors(errors) {
    for (const { el } of this.rows) this.clearError(el);
    this.showLocal();
    const elsewhere = [];
    for (const err of errors) {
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
