//! What a comparison of MAPs reports besides the MAPs: per speed, each entry's limit
//! ã_y and curvature gain and their differences to the baseline entry's.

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
        Self {
            label: entry.label.to_owned(),
            baseline: baseline.label.to_owned(),
            u: entry.request.grid.speeds.clone(),
            limit_ay_diff: minus(&limit_ay, &limits(baseline.map)),
            curvature_gain_diff: minus(&curvature_gain, &curvature_gains(baseline)),
            limit_ay,
            curvature_gain,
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

fn minus(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<Option<f64>> {
    a.iter().zip(b).map(|(a, b)| Some((*a)? - (*b)?)).collect()
}
