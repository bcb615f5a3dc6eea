//! MAP assembly (model.md section 8): constant-speed lines traced in parallel, the
//! constant-steer and constant-ã_y lines read off their branches, the handling surface
//! and the physical-grip read-off.
//!
//! Progress and cancellation cross this boundary as plain callbacks, so a caller can
//! stream progress and stop work without this crate knowing about async.

pub mod grip;
pub mod line;
pub mod point;
pub mod single;
pub mod surface;

pub use grip::PhysicalGrip;
pub use line::SpeedLine;
pub use point::{Point, PointColumns};
pub use single::{SinglePointError, Target, solve_point};
pub use surface::HandlingSurface;

use crate::model::Vehicle;
use crate::setup::{Grid, SetUp};
use crate::solve::continuation::Cancelled;
use line::{LineRequest, SpeedResult, speed_line};
use rayon::prelude::*;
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
#[derive(Clone, Debug, PartialEq)]
pub struct SteerLine {
    /// Road-wheel steer, deg.
    pub delta_deg: f64,
    /// Points in increasing speed (speeds whose branch does not reach δ are absent).
    pub points: Vec<Point>,
}

/// A constant-ã_y line: on each speed's primary branch, the first point with u r = ay.
#[derive(Clone, Debug, PartialEq)]
pub struct AyLine {
    /// Lateral acceleration level, m/s².
    pub ay: f64,
    /// Points in increasing speed (only speeds whose limit reaches the level).
    pub points: Vec<Point>,
}

/// Counts of the computation.
#[derive(Clone, Debug, PartialEq)]
pub struct Stats {
    /// Newton solves made (continuation correctors, refinements, requested points).
    pub solves: u64,
    /// Requested points on a branch that could not be solved (absent from the lines).
    pub failures: u64,
    /// Wall time, ms.
    pub time_ms: f64,
}

/// Every MAP product.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// Constant-speed lines, in the order of the requested speeds.
    pub constant_speed: Vec<SpeedLine>,
    /// Constant-steer lines, in the order of the requested steer lines.
    pub constant_steer: Vec<SteerLine>,
    /// Constant-ã_y lines, in the order of the requested levels.
    pub constant_ay: Vec<AyLine>,
    /// The handling surface mesh.
    pub handling_surface: HandlingSurface,
    /// The physical-grip read-off.
    pub physical_grip: PhysicalGrip,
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

    let (speeds, grip_line) = rayon::join(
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
    Ok(assemble(request, speeds, grip_line, started))
}

fn assemble(
    request: &MapRequest,
    speeds: Vec<SpeedResult>,
    grip_line: SpeedResult,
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
        constant_speed,
        constant_steer,
        constant_ay,
        handling_surface,
        physical_grip,
        stats: Stats {
            solves,
            failures,
            time_ms: started.elapsed().as_secs_f64() * 1e3,
        },
    }
}
