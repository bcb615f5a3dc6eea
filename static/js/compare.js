// The table of limit differences of a comparison (figures 7.49–7.50 in numbers): one
// row per quantity and set-up (the baseline's value, then each set-up's value and its
// difference from the baseline), one column per speed. Quantities are rows so that
// more of them (the stability issue's stability-loss steer and understeer gradient)
// add rows, not columns; the speeds scroll sideways inside the table, the row names
// stay in view.

import { esc } from './html.js';

/** The baseline's value: an entry's value less its difference, from any entry that has both. */
function baseOf(differences, i, q) {
  for (const d of differences) {
    const value = q.get(d)?.[i];
    const diff = q.getDiff(d)?.[i];
    if (value != null && diff != null) return value - diff;
  }
  return null;
}

/** The baseline's limit ã_y at speed u, from its own MAP. */
function baseLimit(entry, u) {
  const line = entry.map.lines.constant_speed.find((l) => Math.abs(l.u - u) < 1e-9);
  return line && line.limit ? line.limit.ay : null;
}

/** The baseline's stability loss (`{delta_deg, ay}` or null) at speed u, from its own MAP. */
function baseLoss(entry, u) {
  const line = entry.map.lines.constant_speed.find((l) => Math.abs(l.u - u) < 1e-9);
  return line ? line.stability_loss : null;
}

/** One quantity read from a difference's member `name` (one value per speed). */
const member = (name) => ({ get: (d) => d[name], getDiff: (d) => d[`${name}_diff`], key: name });

/**
 * The quantities of the table: how to read the value and the difference per speed
 * from a difference, the name and unit shown, the value in the display units,
 * digits. A quantity whose member the answer lacks is left out. The understeer
 * gradient (rad per m/s² in the answer) is one row group per ã_y level of the grid,
 * in degrees per display unit of ã_y (deg/g: the engineer's understeer gradient).
 */
export function quantities(units, entries = []) {
  const levels = entries[0]?.map?.lines?.constant_ay?.map((l) => l.ay) ?? [];
  const perAcc = (x) => (x == null ? null : (x * 180) / Math.PI / units.acc(1));
  return [
    { ...member('limit_ay'), name: 'limit ã<sub>y</sub>', unit: units.accLabel(), show: (x) => units.acc(x), digits: units.accDigits(), base: baseLimit },
    { ...member('curvature_gain'), name: 'curvature gain ρ/δ', unit: '1/(m·rad)', show: (x) => x, digits: 3 },
    { ...member('stability_loss_delta_deg'), name: 'stability-loss steer δ', unit: 'deg', show: (x) => x, digits: 3, base: (e, u) => baseLoss(e, u)?.delta_deg ?? null },
    { ...member('stability_loss_ay'), name: 'stability-loss ã<sub>y</sub>', unit: units.accLabel(), show: (x) => units.acc(x), digits: units.accDigits(), base: (e, u) => baseLoss(e, u)?.ay ?? null },
    ...levels.map((ay, j) => ({
      get: (d) => d.understeer_gradient?.[j],
      getDiff: (d) => d.understeer_gradient_diff?.[j],
      key: `understeer_gradient_${j}`,
      name: `understeer gradient at ã<sub>y</sub> ${esc(units.fmtAcc(ay))}`,
      unit: `deg/${units.accLabel()}`,
      show: perAcc,
      digits: 3,
      base: (e, u) => {
        const points = e.map.lines.constant_ay[j]?.points;
        const i = points?.u?.findIndex((x) => Math.abs(x - u) < 1e-9) ?? -1;
        return i >= 0 ? points.handling_ay?.[i] ?? null : null;
      },
    })),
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
  const groups = quantities(units, entries)
    .filter((q) => differences.some((d) => Array.isArray(q.get(d))))
    .map((q) => {
      const rows = [];
      const baseValues = u.map((speed, i) => (q.base ? q.base(entries[0], speed) : null) ?? baseOf(differences, i, q));
      const title = `<th scope="rowgroup" class="quantity" rowspan="${1 + 2 * differences.length}">${q.name} <span class="unit">${esc(q.unit)}</span></th>`;
      rows.push(`<tr class="first">${title}<th scope="row" class="who">${esc(base)}</th>${baseValues.map((x) => cell(q.show(x), q.digits)).join('')}</tr>`);
      for (const d of differences) {
        rows.push(`<tr><th scope="row" class="who">${esc(d.label)}</th>${u.map((_, i) => cell(q.show(q.get(d)?.[i]), q.digits)).join('')}</tr>`);
        rows.push(`<tr class="delta"><th scope="row" class="who">Δ ${esc(d.label)}−${esc(base)}</th>${u.map((_, i) => cell(q.show(q.getDiff(d)?.[i]), q.digits, true)).join('')}</tr>`);
      }
      return `<tbody data-quantity="${q.key}">${rows.join('')}</tbody>`;
    });
  container.innerHTML =
    `<table class="diff"><thead><tr><th class="quantity" scope="col">quantity</th><th class="who" scope="col">u (${esc(units.speedLabel())})</th>${head}</tr></thead>${groups.join('')}</table>`;
}
