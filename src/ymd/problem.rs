//! One point of the yaw moment diagram (model.md section 16): at forward speed u,
//! pseudo longitudinal acceleration a_x^p, vehicle slip angle β (v = u·β, β in rad)
//! and road-wheel steer δ, the car in longitudinal and lateral equilibrium but not in
//! yaw. The unknowns are (r, ω_h, Δω, N_X, ṙ); the residuals are those of the
//! transient (section 13, [`Vehicle::transient`]) with u̇ = v̇ = 0: R1, R2 with
//! a_y = u r, R3 = N − J_z ṙ (J_z ṙ also in the axle-force split), R4, R5.
//!
//! Solved in the scaled unknowns `z = [r l/u, ω_h r_2/u, Δω r_2/u, N_X/(m g l),
//! J_z ṙ/(m g l)]` (the last is C_N), with the residuals scaled as the steady state's.

use nalgebra::{SMatrix, SVector};
use num_dual::{DualSVec64, jacobian};

use crate::model::tyre::Tyre;
use crate::model::{Rates, Scalar, Vehicle};
use crate::solve::ACCEPT;
use crate::solve::problem::inf_norm;

/// Scaled unknowns `[r l/u, ω_h r_2/u, Δω r_2/u, N_X/(m g l), J_z ṙ/(m g l)]`.
pub type Z = SVector<f64, 5>;

/// Newton stops once the scaled residual is below this (well inside [`ACCEPT`]).
const TOLERANCE: f64 = 1e-12;

/// The YMD residual of one vehicle at one speed.
#[derive(Clone, Copy, Debug)]
pub struct YmdProblem<'a, T> {
    /// The model.
    pub vehicle: &'a Vehicle<T>,
    /// Forward speed u, m/s (> 0).
    pub u: f64,
    /// Pseudo longitudinal acceleration a_x^p, m/s².
    pub ax_pseudo: f64,
}

/// A verified YMD point: its scaled unknowns and largest scaled residual.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YmdSolution {
    /// Scaled unknowns.
    pub z: Z,
    /// Largest scaled residual (≤ [`ACCEPT`]).
    pub residual: f64,
}

impl<T: Tyre> YmdProblem<'_, T> {
    /// Scale factors from `z` to SI `[r, ω_h, Δω, N_X, ṙ]`.
    pub fn scale(&self) -> [f64; 5] {
        let s = self.vehicle.unknown_scale(self.u);
        [s[1], s[2], s[3], s[4], s[4] / self.vehicle.yaw_inertia]
    }

    /// The SI unknowns of the steady-state model `[v, r, ω_h, Δω, N_X]` and ṙ (rad/s²)
    /// of scaled unknowns `z` at slip angle `beta` (rad).
    pub fn si(&self, z: &Z, beta: f64) -> ([f64; 5], f64) {
        let s = self.scale();
        let x = [0, 1, 2, 3, 4].map(|k| z[k] * s[k]);
        ([self.u * beta, x[0], x[1], x[2], x[3]], x[4])
    }

    /// The scaled unknowns of a state `x = [v, r, ω_h, Δω, N_X]` (SI; v is not one of
    /// them) with yaw acceleration `r_dot` (rad/s²).
    pub fn scaled(&self, x: &[f64; 5], r_dot: f64) -> Z {
        let s = self.scale();
        Z::from([
            x[1] / s[0],
            x[2] / s[1],
            x[3] / s[2],
            x[4] / s[3],
            r_dot / s[4],
        ])
    }

    /// The scaled residuals at `z`, slip angle `beta` and steer `delta` (rad), generic
    /// over the scalar so that β and δ can be differentiated too.
    pub fn residual_generic<D: Scalar>(&self, z: [D; 5], beta: D, delta: D) -> [D; 5] {
        let s = self.scale();
        let x = [0, 1, 2, 3, 4].map(|k| z[k] * s[k]);
        let rates = Rates {
            u_dot: D::from(0.0),
            v_dot: D::from(0.0),
            r_dot: x[4],
        };
        self.vehicle.scaled_transient(
            D::from(self.u),
            self.ax_pseudo,
            [beta * self.u, x[0], x[1], x[2], x[3]],
            delta,
            rates,
        )
    }

    /// The scaled residuals in f64.
    pub fn residual(&self, z: &Z, beta: f64, delta: f64) -> SVector<f64, 5> {
        SVector::from(self.residual_generic([z[0], z[1], z[2], z[3], z[4]], beta, delta))
    }

    /// The scaled residuals and their exact Jacobian with respect to `(z, β, δ)`
    /// (columns 0–4 the unknowns, 5 β in rad, 6 δ in rad), from one 7-wide dual pass.
    pub fn jacobian(&self, z: &Z, beta: f64, delta: f64) -> (SVector<f64, 5>, SMatrix<f64, 5, 7>) {
        let w = SVector::<f64, 7>::from([z[0], z[1], z[2], z[3], z[4], beta, delta]);
        jacobian(
            |w: SVector<DualSVec64<7>, 7>| {
                SVector::from(self.residual_generic([w[0], w[1], w[2], w[3], w[4]], w[5], w[6]))
            },
            &w,
        )
    }

    /// The Jacobian with respect to `z` alone (one 5-wide dual pass).
    fn jacobian_z(&self, z: &Z, beta: f64, delta: f64) -> SMatrix<f64, 5, 5> {
        jacobian(
            |w: SVector<DualSVec64<5>, 5>| {
                SVector::from(self.residual_generic(
                    [w[0], w[1], w[2], w[3], w[4]],
                    beta.into(),
                    delta.into(),
                ))
            },
            z,
        )
        .1
    }

    /// Damped Newton at (`beta`, `delta`) (rad) from `start`, with at most
    /// `max_iterations` Jacobians; the point only if it passes the acceptance test of
    /// model.md section 3 (largest scaled residual ≤ 1e-9, in f64).
    pub fn solve(
        &self,
        start: Z,
        beta: f64,
        delta: f64,
        max_iterations: u32,
    ) -> Option<YmdSolution> {
        let mut z = start;
        let mut norm = inf_norm(&self.residual(&z, beta, delta));
        for _ in 0..max_iterations {
            if norm <= TOLERANCE {
                break;
            }
            let f = self.residual(&z, beta, delta);
            let step = self.jacobian_z(&z, beta, delta).lu().solve(&(-f))?;
            if !step.iter().all(|x| x.is_finite()) {
                return None;
            }
            // Backtracking: the first fraction of the step that reduces the residual.
            let mut lambda = 1.0;
            loop {
                let trial = z + step * lambda;
                let n = inf_norm(&self.residual(&trial, beta, delta));
                if n < norm * (1.0 - 0.25 * lambda) || n <= TOLERANCE {
                    z = trial;
                    norm = n;
                    break;
                }
                lambda *= 0.5;
                if lambda < 1.0 / 64.0 {
                    return None;
                }
            }
            if norm <= ACCEPT && step.amax() < 1e-13 {
                break;
            }
        }
        (norm <= ACCEPT).then_some(YmdSolution { z, residual: norm })
    }

    /// The total derivatives of the yaw moment N = J_z ṙ (N m per rad) with respect to
    /// β (δ held) and δ (β held) at a solved point, (r, ω_h, Δω, N_X, ṙ) re-solved:
    /// dz/dp = −(∂R/∂z)⁻¹ ∂R/∂p (implicit-function theorem, exact Jacobian). `None`
    /// where ∂R/∂z is singular.
    pub fn moment_derivatives(&self, z: &Z, beta: f64, delta: f64) -> Option<[f64; 2]> {
        let (_, jac) = self.jacobian(z, beta, delta);
        let g_z: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
        let g_p: SMatrix<f64, 5, 2> = jac.fixed_columns::<2>(5).into_owned();
        let dz = g_z.lu().solve(&(-g_p))?;
        // z[4] = N/(m g l)
        let moment_scale = self.vehicle.weight() * self.vehicle.wheelbase;
        let d = [dz[(4, 0)] * moment_scale, dz[(4, 1)] * moment_scale];
        d.iter().all(|x| x.is_finite()).then_some(d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::presets::preset;

    /// The 7-wide Jacobian's unknown columns are the 5-wide one's, and its β and δ
    /// columns match central differences of the residual.
    #[test]
    fn jacobian_columns_are_the_derivatives() {
        let setup = &preset("formula").expect("formula").setup;
        let vehicle = Vehicle::new(setup);
        let p = YmdProblem {
            vehicle: &vehicle,
            u: 40.0,
            ax_pseudo: 0.0,
        };
        let z = Z::from([0.05, 1.0, 0.001, 0.002, 0.01]);
        let (beta, delta) = (-0.01, 0.02);
        let (_, jac) = p.jacobian(&z, beta, delta);
        let jz = p.jacobian_z(&z, beta, delta);
        assert_eq!(jac.fixed_columns::<5>(0).into_owned(), jz);
        let h = 1e-6;
        for (col, (db, dd)) in [(5, (h, 0.0)), (6, (0.0, h))] {
            let fd = (p.residual(&z, beta + db, delta + dd)
                - p.residual(&z, beta - db, delta - dd))
                / (2.0 * h);
            for k in 0..5 {
                assert!(
                    (fd[k] - jac[(k, col)]).abs() <= 1e-6 * (1.0 + fd[k].abs()),
                    "column {col} row {k}: {} vs {}",
                    jac[(k, col)],
                    fd[k]
                );
            }
        }
    }
}
