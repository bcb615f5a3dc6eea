//! The tyres authored for gripmap (issue 10 item 4) have the characteristics docs/tyres.md
//! states, read off the model: peak lateral friction at FNOMIN and nominal pressure,
//! its fall with load, the slip angle of the peak, and the best camber on the car in
//! the set-up's sign.

mod common;

use common::setup;
use gripmap::map::line::{LineRequest, speed_line};
use gripmap::model::Vehicle;
use gripmap::model::tyre::{AnyTyre, library};
use gripmap::setup::{SetUp, TyreModel};
use serde_json::json;

fn tyre_object(id: &str) -> TyreModel {
    serde_json::from_value(json!({"model": "magic_formula", "tir_id": id})).expect("built in")
}

fn tyre(id: &str) -> AnyTyre {
    tyre_object(id).build()
}

/// (peak μ_y = max |F_y|/F_z, |α| of the peak in deg) of pure lateral slip at `fz`
/// and inclination `gamma` (rad), over α of one sign (`sign` · α ≥ 0), 0.01° steps.
fn peak(tyre: &AnyTyre, fz: f64, gamma: f64, sign: f64) -> (f64, f64) {
    (1..=2500)
        .map(|k| {
            let alpha_deg = 0.01 * k as f64;
            let fy = tyre
                .forces_at_slip(fz, 0.0, sign * alpha_deg.to_radians(), gamma)
                .1;
            (-sign * fy / fz, alpha_deg)
        })
        .fold(
            (f64::MIN, 0.0),
            |best, p| if p.0 > best.0 { p } else { best },
        )
}

fn fnomin(id: &str) -> f64 {
    library::get(id)
        .expect("built in")
        .file()
        .expect("reads")
        .fnomin
}

#[test]
fn race_slick_peak_friction_and_slip_angle() {
    let t = tyre("race_slick");
    let f0 = fnomin("race_slick");
    assert!((3500.0..=4000.0).contains(&f0), "FNOMIN {f0}");
    let (mu, alpha) = peak(&t, f0, 0.0, 1.0);
    assert!((mu - 1.7).abs() < 0.03, "peak μ_y at FNOMIN {mu}");
    assert!((6.0..=8.0).contains(&alpha), "peak at α = {alpha}°");
    // Symmetric file: the other direction is the same.
    let (mu_left, _) = peak(&t, f0, 0.0, -1.0);
    assert!((mu_left - mu).abs() < 1e-9);
    // Falling with load, rising as it lightens.
    let (light, _) = peak(&t, 0.5 * f0, 0.0, 1.0);
    let (heavy, _) = peak(&t, 1.5 * f0, 0.0, 1.0);
    assert!(
        light > mu + 0.02 && heavy < mu - 0.02,
        "{light} {mu} {heavy}"
    );
}

#[test]
fn fsae_slick_nominal_load_and_friction() {
    let t = tyre("fsae_slick");
    let f0 = fnomin("fsae_slick");
    assert!((900.0..=1100.0).contains(&f0), "FNOMIN {f0}");
    let (mu, alpha) = peak(&t, f0, 0.0, 1.0);
    assert!((mu - 1.9).abs() < 0.03, "peak μ_y at FNOMIN {mu}");
    assert!((7.0..=11.0).contains(&alpha), "peak at α = {alpha}°");
    let (heavy, _) = peak(&t, 1.5 * f0, 0.0, 1.0);
    assert!(heavy < mu - 0.02);
}

/// The set-up's camber γ^0 (deg, negative = top towards the centreline) that gives
/// the outer wheel of a left turn its largest peak force: the right wheel, where
/// model.md section 3 puts γ_i2 = γ^0 + Δγ (Δγ = 0 before roll), pushing to +y.
fn best_setup_camber_of_the_outer_wheel(t: &AnyTyre, fz: f64) -> f64 {
    (-80..=80)
        .map(|k| 0.1 * k as f64)
        .map(|camber_deg| (peak(t, fz, camber_deg.to_radians(), -1.0).0, camber_deg))
        .fold(
            (f64::MIN, 0.0),
            |best, p| if p.0 > best.0 { p } else { best },
        )
        .1
}

#[test]
fn the_best_camber_of_one_wheel_is_a_few_degrees_negative() {
    for id in ["race_slick", "fsae_slick"] {
        let best = best_setup_camber_of_the_outer_wheel(&tyre(id), fnomin(id));
        assert!(
            (-4.0..=-2.0).contains(&best),
            "{id}: best set-up camber {best}°"
        );
    }
}

/// The limit ã_y (m/s²) of `setup` at 40 m/s, δ 0–12°.
fn limit_ay(setup: &SetUp) -> f64 {
    let grid: Vec<f64> = (0..=240).map(|k| 0.05 * k as f64).collect();
    let request = LineRequest {
        grid_deg: &grid,
        steer_lines_deg: &[],
        ay_levels: &[],
    };
    let line = speed_line(&Vehicle::new(setup), 40.0, 0.0, request, &|| false)
        .expect("not cancelled")
        .line;
    line.limit.expect("a limit").ay
}

/// On the car (the `formula` set-up with `race_slick` on all four wheels, its roll and
/// camber gain included) the best static camber, in the set-up's sign, is a few
/// degrees negative, and it beats zero camber.
#[test]
fn the_best_camber_on_the_car_is_a_few_degrees_negative() {
    let mut car = setup("formula");
    car.front.tyre = tyre_object("race_slick");
    car.rear.tyre = tyre_object("race_slick");
    let at = |camber_deg: f64| {
        let mut s = car.clone();
        s.front.static_camber_deg = camber_deg;
        s.rear.static_camber_deg = camber_deg;
        limit_ay(&s)
    };
    let scan: Vec<(f64, f64)> = (0..=7).map(|k| -(k as f64)).map(|c| (c, at(c))).collect();
    let (best, top) = scan.iter().copied().fold(
        (0.0, f64::MIN),
        |b, (c, a)| if a > b.1 { (c, a) } else { b },
    );
    assert!(
        (-5.0..=-1.0).contains(&best),
        "best static camber {best}°: {scan:?}"
    );
    assert!(top > scan[0].1 + 0.05, "camber helps: {scan:?}");
}
