// Display units. Everything inside the page is SI, as the API is; a `Units` (made from
// the state's `{speed, acc}` choice, passed to whatever draws) turns values into the
// units chosen with the toggles (speed: m/s or km/h; ã_y: m/s² or g) and back.

export const G = 9.81;

/** A number with `digits` decimals, trailing zeros kept; '–' for null. */
export function fmt(x, digits = 2) {
  if (x == null || !Number.isFinite(x)) return '–';
  const s = x.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s; // no "-0.0"
}

/** A compact number for inputs: up to 6 significant digits, no trailing zeros. */
export function compact(x) {
  if (x == null || !Number.isFinite(x)) return '';
  const s = Number.parseFloat(x.toPrecision(6));
  return String(s);
}

/** The two choices of the toggles: `{speed: 'ms' | 'kmh', acc: 'ms2' | 'g'}`. */
export const SI = Object.freeze({ speed: 'ms', acc: 'ms2' });

export class Units {
  constructor({ speed = 'ms', acc = 'ms2' } = SI) {
    this.speedUnit = speed === 'kmh' ? 'kmh' : 'ms';
    this.accUnit = acc === 'g' ? 'g' : 'ms2';
    /** Names the choice (caches and Plotly's uirevision key on it). */
    this.key = `${this.speedUnit}-${this.accUnit}`;
    /** Display value per SI value. */
    this.speedFactor = this.speedUnit === 'kmh' ? 3.6 : 1;
    this.accFactor = this.accUnit === 'g' ? 1 / G : 1;
  }

  /** Speed (m/s) in the display unit. */
  speed(u) {
    return u == null ? null : u * this.speedFactor;
  }

  /** A display speed back in m/s. */
  speedSI(v) {
    return v == null ? null : v / this.speedFactor;
  }

  speedLabel() {
    return this.speedUnit === 'kmh' ? 'km/h' : 'm/s';
  }

  speedDigits() {
    return this.speedUnit === 'kmh' ? 0 : 1;
  }

  /** Acceleration (m/s²) in the display unit. */
  acc(a) {
    return a == null ? null : a * this.accFactor;
  }

  /** A display acceleration back in m/s². */
  accSI(v) {
    return v == null ? null : v / this.accFactor;
  }

  accLabel() {
    return this.accUnit === 'g' ? 'g' : 'm/s²';
  }

  /** Digits after the point suited to the unit of ã_y. */
  accDigits() {
    return this.accUnit === 'g' ? 3 : 2;
  }

  fmtSpeed(u) {
    return `${fmt(this.speed(u), this.speedDigits())} ${this.speedLabel()}`;
  }

  fmtAcc(a) {
    return `${fmt(this.acc(a), this.accDigits())} ${this.accLabel()}`;
  }
}

/**
 * A whole number with comma groups, 12,345 (not toLocaleString: its
 * first call loads the locale data, a quarter of a second on a slow machine).
 */
export function thousands(n) {
  return String(Math.round(n)).replace(/\B(?=(\d{3})+(?!\d))/g, ',');
}
