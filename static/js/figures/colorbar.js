// Colour bars beside a figure, in the page (not Plotly's): in the right margin of the
// plot, as tall as its plot area (common.js MARGIN). Changing their ticks, as a change
// of units does, costs a few DOM nodes instead of drawing the figure again.

import { esc } from '../html.js';

const WIDTH = 62; // px, as .cbars in app.css

/** Puts `box` in the right margin of `el`'s plot area, as tall as it. */
function place(box, el) {
  const m = box.margin;
  box.style.top = `${el.offsetTop + m.t}px`;
  box.style.height = `${Math.max(0, el.clientHeight - m.t - m.b)}px`;
  // From the right: never beyond the card, whatever its width.
  box.style.right = `${Math.max(0, box.parentElement.clientWidth - el.offsetLeft - el.clientWidth + m.r - 8 - WIDTH)}px`;
}

// The figures change size with the window (and so their plot areas). (Not under
// node, where the pure modules are tested.)
let pending = 0;
globalThis.window?.addEventListener('resize', () => {
  cancelAnimationFrame(pending);
  pending = requestAnimationFrame(() => {
    for (const box of document.querySelectorAll('.cbars')) {
      const el = document.getElementById(box.dataset.for);
      if (el) place(box, el);
    }
  });
});

/**
 * Draws `bars` (`{title, stops: [[t, colour]], ticks: [[t, text]], y, len}`, `t` and
 * `y`, `len` from 0 at the bottom to 1 at the top of the plot area) beside the
 * figure `el` whose plot area is inside `margin` (px); none removes them. The bars
 * stay on `el.colorBars` (the report draws them).
 */
export function colorBars(el, bars, theme, margin) {
  el.colorBars = bars;
  const card = el.parentElement;
  let box = card.querySelector(`.cbars[data-for="${el.id}"]`);
  if (!bars.length) {
    if (box) box.remove();
    return;
  }
  if (!box) {
    box = document.createElement('div');
    box.className = 'cbars';
    box.dataset.for = el.id;
    box.setAttribute('aria-hidden', 'true');
    card.append(box);
  }
  box.margin = margin;
  place(box, el);
  box.style.color = theme.muted;
  box.innerHTML = bars
    .map((b) => {
      const gradient = b.stops.map(([t, c]) => `${c} ${(100 * t).toFixed(1)}%`).join(', ');
      const ticks = b.ticks
        .filter(([t]) => t >= -1e-9 && t <= 1 + 1e-9)
        .map(([t, text]) => `<span class="tick" style="bottom:${(100 * t).toFixed(2)}%">${esc(text)}</span>`)
        .join('');
      return `<div class="cbar" style="bottom:${(100 * b.y).toFixed(2)}%;height:${(100 * b.len).toFixed(2)}%">` +
        `<div class="cbar-title">${esc(b.title)}</div>` +
        `<div class="cbar-strip" style="background:linear-gradient(to top, ${gradient})"></div>${ticks}</div>`;
    })
    .join('');
}
