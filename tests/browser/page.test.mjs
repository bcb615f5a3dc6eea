// The page in a real browser: Debian's chromium driven by playwright-core against a
// running gripmap (GRIPMAP_URL). Saves screenshots into ARTIFACTS (ci-artifacts/).
// Fails on any console error, page error or failed request that a step did not
// provoke on purpose.
//
//   GRIPMAP_URL=http://127.0.0.1:8080 node tests/browser/page.test.mjs
//   GRIPMAP_URL=... STEPS='first visit|comparison|units' node tests/browser/page.test.mjs

import { mkdirSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { sampleLogCsv } from '../../static/js/export.js';

const BASE = process.env.GRIPMAP_URL || 'http://127.0.0.1:8080';
const ARTIFACTS = process.env.ARTIFACTS || 'ci-artifacts';
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const STEP_TIMEOUT = 45_000;
mkdirSync(ARTIFACTS, { recursive: true });

/** The Content-Security-Policy the service sends (the hardening branch); added here to the page's response so a violation (a console error) fails the test. */
const CSP = "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self'; worker-src 'self' blob:; object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";
/**
 * First screen drawn (median of 3): the goal, and where the test fails (issue 9's 3 s).
 * On this 2-core machine a median moved by a second between minutes of one afternoon
 * with the same code, so a median beyond the gate is measured once more (3 more runs)
 * and the test fails only if the median of all six is beyond it too.
 */
const FIRST_DRAW_GOAL_MS = 1500;
const FIRST_DRAW_FAIL_MS = 3000;
/**
 * Runs of the first-screen measure (3 in CI). `FIRST_SCREEN_RUNS=9 FIRST_SCREEN_ONLY=1`
 * runs that measure alone, more often, to compare two builds of the page.
 */
const FIRST_SCREEN_RUNS = Number(process.env.FIRST_SCREEN_RUNS || 3);
const FIRST_SCREEN_ONLY = process.env.FIRST_SCREEN_ONLY === '1';
/** Click to the last visible figure redrawn, for units and tabs. */
const REDRAW_GOAL_MS = 300;

const results = [];
const problems = []; // console errors, page errors, failed requests
let expected = []; // patterns of console errors a step provokes on purpose

function check(condition, message) {
  if (!condition) throw new Error(message);
}

async function step(name, body) {
  // `STEPS=regex`: only the steps whose names match (a developer's shortcut; a step
  // may need what an earlier one left on the page).
  if (process.env.STEPS && !new RegExp(process.env.STEPS).test(name)) return;
  const started = Date.now();
  try {
    await body();
    results.push({ name, ok: true });
    console.log(`ok   ${name} (${Date.now() - started} ms)`);
  } catch (err) {
    results.push({ name, ok: false });
    console.log(`FAIL ${name}: ${err.message}`);
    await shot(`fail-${name.replace(/\W+/g, '-')}`).catch(() => {});
  }
}

/** A step on a tab beside the MAP: whatever happens, it leaves the page on the MAP tab at 1366×768, so a failure does not fail the steps after it. */
function tabStep(name, body) {
  return step(name, async () => {
    try {
      await body();
    } finally {
      expected = [];
      await page.setViewportSize({ width: 1366, height: 768 });
      await page.click('.tabs button[data-tab="map"]').catch(() => {});
    }
  });
}

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  headless: true,
  // What works on these machines (the closed network refuses background traffic).
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
/** A fresh browser context (no cache, no storage) whose page responses carry the CSP. */
async function newContext(options) {
  const ctx = await browser.newContext({ colorScheme: 'light', ...options });
  await ctx.route((url) => url.pathname === '/', async (route) => {
    // A page request that cannot be fetched fails the run as a problem (with its
    // address), not as an unhandled rejection that ends it.
    try {
      const response = await route.fetch();
      await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': CSP } });
    } catch (err) {
      problems.push(`page request ${route.request().url()} failed: ${err.message.split('\n')[0]}`);
      await route.abort().catch(() => {});
    }
  });
  return ctx;
}

const context = await newContext({ viewport: { width: 1366, height: 768 } });
const page = await context.newPage();
page.setDefaultTimeout(STEP_TIMEOUT);

page.on('console', (m) => {
  if (m.type() !== 'error' && !/Content.Security.Policy/i.test(m.text())) return;
  const text = m.text();
  if (expected.some((re) => re.test(text))) return;
  problems.push(`console error: ${text}`);
});
page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
page.on('requestfailed', (r) => {
  // A cancelled stream is aborted on purpose.
  if (!/ERR_ABORTED/.test(r.failure()?.errorText || '')) problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`);
});
page.on('response', (r) => {
  if (r.status() >= 400 && !(r.status() === 422 && expected.length)) problems.push(`HTTP ${r.status()} for ${r.url()}`);
});

async function shot(name, options = {}) {
  await page.screenshot({ path: join(ARTIFACTS, `${name}.png`), ...options });
}

/** Draws the figures not drawn yet (those off screen are drawn when they scroll into view). */
const drawAll = (p = page) => p.evaluate(() => window.gripmap.view.drawAll());

/** A screenshot of every figure at once: the figures scroll inside the page, so grow the window. */
async function tall(name) {
  const height = await page.evaluate(() => document.getElementById('figures').scrollHeight + 60);
  await page.setViewportSize({ width: 1366, height: Math.min(height, 4000) });
  await page.waitForTimeout(400); // Plotly resizes on the window's resize event
  await drawAll();
  await shot(name);
  await page.setViewportSize({ width: 1366, height: 768 });
  await page.waitForTimeout(300);
}

/** Waits until the page has drawn a result (or shows an error). */
async function settled() {
  await page.waitForFunction(() => ['ready', 'error', 'cancelled'].includes(document.body.dataset.status), null, { timeout: STEP_TIMEOUT });
  return page.evaluate(() => document.body.dataset.status);
}

async function compute() {
  await page.evaluate(() => { document.body.dataset.status = 'clicked'; });
  await page.click('#compute');
  return settled();
}

/** What each figure holds: traces by role, and how many carry real numbers. */
/**
 * In the page: for each `[figure id, axis id]`, the axis as shown: its title and tick
 * labels, and the ticks of its layout. An axis of a speed or an ã_y is drawn twice, in
 * SI and (its twin, the axis number + 10) in the other unit, and the CSS shows one
 * (figures/common.js' unitAxes; a figure's first draw has only the axis of the unit
 * chosen, its twin comes at the next idle moment); `pair`: whether it has a twin; `id`:
 * the one shown. `on`: the page (the test's own by default).
 */
function shownAxes(list, on = page) {
  return on.evaluate((wanted) => wanted.map(([fig, axis]) => {
    const el = document.getElementById(fig);
    const twin = `${axis[0]}${Number(axis.slice(1) || 1) + 10}`;
    const key = (a) => `${a[0]}axis${a.slice(1)}`;
    const pair = Boolean(el._fullLayout?.[key(twin)]);
    const seen = (a) => {
      const g = el.querySelector(`.g-${a}title`);
      return g !== null && getComputedStyle(g).visibility === 'visible';
    };
    const shown = [axis, ...(pair ? [twin] : [])].filter(seen);
    const id = shown.length === 1 ? shown[0] : null;
    return {
      pair,
      id,
      shown,
      title: id ? el.querySelector(`.g-${id}title text`).textContent : '',
      ticks: id ? [...el.querySelectorAll(`.${id}tick text`)].filter((t) => getComputedStyle(t).visibility === 'visible').map((t) => t.textContent) : [],
      layoutTicks: id ? el._fullLayout[key(id)].ticktext : null,
    };
  }), list);
}

async function figureSummary() {
  await drawAll();
  const ids = ['fig-rho-delta', 'fig-beta-rho', 'fig-surface', 'fig-limits', 'fig-handling', 'fig-understeer', 'fig-yaw'];
  const axes = await shownAxes(ids.flatMap((id) => [[id, 'x'], [id, 'y']]));
  const out = await page.evaluate((ids) => {
    const out = {};
    for (const id of ids) {
      const el = document.getElementById(id);
      const data = el.data || [];
      const real = (a) => Array.isArray(a) && a.length > 0 && a.some((v) => typeof v === 'number' && Number.isFinite(v));
      const roles = {};
      let withData = 0;
      for (const t of data) {
        const role = t.meta?.role || t.type;
        roles[role] = (roles[role] || 0) + 1;
        if (role !== 'colorbar' && real(t.x) && real(t.y)) withData += 1;
      }
      out[id] = {
        traces: data.length,
        withData,
        roles,
        dashes: [...new Set(data.map((t) => t.line?.dash).filter(Boolean))],
        mesh: data.filter((t) => t.type === 'mesh3d').map((t) => ({ x: t.x.length, i: t.i.length })),
        sceneTitle: el._fullLayout?.scene?.xaxis?.title?.text || '',
      };
    }
    return out;
  }, ids);
  ids.forEach((id, k) => Object.assign(out[id], { xTitle: axes[2 * k].title || out[id].sceneTitle, yTitle: axes[2 * k + 1].title }));
  return out;
}

/** Sets a number input and fires its change event, as typing and Tab would. */
async function setInput(selector, value) {
  await page.fill(selector, String(value));
  await page.locator(selector).dispatchEvent('change');
}

const t0 = Date.now();

/**
 * In the page: `performance.now()` once every MAP figure within the window holds
 * data and is drawn (at least `atLeast` of them), else false.
 */
function firstScreenDrawn(atLeast) {
  const ids = ['fig-rho-delta', 'fig-beta-rho', 'fig-surface', 'fig-limits', 'fig-handling', 'fig-yaw'];
  // Shown: at least half of the figure within the window.
  const shown = ids.map((id) => document.getElementById(id)).filter((el) => {
    const r = el.getBoundingClientRect();
    return r.height > 0 && Math.min(r.bottom, window.innerHeight) - Math.max(r.top, 0) >= r.height / 2;
  });
  const real = (t) => t.meta?.role !== 'colorbar' && Array.isArray(t.x) && t.x.some((v) => Number.isFinite(v));
  const drawn = shown.every((el) => el.data && el.data.some(real) && el.querySelector('.main-svg'));
  return shown.length >= atLeast && drawn ? performance.now() : false;
}

await step(`first screen drawn in a fresh browser at 1600×1000: median of ${FIRST_SCREEN_RUNS} ≤ ${FIRST_DRAW_GOAL_MS} ms (fails beyond ${FIRST_DRAW_FAIL_MS} ms, twice)`, async () => {
  const times = [];
  let figures = 0;
  const median = () => [...times].sort((a, b) => a - b)[Math.floor(times.length / 2)];
  let runs = FIRST_SCREEN_RUNS;
  for (let run = 0; run < runs; run++) {
    const ctx = await newContext({ viewport: { width: 1600, height: 1000 } });
    const p = await ctx.newPage();
    const errors = [];
    p.on('console', (m) => (m.type() === 'error' || /Content.Security.Policy/i.test(m.text())) && errors.push(m.text()));
    p.on('pageerror', (e) => errors.push(e.message));
    await p.goto(`${BASE}/`);
    const ms = await (await p.waitForFunction(firstScreenDrawn, 4, { timeout: STEP_TIMEOUT, polling: 'raf' })).jsonValue();
    figures = await p.evaluate(() => ['fig-rho-delta', 'fig-beta-rho', 'fig-surface', 'fig-limits', 'fig-handling', 'fig-yaw'].filter((id) => {
      const r = document.getElementById(id).getBoundingClientRect();
      return r.height > 0 && Math.min(r.bottom, window.innerHeight) - Math.max(r.top, 0) >= r.height / 2;
    }));
    times.push(Math.round(ms));
    await p.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: STEP_TIMEOUT });
    // Where the time went (ms from navigation, start–end): the MAP request to its answer
    // read, each figure's draw.
    const parts = await p.evaluate(() => performance.getEntriesByType('measure').filter((m) => /^(map request|draw )/.test(m.name)).map((m) => `${m.name.replace('draw fig-', '')} ${Math.round(m.startTime)}–${Math.round(m.startTime + m.duration)}`));
    console.log(`     run ${run + 1}: ${Math.round(ms)} ms; ${parts.join(', ')}`);
    if (run === 0) await p.screenshot({ path: join(ARTIFACTS, '00-first-screen-1600.png') });
    await ctx.close();
    check(errors.length === 0, `errors in run ${run + 1}: ${errors.join('; ')}`);
    // Beyond the gate: as many runs again, and the median of all.
    if (run === FIRST_SCREEN_RUNS - 1 && !FIRST_SCREEN_ONLY && median() > FIRST_DRAW_FAIL_MS) runs = 2 * FIRST_SCREEN_RUNS;
  }
  console.log(`     first screen (${figures.join(', ')}) drawn in ${times.join(', ')} ms: median ${median()} ms (goal ${FIRST_DRAW_GOAL_MS} ms)`);
  check(median() <= FIRST_DRAW_FAIL_MS, `median ${median()} ms of ${times.length} runs is beyond ${FIRST_DRAW_FAIL_MS} ms`);
});

if (FIRST_SCREEN_ONLY) {
  await browser.close();
  process.exit(results.every((r) => r.ok) ? 0 : 1);
}

await step('first visit draws the formula MAP with no click', async () => {
  await page.goto(`${BASE}/`);
  check((await settled()) === 'ready', `status ${await page.textContent('#status')}`);
  const label = await page.textContent('.entry .sub');
  check(/formula/.test(label), `first entry is ${label}`);
  await shot('01-formula');
  await tall('01-formula-all-figures');
});

await step('every figure has traces with real data', async () => {
  const figs = await figureSummary();
  const lines = await page.evaluate(() => window.gripmap.result.entries[0].map.lines);
  const nSpeed = lines.constant_speed.length;
  check(nSpeed > 10 && lines.constant_steer.length > 5 && lines.constant_ay.length > 5, 'the formula MAP has too few lines');
  const r = figs['fig-rho-delta'].roles;
  check(r.constant_speed === nSpeed && r.constant_ay === 1 && r.limits === 1, `ρ–δ roles ${JSON.stringify(r)}`);
  // The ã_y levels share one trace, each level apart by a null point.
  const levels = await page.evaluate(() => {
    const t = document.getElementById('fig-rho-delta').data.find((d) => d.meta?.role === 'constant_ay');
    return { levels: t.meta.levels.length, gaps: t.x.filter((v) => v === null).length };
  });
  check(levels.levels === lines.constant_ay.length && levels.gaps === levels.levels - 1, `ã_y levels ${JSON.stringify(levels)}`);
  const b = figs['fig-beta-rho'].roles;
  check(b.constant_speed === nSpeed && b.constant_steer === lines.constant_steer.length && b.constant_ay > 0, `β–ρ roles ${JSON.stringify(b)}`);
  const s = figs['fig-surface'];
  check(s.mesh.length === 1 && s.mesh[0].x > 100 && s.mesh[0].i > 100, `surface mesh ${JSON.stringify(s.mesh)}`);
  check(s.roles.constant_speed === nSpeed && s.roles.constant_steer > 0, `surface curves ${JSON.stringify(s.roles)}`);
  check(figs['fig-handling'].roles.constant_speed === nSpeed && figs['fig-handling'].roles.constant_steer > 0, 'handling curves');
  check(figs['fig-yaw'].roles.constant_speed === 2 * nSpeed, 'yaw moment: n_d vs ã_y and vs δ per speed');
  check(figs['fig-limits'].roles.limits === 1 && figs['fig-limits'].roles.physical_grip === 1, `limits ${JSON.stringify(figs['fig-limits'].roles)}`);
  // Understeer: one line per speed (left) and the ã_y levels against speed (right); the
  // drawn values are the points' handling_ay in deg/g.
  const us = figs['fig-understeer'].roles;
  check(us.constant_speed >= nSpeed && us.constant_ay === 1, `understeer roles ${JSON.stringify(us)}`);
  const gradient = await page.evaluate(() => {
    const line = window.gripmap.result.entries[0].map.lines.constant_speed.find((l) => l.points.u.length > 10 && !l.points.stable.includes(false));
    const t = document.getElementById('fig-understeer').data.find((d) => d.meta?.role === 'constant_speed' && d.meta.u === line.u);
    return t.x.map((x, k) => {
      const i = line.points.ay.indexOf(x);
      return i < 0 ? null : [t.y[k], line.points.handling_ay[i]];
    });
  });
  check(gradient.length > 3 && gradient.every((g) => g && (g[1] == null ? g[0] == null : Math.abs(g[0] - (g[1] * 180 / Math.PI) * 9.81) <= 1e-9 * Math.max(1, Math.abs(g[0])))), `understeer gradient drawn ${JSON.stringify(gradient.slice(0, 4))}`);
  check(/characteristic|critical/.test(await page.textContent('#summary')), `the summary names no characteristic or critical speed: ${await page.textContent('#summary')}`);
  for (const [id, f] of Object.entries(figs)) {
    check(f.withData > 0, `${id} has no trace with data`);
    if (id !== 'fig-surface') check(/\(.+\)/.test(f.xTitle) && /\(.+\)/.test(f.yTitle), `${id} axis titles lack units: ${f.xTitle} / ${f.yTitle}`);
  }
  const drawn = await page.locator('#fig-rho-delta .scatterlayer .trace').count();
  check(drawn >= nSpeed, `only ${drawn} ρ–δ traces in the SVG`);
});

await step('first visit: the figures\' columns only, and the downloads have the whole answer', async () => {
  // The figures' ten point quantities came (state.js' FIGURE_POINTS), asked for by boot.js.
  const shown = await page.evaluate(() => {
    const lines = window.gripmap.result.entries[0].map.lines;
    const asked = performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.includes('/v1/presets/formula/map'));
    return { keys: Object.keys(lines.constant_speed[0].points).sort(), steer: Object.keys(lines.constant_steer[0].points).length, rho: lines.constant_speed[3].points.rho, asked };
  });
  const figurePoints = ['ay', 'beta_deg', 'delta_deg', 'handling_ay', 'handling_deg', 'l_over_r', 'n_d', 'rho', 'stable', 'u'];
  check(JSON.stringify(shown.keys) === JSON.stringify(figurePoints) && shown.steer === 10, `the first answer's columns: ${shown.keys}`);
  check(shown.asked.length === 1 && /\?points=u,delta_deg,/.test(shown.asked[0]), `first visit asked for ${shown.asked}`);
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#download-json')]);
  const whole = JSON.parse(await readFile(await json.path(), 'utf8'));
  const columns = Object.keys(whole.lines.constant_speed[0].points);
  check(columns.length === 34 && columns.includes('residual') && columns.includes('eig1_re'), `the downloaded JSON's columns: ${columns}`);
  check(JSON.stringify(whole.lines.constant_speed[3].points.rho) === JSON.stringify(shown.rho), 'the downloaded answer is not the one drawn');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#download-csv')]);
  const header = (await readFile(await csv.path(), 'utf8')).split('\n')[0].split(',');
  check(header.includes('residual') && header.includes('handling_lrho') && header.includes('alpha2_deg'), `the CSV's header: ${header}`);
  check(!/Cannot download/.test(await page.textContent('#status')), await page.textContent('#status'));
  check(/ ms when the server computed it \(kept since\)/.test(await page.textContent('#summary')), `the kept answer's summary: ${await page.textContent('#summary')}`);
  // Computing the form streams the figures' columns too; its JSON download is the whole answer (POST /v1/map).
  const posts = [];
  const onRequest = (r) => r.method() === 'POST' && /\/v1\/map/.test(r.url()) && posts.push([new URL(r.url()).pathname, JSON.parse(r.postData()).points ?? null]);
  page.on('request', onRequest);
  check((await compute()) === 'ready', `Compute: ${await page.textContent('#status')}`);
  const computed = await page.evaluate(() => Object.keys(window.gripmap.result.entries[0].map.lines.constant_speed[0].points).sort());
  check(JSON.stringify(computed) === JSON.stringify(figurePoints), `the computed answer's columns: ${computed}`);
  check(/\d+ solves(, \d+ failed)?, \d+ ms/.test(await page.textContent('#summary')) && !/kept/.test(await page.textContent('#summary')), `the computed answer's summary: ${await page.textContent('#summary')}`);
  const [again] = await Promise.all([page.waitForEvent('download'), page.click('#download-json')]);
  const wholeAgain = JSON.parse(await readFile(await again.path(), 'utf8'));
  page.off('request', onRequest);
  check(Object.keys(wholeAgain.lines.constant_speed[0].points).length === 34, 'the JSON download of a computed MAP is not the whole answer');
  check(JSON.stringify(wholeAgain.lines.constant_speed[3].points.rho) === JSON.stringify(shown.rho), 'the computed MAP is not the first visit\'s');
  check(posts.length === 2 && posts[0][0] === '/v1/map/stream' && posts[0][1]?.length === 10 && posts[1][0] === '/v1/map' && posts[1][1] === null, `requests ${JSON.stringify(posts)}`);
});

await step('clicking a MAP point shows that steady state per wheel', async () => {
  // The limit marker of the slowest speed line on the ρ–δ MAP (top of the figure,
  // clear of the other lines), in page pixels.
  const target = await page.evaluate(() => {
    const el = document.getElementById('fig-rho-delta');
    const k = el.data.findIndex((t) => t.meta?.role === 'limits');
    const t = el.data[k];
    const j = 0;
    const fl = el._fullLayout;
    const box = el.querySelector('.nsewdrag').getBoundingClientRect();
    return { x: box.left + fl.xaxis.l2p(t.x[j]), y: box.top + fl.yaxis.l2p(t.y[j]), u: t.customdata[j][0] };
  });
  await page.locator('#fig-rho-delta').scrollIntoViewIfNeeded();
  await page.mouse.move(target.x - 3, target.y - 3);
  await page.mouse.move(target.x, target.y);
  await page.mouse.click(target.x, target.y);
  await page.waitForSelector('#panel:not([hidden]) table.wheels');
  const wheels = await page.$$eval('#panel table.wheels tbody tr', (rows) => rows.map((r) => [...r.cells].map((c) => c.textContent.trim())));
  check(wheels.length >= 7, 'wheel table rows');
  const z = wheels.find((r) => r[0].startsWith('Z'));
  check(z && z.slice(1).length === 4 && z.slice(1).every((v) => Number.isFinite(Number(v))), `wheel loads ${JSON.stringify(z)}`);
  const fy = wheels.find((r) => r[0].startsWith('F') && r[0].includes('y'));
  check(fy && fy.slice(1).some((v) => Math.abs(Number(v)) > 10), `lateral forces ${JSON.stringify(fy)}`);
  const sub = await page.textContent('#panel .sub');
  check(sub.includes(`u = ${target.u.toFixed(1)}`), `panel is for ${sub}, expected u = ${target.u}`);
  check((await page.locator('#panel svg.car line.force').count()) >= 3, 'force arrows on the top view');
  // The point is marked on every MAP figure (those off screen once drawn).
  await page.waitForTimeout(100);
  await drawAll();
  const marked = await page.evaluate(() => ['fig-rho-delta', 'fig-beta-rho', 'fig-limits', 'fig-handling'].map((id) => (document.getElementById(id).data || []).filter((t) => t.meta?.role === 'mark').length));
  check(marked.every((n) => n >= 1), `marks per figure ${JSON.stringify(marked)}`);
  await shot('02-point-panel');
  await page.click('#panel-close');
});

const mapRequests = (p = page) => p.evaluate(() => performance.getEntriesByType('resource').filter((e) => /\/v1\/(map|compare)/.test(e.name)).length);

await step('a value beyond the served bounds is refused at its field, in the form\'s words', async () => {
  await page.waitForFunction(() => document.body.dataset.bounds === 'served');
  const before = await mapRequests();
  await setInput('input[name="mass"]', 10);
  check((await compute()) === 'error', 'computing mass 10 should be refused');
  const row = page.locator('.row:has(input[name="mass"])');
  check(/has-error/.test(await row.getAttribute('class')), 'the mass row is not marked');
  const message = await row.locator('.field-error').textContent();
  // In the form's words and units, with the bounds of /openapi.json.
  check(/^Mass, with driver must be 50–5000 kg \(got 10 kg\)$/.test(message), `mass error says: ${message}`);
  check((await page.getAttribute('input[name="mass"]', 'aria-invalid')) === 'true', 'mass input not marked invalid');
  check((await page.getAttribute('input[name="mass"]', 'max')) === '5000' && /50–5000 kg/.test(await page.getAttribute('input[name="mass"]', 'title')), 'the mass input lacks its bounds');
  // In the form's units: % of a fraction, kN·m/rad of N·m/rad, n : 1 of a ratio.
  check((await page.getAttribute('input[name="front_weight_fraction"]', 'min')) === '20' && (await page.getAttribute('input[name="front_weight_fraction"]', 'max')) === '80', 'front weight bounds not in %');
  check(/above 0 kN·m\/rad/.test(await page.getAttribute('input[name="front.roll_stiffness"]', 'title')), `roll stiffness title ${await page.getAttribute('input[name="front.roll_stiffness"]', 'title')}`);
  check((await page.getAttribute('input[name="steering_ratio"]', 'min')) === '1' && (await page.getAttribute('input[name="steering_ratio"]', 'max')) === '50', 'steering n : 1 bounds');
  await page.locator('input[name="mass"]').scrollIntoViewIfNeeded();
  await shot('03-validation-error');
  await setInput('input[name="mass"]', 702);
  await setInput('input[name="front_weight_fraction"]', 120);
  const weight = await page.locator('.row:has(input[name="front_weight_fraction"]) .field-error').textContent();
  check(/^Weight on front axle must be 20–80 % \(got 120 %\)$/.test(weight), `front weight error says: ${weight}`);
  await setInput('input[name="front_weight_fraction"]', 45);
  check((await mapRequests()) === before, 'a MAP was requested with a value beyond its bounds');
});

await step('the bounds are the served document\'s, not copies', async () => {
  // The same page with another /openapi.json: its bounds, not the page's own.
  const ctx = await newContext({ viewport: { width: 1366, height: 768 } });
  await ctx.route((url) => url.pathname === '/openapi.json', async (route) => {
    const response = await route.fetch();
    const doc = await response.json();
    doc.components.schemas.SetUp.properties.mass.maximum = 1234;
    await route.fulfill({ response, json: doc });
  });
  const p = await ctx.newPage();
  await p.goto(`${BASE}/`);
  await p.waitForFunction(() => document.body.dataset.bounds === 'served' && document.body.dataset.status === 'ready', null, { timeout: STEP_TIMEOUT });
  check((await p.getAttribute('input[name="mass"]', 'max')) === '1234', `mass max ${await p.getAttribute('input[name="mass"]', 'max')}`);
  await p.fill('input[name="mass"]', '1300');
  await p.locator('input[name="mass"]').dispatchEvent('change');
  const message = await p.locator('.row:has(input[name="mass"]) .field-error').textContent();
  check(/must be 50–1234 kg \(got 1300 kg\)/.test(message), `mass error with the served bounds: ${message}`);
  await ctx.close();
});

await step('a 422 of the server is shown at the form\'s field in its words; the JSON editor keeps the path', async () => {
  expected = [/status of 422/];
  // The JSON editor is not bounded by the form: the server refuses.
  await page.click('#json-block summary');
  const editor = page.locator('#setup-json');
  const text = await editor.inputValue();
  await editor.fill(text.replace(/"front_weight_fraction": [\d.]+/, '"front_weight_fraction": 1.2'));
  await editor.blur();
  check((await compute()) === 'error', 'computing 120 % on the front axle should fail');
  const weight = await page.locator('.row:has(input[name="front_weight_fraction"]) .field-error').textContent();
  check(/^Weight on front axle must be [\d.]+–[\d.]+ % \(got 120 %\)$/.test(weight), `front weight error says: ${weight}`);
  const raw = await page.$$eval('#json-errors li', (li) => li.map((x) => x.textContent));
  check(raw.some((t) => t.startsWith('front_weight_fraction')), `the JSON editor keeps the path: ${JSON.stringify(raw)}`);
  expected = [];
  await editor.fill(text);
  await editor.blur();
  await page.click('#json-block summary');
});

await step('an unreadable field blocks Compute, keeps its error; edits mark the figures out of date', async () => {
  const maps = () => page.evaluate(() => performance.getEntriesByType('resource').filter((e) => /\/v1\/(map|compare)/.test(e.name)).length);
  const drag = await page.inputValue('input[name="drag_area"]');
  const speeds = await page.inputValue('#g-speeds');
  check(/^[\d.]+:[\d.]+:[\d.]+$/.test(speeds) || speeds.includes(','), `speeds shown as ${speeds}`);
  const before = await maps();
  // An emptied field.
  await setInput('input[name="drag_area"]', '');
  check((await compute()) === 'error', 'computed with an empty drag area');
  const row = page.locator('.row:has(input[name="drag_area"])');
  check(/has-error/.test(await row.getAttribute('class')), 'the drag area row is not marked');
  check(/number/.test(await row.locator('.field-error').textContent()), 'no message at the drag area');
  check(/Drag area/.test(await page.textContent('#status')), `status ${await page.textContent('#status')}`);
  // A range that cannot be read, then one the wrong way round.
  await setInput('#g-speeds', '20:x:80');
  check((await compute()) === 'error', 'computed with speeds 20:x:80');
  const speedRow = page.locator('#grid-fields .row:has(#g-speeds)');
  check(/from:to:step/.test(await speedRow.locator('.field-error').textContent()), 'no syntax message at the speeds');
  await setInput('#g-speeds', '80:20:2');
  check((await compute()) === 'error', 'computed with speeds 80:20:2');
  check(/to ≥ from/.test(await speedRow.locator('.field-error').textContent()), `speeds error ${await speedRow.locator('.field-error').textContent()}`);
  // Another edit elsewhere leaves both errors and the typed text in place.
  await setInput('input[name="mass"]', 703);
  check((await page.inputValue('input[name="drag_area"]')) === '' && (await page.inputValue('#g-speeds')) === '80:20:2', 'the typed text was replaced');
  check(/has-error/.test(await row.getAttribute('class')) && /has-error/.test(await speedRow.getAttribute('class')), 'an error vanished');
  check((await maps()) === before, 'a MAP was requested with unreadable fields');
  check(await page.isVisible('#outdated'), 'the figures are not marked out of date after an edit');
  await shot('03b-unreadable-fields');
  await setInput('input[name="drag_area"]', drag);
  await setInput('#g-speeds', speeds);
  await setInput('input[name="mass"]', 702);
  check((await compute()) === 'ready', `status ${await page.textContent('#status')}`);
  // The count the checks above rely on sees a MAP request when there is one.
  check((await maps()) > before, 'Compute made no MAP request that maps() counts');
  check(!(await page.isVisible('#outdated')) && !(await page.$eval('#figures', (el) => el.classList.contains('outdated'))), 'still marked out of date');
});

await step('the JSON editor edits the set-up and lists errors of fields the form lacks', async () => {
  await page.click('#json-block summary');
  const editor = page.locator('#setup-json');
  const text = await editor.inputValue();
  await editor.fill(text.replace('"mass": 702', '"mass": 750'));
  await editor.blur();
  await page.waitForFunction(() => document.querySelector('input[name="mass"]').value === '750');
  await editor.fill('{ "mass": ');
  await editor.blur();
  check((await page.textContent('#json-errors')).includes('JSON'), 'no syntax error listed');
  await editor.fill(text.replace('"yaw_inertia": 1000', '"yaw_inertia": -5'));
  await editor.blur();
  expected = [/status of 422/];
  check((await compute()) === 'error', 'a negative yaw inertia should fail');
  const listed = await page.$$eval('#json-errors li', (li) => li.map((x) => x.textContent));
  check(listed.some((t) => t.startsWith('yaw_inertia')), `JSON editor errors: ${JSON.stringify(listed)}`);
  check(await page.$eval('#json-block', (d) => d.open), 'the JSON editor is not open');
  expected = [];
  await editor.fill(text);
  await editor.blur();
  await page.click('#json-block summary');
  const mass = await page.evaluate(() => window.gripmap.state.entries[0].setup.mass);
  check(mass === 702, `mass back to ${mass}`);
});

await step('comparison: copy A, move the aero balance forward, overlay and differences', async () => {
  await page.click('#entry-add');
  check((await page.locator('.entry').count()) === 2, 'no second entry');
  const balance = Number(await page.inputValue('input[name="aero_balance"]'));
  await setInput('input[name="aero_balance"]', balance + 6);
  const aero = await page.evaluate(() => window.gripmap.state.entries.map((e) => e.setup.aero));
  check(aero[1].front_downforce_area > aero[0].front_downforce_area, `B's aero ${JSON.stringify(aero)}`);
  check(Math.abs(aero[1].front_downforce_area + aero[1].rear_downforce_area - aero[0].front_downforce_area - aero[0].rear_downforce_area) < 1e-6, 'total downforce kept');
  check((await compute()) === 'ready', `status ${await page.textContent('#status')}`);
  const figs = await figureSummary();
  for (const id of ['fig-rho-delta', 'fig-beta-rho', 'fig-handling', 'fig-yaw', 'fig-limits']) {
    check(figs[id].dashes.includes('solid') && figs[id].dashes.includes('dash'), `${id} does not overlay both set-ups: ${figs[id].dashes}`);
  }
  const n = await page.evaluate(() => window.gripmap.result.entries[0].map.lines.constant_speed.length);
  check(figs['fig-rho-delta'].roles.constant_speed === 2 * n, 'ρ–δ: both entries\' speed lines');
  // On the Limits chart each set-up has its own colour and marker, and its own physical-grip marker.
  const lim = await page.evaluate(() => document.getElementById('fig-limits').data.filter((t) => ['limits', 'physical_grip'].includes(t.meta?.role)).map((t) => [t.meta.role, String(t.marker.color), String(t.marker.symbol).replace(/-open$/, '')]));
  const own = (role) => lim.filter((l) => l[0] === role);
  check(own('limits').length === 2 && new Set(own('limits').map((l) => l[1])).size === 2 && new Set(own('limits').map((l) => l[2])).size === 2, `limits markers ${JSON.stringify(lim)}`);
  check(own('physical_grip').length === 2 && new Set(own('physical_grip').map((l) => l[1])).size === 2, `physical-grip markers ${JSON.stringify(lim)}`);
  check(await page.isVisible('#card-compare'), 'difference table hidden');
  // A row per quantity and set-up (A, B, Δ B−A), a column per speed.
  const speedsShown = await page.locator('#compare-table thead th').count();
  check(speedsShown === n + 2, `difference table has ${speedsShown - 2} speed columns, expected ${n}`);
  const group = (q) => page.$$eval(`#compare-table tbody[data-quantity="${q}"] tr`, (r) => r.map((x) => [...x.querySelectorAll('td')].map((c) => c.textContent.trim())));
  const ay = await group('limit_ay');
  check(ay.length === 3 && ay.every((r) => r.length === n), `limit ã_y rows ${ay.length} of ${ay.map((r) => r.length)}`);
  const deltas = ay[2].map(Number).filter(Number.isFinite);
  check(deltas.length > n / 2 && deltas.some((d) => d !== 0), `limit differences ${JSON.stringify(ay[2].slice(0, 5))}`);
  // Δ is B − A, column by column.
  const consistent = ay[2].every((d, i) => !Number.isFinite(Number(d)) || !Number.isFinite(Number(ay[1][i])) || Math.abs(Number(ay[1][i]) - Number(ay[0][i]) - Number(d)) <= 0.011);
  check(consistent, `Δ is not B − A: ${JSON.stringify(ay.map((r) => r.slice(0, 4)))}`);
  check((await group('curvature_gain')).length === 3, 'no curvature gain rows');
  await shot('04-compare');
  await tall('04-compare-all-figures');
  // Each set-up keeps its own unreadable text and error: B's survives selecting A.
  const chips = page.locator('.entry');
  await chips.nth(1).click();
  await setInput('input[name="rear.roll_stiffness"]', '');
  const rollRow = page.locator('.row:has(input[name="rear.roll_stiffness"])');
  check(/has-error/.test(await rollRow.getAttribute('class')), 'B: the emptied rear roll stiffness is not marked');
  await chips.nth(0).click();
  check(!/has-error/.test(await rollRow.getAttribute('class')) && (await page.inputValue('input[name="rear.roll_stiffness"]')) !== '', 'A shows B\'s unreadable roll stiffness');
  check((await compute()) === 'error' && /B: .*roll stiffness/i.test(await page.textContent('#status')), `Compute with B unreadable: ${await page.textContent('#status')}`);
  await chips.nth(1).click();
  check(/has-error/.test(await rollRow.getAttribute('class')) && (await page.inputValue('input[name="rear.roll_stiffness"]')) === '', 'B lost its unreadable text and error when A was selected');
  await setInput('input[name="rear.roll_stiffness"]', 100);
  check(!/has-error/.test(await rollRow.getAttribute('class')), 'the fixed roll stiffness keeps its error');
  await chips.nth(0).click();
  await page.locator('#card-compare').scrollIntoViewIfNeeded();
  await shot('05-compare-table');
});

await step('downloads: the result as JSON and the lines as CSV', async () => {
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#download-json')]);
  check(/\.json$/.test(json.suggestedFilename()), json.suggestedFilename());
  const body = JSON.parse(await readFile(await json.path(), 'utf8'));
  check(body.entries?.length === 2 && body.differences?.length === 1, 'the JSON is not the comparison');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#download-csv')]);
  const text = await readFile(await csv.path(), 'utf8');
  const lines = text.trim().split('\n');
  check(lines[0].startsWith('entry,longitudinal_acceleration,line,line_value,u,delta_deg'), `CSV header ${lines[0]}`);
  check(lines.length > 1000 && lines.some((l) => l.startsWith('B,')), `CSV has ${lines.length} lines`);
  // The report: one PNG sheet of every figure and the difference table.
  const [report] = await Promise.all([page.waitForEvent('download', { timeout: 60_000 }), page.click('#download-report')]);
  check(/^gripmap-report-.*\.png$/.test(report.suggestedFilename()), report.suggestedFilename());
  const png = await readFile(await report.path());
  const signature = png.subarray(0, 8).toString('hex');
  const [w, h] = [png.readUInt32BE(16), png.readUInt32BE(20)];
  console.log(`     report: ${w}×${h} px, ${Math.round(png.length / 1024)} KiB`);
  check(signature === '89504e470d0a1a0a' && png.subarray(12, 16).toString() === 'IHDR', `the report is no PNG (${signature})`);
  // Six figures of about 400 px each in rows of two, and the table: taller than wide, and not blank.
  check(w >= 1200 && h >= 1500 && png.length > 150_000, `the report is ${w}×${h}, ${png.length} bytes`);
  check(/Report downloaded/.test(await page.textContent('#status')), `status after the report: ${await page.textContent('#status')}`);
});

/** In the page: clicks `selector` and answers the ms until the figures on screen are redrawn, and how many MAPs were requested meanwhile. */
function timedRedraw(selector) {
  return page.evaluate(async (sel) => {
    const maps = () => performance.getEntriesByType('resource').filter((e) => /\/v1\/(map|compare)/.test(e.name)).length;
    const before = maps();
    performance.clearMeasures();
    const t0 = performance.now();
    document.querySelector(sel).click();
    while (!(window.gripmap.view.drawnAt > t0)) await new Promise((r) => requestAnimationFrame(r));
    // Until the user sees it: the frame after the last figure drawn, painted (a task
    // queued from a frame's callback runs once that frame is painted).
    await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
    const ms = Math.round(performance.now() - t0);
    // Where the time went: each figure's draw, from the click.
    const draws = performance.getEntriesByType('measure').filter((e) => e.name.startsWith('draw ')).map((e) => `${e.name.slice(5)} ${Math.round(e.startTime - t0)}+${Math.round(e.duration)}`);
    return { ms, requests: maps() - before, draws };
  }, selector);
}

async function checkRedraw(what, selector) {
  const { ms, requests, draws } = await timedRedraw(selector);
  console.log(`     ${what}: figures on screen redrawn in ${ms} ms (goal ${REDRAW_GOAL_MS} ms; ${draws.join(', ') || 'none drawn'}; ms from the click + ms drawing)`);
  check(requests === 0, `${what} recomputed (${requests} requests)`);
  // Timings on a shared machine are noisy: fail only far beyond the goal.
  check(ms <= 5 * REDRAW_GOAL_MS, `${what} took ${ms} ms`);
}

await step(`units toggle to km/h and g, and tabs, redraw without recomputing (goal ${REDRAW_GOAL_MS} ms)`, async () => {
  await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
  // The data arrays stay the same (SI; ticks, colour bars and hover say the unit), so
  // Plotly does not compute them again: the same array objects after the toggle.
  await page.evaluate(() => {
    window.arraysBefore = ['fig-rho-delta', 'fig-beta-rho', 'fig-limits', 'fig-handling'].map((id) => (document.getElementById(id).data || []).map((t) => [t.x, t.y]));
  });
  await checkRedraw('speed in km/h', '.seg[data-unit="speed"] button[data-value="kmh"]');
  await checkRedraw('ã_y in g', '.seg[data-unit="acc"] button[data-value="g"]');
  const kept = await page.evaluate(() => ['fig-rho-delta', 'fig-beta-rho', 'fig-limits', 'fig-handling'].map((id, f) => {
    const before = window.arraysBefore[f];
    const now = (document.getElementById(id).data || []).filter((t) => t.meta?.role !== 'ay_labels');
    return now.length > 0 && now.every((t) => before.some(([x, y]) => x === t.x && y === t.y));
  }));
  check(kept.every(Boolean), `data arrays rebuilt by a change of units: ${JSON.stringify(kept)}`);
  // The colour bars and tick labels say the new units.
  const bar = await page.textContent('.cbars[data-for="fig-rho-delta"] .cbar-title');
  check(bar === 'u (km/h)', `ρ–δ colour bar titled ${bar}`);
  // What is drawn, not only the layout: each axis of a speed or an ã_y is drawn in both
  // units, the CSS shows the chosen one's title, ticks and grid (so a change of units
  // leaves Plotly nothing to draw again): one of each pair shown, with its layout's ticks.
  const drawnTicks = async () => {
    const [limitsX, limitsY, handlingX, handlingX2] = await shownAxes([['fig-limits', 'x'], ['fig-limits', 'y'], ['fig-handling', 'x'], ['fig-handling', 'x2']]);
    const axes = { limitsX, limitsY, handlingX, handlingX2 };
    for (const [name, a] of Object.entries(axes)) {
      check(a.pair && a.id !== null && a.ticks.length >= 3 && JSON.stringify(a.ticks) === JSON.stringify(a.layoutTicks), `${name}: shown ${a.shown}, ticks ${a.ticks}, its layout's ${a.layoutTicks}`);
    }
    return axes;
  };
  const inG = await drawnTicks();
  const [t0, t1] = inG.limitsX.ticks.map(Number);
  check(Number.isFinite(t0) && t1 - t0 >= 5 && inG.limitsX.title.includes('km/h'), `limits speed axis in km/h: ${inG.limitsX.title}: ${inG.limitsX.ticks}`);
  for (const a of [inG.limitsY, inG.handlingX, inG.handlingX2]) {
    check(Math.max(...a.ticks.map(Number)) < 6 && a.title.includes('(g)'), `an ã_y axis not in g: ${a.title}: ${a.ticks}`);
  }
  await checkRedraw('ã_y back in m/s²', '.seg[data-unit="acc"] button[data-value="ms2"]');
  const inSI = await drawnTicks();
  check(Math.max(...inSI.handlingX.ticks.map(Number)) > 10 && Math.max(...inSI.limitsY.ticks.map(Number)) > 10 && inSI.limitsY.title.includes('m/s²'), `ticks not back in m/s²: ${JSON.stringify(inSI)}`);
  await checkRedraw('ã_y in g again', '.seg[data-unit="acc"] button[data-value="g"]');
  // Plotly draws the ã_y labels in both units, the page shows the chosen one's; the
  // exports (the PNG button, the report) take that one only; the hover texts, which a
  // change of units leaves to an idle moment on these figures, follow once settled.
  const labels = await page.evaluate(async () => {
    await window.gripmap.view.drawAll();
    const { exportable } = window.gripmap; // the page's own (its module state knows the axis pairs)
    return ['fig-rho-delta', 'fig-beta-rho'].map((id) => {
      const el = document.getElementById(id);
      const group = (unit) => el.querySelector(`g.trace[class~="traceay-labels-${unit}"]`);
      const texts = (unit) => [...group(unit).querySelectorAll('text')].map((t) => t.textContent);
      return {
        id,
        shown: ['ms2', 'g'].filter((u) => getComputedStyle(group(u)).display !== 'none'),
        g: texts('g'),
        exported: exportable(el).data.filter((t) => t.meta?.role === 'ay_labels').map((t) => t.meta.unit),
        hover: el.data.find((t) => t.meta?.role === 'constant_speed').hovertemplate,
      };
    });
  });
  for (const l of labels) {
    check(JSON.stringify(l.shown) === '["g"]' && JSON.stringify(l.exported) === '["g"]', `${l.id}: ã_y labels shown ${l.shown}, exported ${l.exported}`);
    check(l.g.length >= 3 && l.g.every((t) => /^\d\.\d\d$/.test(t)), `${l.id}: the g labels read ${l.g}`);
    check(l.hover.includes('g') && l.hover.includes('km/h'), `${l.id}: hover not in km/h and g after settling: ${l.hover}`);
  }
  // The exports show the axes in the units chosen only (the limits' in km/h and g).
  const exportedAxes = await page.evaluate(async () => {
    const { exportable } = window.gripmap; // the page's own (its module state knows the axis pairs)
    const lay = exportable(document.getElementById('fig-limits')).layout;
    return ['xaxis', 'xaxis11', 'yaxis', 'yaxis11'].map((k) => [lay[k].showticklabels !== false, lay[k].title.text]);
  });
  check(JSON.stringify(exportedAxes.map(([shown]) => shown)) === '[false,true,false,true]' && exportedAxes[1][1].includes('km/h') && exportedAxes[3][1].includes('(g)'), `the limits' export shows the axes ${JSON.stringify(exportedAxes)}`);
  // Its note of the ã_y every speed reaches is drawn in both units too: one shown, in g, and exported.
  const notes = await page.evaluate(async () => {
    const { exportable } = window.gripmap; // the page's own (its module state knows the axis pairs)
    const el = document.getElementById('fig-limits');
    const every = (texts) => texts.filter((t) => t.includes('every speed'));
    return {
      drawn: every([...el.querySelectorAll('.annotation')].map((a) => a.textContent)).length,
      shown: every([...el.querySelectorAll('.annotation')].filter((a) => getComputedStyle(a).visibility === 'visible').map((a) => a.textContent)),
      exported: every(exportable(el).layout.annotations.map((a) => a.text)),
    };
  });
  check(notes.drawn === 2 && notes.shown.length === 1 && /\d g( \(at least\))?$/.test(notes.shown[0]) && JSON.stringify(notes.exported) === JSON.stringify(notes.shown), `the limits' note of the ã_y every speed reaches: ${JSON.stringify(notes)}`);
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#fig-rho-delta .modebar-btn[data-title="Download plot as a PNG"]')]);
  check(/^gripmap-.*\.png$/.test(png.suggestedFilename()) && (await readFile(await png.path())).length > 20_000, `the figure's PNG ${png.suggestedFilename()}`);
  await page.click('#tab-analysis-button');
  // Once the analysis tab has its tables (its request is not the MAP tab's to pay for).
  await page.waitForFunction(() => document.body.dataset.analysis === 'ready');
  await page.waitForTimeout(200);
  await checkRedraw('back to the MAP tab', '.tabs button[data-tab="map"]');
  await drawAll(); // the figures off screen too
  const figs = await figureSummary();
  check(figs['fig-limits'].xTitle.includes('km/h') && figs['fig-limits'].yTitle.includes('(g)') && figs['fig-yaw'].xTitle.includes('(g)'), `titles of limits ${figs['fig-limits'].xTitle}, ${figs['fig-limits'].yTitle}, yaw ${figs['fig-yaw'].xTitle}`);
  // The grid's inputs follow the toggles; the analysis inputs say their unit.
  const speedsText = await page.inputValue('#g-speeds');
  const siSpeeds = await page.evaluate(() => window.gripmap.state.grid.speeds);
  const first = Array.isArray(siSpeeds) ? siSpeeds[0] : siSpeeds.from;
  check(Number(speedsText.split(/[:,]/)[0]) === Math.round(first * 3.6 * 1e6) / 1e6, `speeds shown as ${speedsText} for ${JSON.stringify(siSpeeds)} m/s`);
  check((await page.textContent('#grid-fields .row[data-key="speeds"] label .unit')) === 'km/h', 'the speeds label does not say km/h');
  check((await page.textContent('#grid-fields .row[data-key="ay_levels"] label .unit')) === 'g', 'the ã_y levels label does not say g');
  check((await page.textContent('#analysis-ay-unit')) === 'g' && (await page.textContent('#analysis-speeds-unit')) === 'km/h', 'the analysis inputs do not say their units');
  // The lines CSV follows them too, with a units row and the limits.
  const [csvShown] = await Promise.all([page.waitForEvent('download'), page.click('#download-csv')]);
  const shownLines = (await readFile(await csvShown.path(), 'utf8')).trim().split('\n');
  const csvHead = shownLines[0].split(',');
  const unitsRow = shownLines[1].split(',');
  check(unitsRow[0] === 'unit' && unitsRow[csvHead.indexOf('u')] === 'km/h' && unitsRow[csvHead.indexOf('ay')] === 'g', `CSV units row ${shownLines[1]}`);
  const limitsRows = shownLines.filter((l) => l.split(',')[2] === 'limit');
  const result = await page.evaluate(() => window.gripmap.result.entries[0].map.lines.constant_speed.filter((l) => l.limit).map((l) => [l.u, l.limit.ay]));
  check(limitsRows.length >= result.length, `CSV has ${limitsRows.length} limit rows, the result ${result.length} limits`);
  const firstLimit = limitsRows[0].split(',');
  check(Math.abs(Number(firstLimit[csvHead.indexOf('u')]) - result[0][0] * 3.6) < 1e-6 && Math.abs(Number(firstLimit[csvHead.indexOf('ay')]) - result[0][1] / 9.81) < 1e-6, `CSV limit row ${limitsRows[0]} for ${result[0]}`);
  check(figs['fig-handling'].xTitle.includes('(g)'), `handling x title ${figs['fig-handling'].xTitle}`);
  const head = await page.textContent('#compare-table thead');
  const limitUnit = await page.textContent('#compare-table tbody[data-quantity="limit_ay"] th.quantity .unit');
  check(head.includes('km/h') && limitUnit === 'g', `table head ${head}, limit ã_y in ${limitUnit}`);
});

await step('dark colour scheme', async () => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.waitForFunction(() => document.getElementById('fig-rho-delta')._fullLayout.paper_bgcolor !== 'rgb(255, 255, 255)' && document.getElementById('fig-rho-delta')._fullLayout.paper_bgcolor !== '#ffffff');
  await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
  await shot('06-dark');
  await page.emulateMedia({ colorScheme: 'light' });
});

await step('a reload restores the comparison from the URL', async () => {
  const url = page.url();
  check(url.includes('#s='), `no state in ${url}`);
  const fresh = await context.newPage();
  fresh.on('pageerror', (e) => problems.push(`page error (reload): ${e.message}`));
  fresh.on('console', (m) => m.type() === 'error' && problems.push(`console error (reload): ${m.text()}`));
  await fresh.goto(url);
  await fresh.waitForFunction(() => document.body.dataset.status === 'ready', null, { timeout: STEP_TIMEOUT });
  const entries = await fresh.evaluate(() => window.gripmap.state.entries.map((e) => [e.label, e.setup.aero.front_downforce_area]));
  const units = await fresh.evaluate(() => window.gripmap.state.units);
  check(entries.length === 2 && entries[1][1] > entries[0][1], `restored entries ${JSON.stringify(entries)}`);
  check(units.speed === 'kmh' && units.acc === 'g', `restored units ${JSON.stringify(units)}`);
  // Drawn in those units at once (the first draw, one axis each), and after the figures'
  // axes are paired (drawAll settles the pairing).
  for (const when of ['first', 'paired']) {
    if (when === 'paired') await fresh.evaluate(() => window.gripmap.view.drawAll());
    const [x, y] = await shownAxes([['fig-limits', 'x'], ['fig-limits', 'y']], fresh);
    check(x.id !== null && x.title.includes('km/h') && y.title.includes('(g)') && Math.max(...y.ticks.map(Number)) < 6 && (when === 'first' || (x.pair && y.pair)), `${when}: the restored limits' axes ${JSON.stringify([x, y])}`);
  }
  await fresh.close();
});

await step('cancel stops a computation', async () => {
  // A finer grid takes long enough to cancel.
  await page.fill('input[name="steer_deg.step"]', '0.005');
  await page.locator('input[name="steer_deg.step"]').dispatchEvent('change');
  await page.evaluate(() => { document.body.dataset.status = 'clicked'; });
  await page.click('#compute');
  await page.waitForFunction(() => !document.getElementById('cancel').disabled);
  await page.click('#cancel');
  const status = await settled();
  // On a fast machine the MAP may be done before the click lands.
  check(status === 'cancelled' || status === 'ready', `status ${status}`);
  if (status === 'cancelled') {
    // The server stops computing when the client goes away.
    await page.waitForFunction(async () => (await (await fetch('/healthz')).json()).cancelled_total >= 1, null, { polling: 200, timeout: 10_000 });
  }
  console.log(`     (the computation ended ${status})`);
  await page.click('#grid-reset');
});

await step('power-on versus power-off of one car', async () => {
  while ((await page.locator('.entry .remove').count()) > 0) await page.locator('.entry .remove').first().click();
  await page.click('.entry');
  const label = await page.evaluate(() => window.gripmap.state.entries[0].label);
  await page.click('#entry-power-pair');
  // Copies next to the selected set-up, which stays; a second press adds nothing.
  const want = JSON.stringify([[label, 0], [`${label} power-on`, 0.5], [`${label} power-off`, -0.5]]);
  const entries = await page.evaluate(() => window.gripmap.state.entries.map((e) => [e.label, e.ax]));
  check(JSON.stringify(entries) === want, `entries ${JSON.stringify(entries)}, expected ${want}`);
  await page.click('#entry-power-pair');
  const again = await page.evaluate(() => window.gripmap.state.entries.map((e) => [e.label, e.ax]));
  check(JSON.stringify(again) === want, `after a second press: ${JSON.stringify(again)}`);
  check((await compute()) === 'ready', `status ${await page.textContent('#status')}`);
  const ax = await page.evaluate(() => window.gripmap.result.entries.map((e) => e.ax));
  check(JSON.stringify(ax) === '[0,0.5,-0.5]', `result entries ax ${ax}`);
  const rows = await page.locator('#compare-table tbody tr').count();
  check(rows >= 10, `difference table rows ${rows}`);
  await shot('07-power-on-off');
});

await step('set-up analysis of gp2: axle loads, roll, load transfers', async () => {
  await page.selectOption('#preset', 'gp2');
  await page.click('#tab-analysis-button');
  await page.waitForFunction(() => document.body.dataset.analysis === 'ready' && document.querySelector('#analysis-tables table.loads'));
  const setup = await page.evaluate(() => window.gripmap.state.entries[window.gripmap.state.active].setup);
  check(setup.mass === 680, `gp2 mass ${setup.mass}`);
  const cells = (sel) => page.$$eval(sel, (tds) => tds.map((td) => td.textContent.trim()));
  const staticRow = await cells('#analysis-tables tr[data-row="static"] td');
  const expectedFront = 680 * 9.81 * 0.44;
  check(Math.abs(Number(staticRow[0]) - expectedFront) <= 1, `front static load shown ${staticRow[0]}, expected ${expectedFront.toFixed(1)} N`);
  const fast = await cells('#analysis-tables tr[data-speed-kmh="300"] td');
  check(fast.length >= 7 && Number(fast[2]) > 1000 && Number(fast[3]) > 1000 && Number(fast[4]) > 100, `300 km/h row ${JSON.stringify(fast)}`);
  check(Number(fast[0]) > Number(staticRow[0]) + 1000, 'total front load at 300 km/h includes the aero load');
  check((await page.locator('#analysis-tables tr[data-row="speed"]').count()) === 3, 'one row per speed 0, 150, 300 km/h');
  const lateral = await cells('#analysis-tables table.lateral tbody td');
  check(lateral.length === 14 && lateral.every((v) => Number.isFinite(Number(v))), `lateral table ${JSON.stringify(lateral)}`);
  check((await page.textContent('#analysis-tables table.roll')).includes('rigid tyres'), 'roll stiffness table');
  await shot('08-analysis');
  // An input error is shown at its input.
  expected = [/status of 422/];
  await page.fill('#analysis-ay', '500');
  await page.waitForFunction(() => document.body.dataset.analysis === 'error');
  const message = await page.textContent('.inline-field[data-field="lateral_acceleration"] .field-error');
  check(/100/.test(message), `lateral acceleration error says: ${message}`);
  expected = [];
  await page.fill('#analysis-ay', '9.81');
  await page.waitForFunction(() => document.body.dataset.analysis === 'ready');
});

await step('telemetry: a steady circle uploaded as CSV, plots, a marked sample', async () => {
  await page.click('#tab-telemetry-button');
  const rows = ['t,u,beta_hat_deg,r,ax,ay'];
  for (let k = 0; k <= 200; k++) rows.push(`${(k / 100).toFixed(2)},20,0,0.5,0,10`);
  await page.setInputFiles('#tele-file', { name: 'circle.csv', mimeType: 'text/csv', buffer: Buffer.from(rows.join('\n') + '\n') });
  await page.waitForFunction(() => document.body.dataset.telemetry === 'ready');
  const figs = await page.evaluate(() => {
    const real = (a) => Array.isArray(a) && a.some((v) => typeof v === 'number' && Number.isFinite(v));
    const sum = (id) => {
      const el = document.getElementById(id);
      const data = el.data || [];
      return { n: data.length, real: data.filter((t) => t.meta?.role !== 'mark' && real(t.x) && real(t.y)).map((t) => t.meta?.channel || t.meta?.role), yTitles: Object.keys(el._fullLayout).filter((k) => /^yaxis/.test(k)).map((k) => el._fullLayout[k].title.text) };
    };
    return { time: sum('fig-tele-time'), xy: sum('fig-tele-xy') };
  });
  for (const ch of ['beta_deg', 'path_radius', 'a_t', 'a_n', 'r_dot', 'x_n']) {
    // x_N needs ṙ ≠ 0: on a steady circle it is 0, still a number.
    check(figs.time.real.includes(ch), `time plot lacks ${ch}: ${JSON.stringify(figs.time)}`);
  }
  check(figs.time.yTitles.every((t) => /\(.+\)/.test(t)), `time plot axis titles ${figs.time.yTitles}`);
  check(figs.xy.real.includes('trajectory'), `trajectory ${JSON.stringify(figs.xy)}`);
  // Click sample 100 of the trajectory (its position in page pixels, after scrolling to it).
  await page.locator('#fig-tele-xy').scrollIntoViewIfNeeded();
  const fixed = await page.evaluate(() => {
    const el = document.getElementById('fig-tele-xy');
    const t = el.data.find((d) => d.meta?.role === 'trajectory');
    const fl = el._fullLayout;
    const b = el.querySelector('.nsewdrag').getBoundingClientRect();
    return { x: b.left + fl.xaxis.l2p(t.x[100]), y: b.top + fl.yaxis.l2p(t.y[100]) };
  });
  await page.mouse.move(fixed.x - 3, fixed.y - 3);
  await page.mouse.move(fixed.x, fixed.y);
  await page.mouse.click(fixed.x, fixed.y);
  await page.waitForSelector('#tele-marks table.marks tbody tr');
  check((await page.locator('#tele-marks table.marks tbody tr').count()) === 1, 'the marks table has one row');
  const radius = await page.textContent('#tele-marks td[data-channel="path_radius"]');
  check(Math.abs(Number(radius) - 40) < 0.05, `path radius shown ${radius}, expected 40 m`);
  const marks = await page.evaluate(() => ['fig-tele-time', 'fig-tele-xy'].map((id) => document.getElementById(id).data.filter((t) => t.meta?.role === 'mark').map((t) => t.x.length)));
  check(marks.every((m) => m.length > 0 && m.every((n) => n === 1)), `marks on the plots ${JSON.stringify(marks)}`);
  await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
  await tall('09-telemetry');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#tele-download')]);
  const text = (await readFile(await csv.path(), 'utf8')).trim().split('\n');
  check(text[0].startsWith('t,') && text[0].includes('path_radius') && text.length === 202, `channels CSV ${text[0]} (${text.length} lines)`);
});

await step('telemetry: a bad cell is named by column and row', async () => {
  expected = [/status of 422/];
  const rows = ['t,u,beta_hat_deg,r,ax,ay'];
  for (let k = 0; k <= 20; k++) rows.push(`${(k / 100).toFixed(2)},${k === 12 ? 'fast' : 20},0,0.5,0,10`);
  await page.setInputFiles('#tele-file', { name: 'bad.csv', mimeType: 'text/csv', buffer: Buffer.from(rows.join('\n') + '\n') });
  await page.waitForFunction(() => document.body.dataset.telemetry === 'error');
  const message = await page.textContent('#tele-error');
  check(/column `u`/.test(message) && /row 13/.test(message) && /u\[12\]/.test(message), `error says: ${message}`);
  // The plots of the log before are gone: they would pass for this one's.
  const left = await page.evaluate(() => ['fig-tele-time', 'fig-tele-xy'].map((id) => (document.getElementById(id).data || []).length));
  check(left.every((n) => n === 0), `plots left after a failed upload: ${JSON.stringify(left)}`);
  check(await page.isDisabled('#tele-download'), 'the old channels can still be downloaded');
  expected = [];
  await page.click('#tele-sample');
  await page.waitForFunction(() => document.body.dataset.telemetry === 'ready');
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.click('#tab-telemetry-button');
  await page.waitForTimeout(300);
  await shot('10-telemetry-sample-dark');
  await page.emulateMedia({ colorScheme: 'light' });
  await page.click('.tabs button[data-tab="map"]');
});

/** In the page: the log's path and the MAP lines of the telemetry's MAP figures. */
function teleMapFigures() {
  return page.evaluate(() => ['fig-tele-map-rd', 'fig-tele-map-br'].map((id) => {
    const el = document.getElementById(id);
    const data = el.data || [];
    const path = data.find((t) => t.meta?.role === 'path');
    return {
      traces: data.length,
      path: path && { n: path.x.length, samples: path.meta.samples, colors: Array.isArray(path.marker.color) ? path.marker.color.length : 0, x: Array.from(path.x), y: Array.from(path.y) },
      speeds: [...new Set(data.filter((t) => t.meta?.role === 'constant_speed').map((t) => t.meta.u))].sort((a, b) => a - b),
      bars: (el.colorBars || []).map((b) => b.title),
    };
  }));
}

await tabStep('telemetry over the MAP: the sample log\'s (δ, ρ = r/u) and (ρ, β) over the MAPs of the set-up at its median speed, coloured by time; none without a steer column; a failed upload clears them; three sizes', async () => {
  await page.setViewportSize({ width: 1600, height: 1000 });
  // Speeds in m/s (an earlier step left km/h on).
  await page.click('.seg[data-unit="speed"] button[data-value="ms"]');
  await page.click('.seg[data-unit="acc"] button[data-value="ms2"]');
  await page.click('#tab-telemetry-button');
  await page.evaluate(() => { document.body.dataset.teleMap = 'clicked'; });
  await page.click('#tele-sample');
  await page.waitForFunction(() => document.body.dataset.teleMap === 'ready');
  // The sample log as the page made it: 2001 samples with a delta_deg column.
  const log = sampleLogCsv().trim().split('\n');
  const head = log[0].split(',');
  const rows = log.slice(1).map((l) => l.split(',').map(Number));
  const col = (name) => rows.map((r) => r[head.indexOf(name)]);
  const [u, r, delta] = [col('u'), col('r'), col('delta_deg')];
  const sorted = [...u].sort((a, b) => a - b);
  const median = sorted[(sorted.length - 1) / 2]; // an odd count: the middle one
  let [rd, br] = await teleMapFigures();
  for (const [name, f] of [['ρ–δ', rd], ['β–ρ', br]]) {
    check(f.path && f.path.n === rows.length && f.path.samples === rows.length && f.path.colors === rows.length, `${name}: the log's path has ${f.path && f.path.n} points (${f.path && f.path.colors} coloured by time), the log ${rows.length} samples`);
    check(f.speeds.some((s) => Math.abs(s - median) < 1e-3) && f.speeds.length >= 3, `${name}: MAP lines at ${f.speeds}, the log's median speed ${median}`);
    check(JSON.stringify(f.bars) === JSON.stringify(['t (s)', 'u (m/s)']), `${name}: colour bars ${f.bars}`);
  }
  check(JSON.stringify(rd.path.x) === JSON.stringify(delta), 'the ρ–δ path is not the log\'s steer');
  check([0, 500, 1234, 2000].every((k) => Math.abs(rd.path.y[k] - r[k] / u[k]) <= 1e-12 && br.path.x[k] === rd.path.y[k]), 'the path\'s ρ is not the log\'s r/u');
  check(/2,001 samples .* median speed, 30\.0 m\/s/.test(await page.textContent('#tele-map-status')), `the MAP status says: ${await page.textContent('#tele-map-status')}`);
  // Units: the speeds in km/h, the same data, no MAP asked again.
  const maps = await mapRequests();
  await page.click('.seg[data-unit="speed"] button[data-value="kmh"]');
  await page.waitForFunction(() => (document.getElementById('fig-tele-map-rd').colorBars || []).some((b) => b.title === 'u (km/h)'));
  const [rdKmh] = await teleMapFigures();
  check(JSON.stringify(rdKmh.path) === JSON.stringify(rd.path) && (await mapRequests()) === maps, 'a change of units changed the path or asked for the MAP again');
  check(/108 km\/h/.test(await page.textContent('#tele-map-status')), `the MAP status in km/h: ${await page.textContent('#tele-map-status')}`);
  await page.click('.seg[data-unit="speed"] button[data-value="ms"]');
  await page.locator('#fig-tele-map-rd').scrollIntoViewIfNeeded();
  await shot('16-telemetry-over-map-1600x1000');
  // A log without a steer column right after it: its channels, no path over the MAP (the sample's is gone).
  const circle = ['t,u,beta_hat_deg,r,ax,ay'];
  for (let k = 0; k <= 200; k++) circle.push(`${(k / 100).toFixed(2)},20,0,0.5,0,10`);
  await page.setInputFiles('#tele-file', { name: 'circle.csv', mimeType: 'text/csv', buffer: Buffer.from(circle.join('\n') + '\n') });
  await page.waitForFunction(() => document.body.dataset.telemetry === 'ready' && document.body.dataset.teleMap === 'none');
  [rd, br] = await teleMapFigures();
  check(rd.traces === 0 && br.traces === 0 && /no delta_deg/.test(await page.textContent('#tele-map-status')), `a log without steer is drawn over the MAP (${rd.traces}, ${br.traces} traces)`);
  // A failed upload leaves no plot of the log before, the MAP's included.
  await page.evaluate(() => { document.body.dataset.teleMap = 'clicked'; });
  await page.click('#tele-sample');
  await page.waitForFunction(() => document.body.dataset.teleMap === 'ready');
  expected = [/status of 422/];
  await page.setInputFiles('#tele-file', { name: 'bad.csv', mimeType: 'text/csv', buffer: Buffer.from('t,u,beta_hat_deg,r,ax,ay,delta_deg\n0,20,0,0.5,0,10,1\n0.01,x,0,0.5,0,10,1\n') });
  await page.waitForFunction(() => document.body.dataset.telemetry === 'error');
  const left = await page.evaluate(() => ['fig-tele-time', 'fig-tele-xy', 'fig-tele-map-rd', 'fig-tele-map-br'].map((id) => (document.getElementById(id).data || []).length));
  check(left.every((k) => k === 0), `plots left after a failed upload: ${JSON.stringify(left)}`);
  expected = [];
  await page.click('#tele-sample');
  await page.waitForFunction(() => document.body.dataset.teleMap === 'ready');
  await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
  await threeSizes('16-telemetry-over-map', '#fig-tele-map-rd');
  await page.click('.tabs button[data-tab="map"]');
});

/** Clicks the slowest speed's limit marker on the ρ–δ MAP; waits for the panel's wheel table. */
async function clickLimitMarker() {
  await page.locator('#fig-rho-delta').scrollIntoViewIfNeeded();
  await drawAll();
  const target = await page.evaluate(() => {
    const el = document.getElementById('fig-rho-delta');
    const t = el.data.find((d) => d.meta?.role === 'limits');
    const fl = el._fullLayout;
    const box = el.querySelector('.nsewdrag').getBoundingClientRect();
    return { x: box.left + fl.xaxis.l2p(t.x[0]), y: box.top + fl.yaxis.l2p(t.y[0]) };
  });
  await page.mouse.move(target.x - 3, target.y - 3);
  await page.mouse.move(target.x, target.y);
  await page.mouse.click(target.x, target.y);
  await page.waitForSelector('#panel:not([hidden]) table.wheels');
}

await step('layout at 1600×1000, 1024×768 and 390×844: nothing scrolls sideways, drawer, panel beside or below', async () => {
  for (const [width, height] of [[1600, 1000], [1024, 768], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(300);
    await drawAll();
    await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
    const sideways = await page.evaluate(() => [document.documentElement, document.body, document.getElementById('figures')].filter((el) => el.scrollWidth > el.clientWidth).map((el) => `${el.id || el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`));
    check(sideways.length === 0, `${width}×${height} scrolls sideways: ${sideways.join(', ')}`);
    // The figures of two subplots: side by side, or on a phone one above the other,
    // each the full width (side by side they would be too narrow to read).
    const twoPanels = await page.evaluate(() => ['fig-handling', 'fig-understeer', 'fig-yaw'].map((id) => {
      const fl = document.getElementById(id)._fullLayout;
      return { id, x: fl.xaxis.domain, y: fl.yaxis.domain, x2: fl.xaxis2.domain, y2: fl.yaxis2.domain, height: fl.height };
    }));
    for (const f of twoPanels) {
      const stacked = f.y[0] > f.y2[1] && f.x[0] === 0 && f.x[1] === 1 && f.x2[0] === 0 && f.x2[1] === 1;
      const beside = f.x[1] < f.x2[0] && f.y[0] === f.y2[0];
      check(width < 700 ? stacked && f.height >= 600 : beside, `${width}: ${f.id} subplots ${JSON.stringify(f)}`);
    }
    if (width < 700) {
      await page.locator('#card-understeer').scrollIntoViewIfNeeded();
      await shot(`11-layout-${width}x${height}-understeer`);
      await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
    }
    const figures = await page.$eval('#figures', (el) => el.getBoundingClientRect().width);
    if (width <= 1100) {
      check(!(await page.isVisible('#controls')) && (await page.isVisible('#drawer-toggle')), `${width}: the form is not in a drawer`);
      check(figures >= width - 2, `${width}: the figures take ${figures} px of ${width}`);
      await shot(`11-layout-${width}x${height}`);
      await page.click('#drawer-toggle');
      await page.waitForFunction(() => document.getElementById('controls').getBoundingClientRect().left >= 0);
      check(await page.isVisible('#compute'), `${width}: Compute not in the open drawer`);
      await shot(`11-layout-${width}x${height}-drawer`);
      await page.click('#drawer-close');
      await page.waitForFunction(() => getComputedStyle(document.getElementById('controls')).visibility === 'hidden');
    } else {
      check(await page.isVisible('#controls'), `${width}: the form is hidden`);
      await shot(`11-layout-${width}x${height}`);
    }
    await clickLimitMarker();
    await page.waitForTimeout(300);
    const [fig, panel, close] = await page.evaluate(() => ['figures', 'panel', 'panel-close'].map((id) => document.getElementById(id).getBoundingClientRect().toJSON()));
    check(close.width > 0 && close.top >= panel.top && close.bottom <= height, `${width}: the panel's close button is not visible`);
    if (width < 700) {
      check(Math.abs(panel.bottom - height) < 2 && panel.left <= 1 && panel.top > height * 0.3, `${width}: the panel is no bottom sheet: ${JSON.stringify(panel)}`);
    } else {
      check(fig.right <= panel.left + 1, `${width}: the panel covers the figures (${fig.right} > ${panel.left})`);
    }
    await shot(`11-layout-${width}x${height}-panel`);
    await page.click('#panel-close');
    // The difference table (10 rows: power-on and power-off against steady): scrolled to
    // its last speeds, the row names stay in view and nothing leaves the card.
    await page.locator('#card-compare').scrollIntoViewIfNeeded();
    const table = await page.evaluate(() => {
      const wrap = document.getElementById('compare-table');
      wrap.scrollLeft = wrap.scrollWidth;
      const w = wrap.getBoundingClientRect();
      const names = [...wrap.querySelectorAll('tbody th.who')].map((th) => th.getBoundingClientRect());
      return { rows: wrap.querySelectorAll('tbody tr').length, inside: names.every((r) => r.left >= w.left - 1 && r.right <= w.right + 1), card: document.getElementById('card-compare').getBoundingClientRect().right, width: window.innerWidth };
    });
    check(table.rows >= 10 && table.inside && table.card <= table.width, `${width}: the difference table ${JSON.stringify(table)}`);
    await shot(`12-difference-table-${width}x${height}`);
    await page.evaluate(() => { document.getElementById('compare-table').scrollLeft = 0; });
    await clickLimitMarker();
    // A change of tab closes the panel.
    await page.click('#tab-analysis-button');
    check(!(await page.isVisible('#panel')), `${width}: the panel stays over another tab`);
    await page.click('.tabs button[data-tab="map"]');
  }
  await page.setViewportSize({ width: 1366, height: 768 });
});

await step('help: a How to read this panel per figure, tooltips for fold, range, x_N, S, K', async () => {
  const how = await page.evaluate(() => ['card-rho-delta', 'card-beta-rho', 'card-limits', 'card-handling', 'card-yaw', 'card-surface', 'card-compare'].map((id) => {
    const d = document.querySelector(`#${id} details.how`);
    return [id, d ? d.querySelector('p').textContent : ''];
  }));
  for (const [id, text] of how) {
    check(text.length > 200, `${id}: no How to read this paragraph`);
    check(/figs? 7\.\d\d/.test(text), `${id}: its paragraph names no figure of the chapter`);
  }
  check(/fold/.test(how[0][1]) && /physical grip/.test(how[0][1]), 'the ρ–δ paragraph says nothing of the fold or the physical grip');
  // Opening one shows it (and the figure stays drawn above it).
  await page.locator('#card-limits details.how summary').click();
  check(await page.isVisible('#card-limits details.how p'), 'the Limits paragraph does not open');
  await page.locator('#card-limits details.how summary').click();
  const tips = await page.$$eval('#card-limits abbr[title]', (a) => a.map((x) => [x.textContent, x.title]));
  check(tips.some(([t, title]) => t === 'fold' && /turning point/.test(title)) && tips.some(([t, title]) => t === 'range' && /lower bound/.test(title)), `fold/range tooltips ${JSON.stringify(tips)}`);
  const channels = await page.$$eval('#tele-channels label', (l) => Object.fromEntries(l.map((x) => [x.querySelector('input').value, x.title])));
  check(/J_z ṙ/.test(channels.x_n) && /velocity centre/.test(channels.velocity_center_x) && /acceleration centre/.test(channels.accel_center_x), `channel tooltips ${JSON.stringify(channels)}`);
  const line = await page.textContent('#tele-help');
  check(/xN/.test(line.replace(/\s/g, '')) && /S:/.test(line) && /K \(/.test(line), `telemetry help line ${line}`);
});

await step('the handling curves: colour bars beside the figure, clear of the axis titles', async () => {
  await page.locator('#card-handling').scrollIntoViewIfNeeded();
  await drawAll();
  const boxes = await page.evaluate(() => {
    const card = document.getElementById('card-handling');
    const rect = (el) => el.getBoundingClientRect().toJSON();
    return {
      bars: [...card.querySelectorAll('.cbar')].map(rect),
      titles: [...card.querySelectorAll('.g-ytitle, .g-y2title, .g-xtitle, .g-x2title')].map(rect),
      plots: [...card.querySelectorAll('.nsewdrag')].map(rect),
      card: rect(card),
    };
  });
  const overlap = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
  check(boxes.bars.length === 2, `handling colour bars: ${boxes.bars.length}`);
  for (const b of boxes.bars) {
    check(boxes.titles.length === 4 && !boxes.titles.some((t) => overlap(b, t)), `a colour bar covers an axis title: ${JSON.stringify(b)}`);
    check(!boxes.plots.some((p) => overlap(b, p)), `a colour bar covers a plot area: ${JSON.stringify(b)}`);
    check(b.right <= boxes.card.right + 1 && b.top >= boxes.card.top, 'a colour bar outside its card');
  }
  check(!overlap(boxes.bars[0], boxes.bars[1]), 'the two colour bars overlap');
});

/** In the page: the data each 2-D MAP figure draws (the y of its traces), by figure, as text. */
function mapSignature() {
  return page.evaluate(() => Object.fromEntries(['fig-rho-delta', 'fig-beta-rho', 'fig-limits', 'fig-handling', 'fig-yaw'].map((id) => {
    const el = document.getElementById(id);
    return [id, JSON.stringify((el.data || []).map((t) => Array.from(t.y || [])))];
  })));
}

/** In the page: what the Tyres tab's figures hold (traces with real data, their names, axis titles). */
function tyreFigures() {
  return page.evaluate(() => ['fig-tyre-fy', 'fig-tyre-fx', 'fig-tyre-ellipse', 'fig-tyre-mu'].map((id) => {
    const el = document.getElementById(id);
    const real = (a) => Array.isArray(a) && a.length > 1 && a.every((v) => typeof v === 'number' && Number.isFinite(v));
    const data = el.data || [];
    return {
      id,
      real: data.filter((t) => real(t.x) && real(t.y)).length,
      names: data.map((t) => t.name || ''),
      titles: el._fullLayout ? [el._fullLayout.xaxis.title.text, el._fullLayout.yaxis.title.text] : [],
    };
  }));
}

await step('tyres: a built-in tyre\'s curves, an uploaded .tir on the rear axle, a bad file\'s line, a MAP computed with the uploaded tyre', async () => {
  // What the MAP figures show before the tyre changes (they must show another MAP after).
  await drawAll();
  const before = await mapSignature();
  await page.setViewportSize({ width: 1600, height: 1000 });
  await page.click('#tab-tyres-button');
  await page.waitForFunction(() => document.body.dataset.tyres === 'ready');
  // A built-in tyre: the race slick, curves at 0.5, 1 and 1.5 × its FNOMIN.
  const slick = await page.evaluate(() => fetch('/v1/tires').then((r) => r.json()).then((l) => l.find((t) => t.id === 'race_slick')));
  await page.selectOption('#tyre-builtin', 'race_slick');
  await page.waitForFunction((fz) => document.body.dataset.tyres === 'ready' && document.getElementById('fig-tyre-fy').data?.[1]?.name.includes(String(fz)), slick.fnomin);
  let figs = await tyreFigures();
  for (const f of figs) {
    check(f.real >= 1, `${f.id} has no curve with data`);
    check(f.titles.length === 2 && f.titles.every((t) => /\(.+\)/.test(t)), `${f.id} axis titles lack units: ${f.titles}`);
  }
  const loads = [0.5, 1, 1.5].map((k) => String(Math.round(k * slick.fnomin)));
  check(figs[0].real === 3 && loads.every((fz, k) => figs[0].names[k].includes(`${fz} N`)), `F_y–α curves of ${slick.id}: ${figs[0].names}`);
  const how = await page.$$eval('#tab-tyres details.how p', (ps) => ps.map((p) => p.textContent.length));
  check(how.length === 4 && how.every((n) => n > 200), `How to read this of the tyre figures: ${how}`);
  await shot('13-tyres-builtin-1600x1000');

  // An uploaded file, put on the rear axle of the set-up being edited.
  const tir = await readFile('tyres/MagicFormula61_Parameters.tir', 'utf8');
  const fnomin = Number(/^FNOMIN\s*=\s*([\d.]+)/m.exec(tir)[1]);
  await page.setInputFiles('#tyre-file', { name: 'supplier-61.tir', mimeType: 'text/plain', buffer: Buffer.from(tir) });
  await page.waitForFunction(() => document.body.dataset.tyres === 'ready' && /supplier-61\.tir/.test(document.getElementById('tyre-status').textContent));
  figs = await tyreFigures();
  check(figs.every((f) => f.real >= 1) && figs[0].names[1].includes(`${Math.round(fnomin)} N`), `curves of the uploaded file: ${JSON.stringify(figs.map((f) => f.names))}`);
  await page.click('#tyre-use-rear');
  const rear = await page.evaluate(() => window.gripmap.state.entries[window.gripmap.state.active].setup.rear.tire);
  check(rear.model === 'magic_formula' && rear.tir === tir && rear.tir_id === undefined, `the rear tyre is ${JSON.stringify(rear).slice(0, 120)}`);
  const names = await page.$$eval('.tyre-name', (els) => els.map((e) => e.textContent));
  check(/^front: theoretical slip/.test(names[0]) && names[1].startsWith(`rear: supplier-61.tir (FITTYP 61, FNOMIN ${fnomin} N)`), `the form says the axles run ${names}`);
  check(/rear supplier-61\.tir/.test(await page.textContent('#tyre-axles')), `the tab says ${await page.textContent('#tyre-axles')}`);
  check((await page.isDisabled('input[name="rear.tire.friction"]')) && !(await page.isDisabled('input[name="rear.tire.pressure"]')) && (await page.isDisabled('input[name="front.tire.pressure"]')), 'friction and pressure inputs do not follow the tyre models');
  await shot('13-tyres-upload-1600x1000');

  // A file with a value that is not a number: the error names its line; the old curves go.
  expected = [/status of 422/];
  const lines = tir.split(/\r?\n/);
  const at = lines.findIndex((l) => /^PKY1\b/.test(l));
  lines[at] = lines[at].replace(/=\s*\S+/, '= fast');
  await page.setInputFiles('#tyre-file', { name: 'broken.tir', mimeType: 'text/plain', buffer: Buffer.from(lines.join('\n')) });
  await page.waitForFunction(() => document.body.dataset.tyres === 'error');
  const error = await page.textContent('#tyre-errors');
  check(new RegExp(`line ${at + 1}\\b.*PKY1`).test(error) && /broken\.tir/.test(error), `the bad file's error says: ${error}`);
  figs = await tyreFigures();
  check(figs.every((f) => f.real === 0) && (await page.isDisabled('#tyre-use-both')), 'the curves of the previous tyre stay beside the bad file\'s error');
  await shot('13-tyres-bad-file-1600x1000');
  expected = [];

  // The three sizes: nothing scrolls sideways.
  for (const [width, height] of [[1024, 768], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await page.selectOption('#tyre-builtin', 'race_slick');
    await page.waitForFunction(() => document.body.dataset.tyres === 'ready');
    // Plotly resizes the figures on the window's resize event, debounced: up to 3 s for
    // that (on a busy machine 300 ms were not always enough); an overflow stays.
    const overflowing = () => [document.documentElement, document.body, document.getElementById('figures')].filter((el) => el.scrollWidth > el.clientWidth).map((el) => `${el.id || el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`);
    let sideways = await page.evaluate(overflowing);
    for (let waited = 0; sideways.length && waited < 3000; waited += 100) {
      await page.waitForTimeout(100);
      sideways = await page.evaluate(overflowing);
    }
    const wide = await page.evaluate((w) => [...document.querySelectorAll('#tab-tyres *')].filter((el) => el.getBoundingClientRect().right > w + 1).slice(0, 5).map((el) => `${el.tagName}#${el.id}.${el.className?.baseVal ?? el.className} ${Math.round(el.getBoundingClientRect().right)}`), width);
    check(sideways.length === 0, `the Tyres tab at ${width}×${height} scrolls sideways: ${sideways.join(', ')} (${wide.join('; ')})`);
    await shot(`13-tyres-${width}x${height}`);
  }
  await page.setViewportSize({ width: 1366, height: 768 });

  // The rear pressure (kPa in the form, Pa in the set-up), then the MAP with the uploaded tyre.
  await page.click('.tabs button[data-tab="map"]');
  await setInput('input[name="rear.tire.pressure"]', 240);
  const pressure = await page.evaluate(() => window.gripmap.state.entries[window.gripmap.state.active].setup.rear.tire.pressure);
  check(pressure === 240000, `the rear pressure in the set-up: ${pressure}`);
  check((await compute()) === 'ready', `Compute with the uploaded tyre: ${await page.textContent('#status')}`);
  const used = await page.evaluate(() => {
    const s = window.gripmap.state;
    const e = window.gripmap.result.entries.find((x) => x.label === s.entries[s.active].label);
    const t = e.map.provenance.setup.rear.tire;
    return { tir: t.tir, sha: t.tir_sha256, pressure: t.pressure, front: e.map.provenance.setup.front.tire.model ?? 'theoretical_slip' };
  });
  check(used.tir === tir && /^[0-9a-f]{64}$/.test(used.sha || '') && used.pressure === 240000 && used.front === 'theoretical_slip', `the MAP was computed with ${JSON.stringify({ ...used, tir: used.tir?.slice(0, 40) })}`);
  const mapFigs = await figureSummary();
  for (const [id, f] of Object.entries(mapFigs)) check(f.withData > 0, `${id} has no trace with data after the MAP with the uploaded tyre`);
  const after = await mapSignature();
  const same = Object.keys(before).filter((id) => before[id] === after[id]);
  check(same.length === 0, `figures not redrawn with the uploaded tyre's MAP: ${same.join(', ')}`);
  await shot('13-map-with-uploaded-tyre');

  // The preset's tyres come back.
  await page.click('#tab-tyres-button');
  await page.click('#tyre-restore');
  const back = await page.$$eval('.tyre-name', (els) => els.map((e) => e.textContent));
  check(back.every((n) => /theoretical slip/.test(n)), `after "preset's tyres" the form says ${back}`);
  check(/back on both axles/.test(await page.textContent('#tyre-status')), `after "preset's tyres" the tab says ${await page.textContent('#tyre-status')}`);
  await page.click('.tabs button[data-tab="map"]');
});

/** In the page: what the YMD figure holds. */
function ymdFigure() {
  return page.evaluate(() => {
    const el = document.getElementById('fig-ymd');
    const data = el.data || [];
    const real = (a) => Array.isArray(a) && a.length > 0 && a.every((v) => typeof v === 'number' && Number.isFinite(v));
    return {
      traces: data.map((t) => ({ name: t.name, group: t.legendgroup || null, color: t.line?.color, n: (t.x || []).length, real: real(t.x) && real(t.y), y: Array.from(t.y || []), x: Array.from(t.x || []), text: Array.from(t.text || []) })),
      xtitle: el._fullLayout?.xaxis.title.text,
      ytitle: el._fullLayout?.yaxis.title.text,
      ticks: el._fullLayout?.xaxis.ticktext || null,
    };
  });
}

await step('ymd: the yaw moment diagram of the selected set-up, its trim points and key figures, g, hover, bad input, three sizes', async () => {
  await page.setViewportSize({ width: 1600, height: 1000 });
  // ã_y in m/s² (an earlier step left g on).
  await page.click('.seg[data-unit="acc"] button[data-value="ms2"]');
  await page.click('#tab-ymd-button');
  await page.waitForFunction(() => document.body.dataset.ymd === 'ready');
  const direct = await page.evaluate(async () => {
    const s = window.gripmap.state;
    const e = s.entries[s.active];
    const body = { setup: e.setup, u: 40, beta_deg: { from: -8, to: 8, step: 1 }, steer_deg: { from: -10, to: 10, step: 1 }, longitudinal_acceleration: e.ax };
    return fetch('/v1/ymd', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) }).then((r) => r.json());
  });
  let fig = await ymdFigure();
  const beta = fig.traces.filter((t) => t.group === 'beta');
  const delta = fig.traces.filter((t) => t.group === 'delta');
  const trim = fig.traces.find((t) => t.name === 'trim (N = 0)');
  check(beta.length === direct.constant_beta.length && delta.length === direct.constant_steer.length, `YMD lines: ${beta.length} β, ${delta.length} δ against ${direct.constant_beta.length}, ${direct.constant_steer.length}`);
  check(beta.every((t) => t.real && t.n === 21) && delta.every((t) => t.real && t.n === 17), 'a YMD line without its points');
  // Two colour families: blues for β, oranges for δ.
  check(beta.every((t) => /^hsl\(212,/.test(t.color)) && delta.every((t) => /^hsl\(24,/.test(t.color)), `YMD colours: ${beta[0].color}, ${delta[0].color}`);
  // The drawn C_N are the server's, the trim points on C_N = 0 at the server's ã_y.
  check(JSON.stringify(beta[8].y) === JSON.stringify(direct.constant_beta[8].points.cn), 'the β = 0 line is not the server\'s');
  const trims = [...direct.trim.ay].sort((a, b) => a - b);
  check(trim && trim.y.every((y) => y === 0) && JSON.stringify([...trim.x].sort((a, b) => a - b)) === JSON.stringify(trims), `trim points drawn: ${trim && trim.x.length} against ${trims.length}`);
  check(/\(m\/s²\)/.test(fig.xtitle) && /C<sub>N<\/sub>/.test(fig.ytitle), `YMD axes: ${fig.xtitle} | ${fig.ytitle}`);
  const table = await page.textContent('#ymd-table');
  const limit = direct.max_trim_ay.ay.toFixed(2);
  check(table.includes(limit) && /∂N\/∂β/.test(table) && /∂N\/∂δ/.test(table), `YMD key figures: ${table}`);
  // Hover: β, δ, ã_y and N of the point.
  const box = await page.locator('#fig-ymd .nsewdrag').first().boundingBox();
  const point = await page.evaluate(() => {
    const el = document.getElementById('fig-ymd');
    const t = el.data[8];
    const k = 15;
    const xa = el._fullLayout.xaxis;
    const ya = el._fullLayout.yaxis;
    return { x: xa.l2p(t.x[k]), y: ya.l2p(t.y[k]), beta: t.customdata[k][0], delta: t.customdata[k][1] };
  });
  await page.mouse.move(box.x + point.x, box.y + point.y);
  await page.waitForSelector('#fig-ymd .hoverlayer .hovertext', { timeout: 5000 });
  const hover = await page.textContent('#fig-ymd .hoverlayer');
  check(/β = /.test(hover) && /δ = /.test(hover) && /ã/.test(hover) && /N = .*N m/.test(hover), `YMD hover says: ${hover}`);
  await shot('14-ymd-1600x1000');

  // In g: the same data, the axis and the table in g.
  await page.click('.seg[data-unit="acc"] button[data-value="g"]');
  await page.waitForFunction(() => /\(g\)/.test(document.getElementById('fig-ymd')._fullLayout?.xaxis.title.text || ''));
  fig = await ymdFigure();
  check(JSON.stringify(fig.traces[8].x) === JSON.stringify(beta[8].x), 'the YMD data changed with the units');
  check((await page.textContent('#ymd-table')).includes((direct.max_trim_ay.ay / 9.81).toFixed(3)), `the YMD table in g: ${await page.textContent('#ymd-table')}`);
  await page.click('.seg[data-unit="acc"] button[data-value="ms2"]');

  // A bad grid: the field is named at its input, the figure stays.
  expected = [/status of 422/];
  await page.fill('#ymd-beta-to', '-9');
  await page.click('#ymd-compute');
  await page.waitForFunction(() => document.body.dataset.ymd === 'error');
  const marked = await page.$eval('#ymd-beta-to', (el) => el.closest('.inline-field').classList.contains('has-error'));
  check(/beta_deg\.to/.test(await page.textContent('#ymd-errors')) && marked, 'the YMD error does not name beta_deg.to at its input');
  expected = [];
  await page.fill('#ymd-beta-to', '8');
  await page.click('#ymd-compute');
  await page.waitForFunction(() => document.body.dataset.ymd === 'ready');

  for (const [width, height] of [[1024, 768], [390, 844]]) {
    await page.setViewportSize({ width, height });
    const overflowing = () => [document.documentElement, document.body, document.getElementById('figures')].filter((el) => el.scrollWidth > el.clientWidth).map((el) => `${el.id || el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`);
    let sideways = await page.evaluate(overflowing);
    for (let waited = 0; sideways.length && waited < 3000; waited += 100) {
      await page.waitForTimeout(100);
      sideways = await page.evaluate(overflowing);
    }
    check(sideways.length === 0, `the YMD tab at ${width}×${height} scrolls sideways: ${sideways.join(', ')}`);
    await shot(`14-ymd-${width}x${height}`);
  }
  await page.setViewportSize({ width: 1366, height: 768 });
  await page.click('.tabs button[data-tab="map"]');
});

/** In a page: what the What to change figures hold. */
function changeFigures(p) {
  return p.evaluate(() => {
    const fig = (id) => {
      const el = document.getElementById(id);
      return {
        traces: (el.data || []).map((t) => ({ role: t.meta?.role, meta: t.meta || null, x: Array.from(t.x || []), y: Array.from(t.y || []), customdata: t.customdata ? Array.from(t.customdata) : [] })),
        xtitle: el._fullLayout?.xaxis?.title?.text || '',
        ytitle: el._fullLayout?.yaxis?.title?.text || '',
      };
    };
    return { tornado: fig('fig-change-tornado'), effect: fig('fig-change-effect'), sweep: fig('fig-change-sweep') };
  });
}

await step('what to change: the tornado of formula\'s elasticities sorted, more front downforce raises the fast limit, yaw inertia exactly 0, the table\'s CSV, a one-field sweep through the tornado\'s limits, two fields with combinations refused, cancel, units, three sizes', async () => {
  const ctx = await newContext({ viewport: { width: 1600, height: 1000 }, acceptDownloads: true });
  const p = await ctx.newPage();
  p.setDefaultTimeout(STEP_TIMEOUT);
  const mine = [];
  p.on('console', (m) => m.type() === 'error' && !/status of 422/.test(m.text()) && mine.push(`console error: ${m.text()}`));
  p.on('pageerror', (e) => mine.push(`page error: ${e.message}`));
  p.on('requestfailed', (r) => !/ERR_ABORTED/.test(r.failure()?.errorText || '') && mine.push(`request failed: ${r.url()}`));
  const requests = () => p.evaluate(() => performance.getEntriesByType('resource').filter((e) => /\/v1\/(sensitivity|sweep|map)/.test(e.name)).length);
  await p.goto(`${BASE}/`);
  await p.waitForFunction(() => document.body.dataset.status === 'ready');
  await p.click('#tab-change-button');
  await p.waitForFunction(() => document.body.dataset.change === 'ready');
  check(/^Done in \d+\.\d+ s: \d+ fields at 31 speeds/.test(await p.textContent('#change-status')), `status: ${await p.textContent('#change-status')}`);
  // The same request straight to the server: the MAP's speeds and steer range, every default field.
  const body = await p.evaluate(() => window.gripmap.change.body);
  check(body.speeds.length === 31 && body.steer_deg.to === 15 && !body.fields, `the tab's request ${JSON.stringify({ ...body, setup: undefined })}`);
  const direct = await p.evaluate((b) => fetch('/v1/sensitivity', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(b) }).then((r) => r.json()), body);
  const k = direct.limits.length - 1; // 80 m/s
  await p.selectOption('#change-speed', String(k));
  await p.waitForFunction(() => /80\.0 m\/s/.test(document.getElementById('change-limit').textContent));
  let figs = await changeFigures(p);
  const bar = figs.tornado.traces[0];
  const withD = direct.fields.filter((f) => f.d_limit_ay[k] != null);
  check(figs.tornado.traces.length === 1 && bar.role === 'tornado' && bar.x.length === withD.length, `tornado: ${bar?.x.length} bars for ${withD.length} fields with a derivative`);
  check(JSON.stringify([...bar.meta.paths].sort()) === JSON.stringify(withD.map((f) => f.path).sort()), 'the tornado\'s fields are not the answer\'s');
  check(bar.x.every((x, j) => j === 0 || Math.abs(x) <= Math.abs(bar.x[j - 1])), `the tornado is not sorted by size: ${bar.x.slice(0, 6)}`);
  bar.meta.paths.forEach((path, j) => check(bar.x[j] === direct.fields.find((f) => f.path === path).elasticity[k], `${path}: bar ${bar.x[j]}`));
  // Known signs: more front downforce raises formula's limit at high speed; yaw inertia cannot change a steady state.
  const front = direct.fields.find((f) => f.path === 'aero.front_downforce_area');
  check(front.elasticity[k] > 0.1 && bar.x[bar.meta.paths.indexOf('aero.front_downforce_area')] === front.elasticity[k], `front downforce elasticity at 80 m/s: ${front.elasticity[k]}`);
  const yaw = direct.fields.find((f) => f.path === 'yaw_inertia');
  check(yaw.d_limit_ay.every((d) => d === 0) && bar.x[bar.meta.paths.indexOf('yaw_inertia')] === 0, `yaw inertia: ${yaw.d_limit_ay}`);
  check(await p.$eval('#change-limit', (el) => el.dataset.kind) === direct.limits[k].kind && (await p.textContent('#change-limit')).includes(direct.limits[k].ay.toFixed(2)), `the limit's words: ${await p.textContent('#change-limit')}`);
  // The hover of the largest bar: the form's words, path, value with its unit, d_limit_ay and +1 %.
  const target = await p.evaluate(() => {
    const el = document.getElementById('fig-change-tornado');
    const fl = el._fullLayout;
    const box = el.querySelector('.nsewdrag').getBoundingClientRect();
    return { x: box.left + fl.xaxis.l2p(el.data[0].x[0] / 2), y: box.top + fl.yaxis.l2p(0) };
  });
  await p.mouse.move(target.x - 3, target.y - 3);
  await p.mouse.move(target.x, target.y);
  await p.waitForSelector('#fig-change-tornado .hoverlayer .hovertext', { timeout: 5000 });
  const hover = await p.textContent('#fig-change-tornado .hoverlayer');
  check(hover.includes(bar.meta.paths[0]) && /elasticity/.test(hover) && /m\/s² per/.test(hover) && /\+1 %/.test(hover), `tornado hover: ${hover}`);
  // The field across speeds.
  check(figs.effect.traces[0]?.x.length === 31 && /m\/s²/.test(figs.effect.ytitle), `effect figure: ${figs.effect.ytitle}`);
  // The table: every field at this speed; its CSV with a units row.
  const rows = await p.$$eval('#change-table tbody tr', (trs) => trs.map((tr) => tr.dataset.path));
  check(rows.length === direct.fields.length && rows[0] === bar.meta.paths[0], `table: ${rows.length} rows, first ${rows[0]}`);
  const [csv] = await Promise.all([p.waitForEvent('download'), p.click('#change-csv')]);
  const lines = (await readFile(await csv.path(), 'utf8')).trim().split('\n');
  check(lines[0] === 'field,path,u,limit_ay,limit_kind,value,unit,d_limit_ay,d_limit_ay_per,elasticity,one_percent' && lines[1].startsWith('unit,,m/s,m/s²,'), `CSV head: ${lines.slice(0, 2).join(' | ')}`);
  check(lines.length === 2 + direct.fields.length, `CSV has ${lines.length} lines`);
  const csvFront = lines.find((l) => l.split(',')[1] === 'aero.front_downforce_area').split(',');
  check(csvFront[2] === '80' && Number(csvFront[9]) === front.elasticity[k], `CSV row ${csvFront}`);
  await p.screenshot({ path: join(ARTIFACTS, '15-change-1600x1000.png') });

  // A sweep of front downforce: a line per speed, through the tornado's limits at the set-up's own value.
  await p.selectOption('#change-f1', 'aero.front_downforce_area');
  await p.click('#change-sweep');
  await p.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.changeSweep));
  check(/^Done in \d+\.\d+ s: 11 combinations × 31 speeds/.test(await p.textContent('#change-sweep-status')), `sweep status: ${await p.textContent('#change-sweep-status')}`);
  figs = await changeFigures(p);
  const speedLines = figs.sweep.traces.filter((t) => t.role === 'sweep_speed');
  check(speedLines.length === direct.limits.length, `${speedLines.length} sweep lines for ${direct.limits.length} speeds`);
  for (const [j, l] of speedLines.entries()) {
    const at = l.x.findIndex((x) => Math.abs(x - front.value) <= 1e-9 * front.value);
    const want = direct.limits[j].ay;
    check(at >= 0 && l.meta.u === direct.limits[j].u && Math.abs(l.y[at] - want) <= 1e-6 * Math.abs(want), `${l.meta.u} m/s: the sweep gives ${l.y[at]} at ${front.value} m², the tornado's limit is ${want}`);
  }
  await p.locator('#fig-change-sweep').scrollIntoViewIfNeeded();
  await p.screenshot({ path: join(ARTIFACTS, '15-change-sweep-1600x1000.png') });

  // Units: km/h and g redraw what is there, no request; the data stay SI.
  const before = await requests();
  await p.click('.seg[data-unit="acc"] button[data-value="g"]');
  await p.click('.seg[data-unit="speed"] button[data-value="kmh"]');
  await p.waitForFunction(() => /\(g\)/.test(document.getElementById('fig-change-effect')._fullLayout?.yaxis.title.text || '') && /km\/h/.test(document.getElementById('fig-change-effect')._fullLayout?.xaxis.title.text || ''));
  const inG = await changeFigures(p);
  check(JSON.stringify(inG.tornado.traces[0].x) === JSON.stringify(bar.x) && JSON.stringify(inG.sweep.traces[0].y) === JSON.stringify(speedLines[0].y), 'the data changed with the units');
  check(/g per/.test(inG.tornado.traces[0].customdata[0][3]) && /\(g\)/.test(inG.sweep.ytitle), `in g: ${inG.tornado.traces[0].customdata[0][3]} | ${inG.sweep.ytitle}`);
  check((await p.textContent('#change-speed option:checked')).trim() === '288 km/h' && /\+1 % \(g\)/.test(await p.textContent('#change-table thead')), `in km/h and g: ${await p.textContent('#change-speed option:checked')}`);
  check(await requests() === before, 'a unit toggle recomputed');
  await p.screenshot({ path: join(ARTIFACTS, '15-change-g-kmh-1600x1000.png') });
  await p.click('.seg[data-unit="acc"] button[data-value="ms2"]');
  await p.click('.seg[data-unit="speed"] button[data-value="ms"]');

  // Two fields, one value of the second beyond its bounds: said at the field, those combinations listed with their errors.
  await p.selectOption('#change-f2', 'cg_height');
  await p.fill('#change-v2', '250, 280, 2500');
  await p.click('#change-sweep');
  await p.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.changeSweep) && !/Sweeping/.test(document.getElementById('change-sweep-status').textContent));
  const note = await p.textContent('[data-field="fields[1].values"] .field-note');
  check(/Centre of mass height must be 50–2000 mm \(got 2500 mm\): 1 of 3 values/.test(note), `the note at field 2: ${note}`);
  figs = await changeFigures(p);
  const carpet = figs.sweep.traces.filter((t) => t.role === 'sweep_carpet');
  const failed = figs.sweep.traces.find((t) => t.role === 'failed');
  const listed = await p.$$eval('#change-sweep-errors li', (lis) => lis.map((li) => li.textContent));
  check(carpet.length === 2 && failed?.meta.n === 11 && listed.length === 11 && listed.every((t) => /not computed: Centre of mass height must be 50–2000 mm \(got 2500 mm\)/.test(t)), `carpet ${carpet.length}, failed ${failed?.meta.n}, listed ${listed[0]}`);
  await p.selectOption('#change-mode', 'markers');
  figs = await changeFigures(p);
  check(figs.sweep.traces.some((t) => t.role === 'sweep_markers' && t.x.length === 22), 'no markers coloured by the limit');
  await p.screenshot({ path: join(ARTIFACTS, '15-change-two-fields-1600x1000.png') });

  // Bad input at its field, in the form's words; nothing sent.
  const sent = await requests();
  await p.fill('#change-v1', 'abc');
  await p.click('#change-sweep');
  check(/Front downforce area S·Cz: write from:to:step/.test(await p.textContent('[data-field="fields[0].values"] .field-error')) && await requests() === sent, 'the unreadable values are not shown at their field');
  await p.fill('#change-speeds', '80:20:2');
  await p.click('#change-compute');
  check(/Speeds: write from:to:step with to ≥ from/.test(await p.textContent('[data-field="speeds"] .field-error')) && await requests() === sent, 'the unreadable speeds are not shown at their field');
  await p.fill('#change-speeds', '');
  // Cancel: a sweep of 20 × 30 values at 31 speeds, stopped.
  await p.fill('#change-v1', '0.5:2.4:0.1');
  await p.fill('#change-v2', '200:490:10');
  await p.click('#change-sweep');
  await p.waitForFunction(() => /Sweeping/.test(document.getElementById('change-sweep-status').textContent));
  await p.click('#change-sweep-cancel');
  await p.waitForFunction(() => document.body.dataset.changeSweep === 'cancelled');
  check(await p.isDisabled('#change-sweep-cancel'), 'Cancel stays enabled after cancelling');

  for (const [width, height] of [[1600, 1000], [1024, 768], [390, 844]]) {
    await p.setViewportSize({ width, height });
    await p.waitForTimeout(500);
    const overflowing = () => [document.documentElement, document.body, document.getElementById('figures')].filter((el) => el.scrollWidth > el.clientWidth).map((el) => `${el.id || el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`);
    let sideways = await p.evaluate(overflowing);
    for (let waited = 0; sideways.length && waited < 3000; waited += 100) {
      await p.waitForTimeout(100);
      sideways = await p.evaluate(overflowing);
    }
    check(sideways.length === 0, `the What to change tab at ${width}×${height} scrolls sideways: ${sideways.join(', ')}`);
    await p.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
    await p.screenshot({ path: join(ARTIFACTS, `15-change-top-${width}x${height}.png`) });
    await p.locator('#change-sweep-form').scrollIntoViewIfNeeded();
    await p.screenshot({ path: join(ARTIFACTS, `15-change-sweep-${width}x${height}.png`) });
  }
  check(mine.length === 0, mine.join('\n'));
  await ctx.close();
});

/** In the page: what the Manoeuvre tab's four figures hold. */
function manoeuvreFigures() {
  return page.evaluate(() => {
    const real = (a) => Array.isArray(a) && a.length > 0 && a.some((v) => typeof v === 'number' && Number.isFinite(v));
    const fig = (id) => {
      const el = document.getElementById(id);
      const fl = el._fullLayout || {};
      return {
        traces: (el.data || []).map((t) => ({ role: t.meta?.role || null, of: t.meta?.of || t.meta?.channel || null, u: t.meta?.u ?? null, n: (t.x || []).length, real: real(t.x) && real(t.y), x: Array.from(t.x || []), y: Array.from(t.y || []) })),
        titles: Object.keys(fl).filter((k) => /^[xy]axis\d*$/.test(k)).map((k) => fl[k].title?.text || ''),
        xtype: fl.xaxis?.type,
        drawn: Boolean(el.querySelector('.main-svg')),
        bars: (el.colorBars || []).map((b) => b.title),
      };
    };
    return { time: fig('fig-man-time'), map: fig('fig-man-map'), xy: fig('fig-man-xy'), bode: fig('fig-man-bode') };
  });
}

/** Clicks Run of the Manoeuvre tab; answers the tab's state once it has run (or refused). */
async function runManoeuvre() {
  await page.evaluate(() => { document.body.dataset.manoeuvre = 'clicked'; });
  await page.click('#man-run');
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.manoeuvre));
  return page.evaluate(() => document.body.dataset.manoeuvre);
}

const simulateRequests = () => page.evaluate(() => performance.getEntriesByType('resource').filter((e) => /\/v1\/simulate/.test(e.name)).length);

/** The elements that scroll sideways (none, on a good layout). */
function sidewaysNow() {
  return page.evaluate(() => [document.documentElement, document.body, document.getElementById('figures')].filter((el) => el.scrollWidth > el.clientWidth).map((el) => `${el.id || el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`));
}

/** Screenshots of the tab shown at the three sizes (figures scrolled to `scrollTo`), checking nothing scrolls sideways. */
async function threeSizes(name, scrollTo = null) {
  for (const [width, height] of [[1600, 1000], [1024, 768], [390, 844]]) {
    await page.setViewportSize({ width, height });
    let sideways = await sidewaysNow();
    for (let waited = 0; sideways.length && waited < 3000; waited += 100) {
      await page.waitForTimeout(100);
      sideways = await sidewaysNow();
    }
    check(sideways.length === 0, `${name} at ${width}×${height} scrolls sideways: ${sideways.join(', ')}`);
    await page.waitForTimeout(300); // Plotly resizes on the window's resize event
    if (scrollTo) await page.locator(scrollTo).scrollIntoViewIfNeeded();
    await shot(`${name}-${width}x${height}`);
  }
  await page.setViewportSize({ width: 1366, height: 768 });
}

await tabStep('manoeuvre: a ramp, step, sine steer and power-on exit of the selected set-up; time histories, trajectory, the path over the ρ–δ MAP from its steady state, Bode; units redraw, bad input at its field, three sizes', async () => {
  await page.setViewportSize({ width: 1600, height: 1000 });
  await page.click('.seg[data-unit="speed"] button[data-value="ms"]');
  await page.click('.seg[data-unit="acc"] button[data-value="ms2"]');
  await page.click('#tab-manoeuvre-button');
  // Shown the first time, it runs the default manoeuvre: a ramp from 1° to 2° over 10 s at 40 m/s.
  await page.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.manoeuvre));
  check((await page.evaluate(() => document.body.dataset.manoeuvre)) === 'ready', `the first run: ${await page.textContent('#man-status')} ${await page.textContent('#man-errors')}`);
  const direct = await page.evaluate(async () => {
    const s = window.gripmap.state;
    const e = s.entries[s.active];
    const body = { setup: e.setup, longitudinal_acceleration: e.ax, initial: { u: 40, delta_deg: 1 }, manoeuvre: { type: 'ramp_steer', to_deg: 2, ramp_s: 10 }, duration_s: 10, output_step_s: 0.02 };
    return fetch('/v1/simulate', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) }).then((r) => r.json());
  });
  const n = direct.series.t.length;
  check(n === 501, `the ramp has ${n} samples`);
  let figs = await manoeuvreFigures();
  // Time histories: δ_v, r, β, a_y, u against t, the server's numbers.
  const series = Object.fromEntries(figs.time.traces.filter((t) => t.role === 'series').map((t) => [t.of, t]));
  for (const key of ['steering_wheel_deg', 'r', 'beta_deg', 'ay', 'u']) check(series[key] && series[key].real && series[key].n === n, `time history ${key}: ${JSON.stringify(series[key] && { n: series[key].n, real: series[key].real })}`);
  check(JSON.stringify(series.r.y) === JSON.stringify(direct.series.r) && JSON.stringify(series.steering_wheel_deg.y) === JSON.stringify(direct.series.steering_wheel_deg), 'the time histories are not the server\'s');
  check(figs.time.titles.some((t) => /^t \(s\)/.test(t)) && figs.time.titles.some((t) => /u \(m\/s\)/.test(t)) && figs.time.titles.some((t) => /\(m\/s²\)/.test(t)), `time history axes: ${figs.time.titles}`);
  // The trajectory, X and Y to the same scale.
  const trajectory = figs.xy.traces.find((t) => t.role === 'trajectory');
  check(trajectory && trajectory.real && trajectory.n === n && JSON.stringify(trajectory.y) === JSON.stringify(direct.trajectory.y), 'the trajectory is not the server\'s');
  check(await page.evaluate(() => document.getElementById('fig-man-xy')._fullLayout.yaxis.scaleanchor === 'x'), 'the trajectory axes are not to the same scale');
  // The path over the ρ–δ MAP of the set-up around the starting speed, coloured by time.
  const path = figs.map.traces.find((t) => t.role === 'path');
  const lines = figs.map.traces.filter((t) => t.role === 'constant_speed');
  check(path && path.n === n && JSON.stringify(path.x) === JSON.stringify(direct.series.delta_deg) && JSON.stringify(path.y) === JSON.stringify(direct.series.rho), 'the path on the MAP is not the manoeuvre\'s (δ, ρ)');
  check(JSON.stringify([...new Set(lines.map((t) => t.u))].sort((a, b) => a - b)) === '[30,35,40,45,50]', `MAP lines at ${lines.map((t) => t.u)}`);
  check(JSON.stringify(figs.map.bars) === JSON.stringify(['t (s)', 'u (m/s)']), `the MAP's colour bars: ${figs.map.bars}`);
  // It starts at the initial steady state: ρ at t = 0 on the MAP's line at u0, at δ0.
  const line = lines.find((t) => t.u === 40);
  const at = (xs, ys, x) => {
    for (let k = 1; k < xs.length; k++) if (xs[k - 1] <= x && x <= xs[k]) return ys[k - 1] + ((x - xs[k - 1]) / (xs[k] - xs[k - 1])) * (ys[k] - ys[k - 1]);
    return null;
  };
  const rhoLine = at(line.x, line.y, path.x[0]);
  check(path.x[0] === 1 && rhoLine != null && Math.abs(path.y[0] - rhoLine) <= 1e-4 * Math.abs(rhoLine), `ρ(0) = ${path.y[0]}, the MAP's line at u0, δ0: ${rhoLine}`);
  // A slow ramp ends a little below the steady state at its end steer (the car lags).
  const rhoEnd = at(line.x, line.y, path.x[n - 1]);
  check(rhoEnd == null || (path.y[n - 1] < rhoEnd && path.y[n - 1] > 0.95 * rhoEnd), `ρ at the end ${path.y[n - 1]}, the line at u0 ${rhoEnd}`);
  // The Bode plot: gain and phase of r, a_y and β per rad of steering wheel, log frequency.
  const gains = figs.bode.traces.filter((t) => t.role === 'gain');
  const phases = figs.bode.traces.filter((t) => t.role === 'phase');
  check(gains.length === 3 && phases.length === 3 && [...gains, ...phases].every((t) => t.real && t.n === 61) && figs.bode.xtype === 'log', `Bode: ${JSON.stringify(figs.bode.traces.map((t) => [t.role, t.of, t.n]))}, x ${figs.bode.xtype}`);
  check(['fig-man-time', 'fig-man-map', 'fig-man-xy', 'fig-man-bode'].every((id, k) => Object.values(figs)[k].drawn), 'a Manoeuvre figure is not drawn');
  const status = await page.textContent('#man-status');
  check(/^Done in \d+\.\d\d s \(click to the last figure drawn\): 501 samples/.test(status), `status says: ${status}`);
  // Each figure has its How to read this.
  const how = await page.$$eval('#tab-manoeuvre details.how p', (ps) => ps.map((p) => p.textContent.length));
  check(how.length === 4 && how.every((l) => l > 200), `How to read this paragraphs: ${how}`);
  await shot('15-manoeuvre-ramp-1600x1000');

  // A step steer, a sine steer from straight running (the MAP's lines mirrored), a power-on exit.
  await page.selectOption('#man-type', 'step_steer');
  check((await runManoeuvre()) === 'ready', `step steer: ${await page.textContent('#man-status')}`);
  figs = await manoeuvreFigures();
  let steer = figs.map.traces.find((t) => t.role === 'path').x;
  check(Math.abs(Math.max(...steer) - 1.5) < 1e-9 && steer[0] === 1, `the step's steer runs ${steer[0]} to ${Math.max(...steer)}`);
  await page.selectOption('#man-type', 'sine_steer');
  await setInput('#man-delta0', 0);
  check((await runManoeuvre()) === 'ready', `sine steer: ${await page.textContent('#man-status')}`);
  figs = await manoeuvreFigures();
  steer = figs.map.traces.find((t) => t.role === 'path').x;
  check(Math.min(...steer) < -0.49 && Math.max(...steer) > 0.49, `the sine's steer runs ${Math.min(...steer)} to ${Math.max(...steer)}`);
  check(figs.map.traces.some((t) => t.role === 'constant_speed' && t.x.some((x) => x < 0)), 'no mirrored MAP line for the negative steer');
  await shot('15-manoeuvre-sine-1600x1000');
  await page.selectOption('#man-type', 'power_on');
  await setInput('#man-delta0', 1);
  check((await runManoeuvre()) === 'ready', `power-on exit: ${await page.textContent('#man-status')}`);
  figs = await manoeuvreFigures();
  const u = figs.time.traces.find((t) => t.of === 'u').y;
  check(u[u.length - 1] > u[0] + 0.5, `on the power the car speeds up: u ${u[0]} → ${u[u.length - 1]}`);
  await shot('15-manoeuvre-power-on-1600x1000');

  // Units: km/h and g redraw the same data, without running again; the speed typed keeps its meaning.
  const before = await simulateRequests();
  const pathBefore = JSON.stringify(figs.map.traces.find((t) => t.role === 'path'));
  await page.click('.seg[data-unit="speed"] button[data-value="kmh"]');
  await page.click('.seg[data-unit="acc"] button[data-value="g"]');
  await page.waitForFunction(() => {
    const fl = document.getElementById('fig-man-time')._fullLayout;
    const bode = document.getElementById('fig-man-bode')._fullLayout;
    return Object.keys(fl).some((k) => /km\/h/.test(fl[k]?.title?.text || '')) && Object.keys(bode).some((k) => /g\/rad/.test(bode[k]?.title?.text || ''));
  });
  figs = await manoeuvreFigures();
  check(JSON.stringify(figs.map.traces.find((t) => t.role === 'path')) === pathBefore, 'the path\'s data changed with the units');
  check(JSON.stringify(figs.map.bars) === JSON.stringify(['t (s)', 'u (km/h)']), `the MAP's speed bar in km/h: ${figs.map.bars}`);
  check((await simulateRequests()) === before, 'a change of units ran the manoeuvre again');
  check((await page.inputValue('#man-u')) === '144' && /km\/h/.test(await page.textContent('.inline-field[data-input="man-u"] label')), `the initial speed in km/h: ${await page.inputValue('#man-u')}`);
  await shot('15-manoeuvre-kmh-g-1600x1000');
  await page.click('.seg[data-unit="speed"] button[data-value="ms"]');
  await page.click('.seg[data-unit="acc"] button[data-value="ms2"]');

  // Bad input: refused at its field in the form's words (the served bounds), nothing run.
  await page.selectOption('#man-type', 'ramp_steer');
  await setInput('#man-ramp', 0.001);
  const field = page.locator('.inline-field[data-input="man-ramp"]');
  check(/has-error/.test(await field.getAttribute('class')), 'the ramp time is not marked');
  const words = await field.locator('.field-error').textContent();
  check(words === 'Ramp time must be 0.01–3600 s (got 0.001 s)', `the ramp time's error says: ${words}`);
  check((await runManoeuvre()) === 'error' && (await simulateRequests()) === before, 'a ramp of 0.001 s was run');
  check(/^Not run: Ramp time must be/.test(await page.textContent('#man-status')), `status says: ${await page.textContent('#man-status')}`);
  await setInput('#man-ramp', 10);
  // A rule only the server knows (at most 100 000 samples): its 422 at the field, in its words.
  expected = [/status of 422/];
  await setInput('#man-duration', 20);
  await setInput('#man-dt', 0.0001);
  check((await runManoeuvre()) === 'error', 'a run of 200 001 samples was not refused');
  const dt = await page.locator('.inline-field[data-input="man-dt"] .field-error').textContent();
  check(/^Output step: gives 200001 output samples/.test(dt), `the output step's error says: ${dt}`);
  check((await page.evaluate(() => (document.getElementById('fig-man-map').data || []).length)) === 0, 'the figures of the run before stay after a refused run');
  await shot('15-manoeuvre-bad-input');
  expected = [];
  await setInput('#man-duration', 10);
  await setInput('#man-dt', 0.02);
  check((await runManoeuvre()) === 'ready', `after fixing the inputs: ${await page.textContent('#man-status')}`);
  check((await page.$$('#tab-manoeuvre .inline-field.has-error')).length === 0, 'an error stays after the inputs were fixed');

  await page.locator('#figures').evaluate((el) => el.scrollTo(0, 0));
  await threeSizes('15-manoeuvre');
  await threeSizes('15-manoeuvre-bode', '#fig-man-bode');
  await page.click('.tabs button[data-tab="map"]');
});

await step('stability: gp2\'s unstable parts dashed, its loss points marked, the panel\'s eigenvalues and gradients', async () => {
  const ctx = await newContext({ viewport: { width: 1600, height: 1000 } });
  const p = await ctx.newPage();
  p.setDefaultTimeout(STEP_TIMEOUT);
  p.on('console', (m) => m.type() === 'error' && problems.push(`console error (stability): ${m.text()}`));
  p.on('pageerror', (e) => problems.push(`page error (stability): ${e.message}`));
  await p.goto(`${BASE}/`);
  await p.waitForFunction(() => document.body.dataset.status === 'ready');
  await p.selectOption('#preset', 'gp2');
  await p.evaluate(() => { document.body.dataset.status = 'clicked'; });
  await p.click('#compute');
  await p.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.status));
  await p.evaluate(() => window.gripmap.view.drawAll());
  const lines = await p.evaluate(() => window.gripmap.result.entries[0].map.lines.constant_speed.map((l) => ({ u: l.u, loss: l.stability_loss, unstable: l.points.stable.includes(false), delta: l.points.delta_deg, stable: l.points.stable })));
  const withLoss = lines.filter((l) => l.loss);
  const unstable = lines.filter((l) => l.unstable);
  check(withLoss.length > 0 && unstable.length > 0, `gp2 has no line that loses stability: the test needs one (${withLoss.length}, ${unstable.length})`);
  const figs = await p.evaluate(() => Object.fromEntries(['fig-rho-delta', 'fig-beta-rho', 'fig-handling', 'fig-yaw'].map((id) => [id, (document.getElementById(id).data || []).map((t) => ({
    role: t.meta?.role, of: t.meta?.of, u: t.meta?.u, dash: t.line?.dash, opacity: t.opacity, x: Array.from(t.x || []), y: Array.from(t.y || []),
    kinds: (t.customdata || []).map((c) => (c ? c[6] : null)), hover: t.hovertemplate || '',
  }))])));
  for (const [id, traces] of Object.entries(figs)) {
    const dashed = traces.filter((t) => t.role === 'unstable' && t.of === 'constant_speed');
    const per = id === 'fig-yaw' ? 2 : 1; // N_d against ã_y and against δ
    check(dashed.length === per * unstable.length, `${id}: ${dashed.length} unstable speed traces for ${unstable.length} lines with unstable points`);
    check(dashed.every((t) => t.dash === 'dash' && t.opacity < 1 && t.x.some(Number.isFinite) && /unstable/.test(t.hover)), `${id}: an unstable trace is not dashed, lighter and real`);
    const marks = traces.filter((t) => t.role === 'stability_loss');
    check(marks.length === per && marks.every((t) => t.x.length === withLoss.length && /stability lost/.test(t.hover)), `${id}: loss markers ${JSON.stringify(marks.map((t) => t.x.length))} for ${withLoss.length} losses`);
  }
  // On the ρ–δ MAP (x = δ): each loss marker at its line's loss δ, the kind in its hover;
  // a line's stable part ends at its loss and its dashed part starts there.
  const rd = figs['fig-rho-delta'];
  const marks = rd.find((t) => t.role === 'stability_loss');
  withLoss.forEach((l, k) => {
    check(Math.abs(marks.x[k] - l.loss.delta_deg) < 1e-9, `loss marker of ${l.u} m/s at δ ${marks.x[k]}, its loss at ${l.loss.delta_deg}`);
    check(marks.kinds[k].startsWith(l.loss.kind), `loss marker of ${l.u} m/s says ${marks.kinds[k]}, the loss is ${l.loss.kind}`);
  });
  check(withLoss.some((l) => l.loss.kind === 'oscillatory') && withLoss.some((l) => l.loss.kind === 'real'), 'gp2 should lose stability both ways');
  for (const l of unstable) {
    const solid = rd.find((t) => t.role === 'constant_speed' && t.u === l.u);
    const dashed = rd.find((t) => t.role === 'unstable' && t.u === l.u);
    const from = Math.min(...dashed.x.filter(Number.isFinite));
    if (l.loss) check(Math.abs(from - l.loss.delta_deg) < 1e-9, `${l.u} m/s: the dashed part starts at δ ${from}, the loss is at ${l.loss.delta_deg}`);
    // No solid segment reaches or crosses an unstable point of the line (a line may
    // become stable again: gp2 at 40 m/s does, solid again beyond 7°), except the loss
    // itself where it is a point of the line (a loss at the fold, the last point).
    const bad = l.delta.filter((d, k) => l.stable[k] === false);
    const atLoss = (d) => l.loss && Math.abs(d - l.loss.delta_deg) < 1e-9;
    for (let k = 1; k < solid.x.length; k++) {
      const [a, b] = [solid.x[k - 1], solid.x[k]];
      if (a == null || b == null) continue;
      const hit = bad.find((d) => !atLoss(d) && d >= Math.min(a, b) - 1e-12 && d <= Math.max(a, b) + 1e-12);
      check(hit === undefined, `${l.u} m/s: a solid segment δ ${a}–${b} holds the unstable point at δ ${hit}`);
    }
    // And every unstable point is on the dashed part (on one of its segments: the
    // drawn points are thinned to screen resolution).
    const onDashed = (d) => dashed.x.some((a, k) => k > 0 && a != null && dashed.x[k - 1] != null && d >= Math.min(a, dashed.x[k - 1]) - 1e-12 && d <= Math.max(a, dashed.x[k - 1]) + 1e-12);
    check(bad.every(onDashed), `${l.u} m/s: an unstable point is not on the dashed part`);
  }
  const key = await p.textContent('#key');
  check(/unstable \(dashed\)/.test(key) && /stability lost/.test(key), `the key says ${key}`);
  check(/stability lost on \d+ of \d+ speed lines/.test(await p.textContent('#summary')), 'the summary does not say where stability is lost');
  await p.screenshot({ path: join(ARTIFACTS, '14-stability-gp2-1600x1000.png') });

  // A click on the dashed part of the slowest line that loses stability: the panel says
  // unstable, with /v1/solve's eigenvalues, frequency, damping and the six gradients.
  const target = await p.evaluate((u) => {
    const el = document.getElementById('fig-rho-delta');
    const t = el.data.find((d) => d.meta?.role === 'unstable' && d.meta.u === u);
    const ks = t.x.map((v, k) => k).filter((k) => Number.isFinite(t.x[k]));
    const j = ks[Math.floor(ks.length / 2)];
    const fl = el._fullLayout;
    const box = el.querySelector('.nsewdrag').getBoundingClientRect();
    return { x: box.left + fl.xaxis.l2p(t.x[j]), y: box.top + fl.yaxis.l2p(t.y[j]) };
  }, withLoss[0].u);
  await p.mouse.move(target.x - 3, target.y - 3);
  await p.mouse.move(target.x, target.y);
  await p.mouse.click(target.x, target.y);
  await p.waitForSelector('#panel:not([hidden]) table.eigen');
  const shown = await p.evaluate(() => ({ mark: window.gripmap.view.mark, setup: window.gripmap.result.entries[0].map.provenance.setup }));
  const solved = await p.evaluate(([setup, u, d]) => fetch('/v1/solve', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ setup, u, delta_deg: d }) }).then((r) => r.json()), [shown.setup, shown.mark.u, shown.mark.delta_deg]);
  const panel = await p.evaluate(() => ({
    verdict: document.querySelector('#panel .verdict').textContent,
    eigen: [...document.querySelectorAll('#panel table.eigen tbody tr')].map((r) => r.textContent),
    grads: [...document.querySelectorAll('#panel table.grad tbody tr')].map((r) => [...r.cells].map((c) => c.textContent)),
    how: [...document.querySelectorAll('#panel details.how p')].map((x) => x.textContent),
  }));
  const cs = solved.stability.constant_speed;
  check(cs.stable === false && /^Unstable/.test(panel.verdict), `a point on the dashed part: solve says stable ${cs.stable}, the panel ${panel.verdict}`);
  const fmt = (x, d) => x.toFixed(d).replace(/^-(0\.0*)$/, '$1');
  for (const [re, im] of [...cs.eigenvalues, ...solved.stability.housing_speed.eigenvalues].filter(([, im]) => im >= 0)) {
    check(panel.eigen.some((row) => row.includes(fmt(re, 3)) && (im === 0 || row.includes(`± ${fmt(im, 3)}j`))), `eigenvalue ${re} ± ${im}j not in the panel: ${JSON.stringify(panel.eigen)}`);
  }
  const pair = cs.eigenvalues.find(([, im]) => im > 0);
  if (pair) check(panel.eigen.some((row) => row.includes(`${fmt(cs.natural_frequency_hz, 2)} Hz`) && row.includes(`damping ratio ${fmt(cs.damping_ratio, 3)}`)), `frequency and damping not shown: ${JSON.stringify(panel.eigen)}`);
  check(panel.grads.length === 6 && panel.grads.every((r) => r[1] !== '–' && Number.isFinite(Number(r[1])) && r[2].length > 0), `gradients ${JSON.stringify(panel.grads)}`);
  const values = ['rho_ay', 'rho_delta_v', 'beta_ay', 'beta_delta_v', 'handling_ay', 'handling_lrho'].map((k) => solved[k]);
  panel.grads.forEach((r, k) => check(Math.abs(Number(r[1]) - values[k]) <= 1e-3 * Math.abs(values[k]), `gradient ${k} shown ${r[1]}, solved ${values[k]}`));
  const degPerG = fmt((solved.handling_ay * 180) / Math.PI * 9.81, 3);
  check(panel.grads[4][2].includes(`${degPerG} deg/g`) && /understeer/i.test(panel.how.join(' ')), `the understeer gradient in deg/g: ${panel.grads[4][2]} (expected ${degPerG})`);
  check(panel.how.length >= 2 && panel.how.every((t) => t.length > 200), 'no How to read this in the panel');

  // The three sizes, the panel open at its stability section: LOOK at them.
  for (const [width, height] of [[1600, 1000], [1024, 768], [390, 844]]) {
    await p.setViewportSize({ width, height });
    await p.waitForTimeout(400);
    // Scrolled to the stability section, clear of the panel's sticky header.
    await p.evaluate(() => {
      const panel = document.getElementById('panel');
      const section = panel.querySelector('.stability');
      panel.scrollTop += section.getBoundingClientRect().top - panel.querySelector('header').getBoundingClientRect().bottom - 4;
    });
    const sideways = await p.evaluate(() => document.documentElement.scrollWidth > document.documentElement.clientWidth);
    check(!sideways, `${width}×${height}: the page scrolls sideways with the panel open`);
    await p.screenshot({ path: join(ARTIFACTS, `14-stability-panel-${width}x${height}.png`) });
  }
  await ctx.close();
});

await step('library: save, a second version, a conflict between two tabs (412, then on top), history of 3, diff v1 with v2, v1 into compare, errors in words, three sizes', async () => {
  const ctx = await newContext({ viewport: { width: 1600, height: 1000 } });
  const mine = [];
  // The 412 and the 404 below are provoked on purpose; nothing else may fail.
  const watch = (p, who) => {
    p.setDefaultTimeout(STEP_TIMEOUT);
    p.on('console', (m) => m.type() === 'error' && !/status of (412|404)/.test(m.text()) && mine.push(`console error (${who}): ${m.text()}`));
    p.on('pageerror', (e) => mine.push(`page error (${who}): ${e.message}`));
    p.on('requestfailed', (r) => !/ERR_ABORTED/.test(r.failure()?.errorText || '') && mine.push(`request failed (${who}): ${r.url()}`));
    p.on('response', (r) => r.status() >= 400 && ![412, 404].includes(r.status()) && mine.push(`HTTP ${r.status()} (${who}) for ${r.url()}`));
  };
  const open = async (who) => {
    const p = await ctx.newPage();
    watch(p, who);
    await p.goto(`${BASE}/`);
    await p.waitForFunction(() => document.body.dataset.status === 'ready');
    await p.click('#library-block > summary');
    return p;
  };
  const set = async (p, selector, value) => {
    await p.fill(selector, String(value));
    await p.locator(selector).dispatchEvent('change');
  };
  const saved = (p, label) => p.waitForFunction((l) => document.body.dataset.library === `saved ${l}`, label);
  const server = (p, path) => p.evaluate((u) => fetch(u).then((r) => r.json()), path);
  const name = `browser-test ${Date.now()}`; // a fresh name even on a library kept between runs
  const path = `/v1/setups/${encodeURIComponent(name)}`;

  // Tab 1 saves the default set-up: version 1.
  const p1 = await open('tab 1');
  await p1.fill('#lib-name', 'monza/fp2');
  check(/letters A–Z a–z, digits 0–9, space/.test(await p1.textContent('#lib-save-hint')), `an invalid name is not explained: ${await p1.textContent('#lib-save-hint')}`);
  await p1.fill('#lib-name', name);
  await p1.fill('#lib-tags', 'browser-test, monza');
  await p1.fill('#lib-note', 'baseline');
  await p1.click('#lib-save');
  await saved(p1, `${name}@1`);
  const v1 = await server(p1, path);
  check(v1.version === 1 && v1.note === 'baseline' && v1.tags.includes('monza') && v1.author, `version 1 on the server: ${JSON.stringify({ ...v1, setup: undefined })}`);
  check((await p1.textContent('#lib-save')) === 'Save as version 2', `the save button after a save: ${await p1.textContent('#lib-save')}`);

  // Tab 2 finds it by prefix and tag, and loads it into its selected set-up.
  const p2 = await open('tab 2');
  await p2.fill('#lib-prefix', name.slice(0, 14));
  await p2.fill('#lib-tag', 'monza');
  await p2.click('#lib-search');
  const item = p2.locator(`#lib-list li[data-name="${name}"]`);
  await item.waitFor();
  const itemText = (await item.textContent()).replace(/\s+/g, ' ');
  check(/v1/.test(itemText) && /UTC/.test(itemText) && itemText.includes(`saved by ${v1.author}`) && itemText.includes('baseline'), `the list's item (its latest version, who saved it, its note): ${itemText}`);
  await item.locator('button[data-act="load"]').click();
  await p2.waitForFunction((l) => document.getElementById('lib-list-status').textContent.includes(`Loaded ${l}`), `${name}@1`);
  const loaded = await p2.evaluate(() => ({ label: window.gripmap.state.entries[window.gripmap.state.active].label, n: window.gripmap.state.entries.length, name: document.getElementById('lib-name').value }));
  check(loaded.label === `${name}@1` && loaded.n === 1 && loaded.name === name, `tab 2 loaded ${JSON.stringify(loaded)}`);

  // Tab 1 stiffens the rear and saves version 2 (201) …
  await set(p1, 'input[name="rear.roll_stiffness"]', 123);
  await p1.fill('#lib-note', 'stiffer rear');
  await p1.click('#lib-save');
  await saved(p1, `${name}@2`);
  // … tab 2, which read version 1, softens the front and saves: 412, said in words.
  await set(p2, 'input[name="front.roll_stiffness"]', 61);
  await p2.fill('#lib-note', 'softer front');
  await p2.click('#lib-save');
  await p2.waitForFunction(() => document.body.dataset.library === 'conflict');
  const conflict = await p2.textContent('#lib-conflict-text');
  check(conflict.includes(`saved version 2 of ${name} meanwhile`) && /load it, or save yours on top of it as version 3/.test(conflict), `the 412 message: ${conflict}`);
  check(await p2.isVisible('#lib-conflict-save'), 'the conflict box is not in view');
  await p2.screenshot({ path: join(ARTIFACTS, '16-library-conflict.png') });
  check((await p2.textContent('#lib-conflict-save')) === 'Save mine as version 3', 'no way to save on top');
  await p2.click('#lib-conflict-save');
  await saved(p2, `${name}@3`);
  const v3 = await server(p2, path);
  check(v3.version === 3 && v3.note === 'softer front' && v3.setup.front.roll_stiffness === 61000 && v3.setup.rear.roll_stiffness === v1.setup.rear.roll_stiffness, `version 3: ${JSON.stringify({ front: v3.setup.front.roll_stiffness, rear: v3.setup.rear.roll_stiffness, note: v3.note })}`);

  // Tab 1: the history lists 3 versions, newest first, with who and why.
  await p1.fill('#lib-prefix', name);
  await p1.fill('#lib-tag', '');
  await p1.click('#lib-search');
  await p1.waitForFunction((n) => /v3.*softer front/s.test(document.querySelector(`#lib-list li[data-name="${n}"]`)?.textContent || ''), name);
  await p1.locator(`#lib-list li[data-name="${name}"] button[data-act="history"]`).click();
  await p1.waitForFunction(() => document.querySelectorAll('#lib-versions li').length === 3);
  const history = await p1.$$eval('#lib-versions li', (lis) => lis.map((li) => li.textContent.replace(/\s+/g, ' ').trim()));
  check(/^v3 .*softer front/.test(history[0]) && /^v2 .*stiffer rear/.test(history[1]) && /^v1 .*baseline/.test(history[2]), `history: ${JSON.stringify(history)}`);

  // Diff v1 with v2: the rear roll stiffness in the form's words, both values in kN·m/rad.
  await p1.selectOption('#lib-diff-a', '1');
  await p1.selectOption('#lib-diff-b', '2');
  await p1.click('#lib-diff');
  const row = p1.locator('#lib-diff-out tr[data-path="rear.roll_stiffness"]');
  await row.waitFor();
  const cells = await row.locator('th, td').allTextContents();
  const before = v1.setup.rear.roll_stiffness / 1000;
  check(cells[0] === 'Rear roll stiffness' && cells[1] === `${before} kN·m/rad` && cells[2] === '123 kN·m/rad', `diff row: ${JSON.stringify(cells)}`);
  check((await p1.locator('#lib-diff-out tbody tr').count()) === 1, `diff v1 v2 has other rows: ${await p1.textContent('#lib-diff-out')}`);

  // v1 into compare: a new entry name@1 beside the selected one, the set-up as saved.
  const beforeCompare = await p1.evaluate(() => ({ n: window.gripmap.state.entries.length, active: window.gripmap.state.active, label: window.gripmap.state.entries[window.gripmap.state.active].label }));
  await p1.click('#lib-versions button[data-act="compare"][data-version="1"]');
  await p1.waitForFunction((n) => window.gripmap.state.entries.length === n + 1, beforeCompare.n);
  const after = await p1.evaluate((l) => ({ entry: window.gripmap.state.entries.find((e) => e.label === l), active: window.gripmap.state.active, label: window.gripmap.state.entries[window.gripmap.state.active].label }), `${name}@1`);
  check(after.entry && JSON.stringify(after.entry.setup) === JSON.stringify(v1.setup), `the compare entry ${name}@1 is not version 1 as saved`);
  check(after.active === beforeCompare.active && after.label === beforeCompare.label, `the selected set-up changed: ${JSON.stringify([beforeCompare, after.label])}`);
  check((await p1.locator('#entries .entry').count()) === beforeCompare.n + 1 && (await p1.textContent('#entries')).includes(`${name}@1`), 'no chip for the new entry');

  // Errors in words: a version that does not exist is named.
  await p1.fill('#lib-address', `${name}@99`);
  await p1.click('#lib-address-compare');
  await p1.waitForFunction((l) => document.getElementById('lib-list-status').textContent.includes(`${l}@99 does not exist: the latest is ${l}@3`), name);

  // Three sizes: the panel (in the drawer below 1100 px) with nothing scrolling sideways.
  for (const [width, height] of [[1600, 1000], [1024, 768], [390, 844]]) {
    await p1.setViewportSize({ width, height });
    await p1.waitForTimeout(300);
    if (width <= 1100) {
      await p1.click('#drawer-toggle');
      await p1.waitForFunction(() => document.getElementById('controls').getBoundingClientRect().left >= 0);
    }
    // The diff table in the middle of the column, clear of the sticky Compute block.
    await p1.evaluate(() => document.getElementById('lib-diff-out').scrollIntoView({ block: 'center' }));
    const sideways = await p1.evaluate(() => [document.documentElement, document.body, document.getElementById('controls'), document.getElementById('library-block')].filter((el) => el.scrollWidth > el.clientWidth + 1).map((el) => `${el.id || el.tagName}: ${el.scrollWidth} > ${el.clientWidth}`));
    check(sideways.length === 0, `${width}×${height} scrolls sideways: ${sideways.join(', ')}`);
    check(await p1.isVisible('#lib-diff'), `${width}: the diff button is not visible`);
    await p1.screenshot({ path: join(ARTIFACTS, `16-library-${width}x${height}.png`) });
    if (width <= 1100) {
      await p1.click('#drawer-close');
      await p1.waitForFunction(() => getComputedStyle(document.getElementById('controls')).visibility === 'hidden');
    }
  }
  await ctx.close();
  check(mine.length === 0, mine.join('\n'));
});

await step('library with tokens: asked for on first use (401), a wrong one refused and asked again, the right one kept for the tab (a reload too), a read token\'s save refused in words (403), never in the URL, the link or local storage; a saved version computed by its address, its provenance shown until an edit, in compare too, and a compute asking for a forgotten token', async () => {
  // The second server of run.sh: its library holds a write and a read token.
  const [TOKENS, WRITE, READ] = [process.env.GRIPMAP_TOKENS_URL, process.env.GRIPMAP_WRITE_TOKEN, process.env.GRIPMAP_READ_TOKEN];
  check(TOKENS && WRITE && READ, 'GRIPMAP_TOKENS_URL, GRIPMAP_WRITE_TOKEN and GRIPMAP_READ_TOKEN are not set: run this step through tests/browser/run.sh');
  const WRONG = `gm_${'0'.repeat(64)}`;
  const mine = [];
  const sent = []; // every request: {url, method, auth, body}
  const refused = []; // the 401s and 403s, provoked on purpose: `status path`
  const watch = (p, who) => {
    p.setDefaultTimeout(STEP_TIMEOUT);
    p.on('console', (m) => m.type() === 'error' && !/status of (401|403)/.test(m.text()) && mine.push(`console error (${who}): ${m.text()}`));
    p.on('pageerror', (e) => mine.push(`page error (${who}): ${e.message}`));
    p.on('request', (r) => sent.push({ url: r.url(), method: r.method(), auth: r.headers().authorization || '', body: r.postData() || '' }));
    p.on('requestfailed', (r) => !/ERR_ABORTED/.test(r.failure()?.errorText || '') && mine.push(`request failed (${who}): ${r.url()}`));
    p.on('response', (r) => {
      if (r.status() < 400) return;
      if ([401, 403].includes(r.status())) refused.push(`${r.status()} ${new URL(r.url()).pathname}`);
      else mine.push(`HTTP ${r.status()} (${who}) for ${r.url()}`);
    });
  };
  const ready = (p) => p.waitForFunction(() => ['ready', 'error'].includes(document.body.dataset.status)).then(() => p.evaluate(() => document.body.dataset.status));
  const open = async (ctx, who, { drawer = false } = {}) => {
    const p = await ctx.newPage();
    watch(p, who);
    await p.goto(`${TOKENS}/`);
    check((await ready(p)) === 'ready', `${who}: the first MAP is not computed without a token (compute stays open)`);
    if (drawer) {
      await p.click('#drawer-toggle');
      await p.waitForFunction(() => document.getElementById('controls').getBoundingClientRect().left >= 0);
    }
    await p.click('#library-block > summary');
    return p;
  };
  const tabToken = (p) => p.evaluate(() => sessionStorage.getItem('gripmap.libraryToken'));
  const tokenBox = (p, pattern) => p.waitForFunction((re) => !document.getElementById('lib-token').hidden && new RegExp(re).test(document.getElementById('lib-token-status').textContent), pattern.source);
  const lastTo = (path) => [...sent].reverse().find((r) => new URL(r.url).pathname === path);
  const computeOn = async (p, path) => {
    const before = sent.length;
    await p.evaluate(() => { document.body.dataset.status = 'clicked'; });
    await p.click('#compute');
    check((await ready(p)) === 'ready', `the MAP is not computed: ${await p.textContent('#status')}`);
    const r = sent.slice(before).find((x) => new URL(x.url).pathname === path);
    check(r, `no request to ${path}`);
    return { ...r, json: JSON.parse(r.body) };
  };
  const shownProvenance = (p) => p.evaluate(() => ({
    line: document.getElementById('provenance').hidden ? '' : document.getElementById('provenance').textContent,
    chips: [...document.querySelectorAll('#entries .entry')].map((c) => c.dataset.saved || ''),
    from: [...document.querySelectorAll('#entries .entry .from')].map((el) => el.textContent),
  }));
  const ctx = await newContext({ viewport: { width: 1600, height: 1000 } });
  const p = await open(ctx, 'write tab');

  // First use: 401, the token is asked for; the request carried none.
  await p.click('#lib-search');
  await tokenBox(p, /The library needs a token: paste yours in the token box/);
  check(lastTo('/v1/setups').auth === '', 'the first library request sent a token the tab does not have');
  check(await p.evaluate(() => document.activeElement.id === 'lib-token-input'), 'the token input has no focus');
  await p.screenshot({ path: join(ARTIFACTS, '17-library-token-asked.png') });
  // A wrong token: refused in words, asked again, and forgotten (not sent again).
  await p.fill('#lib-token-input', WRONG);
  await p.click('#lib-token-use');
  await tokenBox(p, /The library refused that token \(mistyped, or revoked\): paste a valid one/);
  check(lastTo('/v1/setups').auth === `Bearer ${WRONG}`, 'the wrong token was not sent');
  check((await tabToken(p)) === null, 'the refused token is kept in the tab');
  check((await p.inputValue('#lib-token-input')) === '', 'the token box still holds the refused token');
  check(/refused that token/.test(await p.textContent('#lib-list-status')), `the search's status: ${await p.textContent('#lib-list-status')}`);
  // The right one (Enter): the search runs again, the token kept in session storage.
  await p.fill('#lib-token-input', WRITE);
  await p.press('#lib-token-input', 'Enter');
  await p.waitForFunction(() => /set-ups?|No saved set-up matches/.test(document.getElementById('lib-list-status').textContent));
  check(await p.isHidden('#lib-token'), 'the token box stays open after a valid token');
  check((await tabToken(p)) === WRITE, 'the token is not kept in session storage');
  check(lastTo('/v1/setups').auth === `Bearer ${WRITE}`, 'the search did not send the token');
  check(JSON.stringify(refused) === JSON.stringify(['401 /v1/setups', '401 /v1/setups']), `refusals so far: ${refused}`);

  // The next library call (a save) is not asked again.
  const name = `token-test ${Date.now()}`;
  await p.fill('#lib-name', name);
  await p.fill('#lib-note', 'with a write token');
  await p.click('#lib-save');
  await p.waitForFunction((l) => document.body.dataset.library === `saved ${l}`, `${name}@1`);
  check(await p.isHidden('#lib-token'), 'the token was asked for again on a save');
  const stored = await (await fetch(`${TOKENS}/v1/setups/${encodeURIComponent(name)}`, { headers: { authorization: `Bearer ${READ}` } })).json();
  check(stored.version === 1 && stored.author === 'browser-write', `the saved version: ${JSON.stringify({ ...stored, setup: undefined })}`);

  // A reload of the tab keeps it: the search is not asked again.
  await p.reload();
  check((await ready(p)) === 'ready', 'the page after a reload');
  await p.click('#library-block > summary');
  await p.fill('#lib-prefix', name);
  await p.click('#lib-search');
  const item = p.locator(`#lib-list li[data-name="${name}"]`);
  await item.waitFor();
  check(await p.isHidden('#lib-token'), 'the token was asked for again after a reload');
  check(lastTo('/v1/setups').auth === `Bearer ${WRITE}`, 'the search after a reload did not send the token');

  // Loaded from the library, the set-up is computed by its address (with the token),
  // and the answer's provenance is shown in the status line and on the chip.
  await item.locator('button[data-act="load"]').click();
  await p.waitForFunction((l) => document.getElementById('lib-list-status').textContent.includes(`Loaded ${l}`), `${name}@1`);
  check((await shownProvenance(p)).line === '', 'a provenance is shown before the version is computed');
  let req = await computeOn(p, '/v1/map/stream');
  check(req.json.saved === `${name}@1` && !('setup' in req.json) && !('preset' in req.json), `the MAP request does not name the version: ${req.body.slice(0, 200)}`);
  check(req.auth === `Bearer ${WRITE}`, 'the compute request naming a saved version did not send the token');
  const answered = await p.evaluate(() => window.gripmap.result.raw.provenance.saved);
  check(answered.name === name && answered.version === 1 && answered.etag === stored.etag, `the answer's provenance: ${JSON.stringify(answered)}`);
  let shown = await shownProvenance(p);
  check(shown.line === `Figures from the library: ${name}@1` && shown.chips[0] === `${name}@1` && shown.from[0] === `${name}@1`, `the provenance shown: ${JSON.stringify(shown)}`);
  await p.screenshot({ path: join(ARTIFACTS, '17-library-provenance-1600x1000.png') });
  // An edit: the provenance goes at once, and the set-up is posted as it is.
  await p.fill('input[name="rear.roll_stiffness"]', '111');
  await p.locator('input[name="rear.roll_stiffness"]').dispatchEvent('change');
  shown = await shownProvenance(p);
  check(shown.line === '' && shown.chips[0] === '' && shown.from.length === 0, `the provenance stays after an edit: ${JSON.stringify(shown)}`);
  req = await computeOn(p, '/v1/map/stream');
  check(!('saved' in req.json) && req.json.setup?.rear?.roll_stiffness === 111000, `the edited set-up is not posted as it is: ${req.body.slice(0, 200)}`);
  check(!(await p.evaluate(() => window.gripmap.result.raw.provenance.saved)) && (await shownProvenance(p)).line === '', 'an inline set-up has a provenance');

  // Compare: the version beside the edited set-up, named by its address in the entry.
  await p.fill('#lib-address', `${name}@1`);
  await p.click('#lib-address-compare');
  await p.waitForFunction(() => window.gripmap.state.entries.length === 2);
  req = await computeOn(p, '/v1/compare/stream');
  check(req.json.entries[1].saved === `${name}@1` && !('setup' in req.json.entries[1]) && req.json.entries[0].setup && !('saved' in req.json.entries[0]), `the compare request: ${req.body.slice(0, 300)}`);
  shown = await shownProvenance(p);
  check(shown.line === `Figures from the library: ${name}@1` && shown.chips[0] === '' && shown.chips[1] === `${name}@1`, `the compare's provenance: ${JSON.stringify(shown)}`);
  check((await p.evaluate(() => window.gripmap.result.raw.entries[1].map.provenance.saved.version)) === 1, 'the compare entry\'s MAP does not name its version');
  // The chips and the status line at three sizes (in the drawer below 1100 px), nothing scrolling sideways.
  for (const [width, height] of [[1600, 1000], [1024, 768], [390, 844]]) {
    await p.setViewportSize({ width, height });
    await p.waitForTimeout(300);
    if (width <= 1100) {
      await p.click('#drawer-toggle');
      await p.waitForFunction(() => document.getElementById('controls').getBoundingClientRect().left >= 0);
    }
    await p.evaluate(() => document.getElementById('entries-block').scrollIntoView({ block: 'start' }));
    const sideways = await p.evaluate(() => [document.documentElement, document.getElementById('controls'), document.getElementById('entries')].filter((el) => el.scrollWidth > el.clientWidth + 1).map((el) => el.id || el.tagName));
    check(sideways.length === 0, `${width}×${height} scrolls sideways: ${sideways}`);
    check(await p.isVisible(`#entries .entry[data-saved="${name}@1"] .from`), `${width}: the chip's provenance is not visible`);
    await p.screenshot({ path: join(ARTIFACTS, `17-library-provenance-chips-${width}x${height}.png`) });
    if (width <= 1100) {
      await p.click('#drawer-close');
      await p.waitForFunction(() => getComputedStyle(document.getElementById('controls')).visibility === 'hidden');
    }
  }
  await p.setViewportSize({ width: 1600, height: 1000 });

  // The token stays out of the URL, the link and local storage (and no request's URL holds it).
  await ctx.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: TOKENS });
  await p.click('#share-link');
  await p.waitForFunction(() => /Link copied/.test(document.getElementById('status').textContent));
  const link = await p.evaluate(() => navigator.clipboard.readText());
  check(link.startsWith(TOKENS) && link.includes('#s='), `the copied link: ${link.slice(0, 80)}`);
  const kept = await p.evaluate(() => ({ url: location.href, local: Object.keys(localStorage).map((k) => `${k}=${localStorage.getItem(k)}`).join('\n'), cookie: document.cookie }));
  for (const [where, text] of [['the URL', kept.url], ['the copied link', link], ['local storage', kept.local], ['a cookie', kept.cookie], ['a request URL', sent.map((r) => r.url).join('\n')]]) {
    check(!text.includes(WRITE) && !text.includes(WRONG), `the token is in ${where}`);
  }

  // A read token: it reads, but a save is refused in words (403), and nothing is saved.
  const ctx2 = await newContext({ viewport: { width: 1024, height: 768 } });
  const q = await open(ctx2, 'read tab', { drawer: true });
  check((await tabToken(q)) === null, 'a new tab has a token');
  await q.click('#lib-search');
  await tokenBox(q, /needs a token/);
  await q.fill('#lib-token-input', READ);
  await q.click('#lib-token-use');
  await q.waitForFunction(() => /set-ups?/.test(document.getElementById('lib-list-status').textContent));
  const other = `${name} read`;
  await q.fill('#lib-name', other);
  await q.click('#lib-save');
  await tokenBox(q, /Your token’s role is too low for this \(“browser-read” is a read token\): saving needs a write token — paste one in the token box/);
  check(/saving needs a write token/.test(await q.textContent('#lib-save-status')), `the save's status: ${await q.textContent('#lib-save-status')}`);
  check(await q.isEnabled('#lib-save'), 'the save button stays disabled after a 403');
  check((await tabToken(q)) === READ, 'the read token was dropped after a 403 (it still reads)');
  await q.screenshot({ path: join(ARTIFACTS, '17-library-read-token-1024x768.png') });
  const none = await fetch(`${TOKENS}/v1/setups/${encodeURIComponent(other)}`, { headers: { authorization: `Bearer ${READ}` } });
  check(none.status === 404, `a read token's save saved something: ${none.status}`);
  // The read token still reads: the version goes into compare, computed by its
  // address; a token forgotten meanwhile (the session cleared) is asked for by
  // Compute, which then runs again.
  await q.fill('#lib-address', `${name}@1`);
  await q.click('#lib-address-compare');
  await q.waitForFunction(() => window.gripmap.state.entries.length === 2);
  await q.evaluate(() => sessionStorage.clear());
  await q.evaluate(() => { document.body.dataset.status = 'clicked'; });
  await q.click('#compute');
  await tokenBox(q, /Not computed: The library needs a token/);
  check(/Not computed: The library needs a token/.test(await q.textContent('#status')), `the status: ${await q.textContent('#status')}`);
  await q.fill('#lib-token-input', READ);
  await q.click('#lib-token-use');
  check((await ready(q)) === 'ready', `Compute did not run again with the token: ${await q.textContent('#status')}`);
  check(lastTo('/v1/compare/stream').auth === `Bearer ${READ}` && JSON.parse(lastTo('/v1/compare/stream').body).entries[1].saved === `${name}@1`, 'the compute after the token');
  check((await shownProvenance(q)).chips[1] === `${name}@1`, 'the read tab shows no provenance');
  const kept2 = await q.evaluate(() => location.href + Object.values(localStorage).join(''));
  check(!kept2.includes(READ), 'the read token is in the URL or local storage');

  // 401: the first search, the wrong token, the search of the read tab, its compute
  // after the session was cleared; 403: the read token's save. No other refusal.
  const expectedRefusals = ['401 /v1/setups', '401 /v1/setups', '401 /v1/setups', '403 /v1/setups/' + encodeURIComponent(other), '401 /v1/compare/stream'];
  check(JSON.stringify(refused) === JSON.stringify(expectedRefusals), `refusals: ${JSON.stringify(refused)}`);
  await ctx2.close();
  await ctx.close();
  check(mine.length === 0, mine.join('\n'));
});

await step('no console errors, page errors or failed requests', async () => {
  check(problems.length === 0, problems.join('\n'));
});

await browser.close();
const failed = results.filter((r) => !r.ok).length;
console.log(`browser: ${results.length - failed} passed, ${failed} failed (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
process.exit(failed ? 1 : 0);
