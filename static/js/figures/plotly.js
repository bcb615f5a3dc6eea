// Plotly, in two of its partial bundles (scripts/refresh-plotly.sh): the basic one
// (scatter traces: every 2-D figure), preloaded by index.html and run once the page
// has asked for its first MAP, so it compiles while the server computes; and the gl3d
// one (scatter3d, mesh3d), a second, whole Plotly that only the handling surface uses,
// fetched the first time that figure is (nearly) on screen. Both set
// `window.Plotly`: the 3-D one is taken from there and the basic one put back.

const BASIC_URL = '/static/vendor/plotly-basic.min.js?v=4.1.1';
const GL3D_URL = '/static/vendor/plotly-gl3d.min.js?v=4.1.1';

let basic = null; // a promise of the 2-D Plotly
let gl3d = null; // a promise of the 3-D Plotly

/** Runs the script at `url`; resolves with the `Plotly` it defined. */
function load(url, restore) {
  return new Promise((resolve, reject) => {
    const script = document.createElement('script');
    script.src = url;
    script.onload = () => {
      const loaded = globalThis.Plotly;
      if (restore) globalThis.Plotly = restore;
      if (loaded && loaded !== restore) resolve(loaded);
      else reject(new Error(`${url} defined no Plotly`));
    };
    script.onerror = () => reject(new Error(`cannot load ${url}`));
    document.head.append(script);
  });
}

/** Retries on the next call after a failure. */
function once(promise, forget) {
  promise.catch(forget);
  return promise;
}

/** The Plotly of the 2-D figures, loaded on first use. */
export function plotly2d() {
  if (!basic) basic = once(load(BASIC_URL, null), () => { basic = null; });
  return basic;
}

/** The Plotly of the 3-D figure, loaded on first use (after the 2-D one). */
export function plotly3d() {
  if (!gl3d) gl3d = once(plotly2d().then((two) => load(GL3D_URL, two)), () => { gl3d = null; });
  return gl3d;
}
