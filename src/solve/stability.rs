//! Stability of a steady state (model.md section 13): the transient equations at
//! constant forward speed, linearised exactly (dual numbers through the same generic
//! residual as the steady state, no finite differences), and the eigenvalues of their
//! state matrix.
//!
//! At constant speed the states are x = (v, r) and the algebraic unknowns
//! w = (v̇, ṙ, ω_h, Δω, N_X), with G(x, w) = R1–R5 = 0. The state matrix is the
//! (v̇, ṙ) rows of dw/dx = −(∂G/∂w)⁻¹ ∂G/∂x.

use nalgebra::{SMatrix, SVector};
use num_dual::{DualSVec64, jacobian};

use super::continuation::{Branch, End, PointRole};
use super::problem::{DELTA, Problem, Y};
use super::refine;
use crate::model::tyre::Tyre;
use crate::model::{Rates, Vehicle};

/// One eigenvalue λ of a state matrix, 1/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Eigenvalue {
    /// Re λ, 1/s (negative: the mode decays).
    pub re: f64,
    /// Im λ, rad/s (non-zero: the mode oscillates).
    pub im: f64,
}

impl Eigenvalue {
    /// |λ|/2π, Hz, for a complex eigenvalue; `None` for a real one.
    pub fn natural_frequency_hz(&self) -> Option<f64> {
        (self.im != 0.0).then(|| self.re.hypot(self.im) / std::f64::consts::TAU)
    }

    /// −Re λ/|λ| (dimensionless), for a complex eigenvalue; `None` for a real one.
    pub fn damping_ratio(&self) -> Option<f64> {
        (self.im != 0.0).then(|| -self.re / self.re.hypot(self.im))
    }
}

/// The `N` modes of a steady state: its eigenvalues, 1/s, by decreasing real part,
/// then decreasing imaginary part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Modes<const N: usize> {
    /// λ1 … λN, 1/s.
    pub eigenvalues: [Eigenvalue; N],
}

/// The two modes at constant forward speed (states v, r).
pub type ConstantSpeedModes = Modes<2>;
/// The three modes with the differential housing speed held (states u, v, r).
pub type HousingSpeedModes = Modes<3>;

impl<const N: usize> Modes<N> {
    /// Every real part < 0: a small disturbance dies out.
    pub fn stable(&self) -> bool {
        self.eigenvalues.iter().all(|l| l.re < 0.0)
    }

    /// Whether the least stable eigenvalue (the first) is one of a complex pair: a
    /// loss of stability there is oscillatory, else real.
    pub fn oscillatory(&self) -> bool {
        self.eigenvalues[0].im != 0.0
    }

    fn sorted(mut eigenvalues: [Eigenvalue; N]) -> Self {
        eigenvalues.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
        Self { eigenvalues }
    }
}

/// Why no eigenvalues could be computed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum StabilityError {
    /// ∂G/∂w is singular (or not finite): the accelerations are not defined by the
    /// state.
    #[error("the accelerations are not determined at this state (∂G/∂w is singular)")]
    Singular,
}

/// The state matrix (1/s, rows and columns v, r) at constant forward speed `u` (m/s)
/// of the steady state `x = [v, r, ω_h, Δω, N_X]` (SI) at road-wheel steer `delta`
/// (rad) and pseudo longitudinal acceleration `ax_pseudo` (m/s²).
pub fn constant_speed_matrix<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Result<SMatrix<f64, 2, 2>, StabilityError> {
    Ok(constant_speed_system(vehicle, u, ax_pseudo, x, delta)?.a)
}

/// The state matrix of a linearised transient whose Jacobian `jac` (5 × Z) has the
/// `S` states first and the 5 algebraic unknowns after them, the state derivatives
/// first among those: the first `S` rows of −(∂G/∂w)⁻¹ ∂G/∂x.
fn state_matrix<const S: usize, const Z: usize>(
    jac: &SMatrix<f64, 5, Z>,
) -> Result<SMatrix<f64, S, S>, StabilityError> {
    let g_x: SMatrix<f64, 5, S> = jac.fixed_columns::<S>(0).into_owned();
    let g_w: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(S).into_owned();
    let dw_dx = g_w.lu().solve(&g_x).ok_or(StabilityError::Singular)?;
    let a = -dw_dx.fixed_rows::<S>(0).into_owned();
    if a.iter().all(|x| x.is_finite()) {
        Ok(a)
    } else {
        Err(StabilityError::Singular)
    }
}

/// The two constant-speed modes of a steady state (arguments as
/// [`constant_speed_matrix`]).
pub fn constant_speed<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Result<ConstantSpeedModes, StabilityError> {
    let a = constant_speed_matrix(vehicle, u, ax_pseudo, x, delta)?;
    Ok(Modes::sorted(eigenvalues_2x2(&a)))
}

/// The two constant-speed modes from the scaled residuals' Jacobian `jac` at the
/// steady state, columns (v, r | v̇, ṙ, ω_h, Δω, N_X), SI: what
/// [`constant_speed`] computes, for a caller that has the Jacobian already.
pub fn constant_speed_from_jacobian(
    jac: &SMatrix<f64, 5, 7>,
) -> Result<ConstantSpeedModes, StabilityError> {
    let a = state_matrix::<2, 7>(jac)?;
    Ok(Modes::sorted(eigenvalues_2x2(&a)))
}

/// The state matrix (1/s, rows and columns u, v, r) with the differential housing
/// speed ω_h held at the steady state's (the chapter's inputs ω_h and δ_v): states
/// (u, v, r), algebraic unknowns (u̇, v̇, ṙ, Δω, N_X). Arguments as
/// [`constant_speed_matrix`].
pub fn housing_speed_matrix<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Result<SMatrix<f64, 3, 3>, StabilityError> {
    Ok(housing_speed_system(vehicle, u, ax_pseudo, x, delta)?.a)
}

/// The three modes with the housing speed held (arguments as
/// [`constant_speed_matrix`]).
pub fn housing_speed<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Result<HousingSpeedModes, StabilityError> {
    let a = housing_speed_matrix(vehicle, u, ax_pseudo, x, delta)?;
    let eigenvalues = a.complex_eigenvalues();
    Ok(Modes::sorted([0, 1, 2].map(|k| {
        let l = eigenvalues[k];
        // A real eigenvalue of a real matrix: an exact 0 imaginary part.
        let im = if l.im.abs() <= 1e-12 * l.norm() {
            0.0
        } else {
            l.im
        };
        Eigenvalue { re: l.re, im }
    })))
}

/// A linearised transient with the road-wheel steer δ as its input: ẋ = A x + B δ,
/// with the states' derivatives also the rows of A (so the lateral acceleration
/// v̇ + u r is a row of A plus terms in the states).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateSpace<const S: usize> {
    /// ∂ẋ/∂x, 1/s (rows and columns the states).
    pub a: SMatrix<f64, S, S>,
    /// ∂ẋ/∂δ per radian of road-wheel steer (units of ẋ per rad).
    pub b: SVector<f64, S>,
}

/// A and B of a linearised transient whose Jacobian `jac` (5 × Z) has the `S`
/// states first, the 5 algebraic unknowns after them (the state derivatives first
/// among those) and δ last: the first `S` rows of −(∂G/∂w)⁻¹ [∂G/∂x | ∂G/∂δ].
fn state_space<const S: usize, const Z: usize>(
    jac: &SMatrix<f64, 5, Z>,
) -> Result<StateSpace<S>, StabilityError> {
    let g_w: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(S).into_owned();
    let lu = g_w.lu();
    let g_x: SMatrix<f64, 5, S> = jac.fixed_columns::<S>(0).into_owned();
    let g_d: SVector<f64, 5> = jac.column(Z - 1).into_owned();
    let dw_dx = lu.solve(&g_x).ok_or(StabilityError::Singular)?;
    let dw_dd = lu.solve(&g_d).ok_or(StabilityError::Singular)?;
    let a = -dw_dx.fixed_rows::<S>(0).into_owned();
    let b = -dw_dd.fixed_rows::<S>(0).into_owned();
    if a.iter().chain(b.iter()).all(|x| x.is_finite()) {
        Ok(StateSpace { a, b })
    } else {
        Err(StabilityError::Singular)
    }
}

/// The constant-speed linearisation (states v, r) with δ as input, at the steady
/// state `x` (arguments as [`constant_speed_matrix`], whose matrix is its A).
pub fn constant_speed_system<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Result<StateSpace<2>, StabilityError> {
    // z = (v, r | v̇, ṙ, ω_h, Δω, N_X | δ).
    let [v, r, omega_h, delta_omega, n_x] = x;
    let z = SVector::<f64, 8>::from([v, r, 0.0, 0.0, omega_h, delta_omega, n_x, delta]);
    let (_, jac) = jacobian(
        |z: SVector<DualSVec64<8>, 8>| {
            let rates = Rates {
                u_dot: 0.0.into(),
                v_dot: z[2],
                r_dot: z[3],
            };
            SVector::from(vehicle.scaled_transient(
                u.into(),
                ax_pseudo,
                [z[0], z[1], z[4], z[5], z[6]],
                z[7],
                rates,
            ))
        },
        &z,
    );
    state_space::<2, 8>(&jac)
}

/// The housing-speed linearisation (states u, v, r, ω_h held) with δ as input, at
/// the steady state `x` (arguments as [`housing_speed_matrix`], whose matrix is its
/// A).
pub fn housing_speed_system<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    x: [f64; 5],
    delta: f64,
) -> Result<StateSpace<3>, StabilityError> {
    // z = (u, v, r | u̇, v̇, ṙ, Δω, N_X | δ).
    let [v, r, omega_h, delta_omega, n_x] = x;
    let z = SVector::<f64, 9>::from([u, v, r, 0.0, 0.0, 0.0, delta_omega, n_x, delta]);
    let (_, jac) = jacobian(
        |z: SVector<DualSVec64<9>, 9>| {
            let rates = Rates {
                u_dot: z[3],
                v_dot: z[4],
                r_dot: z[5],
            };
            SVector::from(vehicle.scaled_transient(
                z[0],
                ax_pseudo,
                [z[1], z[2], omega_h.into(), z[6], z[7]],
                z[8],
                rates,
            ))
        },
        &z,
    );
    state_space::<3, 9>(&jac)
}

/// The eigenvalues of a real 2×2 matrix, by decreasing real part, then decreasing
/// imaginary part.
pub fn eigenvalues_2x2(a: &SMatrix<f64, 2, 2>) -> [Eigenvalue; 2] {
    let half_trace = 0.5 * (a[(0, 0)] + a[(1, 1)]);
    // (λ − half_trace)² = half_trace² − det = ((a − d)/2)² + b c, written with the
    // difference of the diagonal so that a near-double root keeps its digits.
    let half_gap = 0.5 * (a[(0, 0)] - a[(1, 1)]);
    let disc = half_gap * half_gap + a[(0, 1)] * a[(1, 0)];
    if disc >= 0.0 {
        let root = disc.sqrt();
        [
            Eigenvalue {
                re: half_trace + root,
                im: 0.0,
            },
            Eigenvalue {
                re: half_trace - root,
                im: 0.0,
            },
        ]
    } else {
        let root = (-disc).sqrt();
        [
            Eigenvalue {
                re: half_trace,
                im: root,
            },
            Eigenvalue {
                re: half_trace,
                im: -root,
            },
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn matrix(a: f64, b: f64, c: f64, d: f64) -> SMatrix<f64, 2, 2> {
        SMatrix::<f64, 2, 2>::new(a, b, c, d)
    }

    #[test]
    fn eigenvalues_of_known_matrices() {
        // Real: diag(−1, −3) rotated keeps its eigenvalues.
        let l = eigenvalues_2x2(&matrix(-2.0, 1.0, 1.0, -2.0));
        assert_relative_eq!(l[0].re, -1.0, max_relative = 1e-15);
        assert_relative_eq!(l[1].re, -3.0, max_relative = 1e-15);
        assert_eq!((l[0].im, l[1].im), (0.0, 0.0));
        // Complex: −1 ± 2j, the positive imaginary part first.
        let l = eigenvalues_2x2(&matrix(-1.0, -2.0, 2.0, -1.0));
        assert_eq!(
            (l[0].re, l[0].im, l[1].re, l[1].im),
            (-1.0, 2.0, -1.0, -2.0)
        );
        assert_relative_eq!(
            l[0].natural_frequency_hz().expect("complex"),
            5.0_f64.sqrt() / std::f64::consts::TAU
        );
        assert_relative_eq!(l[0].damping_ratio().expect("complex"), 1.0 / 5.0_f64.sqrt());
        assert_eq!(Eigenvalue { re: -1.0, im: 0.0 }.damping_ratio(), None);
    }
}

/// How stability is lost along a constant-speed line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LossKind {
    /// A real eigenvalue crosses zero (at the fold, or before it).
    Real,
    /// A complex pair crosses the imaginary axis: the car starts to oscillate.
    Oscillatory,
}

impl LossKind {
    /// The name used at the API: `real`, `oscillatory`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Real => "real",
            Self::Oscillatory => "oscillatory",
        }
    }
}

/// Where a constant-speed line first stops being stable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilityLoss {
    /// Road-wheel steer δ, rad (located to 1e-6° or better).
    pub delta: f64,
    /// ã_y = u r there, m/s².
    pub ay: f64,
    /// Real or oscillatory.
    pub kind: LossKind,
}

/// Width in δ to which a loss of stability is located, rad (1e-6°).
const LOSS_TOLERANCE: f64 = 1e-6 * std::f64::consts::PI / 180.0;

/// The first steer along the traced primary `branch` of `problem` where the
/// constant-speed modes stop being stable, or `None` if the whole branch is stable and
/// does not end at a fold. A fold reached while still stable is a real loss at the
/// fold (its real eigenvalue is zero there). Between two branch points the steer is
/// bisected with solves at fixed δ.
pub fn stability_loss<T: Tyre>(problem: &Problem<'_, T>, branch: &Branch) -> Option<StabilityLoss> {
    let modes_at = |y: &Y| {
        let (x, delta) = problem.si(y);
        constant_speed(problem.vehicle, problem.u, problem.ax_pseudo, x, delta).ok()
    };
    let loss = |y: &Y, kind| StabilityLoss {
        delta: y[DELTA],
        ay: problem.ay(y),
        kind,
    };
    let kind = |m: Option<ConstantSpeedModes>| {
        if m.is_some_and(|m| m.oscillatory()) {
            LossKind::Oscillatory
        } else {
            LossKind::Real
        }
    };
    // The largest real part (the eigenvalues are sorted by it): negative when stable.
    let growth = |m: Option<ConstantSpeedModes>| m.map(|m| m.eigenvalues[0].re);
    let points = &branch.points;
    // The first unstable branch point with its modes, and the modes of the point
    // before it (each point's modes computed once).
    let mut last_stable = None;
    let first_unstable = points.iter().enumerate().find_map(|(k, p)| {
        let m = modes_at(&p.y);
        if m.is_some_and(|m| m.stable()) {
            last_stable = m;
            None
        } else {
            Some((k, m))
        }
    });
    let Some((k, modes_k)) = first_unstable else {
        return match (branch.end, points.last()) {
            (End::Fold, Some(fold)) => Some(loss(&fold.y, LossKind::Real)),
            _ => None,
        };
    };
    if k == 0 || points[k].role == PointRole::Fold {
        // Unstable from straight running on, or only at the fold itself.
        return Some(loss(&points[k].y, kind(modes_k)));
    }
    // Locate the crossing in (stable, unstable] with true solutions at fixed δ:
    // regula falsi on the largest real part, Illinois-style (an end kept twice in a
    // row has its value halved, so both ends converge), bisecting where the modes are
    // not defined or two steps did not halve the bracket.
    let (mut lo, mut hi) = (points[k - 1].y, points[k].y);
    let (mut g_lo, mut g_hi) = (growth(last_stable), growth(modes_k));
    let mut modes_hi = modes_k;
    // Which end the last step kept (lo: −1, hi: +1), and the widths of two steps.
    let mut kept = 0_i8;
    let mut widths = [f64::INFINITY; 2];
    let width = |lo: &Y, hi: &Y| (hi[DELTA] - lo[DELTA]).abs();
    while width(&lo, &hi) > LOSS_TOLERANCE {
        let (a, b) = (lo[DELTA], hi[DELTA]);
        let w = width(&lo, &hi);
        let fraction = match (g_lo, g_hi) {
            (Some(ga), Some(gb)) if ga < 0.0 && gb >= 0.0 && w <= 0.5 * widths[1] => {
                // At least half the tolerance from either end, so that a crossing
                // next to an end closes the bracket on the next step.
                let margin = (0.5 * LOSS_TOLERANCE / w).min(0.5);
                (ga / (ga - gb)).clamp(margin, 1.0 - margin)
            }
            _ => 0.5,
        };
        widths = [w, widths[0]];
        let Ok(s) = refine::at_delta(problem, branch, a + fraction * (b - a)) else {
            break;
        };
        let m = modes_at(&s.y);
        let g = growth(m);
        if g.is_some_and(|g| g < 0.0) {
            (lo, g_lo) = (s.y, g);
            if kept == 1 {
                g_hi = g_hi.map(|v| 0.5 * v);
            }
            kept = 1;
        } else {
            (hi, g_hi, modes_hi) = (s.y, g, m);
            if kept == -1 {
                g_lo = g_lo.map(|v| 0.5 * v);
            }
            kept = -1;
        }
    }
    Some(loss(&hi, kind(modes_hi)))
}
