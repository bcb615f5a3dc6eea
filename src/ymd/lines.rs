//! The lines of the yaw moment diagram: the δ = 0 spine from β = 0 to every grid β,
//! and each constant-β line from its spine point along the δ grid, by natural
//! continuation (model.md section 16).

use super::problem::{YmdProblem, YmdSolution, Z};
use super::rows::YmdRows;
use crate::map::Point;
use crate::model::tyre::Tyre;
use crate::solve::continuation::{Cancelled, End};

/// Newton iterations allowed from a continuation predictor.
const ITERATIONS: u32 = 12;
/// Newton iterations allowed for the first point (β = δ = 0, from straight running's
/// guess).
const START_ITERATIONS: u32 = 40;
/// Largest continuation step along β or δ between requested points, deg.
const MAX_STEP_DEG: f64 = 1.0;
/// A failed step is halved at most this many times before the line is lost.
const HALVINGS: u32 = 6;

/// One constant-β line, as computed.
#[derive(Clone, Debug)]
pub struct BetaLineRows {
    /// Vehicle slip angle β, deg.
    pub beta_deg: f64,
    /// `range` when every grid δ was reached, `no_solution` when a continuation step
    /// failed (that side of the line ends there).
    pub end: End,
    /// The grid points reached, in increasing δ.
    pub rows: YmdRows,
    /// For each grid δ, the index of its point in `rows`, if solved.
    pub grid: Vec<Option<usize>>,
    /// YMD solves made.
    pub solves: u64,
}

/// Natural continuation in one parameter (β or δ, rad) with a secant predictor.
struct Path {
    /// The last solved parameter and its unknowns.
    last: (f64, Z),
    /// The one before it, for the secant predictor.
    prev: Option<(f64, Z)>,
}

impl Path {
    fn new(at: f64, z: Z) -> Self {
        Self {
            last: (at, z),
            prev: None,
        }
    }

    fn predict(&self, at: f64) -> Z {
        match self.prev {
            Some((p, zp)) if p != self.last.0 => {
                let (l, zl) = self.last;
                zl + (zl - zp) * ((at - l) / (l - p))
            }
            _ => self.last.1,
        }
    }

    /// Continues to `target` in steps of at most `h_max` (rad), halving a failed step;
    /// `solve(start, at)` solves one point. The solution at `target`, or `None` when
    /// a step failed even after halving.
    fn advance(
        &mut self,
        target: f64,
        h_max: f64,
        solve: &mut dyn FnMut(Z, f64) -> Option<YmdSolution>,
    ) -> Option<YmdSolution> {
        let mut h = h_max;
        let mut halvings = 0;
        loop {
            let gap = target - self.last.0;
            let at = if gap.abs() <= h {
                target
            } else {
                self.last.0 + h.copysign(gap)
            };
            match solve(self.predict(at), at) {
                Some(s) => {
                    self.prev = Some(self.last);
                    self.last = (at, s.z);
                    if at == target {
                        return Some(s);
                    }
                }
                None => {
                    halvings += 1;
                    if halvings > HALVINGS {
                        return None;
                    }
                    h *= 0.5;
                }
            }
        }
    }
}

/// The continuation step between requested values of a grid with step `step_deg`.
fn step_rad(step_deg: f64) -> f64 {
    step_deg.min(MAX_STEP_DEG).to_radians()
}

/// Indices of `values` on one side of 0 (`sign` > 0: ≥ 0 ascending; < 0: < 0
/// descending), in the order continuation from 0 meets them.
fn side(values: &[f64], sign: f64) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..values.len())
        .filter(|&k| {
            if sign > 0.0 {
                values[k] >= 0.0
            } else {
                values[k] < 0.0
            }
        })
        .collect();
    idx.sort_by(|&a, &b| (sign * values[a]).total_cmp(&(sign * values[b])));
    idx
}

/// The δ = 0 points of every grid β (deg), reached by continuation along δ = 0 from
/// β = 0 (also for grid values that do not include 0), and the solves made. A β past
/// a failure on its side has no point.
pub fn spine<T: Tyre>(
    problem: &YmdProblem<'_, T>,
    betas_deg: &[f64],
    step_deg: f64,
) -> (Vec<Option<YmdSolution>>, u64) {
    let mut solves = 1;
    let mut out = vec![None; betas_deg.len()];
    // Straight running: β = δ = 0, v = r = Δω = N_X = ṙ = 0, from ω_h = u/r_2.
    let guess = Z::from([0.0, 1.0, 0.0, 0.0, 0.0]);
    let Some(origin) = problem.solve(guess, 0.0, 0.0, START_ITERATIONS) else {
        return (out, solves);
    };
    let mut solve = |start: Z, beta: f64| {
        solves += 1;
        problem.solve(start, beta, 0.0, ITERATIONS)
    };
    let h = step_rad(step_deg);
    for sign in [1.0, -1.0] {
        let mut path = Path::new(0.0, origin.z);
        for k in side(betas_deg, sign) {
            let target = betas_deg[k].to_radians();
            let s = if betas_deg[k] == 0.0 {
                Some(origin)
            } else {
                path.advance(target, h, &mut solve)
            };
            match s {
                Some(s) => out[k] = Some(s),
                None => break,
            }
        }
    }
    (out, solves)
}

/// The constant-β line at `beta_deg` from its δ = 0 point `start` along the grid
/// `deltas_deg` (deg, increasing, with step `step_deg`), its points reported at
/// exactly the grid values. `cancelled` is polled at every grid point.
pub fn beta_line<T: Tyre>(
    problem: &YmdProblem<'_, T>,
    beta_deg: f64,
    start: Option<YmdSolution>,
    deltas_deg: &[f64],
    step_deg: f64,
    cancelled: &dyn Fn() -> bool,
) -> Result<BetaLineRows, Cancelled> {
    let beta = beta_deg.to_radians();
    let mut solves = 0;
    let mut at = vec![None; deltas_deg.len()];
    let mut end = End::NoSolution;
    if let Some(origin) = start {
        end = End::Range;
        let h = step_rad(step_deg);
        let mut solve = |z: Z, delta: f64| {
            solves += 1;
            problem.solve(z, beta, delta, ITERATIONS)
        };
        for sign in [1.0, -1.0] {
            let mut path = Path::new(0.0, origin.z);
            for k in side(deltas_deg, sign) {
                if cancelled() {
                    return Err(Cancelled);
                }
                let s = if deltas_deg[k] == 0.0 {
                    Some(origin)
                } else {
                    path.advance(deltas_deg[k].to_radians(), h, &mut solve)
                };
                match s {
                    Some(s) => at[k] = Some(s),
                    None => {
                        end = End::NoSolution;
                        break;
                    }
                }
            }
        }
    }
    let mut rows = YmdRows::default();
    let grid = at
        .iter()
        .zip(deltas_deg)
        .map(|(s, &delta_deg)| {
            let s = s.as_ref()?;
            let index = rows.len();
            rows.push(point(problem, s, beta_deg, delta_deg), problem, s);
            Some(index)
        })
        .collect();
    Ok(BetaLineRows {
        beta_deg,
        end,
        rows,
        grid,
        solves,
    })
}

/// The reported point of a YMD solution at (`beta_deg`, `delta_deg`), which it
/// reports exactly.
fn point<T: Tyre>(
    problem: &YmdProblem<'_, T>,
    s: &YmdSolution,
    beta_deg: f64,
    delta_deg: f64,
) -> Point {
    let (x, r_dot) = problem.si(&s.z, beta_deg.to_radians());
    let mut p = Point::unsteady(
        problem.vehicle,
        problem.u,
        problem.ax_pseudo,
        x,
        delta_deg.to_radians(),
        r_dot,
        s.residual,
    );
    p.beta_deg = beta_deg;
    p.delta_deg = delta_deg;
    p
}
