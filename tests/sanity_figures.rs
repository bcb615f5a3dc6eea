//! The sanity figures of the solver issue (issue 2, "Sanity figures (from an
//! independent implementation of model.md)"), computed on the presets of
//! `presets/` with the model of model.md sections 3–6 and the MAP products of
//! section 8. Each test names the bullet it checks; the tolerances are the number of
//! digits the issue gives. If these move, find out why before going on.

mod common;

use common::setup;
use gripmap::map::line::{LineRequest, SpeedLine, speed_line};
use gripmap::map::{Target, solve_point};
use gripmap::model::Vehicle;
use gripmap::solve::continuation::End;

fn line(id: &str, u: f64, to_deg: f64) -> SpeedLine {
    let grid: Vec<f64> = (0..=(to_deg / 0.05).round() as usize)
        .map(|k| k as f64 * 0.05)
        .collect();
    let vehicle = Vehicle::new(&setup(id));
    let request = LineRequest {
        grid_deg: &grid,
        steer_lines_deg: &[],
        ay_levels: &[],
    };
    speed_line(&vehicle, u, 0.0, request, &|| false)
        .expect("not cancelled")
        .line
}

fn close(what: &str, got: f64, expected: f64, tol: f64) {
    assert!(
        (got - expected).abs() <= tol,
        "{what}: {got} vs {expected} (±{tol})"
    );
}

/// Issue 2, `formula` bullet: "the 20 m/s line reaches the range end with ã_y still
/// rising (limit ≥ 16.766 m/s², a bound; its maximum lies near δ ≈ 12.4°)" (section 8:
/// `end` = `range`, `limit_is_bound`).
#[test]
fn formula_20_ms_reaches_the_range_end_still_rising() {
    let l = line("formula", 20.0, 12.0);
    assert_eq!(l.end, End::Range);
    assert!(l.limit_is_bound);
    let limit = l.limit.expect("a limit");
    close("delta", limit.delta_deg, 12.0, 1e-12);
    // the true maximum lies just past the range: 16.766 near δ ≈ 12.4°
    let wide = line("formula", 20.0, 15.0);
    let max = wide.limit.expect("a limit");
    assert!(!wide.limit_is_bound && max.ay > limit.ay);
    close("ay max", max.ay, 16.766, 5e-4);
    close("delta at max", max.delta_deg, 12.4, 0.05);
}

/// Issue 2, `formula` bullet: "the 40 m/s line has a smooth maximum ã_y ≈ 22.517 at
/// δ ≈ 7.57° (the car understeers and the fronts saturate)".
#[test]
fn formula_40_ms_has_a_smooth_maximum() {
    let l = line("formula", 40.0, 12.0);
    assert_eq!(l.end, End::Range);
    assert!(!l.limit_is_bound);
    let limit = l.limit.expect("a limit");
    close("ay", limit.ay, 22.517, 5e-4);
    close("delta", limit.delta_deg, 7.57, 0.01);
    // the fronts saturate: the car understeers (handling_deg > 0) at the limit
    assert!(limit.handling_deg > 0.0);
}

/// Issue 2, `formula` bullet: "the 60 m/s line ≈ 31.305 at δ ≈ 7.15°".
#[test]
fn formula_60_ms_limit() {
    let limit = line("formula", 60.0, 12.0).limit.expect("a limit");
    close("ay", limit.ay, 31.305, 5e-4);
    close("delta", limit.delta_deg, 7.15, 0.01);
}

/// Issue 2, `formula` bullet: "At 40 m/s and δ = 1°: ρ ≈ 0.004164693 1/m,
/// β ≈ −0.27743°" (section 7 outputs `rho`, `beta_deg`).
#[test]
fn formula_40_ms_at_one_degree() {
    let p = solve_point(&setup("formula"), 40.0, 0.0, Target::SteerDeg(1.0), &|| {
        false
    })
    .expect("solves");
    close("rho", p.rho, 0.004164693, 5e-10);
    close("beta", p.beta_deg, -0.27743, 5e-6);
}

/// Issue 2, `gp2` bullet: "the 50 m/s line ends in a fold at δ ≈ 2.1618° with
/// ã_y ≈ 25.681" (section 8: the first turning point in δ ends the line).
#[test]
fn gp2_50_ms_ends_in_a_fold() {
    let l = line("gp2", 50.0, 12.0);
    assert_eq!(l.end, End::Fold);
    let fold = l.points.last().expect("points");
    close("fold delta", fold.delta_deg, 2.1618, 1e-4);
    close("fold ay", fold.ay, 25.681, 5e-4);
    // nothing past the fold is reported
    assert!(l.points.iter().all(|p| p.delta_deg <= fold.delta_deg));
}

/// Issue 2, `gp2` bullet: "at 30 m/s, δ = 1°: ρ ≈ 0.005263191, β ≈ −0.232831°".
#[test]
fn gp2_30_ms_at_one_degree() {
    let p =
        solve_point(&setup("gp2"), 30.0, 0.0, Target::SteerDeg(1.0), &|| false).expect("solves");
    close("rho", p.rho, 0.005263191, 5e-10);
    close("beta", p.beta_deg, -0.232831, 5e-7);
}

/// Issue 2, `road` bullet: "n_d ≈ −2051 N m at 9 m/s, δ = 18° (opposing the turn) and
/// ≈ +458 N m at 54 m/s, δ = 3°"; the signs are also the section 11 check of
/// figures 7.20 and 7.22 of the chapter.
#[test]
fn road_locked_differential_yaw_moments() {
    let s = setup("road");
    let slow = solve_point(&s, 9.0, 0.0, Target::SteerDeg(18.0), &|| false).expect("solves");
    close("n_d slow", slow.n_d, -2051.0, 1.0);
    let fast = solve_point(&s, 54.0, 0.0, Target::SteerDeg(3.0), &|| false).expect("solves");
    close("n_d fast", fast.n_d, 458.0, 1.0);
}
