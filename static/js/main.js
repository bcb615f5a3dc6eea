// The page's wiring: state ↔ controls, computing (streamed, cancellable), errors at
// their fields, and the steady-state panel. The first visit computes the `formula`
// preset on its default grid at once.

import { ApiError, Latest, isAbort, postJSON, postStream } from './api.js';
import * as S from './state.js';
import * as U from './units.js';
import { thousands } from './units.js';
import { SetupForm } from './setup-form.js';
import { JsonEditor } from './json-editor.js';
import { GridForm } from './grid-form.js';
import { renderEntries } from './entries.js';
import { Panel } from './panel.js';
import { View, normalise } from './view.js';
import { downloadCSV, downloadJSON } from './export.js';
import { Analysis } from './analysis.js';
import { Telemetry } from './telemetry.js';
import { distribute, noErrors } from './errors.js';
import { theme } from './colors.js';
import * as F from './figures/common.js';
import { esc } from './html.js';
import { plotly2d } from './figures/plotly.js';
import { limits, loadLimits, roomFor } from './limits.js';
import { fieldMessage } from './field-words.js';

const $ = (id) => document.getElementById(id);

let state = null;
let computing = null; // the compute() call whose result is awaited
const mapping = new Latest(); // its request
let lastRequest = null; // JSON of the request of the result shown
let errors = noErrors();
let axProblem = null; // the custom a_x input cannot be read

const active = () => state.entries[state.active];

const setupForm = new SetupForm($('setup-fields'), { getSetup: () => active().setup, onChange: () => changed({ json: true }) });
const jsonEditor = new JsonEditor($('setup-json'), $('json-errors'), {
  getSetup: () => active().setup,
  setSetup: (s) => {
    active().setup = s;
    changed({ form: true });
  },
});
const gridForm = new GridForm($('grid-fields'), {
  getGrid: () => state.grid,
  onChange: () => {
    state.gridCustom = true;
    changed({ grid: true });
  },
});
const panel = new Panel($('panel'), { onClose: () => view.setMark(null) });
const view = new View({ onPoint: solvePoint });

// ---------- status ----------

function setStatus(text, kind = '') {
  const el = $('status');
  el.textContent = text;
  el.className = `status ${kind}`;
}

function setBusy(busy) {
  if (busy) document.body.dataset.status = 'computing';
  $('cancel').disabled = !busy;
  $('progress').hidden = !busy;
}

// ---------- filling the controls ----------

function fillEntry() {
  const e = active();
  axProblem = null;
  $('entry-label').value = e.label;
  $('preset').value = S.presets.has(e.base) ? e.base : '';
  const known = ['0', '0.5', '-0.5'];
  const key = String(e.ax);
  $('power').value = known.includes(key) ? key : 'custom';
  $('power-custom').hidden = known.includes(key);
  $('power-custom').value = String(e.ax);
  setupForm.fill();
  jsonEditor.fill({ force: true });
  showEntryErrors();
  setupChanged();
}

function fillEntries() {
  const withErrors = new Set([...errors.entries.keys()].filter((k) => errors.entries.get(k).length));
  renderEntries($('entries'), state, { onSelect: selectEntry, onRemove: removeEntry, errors: withErrors });
  $('entry-add').disabled = !roomFor(state.entries.length, 1);
  $('entry-power-pair').disabled = !roomFor(state.entries.length, 2);
  $('entries-hint').textContent = state.entries.length > 1 ? `${state.entries[0].label} is the baseline` : 'add a set-up to compare';
}

function fillUnits() {
  for (const seg of document.querySelectorAll('.seg')) {
    const value = state.units[seg.dataset.unit];
    for (const b of seg.querySelectorAll('button')) b.setAttribute('aria-pressed', String(b.dataset.value === value));
  }
}

function fillGrid() {
  gridForm.fill();
  $('grid-count').textContent = `≈ ${thousands(gridForm.solveCount())} solves per set-up on this grid`;
}

function fillAll() {
  fillEntries();
  fillEntry();
  fillGrid();
  fillUnits();
  markStale();
}

// ---------- changes ----------

let saveTimer = 0;
function saveSoon() {
  clearTimeout(saveTimer);
  saveTimer = setTimeout(() => S.save(state), 250);
}

/** After an edit: refresh what depends on it, save, and show that the result is stale. */
function changed({ form = false, json = false, grid = false, entries = false } = {}) {
  if (form || json) setupForm.fill();
  if (json) jsonEditor.fill();
  if (grid) fillGrid();
  // The chips say what differs from the baseline.
  if (entries || form || json) fillEntries();
  saveSoon();
  markStale();
  if (form || json) setupChanged();
}

function requestBody() {
  const g = state.grid;
  const grid = { speeds: g.speeds, steer_deg: g.steer_deg, steer_lines_deg: g.steer_lines_deg, ay_levels: g.ay_levels };
  if (state.entries.length === 1) {
    const e = state.entries[0];
    return { path: '/v1/map/stream', body: { setup: e.setup, longitudinal_acceleration: e.ax, ...grid } };
  }
  return {
    path: '/v1/compare/stream',
    body: { entries: state.entries.map((e) => ({ label: e.label, setup: e.setup, longitudinal_acceleration: e.ax })), ...grid },
  };
}

/** Marks the compute button and dims the figures while they do not show the form. */
function markStale() {
  const stale = view.result != null && lastRequest !== JSON.stringify(requestBody().body);
  $('compute').classList.toggle('stale', stale);
  $('figures').classList.toggle('outdated', stale);
  $('outdated').hidden = !stale;
}

/** What keeps Compute from running: the inputs that cannot be read, in the form's words. */
function inputProblems() {
  const list = [...setupForm.problems(), ...gridForm.problems()];
  if (axProblem) list.push(`Condition: ${axProblem}`);
  if (jsonEditor.invalid) list.push('Full set-up (JSON): the JSON cannot be read');
  return list;
}

function selectEntry(k) {
  state.active = k;
  setupForm.reset();
  fillEntries();
  fillEntry();
  saveSoon();
}

function removeEntry(k) {
  state.entries.splice(k, 1);
  setupForm.reset();
  const moved = new Map();
  for (const [j, list] of errors.entries) if (j !== k) moved.set(j > k ? j - 1 : j, list);
  errors.entries = moved;
  state.active = Math.min(state.active, state.entries.length - 1);
  fillEntries();
  fillEntry();
  saveSoon();
  markStale();
}

function addEntry(copy) {
  if (!roomFor(state.entries.length, 1)) return null;
  // Next to the selected set-up.
  state.active += 1;
  state.entries.splice(state.active, 0, copy);
  setupForm.reset();
  fillEntries();
  fillEntry();
  saveSoon();
  markStale();
  return copy;
}

/** Opens or closes the form's drawer (tablet and phone widths). */
function drawer(open) {
  document.body.classList.toggle('drawer-open', open);
  $('drawer-toggle').setAttribute('aria-expanded', String(open));
}
const narrow = () => window.matchMedia('(max-width: 1100px)').matches;

function bindControls() {
  $('drawer-toggle').addEventListener('click', () => drawer(!document.body.classList.contains('drawer-open')));
  $('drawer-close').addEventListener('click', () => drawer(false));
  $('controls-form').addEventListener('submit', (ev) => {
    ev.preventDefault();
    compute();
  });
  $('entry-add').addEventListener('click', () => {
    const e = active();
    addEntry({ ...S.clone(e), label: S.nextLabel(state.entries) });
  });
  $('entry-power-pair').addEventListener('click', () => {
    // A power-on and a power-off copy of the selected set-up, next to it; the
    // selected one stays as it is. Copies already there are not made again.
    const e = active();
    const base = e.label.replace(/ power-(on|off)$/, '');
    const copies = [
      { label: `${base} power-on`, ax: 0.5 },
      { label: `${base} power-off`, ax: -0.5 },
    ].filter((c) => !state.entries.some((x) => x.label === c.label));
    if (!copies.length) {
      setStatus(`${base} power-on and power-off are already compared.`);
      return;
    }
    if (!roomFor(state.entries.length, copies.length)) {
      setStatus(`A comparison holds at most ${limits.maxEntries} set-ups.`, 'error');
      return;
    }
    const from = state.active;
    for (const c of copies) addEntry({ ...S.clone(e), ...c });
    state.active = from;
    fillEntries();
    fillEntry();
  });
  $('entry-label').addEventListener('change', () => {
    active().label = $('entry-label').value.trim() || S.nextLabel(state.entries);
    changed({ entries: true });
  });
  $('preset').addEventListener('change', () => {
    const id = $('preset').value;
    const e = active();
    e.base = id;
    e.setup = S.clone(S.presets.get(id).setup);
    setupForm.reset();
    if (state.active === 0 && !state.gridCustom) {
      state.grid = S.clone(S.presets.get(id).grid);
      gridForm.reset();
    }
    fillEntries();
    fillEntry();
    changed({ grid: true });
  });
  $('power').addEventListener('change', () => {
    const v = $('power').value;
    $('power-custom').hidden = v !== 'custom';
    if (v !== 'custom') {
      active().ax = Number(v);
      axProblem = null;
      showAxProblem();
    }
    changed({ entries: true });
  });
  $('power-custom').addEventListener('change', () => {
    const v = $('power-custom').valueAsNumber;
    axProblem = Number.isFinite(v) ? null : 'enter a longitudinal acceleration in m/s²';
    if (!axProblem) active().ax = v;
    showAxProblem();
    changed({ entries: true });
  });
  $('grid-reset').addEventListener('click', () => {
    state.grid = S.clone(S.presets.get(state.entries[0].base).grid);
    state.gridCustom = false;
    gridForm.reset();
    gridForm.showErrors([]);
    changed({ grid: true });
  });
  for (const seg of document.querySelectorAll('.seg')) {
    seg.addEventListener('click', (ev) => {
      const b = ev.target.closest('button');
      if (!b) return;
      state.units[seg.dataset.unit] = b.dataset.value;
      view.units = panel.units = new U.Units(state.units);
      fillUnits();
      saveSoon();
      panel.refresh();
      view.draw();
    });
  }
  $('compute').addEventListener('click', compute);
  $('cancel').addEventListener('click', () => mapping.abort());
  $('download-json').addEventListener('click', () => view.result && downloadJSON(view.result.raw));
  $('download-csv').addEventListener('click', () => view.result && downloadCSV(view.result.entries));
  $('share-link').addEventListener('click', async () => {
    const link = S.shareLink(state);
    try {
      await navigator.clipboard.writeText(link);
      setStatus('Link copied: it restores the set-ups, the grid and the comparison.');
    } catch {
      window.prompt('Copy this link:', link);
    }
  });
  window.matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => view.draw());
  document.addEventListener('keydown', (ev) => {
    if ((ev.ctrlKey || ev.metaKey) && ev.key === 'Enter') compute();
  });
}

// ---------- errors ----------

/** Shows the active entry's errors at its fields, the rest in the lists. */
function showEntryErrors() {
  const list = errors.entries.get(state.active) || [];
  const setupErrors = list.filter((e) => e.path.startsWith('setup')).map((e) => ({ ...e, path: e.path.replace(/^setup\.?/, '') }));
  const elsewhere = setupForm.showErrors(setupErrors);
  jsonEditor.showErrors(setupErrors);
  if (elsewhere.length) $('json-block').open = true;
  const row = document.querySelector('[data-field="longitudinal_acceleration"]');
  const ax = list.filter((e) => e.path === 'longitudinal_acceleration');
  const messages = [...(axProblem ? [axProblem] : []), ...ax.map(fieldMessage)];
  row.classList.toggle('has-error', messages.length > 0);
  row.querySelector('.field-error').textContent = messages.join('; ');
}

function showAxProblem() {
  showEntryErrors();
  $('power-custom').toggleAttribute('aria-invalid', axProblem != null);
}

function showErrors() {
  showEntryErrors();
  const gridLeft = gridForm.showErrors(errors.grid);
  const others = [...errors.other, ...gridLeft];
  for (const [k, list] of errors.entries) {
    if (k >= state.entries.length) others.push(...list);
    for (const e of list) if (!e.path.startsWith('setup') && e.path !== 'longitudinal_acceleration') others.push({ ...e, label: state.entries[k]?.label ?? String(k) });
  }
  $('other-errors').replaceChildren(
    ...others.map((e) => {
      const li = document.createElement('li');
      const text = e.path ? fieldMessage(e) : e.message;
      li.textContent = e.label ? `${e.label}: ${text}` : text;
      return li;
    }),
  );
  fillEntries();
}

function clearErrors() {
  errors = noErrors();
  showErrors();
}

// ---------- computing ----------

/**
 * Computes the MAP of the form (or shows why not). `early`: a request already sent
 * for it (the first visit's, sent before the presets were loaded), used if its answer
 * is for the same set-up and grid.
 */
async function compute(early = null) {
  const problems = inputProblems();
  if (problems.length) {
    // Never computes something else than the form shows.
    setStatus(`Not computed: ${problems.join('; ')}.`, 'error');
    if (jsonEditor.invalid) $('json-block').open = true;
    document.body.dataset.status = 'error';
    return;
  }
  const job = {};
  computing = job;
  if (narrow()) drawer(false); // the figures are what the user wants to see now
  const { path, body } = requestBody();
  const snapshot = JSON.stringify(body);
  const entries = S.clone(state.entries);
  clearErrors();
  setBusy(true);
  $('progress').removeAttribute('value');
  setStatus(entries.length > 1 ? `Computing ${entries.length} MAPs…` : 'Computing the MAP…');
  const started = early ? early.started : performance.now();
  try {
    // A MAP still computing is aborted (the server then stops it).
    let raw = early ? await early.pending : null;
    if (raw && !sameRequest(raw, body)) raw = null;
    if (!raw) {
      const pending = streamMap(path, body);
      // The first time: Plotly compiles while the server computes.
      plotly2d().catch(() => {});
      raw = await pending;
    }
    if (computing !== job) return;
    setStatus('Drawing…');
    lastRequest = snapshot;
    const result = normalise(raw, entries);
    const drawn = await view.draw(result);
    if (computing !== job || drawn === false) return;
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    setStatus(`Done in ${seconds} s. Click a point of a MAP to see that steady state.`);
    $('download-json').disabled = false;
    $('download-csv').disabled = false;
    document.body.dataset.status = 'ready';
  } catch (err) {
    if (computing !== job) return;
    if (isAbort(err)) {
      setStatus('Cancelled.');
      document.body.dataset.status = 'cancelled';
    } else if (err instanceof ApiError) {
      errors = distribute(err, entries.length > 1);
      showErrors();
      setStatus(err.code === 'invalid_input' ? 'The set-up or the grid has errors, shown at their fields.' : err.message, 'error');
      document.body.dataset.status = 'error';
    } else {
      console.error(err);
      setStatus(`Failed: ${err.message}`, 'error');
      document.body.dataset.status = 'error';
    }
  } finally {
    if (computing === job) {
      computing = null;
      setBusy(false);
      markStale();
    }
  }
}

function onProgress(done, total) {
  $('progress').max = total;
  $('progress').value = done;
  setStatus(`Computing: ${done} of ${total} lines…`);
}

/** Posts a MAP request (aborting the one before); resolves with its result. */
function streamMap(path, body) {
  return mapping.run((signal) => postStream(path, body, { signal, onProgress }));
}

/** Whether a /v1/map answer is for the set-up, condition and grid of `body`. */
function sameRequest(raw, body) {
  const p = raw.provenance;
  if (!p || body.entries) return false;
  const grid = { speeds: body.speeds, steer_deg: body.steer_deg, steer_lines_deg: body.steer_lines_deg, ay_levels: body.ay_levels };
  const norm = (x) => JSON.stringify(x, (k, v) => (typeof v === 'number' ? Number(v) : v));
  return norm(p.setup) === norm(body.setup) && (p.longitudinal_acceleration ?? 0) === (body.longitudinal_acceleration ?? 0) && norm(p.grid) === norm(grid);
}

const solving = new Latest();

/** A click on a MAP point: solve it again with its wheels, show it in the panel. */
async function solvePoint(u, delta, entryIndex) {
  const e = view.result.entries[entryIndex] || view.result.entries[0];
  const setup = e.map.provenance.setup;
  panel.loading(e.label, u, delta);
  try {
    const body = { setup, u, delta_deg: delta, longitudinal_acceleration: e.ax };
    const point = await solving.run((signal) => postJSON('/v1/solve', body, signal));
    panel.show(e.label, point, setup, e.ax);
    view.setMark({ u, delta_deg: delta, ...point });
  } catch (err) {
    if (isAbort(err)) return; // another point was clicked
    panel.error(e.label, err.message);
  }
}

// ---------- tabs: the MAP, the set-up analysis, telemetry ----------
const currentTab = () => $('figures').dataset.tab;

function showTab(tab) {
  $('figures').dataset.tab = tab;
  for (const b of document.querySelectorAll('.tabs button')) b.setAttribute('aria-selected', String(b.dataset.tab === tab));
  // The steady-state panel explains a MAP point: it does not stay over another tab.
  panel.close();
  if (tab === 'map') view.shown();
  // Plotly sizes its figures on the window's resize event (those drawn while hidden too).
  else requestAnimationFrame(() => window.dispatchEvent(new Event('resize')));
  if (tab === 'analysis') analysis.shown();
  if (tab === 'telemetry') telemetry.shown();
}

/** The set-up the form holds changed (or another one is selected). */
function setupChanged() {
  if (!state) return;
  analysis.schedule();
  telemetry.prefill(active().setup);
}

const analysis = new Analysis({ setup: () => (state ? active().setup : null), label: () => (state ? active().label : ''), shown: () => currentTab() === 'analysis' });
const telemetry = new Telemetry({ setup: () => (state ? active().setup : null), shown: () => currentTab() === 'telemetry' });
for (const b of document.querySelectorAll('.tabs button')) b.addEventListener('click', () => showTab(b.dataset.tab));

// ---------- start ----------

async function start() {
  document.body.dataset.status = 'loading';
  bindControls();
  // A first visit (nothing saved) shows the default preset on its own grid: ask for
  // that MAP at once, while the presets load (the request of the form, once loaded,
  // is the same; compute checks the answer's provenance).
  let early = null;
  if (!S.hasSaved()) {
    early = { started: performance.now(), pending: streamMap('/v1/map/stream', { preset: S.FIRST_PRESET }).catch(() => null) };
    plotly2d().catch(() => {});
  }
  try {
    await Promise.all([S.loadPresets(), loadLimits()]);
  } catch (err) {
    setStatus(`Cannot load the presets: ${err.message}`, 'error');
    document.body.dataset.status = 'error';
    return;
  }
  $('preset').innerHTML = S.presetList.map((p) => `<option value="${esc(p.id)}" title="${esc(p.description)}">${esc(p.name)}</option>`).join('');
  state = S.restore() || S.defaultState();
  view.units = panel.units = new U.Units(state.units);
  fillAll();
  S.save(state);
  window.gripmap = { get state() { return state; }, get result() { return view.result; }, view };
  await compute(early);
}

start();
