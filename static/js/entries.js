// The set-ups being compared, as chips: label, a sample of the entry's line style,
// the preset it started from and its condition. The first is the baseline.

import { ENTRY_DASHARRAY } from './colors.js';
import { flatten, presets } from './state.js';
import { compact } from './units.js';
import { esc } from './html.js';
import { isMagicFormula } from './tyre-label.js';


/** Power condition in words. */
export function condition(ax) {
  if (ax > 0) return `power-on +${ax}`;
  if (ax < 0) return `power-off ${ax}`;
  return 'steady';
}

/** Short names of set-up paths, in the form's units: [name, scale of the value]. */
const SHORT = {
  mass: ['mass', 1],
  front_weight_fraction: ['front weight %', 100],
  'aero.front_downforce_area': ['front S·Cz', 1],
  'aero.rear_downforce_area': ['rear S·Cz', 1],
  'aero.drag_area': ['S·Cx', 1],
  'front.roll_stiffness': ['front roll', 1e-3],
  'rear.roll_stiffness': ['rear roll', 1e-3],
  'front.static_camber_deg': ['front camber', 1],
  'rear.static_camber_deg': ['rear camber', 1],
  'front.static_toe_deg': ['front toe', 1],
  'rear.static_toe_deg': ['rear toe', 1],
  'front.tire.friction': ['front μ', 1],
  'rear.tire.friction': ['rear μ', 1],
  'front.tire.pressure': ['front tyre kPa', 1e-3],
  'rear.tire.pressure': ['rear tyre kPa', 1e-3],
  'steering.ratio': ['steering ratio', 1],
};

/** What `setup` changes from `baseline`, in words: "rear roll 200", "LSD". */
export function differences(baseline, setup) {
  const a = flatten(baseline);
  const b = flatten(setup);
  const out = [];
  const diffType = b['driveline.differential.type'];
  if (diffType !== a['driveline.differential.type']) out.push({ limited_slip: 'LSD', locked: 'locked diff', open: 'open diff' }[diffType] || `diff ${diffType}`);
  // Another tyre on an axle is one difference ("rear tyre race_slick"), not one per
  // key of the two tyre objects (nor a file's text).
  const otherTyre = new Set();
  for (const side of ['front', 'rear']) {
    const [ta, tb] = [baseline?.[side]?.tire, setup?.[side]?.tire];
    const kind = (t) => (isMagicFormula(t) ? `mf ${t.tir_id ?? ''} ${t.tir ?? ''}` : 'theoretical_slip');
    if (kind(ta) === kind(tb)) continue;
    otherTyre.add(side);
    out.push(`${side} tyre ${!isMagicFormula(tb) ? 'theoretical slip' : tb.tir_id ?? '.tir'}`);
  }
  for (const path of new Set([...Object.keys(a), ...Object.keys(b)])) {
    // The set-up's own name and description are no difference of the car.
    if (['driveline.differential.type', 'name', 'description'].includes(path) || JSON.stringify(a[path]) === JSON.stringify(b[path])) continue;
    if (otherTyre.has(path.split('.')[0]) && path.split('.')[1] === 'tire') continue;
    const [name, scale] = SHORT[path] || [path.split('.').slice(-2).join(' ').replace(/_/g, ' '), 1];
    const v = b[path];
    out.push(typeof v === 'number' ? `${name} ${compact(v * scale)}` : v === undefined ? `no ${name}` : `${name} ${v}`);
  }
  return out;
}

/**
 * The chip's second line: preset (not for a saved version: its address is said
 * before), condition, and what differs from the baseline.
 */
function subLine(state, e, k, from) {
  const parts = [condition(e.ax)];
  if (!from) parts.unshift(presets.get(e.base)?.id ?? 'custom');
  if (k > 0) {
    const d = differences(state.entries[0].setup, e.setup);
    if (d.length) parts.push(d.length > 2 ? `${d.slice(0, 2).join(', ')} +${d.length - 2}` : d.join(', '));
    else if (e.ax === state.entries[0].ax) parts.push('same as baseline');
  }
  return parts.join(' · ');
}

function sample(k) {
  const dash = ENTRY_DASHARRAY[k % ENTRY_DASHARRAY.length];
  return `<svg width="22" height="8" aria-hidden="true"><line x1="1" y1="4" x2="21" y2="4" stroke="currentColor" stroke-width="2" stroke-dasharray="${dash}"/></svg>`;
}

/**
 * Renders the chips of `state.entries` into `container`; `onSelect(k)` and
 * `onRemove(k)` on clicks; `errors` holds the indexes of entries with errors;
 * `from(e)` the saved version (`name@3`) the figures of an entry come from, or null.
 */
export function renderEntries(container, state, { onSelect, onRemove, errors = new Set(), from = () => null }) {
  container.replaceChildren(
    ...state.entries.map((e, k) => {
      const chip = document.createElement('div');
      chip.className = 'entry';
      chip.setAttribute('role', 'tab');
      chip.setAttribute('aria-selected', String(k === state.active));
      chip.classList.toggle('has-error', errors.has(k));
      chip.dataset.index = String(k);
      chip.tabIndex = 0;
      const saved = from(e);
      const origin = saved ? `<span class="from" title="The figures of ${esc(e.label)} come from the library's version ${esc(saved)}">${esc(saved)}</span> · ` : '';
      chip.innerHTML = `${sample(k)}<span class="name">${esc(e.label)}</span><span class="sub">${origin}${esc(subLine(state, e, k, saved))}</span>`;
      if (saved) chip.dataset.saved = saved;
      chip.title = k === 0 ? 'Baseline' : `Compared with ${state.entries[0].label}`;
      if (k > 0) {
        const remove = document.createElement('button');
        remove.type = 'button';
        remove.className = 'remove';
        remove.textContent = '×';
        remove.setAttribute('aria-label', `Remove ${e.label}`);
        remove.addEventListener('click', (ev) => {
          ev.stopPropagation();
          onRemove(k);
        });
        chip.append(remove);
      }
      chip.addEventListener('click', () => onSelect(k));
      chip.addEventListener('keydown', (ev) => {
        if (ev.key === 'Enter' || ev.key === ' ') onSelect(k);
      });
      return chip;
    }),
  );
}
