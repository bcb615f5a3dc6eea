//! The trim points of the yaw moment diagram (N = 0 on a constant-δ line, located
//! exactly as steady states of model.md section 3) with their derivatives, and the
//! largest trimmed ã_y (the MAP's limit at the diagram's speed, from the MAP's own
//! line code).

use serde::Serialize;

use super::problem::YmdProblem;
use super::rows::{TrimRows, YmdRows};
use crate::map::Point;
use crate::map::line::{LineRequest, speed_line};
use crate::model::GRAVITY;
use crate::model::Vehicle;
use crate::model::tyre::Tyre;
use crate::solve::continuation::{Cancelled, End};
use crate::solve::problem::Y;
use crate::solve::{Constraint, Problem, newton};

/// Newton iterations allowed for a trim point from its interpolated start.
const ITERATIONS: u32 = 40;
/// Two crossings that converge within this β (rad) are one trim point.
const SAME_BETA: f64 = 1e-9_f64 * std::f64::consts::PI / 180.0;

/// The trim points on one constant-δ line `rows` (in increasing β), at `delta_deg`,
/// within `[beta_min, beta_max]` (deg): one per sign change of N between neighbouring
/// points, solved as a steady state at that δ from the point interpolated between
/// them, in increasing β; and the solves made.
pub fn trims<T: Tyre>(
    ymd: &YmdProblem<'_, T>,
    rows: &YmdRows,
    delta_deg: f64,
    (beta_min, beta_max): (f64, f64),
) -> (TrimRows, u64) {
    let problem = Problem {
        vehicle: ymd.vehicle,
        u: ymd.u,
        ax_pseudo: ymd.ax_pseudo,
    };
    let delta = delta_deg.to_radians();
    let mut out = TrimRows::default();
    let mut solves = 0;
    let mut last_beta: Option<f64> = None;
    for k in 1..rows.len() {
        let (na, nb) = (rows.yaw_moment[k - 1], rows.yaw_moment[k]);
        // A sign change, or N exactly 0 at the left point (counted once).
        if !(na == 0.0 || na * nb < 0.0) {
            continue;
        }
        let t = if na == 0.0 { 0.0 } else { na / (na - nb) };
        let start = interpolate(&problem, &rows.points[k - 1], &rows.points[k], t, delta);
        solves += 1;
        let Ok(s) = newton::solve(&problem, start, Constraint::Delta(delta), ITERATIONS) else {
            continue;
        };
        let (x, _) = problem.si(&s.y);
        let beta = x[0] / ymd.u;
        if !(beta_min..=beta_max).contains(&beta.to_degrees())
            || last_beta.is_some_and(|b| (b - beta).abs() < SAME_BETA)
        {
            continue;
        }
        last_beta = Some(beta);
        let mut point = Point::new(&problem, &s);
        point.delta_deg = delta_deg;
        // The trim point is a steady state: ṙ = 0.
        let z = ymd.scaled(&x, 0.0);
        let d = ymd.moment_derivatives(&z, beta, delta);
        out.points.push(point);
        out.dn_dbeta.push(d.map(|d| d[0]));
        out.dn_ddelta.push(d.map(|d| d[1]));
    }
    (out, solves)
}

/// The steady-state unknown interpolated a fraction `t` from point `a` to `b` of a
/// constant-δ line (their v, r, ω_h, Δω, N_X), at steer `delta` (rad).
fn interpolate<T: Tyre>(problem: &Problem<'_, T>, a: &Point, b: &Point, t: f64, delta: f64) -> Y {
    let s = problem.vehicle.unknown_scale(problem.u);
    let of = |p: &Point| [p.v, p.r, p.omega_h, p.delta_omega, p.n_x];
    let (xa, xb) = (of(a), of(b));
    let mut y = Y::zeros();
    for k in 0..5 {
        y[k] = (xa[k] + t * (xb[k] - xa[k])) / s[k];
    }
    y[5] = delta;
    y
}

/// The largest trimmed lateral acceleration: the limit of the MAP's constant-speed
/// line at the diagram's speed (model.md section 8), from δ = 0 to the end of the
/// steer range in each turn direction it covers.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct TrimMaximum {
    /// ã_y, m/s² (the larger in magnitude of the turn directions covered; the left
    /// turn when they are equal to 1e-9).
    pub ay: f64,
    /// ã_y/g (dimensionless).
    pub ay_g: f64,
    /// Vehicle slip angle there, deg.
    pub beta_deg: f64,
    /// Road-wheel steer there, deg.
    pub delta_deg: f64,
    /// The limit is a lower bound: ã_y was still rising at the end of the steer range.
    pub limit_is_bound: bool,
    /// Why that constant-speed line ends: `fold`, `range` or `no_solution`.
    #[schema(value_type = String)]
    pub end: End,
}

/// The largest trimmed ã_y at speed `u` (m/s) over steers `[from, to]` (deg), with
/// the solves made; `None` when no direction has a limit.
pub fn max_trim<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
    (from, to): (f64, f64),
    cancelled: &dyn Fn() -> bool,
) -> Result<(Option<TrimMaximum>, u64), Cancelled> {
    let mut best: Option<TrimMaximum> = None;
    let mut solves = 0;
    for end in [to, from] {
        if end == 0.0 || (end == from && from >= 0.0) || (end == to && to <= 0.0) {
            continue;
        }
        let request = LineRequest {
            grid_deg: &[end],
            steer_lines_deg: &[],
            ay_levels: &[],
        };
        let result = speed_line(vehicle, u, ax_pseudo, request, cancelled)?;
        solves += result.solves;
        let Some(limit) = result.line.limit else {
            continue;
        };
        // A mirror-symmetric car's right turn equals its left turn but for rounding:
        // the left turn (`to`, looked at first) stays unless clearly larger.
        if best
            .as_ref()
            .is_none_or(|b| limit.ay.abs() > b.ay.abs() * (1.0 + 1e-9))
        {
            best = Some(TrimMaximum {
                ay: limit.ay,
                ay_g: limit.ay / GRAVITY,
                beta_deg: limit.beta_deg,
                delta_deg: limit.delta_deg,
                limit_is_bound: result.line.limit_is_bound,
                end: result.line.end,
            });
        }
    }
    Ok((best, solves))
}
