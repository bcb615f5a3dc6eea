// The first thing the page runs (main.js imports it before its other modules but three
// small ones, so in the bundle, static/dist/app.js, it runs first): on a first visit
// (nothing saved) it asks at once for the default preset's MAP on its own grid, which
// the server computes once and keeps (`GET /v1/presets/{id}/map`: the answer of the
// form's request, brotli-compressed once). main.js takes the request over
// (`firstMap`): the form's request, once the presets are loaded, is the same one,
// which it checks.

import { getJSON } from './api.js';
import { FIRST_PRESET, hasSaved } from './state.js';

/** The first visit's MAP request: `{pending, controller, started}`, or null. */
export let firstMap = null;

if (!hasSaved()) {
  const controller = new AbortController();
  const started = performance.now();
  const pending = getJSON(`/v1/presets/${encodeURIComponent(FIRST_PRESET)}/map`, controller.signal);
  // main.js reads the outcome (a failure there falls back on its own request).
  pending.catch(() => {});
  firstMap = { pending, controller, started };
}
