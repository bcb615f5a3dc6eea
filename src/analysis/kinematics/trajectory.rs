//! Trajectory of G by the trapezoidal rule from ψ = X = Y = 0 (model.md section 10):
//! ψ = ∫ r dt, Ẋ = u cos ψ − v sin ψ, Ẏ = u sin ψ + v cos ψ.

use super::point::lateral_velocity;
use super::{Samples, finite};

/// ψ (deg), X and Y (m) per sample.
pub(super) struct Path {
    pub(super) psi_deg: Vec<Option<f64>>,
    pub(super) x: Vec<Option<f64>>,
    pub(super) y: Vec<Option<f64>>,
}

/// Integrates validated `samples` (at least one, times increasing).
pub(super) fn integrate(samples: &Samples) -> Path {
    let v: Vec<f64> = (0..samples.t.len())
        .map(|k| lateral_velocity(samples.u[k], samples.beta_hat_deg[k]))
        .collect();
    let (psi, x, y) = path(&samples.t, &samples.u, &v, &samples.r);
    Path {
        psi_deg: psi.iter().map(|psi| finite(psi.to_degrees())).collect(),
        x: finite_all(x),
        y: finite_all(y),
    }
}

/// ψ (rad), X and Y (m) at times `t` (s, increasing) of G moving with forward and
/// lateral speeds `u`, `v` (m/s) and yaw rate `r` (rad/s), from ψ = X = Y = 0.
pub fn path(t: &[f64], u: &[f64], v: &[f64], r: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let psi = cumulative_trapezoid(t, r);
    // Earth-frame velocity of G at each sample, m/s.
    let (x_dot, y_dot): (Vec<f64>, Vec<f64>) = psi
        .iter()
        .enumerate()
        .map(|(k, &psi)| {
            let (sin, cos) = psi.sin_cos();
            (u[k] * cos - v[k] * sin, u[k] * sin + v[k] * cos)
        })
        .unzip();
    let x = cumulative_trapezoid(t, &x_dot);
    let y = cumulative_trapezoid(t, &y_dot);
    (psi, x, y)
}

/// ∫ f dt from the first sample to each sample, trapezoidal rule.
fn cumulative_trapezoid(t: &[f64], f: &[f64]) -> Vec<f64> {
    let mut sum = 0.0;
    let mut out = Vec::with_capacity(t.len());
    for k in 0..t.len() {
        if k > 0 {
            sum += 0.5 * (f[k - 1] + f[k]) * (t[k] - t[k - 1]);
        }
        out.push(sum);
    }
    out
}

fn finite_all(values: Vec<f64>) -> Vec<Option<f64>> {
    values.into_iter().map(finite).collect()
}
