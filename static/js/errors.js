// Where the fields of an API error belong: to a set-up of the comparison (its form
// and JSON editor), to the grid form, or to the list under the Compute button.

export const noErrors = () => ({ entries: new Map(), grid: [], other: [], version: 0 });

const GRID = /^(speeds|steer_deg|steer_lines_deg|ay_levels)\b/;

/**
 * Sorts an ApiError's fields. With one set-up (`multi` false) the body was a /v1/map
 * request (`setup.mass`); with several a /v1/compare one (`entries[1].setup.mass`).
 * Entry errors keep the path below the entry (`setup.mass`, `longitudinal_acceleration`).
 */
export function distribute(err, multi) {
  const out = noErrors();
  const add = (k, item) => {
    if (!out.entries.has(k)) out.entries.set(k, []);
    out.entries.get(k).push(item);
  };
  for (const f of err.fields || []) {
    const path = f.path || '';
    const entry = multi ? /^entries\[(\d+)\](?:\.(.*))?$/.exec(path) : /^(setup(?:\..*)?|longitudinal_acceleration|preset|saved)$/.exec(path);
    if (entry) add(multi ? Number(entry[1]) : 0, { ...f, path: (multi ? entry[2] : entry[1]) || '' });
    else if (GRID.test(path)) out.grid.push(f);
    else out.other.push(f);
  }
  if (!(err.fields || []).length) out.other.push({ path: null, message: err.message });
  return out;
}

/** Shows an ApiError's fields at the `.inline-field[data-field]` inputs of `root`; answers the rest. */
export function showFieldErrors(root, fields) {
  const rest = [];
  const at = new Map();
  for (const f of fields) {
    const name = (f.path || '').replace(/\[\d+\]$/, '');
    const el = root.querySelector(`.inline-field[data-field="${name}"]`);
    if (el) at.set(el, [...(at.get(el) || []), f.path === name ? f.message : `${f.path}: ${f.message}`]);
    else rest.push(f);
  }
  for (const el of root.querySelectorAll('.inline-field')) {
    const list = at.get(el) || [];
    el.classList.toggle('has-error', list.length > 0);
    const box = el.querySelector('.field-error');
    if (box) box.textContent = list.join('; ');
    const input = el.querySelector('input');
    if (input) input.toggleAttribute('aria-invalid', list.length > 0);
  }
  return rest;
}
