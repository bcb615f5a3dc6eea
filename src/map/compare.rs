//! What a comparison of MAPs reports besides the MAPs: per speed, each entry's limit
//! ã_y, curvature gain and stability-loss point and their differences to the baseline
//! entry's.

use super::line::StabilityLossPoint;
use super::{Map, MapRequest};
use serde::Serialize;

/// Per-speed differences of one entry to the baseline; null where a line has no value.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Difference {
    /// This entry's label.
    pub label: String,
    /// The baseline's label.
    pub baseline: String,
    /// Speeds, m/s.
    pub u: Vec<f64>,
    /// This entry's limit ã_y per speed, m/s².
    pub limit_ay: Vec<Option<f64>>,
    /// Its limit ã_y minus the baseline's, m/s².
    pub limit_ay_diff: Vec<Option<f64>>,
    /// Its curvature gain ρ/δ at the grid's first non-zero δ, 1/(m rad).
    pub curvature_gain: Vec<Option<f64>>,
    /// Its curvature gain minus the baseline's, 1/(m rad).
    pub curvature_gain_diff: Vec<Option<f64>>,
    /// The steer where each speed line stops being stable (its `stability_loss`),
    /// deg; null where the whole line is stable.
    pub stability_loss_delta_deg: Vec<Option<f64>>,
    /// Its stability-loss steer minus the baseline's, deg.
    pub stability_loss_delta_deg_diff: Vec<Option<f64>>,
    /// The lateral acceleration ã_y where each speed line stops being stable, m/s².
    pub stability_loss_ay: Vec<Option<f64>>,
    /// Its stability-loss ã_y minus the baseline's, m/s².
    pub stability_loss_ay_diff: Vec<Option<f64>>,
    /// The understeer gradient `handling_ay` (rad per m/s²; positive understeers) at
    /// each of the grid's ã_y levels (outer, in the order of `ay_levels`) and speed
    /// (inner), read off the solved constant-ã_y points; null where the speed's line
    /// does not reach the level.
    pub understeer_gradient: Vec<Vec<Option<f64>>>,
    /// Its understeer gradient minus the baseline's, as `understeer_gradient`.
    pub understeer_gradient_diff: Vec<Vec<Option<f64>>>,
}

/// A labelled MAP and what it was computed from.
#[derive(Clone, Copy, Debug)]
pub struct Entry<'a> {
    /// The entry's label.
    pub label: &'a str,
    /// What its MAP was computed from.
    pub request: &'a MapRequest,
    /// Its MAP.
    pub map: &'a Map,
}

impl Difference {
    /// The differences of `entry` to `baseline` (the same speeds).
    pub fn new(entry: Entry<'_>, baseline: Entry<'_>) -> Self {
        let limit_ay = limits(entry.map);
        let curvature_gain = curvature_gains(entry);
        let loss = |map: &Map, f: fn(&StabilityLossPoint) -> f64| -> Vec<Option<f64>> {
            map.lines
                .constant_speed
                .iter()
                .map(|l| l.stability_loss.as_ref().map(f))
                .collect()
        };
        let loss_delta = loss(entry.map, |p| p.delta_deg);
        let loss_ay = loss(entry.map, |p| p.ay);
        let speeds = &entry.request.grid.speeds;
        let gradient = understeer_gradients(entry.map, speeds);
        let gradient_diff = gradient
            .iter()
            .zip(understeer_gradients(baseline.map, speeds))
            .map(|(a, b)| minus(a, &b))
            .collect();
        Self {
            label: entry.label.to_owned(),
            baseline: baseline.label.to_owned(),
            u: entry.request.grid.speeds.clone(),
            limit_ay_diff: minus(&limit_ay, &limits(baseline.map)),
            curvature_gain_diff: minus(&curvature_gain, &curvature_gains(baseline)),
            limit_ay,
            curvature_gain,
            stability_loss_delta_deg_diff: minus(&loss_delta, &loss(baseline.map, |p| p.delta_deg)),
            stability_loss_ay_diff: minus(&loss_ay, &loss(baseline.map, |p| p.ay)),
            stability_loss_delta_deg: loss_delta,
            stability_loss_ay: loss_ay,
            understeer_gradient: gradient,
            understeer_gradient_diff: gradient_diff,
        }
    }
}

/// Limit ã_y (m/s²) of every speed line.
fn limits(map: &Map) -> Vec<Option<f64>> {
    map.lines
        .constant_speed
        .iter()
        .map(|l| l.limit.as_ref().map(|p| p.ay))
        .collect()
}

/// Curvature gain ρ/δ (1/(m rad)) of every speed line at the grid's first non-zero δ.
fn curvature_gains(entry: Entry<'_>) -> Vec<Option<f64>> {
    let deltas = entry.request.grid.steer_deg.values();
    let first = deltas.iter().position(|&d| d != 0.0);
    entry
        .map
        .lines
        .constant_speed
        .iter()
        .map(|l| {
            let j = first?;
            let p = &l.points[(*l.grid.get(j)?)?];
            Some(p.rho / deltas[j].to_radians())
        })
        .collect()
}

/// `handling_ay` (rad per m/s²) at every ã_y level and speed of `speeds` (m/s).
fn understeer_gradients(map: &Map, speeds: &[f64]) -> Vec<Vec<Option<f64>>> {
    map.lines
        .constant_ay
        .iter()
        .map(|line| {
            speeds
                .iter()
                .map(|&u| line.points.iter().find(|p| p.u == u)?.handling_ay)
                .collect()
        })
        .collect()
}

fn minus(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<Option<f64>> {
    a.iter().zip(b).map(|(a, b)| Some((*a)? - (*b)?)).collect()
}
