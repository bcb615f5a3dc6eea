// "Download report": the current result's figures and tables on one PNG sheet, for the
// debrief. Each figure is drawn by Plotly's toImage at its size on the page, with its
// title and its colour bars (drawn by the page, not by Plotly: colorbar.js); the
// summary line above and the table of differences below. (The page's CSP allows the
// data: and blob: images this needs.)

import { FIGURES } from './view.js';
import { MARGIN, exportable } from './figures/common.js';
import { plotly2d, plotly3d } from './figures/plotly.js';
import { theme } from './colors.js';

const PAD = 16;
/** Widest sheet, px (figures larger than that are scaled down). */
const MAX_WIDTH = 1640;
const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

function image(url) {
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => reject(new Error('a figure image did not load'));
    img.src = url;
  });
}

/**
 * The text of `el` as the page shows it: the words CSS puts in (which subplot is
 * "left" or "top" depends on the screen) included.
 */
function shownText(el) {
  if (!el) return '';
  const copy = el.cloneNode(true);
  const shown = el.querySelectorAll('.side-first, .side-second');
  copy.querySelectorAll('.side-first, .side-second').forEach((s, k) => {
    s.textContent = getComputedStyle(shown[k], '::before').content.replace(/^"|"$/g, '');
  });
  return copy.textContent;
}

/** The figures on the MAP tab with a result drawn: `{title, img, bars, wide}`; one that cannot be drawn says so. */
async function figureImages() {
  const out = [];
  // In the page's order.
  const ids = new Set(FIGURES.map(([id]) => id));
  for (const el of document.querySelectorAll('#figures .plot')) {
    const id = el.id;
    if (!ids.has(id)) continue;
    const card = el.closest('.card');
    if (!el._fullLayout || card.hidden) continue;
    const title = `${card.querySelector('h2').textContent} · ${shownText(card.querySelector('.ref'))}`;
    const { width, height } = el._fullLayout;
    try {
      const Plotly = id === 'fig-surface' ? await plotly3d() : await plotly2d();
      const url = await Plotly.toImage(exportable(el), { format: 'png', width, height, scale: 1 });
      out.push({ title, img: await image(url), bars: el.colorBars || [], wide: card.classList.contains('wide') });
    } catch (err) {
      out.push({ title, error: `not drawn: ${err.message}`, width, height, wide: card.classList.contains('wide') });
    }
  }
  return out;
}

/** Draws the page-drawn colour bars of a figure drawn at (x, y), `w` × `h`. */
function drawBars(ctx, bars, x, y, w, h, t) {
  const top = y + MARGIN.t;
  const height = h - MARGIN.t - MARGIN.b;
  const left = x + w - MARGIN.r + 8;
  for (const b of bars) {
    const y1 = top + height * (1 - b.y - b.len);
    const y0 = top + height * (1 - b.y);
    const g = ctx.createLinearGradient(0, y0, 0, y1);
    for (const [s, c] of b.stops) g.addColorStop(Math.min(1, Math.max(0, s)), c);
    ctx.fillStyle = g;
    ctx.fillRect(left, y1, 9, y0 - y1);
    ctx.fillStyle = t.muted;
    ctx.font = `10px ${FONT}`;
    ctx.textBaseline = 'bottom';
    ctx.fillText(b.title, left, y1 - 1);
    ctx.textBaseline = 'middle';
    for (const [s, text] of b.ticks) if (s >= -1e-9 && s <= 1 + 1e-9) ctx.fillText(text, left + 13, y0 - (y0 - y1) * s);
  }
}

/** The rows of a table element as text cells. */
const tableRows = (table) => [...table.querySelectorAll('tr')].map((tr) => [...tr.cells].map((c) => c.textContent.trim()));

/** Lays out and draws the sheet; resolves with its PNG blob. */
export async function reportPng() {
  const t = theme();
  const figures = await figureImages();
  // Rows of figures: two narrow ones side by side, a wide one alone.
  const rows = [];
  for (const f of figures) {
    const last = rows[rows.length - 1];
    if (!f.wide && last && last.length === 1 && !last[0].wide) last.push(f);
    else rows.push([f]);
  }
  const size = (f) => (f.img ? [f.img.width, f.img.height] : [f.width, f.height]);
  const natural = Math.max(...rows.map((row) => row.reduce((s, f) => s + size(f)[0], 0) + PAD * (row.length + 1)));
  const WIDTH = Math.round(Math.max(1200, Math.min(MAX_WIDTH, natural)));
  const scaleOf = (row) => Math.min(1, (WIDTH - PAD * (row.length + 1)) / row.reduce((s, f) => s + size(f)[0], 0));
  const table = document.querySelector('#card-compare:not([hidden]) table');
  const cells = table ? tableRows(table) : [];
  const summary = [...document.querySelectorAll('#summary > span')].map((s) => s.textContent);
  const rowH = 15;
  const tableH = cells.length ? 30 + rowH * cells.length : 0;
  const figH = rows.reduce((s, row) => s + 22 + Math.max(...row.map((f) => size(f)[1])) * scaleOf(row) + PAD, 0);
  const height = Math.ceil(60 + 16 * summary.length + figH + tableH + PAD);
  const canvas = document.createElement('canvas');
  canvas.width = WIDTH;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = t.bg;
  ctx.fillRect(0, 0, WIDTH, height);
  ctx.fillStyle = t.fg;
  ctx.textBaseline = 'top';
  ctx.font = `600 20px ${FONT}`;
  ctx.fillText('gripmap · Maps of Achievable Performance', PAD, PAD);
  ctx.font = `12px ${FONT}`;
  ctx.fillStyle = t.muted;
  ctx.fillText(new Date().toISOString().slice(0, 16).replace('T', ' ') + ' UTC', WIDTH - PAD - 140, PAD + 6);
  let y = PAD + 32;
  ctx.fillStyle = t.fg;
  for (const line of summary) {
    ctx.fillText(line, PAD, y);
    y += 16;
  }
  y += 8;
  for (const row of rows) {
    const k = scaleOf(row);
    let x = PAD;
    const h = Math.max(...row.map((f) => size(f)[1])) * k;
    for (const f of row) {
      const [w0, h0] = size(f);
      ctx.fillStyle = t.fg;
      ctx.font = `600 13px ${FONT}`;
      ctx.textBaseline = 'top';
      ctx.fillText(f.title, x, y, w0 * k);
      if (f.img) {
        ctx.drawImage(f.img, x, y + 20, w0 * k, h0 * k);
        ctx.save();
        ctx.translate(x, y + 20);
        ctx.scale(k, k);
        drawBars(ctx, f.bars, 0, 0, w0, h0, t);
        ctx.restore();
      } else {
        ctx.fillStyle = t.muted;
        ctx.fillText(f.error, x, y + 40);
      }
      x += w0 * k + PAD;
    }
    y += 22 + h + PAD;
  }
  if (cells.length) {
    ctx.fillStyle = t.fg;
    ctx.font = `600 13px ${FONT}`;
    ctx.textBaseline = 'top';
    ctx.fillText(document.querySelector('#card-compare h2').textContent, PAD, y);
    y += 22;
    ctx.font = `11px ${FONT}`;
    const widths = [150, 110];
    const colW = Math.max(34, Math.min(60, (WIDTH - 2 * PAD - 260) / Math.max(1, cells[0].length - 2)));
    for (const r of cells) {
      let x = PAD;
      // A row group's first row has the quantity's name; the others start with the set-up.
      const named = r.length === cells[0].length;
      const cols = named ? r : ['', ...r];
      cols.forEach((c, j) => {
        const w = j < 2 ? widths[j] : colW;
        ctx.fillStyle = j < 2 ? t.fg : c.startsWith('+') ? theme().accent : t.fg;
        ctx.textAlign = j < 2 ? 'left' : 'right';
        ctx.fillText(c, j < 2 ? x : x + w - 4, y, w - 4);
        x += w;
      });
      ctx.textAlign = 'left';
      y += rowH;
    }
  }
  return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the sheet could not be encoded'))), 'image/png'));
}

/** Draws the sheet and downloads it. */
export async function downloadReport() {
  const blob = await reportPng();
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = `gripmap-report-${new Date().toISOString().slice(0, 19).replace(/[:T]/g, '-')}.png`;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
