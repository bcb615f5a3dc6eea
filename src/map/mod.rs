//! MAP assembly (model.md section 8): constant-speed lines traced in parallel, the
//! constant-steer and constant-ã_y lines read off their branches, the handling surface
//! and the physical-grip read-off.
//!
//! Progress and cancellation cross this boundary as plain callbacks, so a caller can
//! stream progress and stop work without this crate knowing about async.
//!
//! The products serialise as the API reports them. The lines are generic over how they
//! hold their points: rows (`Vec<Point>`, the default) as computed, or [`Columns`]
//! (the rows borrowed and written as one array per field while serialised) as
//! reported; [`Lines::columns`] turns the one into the other without copying a point.

pub mod compare;
pub mod grip;
pub mod line;
pub mod point;
pub mod sensitivity;
pub mod single;
pub mod surface;
pub mod sweep;
pub mod understeer;

pub use compare::Difference;
pub use grip::PhysicalGrip;
pub use line::SpeedLine;
pub use point::{Columns, Point, PointColumns, QUANTITIES, Quantities};
pub use single::{SinglePointError, Target, solve_point};
pub use surface::HandlingSurface;
pub use understeer::UndersteerSummary;

use crate::model::Vehicle;
use crate::setup::{Grid, SetUp};
use crate::solve::continuation::Cancelled;
use line::{LineRequest, SpeedResult, speed_line};
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// What a MAP is computed from.
#[derive(Clone, Debug, PartialEq)]
pub struct MapRequest {
    /// A validated set-up.
    pub setup: SetUp,
    /// A validated grid.
    pub grid: Grid,
    /// Pseudo longitudinal acceleration a_x^p, m/s² (+ power-on, − power-off); the JSON
    /// calls it `longitudinal_acceleration`.
    pub ax_pseudo: f64,
}

/// A constant-steer line: the primary-branch points at one δ across the speeds.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[schema(as = SteerLineOut, bound = "")]
pub struct SteerLine<P = Vec<Point>> {
    /// Road-wheel steer, deg.
    pub delta_deg: f64,
    /// The primary-branch points at this δ, in increasing speed (speeds whose branch
    /// does not reach δ are absent).
    #[schema(value_type = PointColumns)]
    pub points: P,
}

/// A constant-ã_y line: on each speed's primary branch, the first point with u r = ay.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[schema(as = AyLineOut, bound = "")]
pub struct AyLine<P = Vec<Point>> {
    /// Lateral acceleration level, m/s².
    pub ay: f64,
    /// On each speed's primary branch the first point with u r = ay, in increasing
    /// speed (only speeds whose limit reaches the level).
    #[schema(value_type = PointColumns)]
    pub points: P,
}

/// The lines of a MAP.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[schema(bound = "")]
pub struct Lines<P = Vec<Point>> {
    /// One line per requested speed, in increasing speed.
    #[schema(value_type = Vec<SpeedLine>)]
    pub constant_speed: Vec<SpeedLine<P>>,
    /// One line per requested steer line.
    #[schema(value_type = Vec<SteerLine>)]
    pub constant_steer: Vec<SteerLine<P>>,
    /// One line per requested ã_y level.
    #[schema(value_type = Vec<AyLine>)]
    pub constant_ay: Vec<AyLine<P>>,
}

impl Lines {
    /// The lines as reported: points as columns of the quantities `quantities`,
    /// per-wheel ones when `wheels`. The columns borrow the points, so this copies no
    /// point but each line's limit (which is whole whatever `quantities`).
    pub fn columns(&self, wheels: bool, quantities: Quantities) -> Lines<Columns<'_>> {
        Lines {
            constant_speed: self
                .constant_speed
                .iter()
                .map(|line| line.columns(wheels, quantities))
                .collect(),
            constant_steer: self
                .constant_steer
                .iter()
                .map(|line| SteerLine {
                    delta_deg: line.delta_deg,
                    points: Columns::new(&line.points, wheels).only(quantities),
                })
                .collect(),
            constant_ay: self
                .constant_ay
                .iter()
                .map(|line| AyLine {
                    ay: line.ay,
                    points: Columns::new(&line.points, wheels).only(quantities),
                })
                .collect(),
        }
    }
}

/// Counts of the computation (of one MAP, or summed over a comparison's).
#[derive(Clone, Debug, Default, PartialEq, Serialize, utoipa::ToSchema)]
#[schema(as = MapStats)]
pub struct Stats {
    /// Newton solves made (continuation, refinement, requested points).
    pub solves: u64,
    /// Requested points on a branch that could not be verified (absent).
    pub failures: u64,
    /// Wall time of the computation, ms.
    pub time_ms: f64,
}

impl Stats {
    /// The counts of several computations together (times added), count and ms.
    pub fn total<'a>(all: impl IntoIterator<Item = &'a Stats>) -> Self {
        all.into_iter().fold(Self::default(), |sum, s| Self {
            solves: sum.solves + s.solves,
            failures: sum.failures + s.failures,
            time_ms: sum.time_ms + s.time_ms,
        })
    }
}

/// Every MAP product.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// Constant-speed, constant-steer and constant-ã_y lines.
    pub lines: Lines,
    /// The handling surface mesh.
    pub handling_surface: HandlingSurface,
    /// The physical-grip read-off.
    pub physical_grip: PhysicalGrip,
    /// The small-steer behaviour over speed.
    pub understeer: UndersteerSummary,
    /// Counts.
    pub stats: Stats,
}

/// Number of lines a MAP traces (the progress total): one per speed and the
/// no-downforce line of the physical-grip read-off.
pub fn line_count(grid: &Grid) -> usize {
    grid.speeds.len() + 1
}

/// Computes a MAP. `progress(done, total)` is called as lines finish (from worker
/// threads); `cancelled()` is polled often, and a `true` stops the work.
///
/// The result does not depend on the number of threads (timing aside): every line is
/// computed on its own and collected in request order.
pub fn compute(
    request: &MapRequest,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<Map, Cancelled> {
    let started = Instant::now();
    let grid = &request.grid;
    let deltas = grid.steer_deg.values();
    let line_request = LineRequest {
        grid_deg: &deltas,
        steer_lines_deg: &grid.steer_lines_deg,
        ay_levels: &grid.ay_levels,
    };
    let vehicle = Vehicle::new(&request.setup);
    let ax = request.ax_pseudo;
    let total = line_count(grid);
    let done = AtomicUsize::new(0);
    let finished = || progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);

    let ((speeds, understeer), grip_line) = rayon::join(
        || {
            rayon::join(
                || {
                    grid.speeds
                        .par_iter()
                        .map(|&u| {
                            let r = speed_line(&vehicle, u, ax, line_request, cancelled);
                            finished();
                            r
                        })
                        .collect::<Result<Vec<SpeedResult>, Cancelled>>()
                },
                || UndersteerSummary::new(&vehicle, &grid.speeds, ax),
            )
        },
        || {
            let mut no_downforce = request.setup.clone();
            no_downforce.aero.front_downforce_area = 0.0;
            no_downforce.aero.rear_downforce_area = 0.0;
            let vehicle = Vehicle::new(&no_downforce);
            let only_grid = LineRequest {
                steer_lines_deg: &[],
                ay_levels: &[],
                ..line_request
            };
            let r = speed_line(&vehicle, grid.speeds[0], ax, only_grid, cancelled);
            finished();
            r
        },
    );
    let speeds = speeds?;
    let grip_line = grip_line?;
    Ok(assemble(request, speeds, grip_line, understeer, started))
}

fn assemble(
    request: &MapRequest,
    speeds: Vec<SpeedResult>,
    grip_line: SpeedResult,
    understeer: UndersteerSummary,
    started: Instant,
) -> Map {
    let grid = &request.grid;
    let constant_steer = grid
        .steer_lines_deg
        .iter()
        .enumerate()
        .map(|(k, &delta_deg)| SteerLine {
            delta_deg,
            points: speeds.iter().filter_map(|s| s.steer[k].clone()).collect(),
        })
        .collect();
    let constant_ay = grid
        .ay_levels
        .iter()
        .enumerate()
        .map(|(k, &ay)| AyLine {
            ay,
            points: speeds.iter().filter_map(|s| s.ay[k].clone()).collect(),
        })
        .collect();
    let solves = speeds.iter().map(|s| s.solves).sum::<u64>() + grip_line.solves;
    let failures = speeds.iter().map(|s| s.failures).sum::<u64>() + grip_line.failures;
    let constant_speed: Vec<SpeedLine> = speeds.into_iter().map(|s| s.line).collect();
    let handling_surface = HandlingSurface::new(&constant_speed);
    let physical_grip = PhysicalGrip::new(&constant_speed, Some(&grip_line.line));
    Map {
        lines: Lines {
            constant_speed,
            constant_steer,
            constant_ay,
        },
        handling_surface,
        physical_grip,
        understeer,
        stats: Stats {
            solves,
            failures,
            time_ms: started.elapsed().as_secs_f64() * 1e3,
        },
    }
}
