//! Tyres: the force law behind a trait, so that other models (a Magic Formula 6.x read
//! from a `.tir` file) drop in without touching the vehicle model.

pub mod curves;
pub mod library;
mod magic;
mod magic_formula;
pub mod tir;

pub use magic::MagicFormulaV1;
pub use magic_formula::{MagicFormula6, MfError, MfOptions, SCALING_NAMES};

use super::{FieldDual, FoldDual, Mixed, Scalar};

/// The side of the car a wheel is on (model.md section 3: j = 1 left, j = 2 right).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WheelSide {
    /// j = 1, y > 0.
    Left,
    /// j = 2, y < 0.
    Right,
}

/// A tyre's steady-state force law in the wheel frame.
pub trait Tyre: Send + Sync {
    /// Longitudinal and lateral force `(F_x, F_y)` in N, in the wheel frame, for the
    /// vertical load `z` (N, negative when the wheel has lifted off), camber `gamma`
    /// (rad, model.md section 1 sign) and theoretical slips `sigma_x`, `sigma_y`
    /// (dimensionless, (7.10)), on a wheel on `side` (a tyre measured on one side is
    /// mirrored on the other; the section 4 tyre ignores it).
    fn forces<D: Scalar>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D);

    /// Whether the tyre is used outside the range its model was fitted on, for the
    /// same inputs as [`Tyre::forces`] (model.md section 12's `tire_outside_range`). A
    /// model without a fitted range (the section 4 tyre) never is.
    fn outside_range(
        &self,
        side: WheelSide,
        z: f64,
        gamma: f64,
        sigma_x: f64,
        sigma_y: f64,
    ) -> bool {
        let _ = (side, z, gamma, sigma_x, sigma_y);
        false
    }
}

/// The tyre models behind one type, so front and rear axles may carry different ones.
#[derive(Clone, Debug)]
pub enum AnyTyre {
    /// The section 4 tyre on the theoretical slip.
    TheoreticalSlip(MagicFormulaV1),
    /// A Magic Formula 6.1 / 6.2 tyre read from a `.tir` file (section 12).
    MagicFormula(Box<MagicFormula6>),
}

impl Tyre for AnyTyre {
    fn forces<D: Scalar>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D) {
        match self {
            Self::TheoreticalSlip(t) => t.forces(side, z, gamma, sigma_x, sigma_y),
            Self::MagicFormula(t) => t.forces(side, z, gamma, sigma_x, sigma_y),
        }
    }

    fn outside_range(
        &self,
        side: WheelSide,
        z: f64,
        gamma: f64,
        sigma_x: f64,
        sigma_y: f64,
    ) -> bool {
        match self {
            Self::TheoreticalSlip(t) => t.outside_range(side, z, gamma, sigma_x, sigma_y),
            Self::MagicFormula(t) => t.outside_range(side, z, gamma, sigma_x, sigma_y),
        }
    }
}

/// A tyre's force law with constants of type `S` (model.md section 15): every
/// [`Tyre`] with `f64` constants, and the tyres of a vehicle whose constants carry
/// derivatives with respect to set-up fields ([`SetUpTyre`]).
pub trait TyreLaw<S>: Send + Sync {
    /// As [`Tyre::forces`], for a scalar `D` that combines with the constants.
    fn law<D: Mixed<S>>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D);
}

impl<T: Tyre> TyreLaw<f64> for T {
    #[inline]
    fn law<D: Mixed<f64>>(
        &self,
        side: WheelSide,
        z: D,
        gamma: D,
        sigma_x: D,
        sigma_y: D,
    ) -> (D, D) {
        self.forces(side, z, gamma, sigma_x, sigma_y)
    }
}

/// A tyre whose parameters are set-up fields with derivatives (`S` a dual number):
/// the section 4 tyre with every parameter, a Magic Formula 6.x tyre with its
/// pressure and the λ scalings LMUX, LMUY, LKX, LKY (its other coefficients as read).
#[derive(Clone, Debug)]
pub enum SetUpTyre<S> {
    /// The section 4 tyre on the theoretical slip.
    TheoreticalSlip(MagicFormulaV1<S>),
    /// A Magic Formula 6.1 / 6.2 tyre read from a `.tir` file (section 12).
    MagicFormula(Box<MagicFormula6<S>>),
}

macro_rules! set_up_tyre {
    ($($t:ty),*) => {$(
        impl TyreLaw<$t> for SetUpTyre<$t> {
            #[inline]
            fn law<D: Mixed<$t>>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D) {
                match self {
                    Self::TheoreticalSlip(t) => t.law(side, z, gamma, sigma_x, sigma_y),
                    Self::MagicFormula(t) => t.law(side, z, gamma, sigma_x, sigma_y),
                }
            }
        }
    )*};
}
set_up_tyre!(FieldDual, FoldDual);
