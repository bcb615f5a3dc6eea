// One small store for the page: `state` (the set-ups, the grid, the units, and what
// the form holds that cannot be read yet), `update(fn)` to change it and
// `subscribe(render)` to redraw what depends on it. Renders run after every update, in
// the order they subscribed; each one compares what it last drew with the state and
// redraws only what changed, so no caller has to say what its change touches.

export class Store {
  constructor(state = null) {
    this.state = state;
    this.renders = [];
    this.rendering = false;
    this.again = false;
  }

  /** Calls `fn(state)` (which changes it in place, or answers a new state), then every render. */
  update(fn) {
    const next = fn(this.state);
    if (next !== undefined) this.state = next;
    this.render();
  }

  /** Calls `render(state)` after each update (and now, if there is a state); answers an unsubscribe. */
  subscribe(render) {
    this.renders.push(render);
    if (this.state) render(this.state);
    return () => {
      this.renders = this.renders.filter((r) => r !== render);
    };
  }

  render() {
    // An update made by a render runs the renders again once this pass ends.
    if (this.rendering) {
      this.again = true;
      return;
    }
    this.rendering = true;
    try {
      do {
        this.again = false;
        for (const r of this.renders) r(this.state);
      } while (this.again);
    } finally {
      this.rendering = false;
    }
  }
}

/** A render that runs `draw(value)` only when `select(state)` differs (by JSON) from the last value drawn. */
export function when(select, draw) {
  let last;
  return (state) => {
    const value = select(state);
    const key = JSON.stringify(value);
    if (key === last) return;
    last = key;
    draw(value, state);
  };
}
