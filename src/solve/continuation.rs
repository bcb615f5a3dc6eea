//! Pseudo-arclength continuation of one constant-speed line (model.md section 8): from
//! the straight-running solution at δ = 0, follow the branch as |δ| grows, detect the
//! first turning point in δ (fold), and locate the extrema of ã_y on the way.

use super::newton::{self, Constraint, Solution, tangent};
use super::problem::{DELTA, Problem, Y, YAW_RATE};
use crate::model::tyre::Tyre;

/// How a branch point was found: the start, a continuation step, or a located
/// extremum of ã_y or fold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointRole {
    /// The straight-running solution at δ = 0.
    Start,
    /// An accepted continuation step.
    Step,
    /// A located local maximum of ã_y (tangent yaw-rate component zero).
    AyMaximum,
    /// A located local minimum of ã_y.
    AyMinimum,
    /// The located turning point in δ that ends the primary branch.
    Fold,
}

/// A verified point on the branch with its unit tangent, oriented along the branch.
#[derive(Clone, Copy, Debug)]
pub struct BranchPoint {
    /// Extended scaled unknown.
    pub y: Y,
    /// Unit tangent dy/ds.
    pub tangent: Y,
    /// Largest scaled residual.
    pub residual: f64,
    /// What the point is.
    pub role: PointRole,
}

impl BranchPoint {
    /// The verified solution the point is (no Newton iterations spent on it again).
    pub fn solution(&self) -> Solution {
        Solution {
            y: self.y,
            residual: self.residual,
            iterations: 0,
            state: None,
        }
    }
}

/// Why the primary branch ends; serialised as `fold`, `range` or `no_solution`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum End {
    /// First turning point in δ: the car cannot hold the turn at a larger steer.
    Fold,
    /// The branch reached the end of the requested δ range.
    Range,
    /// No solution could be found beyond the last point.
    NoSolution,
}

impl End {
    /// The name used at the API: `fold`, `range`, `no_solution`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Fold => "fold",
            Self::Range => "range",
            Self::NoSolution => "no_solution",
        }
    }
}

/// The traced primary branch.
#[derive(Clone, Debug)]
pub struct Branch {
    /// Points in branch order, starting at δ = 0; |δ| is non-decreasing except for the
    /// last point, which may lie past the requested end of the range.
    pub points: Vec<BranchPoint>,
    /// Why the branch ends.
    pub end: End,
    /// +1 for a left turn (δ > 0), −1 for a right turn.
    pub direction: f64,
    /// Newton solves made while tracing.
    pub solves: u32,
}

/// The computation was cancelled by the caller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("cancelled")]
pub struct Cancelled;

/// Step-size control of the continuation, in the norm of the scaled unknown `y`.
const INITIAL_STEP: f64 = 0.004;
const MAX_STEP: f64 = 0.02;
const MIN_STEP: f64 = 1e-8;
/// Largest turn of the tangent accepted in one step (cos 8°): guards against jumping
/// to another branch.
const MIN_TANGENT_COS: f64 = 0.990;
const CORRECTOR_ITERATIONS: u32 = 7;

/// Solves straight running at δ = 0 from v = r = Δω = N_X = 0, ω_h = u/r_2.
pub fn straight_running<T: Tyre>(
    problem: &Problem<'_, T>,
) -> Result<Solution, newton::NewtonError> {
    let start = Y::from([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    newton::solve(problem, start, Constraint::Delta(0.0), 40)
}

/// Traces the primary branch from δ = 0 towards `delta_end` (rad, ≠ 0; its sign is the
/// turn direction). `cancelled` is polled once per step.
pub fn trace<T: Tyre>(
    problem: &Problem<'_, T>,
    delta_end: f64,
    cancelled: &dyn Fn() -> bool,
) -> Result<Branch, Cancelled> {
    let direction = if delta_end < 0.0 { -1.0 } else { 1.0 };
    let mut tracer = Tracer {
        problem,
        direction,
        solves: 1,
    };
    let mut branch = Branch {
        points: Vec::new(),
        end: End::NoSolution,
        direction,
        solves: 0,
    };
    let Ok(start) = straight_running(problem) else {
        branch.solves = tracer.solves;
        return Ok(branch);
    };
    let Some(first) = tracer.point(start, &Y::ith(DELTA, direction), PointRole::Start) else {
        branch.solves = tracer.solves;
        return Ok(branch);
    };
    branch.points.push(first);
    let mut step = INITIAL_STEP;
    branch.end = loop {
        if cancelled() {
            return Err(Cancelled);
        }
        let a = *branch
            .points
            .last()
            .expect("the branch holds its start point");
        let Some((b, iterations)) = tracer.step(&a, step) else {
            step *= 0.5;
            if step < MIN_STEP {
                break End::NoSolution;
            }
            continue;
        };
        let (points, end) = tracer.events(&a, b);
        branch.points.extend(points);
        if let Some(end) = end {
            break end;
        }
        if direction * (b.y[DELTA] - delta_end) >= 0.0 {
            break End::Range;
        }
        step = match iterations {
            0..=2 => (step * 1.6).min(MAX_STEP),
            3..=4 => step,
            _ => step * 0.6,
        };
    };
    branch.solves = tracer.solves;
    Ok(branch)
}

/// Shared state of one trace: the problem, the direction and the solve count.
struct Tracer<'p, 'v, T> {
    problem: &'p Problem<'v, T>,
    direction: f64,
    solves: u32,
}

impl<T: Tyre> Tracer<'_, '_, T> {
    /// A branch point at a solution, with its tangent oriented along `reference`.
    fn point(&mut self, s: Solution, reference: &Y, role: PointRole) -> Option<BranchPoint> {
        let (_, jac) = self.problem.jacobian(&s.y);
        let tangent = tangent(&jac, reference)?;
        Some(BranchPoint {
            y: s.y,
            tangent,
            residual: s.residual,
            role,
        })
    }

    /// Solves on the hyperplane orthogonal to `a`'s tangent at distance `sigma`.
    fn on_plane(
        &mut self,
        a: &BranchPoint,
        sigma: f64,
        predictor: Y,
        iterations: u32,
    ) -> Option<Solution> {
        self.solves += 1;
        let constraint = Constraint::Plane {
            normal: a.tangent,
            offset: a.tangent.dot(&a.y) + sigma,
        };
        newton::solve(self.problem, predictor, constraint, iterations).ok()
    }

    /// One predictor–corrector step of length `h` from `a`.
    fn step(&mut self, a: &BranchPoint, h: f64) -> Option<(BranchPoint, u32)> {
        let s = self.on_plane(a, h, a.y + a.tangent * h, CORRECTOR_ITERATIONS)?;
        let b = self.point(s, &a.tangent, PointRole::Step)?;
        (b.tangent.dot(&a.tangent) >= MIN_TANGENT_COS).then_some((b, s.iterations))
    }

    /// The points to append after `a` for an accepted step to `b`: a located fold
    /// replaces `b` and ends the branch; located ã_y extrema are inserted before it.
    fn events(&mut self, a: &BranchPoint, b: BranchPoint) -> (Vec<BranchPoint>, Option<End>) {
        let mut last = b;
        let mut end = None;
        if self.direction * b.tangent[DELTA] <= 0.0 {
            last = self.locate(a, &b, DELTA, PointRole::Fold);
            end = Some(End::Fold);
        }
        let mut points = Vec::with_capacity(2);
        let (ra, rl) = (a.tangent[YAW_RATE], last.tangent[YAW_RATE]);
        if ra * rl < 0.0 {
            let role = if self.direction * ra > 0.0 {
                PointRole::AyMaximum
            } else {
                PointRole::AyMinimum
            };
            points.push(self.locate(a, &last, YAW_RATE, role));
        }
        points.push(last);
        (points, end)
    }

    /// Locates where tangent component `k` vanishes between `a` and `b` (Illinois
    /// regula falsi on the distance along `a`'s tangent). Falls back to the end of the
    /// bracket with the smaller |component| if a corrector fails.
    fn locate(
        &mut self,
        a: &BranchPoint,
        b: &BranchPoint,
        k: usize,
        role: PointRole,
    ) -> BranchPoint {
        let (mut lo, mut f_lo) = (0.0, a.tangent[k]);
        let (mut hi, mut f_hi) = (a.tangent.dot(&(b.y - a.y)), b.tangent[k]);
        let mut best = if f_lo.abs() < f_hi.abs() { *a } else { *b };
        let mut side = 0;
        for _ in 0..60 {
            let sigma = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
            if !sigma.is_finite() || hi - lo <= 1e-13 {
                break;
            }
            let predictor = hermite(a, b, sigma / (hi.max(1e-300)));
            let Some(p) = self
                .on_plane(a, sigma, predictor, 12)
                .and_then(|s| self.point(s, &a.tangent, role))
            else {
                break;
            };
            let f = p.tangent[k];
            best = p;
            if f.abs() < 1e-13 {
                break;
            }
            if f * f_hi > 0.0 {
                (hi, f_hi) = (sigma, f);
                if side == -1 {
                    f_lo *= 0.5;
                }
                side = -1;
            } else {
                (lo, f_lo) = (sigma, f);
                if side == 1 {
                    f_hi *= 0.5;
                }
                side = 1;
            }
        }
        BranchPoint { role, ..best }
    }
}

/// Cubic Hermite interpolation of the branch between `a` and `b` at `lambda` ∈ [0, 1]
/// of the chord: the predictor of every solve between two branch points.
pub fn hermite(a: &BranchPoint, b: &BranchPoint, lambda: f64) -> Y {
    let chord = (b.y - a.y).norm();
    let [h00, h10, h01, h11] = hermite_basis(lambda);
    a.y * h00 + a.tangent * (h10 * chord) + b.y * h01 + b.tangent * (h11 * chord)
}

/// λ ∈ [0, 1] where component `k` of the Hermite curve between `a` and `b` equals
/// `target` (bisection; the component is monotone between branch points).
pub fn hermite_crossing(a: &BranchPoint, b: &BranchPoint, k: usize, target: f64) -> f64 {
    let chord = (b.y - a.y).norm();
    let at = |l: f64| {
        let [h00, h10, h01, h11] = hermite_basis(l);
        a.y[k] * h00 + a.tangent[k] * h10 * chord + b.y[k] * h01 + b.tangent[k] * h11 * chord
    };
    let rising = b.y[k] >= a.y[k];
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if (at(mid) < target) == rising {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn hermite_basis(l: f64) -> [f64; 4] {
    let l2 = l * l;
    let l3 = l2 * l;
    [
        2.0 * l3 - 3.0 * l2 + 1.0,
        l3 - 2.0 * l2 + l,
        -2.0 * l3 + 3.0 * l2,
        l3 - l2,
    ]
}

#[cfg(test)]
mod tests {
    use super::End;

    /// The JSON name of each end is the one the API documents and messages use.
    #[test]
    fn an_end_serialises_as_its_api_name() {
        for end in [End::Fold, End::Range, End::NoSolution] {
            let json = serde_json::to_value(end).expect("serialises");
            assert_eq!(json, end.as_str());
        }
    }
}
