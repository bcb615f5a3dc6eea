//! Helpers shared by the physics tests.
#![allow(dead_code)]

use gripmap::map::{Map, MapRequest, Point, compute};
use gripmap::model::Vehicle;
use gripmap::setup::{Grid, SetUp, StepRange, presets};

/// A built-in preset's set-up.
pub fn setup(id: &str) -> SetUp {
    presets::preset(id)
        .unwrap_or_else(|| panic!("preset {id} ships"))
        .setup
        .clone()
}

/// A built-in preset's default grid.
pub fn default_grid(id: &str) -> Grid {
    presets::preset(id)
        .unwrap_or_else(|| panic!("preset {id} ships"))
        .grid
        .clone()
}

/// The reference grid of the solver issue: 20–80 m/s step 2, δ 0–12° step 0.05°,
/// ã_y 2–40 step 2, steer lines every degree.
pub fn reference_grid() -> Grid {
    Grid {
        speeds: (0..31).map(|k| 20.0 + 2.0 * k as f64).collect(),
        steer_deg: StepRange {
            from: 0.0,
            to: 12.0,
            step: 0.05,
        },
        steer_lines_deg: (1..=12).map(f64::from).collect(),
        ay_levels: (1..=20).map(|k| 2.0 * k as f64).collect(),
    }
}

/// Computes a MAP with no progress reporting and no cancellation.
pub fn map(setup: &SetUp, grid: &Grid, ax: f64) -> Map {
    let request = MapRequest {
        setup: setup.clone(),
        grid: grid.clone(),
        ax_pseudo: ax,
    };
    compute(&request, &|_, _| {}, &|| false).expect("not cancelled")
}

/// Largest scaled residual of a reported point, re-evaluated from its fields with the
/// model alone (no solver involved): |R1|, |R2|, |R5| over m g, |R3|, |R4| over m g l.
pub fn reevaluate(setup: &SetUp, ax: f64, p: &Point) -> f64 {
    let vehicle = Vehicle::new(setup);
    let x = [p.v, p.r, p.omega_h, p.delta_omega, p.n_x];
    let r = vehicle
        .equilibrium(p.u, ax, x, p.delta_deg.to_radians())
        .residual;
    let s = vehicle.residual_scale();
    (0..5).map(|k| (r[k] / s[k]).abs()).fold(0.0, f64::max)
}

/// Every point a MAP reports: line points, limits, constant-steer and constant-ã_y.
pub fn all_points(map: &Map) -> Vec<&Point> {
    let mut v: Vec<&Point> = Vec::new();
    for l in &map.lines.constant_speed {
        v.extend(l.points.iter());
        v.extend(l.limit.iter());
    }
    for l in &map.lines.constant_steer {
        v.extend(l.points.iter());
    }
    for l in &map.lines.constant_ay {
        v.extend(l.points.iter());
    }
    v
}
