//! One steady state on the primary branch, at a given steer or lateral acceleration
//! (what `/v1/solve` answers): a constant-speed line asked for that one point.

use super::line::{LineRequest, speed_line};
use super::point::Point;
use crate::model::Vehicle;
use crate::setup::SetUp;
use crate::solve::Problem;
use crate::solve::continuation::Cancelled;

/// The fixed quantity of a single solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target {
    /// Road-wheel steer δ, deg (negative: a right turn).
    SteerDeg(f64),
    /// Lateral acceleration ã_y = u r, m/s² (negative: a right turn).
    Ay(f64),
}

/// Largest |δ| up to which a lateral-acceleration target is searched, deg.
pub const AY_SEARCH_DEG: f64 = 45.0;

/// Why a single solve gave no point.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SinglePointError {
    /// The target lies beyond the primary branch's limit.
    #[error("{what} lies beyond the limit of the {u} m/s line ({limit})")]
    BeyondLimit {
        /// The requested quantity, in words.
        what: String,
        /// Forward speed, m/s.
        u: f64,
        /// The limit, in words.
        limit: String,
        /// The limit point, when the line has one.
        limit_point: Option<Box<Point>>,
    },
    /// The point is on the branch but the solver could not verify it.
    #[error("no verified steady state found at {0}")]
    NoSolution(String),
    /// Cancelled by the caller.
    #[error(transparent)]
    Cancelled(#[from] Cancelled),
}

/// The primary-branch point at speed `u` (m/s), pseudo longitudinal acceleration
/// `ax_pseudo` (m/s²) and `target`, continued from δ = 0.
pub fn solve_point(
    setup: &SetUp,
    u: f64,
    ax_pseudo: f64,
    target: Target,
    cancelled: &dyn Fn() -> bool,
) -> Result<Point, SinglePointError> {
    let vehicle = Vehicle::new(setup);
    let (grid, levels, what) = match target {
        Target::SteerDeg(d) => ([d], vec![], format!("delta_deg = {d}")),
        Target::Ay(a) => {
            let side = if a < 0.0 { -1.0 } else { 1.0 };
            (
                [side * AY_SEARCH_DEG],
                vec![a.abs()],
                format!("ay = {a} m/s²"),
            )
        }
    };
    let request = LineRequest {
        grid_deg: &grid,
        steer_lines_deg: &[],
        ay_levels: &levels,
    };
    let result = speed_line(&vehicle, u, ax_pseudo, request, cancelled)?;
    let point = match target {
        Target::SteerDeg(_) => result.line.grid[0].map(|k| result.line.points[k].clone()),
        Target::Ay(_) => result.ay[0].clone(),
    };
    if let Some(p) = point {
        let problem = Problem {
            vehicle: &vehicle,
            u,
            ax_pseudo,
        };
        return Ok(p.with_stability(&problem));
    }
    if result.failures > 0 {
        return Err(SinglePointError::NoSolution(what));
    }
    let line = result.line;
    let limit = match &line.limit {
        Some(p) => format!(
            "{} ay = {:.4} m/s² at delta_deg = {:.4}; the line ends at {}",
            if line.limit_is_bound {
                "at least"
            } else {
                "limit"
            },
            p.ay,
            p.delta_deg,
            line.end.as_str()
        ),
        None => "no steady state at all".to_owned(),
    };
    Err(SinglePointError::BeyondLimit {
        what,
        u,
        limit,
        limit_point: line.limit.map(Box::new),
    })
}
