// The table of limit differences of a comparison (figures 7.49–7.50 in numbers): one
// row per quantity and set-up (the baseline's value, then each set-up's value and its
// difference from the baseline), one column per speed. Quantities are rows so that
// more of them (the stability issue's stability-loss steer and understeer gradient)
// add rows, not columns; the speeds scroll sideways inside the table, the row names
// stay in view.

import { esc } from './html.js';

/** The baseline's value: an entry's value less its difference, from any entry that has both. */
function baseOf(differences, i, value, diff) {
  for (const d of differences) {
    if (d[value]?.[i] != null && d[diff]?.[i] != null) return d[value][i] - d[diff][i];
  }
  return null;
}

/** The baseline's limit ã_y at speed u, from its own MAP. */
function baseLimit(entry, u) {
  const line = entry.map.lines.constant_speed.find((l) => Math.abs(l.u - u) < 1e-9);
  return line && line.limit ? line.limit.ay : null;
}

/**
 * The quantities of the table: the difference's fields (value, difference), the
 * name and unit shown, the value in the display units, digits. A quantity whose
 * field the answer lacks is left out.
 */
export function quantities(units) {
  return [
    { value: 'limit_ay', diff: 'limit_ay_diff', name: 'limit ã<sub>y</sub>', unit: units.accLabel(), show: (x) => units.acc(x), digits: units.accDigits(), base: baseLimit },
    { value: 'curvature_gain', diff: 'curvature_gain_diff', name: 'curvature gain ρ/δ', unit: '1/(m·rad)', show: (x) => x, digits: 3 },
    { value: 'stability_loss_steer_deg', diff: 'stability_loss_steer_deg_diff', name: 'stability-loss steer δ', unit: 'deg', show: (x) => x, digits: 2 },
    { value: 'understeer_gradient', diff: 'understeer_gradient_diff', name: 'understeer gradient', unit: 'deg/(m/s²)', show: (x) => x, digits: 3 },
  ];
}

const num = (x, digits) => (x == null || !Number.isFinite(x) ? '–' : x.toFixed(digits));

function cell(x, digits, signed = false) {
  if (x == null || !Number.isFinite(x)) return '<td class="none">–</td>';
  if (!signed) return `<td>${num(x, digits)}</td>`;
  const cls = x > 0 ? 'pos' : x < 0 ? 'neg' : '';
  return `<td class="${cls}">${x > 0 ? '+' : ''}${num(x, digits)}</td>`;
}

/**
 * Renders `differences` (one per non-baseline entry, as /v1/compare answers) into
 * `container`; `scale` colours the speeds as in the figures, `units` the display units.
 */
export function renderDifferences(container, entries, differences, scale, units) {
  if (!differences || !differences.length) {
    container.replaceChildren();
    return;
  }
  const u = differences[0].u;
  const base = entries[0].label;
  const head = u.map((speed) => `<th scope="col"><span class="swatch" style="background:${scale.color(speed)}"></span>${num(units.speed(speed), units.speedDigits())}</th>`).join('');
  const groups = quantities(units)
    .filter((q) => differences.some((d) => Array.isArray(d[q.value])))
    .map((q) => {
      const rows = [];
      const baseValues = u.map((speed, i) => (q.base ? q.base(entries[0], speed) : null) ?? baseOf(differences, i, q.value, q.diff));
      const title = `<th scope="rowgroup" class="quantity" rowspan="${1 + 2 * differences.length}">${q.name} <span class="unit">${esc(q.unit)}</span></th>`;
      rows.push(`<tr class="first">${title}<th scope="row" class="who">${esc(base)}</th>${baseValues.map((x) => cell(q.show(x), q.digits)).join('')}</tr>`);
      for (const d of differences) {
        rows.push(`<tr><th scope="row" class="who">${esc(d.label)}</th>${u.map((_, i) => cell(q.show(d[q.value][i]), q.digits)).join('')}</tr>`);
        rows.push(`<tr class="delta"><th scope="row" class="who">Δ ${esc(d.label)}−${esc(base)}</th>${u.map((_, i) => cell(q.show(d[q.diff]?.[i]), q.digits, true)).join('')}</tr>`);
      }
      return `<tbody data-quantity="${q.value}">${rows.join('')}</tbody>`;
    });
  container.innerHTML =
    `<table class="diff"><thead><tr><th class="quantity" scope="col">quantity</th><th class="who" scope="col">u (${esc(units.speedLabel())})</th>${head}</tr></thead>${groups.join('')}</table>`;
}
