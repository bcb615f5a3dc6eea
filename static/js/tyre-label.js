// What the page calls the tyre of an axle (the set-up form, the Tyres tab): the
// theoretical-slip tyre by its friction, a built-in Magic Formula tyre by its name, an
// uploaded `.tir` by its FITTYP and FNOMIN (read off the text: the server parses the
// file; this only labels it).

import { compact } from './units.js';

/** Whether `tire` (an axle's tyre object) is a Magic Formula tyre. */
export const isMagicFormula = (tire) => tire != null && tire.model === 'magic_formula';

/** The value of `key` in a `.tir` text (first occurrence, comment stripped), or null. */
export function tirValue(text, key) {
  const m = new RegExp(`^\\s*${key}\\s*=\\s*([^$\\r\\n]*)`, 'mi').exec(text || '');
  if (!m) return null;
  const v = m[1].trim().replace(/^'(.*)'$/, '$1').trim();
  return v === '' ? null : v;
}

/**
 * A short label of `tire`: "theoretical slip, μ 1.6", "Race slick (MF 6.1)",
 * "uploaded .tir (FITTYP 61, FNOMIN 4000 N)", with " at 140 kPa" for a pressure set;
 * `names`: built-in tyre id → display name (GET /v1/tires); `fileName`: the name of the
 * uploaded file, when the page knows it.
 */
export function tyreLabel(tire, names = new Map(), fileName = null) {
  if (!isMagicFormula(tire)) {
    const mu = tire && typeof tire.friction === 'number' ? `, μ ${compact(tire.friction)}` : '';
    return `theoretical slip${mu}`;
  }
  let label;
  if (tire.tir_id != null) {
    label = names.get(tire.tir_id) || tire.tir_id;
  } else {
    const facts = [['FITTYP', ''], ['FNOMIN', ' N']]
      .map(([key, unit]) => [key, tirValue(tire.tir, key), unit])
      .filter(([, v]) => v != null)
      .map(([key, v, unit]) => `${key} ${v}${unit}`);
    label = `${fileName || 'uploaded .tir'}${facts.length ? ` (${facts.join(', ')})` : ''}`;
  }
  const kPa = typeof tire.pressure === 'number' ? ` at ${compact(tire.pressure / 1000)} kPa` : '';
  return label + kPa;
}
