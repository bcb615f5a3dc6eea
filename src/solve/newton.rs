//! Damped Newton on the scaled unknowns, with one linear side condition that makes the
//! extended system square: fixed δ, fixed yaw rate, or the pseudo-arclength hyperplane.

use super::problem::{DELTA, F, Jac, Problem, Y, YAW_RATE, inf_norm};
use crate::model::Equilibrium;
use crate::model::tyre::Tyre;
use nalgebra::{SMatrix, SVector};

/// Largest scaled residual at which a point is accepted (model.md section 3).
pub const ACCEPT: f64 = 1e-9;
/// Newton stops once the scaled residual is below this (well inside [`ACCEPT`]).
const TOLERANCE: f64 = 1e-12;

/// The sixth equation `c · y = b` closing the five residuals.
#[derive(Clone, Copy, Debug)]
pub enum Constraint {
    /// δ = value (rad).
    Delta(f64),
    /// Scaled yaw rate r l/u = value (constant ã_y at constant speed).
    YawRate(f64),
    /// `normal · y = offset` (pseudo-arclength hyperplane).
    Plane {
        /// Unit normal, the branch tangent.
        normal: Y,
        /// Offset of the plane.
        offset: f64,
    },
}

impl Constraint {
    fn row(&self) -> Y {
        match *self {
            Self::Delta(_) => Y::ith(DELTA, 1.0),
            Self::YawRate(_) => Y::ith(YAW_RATE, 1.0),
            Self::Plane { normal, .. } => normal,
        }
    }

    fn value(&self, y: &Y) -> f64 {
        match *self {
            Self::Delta(d) => y[DELTA] - d,
            Self::YawRate(r) => y[YAW_RATE] - r,
            Self::Plane { normal, offset } => normal.dot(y) - offset,
        }
    }

    /// Puts a fixed component exactly on its value (removes rounding of the update).
    fn project(&self, y: &mut Y) {
        match *self {
            Self::Delta(d) => y[DELTA] = d,
            Self::YawRate(r) => y[YAW_RATE] = r,
            Self::Plane { .. } => {}
        }
    }
}

/// A converged, verified solution.
#[derive(Clone, Copy, Debug)]
pub struct Solution {
    /// The extended unknown.
    pub y: Y,
    /// Largest scaled residual, ≤ [`ACCEPT`].
    pub residual: f64,
    /// Newton iterations (Jacobian evaluations) used.
    pub iterations: u32,
    /// The model's state at `y` (f64, [`Problem::evaluate`]) when the solver's last
    /// evaluation was there, so that the reported point need not evaluate it again;
    /// `None` for a solution rebuilt from a stored branch point.
    pub state: Option<Equilibrium<f64>>,
}

/// Why a solve failed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum NewtonError {
    /// No convergence within the iteration budget.
    #[error("Newton did not converge (scaled residual {0:.3e})")]
    NotConverged(f64),
    /// The extended Jacobian is singular.
    #[error("singular Jacobian")]
    Singular,
}

/// Solves the five residuals plus `constraint` from `start`, with at most
/// `max_iterations` Jacobian evaluations.
pub fn solve<T: Tyre>(
    problem: &Problem<'_, T>,
    start: Y,
    constraint: Constraint,
    max_iterations: u32,
) -> Result<Solution, NewtonError> {
    let mut y = start;
    constraint.project(&mut y);
    // The state of every accepted evaluation is kept: the one of the returned `y` is
    // what its reported point needs (the last evaluation is at the returned `y`).
    let (mut f, mut state) = problem.evaluate(&y);
    let mut norm = merit(&f, &constraint, &y);
    if norm <= TOLERANCE {
        return Ok(Solution {
            y,
            residual: norm,
            iterations: 0,
            state: Some(state),
        });
    }
    let row = constraint.row();
    for iteration in 1..=max_iterations {
        let (_, jac) = problem.jacobian(&y);
        let step =
            newton_step(&jac, &row, &f, constraint.value(&y)).ok_or(NewtonError::Singular)?;
        // Backtracking: accept the first fraction of the step that reduces the residual.
        let mut lambda = 1.0;
        loop {
            let mut trial = y + step * lambda;
            constraint.project(&mut trial);
            let (f_trial, state_trial) = problem.evaluate(&trial);
            let n_trial = merit(&f_trial, &constraint, &trial);
            if n_trial < norm * (1.0 - 0.25 * lambda) || n_trial <= TOLERANCE {
                y = trial;
                f = f_trial;
                state = state_trial;
                norm = n_trial;
                break;
            }
            lambda *= 0.5;
            if lambda < 1.0 / 64.0 {
                return Err(NewtonError::NotConverged(norm));
            }
        }
        if norm <= TOLERANCE || (norm <= ACCEPT && step.amax() < 1e-13) {
            return Ok(Solution {
                y,
                residual: norm,
                iterations: iteration,
                state: Some(state),
            });
        }
    }
    if norm <= ACCEPT {
        return Ok(Solution {
            y,
            residual: norm,
            iterations: max_iterations,
            state: Some(state),
        });
    }
    Err(NewtonError::NotConverged(norm))
}

/// The residual norm Newton drives down: the five residuals and the side condition.
fn merit(f: &F, constraint: &Constraint, y: &Y) -> f64 {
    inf_norm(f).max(constraint.value(y).abs())
}

/// The Newton step of the square system `[J; cᵀ] Δy = −[f; g]`.
fn newton_step(jac: &Jac, row: &Y, f: &F, g: f64) -> Option<Y> {
    let a = extended(jac, row);
    let mut rhs = SVector::<f64, 6>::zeros();
    rhs.fixed_rows_mut::<5>(0).copy_from(&(-f));
    rhs[5] = -g;
    a.lu()
        .solve(&rhs)
        .filter(|s| s.iter().all(|x| x.is_finite()))
}

/// `[J; rowᵀ]`, the 6×6 extended Jacobian.
pub fn extended(jac: &Jac, row: &Y) -> SMatrix<f64, 6, 6> {
    let mut a = SMatrix::<f64, 6, 6>::zeros();
    a.fixed_rows_mut::<5>(0).copy_from(jac);
    a.set_row(5, &row.transpose());
    a
}

/// Unit tangent of the solution curve `F(y) = 0` at a point with Jacobian `jac`,
/// oriented along `reference` (positive dot product).
pub fn tangent(jac: &Jac, reference: &Y) -> Option<Y> {
    let a = extended(jac, reference);
    let t = a.lu().solve(&Y::ith(5, 1.0))?;
    let n = t.norm();
    (n.is_finite() && n > 0.0).then(|| t / n)
}
