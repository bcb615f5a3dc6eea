//! The yaw moment diagram (Milliken's moment method, model.md section 16): at one
//! speed and pseudo longitudinal acceleration, over a grid of vehicle slip angle β and
//! road-wheel steer δ, the yaw moment N = J_z ṙ the car has in longitudinal and
//! lateral equilibrium but not in yaw.
//!
//! - [`problem`]: one point, its residual, Newton and the exact derivatives of N.
//! - [`lines`]: the δ = 0 spine from β = 0 and the constant-β lines by continuation.
//! - [`trim`]: the trim points (N = 0, steady states) and the largest trimmed ã_y.
//! - [`rows`]: the points as computed and as reported (columns).
//!
//! The constant-β lines run in parallel (rayon), each on its own, collected in
//! request order, so the diagram does not depend on the number of threads; the
//! constant-δ lines are the same points regrouped, never solved again.

pub mod lines;
pub mod problem;
pub mod rows;
pub mod trim;

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;
use serde::Serialize;

use crate::map::Stats;
use crate::model::{GRAVITY, Vehicle};
use crate::setup::{SetUp, StepRange};
use crate::solve::continuation::{Cancelled, End};
use lines::{BetaLineRows, beta_line, spine};
use problem::YmdProblem;
use rows::{TrimColumns, TrimRows, YmdColumns, YmdRows};
use trim::{TrimMaximum, max_trim, trims};

/// What a yaw moment diagram is computed from.
#[derive(Clone, Debug, PartialEq)]
pub struct YmdRequest {
    /// A validated set-up.
    pub setup: SetUp,
    /// Forward speed u, m/s (> 0).
    pub u: f64,
    /// Pseudo longitudinal acceleration a_x^p, m/s².
    pub ax_pseudo: f64,
    /// Vehicle slip angle grid β, deg.
    pub beta_deg: StepRange,
    /// Road-wheel steer grid δ, deg.
    pub steer_deg: StepRange,
}

impl YmdRequest {
    /// The β grid values, deg (a value within 1e-9 steps of 0 is 0).
    pub fn betas(&self) -> Vec<f64> {
        grid_values(&self.beta_deg)
    }

    /// The δ grid values, deg (as [`Self::betas`]).
    pub fn deltas(&self) -> Vec<f64> {
        grid_values(&self.steer_deg)
    }

    /// Grid points asked for (count): what the solve budget is checked against.
    pub fn point_count(&self) -> u64 {
        self.beta_deg.count() as u64 * self.steer_deg.count() as u64
    }
}

/// The values of a grid range, a value that rounding left within 1e-9 steps of 0
/// being exactly 0 (the diagram's β = 0 and δ = 0 are its start).
fn grid_values(range: &StepRange) -> Vec<f64> {
    let mut values = range.values();
    for v in &mut values {
        if v.abs() < 1e-9 * range.step {
            *v = 0.0;
        }
    }
    values
}

/// Number of progress steps of a diagram: one per constant-β line and one for the
/// trim points with the largest trimmed ã_y.
pub fn line_count(request: &YmdRequest) -> usize {
    request.beta_deg.count() + 1
}

/// A constant-β line, as computed.
#[derive(Clone, Debug)]
pub struct BetaLine {
    /// Vehicle slip angle β, deg.
    pub beta_deg: f64,
    /// `range`, or `no_solution` where continuation failed (the δ = 0 point, or a step
    /// along δ: that side of the line ends there).
    pub end: End,
    /// The grid points reached, in increasing δ.
    pub rows: YmdRows,
}

/// A constant-δ line: the grid points at one δ, in increasing β.
#[derive(Clone, Debug)]
pub struct SteerLine {
    /// Road-wheel steer δ, deg.
    pub delta_deg: f64,
    /// The points of the constant-β lines at this δ.
    pub rows: YmdRows,
}

/// The grid point of largest |ã_y| (the left turn's when both turns reach it to 1e-9).
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct GridMaximum {
    /// ã_y, m/s².
    pub ay: f64,
    /// ã_y/g (dimensionless).
    pub ay_g: f64,
    /// Vehicle slip angle, deg.
    pub beta_deg: f64,
    /// Road-wheel steer, deg.
    pub delta_deg: f64,
    /// Yaw moment N there, N m.
    pub yaw_moment: f64,
}

/// A computed yaw moment diagram.
#[derive(Clone, Debug)]
pub struct Ymd {
    /// Forward speed, m/s.
    pub u: f64,
    /// One line per grid β, in increasing β.
    pub constant_beta: Vec<BetaLine>,
    /// One line per grid δ, in increasing δ.
    pub constant_steer: Vec<SteerLine>,
    /// The trim points, by constant-δ line then increasing β.
    pub trim: TrimRows,
    /// The grid point of largest |ã_y|.
    pub max_ay: Option<GridMaximum>,
    /// The largest trimmed ã_y.
    pub max_trim_ay: Option<TrimMaximum>,
    /// Counts.
    pub stats: Stats,
}

/// Computes the diagram. `progress(done, total)` is called as lines finish (from
/// worker threads); `cancelled()` is polled often, and a `true` stops the work.
pub fn compute(
    request: &YmdRequest,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<Ymd, Cancelled> {
    let started = Instant::now();
    let vehicle = Vehicle::new(&request.setup);
    let problem = YmdProblem {
        vehicle: &vehicle,
        u: request.u,
        ax_pseudo: request.ax_pseudo,
    };
    let (betas, deltas) = (request.betas(), request.deltas());
    let total = line_count(request);
    let done = AtomicUsize::new(0);
    let finished = || progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);

    let (lines, limit) = rayon::join(
        || {
            let (starts, spine_solves) = spine(&problem, &betas, request.beta_deg.step);
            let lines = betas
                .par_iter()
                .zip(starts)
                .map(|(&beta, start)| {
                    let line = beta_line(
                        &problem,
                        beta,
                        start,
                        &deltas,
                        request.steer_deg.step,
                        cancelled,
                    );
                    finished();
                    line
                })
                .collect::<Result<Vec<BetaLineRows>, Cancelled>>();
            lines.map(|l| (l, spine_solves))
        },
        || {
            let range = (request.steer_deg.from, request.steer_deg.to);
            max_trim(&vehicle, request.u, request.ax_pseudo, range, cancelled)
        },
    );
    let (lines, spine_solves) = lines?;
    let (max_trim_ay, limit_solves) = limit?;

    let constant_steer: Vec<SteerLine> = deltas
        .iter()
        .enumerate()
        .map(|(j, &delta_deg)| {
            let mut rows = YmdRows::default();
            for line in &lines {
                if let Some(k) = line.grid[j] {
                    rows.push_from(&line.rows, k);
                }
            }
            SteerLine { delta_deg, rows }
        })
        .collect();
    let beta_range = (request.beta_deg.from, request.beta_deg.to);
    let trim_lines: Vec<(TrimRows, u64)> = constant_steer
        .par_iter()
        .map(|line| trims(&problem, &line.rows, line.delta_deg, beta_range))
        .collect();
    if cancelled() {
        return Err(Cancelled);
    }
    finished();
    let mut trim = TrimRows::default();
    let mut trim_solves = 0;
    for (t, solves) in trim_lines {
        trim.points.extend(t.points);
        trim.dn_dbeta.extend(t.dn_dbeta);
        trim.dn_ddelta.extend(t.dn_ddelta);
        trim_solves += solves;
    }

    let grid_points = (betas.len() * deltas.len()) as u64;
    let solved: u64 = lines.iter().map(|l| l.rows.len() as u64).sum();
    let solves =
        spine_solves + lines.iter().map(|l| l.solves).sum::<u64>() + trim_solves + limit_solves;
    let constant_beta: Vec<BetaLine> = lines
        .into_iter()
        .map(|l| BetaLine {
            beta_deg: l.beta_deg,
            end: l.end,
            rows: l.rows,
        })
        .collect();
    let max_ay = grid_maximum(&constant_beta);
    Ok(Ymd {
        u: request.u,
        constant_beta,
        constant_steer,
        trim,
        max_ay,
        max_trim_ay,
        stats: Stats {
            solves,
            failures: grid_points - solved,
            time_ms: started.elapsed().as_secs_f64() * 1e3,
        },
    })
}

/// The grid point of largest |ã_y| over the constant-β lines (a left turn on a tie).
fn grid_maximum(lines: &[BetaLine]) -> Option<GridMaximum> {
    lines
        .iter()
        .flat_map(|l| (0..l.rows.len()).map(move |k| (l, k)))
        .reduce(|best, next| {
            let (a, b) = (best.0.rows.points[best.1].ay, next.0.rows.points[next.1].ay);
            // A mirror-symmetric car's diagram is symmetric but for rounding: the left
            // turn (ã_y > 0) wins a tie to 1e-9.
            let larger = b.abs() > a.abs() * (1.0 + 1e-9);
            let tie_to_the_left = b > 0.0 && a < 0.0 && b.abs() >= a.abs() * (1.0 - 1e-9);
            if larger || tie_to_the_left {
                next
            } else {
                best
            }
        })
        .map(|(l, k)| {
            let p = &l.rows.points[k];
            GridMaximum {
                ay: p.ay,
                ay_g: p.ay / GRAVITY,
                beta_deg: p.beta_deg,
                delta_deg: p.delta_deg,
                yaw_moment: l.rows.yaw_moment[k],
            }
        })
}

/// A constant-β line as reported.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = YmdBetaLine)]
pub struct BetaLineColumns<'a> {
    /// Vehicle slip angle β, deg.
    pub beta_deg: f64,
    /// `range` (every grid δ reached) or `no_solution` (continuation failed: the
    /// δ = 0 point, or a step along δ, that side of the line ending there).
    #[schema(value_type = String)]
    pub end: End,
    /// The grid points reached, in increasing δ.
    pub points: YmdColumns<'a>,
}

/// A constant-δ line as reported.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = YmdSteerLine)]
pub struct SteerLineColumns<'a> {
    /// Road-wheel steer δ, deg.
    pub delta_deg: f64,
    /// The grid points at this δ, in increasing β.
    pub points: YmdColumns<'a>,
}

/// The yaw moment diagram as reported (model.md section 16).
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = YmdOut)]
pub struct YmdColumnsOut<'a> {
    /// Forward speed, m/s.
    pub u: f64,
    /// One line per grid β, in increasing β.
    pub constant_beta: Vec<BetaLineColumns<'a>>,
    /// One line per grid δ, in increasing δ.
    pub constant_steer: Vec<SteerLineColumns<'a>>,
    /// The trim points (N = 0) on the constant-δ lines within the β range, located
    /// exactly: the steady states of model.md section 3 at (u, δ), by δ then β.
    pub trim: TrimColumns<'a>,
    /// The grid point of largest |ã_y|; null when no point was solved.
    pub max_ay: Option<&'a GridMaximum>,
    /// The largest trimmed ã_y: the MAP's limit at this speed over the steer range;
    /// null when there is none.
    pub max_trim_ay: Option<&'a TrimMaximum>,
    /// Counts of the computation.
    pub stats: &'a Stats,
}

impl Ymd {
    /// The diagram as reported: points as columns, per-wheel ones when `wheels`.
    pub fn columns(&self, wheels: bool) -> YmdColumnsOut<'_> {
        YmdColumnsOut {
            u: self.u,
            constant_beta: self
                .constant_beta
                .iter()
                .map(|l| BetaLineColumns {
                    beta_deg: l.beta_deg,
                    end: l.end,
                    points: l.rows.columns(wheels),
                })
                .collect(),
            constant_steer: self
                .constant_steer
                .iter()
                .map(|l| SteerLineColumns {
                    delta_deg: l.delta_deg,
                    points: l.rows.columns(wheels),
                })
                .collect(),
            trim: self.trim.columns(wheels),
            max_ay: self.max_ay.as_ref(),
            max_trim_ay: self.max_trim_ay.as_ref(),
            stats: &self.stats,
        }
    }
}
