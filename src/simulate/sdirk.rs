//! An L-stable, stiffly accurate SDIRK method of order 4 with an embedded order-3
//! error estimate (Hairer & Wanner, *Solving ODEs II*, section IV.6, "SDIRK4"),
//! applied directly to a semi-explicit index-1 DAE written in its derivatives:
//!
//! ```text
//! y' = w[0..3],   0 = G(t, y, w),
//! ```
//!
//! with y the three differential unknowns and w the five unknowns the residual
//! determines (the three derivatives and two algebraic unknowns). Each stage solves
//! `G(t_i, Y_i(W_i), W_i) = 0` for its `W_i` with `Y_i = y_n + h Σ_j a_ij W_j[0..3]`
//! by Newton, so the algebraic unknowns satisfy the residual at every stage and, the
//! method being stiffly accurate, at every step's end.
//!
//! Why not a crate: the `diffsol` crate solves such DAEs (a singular mass matrix over
//! the eight unknowns, BDF or SDIRK), but through heap vectors, a Jacobian-vector
//! product interface and its own operator traits; here the whole Newton system is a
//! 5 × 5 static matrix whose Jacobian comes from one dual-number pass through the
//! generic residual, and the method is a Butcher table and a step-size rule. Written
//! out, the 20 s ramp of `benches/simulate.rs` is 83 steps and takes 16 ms with
//! 2001 output samples.

use nalgebra::{SMatrix, SVector};

/// Differential unknowns y.
pub type Y = SVector<f64, 3>;
/// Derivatives and algebraic unknowns w (the first three are y').
pub type W = SVector<f64, 5>;

/// A semi-explicit index-1 DAE y' = w[0..3], 0 = G(t, y, w).
pub trait Dae {
    /// The residual G (dimensionless: scaled so that 1 is large).
    fn residual(&self, t: f64, y: &Y, w: &W) -> W;
    /// ∂G/∂y (5 × 3) and ∂G/∂w (5 × 5) at (t, y, w), exact.
    fn jacobian(&self, t: f64, y: &Y, w: &W) -> (SMatrix<f64, 5, 3>, SMatrix<f64, 5, 5>);
    /// Typical magnitudes of w, for Newton's convergence test (units of w).
    fn w_scale(&self) -> W;
}

/// γ, the diagonal of the Butcher table.
const GAMMA: f64 = 0.25;
/// Stage abscissae c_i.
const C: [f64; 5] = [0.25, 0.75, 11.0 / 20.0, 0.5, 1.0];
/// The strictly lower part of the Butcher table, a_ij (j < i); the last row is b.
const A: [[f64; 4]; 5] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0, 0.0],
    [17.0 / 50.0, -1.0 / 25.0, 0.0, 0.0],
    [371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 0.0],
    [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0],
];
/// Weights b (the last row of the table, γ last: stiffly accurate).
const B: [f64; 5] = [25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 0.25];
/// Weights of the embedded order-3 solution.
const B_HAT: [f64; 5] = [59.0 / 48.0, -17.0 / 96.0, 225.0 / 32.0, -85.0 / 12.0, 0.0];

/// Newton iterations allowed per stage before the step is retried smaller.
const MAX_NEWTON: usize = 7;
/// Step-size factors: safety, smallest and largest change per step.
const SAFETY: f64 = 0.9;
const SHRINK_MIN: f64 = 0.2;
const GROW_MAX: f64 = 5.0;

/// How the integration is controlled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance of the local error (dimensionless).
    pub rtol: f64,
    /// Absolute tolerance per unknown of y (units of y).
    pub atol: [f64; 3],
    /// Largest step, s.
    pub max_step: f64,
}

/// Counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counters {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (error too large or a stage's Newton did not converge).
    pub rejected_steps: usize,
    /// Newton iterations over all stages and output points.
    pub newton_iterations: usize,
    /// Jacobian evaluations (one per accepted step, and the first).
    pub jacobians: usize,
}

/// Why an integration stopped early.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrationError {
    /// The step size fell below what the time can resolve: the model has no
    /// solution near the state, or it changes too fast to follow.
    #[error("the integration cannot continue at t = {t} s (step size {h} s too small)")]
    StepTooSmall {
        /// Time reached, s.
        t: f64,
        /// The step size, s.
        h: f64,
    },
    /// The algebraic unknowns could not be solved for at a state (∂G/∂w singular or
    /// Newton not converging).
    #[error("the accelerations could not be solved for at t = {t} s")]
    Algebraic {
        /// Time, s.
        t: f64,
    },
    /// More steps than allowed.
    #[error("more than {0} steps")]
    TooManySteps(usize),
    /// Stopped by the caller.
    #[error("cancelled")]
    Cancelled,
}

/// One accepted step, enough for dense output: the ends, their values and slopes.
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// Start and end time, s.
    pub t: [f64; 2],
    /// y at both ends.
    pub y: [Y; 2],
    /// w at both ends (w[0..3] = y').
    pub w: [W; 2],
    /// LU of ∂G/∂w at the start and at the end, for Newton at interior points.
    pub g_w: [Lu; 2],
}

/// The LU factors of a 5 × 5 matrix.
pub type Lu = nalgebra::LU<f64, nalgebra::Const<5>, nalgebra::Const<5>>;

impl Step {
    /// y at `t` in [t0, t1] by cubic Hermite interpolation of the ends' values and
    /// slopes (third order, the slopes being exact derivatives).
    pub fn interpolate(&self, t: f64) -> Y {
        let h = self.t[1] - self.t[0];
        let s = (t - self.t[0]) / h;
        let s2 = s * s;
        let s3 = s2 * s;
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = s3 - 2.0 * s2 + s;
        let h01 = -2.0 * s3 + 3.0 * s2;
        let h11 = s3 - s2;
        let d0 = self.w[0].fixed_rows::<3>(0).into_owned();
        let d1 = self.w[1].fixed_rows::<3>(0).into_owned();
        self.y[0] * h00 + d0 * (h10 * h) + self.y[1] * h01 + d1 * (h11 * h)
    }
}

/// Newton on `F(w) = 0` with a fixed iteration matrix (LU of `matrix`), from `w`,
/// until the scaled increment is below `tol`. Returns the iterations taken, or `None`
/// when it diverges, fails to reach `tol` in `MAX_NEWTON` iterations or meets a
/// non-finite value.
fn newton(f: impl Fn(&W) -> W, lu: &Lu, w: &mut W, scale: &W, tol: f64) -> Option<usize> {
    let mut previous = f64::INFINITY;
    for k in 1..=MAX_NEWTON {
        let dw = lu.solve(&f(w))?;
        *w -= dw;
        let size = dw.component_div(scale).amax();
        if !size.is_finite() || !w.iter().all(|x| x.is_finite()) {
            return None;
        }
        // Converged, or stalled at round-off far below the tolerance.
        if size <= tol || size <= 1e-14 {
            return Some(k);
        }
        if k > 1 {
            // Diverging: a contraction rate of at least 0.9 will not do.
            let rate = size / previous;
            if rate > 0.9 {
                return None;
            }
            // The error left after this iteration, from the contraction rate.
            if size * rate / (1.0 - rate) <= tol {
                return Some(k);
            }
        }
        previous = size;
    }
    None
}

/// Solves `0 = G(t, y, w)` for w from `w` with a fresh Jacobian (consistent values
/// at a given state). Returns w and the iterations.
pub fn consistent<D: Dae>(dae: &D, t: f64, y: &Y, mut w: W) -> Option<(W, usize)> {
    let scale = dae.w_scale();
    let mut iterations = 0;
    // A fresh Jacobian each round: full Newton, for states far from the guess.
    for _ in 0..10 {
        let (_, g_w) = dae.jacobian(t, y, &w);
        let lu = g_w.lu();
        if !lu.is_invertible() {
            return None;
        }
        let dw = lu.solve(&dae.residual(t, y, &w))?;
        w -= dw;
        iterations += 1;
        let size = dw.component_div(&scale).amax();
        if !size.is_finite() {
            return None;
        }
        if size <= 1e-13 {
            return Some((w, iterations));
        }
    }
    None
}

/// Largest scaled residual of the unknowns reported at an output sample (a tenth of
/// the steady state's acceptance, model.md section 3).
pub const OUTPUT_RESIDUAL: f64 = 1e-10;

/// w at a time `t` of `step` where y is `y` (interpolated, or the end's), by Newton
/// from the linear interpolation of the ends' w with the Jacobian of the nearer end,
/// until the scaled residual is at most [`OUTPUT_RESIDUAL`] (the stages stop on the
/// increment, which for a stiff law such as a limited slip with a large χ can leave
/// more). Returns w and the iterations, or `None` if it does not get there.
pub fn output_w<D: Dae>(dae: &D, step: &Step, t: f64, y: &Y) -> Option<(W, usize)> {
    let s = (t - step.t[0]) / (step.t[1] - step.t[0]);
    let mut w = step.w[0] * (1.0 - s) + step.w[1] * s;
    let lu = &step.g_w[usize::from(s > 0.5)];
    for k in 0..2 * MAX_NEWTON {
        let r = dae.residual(t, y, &w);
        let size = r.amax();
        if !size.is_finite() {
            return None;
        }
        if size <= OUTPUT_RESIDUAL {
            return Some((w, k));
        }
        w -= lu.solve(&r)?;
    }
    None
}

/// Integrates from `(t0, y0, w0)` (w0 consistent) to `t_end`, stopping exactly at
/// each of `breakpoints` (times where the inputs have a kink or a jump, increasing)
/// and at `t_end`, calling `on_step` with every accepted step. `cancelled` is polled
/// once per step.
#[allow(clippy::too_many_arguments)]
pub fn integrate<D: Dae>(
    dae: &D,
    t0: f64,
    y0: Y,
    w0: W,
    t_end: f64,
    breakpoints: &[f64],
    tol: &Tolerances,
    max_steps: usize,
    cancelled: &dyn Fn() -> bool,
    mut on_step: impl FnMut(&Step, &mut Counters) -> Result<(), IntegrationError>,
) -> Result<Counters, IntegrationError> {
    let mut counters = Counters::default();
    let scale = dae.w_scale();
    // Newton stops when the stage's increment is well below the local error allowed.
    let newton_tol = (1e-3 * tol.rtol).max(1e-13);
    let (mut t, mut y, mut w) = (t0, y0, w0);
    // The Jacobian at the current point: once per accepted step (a rejected step
    // starts from the same point), which is also the end of the step before.
    counters.jacobians += 1;
    let mut jacobian = dae.jacobian(t, &y, &w);
    // A first step of 1e-3 of the span, within [1e-6 s, 1e-2 s] and the largest step.
    let mut h = (1e-3 * (t_end - t0)).clamp(1e-6, 1e-2).min(tol.max_step);
    let mut next_break = breakpoints.iter().copied().filter(|&b| b > t0).peekable();
    let mut last_rejected = false;
    // Stop times are hit exactly: a step ending within this of one is stretched to it.
    let eps = 1e-12 * (t_end - t0).abs().max(1.0);
    while t < t_end {
        if cancelled() {
            return Err(IntegrationError::Cancelled);
        }
        if counters.steps + counters.rejected_steps >= max_steps {
            return Err(IntegrationError::TooManySteps(max_steps));
        }
        while next_break.peek().is_some_and(|&b| b <= t + eps) {
            next_break.next();
        }
        let stop = next_break.peek().copied().unwrap_or(t_end).min(t_end);
        h = h.min(tol.max_step);
        let t_next = if t + h >= stop - eps { stop } else { t + h };
        let h_try = t_next - t;
        if h_try <= 1e-14 * t.abs().max(1.0) {
            return Err(IntegrationError::StepTooSmall { t, h: h_try });
        }
        let (g_y, g_w) = jacobian;
        // dG/dW_i = G_w + h γ G_y [I 0]: the same for every stage.
        let mut matrix = g_w;
        matrix
            .fixed_columns_mut::<3>(0)
            .zip_apply(&g_y, |m, g| *m += h_try * GAMMA * g);
        let lu = matrix.lu();
        let attempt = lu
            .is_invertible()
            .then(|| attempt_step(dae, t, &y, &w, h_try, &lu, &scale, newton_tol))
            .flatten();
        let Some((stages, iterations)) = attempt else {
            counters.rejected_steps += 1;
            h = 0.25 * h_try;
            last_rejected = true;
            continue;
        };
        counters.newton_iterations += iterations;
        let y_new = stage_y(&y, &stages, h_try, 4) + stages[4].fixed_rows::<3>(0) * (h_try * GAMMA);
        let mut raw = Y::zeros();
        for (j, s) in stages.iter().enumerate() {
            raw += s.fixed_rows::<3>(0) * (h_try * (B[j] - B_HAT[j]));
        }
        // The embedded solution is not L-stable, so its difference overstates the
        // error of stiff components; filtered by (I − hγJ)⁻¹ (Shampine), with J =
        // ∂y'/∂y of the DAE: e − hγ [I 0] M⁻¹ G_y e, M the iteration matrix.
        let Some(correction) = lu.solve(&(g_y * raw)) else {
            counters.rejected_steps += 1;
            h = 0.25 * h_try;
            last_rejected = true;
            continue;
        };
        let err = raw - correction.fixed_rows::<3>(0) * (h_try * GAMMA);
        let norm = (0..3)
            .map(|k| {
                let sc = tol.atol[k] + tol.rtol * y[k].abs().max(y_new[k].abs());
                (err[k] / sc).powi(2)
            })
            .sum::<f64>();
        let norm = (norm / 3.0).sqrt();
        if !norm.is_finite() {
            counters.rejected_steps += 1;
            h = 0.25 * h_try;
            last_rejected = true;
            continue;
        }
        let factor = SAFETY * norm.max(1e-10).powf(-0.25);
        if norm > 1.0 {
            counters.rejected_steps += 1;
            h = h_try * factor.clamp(SHRINK_MIN, 1.0);
            last_rejected = true;
            continue;
        }
        counters.jacobians += 1;
        let next_jacobian = dae.jacobian(t_next, &y_new, &stages[4]);
        let step = Step {
            t: [t, t_next],
            y: [y, y_new],
            w: [w, stages[4]],
            g_w: [g_w.lu(), next_jacobian.1.lu()],
        };
        jacobian = next_jacobian;
        counters.steps += 1;
        on_step(&step, &mut counters)?;
        (t, y, w) = (t_next, y_new, stages[4]);
        let grow = if last_rejected { 1.0 } else { GROW_MAX };
        // A step cut short by a stop time keeps the step size it would have had.
        h = h.max(h_try) * factor.clamp(SHRINK_MIN, grow);
        last_rejected = false;
    }
    Ok(counters)
}

/// y_n + h Σ_{j<i} a_ij W_j[0..3].
fn stage_y(y: &Y, stages: &[W; 5], h: f64, i: usize) -> Y {
    let mut base = *y;
    for (j, s) in stages.iter().enumerate().take(i) {
        base += s.fixed_rows::<3>(0) * (h * A[i][j]);
    }
    base
}

/// The five stages of one step of size `h` from (t, y, w), or `None` if a stage's
/// Newton fails; with the Newton iterations taken. `lu` is the LU of the iteration
/// matrix G_w + h γ G_y [I 0].
#[allow(clippy::too_many_arguments)]
fn attempt_step<D: Dae>(
    dae: &D,
    t: f64,
    y: &Y,
    w: &W,
    h: f64,
    lu: &Lu,
    scale: &W,
    newton_tol: f64,
) -> Option<([W; 5], usize)> {
    let mut stages = [*w; 5];
    let mut iterations = 0;
    for i in 0..5 {
        let base = stage_y(y, &stages, h, i);
        let t_i = t + C[i] * h;
        let mut guess = if i == 0 { *w } else { stages[i - 1] };
        let stage_y = |w: &W| base + w.fixed_rows::<3>(0) * (h * GAMMA);
        iterations += newton(
            |w| dae.residual(t_i, &stage_y(w), w),
            lu,
            &mut guess,
            scale,
            newton_tol,
        )?;
        stages[i] = guess;
    }
    Some((stages, iterations))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn butcher_table_meets_the_order_conditions() {
        // Row sums are the abscissae.
        for i in 0..5 {
            let sum: f64 = A[i].iter().take(i).sum::<f64>() + GAMMA;
            assert!((sum - C[i]).abs() < 1e-15, "row {i}");
        }
        let a = |i: usize, j: usize| {
            if j == i {
                GAMMA
            } else if j < i {
                A[i][j]
            } else {
                0.0
            }
        };
        let ac = |i: usize| (0..5).map(|j| a(i, j) * C[j]).sum::<f64>();
        let acc = |i: usize| (0..5).map(|j| a(i, j) * C[j] * C[j]).sum::<f64>();
        let aac = |i: usize| (0..5).map(|j| a(i, j) * ac(j)).sum::<f64>();
        let dot = |b: &[f64; 5], f: &dyn Fn(usize) -> f64| (0..5).map(|i| b[i] * f(i)).sum::<f64>();
        // Order 4 for b, order 3 for b̂: (Σ b_i f(i) = value, checked for b̂ too).
        type Condition<'a> = (&'a dyn Fn(usize) -> f64, f64, bool);
        let conditions: [Condition; 8] = [
            (&|_| 1.0, 1.0, true),
            (&|i| C[i], 0.5, true),
            (&|i| C[i] * C[i], 1.0 / 3.0, true),
            (&ac, 1.0 / 6.0, true),
            (&|i| C[i].powi(3), 0.25, false),
            (&|i| C[i] * ac(i), 1.0 / 8.0, false),
            (&acc, 1.0 / 12.0, false),
            (&aac, 1.0 / 24.0, false),
        ];
        for (k, (f, want, hat_too)) in conditions.iter().enumerate() {
            assert!((dot(&B, *f) - want).abs() < 1e-14, "condition {k} for b");
            if *hat_too {
                assert!(
                    (dot(&B_HAT, *f) - want).abs() < 1e-14,
                    "condition {k} for b̂"
                );
            }
        }
        // The embedded solution is of order 3 only: it differs at order 4.
        assert!((dot(&B_HAT, &|i| C[i].powi(3)) - 0.25).abs() > 1e-3);
    }

    /// y1' = −y1 + w4, 0 = w4 − y2, y2' = −k (y2 − cos t) (stiff for large k), y3' = y1:
    /// w = (y1', y2', y3', w4, 0) with the fifth unknown fixed at 0.
    struct Test {
        k: f64,
    }

    impl Dae for Test {
        fn residual(&self, t: f64, y: &Y, w: &W) -> W {
            W::from([
                w[0] - (-y[0] + w[3]),
                w[1] + self.k * (y[1] - t.cos()),
                w[2] - y[0],
                w[3] - y[1],
                w[4],
            ])
        }
        fn jacobian(&self, _: f64, _: &Y, _: &W) -> (SMatrix<f64, 5, 3>, SMatrix<f64, 5, 5>) {
            let mut g_y = SMatrix::<f64, 5, 3>::zeros();
            g_y[(0, 0)] = 1.0;
            g_y[(1, 1)] = self.k;
            g_y[(2, 0)] = -1.0;
            g_y[(3, 1)] = -1.0;
            let mut g_w = SMatrix::<f64, 5, 5>::identity();
            g_w[(0, 3)] = -1.0;
            (g_y, g_w)
        }
        fn w_scale(&self) -> W {
            W::repeat(1.0)
        }
    }

    fn run(k: f64, rtol: f64) -> (Y, Counters) {
        let dae = Test { k };
        let y0 = Y::from([0.0, 1.0, 0.0]);
        let (w0, _) = consistent(&dae, 0.0, &y0, W::zeros()).expect("consistent");
        let tol = Tolerances {
            rtol,
            atol: [rtol; 3],
            max_step: 10.0,
        };
        let mut last = y0;
        let counters = integrate(
            &dae,
            0.0,
            y0,
            w0,
            5.0,
            &[1.0],
            &tol,
            100_000,
            &|| false,
            |s, _| {
                assert!(
                    (s.t[0] < 1.0 && s.t[1] <= 1.0) || s.t[0] >= 1.0,
                    "stops at the breakpoint"
                );
                last = s.y[1];
                Ok(())
            },
        )
        .expect("integrates");
        (last, counters)
    }

    #[test]
    fn converges_to_the_exact_solution_with_the_tolerance() {
        // k = 1: y2 = (cos t + sin t)/2 + e^{−t}/2 exactly; check y2(5).
        let t: f64 = 5.0;
        let exact = 0.5 * (t.cos() + t.sin()) + 0.5 * (-t).exp();
        let (y6, c6) = run(1.0, 1e-6);
        let (y9, c9) = run(1.0, 1e-9);
        let e6 = (y6[1] - exact).abs();
        let e9 = (y9[1] - exact).abs();
        assert!(e6 < 1e-5 && e6 > 1e-12, "error {e6}");
        assert!(e9 < 1e-8, "error {e9}");
        assert!(c9.steps > c6.steps);
    }

    #[test]
    fn a_stiff_problem_takes_few_steps() {
        // k = 1e6: L-stability lets the step follow the slow solution.
        let (_, mild) = run(1.0, 1e-6);
        let (y, stiff) = run(1e6, 1e-6);
        assert!(stiff.steps < 5 * mild.steps, "{stiff:?} vs {mild:?}");
        // y2 follows cos t to O(1/k).
        assert!((y[1] - 5.0_f64.cos()).abs() < 1e-5);
    }
}
