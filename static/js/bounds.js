// The bounds of the set-up's fields, read from the served OpenAPI document
// (`GET /openapi.json`, components.schemas.SetUp and the schemas it refers to), never
// copied here: `{min, max, min_exclusive, max_exclusive}` in the API's units.

import { getJSON } from './api.js';

/** The schema `s` with its `$ref` followed (within `doc`). */
function resolve(doc, s) {
  let out = s;
  for (let hops = 0; out && out.$ref && hops < 20; hops++) {
    const path = out.$ref.replace(/^#\//, '').split('/');
    out = path.reduce((o, k) => (o ? o[k] : undefined), doc);
  }
  return out;
}

/** The schema of property `key` of `schema` (through $ref, allOf, oneOf, anyOf). */
function property(doc, schema, key) {
  const s = resolve(doc, schema);
  if (!s) return null;
  if (s.properties && s.properties[key]) return s.properties[key];
  for (const list of [s.allOf, s.oneOf, s.anyOf]) {
    for (const part of list || []) {
      const hit = property(doc, part, key);
      if (hit) return hit;
    }
  }
  return null;
}

/**
 * The bounds of the set-up field at `path` (`front.tire.friction`) in `doc`, or null
 * when the document has none for it. OpenAPI 3.1's numeric exclusiveMinimum and
 * 3.0's boolean flag both read.
 */
export function boundsOf(doc, path, root = 'SetUp') {
  let s = doc?.components?.schemas?.[root];
  for (const key of path.split('.')) {
    s = property(doc, s, key);
    if (!s) return null;
  }
  s = resolve(doc, s);
  const num = (x) => (typeof x === 'number' && Number.isFinite(x) ? x : null);
  const out = { min: num(s.minimum), max: num(s.maximum), min_exclusive: false, max_exclusive: false };
  if (num(s.exclusiveMinimum) != null) [out.min, out.min_exclusive] = [s.exclusiveMinimum, true];
  else if (s.exclusiveMinimum === true) out.min_exclusive = out.min != null;
  if (num(s.exclusiveMaximum) != null) [out.max, out.max_exclusive] = [s.exclusiveMaximum, true];
  else if (s.exclusiveMaximum === true) out.max_exclusive = out.max != null;
  return out.min == null && out.max == null ? null : out;
}

/** Whether `v` lies within bounds `b` (no bounds: always). */
export function within(b, v) {
  if (!b) return true;
  if (b.min != null && (b.min_exclusive ? !(v > b.min) : !(v >= b.min))) return false;
  if (b.max != null && (b.max_exclusive ? !(v < b.max) : !(v <= b.max))) return false;
  return true;
}

/** The served OpenAPI document; null when the server has none. */
export async function loadSchema() {
  try {
    return await getJSON('/openapi.json');
  } catch (err) {
    if (err.status === 404) return null;
    throw err;
  }
}
