//! The linearisation of a steady state that every reported point carries: its
//! constant-speed modes (model.md section 13) and the gradients of its maps (section
//! 14), both from one Jacobian of the scaled transient residuals with respect to
//! (v, r, ω_h, Δω, N_X, v̇, u, δ) at zero rates, from one 8-wide dual pass. It gives
//! the same bits as the 7-wide pass plus a single dual for u that 17f34e8 split it
//! into (see [`jacobian`]), so the choice is one of speed only: the split was faster
//! when it was made (3.1 against 5.7 µs, idle), but since the model became generic
//! over its constants (2aea1c8) the one pass was the faster in 7 of 8 alternate runs
//! of both on 2026-12-17 (`cargo bench --bench solver -- linearise`, the machine
//! shared); measure both again on an idle machine before changing it. The ṙ column
//! is not differentiated: J_z ṙ enters the residuals only beside N_X (see
//! [`yaw_acceleration_column`]). The point's own values come from its f64
//! evaluation, not from this one's real part: num-dual divides by multiplying with
//! the reciprocal, which rounds differently, and the reported steady state must not
//! change by a bit.

use nalgebra::{SMatrix, SVector};
use num_dual::DualSVec64;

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

/// Width of the Jacobian: the five unknowns, v̇, u and δ.
const WIDTH: usize = 8;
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
    from_jacobian(
        vehicle,
        u,
        x,
        delta,
        &jacobian(vehicle, u, ax_pseudo, x, delta),
    )
}

/// The modes and gradients from the 5 × 8 Jacobian `jac` of [`jacobian`].
fn from_jacobian<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    x: [f64; 5],
    delta: f64,
    jac: &SMatrix<f64, 5, WIDTH>,
) -> Linearisation {
    let n_x = jac.column(N_X).into_owned();
    let scale = vehicle.residual_scale();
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

/// The Jacobian of the scaled transient residuals at zero rates, columns
/// (v, r, ω_h, Δω, N_X, v̇, u, δ), SI (arguments as [`linearise`]), from one 8-wide
/// dual pass. Each derivative component is computed by the same operations whatever
/// else is seeded, so this is, to the bit and the sign of every zero, the Jacobian of
/// the 7-wide pass with a single dual for u that it replaces (the test
/// `one_pass_gives_the_two_pass_jacobian_to_the_bit` compares them); a split with u
/// in a dual of its own but the unknowns held constant differs in the sign of some
/// zero derivatives, so it is not used.
pub fn jacobian<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> SMatrix<f64, 5, WIDTH> {
    type D = DualSVec64<WIDTH>;
    let seed = |value: f64, k: usize| D::from_re(value).derivative(k);
    let rates = Rates {
        u_dot: D::from_re(0.0),
        v_dot: seed(0.0, V_DOT),
        r_dot: D::from_re(0.0),
    };
    let eq = vehicle.transient(
        seed(u, SPEED),
        ax_pseudo,
        [0, 1, 2, 3, 4].map(|k| seed(x[k], k)),
        seed(delta, STEER),
        rates,
    );
    let scale = vehicle.residual_scale();
    let mut jac = SMatrix::<f64, 5, WIDTH>::zeros();
    for (k, r) in eq.residual.iter().enumerate() {
        let row = r.eps.unwrap_generic(nalgebra::Const::<WIDTH>, nalgebra::U1) / scale[k];
        jac.set_row(k, &row.transpose());
    }
    jac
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
    use num_dual::{Dual64, jacobian};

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

    /// The Jacobian as it was computed before (a 7-wide pass with u constant, and a
    /// single dual for u with the rest constant), to check the one pass against.
    fn two_passes(
        vehicle: &Vehicle,
        u: f64,
        ax: f64,
        x: [f64; 5],
        delta: f64,
    ) -> SMatrix<f64, 5, 8> {
        type D = DualSVec64<7>;
        let seed = |value: f64, k: usize| D::from_re(value).derivative(k);
        let rates = Rates {
            u_dot: D::from_re(0.0),
            v_dot: seed(0.0, V_DOT),
            r_dot: D::from_re(0.0),
        };
        let eq = vehicle.transient(
            D::from_re(u),
            ax,
            [0, 1, 2, 3, 4].map(|k| seed(x[k], k)),
            seed(delta, 6),
            rates,
        );
        let scale = vehicle.residual_scale();
        let mut jac = SMatrix::<f64, 5, WIDTH>::zeros();
        for (k, r) in eq.residual.iter().enumerate() {
            let row = r.eps.unwrap_generic(nalgebra::Const::<7>, nalgebra::U1) / scale[k];
            for c in 0..=V_DOT {
                jac[(k, c)] = row[c];
            }
            jac[(k, STEER)] = row[6];
        }
        let by_u = vehicle.transient(
            Dual64::from_re(u).derivative(),
            ax,
            x.map(Dual64::from_re),
            Dual64::from_re(delta),
            Rates::zero(),
        );
        for (k, r) in by_u.residual.iter().enumerate() {
            jac[(k, SPEED)] = r.eps / scale[k];
        }
        jac
    }

    /// The one 8-wide pass gives the Jacobian of the two passes it replaced to the
    /// bit, signs of zeros included (so every mode and gradient reported is
    /// unchanged), at the branch points and 61 steers of three lines of every preset.
    #[test]
    fn one_pass_gives_the_two_pass_jacobian_to_the_bit() {
        use crate::solve::{Problem, continuation, refine};
        let mut compared = 0;
        for p in crate::setup::presets::presets() {
            let vehicle = Vehicle::new(&p.setup);
            for (u, end_deg) in [(20.0, 12.0), (45.0, -12.0), (70.0, 12.0)] {
                let problem = Problem {
                    vehicle: &vehicle,
                    u,
                    ax_pseudo: 0.5,
                };
                let end = f64::to_radians(end_deg);
                let branch = continuation::trace(&problem, end, &|| false).expect("not cancelled");
                let steers = (0..=60).filter_map(|k| {
                    let delta = end * f64::from(k) / 60.0;
                    refine::at_delta(&problem, &branch, delta).ok().map(|s| s.y)
                });
                for y in branch.points.iter().map(|b| b.y).chain(steers) {
                    let (x, delta) = problem.si(&y);
                    let want = two_passes(&vehicle, u, 0.5, x, delta).map(f64::to_bits);
                    let got = super::jacobian(&vehicle, u, 0.5, x, delta).map(f64::to_bits);
                    assert_eq!(got, want, "{} at {u} m/s, δ {delta}", p.id);
                    compared += 1;
                }
            }
        }
        assert!(compared > 500, "only {compared} states compared");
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
