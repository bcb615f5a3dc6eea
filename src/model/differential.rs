//! Differential laws, the residual R5 of model.md section 6.

use super::{Mixed, Param};
use crate::setup;
use std::f64::consts::FRAC_PI_2;

/// A differential law with its constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Differential<S = f64> {
    /// Equal torques: F_x21 = F_x22.
    Open,
    /// Equal wheel speeds: Δω = 0.
    Locked,
    /// Torque bias (7.25)–(7.26), valid in power-on and power-off.
    LimitedSlip {
        /// ln η_h (η_h the internal efficiency).
        ln_efficiency: S,
        /// χ, s.
        sharpness: S,
    },
}

impl Differential {
    /// The law of a set-up's differential.
    pub fn new(d: &setup::Differential) -> Self {
        Self::from_fields(d, &mut |_, v| v)
    }
}

impl<S: Param> Differential<S> {
    /// [`Differential::new`] with each set-up field read through `field(path, value)`
    /// (paths as `driveline.differential.efficiency`).
    pub fn from_fields(d: &setup::Differential, field: &mut dyn FnMut(&str, f64) -> S) -> Self {
        match *d {
            setup::Differential::Open => Self::Open,
            setup::Differential::Locked => Self::Locked,
            setup::Differential::LimitedSlip {
                efficiency,
                sharpness,
            } => Self::LimitedSlip {
                ln_efficiency: field("driveline.differential.efficiency", efficiency).ln(),
                sharpness: field("driveline.differential.sharpness", sharpness),
            },
        }
    }

    /// R5 measured as a force, N, from the rear longitudinal forces `fx21`, `fx22` (N,
    /// wheel frame) and the half speed difference `delta_omega` (rad/s).
    /// `locked_force_scale` is m g r_2/(1 m/s) (N s/rad), which turns the locked law
    /// Δω = 0 into a force for the acceptance test and for Newton's scaling.
    #[inline]
    pub fn residual<D: Mixed<S>>(
        &self,
        fx21: D,
        fx22: D,
        delta_omega: D,
        locked_force_scale: S,
    ) -> D {
        match *self {
            Self::Open => fx22 - fx21,
            Self::Locked => delta_omega * locked_force_scale,
            Self::LimitedSlip {
                ln_efficiency,
                sharpness,
            } => {
                // ζ = atan(χ Δω)/(π/2); s = F_t/sqrt(F_t² + (1 N)²); R5 = F_x22 − η^(ζ s) F_x21
                let zeta = (delta_omega * sharpness).atan() / FRAC_PI_2;
                let total = fx21 + fx22;
                let sign = total / (total * total + 1.0).sqrt();
                fx22 - (zeta * sign * ln_efficiency).exp() * fx21
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lsd(efficiency: f64) -> Differential {
        Differential::new(&setup::Differential::LimitedSlip {
            efficiency,
            sharpness: 1000.0,
        })
    }

    #[test]
    fn open_law_is_equal_torques() {
        assert_eq!(Differential::Open.residual(100.0, 100.0, 3.0, 1.0), 0.0);
        assert_eq!(Differential::Open.residual(100.0, 150.0, 3.0, 1.0), 50.0);
    }

    #[test]
    fn locked_law_is_equal_speeds_as_a_force() {
        assert_eq!(
            Differential::Locked.residual::<f64>(100.0, -50.0, 0.0, 2000.0),
            0.0
        );
        assert_eq!(
            Differential::Locked.residual::<f64>(0.0, 0.0, 0.5, 2000.0),
            1000.0
        );
    }

    #[test]
    fn limited_slip_power_on_gives_less_drive_to_the_faster_wheel() {
        // Right wheel faster (Δω > 0), driving (F_t > 0): F_x22 = η F_x21 when saturated.
        let d = lsd(0.4);
        let fx21 = 1000.0;
        let fx22 = 0.4 * fx21;
        // ζ = atan(1000)/(π/2) ≈ 0.9994, so the bias is within 0.1 % of η.
        let r = d.residual::<f64>(fx21, fx22, 1.0, 1.0);
        assert!(r.abs() < 1e-3 * fx22, "{r}");
        // and not satisfied by equal forces
        assert!(d.residual::<f64>(fx21, fx21, 1.0, 1.0) > 0.5 * fx21);
    }

    #[test]
    fn limited_slip_power_off_gives_more_braking_to_the_faster_wheel() {
        // Braking (F_t < 0), right wheel faster: F_x22 = F_x21/η, more braking.
        let d = lsd(0.4);
        let fx21 = -400.0;
        let fx22 = fx21 / 0.4;
        let r = d.residual::<f64>(fx21, fx22, 1.0, 1.0);
        assert!(r.abs() < 1e-3 * fx22.abs(), "{r}");
    }

    #[test]
    fn limited_slip_with_full_efficiency_is_open() {
        let d = lsd(1.0);
        for dw in [-2.0, 0.0, 0.01, 5.0] {
            assert_eq!(d.residual::<f64>(300.0, 500.0, dw, 1.0), 200.0);
        }
    }
}
