//! Solves on a traced branch: the point at a given δ (grid points, constant-steer
//! lines) or at a given ã_y (constant-ã_y lines), each a true solution of the
//! equilibrium with that quantity fixed, predicted from the branch around it.

use super::continuation::{Branch, BranchPoint, PointRole, hermite, hermite_crossing};
use super::newton::{self, Constraint, NewtonError, Solution, tangent};
use super::problem::{DELTA, Problem, Y, YAW_RATE};
use crate::model::tyre::Tyre;

/// Newton iterations allowed from a branch predictor.
const ITERATIONS: u32 = 12;

/// Why a point on the branch could not be given.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum RefineError {
    /// The branch does not reach the requested value.
    #[error("not on the primary branch")]
    OutOfReach,
    /// Newton failed from the branch predictor.
    #[error(transparent)]
    Newton(#[from] NewtonError),
    /// Newton converged to a solution off the primary branch.
    #[error("converged off the primary branch")]
    OffBranch,
}

/// The primary-branch solution at road-wheel steer `delta` (rad). The branch must
/// have been traced in the direction of `delta`; points past a fold are out of reach.
pub fn at_delta<T: Tyre>(
    problem: &Problem<'_, T>,
    branch: &Branch,
    delta: f64,
) -> Result<Solution, RefineError> {
    let d = branch.direction;
    let reach = |p: &BranchPoint| d * p.y[DELTA];
    let points = &branch.points;
    // Before the fold |δ| grows along the branch, so the points are sorted in d·δ.
    let i = points.partition_point(|p| reach(p) < d * delta);
    if i == points.len() || points.is_empty() {
        return Err(RefineError::OutOfReach);
    }
    if i == 0 || reach(&points[i]) == d * delta {
        return Ok(points[i].solution());
    }
    let (a, b) = (&points[i - 1], &points[i]);
    let predictor = hermite(a, b, hermite_crossing(a, b, DELTA, delta));
    let s = newton::solve(problem, predictor, Constraint::Delta(delta), ITERATIONS)?;
    check_on_branch(problem, a, b, &s, DELTA, d)?;
    Ok(s)
}

/// The first primary-branch solution (in branch order) with scaled yaw rate
/// `yaw_rate` = r l/u, i.e. the first crossing of a constant-ã_y level.
pub fn at_yaw_rate<T: Tyre>(
    problem: &Problem<'_, T>,
    branch: &Branch,
    yaw_rate: f64,
    delta_end: f64,
) -> Result<Solution, RefineError> {
    let d = branch.direction;
    let target = d * yaw_rate;
    let points = &branch.points;
    let within = |y: &Y| d * y[DELTA] <= d * delta_end;
    for (a, b) in points.iter().zip(points.iter().skip(1)) {
        if !within(&a.y) {
            break;
        }
        let (ra, rb) = (d * a.y[YAW_RATE], d * b.y[YAW_RATE]);
        if ra >= target || rb < target {
            continue;
        }
        if rb == target {
            return Ok(b.solution());
        }
        let predictor = hermite(a, b, hermite_crossing(a, b, YAW_RATE, yaw_rate));
        let s = newton::solve(
            problem,
            predictor,
            Constraint::YawRate(yaw_rate),
            ITERATIONS,
        )?;
        check_on_branch(problem, a, b, &s, YAW_RATE, d)?;
        if !within(&s.y) {
            return Err(RefineError::OutOfReach);
        }
        return Ok(s);
    }
    Err(RefineError::OutOfReach)
}

/// A solution found between branch points `a` and `b` with component `k` fixed is on
/// the branch when it lies near the segment and, where the segment ends at a fold or an
/// extremum of component `k`, the branch is still moving forward in `k` there.
fn check_on_branch<T: Tyre>(
    problem: &Problem<'_, T>,
    a: &BranchPoint,
    b: &BranchPoint,
    s: &Solution,
    k: usize,
    direction: f64,
) -> Result<(), RefineError> {
    let chord = (b.y - a.y).norm();
    let near = (s.y - a.y).norm() <= 1.5 * chord + 1e-9 && (s.y - b.y).norm() <= 1.5 * chord + 1e-9;
    if !near {
        return Err(RefineError::OffBranch);
    }
    let turning = matches!(
        b.role,
        PointRole::Fold | PointRole::AyMaximum | PointRole::AyMinimum
    );
    if turning {
        let (_, jac) = problem.jacobian(&s.y);
        let t = tangent(&jac, &a.tangent).ok_or(RefineError::OffBranch)?;
        if direction * t[k] * (direction * a.tangent[k]).signum() < 0.0 {
            return Err(RefineError::OffBranch);
        }
    }
    Ok(())
}
