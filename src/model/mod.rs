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

use num_dual::{Dual64, DualNum, DualSVec, DualSVec64};
use std::ops::{Add, Div, Mul, Sub};

/// Gravitational acceleration g, m/s² (model.md section 1).
pub const GRAVITY: f64 = 9.81;

/// The scalar of the model: `f64`, or a dual number over `f64` for derivatives.
pub trait Scalar: DualNum<Primitive = f64> + Copy + Send + Sync {}

impl<T: DualNum<Primitive = f64> + Copy + Send + Sync> Scalar for T {}

/// The scalar of a vehicle's constants (`S` of [`Vehicle`]): `f64` for every solve,
/// or one of the dual numbers of [`SetUpDual`] that carry derivatives with respect to
/// set-up fields (model.md section 15).
pub trait Param: Scalar {}

impl Param for f64 {}

/// A model scalar `D` that combines with constants of type `S`: any [`Scalar`] with
/// `f64` constants (the solver's path, operation for operation what it was before
/// the constants could be dual), or `S` itself with dual constants.
pub trait Mixed<S>:
    Scalar
    + From<S>
    + Add<S, Output = Self>
    + Sub<S, Output = Self>
    + Mul<S, Output = Self>
    + Div<S, Output = Self>
{
    /// `self^e` for a constant exponent `e` (`powf` for `f64` constants).
    fn pow_param(self, e: S) -> Self;
}

impl<D: Scalar> Mixed<f64> for D {
    #[inline]
    fn pow_param(self, e: f64) -> Self {
        self.powf(e)
    }
}

/// The dual numbers that carry derivatives with respect to set-up fields: a chunk of
/// [`FIELD_CHUNK`] fields at first order (envelope theorem, fixed-δ derivatives), and
/// [`FOLD_STATE`] state slots plus [`FOLD_FIELDS`] fields over an inner first-order
/// dual (the fold's second-order system). Fixed widths keep them `Copy`.
pub trait SetUpDual: Param + Mixed<Self> {}

/// Set-up fields carried per first-order pass.
pub const FIELD_CHUNK: usize = 16;
/// Outer slots of the fold pass used by the extended unknown (five scaled unknowns, δ).
pub const FOLD_STATE: usize = 6;
/// Set-up fields carried per fold pass.
pub const FOLD_FIELDS: usize = 10;
/// First-order derivatives with respect to [`FIELD_CHUNK`] set-up fields.
pub type FieldDual = DualSVec64<FIELD_CHUNK>;
/// First-order derivatives with respect to the extended unknown and
/// [`FOLD_FIELDS`] fields, each also differentiated along one direction (the inner
/// [`Dual64`]): what the fold condition differentiated needs.
pub type FoldDual = DualSVec<Dual64, { FOLD_STATE + FOLD_FIELDS }>;

macro_rules! set_up_dual {
    ($($t:ty),*) => {$(
        impl Param for $t {}
        impl SetUpDual for $t {}
        impl Mixed<$t> for $t {
            #[inline]
            fn pow_param(self, e: $t) -> Self {
                self.powd(e)
            }
        }
    )*};
}
set_up_dual!(FieldDual, FoldDual);

/// `max(x, floor)` on the real part, keeping the derivative of the branch taken.
#[inline]
pub(crate) fn max_re<D: Scalar>(x: D, floor: f64) -> D {
    if x.re() < floor { D::from(floor) } else { x }
}
