//! The vehicle model of model.md sections 3–6, pure and generic over the scalar type
//! so that forward-mode automatic differentiation (num-dual) gives exact Jacobians.
//!
//! - [`tyre`]: the [`tyre::Tyre`] trait and the v1 Magic Formula on theoretical slip.
//! - [`suspension`]: roll and lateral load transfer with compliant tyres (section 5).
//! - [`differential`]: open, locked and limited-slip laws (section 6).
//! - [`vehicle`]: the steady-state residual R1–R5 (section 3).

pub mod differential;
pub mod suspension;
pub mod tyre;
pub mod vehicle;

pub use vehicle::{Equilibrium, Rates, Vehicle, WheelState};

use num_dual::DualNum;

/// Gravitational acceleration g, m/s² (model.md section 1).
pub const GRAVITY: f64 = 9.81;

/// The scalar of the model: `f64`, or a dual number over `f64` for derivatives.
pub trait Scalar: DualNum<Primitive = f64> + Copy + Send + Sync {}

impl<T: DualNum<Primitive = f64> + Copy + Send + Sync> Scalar for T {}

/// `max(x, floor)` on the real part, keeping the derivative of the branch taken.
#[inline]
pub(crate) fn max_re<D: Scalar>(x: D, floor: f64) -> D {
    if x.re() < floor { D::from(floor) } else { x }
}
