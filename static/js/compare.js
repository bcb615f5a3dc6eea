// The table of limit differences of a comparison (figures 7.49–7.50 in numbers): per
// speed, each set-up's limit ã_y and curvature gain ρ/δ against the baseline's.

import * as U from './units.js';
import { esc } from './html.js';


function signed(x, digits) {
  if (x == null || !Number.isFinite(x)) return '<td class="none">–</td>';
  const cls = x > 0 ? 'pos' : x < 0 ? 'neg' : '';
  return `<td class="${cls}">${x > 0 ? '+' : ''}${x.toFixed(digits)}</td>`;
}

const plain = (x, digits) => (x == null || !Number.isFinite(x) ? '<td class="none">–</td>' : `<td>${x.toFixed(digits)}</td>`);

/** The baseline's value: an entry's value less its difference, from any entry that has both. */
function baseOf(differences, i, value, diff) {
  for (const d of differences) {
    if (d[value][i] != null && d[diff][i] != null) return d[value][i] - d[diff][i];
  }
  return null;
}

/** The baseline's limit ã_y at speed u, from its own MAP. */
function baseLimit(entry, u) {
  const line = entry.map.lines.constant_speed.find((l) => Math.abs(l.u - u) < 1e-9);
  return line && line.limit ? line.limit.ay : null;
}

/**
 * Renders `differences` (one per non-baseline entry, as /v1/compare answers) into
 * `container`; `scale` colours the speeds as in the figures.
 */
export function renderDifferences(container, entries, differences, scale, units) {
  if (!differences || !differences.length) {
    container.replaceChildren();
    return;
  }
  const u = differences[0].u;
  const base = entries[0].label;
  const ad = units.accDigits();
  const accUnit = units.accLabel();
  const head1 =
    `<th rowspan="2" class="speed">u (${units.speedLabel()})</th>` +
    `<th colspan="${1 + 2 * differences.length}">limit ã<sub>y</sub> (${accUnit})</th>` +
    `<th colspan="${1 + 2 * differences.length}">curvature gain ρ/δ (1/(m·rad))</th>`;
  const group = () => `<th>${esc(base)}</th>` + differences.map((d) => `<th>${esc(d.label)}</th><th>Δ ${esc(d.label)}−${esc(base)}</th>`).join('');
  const rows = u.map((speed, i) => {
    const baseAy = baseLimit(entries[0], speed) ?? baseOf(differences, i, 'limit_ay', 'limit_ay_diff');
    const baseGain = baseOf(differences, i, 'curvature_gain', 'curvature_gain_diff');
    const ay = differences.map((d) => plain(units.acc(d.limit_ay[i]), ad) + signed(units.acc(d.limit_ay_diff[i]), ad)).join('');
    const gain = differences.map((d) => plain(d.curvature_gain[i], 3) + signed(d.curvature_gain_diff[i], 3)).join('');
    const swatch = `<span class="swatch" style="background:${scale.color(speed)}"></span>`;
    return `<tr><td class="speed">${swatch}${U.fmt(units.speed(speed), units.speedDigits())}</td>${plain(units.acc(baseAy), ad)}${ay}${plain(baseGain, 3)}${gain}</tr>`;
  });
  container.innerHTML = `<table class="diff"><thead><tr>${head1}</tr><tr>${group()}${group()}</tr></thead><tbody>${rows.join('')}</tbody></table>`;
}
