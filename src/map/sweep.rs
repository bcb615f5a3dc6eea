//! Limit lines over many set-ups (`/v1/sweep`, issue 11 item 4): for every set-up and
//! speed, the line's limit and where it loses stability, without its points.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

use super::line::{LineLimit, line_limit};
use crate::model::Vehicle;
use crate::setup::SetUp;
use crate::solve::continuation::Cancelled;

/// Per set-up, its lines (one per speed), or `None` for a set-up skipped.
pub type SweepLines = Vec<Option<Vec<LineLimit>>>;

/// For each set-up (`None`: skipped), one [`LineLimit`] per speed of `speeds` (m/s),
/// over the steer grid `grid_deg` (deg) with pseudo longitudinal acceleration
/// `ax_pseudo` (m/s²). Every (set-up, speed) pair is one task on the current rayon
/// pool; `progress(done, total)` is called as lines finish.
pub fn limits(
    setups: &[Option<&SetUp>],
    speeds: &[f64],
    grid_deg: &[f64],
    ax_pseudo: f64,
    progress: &(dyn Fn(usize, usize) + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<SweepLines, Cancelled> {
    let vehicles: Vec<Option<Vehicle>> = setups.iter().map(|s| s.map(Vehicle::new)).collect();
    let tasks: Vec<(&Vehicle, f64)> = vehicles
        .iter()
        .flatten()
        .flat_map(|v| speeds.iter().map(move |&u| (v, u)))
        .collect();
    let total = tasks.len();
    let done = AtomicUsize::new(0);
    let lines = tasks
        .par_iter()
        .map(|&(vehicle, u)| {
            let line = line_limit(vehicle, u, ax_pseudo, grid_deg, cancelled);
            progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            line
        })
        .collect::<Result<Vec<LineLimit>, Cancelled>>()?;
    let mut lines = lines.into_iter();
    Ok(vehicles
        .iter()
        .map(|v| {
            v.as_ref()
                .map(|_| lines.by_ref().take(speeds.len()).collect())
        })
        .collect())
}
