// Colours and line styles shared by every figure: one colour per speed (the same in
// all figures), one line style per compared set-up, and the theme read from CSS.

/** Line dash of the k-th set-up: the baseline solid, then dashed, dotted, dash-dot. */
export const ENTRY_DASHES = ['solid', 'dash', 'dot', 'dashdot'];
export const entryDash = (k) => ENTRY_DASHES[k % ENTRY_DASHES.length];

/** Colour and marker of the k-th set-up where a figure tells set-ups apart by them (Limits). */
export const ENTRY_COLORS = ['#1f6feb', '#d9480f', '#2f9e44', '#ae3ec9', '#f08c00', '#0c8599', '#c2255c', '#5c940d'];
export const ENTRY_SYMBOLS = ['circle', 'square', 'diamond', 'triangle-up', 'triangle-down', 'pentagon', 'hexagon', 'star-square'];
export const entryColor = (k) => ENTRY_COLORS[k % ENTRY_COLORS.length];
export const entrySymbol = (k) => ENTRY_SYMBOLS[k % ENTRY_SYMBOLS.length];

/** SVG stroke-dasharray matching ENTRY_DASHES, for the page's own keys. */
export const ENTRY_DASHARRAY = ['', '6 4', '1.5 3', '6 3 1.5 3'];

export function isDark() {
  return window.matchMedia('(prefers-color-scheme: dark)').matches;
}

const themes = new Map();

/**
 * The theme colours the CSS defines, for the colour scheme in use (read once per
 * scheme: reading computed styles makes the browser restyle a page just changed,
 * and every figure asks).
 */
export function theme() {
  const dark = isDark();
  if (!themes.has(dark)) themes.set(dark, readTheme(dark));
  return themes.get(dark);
}

function readTheme(dark) {
  const css = getComputedStyle(document.documentElement);
  const v = (name) => css.getPropertyValue(name).trim();
  return {
    bg: v('--card'),
    fg: v('--fg'),
    muted: v('--muted'),
    grid: v('--grid'),
    line: v('--line'),
    ayLine: v('--ay-line'),
    steerLine: v('--steer-line'),
    accent: v('--accent'),
    dark,
  };
}

// Turbo (Mikhailov, 2019), polynomial fit; clipped at both ends, where its dark blue
// and dark red disappear on dark and light backgrounds.
function turbo(t) {
  const r = 0.13572138 + t * (4.6153926 + t * (-42.66032258 + t * (132.13108234 + t * (-152.94239396 + t * 59.28637943))));
  const g = 0.09140261 + t * (2.19418839 + t * (4.84296658 + t * (-14.18503333 + t * (4.27729857 + t * 2.82956604))));
  const b = 0.1066733 + t * (12.64194608 + t * (-60.58204836 + t * (110.36276771 + t * (-89.90310912 + t * 27.34824973))));
  return [r, g, b].map((c) => Math.max(0, Math.min(1, c)));
}

function rgb([r, g, b]) {
  return `rgb(${Math.round(r * 255)}, ${Math.round(g * 255)}, ${Math.round(b * 255)})`;
}

/** Colour at t in [0, 1] of the speed scale, darkened on light backgrounds. */
function speedColorAt(t) {
  const c = turbo(0.1 + 0.8 * Math.max(0, Math.min(1, t)));
  // The scale's yellows and greens are too light on white: darken there.
  const k = isDark() ? 1 : 0.82;
  return rgb(c.map((x) => x * k));
}

/** Maps speeds (m/s) to colours over the range [lo, hi] of a result's speeds. */
export class SpeedScale {
  constructor(speeds) {
    this.lo = Math.min(...speeds);
    this.hi = Math.max(...speeds);
  }
  t(u) {
    return this.hi > this.lo ? (u - this.lo) / (this.hi - this.lo) : 0.5;
  }
  color(u) {
    return speedColorAt(this.t(u));
  }
  /** A Plotly colorscale of the same colours. */
  colorscale() {
    return Array.from({ length: 11 }, (_, k) => [k / 10, speedColorAt(k / 10)]);
  }
}

/** Colours of the constant-steer lines: one hue, light to dark with δ. */
export function steerColor(delta, lo, hi) {
  const t = hi > lo ? (delta - lo) / (hi - lo) : 0.5;
  const [from, to] = isDark() ? [[0.32, 0.45, 0.68], [0.78, 0.9, 1.0]] : [[0.5, 0.64, 0.84], [0.05, 0.2, 0.45]];
  return rgb(from.map((f, k) => f + (to[k] - f) * t));
}

/** A Plotly colorscale matching steerColor. */
export function steerColorscale() {
  return [0, 0.5, 1].map((t) => [t, steerColor(t, 0, 1)]);
}
