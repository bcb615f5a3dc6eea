//! One constant-speed problem: the residual of a vehicle at fixed forward speed and
//! pseudo longitudinal acceleration, as a function of the extended unknown
//! `y = [v/u, r l/u, ω_h r_2/u, Δω r_2/u, N_X/(m g l), δ]` (δ in rad).

use crate::model::tyre::Tyre;
use crate::model::{Equilibrium, Vehicle};
use nalgebra::{SMatrix, SVector};
use num_dual::{DualSVec64, jacobian};

/// Extended unknown: five scaled unknowns and the road-wheel steer δ (rad).
pub type Y = SVector<f64, 6>;
/// Scaled residuals R1–R5.
pub type F = SVector<f64, 5>;
/// Jacobian of the scaled residuals with respect to `y`.
pub type Jac = SMatrix<f64, 5, 6>;

/// Index of δ in `y`.
pub const DELTA: usize = 5;
/// Index of the scaled yaw rate r l/u in `y`.
pub const YAW_RATE: usize = 1;

/// A vehicle at one forward speed `u` (m/s) and pseudo longitudinal acceleration
/// `ax_pseudo` (m/s²).
#[derive(Clone, Copy, Debug)]
pub struct Problem<'a, T> {
    /// The model.
    pub vehicle: &'a Vehicle<T>,
    /// Forward speed, m/s (> 0).
    pub u: f64,
    /// Pseudo longitudinal acceleration a_x^p, m/s².
    pub ax_pseudo: f64,
}

impl<T: Tyre> Problem<'_, T> {
    /// Scaled residuals at `y`, in f64.
    #[inline]
    pub fn residual(&self, y: &Y) -> F {
        let r = self.vehicle.scaled_residual(
            self.u,
            self.ax_pseudo,
            [y[0], y[1], y[2], y[3], y[4]],
            y[DELTA],
        );
        F::from(r)
    }

    /// Scaled residuals at `y` with the model's state there (wheels, accelerations,
    /// unscaled residuals), in f64: the same numbers as [`Self::residual`], to the
    /// bit (the unknowns are unscaled by the same products, the residuals scaled by
    /// the same quotients), and the same state as [`Vehicle::equilibrium`] at
    /// [`Self::si`]`(y)`. Newton keeps the state of its last evaluation so that a
    /// reported point does not evaluate the model at its solution once more.
    #[inline]
    pub fn evaluate(&self, y: &Y) -> (F, Equilibrium<f64>) {
        let (x, delta) = self.si(y);
        let state = self.vehicle.equilibrium(self.u, self.ax_pseudo, x, delta);
        let rs = self.vehicle.residual_scale();
        let f = F::from([0, 1, 2, 3, 4].map(|k| state.residual[k] / rs[k]));
        (f, state)
    }

    /// Scaled residuals and their exact Jacobian (one pass of a 6-wide dual number).
    #[inline]
    pub fn jacobian(&self, y: &Y) -> (F, Jac) {
        jacobian(
            |z: SVector<DualSVec64<6>, 6>| {
                let r = self.vehicle.scaled_residual(
                    self.u,
                    self.ax_pseudo,
                    [z[0], z[1], z[2], z[3], z[4]],
                    z[DELTA],
                );
                SVector::<DualSVec64<6>, 5>::from(r)
            },
            y,
        )
    }

    /// Largest scaled residual at `y` (model.md section 3), `INFINITY` if not finite.
    pub fn residual_norm(&self, y: &Y) -> f64 {
        inf_norm(&self.residual(y))
    }

    /// Converts scaled `y` to SI unknowns `[v, r, ω_h, Δω, N_X]` and δ (rad).
    pub fn si(&self, y: &Y) -> ([f64; 5], f64) {
        let s = self.vehicle.unknown_scale(self.u);
        ([0, 1, 2, 3, 4].map(|k| y[k] * s[k]), y[DELTA])
    }

    /// The scaled yaw rate `r l/u` of a lateral acceleration `ay = u r` (m/s²).
    pub fn scaled_yaw_rate(&self, ay: f64) -> f64 {
        ay / self.u / self.vehicle.unknown_scale(self.u)[YAW_RATE]
    }

    /// The lateral acceleration u r (m/s²) of a scaled state.
    pub fn ay(&self, y: &Y) -> f64 {
        y[YAW_RATE] * self.vehicle.unknown_scale(self.u)[YAW_RATE] * self.u
    }
}

/// Largest absolute component; `INFINITY` when any is not finite.
pub fn inf_norm<const N: usize>(v: &SVector<f64, N>) -> f64 {
    v.iter()
        .try_fold(0.0_f64, |m, x| x.is_finite().then(|| m.max(x.abs())))
        .unwrap_or(f64::INFINITY)
}
