//! Tyres: the force law behind a trait, so that other models (a Magic Formula 6.x read
//! from a `.tir` file) drop in without touching the vehicle model.

mod magic;
pub mod tir;

pub use magic::MagicFormulaV1;

use super::Scalar;

/// A tyre's steady-state force law in the wheel frame.
pub trait Tyre: Send + Sync {
    /// Longitudinal and lateral force `(F_x, F_y)` in N, in the wheel frame, for the
    /// vertical load `z` (N, negative when the wheel has lifted off), camber `gamma`
    /// (rad, model.md section 1 sign) and theoretical slips `sigma_x`, `sigma_y`
    /// (dimensionless, (7.10)).
    fn forces<D: Scalar>(&self, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D);
}
