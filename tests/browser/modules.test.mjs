// The page's pure modules under node's test runner (no browser): list parsing of the
// grid form, set-up differences of the saved state, where API errors go, the CSV,
// the What to change tab's rows and CSV.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import { options } from '../../scripts/bundle-page.mjs';

import { expand, formatList, parseList } from '../../static/js/grid-form.js';
import { applyDiff, diff, flatten } from '../../static/js/state.js';
import { distribute } from '../../static/js/errors.js';
import { channelsCsv, linesCsv, sampleLogCsv } from '../../static/js/export.js';
import { Units, fmt } from '../../static/js/units.js';
import { RESOLUTION, thin } from '../../static/js/figures/common.js';
import { hasUnstable, lossPlace, splitStable, valueAt, withChanges } from '../../static/js/figures/stability.js';
import { fieldMessage, shortPath } from '../../static/js/field-words.js';
import { differences } from '../../static/js/entries.js';
import { applyLimits, limits, roomFor } from '../../static/js/limits.js';
import { renderDifferences } from '../../static/js/compare.js';
import { boundsOf, within } from '../../static/js/bounds.js';
import { isMagicFormula, tirValue, tyreLabel } from '../../static/js/tyre-label.js';
import { defaultSweep, errorWords, fieldRows, fieldWords, perFormUnit, sensitivityCsv, sweepLines, tornadoRows } from '../../static/js/change-data.js';
import * as T from '../../static/js/transient.js';

test('grid lists: from:to:step ranges and comma lists', () => {
  assert.deepEqual(parseList('20:80:2'), { from: 20, to: 80, step: 2 });
  assert.deepEqual(parseList('1, 2.5 4'), [1, 2.5, 4]);
  assert.throws(() => parseList('20::80'), /from:to:step/);
  assert.throws(() => parseList('20:x:80'), /from:to:step/);
  assert.throws(() => parseList('a, b'));
  // The wrong way round, and no step: refused, naming the expected order.
  assert.throws(() => parseList('80:20:2'), /to ≥ from/);
  assert.throws(() => parseList('20:80:0'), /step must be above 0/);
  assert.deepEqual(parseList('20:20:1'), { from: 20, to: 20, step: 1 });
  assert.deepEqual(expand({ from: 0.1, to: 0.5, step: 0.1 }), [0.1, 0.2, 0.3, 0.4, 0.5]);
  assert.deepEqual(expand({ from: 2, to: 4, step: 0 }), []);
  assert.equal(formatList([2, 4, 6, 8]), '2:8:2');
  assert.equal(formatList([1, 2, 5]), '1, 2, 5');
  assert.equal(formatList({ from: 20, to: 80, step: 2 }), '20:80:2');
  // What is shown reads back as what it shows.
  assert.deepEqual(expand(parseList(formatList([10, 15, 20, 25]))), [10, 15, 20, 25]);
});

test('lines are thinned to screen resolution, keeping their ends, gaps and shape', () => {
  const n = 20001;
  const xs = Array.from({ length: n }, (_, k) => k / (n - 1));
  const ys = xs.map((x) => Math.sin(6 * x));
  const keep = thin(xs, ys, 1, 2);
  assert.ok(keep.length < n / 2 && keep.length > 100, `${keep.length} points kept`);
  assert.equal(keep[0], 0);
  assert.equal(keep[keep.length - 1], n - 1);
  assert.ok(keep.every((k, i) => i === 0 || k > keep[i - 1]), 'in order');
  // No two neighbouring kept points are further apart than a few resolution steps.
  for (let i = 1; i < keep.length; i++) {
    const [a, b] = [keep[i - 1], keep[i]];
    assert.ok(Math.abs(xs[b] - xs[a]) <= 2 / RESOLUTION + 1 / n && Math.abs(ys[b] - ys[a]) <= 4 / RESOLUTION + 1e-3, `gap between ${a} and ${b}`);
  }
  // A gap (null) survives with the points either side of it.
  const gx = [0, 0.1, null, 0.3, 0.4];
  assert.deepEqual(thin(gx, [0, 0, 0, 0, 0], 1, 1), [0, 1, 2, 3, 4]);
  // Short lines are left alone.
  assert.deepEqual(thin([0, 1], [0, 1], 1, 1), [0, 1]);
});

test('a line splits into its stable and unstable parts, the loss point shared by both', () => {
  const stable = [true, true, true, false, false, true, true];
  const delta = [0, 1, 2, 3, 4, 5, 6];
  assert.ok(hasUnstable(stable) && !hasUnstable([true, null, true]) && !hasUnstable(undefined));
  // Thinned to its ends, the line keeps both points either side of each change.
  assert.deepEqual(withChanges([0, 6], stable), [0, 2, 3, 4, 5, 6]);
  // Lost at δ = 2.25 (between points 2 and 3): the stable part ends there, the unstable
  // part starts there; the way back to stable (4 → 5) is drawn unstable.
  const loss = { delta_deg: 2.25, ay: 9 };
  const parts = splitStable([0, 6], stable, delta, loss.delta_deg);
  const at = { a: 2, b: 3, t: 0.25 };
  assert.deepEqual(parts.stable, [0, 2, at, null, 5, 6]);
  assert.deepEqual(parts.unstable, [at, 3, 4, 5]);
  // The loss place: interpolated in δ, except δ and ã_y, which the loss carries.
  const points = { delta_deg: delta, ay: [0, 2, 4, 6, 8, 10, 12], rho: [0, 10, 20, 30, 40, 50, 60] };
  assert.equal(valueAt(points, 'rho', parts.stable[2], loss), 22.5);
  assert.equal(valueAt(points, 'ay', parts.stable[2], loss), 9);
  assert.equal(valueAt(points, 'delta_deg', parts.stable[2], loss), 2.25);
  assert.equal(valueAt(points, 'rho', 4, loss), 40);
  assert.equal(valueAt(points, 'rho', null, loss), null);
  // Lost at the fold (the last point, unstable there): the place is that point, in the
  // segment from the last stable point, not the one before it.
  const fold = [true, true, false];
  assert.deepEqual(lossPlace([0, 1, 2], 2, fold), { a: 1, b: 2, t: 1 });
  assert.deepEqual(lossPlace([0, 1, 2], 1, [true, true, false]), { a: 1, b: 2, t: 0 });
  assert.equal(lossPlace([0, 1, 2], 3, fold), null);
  const end = splitStable([0, 1, 2], fold, [0, 1, 2], 2);
  assert.deepEqual(end.stable, [0, 1, { a: 1, b: 2, t: 1 }]);
  assert.deepEqual(end.unstable, [{ a: 1, b: 2, t: 1 }, 2]);
  // No loss located (a steer line): the changing segment is drawn unstable; null
  // (unknown) counts as stable; every point stable leaves the unstable part empty.
  assert.deepEqual(splitStable([0, 3], [true, false, null, null], [0, 1, 2, 3]), { stable: [2, 3], unstable: [0, 1, 2] });
  assert.deepEqual(splitStable([0, 2], [true, true, true], [0, 1, 2]), { stable: [0, 2], unstable: [] });
  assert.deepEqual(splitStable([0], [false], [0]), { stable: [], unstable: [0] });
});

test('field errors in the form\'s words and units', () => {
  assert.equal(
    fieldMessage({ path: 'setup.front_weight_fraction', message: 'must be in [0.2, 0.8] (got 1.2)', min: 0.2, max: 0.8, min_exclusive: false, max_exclusive: false, got: 1.2, unit: '' }),
    'Weight on front axle must be 20–80 % (got 120 %)',
  );
  assert.equal(
    fieldMessage({ path: 'entries[1].setup.rear.roll_stiffness', message: 'x', min: 0, min_exclusive: true, got: -5000, unit: 'N m/rad' }),
    'Rear roll stiffness must be above 0 kN·m/rad (got -5 kN·m/rad)',
  );
  assert.equal(fieldMessage({ path: 'setup.mass', message: 'must be at least 50', min: 50, min_exclusive: false, got: 10, unit: 'kg' }), 'Mass, with driver must be at least 50 kg (got 10 kg)');
  assert.equal(fieldMessage({ path: 'speeds[0]', message: 'x', min: 0, max: 150, min_exclusive: true, max_exclusive: false, got: 200, unit: 'm/s' }), 'Speeds must be above 0 m/s and at most 150 m/s (got 200 m/s)');
  // No bounds: the server's message, after the form's label.
  assert.equal(fieldMessage({ path: 'speeds', message: 'must not be empty' }), 'Speeds: must not be empty');
  // A path the form does not know keeps its path and the server's unit.
  assert.equal(fieldMessage({ path: 'setup.wheelbase', message: 'x', min: 1, max: 5, got: 9, unit: 'm' }), 'wheelbase must be 1–5 m (got 9 m)');
  assert.equal(shortPath('entries[2].setup.front.tire.friction'), 'front.tire.friction');
});

test('the set-up chips say what differs from the baseline', () => {
  const base = { mass: 700, rear: { roll_stiffness: 150000 }, driveline: { differential: { type: 'open' } } };
  const other = { mass: 700, rear: { roll_stiffness: 200000 }, driveline: { differential: { type: 'limited_slip', efficiency: 0.4 } } };
  const d = differences(base, other);
  assert.ok(d.includes('rear roll 200'), JSON.stringify(d));
  assert.ok(d.includes('LSD'), JSON.stringify(d));
  assert.deepEqual(differences(base, base), []);
  assert.deepEqual(differences({ ...base, name: 'GP2' }, { ...base, name: 'Formula' }), [], 'the name is no difference');
  // Another tyre is one difference per axle, never the keys (or the text) of a tyre file.
  const slip = { nominal_load: 4000, friction: 1.6, slip_stiffness: 1e5 };
  const tyred = (front, rear) => ({ ...base, front: { tire: front }, rear: { roll_stiffness: 150000, tire: rear } });
  const tir = '[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 4000\n';
  assert.deepEqual(differences(tyred(slip, slip), tyred(slip, { model: 'magic_formula', tir })), ['rear tyre .tir']);
  assert.deepEqual(differences(tyred(slip, slip), tyred({ model: 'magic_formula', tir_id: 'race_slick', pressure: 150000 }, slip)), ['front tyre race_slick']);
  assert.deepEqual(differences(tyred(slip, { model: 'magic_formula', tir }), tyred(slip, { model: 'magic_formula', tir, pressure: 240000 })), ['rear tyre kPa 240']);
  assert.deepEqual(differences(tyred(slip, { model: 'magic_formula', tir }), tyred(slip, { ...slip, friction: 1.4 })), ['rear tyre theoretical slip']);
  assert.deepEqual(differences(tyred(slip, slip), tyred(slip, { ...slip, friction: 1.4 })), ['rear μ 1.4']);
});

test('the page takes its limits from the server, and knows none without it', () => {
  applyLimits({ max_solves: 250000, max_body_bytes: 1, max_upload_bytes: 2, compare_entries: { min: 1, max: 6 } });
  assert.equal(limits.maxEntries, 6);
  assert.equal(limits.maxSolves, 250000);
  assert.ok(roomFor(4, 2) && !roomFor(5, 2));
  applyLimits({});
  assert.equal(limits.maxEntries, null);
  assert.ok(roomFor(100, 2));
});

test('a set-up is saved as its differences from the preset', () => {
  const base = { mass: 700, aero: { front_downforce_area: 1.7, rear_downforce_area: 2.6 }, driveline: { differential: { type: 'limited_slip', efficiency: 0.4 } } };
  const setup = { mass: 710, aero: { front_downforce_area: 2.0, rear_downforce_area: 2.6 }, driveline: { differential: { type: 'open' } } };
  const d = diff(base, setup);
  assert.deepEqual(d.d, { mass: 710, 'aero.front_downforce_area': 2.0, 'driveline.differential.type': 'open' });
  assert.deepEqual(d.r, ['driveline.differential.efficiency']);
  assert.deepEqual(applyDiff(base, d), setup);
  assert.deepEqual(flatten({ a: { b: null, c: [1] } }), { 'a.b': null, 'a.c': [1] });
});

test('API errors go to their entry, the grid or the rest', () => {
  const compare = distribute({ fields: [
    { path: 'entries[1].setup.mass', message: 'm' },
    { path: 'entries[0].longitudinal_acceleration', message: 'a' },
    { path: 'speeds.to', message: 's' },
    { path: 'entries', message: 'e' },
  ] }, true);
  assert.deepEqual(compare.entries.get(1), [{ path: 'setup.mass', message: 'm' }]);
  assert.deepEqual(compare.entries.get(0), [{ path: 'longitudinal_acceleration', message: 'a' }]);
  assert.deepEqual(compare.grid.map((f) => f.path), ['speeds.to']);
  assert.deepEqual(compare.other.map((f) => f.path), ['entries']);
  const single = distribute({ fields: [{ path: 'setup.front.tire.friction', message: 'f' }, { path: 'ay_levels[3]', message: 'y' }] }, false);
  assert.deepEqual(single.entries.get(0), [{ path: 'setup.front.tire.friction', message: 'f' }]);
  assert.deepEqual(single.grid.map((f) => f.path), ['ay_levels[3]']);
  assert.deepEqual(distribute({ message: 'queue full', fields: [] }, false).other, [{ path: null, message: 'queue full' }]);
});

test('the lines CSV: a units row, one row per line point, the limits, in the units of the toggles', () => {
  const points = { u: [20, 20], delta_deg: [0, 1], rho: [0, 0.01], radius: [null, 100], ay: [0, 4.905], wheel_lift: [false, false] };
  const limit = { u: 20, delta_deg: 1, rho: 0.01, radius: 100, ay: 4.905, wheel_lift: false };
  const map = { lines: { constant_speed: [{ u: 20, points, limit, end: 'fold', limit_is_bound: false }], constant_steer: [], constant_ay: [] } };
  const si = linesCsv([{ label: 'A', ax: 0, map }]).trim().split('\n');
  assert.equal(si[0], 'entry,longitudinal_acceleration,line,line_value,u,delta_deg,rho,radius,ay,wheel_lift,line_end,limit_is_bound');
  assert.equal(si[1], 'unit,m/s²,,m/s (constant_speed and limit) / deg / m/s²,m/s,deg,1/m,m,m/s²,-,,');
  assert.equal(si[2], 'A,0,constant_speed,20,20,0,0,,0,false,,');
  assert.equal(si[4], 'A,0,limit,20,20,1,0.01,100,4.905,false,fold,false');
  assert.equal(si.length, 5);
  // In km/h and g: speeds and accelerations converted, the units row says so.
  const shown = linesCsv([{ label: 'A', ax: 0.981, map }], new Units({ speed: 'kmh', acc: 'g' })).trim().split('\n');
  assert.equal(shown[1], 'unit,g,,km/h (constant_speed and limit) / deg / g,km/h,deg,1/m,m,g,-,,');
  const limitRow = shown[4].split(',');
  assert.equal(limitRow[2], 'limit');
  assert.equal(Number(limitRow[1]), 0.1);
  assert.equal(Number(limitRow[3]), 72);
  assert.equal(Number(limitRow[4]), 72);
  assert.ok(Math.abs(Number(limitRow[8]) - 0.5) < 1e-12);
});

test('numbers never show as -0.0', () => {
  assert.equal(fmt(-0.00001, 1), '0.0');
  assert.equal(fmt(-0.2, 1), '-0.2');
  assert.equal(fmt(null), '–');
});

test('telemetry: channels as CSV (empty cells for null) and the synthetic sample log', () => {
  const csv = channelsCsv({ t: [0, 0.01], path_radius: [40, null], r_dot_estimated: [true, false] });
  assert.equal(csv, 't,path_radius,r_dot_estimated\n0,40,true\n0.01,,false\n');
  const lines = sampleLogCsv().trim().split('\n');
  assert.equal(lines[0], 't,u,beta_hat_deg,r,ax,ay,delta_deg');
  assert.equal(lines.length, 2002); // 20 s at 100 Hz, both ends
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  assert.ok(rows.every((r) => r.every(Number.isFinite)));
  const u = rows.map((r) => r[1]);
  assert.ok(Math.min(...u) > 19 && Math.max(...u) < 41, 'u between 20 and 40 m/s');
  assert.ok(rows.every((r) => Math.abs(r[5] - r[1] * r[3]) < 1), 'a_y ≈ u r');
  assert.ok(rows.every((r) => Math.abs(r[2]) < 1.5), 'small slip angle');
});

test('index.html loads the bundle, and the bundle is what scripts/bundle-page.mjs makes of static/js/ (after editing a module: npm run bundle)', async () => {
  const root = new URL('../../static/', import.meta.url);
  const html = readFileSync(new URL('index.html', root), 'utf8');
  assert.deepEqual([...html.matchAll(/<script[^>]*>/g)].map((m) => m[0]), ['<script type="module" src="/static/dist/app.js">']);
  const { outputFiles } = await build(options(false));
  assert.deepEqual(outputFiles.map((f) => relative(fileURLToPath(root), f.path)).sort(), ['dist/app.js', 'dist/app.js.map']);
  for (const file of outputFiles) {
    const committed = readFileSync(file.path, 'utf8');
    assert.ok(committed === file.text, `static/${relative(fileURLToPath(root), file.path)} is not the bundle of today's static/js/: run npm run bundle`);
  }
  // Every module of static/js/ is in it (none is left for the page to fetch on its own).
  const sources = JSON.parse(outputFiles.find((f) => f.path.endsWith('.map')).text).sources.map((s) => s.replace('../js/', ''));
  for (const dir of ['', 'figures/']) {
    for (const file of readdirSync(new URL(`js/${dir}`, root)).filter((f) => f.endsWith('.js'))) {
      assert.ok(sources.includes(`${dir}${file}`), `the bundle leaves out js/${dir}${file}`);
    }
  }
});

test('the difference table: a row group per quantity the answer has, a row per set-up and difference', () => {
  const box = { innerHTML: '', replaceChildren() { this.innerHTML = ''; } };
  const line = (u, ay) => ({ u, limit: { ay }, stability_loss: { delta_deg: 2 + u / 10, ay: ay / 2, kind: 'real' } });
  const level = { ay: 5, points: { u: [20, 40], handling_ay: [0.001, 0.002] } };
  const entries = [{ label: 'A', map: { lines: { constant_speed: [line(20, 10), line(40, 20)], constant_ay: [level] } } }, { label: 'B' }, { label: 'C' }];
  const d = (label, k) => ({
    label, u: [20, 40], limit_ay: [10 + k, 20 + k], limit_ay_diff: [k, k], curvature_gain: [1, 2], curvature_gain_diff: [0, 0],
    stability_loss_delta_deg: [3, 4], stability_loss_delta_deg_diff: [0.5, -0.5], stability_loss_ay: [5, 10], stability_loss_ay_diff: [0, 0],
    understeer_gradient: [[0.001 + k * 1e-4, null]], understeer_gradient_diff: [[k * 1e-4, null]],
  });
  renderDifferences(box, entries, [d('B', 1), d('C', -1)], { color: () => 'red' }, new Units());
  const groups = box.innerHTML.match(/<tbody data-quantity="(\w+)">/g).map((g) => g.split('"')[1]);
  assert.deepEqual(groups, ['limit_ay', 'curvature_gain', 'stability_loss_delta_deg', 'stability_loss_ay', 'understeer_gradient_0']);
  // 5 quantities × (A, then B, Δ B, C, Δ C).
  assert.equal(box.innerHTML.match(/<tr/g).length - 1, 25);
  assert.match(box.innerHTML, /<td class="neg">-0\.500<\/td>/);
  // The baseline's stability loss from its own MAP (2 + 20/10 = 4.000 deg at 20 m/s).
  assert.match(box.innerHTML, /<th scope="row" class="who">A<\/th><td>4\.000<\/td><td>6\.000<\/td>/);
  // The understeer gradient in deg per m/s²: 0.001 rad/(m/s²) is 0.057 deg/(m/s²); a speed
  // whose line does not reach the level shows a dash.
  assert.match(box.innerHTML, /understeer gradient at ã<sub>y<\/sub> 5\.00 m\/s²/);
  assert.match(box.innerHTML, /<th scope="row" class="who">A<\/th><td>0\.057<\/td><td>0\.115<\/td>/);
  assert.match(box.innerHTML, /<th scope="row" class="who">B<\/th><td>0\.063<\/td><td class="none">–<\/td>/);
  // Without the stability fields: two groups; in g, the limits converted.
  renderDifferences(box, [{ label: 'A', map: { lines: { constant_speed: [line(20, 9.81)] } } }], [{ label: 'B', u: [20], limit_ay: [9.81], limit_ay_diff: [0.981], curvature_gain: [1], curvature_gain_diff: [0] }], { color: () => 'red' }, new Units({ acc: 'g' }));
  assert.equal(box.innerHTML.match(/<tbody/g).length, 2);
  assert.match(box.innerHTML, /<td>1\.000<\/td>/);
  assert.match(box.innerHTML, /<td class="pos">\+0\.100<\/td>/);
});

test('bounds from an OpenAPI document: $ref, oneOf, exclusive bounds (3.1 and 3.0)', () => {
  const doc = { components: { schemas: {
    SetUp: { properties: { mass: { minimum: 50, maximum: 5000 }, front: { $ref: '#/components/schemas/Axle' }, driveline: { $ref: '#/components/schemas/Driveline' } } },
    Axle: { properties: { roll_stiffness: { exclusiveMinimum: 0, maximum: 1e8 }, toe: { minimum: -5, exclusiveMinimum: true } } },
    Driveline: { properties: { differential: { oneOf: [{ properties: { type: {} } }, { properties: { efficiency: { minimum: 0.05, maximum: 1 } } }] } } },
  } } };
  assert.deepEqual(boundsOf(doc, 'mass'), { min: 50, max: 5000, min_exclusive: false, max_exclusive: false });
  assert.deepEqual(boundsOf(doc, 'front.roll_stiffness'), { min: 0, max: 1e8, min_exclusive: true, max_exclusive: false });
  assert.equal(boundsOf(doc, 'front.toe').min_exclusive, true);
  assert.deepEqual(boundsOf(doc, 'driveline.differential.efficiency'), { min: 0.05, max: 1, min_exclusive: false, max_exclusive: false });
  assert.equal(boundsOf(doc, 'front.nothing'), null);
  assert.ok(within(boundsOf(doc, 'mass'), 50) && !within(boundsOf(doc, 'mass'), 49.9));
  assert.ok(!within(boundsOf(doc, 'front.roll_stiffness'), 0) && within(boundsOf(doc, 'front.roll_stiffness'), 1));
});

test('tyre labels: theoretical slip by its friction, built-ins by name, an uploaded .tir by FITTYP and FNOMIN, the pressure in kPa', () => {
  assert.equal(tyreLabel({ nominal_load: 4000, friction: 1.6, slip_stiffness: 1e5 }), 'theoretical slip, μ 1.6');
  assert.equal(tyreLabel({ model: 'theoretical_slip', friction: 1.45 }), 'theoretical slip, μ 1.45');
  assert.equal(tyreLabel(undefined), 'theoretical slip');
  const names = new Map([['race_slick', 'Racing slick']]);
  assert.equal(tyreLabel({ model: 'magic_formula', tir_id: 'race_slick' }, names), 'Racing slick');
  assert.equal(tyreLabel({ model: 'magic_formula', tir_id: 'unknown_one', pressure: 140000 }, names), 'unknown_one at 140 kPa');
  // Comments, quotes, case and CRLF as .tir files have them; the first FNOMIN counts.
  const tir = "[MODEL]\r\nfittyp  = 62 $ Magic Formula 6.2\r\n[VERTICAL]\r\nFNOMIN = 4000.0   $nominal load\r\nFNOMIN = 5\r\n";
  assert.equal(tyreLabel({ model: 'magic_formula', tir }), 'uploaded .tir (FITTYP 62, FNOMIN 4000.0 N)');
  assert.equal(tyreLabel({ model: 'magic_formula', tir, pressure: 165000 }, names, 'slick.tir'), 'slick.tir (FITTYP 62, FNOMIN 4000.0 N) at 165 kPa');
  assert.equal(tyreLabel({ model: 'magic_formula', tir: '[MODEL]\nFITTYP = \n' }), 'uploaded .tir');
  assert.equal(tirValue("TYRESIDE = 'RIGHT' $ side", 'TYRESIDE'), 'RIGHT');
  assert.ok(isMagicFormula({ model: 'magic_formula' }) && !isMagicFormula({ friction: 1 }) && !isMagicFormula(null));
});

test('what to change: fields in the form\'s words, the tornado sorted by size, the CSV with a units row', () => {
  // The form's own words and units, then the tab's for the fields the form lacks.
  assert.deepEqual(fieldWords('rear.roll_stiffness', 'N m/rad'), { path: 'rear.roll_stiffness', label: 'Rear roll stiffness', unit: 'kN·m/rad', scale: 1e-3, angle: false });
  assert.equal(fieldWords('front.roll_center_height', 'm').label, 'Front roll centre height');
  assert.equal(fieldWords('cg_height', 'm').unit, 'mm');
  assert.deepEqual(fieldWords('some.new_field', 'N'), { path: 'some.new_field', label: 'some.new_field', unit: 'N', scale: 1, angle: false });
  assert.equal(fieldWords('front.static_camber_deg', 'deg').angle, true);
  // Derivatives per form unit: per kN·m/rad, and per degree for a field the API differentiates per radian.
  assert.equal(perFormUnit(2e-6, fieldWords('rear.roll_stiffness')), 2e-3);
  assert.equal(perFormUnit(180, fieldWords('front.static_camber_deg')), Math.PI);

  const answer = {
    limits: [{ u: 20, ay: 16, kind: 'maximum' }, { u: 80, ay: 40, kind: 'range' }],
    fields: [
      { path: 'mass', value: 700, unit: 'kg', d_limit_ay: [-0.01, -0.02], elasticity: [-0.4, -0.35], one_percent: [-0.07, -0.14] },
      { path: 'yaw_inertia', value: 1000, unit: 'kg m²', d_limit_ay: [0, -0], elasticity: [0, -0], one_percent: [0, -0] },
      { path: 'aero.front_downforce_area', value: 1.7, unit: 'm²', d_limit_ay: [1, 9.4], elasticity: [0.1, 0.4], one_percent: [0.017, 0.16] },
      { path: 'front.tire.friction', value: 1.6, unit: '', d_limit_ay: [null, 12], elasticity: [null, 0.48], one_percent: [null, 0.19] },
    ],
  };
  const bars = tornadoRows(answer, 0);
  assert.deepEqual(bars.map((r) => r.path), ['mass', 'aero.front_downforce_area', 'yaw_inertia'], 'no bar without a derivative, largest first');
  assert.deepEqual(tornadoRows(answer, 1).map((r) => r.path), ['front.tire.friction', 'aero.front_downforce_area', 'mass', 'yaw_inertia']);
  // The table keeps every field, those without a derivative last.
  assert.deepEqual(fieldRows(answer, 0).map((r) => r.path), ['mass', 'aero.front_downforce_area', 'yaw_inertia', 'front.tire.friction']);
  assert.equal(fieldRows(answer, 0)[0].value, 700);

  const csv = sensitivityCsv(answer, 1, new Units({ speed: 'kmh', acc: 'g' })).trim().split('\n');
  assert.equal(csv[0], 'field,path,u,limit_ay,limit_kind,value,unit,d_limit_ay,d_limit_ay_per,elasticity,one_percent');
  assert.equal(csv[1], 'unit,,km/h,g,,(unit),,g per (d_limit_ay_per),,%/%,g');
  assert.equal(csv.length, 2 + answer.fields.length);
  const row = csv[2].split(',');
  assert.deepEqual(row.slice(0, 7), ['Front tyre friction μ', 'front.tire.friction', '288', String(Number.parseFloat((40 / 9.81).toPrecision(12))), 'range', '1.6', '']);
  assert.equal(Number(row[7]), Number.parseFloat((12 / 9.81).toPrecision(12)));
  assert.equal(row[8], '1');
  // An empty cell where a field has no derivative.
  assert.equal(sensitivityCsv(answer, 0).trim().split('\n').pop().split(',').slice(7).join(','), ',1,,');

  // A sweep's default values: eleven, 10 % apart, the set-up's own value exactly in the middle.
  const own = defaultSweep(1.7);
  assert.equal(own.values.length, 11);
  assert.equal(own.values[5], 1.7);
  assert.ok(own.values.every((v, k) => k === 0 || v > own.values[k - 1]));
  assert.deepEqual(defaultSweep(0.45, { min: 0.2, max: 0.8 }).values.length, 11);
  assert.deepEqual(defaultSweep(0.3, { min: 0.25, max: 2, min_exclusive: false }).values, [0.27, 0.3, 0.33, 0.36, 0.39, 0.42, 0.45]);
  assert.deepEqual(defaultSweep(0, { min: -1, max: 1 }).values, [-0.5, -0.4, -0.3, -0.2, -0.1, 0, 0.1, 0.2, 0.3, 0.4, 0.5]);

  // One field: a line per speed; a combination not computed is kept with its errors.
  const sweep = {
    fields: [{ path: 'mass', values: [600, 700, -1] }],
    speeds: [20, 80],
    results: [
      { values: [600], limits: [17, 41], kinds: ['maximum', 'fold'] },
      { values: [700], limits: [16, null], kinds: ['maximum', 'none'] },
      { values: [-1], errors: [{ path: 'setup.mass', message: 'x', min: 50, max: 5000, got: -1, unit: 'kg' }] },
    ],
  };
  const one = sweepLines(sweep);
  assert.deepEqual(one.lines.map((l) => [l.u, l.x, l.y]), [[20, [600, 700], [17, 16]], [80, [600, 700], [41, null]]]);
  assert.equal(one.failed.length, 1);
  assert.equal(one.failed[0].errors[0].path, 'setup.mass');
  // Two fields at the second speed: a line per value of the second field, and every point.
  const two = sweepLines({
    fields: [{ path: 'mass', values: [600, 700] }, { path: 'cg_height', values: [0.25, 0.3] }],
    speeds: [20, 80],
    results: [
      { values: [600, 0.25], limits: [1, 2], kinds: ['maximum', 'maximum'] },
      { values: [600, 0.3], limits: [3, 4], kinds: ['maximum', 'maximum'] },
      { values: [700, 0.25], limits: [5, 6], kinds: ['maximum', 'range'] },
      { values: [700, 0.3], errors: [{ path: 'setup.cg_height', message: 'x' }] },
    ],
  }, 1);
  assert.deepEqual(two.lines.map((l) => [l.v2, l.x, l.y]), [[0.25, [600, 700], [2, 6]], [0.3, [600], [4]]]);
  assert.deepEqual(two.points.map((p) => p.limit), [2, 4, 6]);
  assert.deepEqual(two.failed.map((f) => f.values), [[700, 0.3]]);
  // A value of the second field whose every combination failed draws no line.
  assert.equal(sweepLines({ ...sweep, fields: [sweep.fields[0], { path: 'cg_height', values: [0.3, 3] }], results: [] }, 0).lines.length, 0);
  // A combination's errors in the form's words and units, also for fields the form lacks.
  assert.equal(errorWords({ path: 'setup.cg_height', message: 'x', min: 0.05, max: 2, got: 2.5, unit: 'm' }), 'Centre of mass height must be 50–2000 mm (got 2500 mm)');
  assert.equal(errorWords({ path: 'setup.mass', message: 'x', min: 50, max: 5000, got: -1, unit: 'kg' }), 'Mass, with driver must be 50–5000 kg (got -1 kg)');
  assert.equal(errorWords({ path: 'setup.rear.roll_center_height', message: 'must not exceed cg_height' }), 'Rear roll centre height: must not exceed cg_height');
});

test('manoeuvre form: inputs read in the form\'s words and display units, bounds from the document', () => {
  // The shapes of the served document (openapi.yaml): SimulateBody's allOf, InitialState by $ref, Manoeuvre a oneOf.
  const num = (extra) => ({ type: 'number', ...extra });
  const doc = { components: { schemas: {
    SimulateBody: { allOf: [{ type: 'object', properties: { initial: { $ref: '#/components/schemas/InitialState' }, manoeuvre: { $ref: '#/components/schemas/Manoeuvre' }, duration_s: num({ minimum: 0.001, maximum: 3600 }), output_step_s: num({ minimum: 0.0001, maximum: 3600 }) } }, { oneOf: [] }] },
    InitialState: { type: 'object', properties: { u: num({ exclusiveMinimum: 0, maximum: 150 }), delta_deg: num({ minimum: -45, maximum: 45 }) } },
    Manoeuvre: { oneOf: [
      { type: 'object', properties: { to_deg: num({ minimum: -45, maximum: 45 }), ramp_s: num({ minimum: 0.01, maximum: 3600 }) } },
      { type: 'object', properties: { delta_deg: num({ minimum: -45, maximum: 45 }), at_s: num({ minimum: 0, maximum: 3600 }), rise_s: num({ minimum: 0.01, maximum: 3600 }) } },
    ] },
  } } };
  const def = (id) => T.INPUTS.find((d) => d.id === id);
  const kmh = new Units({ speed: 'kmh', acc: 'g' });
  const si = new Units();
  // The speed is typed in the display unit and sent in m/s; its bounds are the document's, in km/h.
  assert.deepEqual(T.readInput(def('man-u'), '144', { bounds: T.boundsFor(doc, def('man-u')), units: kmh }), { value: 40 });
  assert.equal(T.readInput(def('man-u'), '600', { bounds: T.boundsFor(doc, def('man-u')), units: kmh }).problem, 'Initial speed must be above 0 km/h and at most 540 km/h (got 600 km/h)');
  assert.equal(T.readInput(def('man-ramp'), '0.001', { bounds: T.boundsFor(doc, def('man-ramp')), units: si }).problem, 'Ramp time must be 0.01–3600 s (got 0.001 s)');
  assert.equal(T.readInput(def('man-ramp'), '', { units: si }).problem, 'Ramp time: enter a number (the field is empty)');
  assert.equal(T.readInput(def('man-ramp'), '', { bad: true, units: si }).problem, 'Ramp time: not a number');
  // Without a document the server checks (any number reads).
  assert.deepEqual(T.readInput(def('man-ramp'), '0.001', { bounds: T.boundsFor(null, def('man-ramp')), units: si }), { value: 0.001 });
  // The page's own rule of the ω_h rise: the housing must keep turning.
  assert.match(T.readInput(def('man-power'), '-100', { bounds: T.boundsFor(doc, def('man-power')), units: si }).problem, /^Housing speed ω_h rise must be above -100 %/);
  assert.equal(T.ruleText(def('man-u'), T.boundsFor(doc, def('man-u')), si), 'above 0 m/s and at most 150 m/s');
  // Each input used by its manoeuvres only; a 422's path to the input it names.
  assert.ok(T.usedBy(def('man-to'), 'ramp_steer') && !T.usedBy(def('man-to'), 'step_steer') && T.usedBy(def('man-u'), 'power_on'));
  assert.equal(T.inputOfError('manoeuvre.ramp_s', 'ramp_steer'), 'man-ramp');
  assert.equal(T.inputOfError('initial.u', 'sine_steer'), 'man-u');
  assert.equal(T.inputOfError('output_step_s', 'step_steer'), 'man-dt');
  assert.equal(T.inputOfError('manoeuvre.omega_h[2]', 'power_on'), 'man-power');
  assert.equal(T.inputOfError('manoeuvre.t[1]', 'power_on'), 'man-power-at');
  assert.equal(T.inputOfError('manoeuvre.delta_deg[2]', 'power_on'), 'man-exit');
  assert.equal(T.inputOfError('setup.mass', 'power_on'), null);
});

test('manoeuvre bodies: the four manoeuvres, a power-on exit as a table with ω_h rising, the small MAP around the speed', () => {
  const v = Object.fromEntries(T.INPUTS.map((d) => [d.id, d.value]));
  const body = T.simulateBody({ mass: 1 }, 0.5, 'ramp_steer', v);
  assert.deepEqual(body.initial, { u: 40, delta_deg: 1 });
  assert.deepEqual(body.manoeuvre, { type: 'ramp_steer', to_deg: 2, ramp_s: 10 });
  assert.equal(body.longitudinal_acceleration, 0.5);
  assert.deepEqual(T.manoeuvreOf('step_steer', v), { type: 'step_steer', delta_deg: 0.5, at_s: 0.5, rise_s: 0.1 });
  assert.deepEqual(T.manoeuvreOf('sine_steer', v), { type: 'sine_steer', amplitude_deg: 0.5, frequency_hz: 1, cycles: 2 });
  // Held at the initial state until the power comes on, then ω_h +5 % and the steer to its end value.
  assert.deepEqual(T.manoeuvreOf('power_on', { ...v, 'man-exit': 0.5 }, 120), { type: 'table', t: [0, 0.5, 2.5], delta_deg: [1, 1, 0.5], omega_h: [120, 120, 126] });
  assert.deepEqual(T.manoeuvreOf('power_on', { ...v, 'man-power-at': 0 }, 100).t, [0, 2]);
  // The MAP covers the steers the manoeuvre passes through (either side: the mirrored lines).
  assert.deepEqual(T.steerExtent('sine_steer', { ...v, 'man-delta0': 0 }), [-0.5, 0.5]);
  assert.deepEqual(T.steerRangeFor([-0.5, 0.5]), { from: 0, to: 1, step: 0.005 });
  assert.deepEqual(T.steerRangeFor([1, 8]), { from: 0, to: 10, step: 0.05 });
  assert.ok(T.steerRangeFor([40]).to === 45 && T.steerRangeFor([40]).step >= 45 / 10000);
  assert.deepEqual(T.speedsAround(40), [30, 35, 40, 45, 50]);
  assert.deepEqual(T.speedsAround(7), [2, 7, 12, 17]);
  assert.deepEqual(T.speedsAround(148), [138, 143, 148]);
  const map = T.mapBody({}, 0, [40], [1, 2]);
  assert.deepEqual([map.speeds, map.steer_lines_deg, map.ay_levels], [[40], [], []]);
  assert.deepEqual(T.frequencyBody({}, 0, 40, 1).frequencies_hz, T.BODE_HZ);
});

test('paths over the MAP: mirrored lines, a line\'s value at a steer, curvature, median, thinning, time ticks', () => {
  const points = { delta_deg: [0, 1, 2], rho: [0, 0.004, 0.0075], beta_deg: [0, -0.3, -0.7], ay: [0, 6, 11], u: [40, 40, 40] };
  const map = { lines: { constant_speed: [{ u: 40, points, limit: { delta_deg: 2, rho: 0.0075, beta_deg: -0.7, ay: 11, u: 40 }, stability_loss: null }] } };
  const [plain, flipped] = T.mapEntries(map, true);
  assert.equal(plain.map, map);
  assert.deepEqual(flipped.map.lines.constant_speed[0].points.delta_deg, [-0, -1, -2]);
  assert.deepEqual(flipped.map.lines.constant_speed[0].points.u, [40, 40, 40]);
  assert.equal(flipped.map.lines.constant_speed[0].limit.rho, -0.0075);
  assert.equal(T.mapEntries(map, false).length, 1);
  assert.ok(T.anyNegative([1, -0.1]) && !T.anyNegative([0, 1, null]));
  assert.equal(T.valueAlong(points.delta_deg, points.rho, 1.5), 0.00575);
  assert.equal(T.valueAlong(points.delta_deg, points.rho, 3), null);
  assert.deepEqual(T.curvature([0.5, 0.1, 0.2], [20, 0.1, -40]), [0.025, null, -0.005]);
  assert.equal(T.median([3, 1, Number.NaN, 2]), 2);
  assert.equal(T.median([4, 1, 2, 3]), 2.5);
  assert.equal(T.median([]), null);
  assert.equal(T.pathIndices(2001).length, 2001);
  const thinned = T.pathIndices(12_001, 5000);
  assert.ok(thinned.length <= 5001 && thinned[0] === 0 && thinned[thinned.length - 1] === 12_000);
  const ticks = T.timeTicks(0, 10, 5);
  assert.deepEqual(ticks.map(([, text]) => text), ['0', '2', '4', '6', '8', '10']);
  assert.deepEqual(ticks[5][0], 1);
});

test('a CSV log\'s columns by their header names, quotes and CRLF as the server reads them', () => {
  const text = 't, u ,"delta_deg",r\r\n0,20,1.5,0.5\r\n\r\n0.01,"20.5",x,0.25\n';
  const c = T.csvColumns(text, ['t', 'u', 'delta_deg', 'r', 'beta_hat_deg']);
  assert.deepEqual(c.t, [0, 0.01]);
  assert.deepEqual(c.u, [20, 20.5]);
  assert.equal(c.delta_deg[0], 1.5);
  assert.ok(Number.isNaN(c.delta_deg[1]));
  assert.equal('beta_hat_deg' in c, false);
  // The synthetic sample log has a steer column, one value per sample.
  const sample = T.csvColumns(sampleLogCsv(), ['t', 'delta_deg']);
  assert.equal(sample.delta_deg.length, sample.t.length);
  assert.equal(sample.t.length, 2001);
});

test('library: names and tags as the server takes them, addresses, the list query', async () => {
  const L = await import('../../static/js/library-data.js');
  assert.equal(L.nameProblem('monza-fp2 v.2_b'), null);
  assert.match(L.nameProblem(''), /name/);
  assert.match(L.nameProblem('monza/fp2'), /letters A–Z a–z, digits 0–9, space.*got “monza\/fp2”/);
  assert.match(L.nameProblem('x'.repeat(101)), /1–100 characters/);
  assert.match(L.nameProblem('Diff'), /diff/);
  assert.deepEqual(L.parseTags('monza, fp2 monza  wet:track'), ['monza', 'fp2', 'wet:track']);
  assert.deepEqual(L.parseTags(''), []);
  assert.throws(() => L.parseTags('ok, bad/tag'), /got “bad\/tag”/);
  assert.equal(L.address('monza', 3), 'monza@3');
  assert.equal(L.setupPath('my car', 'versions', 3), '/v1/setups/my%20car/versions/3');
  assert.equal(L.listPath({ prefix: 'mon', tag: '', cursor: '' }), '/v1/setups?prefix=mon&limit=20');
  assert.equal(L.listPath({ tag: 'fp2', cursor: 'abc', limit: 5 }), '/v1/setups?tag=fp2&cursor=abc&limit=5');
  assert.equal(L.etagVersion('"4-9f2c"'), 4);
  assert.equal(L.etagVersion('junk'), null);
  assert.equal(L.when('2026-12-17T06:40:12.123Z'), '2026-12-17 06:40 UTC');
});

test('library: a diff in the form\'s words and units, both values', async () => {
  const L = await import('../../static/js/library-data.js');
  const rows = L.diffRows([
    { path: 'rear.roll_stiffness', a: 100000, b: 120000, unit: 'N m/rad' },
    { path: 'front_weight_fraction', a: 0.44, b: 0.46, unit: '' },
    { path: 'driveline.differential.type', a: 'open', b: null },
    { path: 'front.tire.tir', a: 'x'.repeat(500), b: 'y' },
  ]);
  assert.deepEqual(rows[0], { path: 'rear.roll_stiffness', label: 'Rear roll stiffness', a: '100', b: '120', unit: 'kN·m/rad' });
  assert.deepEqual([rows[1].label, rows[1].a, rows[1].b, rows[1].unit], ['Weight on front axle', '44', '46', '%']);
  // A field the form has no words for keeps its path and the server's unit; a missing value is a dash.
  assert.deepEqual([rows[2].label, rows[2].a, rows[2].b], ['driveline.differential.type', 'open', '—']);
  // A tyre file's text is cut short, with its length.
  assert.match(rows[3].a, /… \(500 characters\)$/);
});

test('library: a conflict and the errors in words', async () => {
  const L = await import('../../static/js/library-data.js');
  assert.equal(L.conflictMessage({ name: 'monza', version: 4, author: 'pit-wall', note: '' }), 'pit-wall saved version 4 of monza meanwhile — load it, or save yours on top of it as version 5');
  assert.match(L.conflictMessage({ name: 'monza', version: 2, author: 'local', note: 'stiffer rear' }), /local saved version 2 of monza meanwhile \(“stiffer rear”\)/);
  const err = (code, message = '') => ({ code, message, status: 0 });
  assert.equal(L.libraryMessage(err('version_not_found', 'set-up "monza" has no version 99 (its latest is 3)'), { name: 'monza', version: 99 }), 'monza@99 does not exist: the latest is monza@3');
  assert.equal(L.libraryMessage(err('version_not_found'), { name: 'monza', version: 99 }), 'monza@99 does not exist');
  assert.match(L.libraryMessage(err('setup_gone'), { name: 'monza' }), /monza was deleted \(an admin can restore it\)/);
  assert.match(L.libraryMessage(err('setup_not_found'), { name: 'nope' }), /No saved set-up is called “nope”/);
  assert.match(L.libraryMessage(err('insufficient_role'), { action: 'save' }), /role is too low.*write token/);
  // The server's message names the token and both roles.
  assert.equal(L.libraryMessage(err('insufficient_role', 'token "ro" has role read; this needs write'), { action: 'save' }), 'Your token’s role is too low for this (“ro” is a read token): saving needs a write token — paste one in the token box');
  assert.match(L.libraryMessage(err('unauthorized')), /needs a token: paste yours in the token box/);
  // A token sent and refused is said so (api.js has forgotten it).
  assert.match(L.libraryMessage({ ...err('unauthorized'), withToken: true }), /refused that token.*paste a valid one/);
  assert.match(L.libraryMessage(err('invalid_path')), /letters A–Z/);
  assert.equal(L.libraryMessage(err('other', 'as the server says')), 'as the server says');
});

test('library: a set-up loaded from a version is that version until a field differs; the answer\'s provenance in words', async () => {
  const L = await import('../../static/js/library-data.js');
  const setup = { mass: 600, rear: { roll_stiffness: 90000, tire: { friction: 1.6 } }, tags: [1, 2] };
  const loaded = L.loadedFrom('monza@3', setup);
  assert.equal(L.unmodifiedAddress(loaded, structuredClone(setup)), 'monza@3');
  // The keys' order is no difference; a changed value, an array's order, a new key are.
  assert.equal(L.unmodifiedAddress(loaded, { rear: { tire: { friction: 1.6 }, roll_stiffness: 90000 }, tags: [1, 2], mass: 600 }), 'monza@3');
  assert.equal(L.unmodifiedAddress(loaded, { ...setup, mass: 601 }), null);
  assert.equal(L.unmodifiedAddress(loaded, { ...setup, tags: [2, 1] }), null);
  assert.equal(L.unmodifiedAddress(loaded, { ...setup, aero: {} }), null);
  assert.equal(L.unmodifiedAddress(undefined, setup), null);
  assert.equal(L.provenanceAddress({ saved: { name: 'Monza', version: 3, etag: '"3-ab"' } }), 'Monza@3');
  assert.equal(L.provenanceAddress({ setup: {} }), null);
  assert.equal(L.provenanceAddress(undefined), null);
  assert.ok(L.sameAddress('Monza@3', 'monza@3'));
  assert.ok(!L.sameAddress('monza@3', null));
  // A label within the server's 60 characters, the version kept.
  assert.equal(L.entryLabel('monza@3'), 'monza@3');
  const long = L.entryLabel(`${'x'.repeat(100)}@12`);
  assert.equal(long.length, 60);
  assert.match(long, /^x+…@12$/);
  assert.equal(L.provenanceWords([['A', null]]), '');
  assert.equal(L.provenanceWords([['my car', 'monza@3']]), 'Figures from the library: monza@3');
  assert.equal(L.provenanceWords([['A', null], ['monza@1', 'monza@1'], ['C', 'monza@3']]), 'Figures from the library: monza@1, C = monza@3');
});
