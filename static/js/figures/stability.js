// Which parts of a MAP line the car can hold (model.md section 13): a line's drawn
// points split into a stable and an unstable part, and the point where a
// constant-speed line loses stability placed on a figure's axes. Pure: no DOM, no Plotly.

/** Whether a line's `stable` column (true, false or null per point) has an unstable point. */
export function hasUnstable(stable) {
  return Array.isArray(stable) && stable.includes(false);
}

const bad = (stable, k) => stable[k] === false;

/**
 * The kept indices `keep` (increasing, as `thin` answers) with both points either side
 * of every change between stable and unstable added: each segment between two kept
 * points is then wholly stable, wholly unstable, or one change.
 */
export function withChanges(keep, stable) {
  const set = new Set(keep);
  for (let k = 1; k < stable.length; k++) {
    if (bad(stable, k) !== bad(stable, k - 1)) {
      set.add(k - 1);
      set.add(k);
    }
  }
  return [...set].sort((a, b) => a - b);
}

/**
 * The place on a line of the steer angle `delta` (deg) where it loses stability: the
 * segment `{a, b}` (point indices) of `deltas` that holds it and the share `t` of the
 * way from a to b (linear in δ); null when no segment holds it (within 1e-9°). A
 * segment from a stable to an unstable point (of `stable`) is preferred, as the loss
 * lies there (a loss at a grid point also lies in the segment before it).
 */
export function lossPlace(deltas, delta, stable = []) {
  const eps = 1e-9;
  let found = null;
  for (let k = 1; k < deltas.length; k++) {
    const [da, db] = [deltas[k - 1], deltas[k]];
    if (da == null || db == null) continue;
    if (delta >= Math.min(da, db) - eps && delta <= Math.max(da, db) + eps) {
      const t = db === da ? 1 : Math.min(1, Math.max(0, (delta - da) / (db - da)));
      const place = { a: k - 1, b: k, t };
      if (!bad(stable, k - 1) && bad(stable, k)) return place;
      found = found || place;
    }
  }
  return found;
}

/**
 * A line's drawn points in two parts, each a list of items: a point index, null
 * between pieces, or the loss place ({a, b, t} of lossPlace). A segment between two kept
 * points is unstable when either end is (a null `stable` counts as stable: unknown is
 * drawn as before), except the segment where the line loses stability
 * (`lossDelta`, deg; null for none), which is split at the loss place, the end of the
 * stable part and the start of the unstable one.
 */
export function splitStable(keep, stable, deltas, lossDelta = null) {
  const ks = withChanges(keep, stable);
  const parts = { stable: [], unstable: [] };
  const last = { stable: undefined, unstable: undefined };
  const add = (kind, from, to) => {
    const list = parts[kind];
    if (last[kind] !== from) {
      if (list.length) list.push(null);
      list.push(from);
    }
    list.push(to);
    last[kind] = to;
  };
  let loss = lossDelta == null ? null : lossPlace(deltas, lossDelta, stable);
  for (let i = 0; i + 1 < ks.length; i++) {
    const [a, b] = [ks[i], ks[i + 1]];
    const [ua, ub] = [bad(stable, a), bad(stable, b)];
    if (!ua && !ub) add('stable', a, b);
    else if (ua && ub) add('unstable', a, b);
    else if (!ua && ub && loss && b - a === 1 && loss.a === a) {
      add('stable', a, loss);
      add('unstable', loss, b);
      loss = null;
    } else add('unstable', a, b);
  }
  if (ks.length === 1) parts[bad(stable, ks[0]) ? 'unstable' : 'stable'].push(ks[0]);
  return parts;
}

/**
 * The value of the column `q` of `points` at an item of splitStable: the point's, null
 * for null, and at the loss place interpolated linearly in δ, except δ and ã_y, which
 * the loss carries exactly (`loss`: the line's stability_loss).
 */
export function valueAt(points, q, item, loss) {
  if (item == null) return null;
  if (typeof item === 'number') return points[q][item];
  if (loss && q === 'delta_deg') return loss.delta_deg;
  if (loss && q === 'ay') return loss.ay;
  const [va, vb] = [points[q][item.a], points[q][item.b]];
  if (va == null || vb == null) return null;
  return va + (vb - va) * item.t;
}
