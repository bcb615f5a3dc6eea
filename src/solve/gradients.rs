//! Gradients of the steady-state maps ρ(δ_v, ã_y), β(δ_v, ã_y) and of the handling
//! surface z(ã_y, lρ) (model.md section 14, the chapter's (7.31')), exact by the
//! implicit-function theorem on the residuals R1–R5 with u and δ as the parameters:
//! dx/d(u, δ) = −J⁻¹ ∂R/∂(u, δ), then the chain rule through ρ = r/u, ã_y = u r,
//! β = v/u, δ_v = δ/τ1 and z = δ − lρ.

use nalgebra::{SMatrix, SVector};
use num_dual::{DualSVec64, jacobian};

use crate::model::tyre::Tyre;
use crate::model::{Rates, Vehicle};

/// The six gradients at one steady state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gradients {
    /// ∂ρ/∂ã_y at constant δ_v, 1/m per m/s².
    pub rho_ay: f64,
    /// ∂ρ/∂δ_v at constant ã_y, 1/m per rad of steering-wheel angle.
    pub rho_delta_v: f64,
    /// ∂β/∂ã_y at constant δ_v, rad per m/s².
    pub beta_ay: f64,
    /// ∂β/∂δ_v at constant ã_y, rad per rad of steering-wheel angle.
    pub beta_delta_v: f64,
    /// ∂z/∂ã_y at constant lρ of the handling surface z = δ − lρ, rad per m/s² (the
    /// understeer gradient: positive understeers).
    pub handling_ay: f64,
    /// ∂z/∂(lρ) at constant ã_y, rad per unit of lρ.
    pub handling_lrho: f64,
}

/// The gradients at the steady state `x = [v, r, ω_h, Δω, N_X]` (SI) of forward speed
/// `u` (m/s), road-wheel steer `delta` (rad) and pseudo longitudinal acceleration
/// `ax_pseudo` (m/s²); `None` where the change of variables is singular: at δ = 0
/// (ã_y does not change with u there) and where the residuals' Jacobian is singular
/// (a fold).
pub fn gradients<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Option<Gradients> {
    if delta == 0.0 {
        return None;
    }
    // z = (v, r, ω_h, Δω, N_X | u, δ); residuals scaled as the solver scales them.
    let z = SVector::<f64, 7>::from([x[0], x[1], x[2], x[3], x[4], u, delta]);
    let (_, jac) = jacobian(
        |z: SVector<DualSVec64<7>, 7>| {
            SVector::from(vehicle.scaled_transient(
                z[5],
                ax_pseudo,
                [z[0], z[1], z[2], z[3], z[4]],
                z[6],
                Rates::zero(),
            ))
        },
        &z,
    );
    let j_x: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
    let j_p: SMatrix<f64, 5, 2> = jac.fixed_columns::<2>(5).into_owned();
    from_jacobian(vehicle, u, x, delta, &j_x, &j_p)
}

/// The gradients (arguments as [`gradients`]) from the scaled residuals' Jacobian with
/// respect to the unknowns, `j_x` (columns v, r, ω_h, Δω, N_X, SI), and to the
/// parameters, `j_p` (columns u, δ), both at the steady state.
pub fn from_jacobian<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    x: [f64; 5],
    delta: f64,
    j_x: &SMatrix<f64, 5, 5>,
    j_p: &SMatrix<f64, 5, 2>,
) -> Option<Gradients> {
    if delta == 0.0 {
        return None;
    }
    let dx = -j_x.lu().solve(j_p)?;
    let (v, r) = (x[0], x[1]);
    let (v_u, v_d, r_u, r_d) = (dx[(0, 0)], dx[(0, 1)], dx[(1, 0)], dx[(1, 1)]);
    // Partial derivatives with respect to (u, δ).
    let rho = (r_u / u - r / (u * u), r_d / u);
    let beta = (v_u / u - v / (u * u), v_d / u);
    let ay = (r + u * r_u, u * r_d);
    if !(ay.0.is_finite() && ay.0 != 0.0) {
        return None;
    }
    let tau = vehicle.steering_ratio;
    // (ã_y, δ_v) of (u, δ): f_ã = f_u / ã_u; f_δv = τ1 (f_δ − f_u ã_δ / ã_u).
    let on_ay_dv = |f: (f64, f64)| (f.0 / ay.0, tau * (f.1 - f.0 * ay.1 / ay.0));
    let (rho_ay, rho_delta_v) = on_ay_dv(rho);
    let (beta_ay, beta_delta_v) = on_ay_dv(beta);
    // z = δ − lρ over (ã_y, lρ).
    let l = vehicle.wheelbase;
    let lrho = (l * rho.0, l * rho.1);
    let zz = (-lrho.0, 1.0 - lrho.1);
    let det = ay.0 * lrho.1 - ay.1 * lrho.0;
    let handling_ay = (zz.0 * lrho.1 - zz.1 * lrho.0) / det;
    let handling_lrho = (zz.1 * ay.0 - zz.0 * ay.1) / det;
    let g = Gradients {
        rho_ay,
        rho_delta_v,
        beta_ay,
        beta_delta_v,
        handling_ay,
        handling_lrho,
    };
    [
        rho_ay,
        rho_delta_v,
        beta_ay,
        beta_delta_v,
        handling_ay,
        handling_lrho,
    ]
    .iter()
    .all(|x| x.is_finite())
    .then_some(g)
}
