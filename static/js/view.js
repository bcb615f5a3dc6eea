// Draws a computed result: the six figures, the summary line, the line key and the
// table of differences. Only the figures on screen are drawn at once (one after the
// other, yielding between them so the page stays responsive); the others are drawn
// when they scroll into view (or when `drawAll` asks for them: downloads, tests).

import * as U from './units.js';
import { ENTRY_DASHARRAY, SpeedScale, theme } from './colors.js';
import { renderDifferences } from './compare.js';
import { condition } from './entries.js';
import { onPointClick, settle, STACKED, visible } from './figures/common.js';
import { plotly2d, plotly3d } from './figures/plotly.js';
import * as rhoDelta from './figures/rho-delta.js';
import * as betaRho from './figures/beta-rho.js';
import * as surface from './figures/surface.js';
import * as handling from './figures/handling.js';
import * as yaw from './figures/yaw.js';
import * as limits from './figures/limits.js';
import * as understeer from './figures/understeer.js';
import { esc } from './html.js';

/** The figures: element id, module, whether clicking a point opens the panel. */
export const FIGURES = [
  ['fig-rho-delta', rhoDelta, true],
  ['fig-beta-rho', betaRho, true],
  ['fig-surface', surface, false],
  ['fig-limits', limits, true],
  ['fig-handling', handling, true],
  ['fig-understeer', understeer, true],
  ['fig-yaw', yaw, true],
];

/**
 * When the browser has painted and has nothing more urgent to do: the figures off
 * screen are drawn then, after the frame that shows those on screen (or a click).
 */
const idle = () => new Promise((resolve) => {
  if (window.requestIdleCallback) requestIdleCallback(() => resolve(), { timeout: 500 });
  else requestAnimationFrame(() => setTimeout(resolve, 0));
});

/** Pixels beyond the window within which a figure counts as on screen. */
const MARGIN = 120;

/** Whether `el` is displayed and within the window (or within `margin` px of it). */
export function onScreen(el, margin = MARGIN) {
  const r = el.getBoundingClientRect();
  if (r.width === 0 && r.height === 0) return false; // display: none (another tab)
  return r.bottom > -margin && r.top < window.innerHeight + margin && r.right > 0 && r.left < window.innerWidth;
}

/**
 * A result of /v1/map or /v1/compare as entries `{label, ax, map, index}` and the
 * differences (null for a single map).
 */
export function normalise(raw, requestEntries) {
  if (raw.entries) {
    return {
      raw,
      entries: raw.entries.map((e, k) => ({ label: e.label, ax: e.longitudinal_acceleration ?? 0, map: e.map, index: k })),
      differences: raw.differences || [],
    };
  }
  const e = requestEntries[0];
  return { raw, entries: [{ label: e.label, ax: e.ax, map: raw, index: 0 }], differences: null };
}

function speedsOf(result) {
  const speeds = result.entries.flatMap((e) => e.map.lines.constant_speed.map((l) => l.u));
  return speeds.length ? speeds : [0, 1];
}

export class View {
  constructor({ onPoint }) {
    this.onPoint = onPoint;
    this.result = null;
    /** The display units the figures are drawn in. */
    this.units = new U.Units();
    this.surfaceEntry = 0;
    this.generation = 0;
    /** Ids of the figures not yet drawn with the current result, units and theme. */
    this.stale = new Set();
    /** `performance.now()` when the last draw finished the figures on screen. */
    this.drawnAt = 0;
    this.queue = Promise.resolve();
    this.surfaceSelect = document.getElementById('surface-entry');
    this.surfaceSelect.addEventListener('change', () => {
      this.surfaceEntry = Number(this.surfaceSelect.value);
      if (this.result) this.redraw(['fig-surface']);
    });
    this.observer = new IntersectionObserver((seen) => {
      // The 3-D Plotly is fetched once its figure is (nearly) on screen, even before
      // there is a result: it then loads while the MAP is computed.
      if (seen.some((s) => s.isIntersecting && s.target.id === 'fig-surface')) plotly3d().catch(() => {});
      const ids = seen.filter((s) => s.isIntersecting && this.stale.has(s.target.id)).map((s) => s.target.id);
      if (ids.length) this.drawQueued(ids, this.generation);
    }, { rootMargin: `${MARGIN}px` });
    // The figures of two subplots stack them on a narrow screen: lay them out again
    // when the window crosses that width (a rotated tablet, a resized window).
    window.matchMedia(STACKED).addEventListener('change', () => {
      if (this.result) this.redraw(['fig-handling', 'fig-understeer', 'fig-yaw']);
    });
    for (const [id] of FIGURES) this.observer.observe(document.getElementById(id));
  }

  context() {
    const m = this.mark;
    return { entries: this.result.entries, scale: this.scale, surfaceEntry: this.surfaceEntry, mark: m, units: this.units };
  }

  /** Marks a solved point (`/v1/solve`'s answer) on every MAP figure; null clears the mark. */
  setMark(point) {
    if (!this.result || (point == null && this.mark == null)) return;
    this.mark = point;
    this.redraw(FIGURES.filter(([, , clickable]) => clickable).map(([id]) => id));
  }

  /**
   * Draws the figures `ids` (those still stale) one after the other, unless a newer
   * draw began. `together`: without waiting for a frame between them (the figures on
   * screen: each frame between would paint the figures drawn so far, which in a
   * software-rendered browser costs as much as drawing one); else each when the
   * browser is idle, so the page stays responsive while figures off screen are drawn.
   */
  drawQueued(ids, generation, { together = false } = {}) {
    const run = async () => {
      for (const [id, module, clickable] of FIGURES) {
        if (!ids.includes(id) || !this.stale.has(id)) continue;
        // Together: at once (a frame first would paint the page's other changes, as
        // costly as drawing a figure); else each when the browser is idle.
        if (!together) await idle();
        if (generation !== this.generation) return false; // a newer draw took over
        const el = document.getElementById(id);
        // Not while another tab hides it: Plotly would lay it out at a default size,
        // and the MAP tab would have to lay it out again (shown() draws it then).
        if (!visible(el)) continue;
        this.stale.delete(id);
        const started = performance.now();
        await module.render(el, this.context());
        // What each draw cost, for the browser test's report.
        performance.measure(`draw ${id}`, { start: started, end: performance.now() });
        if (clickable) onPointClick(el, (u, delta, entry) => this.onPoint(u, delta, entry));
      }
      return generation === this.generation;
    };
    const done = this.queue.then(run);
    this.queue = done.catch(() => false);
    return done;
  }

  /**
   * Marks `ids` stale and draws those on screen (`drawnAt` then), then those just
   * off it (they are as good as seen: scrolling will not bring them into view
   * again); resolves false if a newer draw took over.
   */
  async redraw(ids = FIGURES.map(([id]) => id)) {
    const generation = ++this.generation;
    for (const id of ids) this.stale.add(id);
    const visible = ids.filter((id) => onScreen(document.getElementById(id), 0));
    const near = ids.filter((id) => !visible.includes(id) && onScreen(document.getElementById(id)));
    const drawn = await this.drawQueued(visible, generation, { together: true });
    if (drawn) {
      this.drawnAt = performance.now();
      this.drawQueued(near, generation);
    }
    return drawn;
  }

  /**
   * The MAP tab is shown again: fits the figures on screen to their (maybe changed)
   * size and draws the stale ones; `drawnAt` when done.
   */
  async shown() {
    const started = this.generation;
    // getBoundingClientRect lays the tab out: no frame needs to pass first.
    const visible = FIGURES.map(([id]) => id).filter((id) => onScreen(document.getElementById(id)));
    // Only those whose size changed while hidden (a resize lays the figure out again).
    const resized = (el) => {
      const r = el.getBoundingClientRect();
      const fl = el._fullLayout;
      return !fl || Math.abs(fl.width - r.width) > 1 || Math.abs(fl.height - r.height) > 1;
    };
    const drawn = visible.filter((id) => !this.stale.has(id)).map((id) => document.getElementById(id)).filter(resized);
    await Promise.all(drawn.map((el) => (el.id === 'fig-surface' ? plotly3d() : plotly2d()).then((P) => P.Plots.resize(el)).catch(() => {})));
    const ok = await this.drawQueued(visible, this.generation, { together: true });
    if (ok && started === this.generation) this.drawnAt = performance.now();
  }

  /** Draws every stale figure, on screen or not (before a download of figures, in tests). */
  async drawAll() {
    const drawn = await this.drawQueued([...this.stale], this.generation);
    await settle(); // and the redraws of hover texts that wait for an idle moment
    return drawn;
  }

  /** Draws `result` (or redraws the current one, after a change of units or theme). */
  async draw(result = this.result) {
    if (!result) return;
    if (result !== this.result) {
      this.result = result;
      this.serial = (this.serial || 0) + 1;
      this.mark = null;
      this.surfaceEntry = Math.min(this.surfaceEntry, result.entries.length - 1);
    }
    this.scale = new SpeedScale(speedsOf(result));
    this.summary();
    this.key();
    this.surfaceOptions();
    const drawn = await this.redraw();
    // After the figures on screen: rewriting the table of differences (thousands of
    // cells) makes the browser restyle them all, as long as drawing two figures. Its
    // state is the view's, so it is right even when a newer draw took over.
    this.table();
    return drawn;
  }

  summary() {
    const el = document.getElementById('summary');
    el.innerHTML = this.result.entries
      .map((e) => {
        const g = e.map.physical_grip || {};
        const nd = g.no_downforce;
        const all = g.reached_by_all;
        const c = condition(e.ax);
        const parts = [`<b>${esc(e.label)}</b>${c.startsWith(e.label) ? '' : ` ${c}`}`];
        if (nd) parts.push(`physical grip <b>${U.fmt(nd.ay_g, 3)} g</b> (no downforce, ${this.units.fmtSpeed(nd.u)}${nd.is_bound ? ', at least' : ''})`);
        if (all) parts.push(`every speed reaches <b>${this.units.fmtAcc(all.ay)}</b>${all.is_bound ? ' (at least)' : ''}`);
        const lost = e.map.lines.constant_speed.filter((l) => l.stability_loss);
        parts.push(lost.length ? `stability lost on ${lost.length} of ${e.map.lines.constant_speed.length} speed lines (from ${this.units.fmtSpeed(Math.min(...lost.map((l) => l.u)))})` : 'stable along every speed line');
        const linear = understeer.summaryWords(e, this.units);
        if (linear) parts.push(linear);
        const s = e.map.stats;
        // A kept answer (a first visit's) took its time when the server first computed it.
        const when = this.result.kept ? ' when the server computed it (kept since)' : '';
        if (s) parts.push(`${s.solves} solves${s.failures ? `, ${s.failures} failed` : ''}, ${Math.round(s.time_ms)} ms${when}`);
        return `<span>${parts.join(' · ')}</span>`;
      })
      .join('');
  }

  key() {
    const t = theme();
    const line = (color, width, dash = '') =>
      `<svg width="24" height="8" aria-hidden="true"><line x1="1" y1="4" x2="23" y2="4" stroke="${color}" stroke-width="${width}" stroke-dasharray="${dash}"/></svg>`;
    const lo = this.scale.color(this.scale.lo);
    const hi = this.scale.color(this.scale.hi);
    const grad = `<svg width="24" height="8" aria-hidden="true"><defs><linearGradient id="kg"><stop offset="0" stop-color="${lo}"/><stop offset="1" stop-color="${hi}"/></linearGradient></defs><rect width="24" height="4" y="2" fill="url(#kg)"/></svg>`;
    const items = [
      `${grad} constant speed u (${this.units.fmtSpeed(this.scale.lo)} → ${this.units.fmtSpeed(this.scale.hi)})`,
      `${line(t.steerLine, 1.5)} constant steer δ`,
      `${line(t.ayLine, 1.5)} constant ã<sub>y</sub> (level in ${this.units.accLabel()})`,
      '● limit ○ lower bound',
      `<span class="unstable-key">${line(t.fg, 1.5, '6 4')}</span> unstable (dashed): the car cannot hold these turns`,
      '◇ stability lost',
    ];
    if (this.result.entries.length > 1) {
      items.push(...this.result.entries.map((e, k) => `${line(t.fg, 1.5, ENTRY_DASHARRAY[k % ENTRY_DASHARRAY.length])} ${esc(e.label)}`));
    }
    document.getElementById('key').innerHTML = items.map((i) => `<span class="item">${i}</span>`).join('');
  }

  table() {
    const card = document.getElementById('card-compare');
    const diffs = this.result.differences;
    card.hidden = !diffs || !diffs.length;
    renderDifferences(document.getElementById('compare-table'), this.result.entries, diffs, this.scale, this.units);
  }

  surfaceOptions() {
    const entries = this.result.entries;
    this.surfaceSelect.hidden = entries.length < 2;
    this.surfaceSelect.innerHTML = entries.map((e, k) => `<option value="${k}">${esc(e.label)}</option>`).join('');
    this.surfaceSelect.value = String(this.surfaceEntry);
  }
}
