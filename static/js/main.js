// The page's wiring: state ↔ controls, computing (streamed, cancellable), errors at
// their fields, and the steady-state panel. The first visit computes the `formula`
// preset on its default grid at once.

import { ApiError, Latest, isAbort, postJSON, postStream } from './api.js';
import * as S from './state.js';
import { Store, when } from './store.js';
import { firstMap } from './boot.js';
import * as U from './units.js';
import { thousands } from './units.js';
import { SetupForm } from './setup-form.js';
import { JsonEditor } from './json-editor.js';
import { GridForm } from './grid-form.js';
import { renderEntries } from './entries.js';
import { Panel } from './panel.js';
import { View, normalise } from './view.js';
import { downloadCSV, downloadJSON } from './export.js';
import { downloadReport as saveReport } from './report.js';
import { Analysis } from './analysis.js';
import { Telemetry } from './telemetry.js';
import { Tyres } from './tyres.js';
import { Ymd } from './ymd.js';
import { WhatToChange } from './change.js';
import { Manoeuvre } from './manoeuvre.js';
import { Library } from './library.js';
import { entryLabel, loadedFrom, libraryMessage, provenanceAddress, provenanceWords, sameAddress, unmodifiedAddress } from './library-data.js';
import { distribute, noErrors } from './errors.js';
import { esc } from './html.js';
import { plotly2d } from './figures/plotly.js';
import { exportable } from './figures/common.js';
import { limits, loadLimits, roomFor } from './limits.js';
import { fieldMessage } from './field-words.js';
import { loadSchema } from './bounds.js';

const $ = (id) => document.getElementById(id);

/**
 * The page's state, in one store: the set-ups (`entries`, each with a page-only `id`),
 * the selected one, the grid, the units; `unread`: per entry id, the text of its
 * inputs that cannot be read (`fields`: field id → {text, message}; `ax`; `json`),
 * kept with its entry until fixed; `errors`: the API's last errors; `shown`: the
 * request (JSON) whose result the figures show; `provenance`: per entry id, the
 * saved version (`name@3`) its figures were computed from, as the answer named it.
 * An entry loaded from the library keeps `loaded` (its address and set-up): while
 * its set-up is that version unmodified, it is computed by its address.
 */
const store = new Store();
let computing = null; // the compute() call whose result is awaited
const mapping = new Latest(); // its request

const active = (s = store.state) => s.entries[s.active];
const unreadOf = (s, e = active(s)) => {
  if (!s.unread[e.id]) s.unread[e.id] = { fields: {}, ax: null, json: null };
  return s.unread[e.id];
};
let entryIds = 0;
/** Gives an entry its page-only id (the store keeps unread text by it). */
const withId = (e) => ({ ...e, id: ++entryIds });

/** The state of the store from a saved or default state (S.restore, S.defaultState). */
function fromSaved(saved) {
  return { ...saved, entries: saved.entries.map(withId), unread: {}, errors: noErrors(), shown: null, provenance: {} };
}

const setupForm = new SetupForm($('setup-fields'), {
  onEdit: (edit) => store.update((s) => edit(active(s).setup, unreadOf(s).fields)),
  // Built-in tyres by their names, uploaded files by theirs (the Tyres tab knows them).
  label: (tire) => tyres.label(tire),
});
const jsonEditor = new JsonEditor($('setup-json'), $('json-errors'), {
  onSetup: (value) => store.update((s) => {
    active(s).setup = value;
    unreadOf(s).json = null;
  }),
  onUnread: (text, message) => store.update((s) => {
    unreadOf(s).json = text == null ? null : { text, message };
  }),
});
const gridForm = new GridForm($('grid-fields'), {
  onEdit: (edit) => store.update((s) => {
    edit(s.grid);
    s.gridCustom = true;
  }),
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

// ---------- rendering the state ----------

/** The selected entry's controls: label, preset, condition, form, JSON, errors. */
function fillEntry(s, { switched = false } = {}) {
  const e = active(s);
  const unread = unreadOf(s, e);
  $('entry-label').value = e.label;
  $('preset').value = S.presets.has(e.base) ? e.base : '';
  const known = ['0', '0.5', '-0.5'];
  const key = String(e.ax);
  const custom = unread.ax != null || !known.includes(key);
  $('power').value = custom ? 'custom' : key;
  $('power-custom').hidden = !custom;
  if (switched || document.activeElement !== $('power-custom')) $('power-custom').value = unread.ax ? unread.ax.text : String(e.ax);
  $('power-custom').toggleAttribute('aria-invalid', unread.ax != null);
  setupForm.fill(e.setup, unread.fields);
  jsonEditor.fill(e.setup, unread.json, { force: switched });
  showEntryErrors(s);
}

function fillEntries(s) {
  const withErrors = new Set(s.entries.map((e, k) => k).filter((k) => (s.errors.entries.get(k) || []).length || hasUnread(s, s.entries[k])));
  renderEntries($('entries'), s, { onSelect: selectEntry, onRemove: removeEntry, errors: withErrors, from: (e) => shownFrom(s, e) });
  $('entry-add').disabled = !roomFor(s.entries.length, 1);
  $('entry-power-pair').disabled = !roomFor(s.entries.length, 2);
  $('entries-hint').textContent = s.entries.length > 1 ? `${s.entries[0].label} is the baseline` : 'add a set-up to compare';
}

function fillUnits(units) {
  for (const seg of document.querySelectorAll('.seg')) {
    const value = units[seg.dataset.unit];
    for (const b of seg.querySelectorAll('button')) b.setAttribute('aria-pressed', String(b.dataset.value === value));
  }
}

function fillGrid(s) {
  gridForm.fill(s.grid, new U.Units(s.units));
  $('grid-count').textContent = `≈ ${thousands(gridForm.solveCount())} solves per set-up on this grid`;
}

const hasUnread = (s, e) => {
  const u = s.unread[e.id];
  return Boolean(u && (Object.keys(u.fields).length || u.ax || u.json));
};

let saveTimer = 0;
function saveSoon(s) {
  clearTimeout(saveTimer);
  saveTimer = setTimeout(() => S.save(s), 250);
}

/** What each part of the page draws from the state; each redraws only when its part changed. */
function subscribeRenders() {
  store.subscribe(when((s) => s.units, (units, s) => {
    const u = new U.Units(units);
    // Which of the figures' two sets of ã_y labels, and of their two axes of a speed or
    // an ã_y, the CSS shows (figures/common.js' levelTexts and unitAxes).
    document.documentElement.dataset.acc = u.accUnit;
    document.documentElement.dataset.speed = u.speedUnit;
    fillUnits(units);
    view.units = panel.units = u;
    analysis.setUnits(u);
    fillGrid(s);
    panel.refresh();
    if (view.result) view.draw();
    ymd.draw();
    change.draw();
    manoeuvre.setUnits(u);
    telemetry.drawMap();
  }));
  store.subscribe(when((s) => [s.entries.map((e) => [e.label, e.base, e.ax, e.setup, shownFrom(s, e)]), s.active, s.entries.map((e) => hasUnread(s, e)), s.errors.version], (v, s) => fillEntries(s)));
  // Under the status line: the saved versions the figures come from (gone once edited).
  store.subscribe(when((s) => s.entries.map((e) => [e.label, shownFrom(s, e)]), (list) => {
    const words = provenanceWords(list);
    $('provenance').textContent = words;
    $('provenance').hidden = !words;
  }));
  let selected = null;
  store.subscribe(when((s) => [active(s).id, active(s), s.unread[active(s).id], s.errors.version], (v, s) => {
    const switched = selected !== active(s).id;
    selected = active(s).id;
    fillEntry(s, { switched });
  }));
  store.subscribe(when((s) => s.grid, (v, s) => fillGrid(s)));
  store.subscribe(when((s) => [active(s).setup, active(s).ax, active(s).label], () => setupChanged()));
  store.subscribe(when((s) => s.grid, () => change.setupChanged()));
  store.subscribe(when((s) => S.serialise(s), (v, s) => saveSoon(s)));
  store.subscribe(when((s) => s.errors.version, (v, s) => showErrors(s)));
  store.subscribe(markStale);
}

/** The saved version (`name@3`) entry `e` holds unmodified, or null. */
const savedOf = (e) => unmodifiedAddress(e.loaded, e.setup);

/** The car of entry `e` in a request: the saved version by its address while unmodified (the answer then names it), else the set-up as it is. */
const carOf = (e) => {
  const saved = savedOf(e);
  return saved ? { saved } : { setup: e.setup };
};

/** The saved version the figures of entry `e` come from, while the entry still holds it; else null. */
function shownFrom(s, e) {
  const from = s.provenance[e.id];
  return from && sameAddress(from, savedOf(e)) ? from : null;
}

function requestBody(s = store.state) {
  const g = s.grid;
  const grid = { speeds: g.speeds, steer_deg: g.steer_deg, steer_lines_deg: g.steer_lines_deg, ay_levels: g.ay_levels };
  if (s.entries.length === 1) {
    const e = s.entries[0];
    return { path: '/v1/map/stream', body: { ...carOf(e), longitudinal_acceleration: e.ax, ...grid } };
  }
  return {
    path: '/v1/compare/stream',
    body: { entries: s.entries.map((e) => ({ label: e.label, ...carOf(e), longitudinal_acceleration: e.ax })), ...grid },
  };
}

/** Marks the compute button and dims the figures while they do not show the form. */
function markStale(s) {
  const stale = view.result != null && s.shown !== JSON.stringify(requestBody(s).body);
  $('compute').classList.toggle('stale', stale);
  $('figures').classList.toggle('outdated', stale);
  $('outdated').hidden = !stale;
}

/** What keeps Compute from running: the inputs that cannot be read, of every set-up, in the form's words. */
function inputProblems(s) {
  const list = [];
  const named = s.entries.length > 1;
  for (const e of s.entries) {
    const u = s.unread[e.id];
    if (!u) continue;
    const of = (text) => (named ? `${e.label}: ${text}` : text);
    for (const [id, { message }] of Object.entries(u.fields)) list.push(of(`${setupForm.labelOf(id)}: ${message}`));
    if (u.ax) list.push(of(`Condition: ${u.ax.message}`));
    if (u.json) list.push(of('Full set-up (JSON): the JSON cannot be read'));
  }
  list.push(...gridForm.problems());
  return list;
}

function selectEntry(k) {
  store.update((s) => {
    s.active = k;
  });
}

/** Moves the API's errors of entries after `k` by `by` (an entry was removed or added there). */
function shiftErrors(s, k, by) {
  const moved = new Map();
  for (const [j, list] of s.errors.entries) {
    if (j === k && by < 0) continue;
    moved.set(j >= k ? j + by : j, list);
  }
  s.errors = { ...s.errors, entries: moved, version: s.errors.version + 1 };
}

function removeEntry(k) {
  store.update((s) => {
    delete s.unread[s.entries[k].id];
    s.entries.splice(k, 1);
    shiftErrors(s, k, -1);
    s.active = Math.min(s.active > k ? s.active - 1 : s.active, s.entries.length - 1);
  });
}

/** Adds `copies` (entries) next to the selected set-up; `select` the first of them. */
function addEntries(copies, { select = true } = {}) {
  store.update((s) => {
    if (!roomFor(s.entries.length, copies.length)) return;
    const at = s.active + 1;
    s.entries.splice(at, 0, ...copies.map(withId));
    shiftErrors(s, at, copies.length);
    if (select) s.active = at;
  });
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
    const s = store.state;
    const e = active(s);
    addEntries([{ label: S.nextLabel(s.entries), base: e.base, setup: S.clone(e.setup), ax: e.ax, loaded: e.loaded }]);
  });
  $('entry-power-pair').addEventListener('click', () => {
    // A power-on and a power-off copy of the selected set-up, next to it; the
    // selected one stays as it is. Copies already there are not made again.
    const s = store.state;
    const e = active(s);
    const base = e.label.replace(/ power-(on|off)$/, '');
    const copies = [
      { label: `${base} power-on`, ax: 0.5 },
      { label: `${base} power-off`, ax: -0.5 },
    ].filter((c) => !s.entries.some((x) => x.label === c.label));
    if (!copies.length) {
      setStatus(`${base} power-on and power-off are already compared.`);
      return;
    }
    if (!roomFor(s.entries.length, copies.length)) {
      setStatus(`A comparison holds at most ${limits.maxEntries} set-ups.`, 'error');
      return;
    }
    addEntries(copies.map((c) => ({ base: e.base, setup: S.clone(e.setup), loaded: e.loaded, ...c })), { select: false });
  });
  $('entry-label').addEventListener('change', () => {
    store.update((s) => {
      active(s).label = $('entry-label').value.trim() || S.nextLabel(s.entries);
    });
  });
  $('preset').addEventListener('change', () => {
    const id = $('preset').value;
    store.update((s) => {
      const e = active(s);
      e.base = id;
      e.setup = S.clone(S.presets.get(id).setup);
      delete e.loaded;
      // A new set-up: the text typed for the old one goes with it.
      delete s.unread[e.id];
      if (s.active === 0 && !s.gridCustom) {
        s.grid = S.clone(S.presets.get(id).grid);
        gridForm.reset();
      }
    });
  });
  $('power').addEventListener('change', () => {
    const v = $('power').value;
    if (v === 'custom') {
      // Nothing changes until a value is entered.
      $('power-custom').hidden = false;
      $('power-custom').focus();
      return;
    }
    store.update((s) => {
      active(s).ax = Number(v);
      unreadOf(s).ax = null;
    });
  });
  $('power-custom').addEventListener('change', () => {
    const input = $('power-custom');
    const v = input.valueAsNumber;
    store.update((s) => {
      if (Number.isFinite(v)) {
        active(s).ax = v;
        unreadOf(s).ax = null;
      } else {
        unreadOf(s).ax = { text: input.value, message: 'enter a longitudinal acceleration in m/s²' };
      }
    });
  });
  $('grid-reset').addEventListener('click', () => {
    gridForm.reset();
    store.update((s) => {
      s.grid = S.clone(S.presets.get(s.entries[0].base).grid);
      s.gridCustom = false;
      s.errors = { ...s.errors, grid: [], version: s.errors.version + 1 };
    });
  });
  for (const seg of document.querySelectorAll('.seg')) {
    seg.addEventListener('click', (ev) => {
      const b = ev.target.closest('button');
      if (!b) return;
      store.update((s) => {
        s.units = { ...s.units, [seg.dataset.unit]: b.dataset.value };
      });
    });
  }
  $('compute').addEventListener('click', () => compute());
  $('cancel').addEventListener('click', () => mapping.abort());
  $('download-json').addEventListener('click', () => withWhole((whole) => downloadJSON(whole.raw)));
  $('download-csv').addEventListener('click', () => withWhole((whole) => downloadCSV(whole.entries, view.units)));
  $('download-report').addEventListener('click', downloadReport);
  $('share-link').addEventListener('click', async () => {
    const link = S.shareLink(store.state);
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
function showEntryErrors(s) {
  const list = s.errors.entries.get(s.active) || [];
  const setupErrors = list.filter((e) => e.path.startsWith('setup')).map((e) => ({ ...e, path: e.path.replace(/^setup\.?/, '') }));
  const elsewhere = setupForm.showErrors(setupErrors);
  jsonEditor.showErrors(setupErrors);
  if (elsewhere.length) $('json-block').open = true;
  const row = document.querySelector('[data-field="longitudinal_acceleration"]');
  const ax = list.filter((e) => e.path === 'longitudinal_acceleration');
  const unread = unreadOf(s).ax;
  const messages = [...(unread ? [unread.message] : []), ...ax.map(fieldMessage)];
  row.classList.toggle('has-error', messages.length > 0);
  row.querySelector('.field-error').textContent = messages.join('; ');
}

function showErrors(s) {
  showEntryErrors(s);
  const gridLeft = gridForm.showErrors(s.errors.grid);
  const others = [...s.errors.other, ...gridLeft];
  for (const [k, list] of s.errors.entries) {
    if (k >= s.entries.length) others.push(...list);
    for (const e of list) if (!e.path.startsWith('setup') && e.path !== 'longitudinal_acceleration') others.push({ ...e, label: s.entries[k]?.label ?? String(k) });
  }
  $('other-errors').replaceChildren(
    ...others.map((e) => {
      const li = document.createElement('li');
      const text = e.path ? fieldMessage(e) : e.message;
      li.textContent = e.label ? `${e.label}: ${text}` : text;
      return li;
    }),
  );
}

/** Replaces the API's errors (none: `noErrors()`). */
function setErrors(errors) {
  store.update((s) => {
    s.errors = { ...errors, version: (s.errors?.version ?? 0) + 1 };
  });
}

// ---------- computing ----------

/**
 * Computes the MAP of the form (or shows why not). `early`: a request already sent
 * for it (the first visit's, sent before the presets were loaded), used if its answer
 * is for the same set-up and grid.
 */
async function compute(early = null) {
  const problems = inputProblems(store.state);
  if (problems.length) {
    // Never computes something else than the form shows.
    setStatus(`Not computed: ${problems.join('; ')}.`, 'error');
    if (unreadOf(store.state).json) $('json-block').open = true;
    document.body.dataset.status = 'error';
    return;
  }
  const job = {};
  computing = job;
  if (narrow()) drawer(false); // the figures are what the user wants to see now
  const { path, body } = requestBody();
  const snapshot = JSON.stringify(body);
  const entries = S.clone(store.state.entries);
  setErrors(noErrors());
  setBusy(true);
  $('progress').removeAttribute('value');
  setStatus(entries.length > 1 ? `Computing ${entries.length} MAPs…` : 'Computing the MAP…');
  const started = early ? early.started : performance.now();
  try {
    // A MAP still computing is aborted (the server then stops it).
    let raw = early ? await early.pending : null;
    if (raw && !sameRequest(raw, body)) raw = null;
    const kept = raw != null; // the server's kept answer (GET /v1/presets/{id}/map)
    // The answer has the figures' point quantities only (a third of the bytes to read):
    // the whole one is asked for when a download needs it. A comparison's has them all.
    let whole = kept ? early.whole : null;
    if (!kept) {
      const single = path === '/v1/map/stream';
      const pending = streamMap(path, single ? { ...body, points: S.FIGURE_POINTS } : body);
      if (single) whole = () => postJSON('/v1/map', body);
      // The first time: Plotly compiles while the server computes.
      plotly2d().catch(() => {});
      raw = await pending;
    }
    if (computing !== job) return;
    // Where the time goes, for the browser test's report (with view.js's draw measures).
    performance.measure('map request', { start: started, end: performance.now() });
    setStatus('Drawing…');
    const result = normalise(raw, entries);
    result.whole = wholeOf(result, whole, entries);
    result.kept = kept;
    store.update((s) => {
      s.shown = snapshot;
      // The saved versions the answer says it computed, by entry (none for a set-up posted as it is).
      s.provenance = Object.fromEntries(result.entries.map((r, k) => [entries[k].id, provenanceAddress(r.map.provenance)]).filter(([, a]) => a));
    });
    const drawn = await view.draw(result);
    if (computing !== job || drawn === false) return;
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    setStatus(`Done in ${seconds} s. Click a point of a MAP to see that steady state.`);
    $('download-json').disabled = false;
    $('download-csv').disabled = false;
    $('download-report').disabled = false;
    document.body.dataset.status = 'ready';
  } catch (err) {
    if (computing !== job) return;
    if (isAbort(err)) {
      setStatus('Cancelled.');
      document.body.dataset.status = 'cancelled';
    } else if (err instanceof ApiError && (err.code === 'unauthorized' || err.code === 'insufficient_role')) {
      // A saved version (or, with --require-token-for-compute, any computation) needs
      // the library's token: the Library panel asks for it, and Compute runs again.
      const text = `Not computed: ${libraryMessage(err, { action: 'read' })}`;
      setStatus(text, 'error');
      document.body.dataset.status = 'error';
      if (narrow()) drawer(true);
      libraryPanel.askToken(text, () => compute());
    } else if (err instanceof ApiError) {
      setErrors(distribute(err, entries.length > 1));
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
      markStale(store.state);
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

/**
 * `() => promise` of `result` with every point quantity: itself, or (`fetchWhole`:
 * the answer had the figures' quantities only) the whole answer asked for once.
 */
function wholeOf(result, fetchWhole, entries) {
  if (!fetchWhole) return () => Promise.resolve(result);
  let pending = null;
  return () => {
    pending ??= fetchWhole().then((raw) => normalise(raw, entries)).catch((err) => {
      pending = null; // asked again at the next click
      throw err;
    });
    return pending;
  };
}

/** Calls `download` with the shown result's whole answer (see wholeOf), or says why it cannot. */
async function withWhole(download) {
  const result = view.result;
  if (!result) return;
  try {
    download(await result.whole());
  } catch (err) {
    setStatus(`Cannot download the result: ${err.message}`, 'error');
  }
}

/** Downloads the report sheet of the result shown (every figure drawn first). */
async function downloadReport() {
  if (!view.result) return;
  setStatus('Drawing the report…');
  try {
    await view.drawAll();
    await saveReport();
    setStatus('Report downloaded.');
  } catch (err) {
    console.error(err);
    setStatus(`The report failed: ${err.message}`, 'error');
  }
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

// ---------- tabs: the MAP, the set-up analysis, telemetry, tyres, the YMD ----------
const currentTab = () => $('figures').dataset.tab;

function showTab(tab) {
  $('figures').dataset.tab = tab;
  for (const b of document.querySelectorAll('.tabs button')) b.setAttribute('aria-selected', String(b.dataset.tab === tab));
  // The steady-state panel explains a MAP point: it does not stay over another tab.
  panel.close();
  if (tab === 'map') view.shown();
  // The tab's figures drawn while it was hidden take their size now. Only its own: a
  // window resize event would have Plotly resize the MAP's figures too, which another
  // tab keeps laid out (content-visibility), at the size of their empty cards.
  else requestAnimationFrame(() => resizeFigures(document.querySelector(`.tab-page[data-page="${tab}"]`)));
  if (tab === 'analysis') analysis.shown();
  if (tab === 'telemetry') telemetry.shown();
  if (tab === 'tyres') tyres.shown();
  if (tab === 'ymd') ymd.shown();
  if (tab === 'change') change.shown();
  if (tab === 'manoeuvre') manoeuvre.shown();
}

/** Fits the Plotly figures inside `page` to their boxes. */
function resizeFigures(page) {
  const figures = page ? [...page.querySelectorAll('.js-plotly-plot')] : [];
  if (!figures.length) return;
  plotly2d()
    .then((P) => Promise.all(figures.map((el) => P.Plots.resize(el))))
    // Plotly refuses a figure hidden again meanwhile (the tab changed): it is fitted when shown.
    .catch((err) => console.warn(`figure not fitted: ${err.message}`));
}

/** The set-up the form holds changed (or another one is selected). */
function setupChanged() {
  analysis.schedule();
  telemetry.prefill(active().setup);
  telemetry.setupChanged();
  tyres.axles();
  ymd.setupChanged();
  change.setupChanged();
  manoeuvre.setupChanged();
}

const analysis = new Analysis({ setup: () => (store.state ? active().setup : null), label: () => (store.state ? active().label : ''), shown: () => currentTab() === 'analysis' });
const telemetry = new Telemetry({
  setup: () => (store.state ? active().setup : null),
  ax: () => (store.state ? active().ax : 0),
  units: () => new U.Units(store.state ? store.state.units : undefined),
  shown: () => currentTab() === 'telemetry',
});

/** Puts the tyre object `tire` on the axles `sides` of the set-up being edited (what was typed for the old tyre goes). */
function useTyre(sides, tire) {
  store.update((s) => {
    const fields = unreadOf(s).fields;
    for (const side of sides) {
      active(s).setup[side].tire = S.clone(tire);
      for (const key of ['friction', 'pressure']) delete fields[`${side}.tire.${key}`];
    }
  });
}

const tyres = new Tyres({
  setup: () => (store.state ? active().setup : null),
  shown: () => currentTab() === 'tyres',
  use: useTyre,
  restore: () => {
    const preset = S.presets.get(active().base);
    if (!preset) return false;
    for (const side of ['front', 'rear']) useTyre([side], preset.setup[side].tire);
    return true;
  },
});
const ymd = new Ymd({
  setup: () => (store.state ? active().setup : null),
  ax: () => (store.state ? active().ax : 0),
  units: () => new U.Units(store.state ? store.state.units : undefined),
  shown: () => currentTab() === 'ymd',
});
const change = new WhatToChange({
  setup: () => (store.state ? active().setup : null),
  ax: () => (store.state ? active().ax : 0),
  grid: () => store.state.grid,
  units: () => new U.Units(store.state ? store.state.units : undefined),
  shown: () => currentTab() === 'change',
});
const manoeuvre = new Manoeuvre({
  setup: () => (store.state ? active().setup : null),
  ax: () => (store.state ? active().ax : 0),
  units: () => new U.Units(store.state ? store.state.units : undefined),
  shown: () => currentTab() === 'manoeuvre',
});
// The set-up library: a version goes into compare as a new entry beside the selected
// one (in its condition, on its preset for the share link), or into the selected one.
// Either way the entry keeps the version's address and is computed by it until edited.
const libraryPanel = new Library({
  selected: () => ({ setup: active().setup, label: active().label }),
  compare: (address, setup) => {
    if (!roomFor(store.state.entries.length, 1)) return false;
    const a = active();
    addEntries([{ label: entryLabel(address), base: a.base, setup: S.clone(setup), ax: a.ax, loaded: loadedFrom(address, setup) }], { select: false });
    return true;
  },
  load: (address, setup) => store.update((s) => {
    const e = active(s);
    e.setup = S.clone(setup);
    e.label = entryLabel(address);
    e.loaded = loadedFrom(address, setup);
    delete s.unread[e.id];
  }),
});
// The form names the built-in tyres once their list is here.
tyres.onNames = () => store.state && fillEntry(store.state);
for (const b of document.querySelectorAll('.tabs button')) b.addEventListener('click', () => showTab(b.dataset.tab));

// ---------- start ----------

async function start() {
  document.body.dataset.status = 'loading';
  bindControls();
  // A first visit (nothing saved) shows the default preset on its own grid: ask for
  // that MAP at once, while the presets load (the request of the form, once loaded,
  // is the same; compute checks the answer's provenance).
  // (boot.js sent it, before the modules of the page ran.)
  let early = null;
  if (firstMap) {
    mapping.adopt(firstMap.controller);
    // Plotly compiles while the server computes.
    plotly2d().catch(() => {});
    early = { started: firstMap.started, pending: firstMap.pending.catch((err) => (isAbort(err) ? Promise.reject(err) : null)), whole: firstMap.whole };
  }
  // The bounds of the form's inputs: from the OpenAPI document, once it is here (it
  // does not hold up the first MAP; the server checks every value anyway).
  const schema = loadSchema().catch((err) => {
    console.warn('no input bounds:', err.message);
    return null;
  });
  try {
    await Promise.all([S.loadPresets(), loadLimits()]);
  } catch (err) {
    setStatus(`Cannot load the presets: ${err.message}`, 'error');
    document.body.dataset.status = 'error';
    return;
  }
  $('preset').innerHTML = S.presetList.map((p) => `<option value="${esc(p.id)}" title="${esc(p.description)}">${esc(p.name)}</option>`).join('');
  store.state = fromSaved(S.restore() || S.defaultState());
  subscribeRenders();
  S.save(store.state);
  schema.then((doc) => {
    setupForm.setBounds(doc);
    change.setBounds(doc);
    manoeuvre.setBounds(doc);
    document.body.dataset.bounds = doc ? 'served' : 'none';
  });
  // For the console and the browser test; `exportable`: what the PNG button and the report draw.
  window.gripmap = { get state() { return store.state; }, get result() { return view.result; }, view, store, change, library: libraryPanel, exportable };
  await compute(early);
  // The names of the built-in tyres, for the form (after the first MAP: not its cost).
  tyres.loadCatalogue().catch((err) => console.warn('no tyre list:', err.message));
}

start();
