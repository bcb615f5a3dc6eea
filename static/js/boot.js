// The first thing the page runs (main.js imports it before its other modules but three
// small ones, so in the bundle, static/dist/app.js, it runs first): on a first visit
// (nothing saved) it asks at once for the default preset's MAP on its own grid, which
// the server computes once and keeps (`GET /v1/presets/{id}/map`: the answer of the
// form's request, brotli-compressed once), with the columns the figures draw only
// (FIGURE_POINTS: a third of the bytes to read and parse). main.js takes the request
// over (`firstMap`): the form's request, once the presets are loaded, is the same
// one, which it checks; a download asks for the whole answer (`whole`).

import { getJSON } from './api.js';
import { FIGURE_POINTS, FIRST_PRESET, hasSaved } from './state.js';

/** The first visit's MAP request: `{pending, controller, started, whole}`, or null. */
export let firstMap = null;

if (!hasSaved()) {
  const controller = new AbortController();
  const started = performance.now();
  const path = `/v1/presets/${encodeURIComponent(FIRST_PRESET)}/map`;
  const pending = getJSON(`${path}?points=${FIGURE_POINTS.join(',')}`, controller.signal);
  // main.js reads the outcome (a failure there falls back on its own request).
  pending.catch(() => {});
  /** The same MAP with every point quantity. */
  const whole = () => getJSON(path);
  firstMap = { pending, controller, started, whole };
}
