// The first thing the page runs (main.js imports it before its other modules but three
// small ones, so in the bundle, static/dist/app.js, it runs first): on a first visit
// (nothing saved) it asks for the default preset's MAP at once, so it is computed
// while the rest of the page starts. main.js takes the request over (`firstMap`): the
// form's request, once the presets are loaded, is the same one, which it checks.

import { postStream } from './api.js';
import { FIRST_PRESET, hasSaved } from './state.js';

/** The first visit's MAP request: `{pending, controller, started, progress(fn)}`, or null. */
export let firstMap = null;

if (!hasSaved()) {
  const controller = new AbortController();
  let onProgress = null;
  const started = performance.now();
  const pending = postStream('/v1/map/stream', { preset: FIRST_PRESET }, { signal: controller.signal, onProgress: (d, t) => onProgress && onProgress(d, t) });
  // main.js reads the outcome (a failure there falls back on its own request).
  pending.catch(() => {});
  firstMap = { pending, controller, started, progress: (fn) => { onProgress = fn; } };
}
