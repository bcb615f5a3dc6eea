// Limits the page enforces, read from the server (never copied here): `GET /v1/limits`
// (`{max_solves, max_body_bytes, max_upload_bytes, compare_entries: {min, max}}`).
// A server without it leaves the page enforcing nothing it does not know: the server
// still refuses, and its error is shown.

import { getJSON } from './api.js';

/** The server's limits; `null` when unknown. */
export const limits = {
  /** Most solves one MAP request may ask for. */
  maxSolves: null,
  /** Most set-ups one comparison may hold. */
  maxEntries: null,
  /** Largest telemetry upload, bytes. */
  maxUploadBytes: null,
};

/** Reads a `/v1/limits` body into `limits`. */
export function applyLimits(body) {
  const n = (x) => (Number.isFinite(x) ? x : null);
  limits.maxSolves = n(body?.max_solves);
  limits.maxUploadBytes = n(body?.max_upload_bytes);
  limits.maxEntries = n(body?.compare_entries?.max);
}

/** Loads the limits; a server without `/v1/limits` leaves them unknown. */
export async function loadLimits() {
  try {
    applyLimits(await getJSON('/v1/limits'));
  } catch (err) {
    if (err.status !== 404) throw err;
  }
  return limits;
}

/** Whether `count` set-ups leave room for `more`. */
export const roomFor = (count, more = 1) => limits.maxEntries == null || count + more <= limits.maxEntries;
