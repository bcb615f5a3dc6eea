//! The linearisation of a steady state that every reported point carries: its
//! constant-speed modes (model.md section 13) and the gradients of its maps (section
//! 14), both from one Jacobian of the scaled transient residuals with respect to
//! (v, r, ω_h, Δω, N_X, v̇, u, δ) at zero rates: a 7-wide dual pass for all but u and
//! a single dual for u (a dual u makes every product with it a dual product: the two
//! passes cost about half of one 8-wide pass, 3.1 against 5.7 µs in
//! `cargo bench --bench solver -- linearise`). The ṙ column is not differentiated:
//! J_z ṙ enters the residuals only beside N_X (see [`yaw_acceleration_column`]). The point's own values come from its f64
//! evaluation, not from this one's real part: num-dual divides by multiplying with
//! the reciprocal, which rounds differently, and the reported steady state must not
//! change by a bit.

use nalgebra::{SMatrix, SVector};
use num_dual::{Dual64, DualSVec64};

use super::gradients::{self, Gradients};
use super::stability::{self, ConstantSpeedModes, StabilityError};
use crate::model::tyre::Tyre;
use crate::model::{Rates, Vehicle};

/// The linearisation of one steady state.
#[derive(Clone, Copy, Debug)]
pub struct Linearisation {
    /// The two constant-speed modes, or why they are not defined.
    pub modes: Result<ConstantSpeedModes, StabilityError>,
    /// The six gradients; `None` at δ = 0 and where the Jacobian is singular.
    pub gradients: Option<Gradients>,
}

/// Width of the Jacobian: the five unknowns, v̇, u and δ (u's column from a pass of
/// its own).
const WIDTH: usize = 8;
/// The dual number of the main pass: the five unknowns, v̇ and δ.
type D = DualSVec64<7>;
/// δ's place in the main pass.
const STEER_SEED: usize = 6;
/// Columns of the Jacobian after the five unknowns.
const V_DOT: usize = 5;
const SPEED: usize = 6;
const STEER: usize = 7;
/// Index of N_X among the unknowns, and of R3 (yaw) and R4 (N_X) among the residuals.
const N_X: usize = 4;
const R_YAW: usize = 2;
const R_NX: usize = 3;

/// The linearisation at the steady state `x = [v, r, ω_h, Δω, N_X]` (SI) of forward
/// speed `u` (m/s), road-wheel steer `delta` (rad) and pseudo longitudinal
/// acceleration `ax_pseudo` (m/s²): the same numbers as [`stability::constant_speed`]
/// and [`gradients::gradients`].
pub fn linearise<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Linearisation {
    let seed = |value: f64, k: usize| D::from_re(value).derivative(k);
    let rates = Rates {
        u_dot: D::from_re(0.0),
        v_dot: seed(0.0, V_DOT),
        r_dot: D::from_re(0.0),
    };
    // u as a constant here: a dual u makes every product with it a dual product, so
    // its column costs less as a pass of its own (a single dual number) below.
    let eq = vehicle.transient(
        D::from_re(u),
        ax_pseudo,
        [0, 1, 2, 3, 4].map(|k| seed(x[k], k)),
        seed(delta, STEER_SEED),
        rates,
    );
    let scale = vehicle.residual_scale();
    let mut jac = SMatrix::<f64, 5, WIDTH>::zeros();
    for (k, r) in eq.residual.iter().enumerate() {
        let row = r.eps.unwrap_generic(nalgebra::Const::<7>, nalgebra::U1) / scale[k];
        for c in 0..=V_DOT {
            jac[(k, c)] = row[c];
        }
        jac[(k, STEER)] = row[STEER_SEED];
    }
    let by_u = vehicle.transient(
        Dual64::from_re(u).derivative(),
        ax_pseudo,
        x.map(Dual64::from_re),
        Dual64::from_re(delta),
        Rates::zero(),
    );
    for (k, r) in by_u.residual.iter().enumerate() {
        jac[(k, SPEED)] = r.eps / scale[k];
    }
    let n_x = jac.column(N_X).into_owned();
    let r_dot = yaw_acceleration_column(vehicle.yaw_inertia, &scale, &n_x);
    // States (v, r), then the algebraic unknowns (v̇, ṙ, ω_h, Δω, N_X).
    let constant_speed = SMatrix::<f64, 5, 7>::from_columns(&[
        jac.column(0).into_owned(),
        jac.column(1).into_owned(),
        jac.column(V_DOT).into_owned(),
        r_dot,
        jac.column(2).into_owned(),
        jac.column(3).into_owned(),
        n_x,
    ]);
    let j_x: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
    let j_p =
        SMatrix::<f64, 5, 2>::from_columns(&[SPEED, STEER].map(|k| jac.column(k).into_owned()));
    Linearisation {
        modes: stability::constant_speed_from_jacobian(&constant_speed),
        gradients: gradients::from_jacobian(vehicle, u, x, delta, &j_x, &j_p),
    }
}

/// ∂R/∂ṙ of the scaled residuals from their ∂R/∂N_X column `n_x` (`scale` is
/// [`Vehicle::residual_scale`], `yaw_inertia` J_z in kg m²). In the transient
/// (model.md section 13) ṙ enters only as J_z ṙ: in the axle forces
/// Y1 = (… + J_z ṙ − N_X)/l and Y2 = (… − J_z ṙ + N_X)/l, where N_X enters as −J_z ṙ
/// does, and in R3 (−J_z ṙ); N_X enters besides only R4 (+N_X). So
/// ∂R/∂ṙ = −J_z (∂R/∂N_X − e4) − J_z e3, unscaled. The test
/// `the_yaw_acceleration_column_is_the_derivative` differentiates it to check.
fn yaw_acceleration_column(
    yaw_inertia: f64,
    scale: &[f64; 5],
    n_x: &SVector<f64, 5>,
) -> SVector<f64, 5> {
    let mut column = -n_x * yaw_inertia;
    column[R_NX] += yaw_inertia / scale[R_NX];
    column[R_YAW] -= yaw_inertia / scale[R_YAW];
    column
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{Target, solve_point};
    use crate::setup::presets::preset;
    use num_dual::jacobian;

    /// The steady states the tests linearise: a car with a locked differential (every
    /// unknown coupled), one with a limited-slip one, one with downforce; both sides
    /// and δ = 0.
    fn cases() -> Vec<(&'static str, f64, f64, Vehicle, [f64; 5])> {
        let mut out = Vec::new();
        for (id, u) in [
            ("formula", 40.0),
            ("road", 25.0),
            ("gp2", 50.0),
            ("formula-mf", 40.0),
        ] {
            let setup = &preset(id).expect("a preset").setup;
            for delta_deg in [0.0, 1.0, -2.0] {
                let p = solve_point(setup, u, 0.5, Target::SteerDeg(delta_deg), &|| false)
                    .expect("solved");
                let x = [p.v, p.r, p.omega_h, p.delta_omega, p.n_x];
                out.push((id, u, delta_deg, Vehicle::new(setup), x));
            }
        }
        out
    }

    /// One Jacobian gives the modes and gradients the separate evaluations give, to
    /// rounding.
    #[test]
    fn agrees_with_the_separate_evaluations() {
        for (id, u, delta_deg, vehicle, x) in cases() {
            let delta = delta_deg.to_radians();
            let one = linearise(&vehicle, u, 0.5, x, delta);
            let modes = stability::constant_speed(&vehicle, u, 0.5, x, delta).expect("modes");
            let both = one.modes.expect("modes");
            for (a, b) in both.eigenvalues.iter().zip(modes.eigenvalues) {
                approx::assert_relative_eq!(a.re, b.re, max_relative = 1e-12);
                approx::assert_relative_eq!(a.im, b.im, max_relative = 1e-12, epsilon = 1e-12);
            }
            let g = gradients::gradients(&vehicle, u, 0.5, x, delta);
            assert_eq!(
                one.gradients.is_none(),
                delta_deg == 0.0,
                "{id} {delta_deg}"
            );
            if let (Some(a), Some(b)) = (one.gradients, g) {
                for (a, b) in [
                    (a.rho_ay, b.rho_ay),
                    (a.rho_delta_v, b.rho_delta_v),
                    (a.beta_ay, b.beta_ay),
                    (a.beta_delta_v, b.beta_delta_v),
                    (a.handling_ay, b.handling_ay),
                    (a.handling_lrho, b.handling_lrho),
                ] {
                    approx::assert_relative_eq!(a, b, max_relative = 1e-12);
                }
            }
        }
    }

    /// The ṙ column built from the N_X column is the derivative with respect to ṙ:
    /// this fails if the transient residual ever uses ṙ or N_X anywhere else.
    #[test]
    fn the_yaw_acceleration_column_is_the_derivative() {
        for (id, u, delta_deg, vehicle, x) in cases() {
            let delta = delta_deg.to_radians();
            let z = SVector::<f64, 6>::from([x[0], x[1], x[2], x[3], x[4], 0.0]);
            let (_, jac) = jacobian(
                |z: SVector<DualSVec64<6>, 6>| {
                    let rates = Rates {
                        u_dot: 0.0.into(),
                        v_dot: 0.0.into(),
                        r_dot: z[5],
                    };
                    SVector::from(vehicle.scaled_transient(
                        u.into(),
                        0.5,
                        [z[0], z[1], z[2], z[3], z[4]],
                        delta.into(),
                        rates,
                    ))
                },
                &z,
            );
            let derived = yaw_acceleration_column(
                vehicle.yaw_inertia,
                &vehicle.residual_scale(),
                &jac.column(N_X).into_owned(),
            );
            for k in 0..5 {
                approx::assert_relative_eq!(
                    derived[k],
                    jac[(k, 5)],
                    max_relative = 1e-12,
                    epsilon = 1e-15
                );
            }
            assert!(jac.column(5).amax() > 0.0, "{id} {delta_deg}: ṙ matters");
        }
    }
}
