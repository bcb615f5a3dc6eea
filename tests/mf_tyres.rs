//! The vehicle checks of model.md section 12 with Magic Formula 6.1 tyres read from a
//! `.tir` file, and section 11's symmetry with them.

mod common;

use common::{all_points, default_grid, map, reevaluate, setup};
use gripmap::map::line::{LineRequest, speed_line};
use gripmap::map::{Point, SpeedLine};
use gripmap::model::Vehicle;
use gripmap::model::tyre::tir::TirFile;
use gripmap::model::tyre::{AnyTyre, MagicFormula6, MfOptions, WheelSide};
use gripmap::solve::continuation::End;
use serde_json::json;

const MF61: &str = include_str!("../tyres/MagicFormula61_Parameters.tir");

/// The `formula` preset with the MF 6.1 sample on all four wheels at the file's
/// pressure; `mirror` false reads the file as if it had no TYRESIDE.
fn vehicle(alpha_star: bool, mirror: bool) -> Vehicle<AnyTyre> {
    let text = if mirror {
        MF61.to_owned()
    } else {
        MF61.replace("'RIGHT'", "'SYMMETRIC'")
    };
    let file = TirFile::parse(&text).expect("the sample reads");
    let options = MfOptions {
        alpha_star,
        ..MfOptions::default()
    };
    let tyre = AnyTyre::MagicFormula(Box::new(MagicFormula6::new(&file, &options).unwrap()));
    Vehicle::with_tyres(&setup("formula"), [tyre.clone(), tyre])
}

fn line(vehicle: &Vehicle<AnyTyre>, sign: f64) -> SpeedLine {
    let grid: Vec<f64> = (0..=240).map(|k| sign * 0.05 * k as f64).collect();
    let request = LineRequest {
        grid_deg: &grid,
        steer_lines_deg: &[],
        ay_levels: &[],
    };
    speed_line(vehicle, 40.0, 0.0, request, &|| false)
        .expect("not cancelled")
        .line
}

fn limit(line: &SpeedLine) -> &Point {
    line.limit.as_ref().expect("a limit")
}

#[test]
fn formula_with_the_mf61_sample_at_40_m_s() {
    let l = line(&vehicle(false, true), 1.0);
    let top = limit(&l);
    assert!(!l.limit_is_bound, "an interior maximum");
    assert!((top.ay - 16.0781).abs() < 1e-4, "limit ã_y {}", top.ay);
    assert!(
        (top.delta_deg - 4.741).abs() < 2e-3,
        "δ at the limit {}",
        top.delta_deg
    );
    assert_eq!(l.end, End::Range);
    let last = l.points.last().expect("points");
    assert!((last.delta_deg - 12.0).abs() < 1e-9);
    assert!((last.ay - 14.817).abs() < 1e-3, "ã_y at 12° {}", last.ay);
}

/// The same check with the tyre given the way a user gives it: the set-up schema's
/// tyre object naming the built-in sample, on both axles of `formula`.
#[test]
fn formula_with_the_built_in_mf61_through_the_set_up_schema() {
    let mut setup = setup("formula");
    let tyre = json!({"model": "magic_formula", "tir_id": "mf61_sample"});
    setup.front.tyre = serde_json::from_value(tyre.clone()).expect("a tyre object");
    setup.rear.tyre = serde_json::from_value(tyre).expect("a tyre object");
    let l = line(&Vehicle::new(&setup), 1.0);
    let top = limit(&l);
    assert!(!l.limit_is_bound, "an interior maximum");
    assert!((top.ay - 16.0781).abs() < 1e-4, "limit ã_y {}", top.ay);
    assert!((top.delta_deg - 4.741).abs() < 2e-3, "δ {}", top.delta_deg);
    assert_eq!(l.end, End::Range);
}

#[test]
fn without_mirroring_and_with_alpha_star() {
    let unmirrored = line(&vehicle(false, false), 1.0);
    assert!(
        (limit(&unmirrored).ay - 16.1851).abs() < 1e-4,
        "without mirroring {}",
        limit(&unmirrored).ay
    );
    let star = line(&vehicle(true, true), 1.0);
    assert!(
        (limit(&star).ay - 16.0800).abs() < 1e-4,
        "alpha_star {}",
        limit(&star).ay
    );
}

/// Section 11: δ → −δ mirrors the solution, left and right wheels swapping.
fn mirror_gap(vehicle: &Vehicle<AnyTyre>) -> f64 {
    let left = line(vehicle, 1.0);
    let right = line(vehicle, -1.0);
    let mut worst: f64 = 0.0;
    assert_eq!(left.grid.len(), right.grid.len());
    for (ka, kb) in left.grid.iter().zip(&right.grid) {
        let (Some(ka), Some(kb)) = (ka, kb) else {
            panic!("every grid δ solves on both sides");
        };
        let (a, b) = (&left.points[*ka], &right.points[*kb]);
        assert_eq!(a.delta_deg, -b.delta_deg);
        for (x, y) in [
            (a.ay, -b.ay),
            (a.r, -b.r),
            (a.v, -b.v),
            (a.wheels.fl.z, b.wheels.fr.z),
            (a.wheels.rl.z, b.wheels.rr.z),
            (a.wheels.fl.fy, -b.wheels.fr.fy),
            (a.wheels.rr.fy, -b.wheels.rl.fy),
        ] {
            worst = worst.max((x - y).abs() / (1.0 + x.abs()));
        }
    }
    worst
}

#[test]
fn symmetry_holds_with_mirroring_and_fails_without() {
    let with = mirror_gap(&vehicle(false, true));
    assert!(with < 1e-8, "mirrored tyres: gap {with}");
    let without = mirror_gap(&vehicle(false, false));
    assert!(
        without > 1e-3,
        "unmirrored tyres must break symmetry: gap {without}"
    );
}

/// Every point of every Magic Formula preset's default MAP, re-evaluated with the
/// model alone (no solver), satisfies the residuals, and its numbers are finite.
#[test]
fn every_point_of_every_mf_preset_map_is_a_verified_solution() {
    for id in ["formula-mf", "gp2-mf", "fsae-mf"] {
        let s = setup(id);
        assert!(s.rear.tyre.magic_formula().is_some(), "{id} runs MF tyres");
        let m = map(&s, &default_grid(id), 0.0);
        assert_eq!(m.stats.failures, 0, "{id}: no requested point fails");
        let points = all_points(&m);
        assert!(points.len() > 1000, "{id}: {} points", points.len());
        for p in points {
            let r = reevaluate(&s, 0.0, p);
            assert!(
                r <= 1e-9,
                "{id}: residual {r} at u {} δ {}",
                p.u,
                p.delta_deg
            );
            assert!(p.ay.is_finite() && p.r.is_finite() && p.v.is_finite());
        }
        // The MF tyre makes a different car from the section 4 one.
        let base = map(&setup(id.trim_end_matches("-mf")), &default_grid(id), 0.0);
        let top = |m: &gripmap::map::Map| m.lines.constant_speed[0].limit.as_ref().map(|p| p.ay);
        assert_ne!(top(&m), top(&base), "{id}");
    }
}

/// `tire_outside_range` on every point: false with the section 4 tyre; with an MF
/// tyre, exactly whether some wheel's Z⁺, κ, α or γ (file frame) leaves the file's
/// ranges, recomputed here from the point's own wheel data and the tyre alone.
#[test]
fn tire_outside_range_is_reported_on_every_point() {
    let grid = gripmap::setup::Grid {
        speeds: vec![30.0, 50.0],
        steer_deg: gripmap::setup::StepRange {
            from: 0.0,
            to: 6.0,
            step: 0.25,
        },
        steer_lines_deg: vec![],
        ay_levels: vec![],
    };
    let plain = map(&setup("formula"), &grid, 0.0);
    assert!(all_points(&plain).iter().all(|p| !p.tire_outside_range));

    // The sample with a slip-angle range of ±0.03 rad, so larger steer leaves it.
    let text = MF61
        .replace("ALPMIN                   =    -0.96", "ALPMIN = -0.03")
        .replace("ALPMAX                   =    0.96", "ALPMAX = 0.03");
    let tyre_object = json!({"model": "magic_formula", "tir": text});
    let mut car = setup("formula");
    car.front.tyre = serde_json::from_value(tyre_object.clone()).expect("a tyre object");
    car.rear.tyre = serde_json::from_value(tyre_object).expect("a tyre object");
    let mf = car.rear.tyre.magic_formula().expect("MF").tyre().clone();
    let m = map(&car, &grid, 0.0);
    let points = all_points(&m);
    let (mut inside, mut outside) = (0, 0);
    for p in &points {
        let w = &p.wheels;
        let wheels = [
            (WheelSide::Left, &w.fl),
            (WheelSide::Right, &w.fr),
            (WheelSide::Left, &w.rl),
            (WheelSide::Right, &w.rr),
        ];
        let want = wheels.iter().any(|(side, w)| {
            mf.tyre_outside_range(*side, w.z, w.gamma_deg.to_radians(), w.sigma_x, w.sigma_y)
        });
        assert_eq!(p.tire_outside_range, want, "u {} δ {}", p.u, p.delta_deg);
        if want {
            outside += 1;
        } else {
            inside += 1;
        }
    }
    assert!(
        inside > 0 && outside > 0,
        "{inside} inside, {outside} outside"
    );
}

/// The tyre object of built-in `id` at `pressure` (a fraction in [0, 1] of the file's
/// allowed range) with λ overrides.
fn mf_tyre(id: &str, pressure: f64, scaling: &[(&str, f64)]) -> gripmap::setup::TyreModel {
    let builtin = gripmap::model::tyre::library::get(id).expect("a built-in tyre");
    let file = builtin.file().expect("reads");
    let range = gripmap::request::tyre::pressure_range(&file).expect("the file has NOMPRES");
    let (lo, hi) = (
        range.lo.value().0.expect("a minimum"),
        range.hi.value().0.expect("a maximum"),
    );
    let scaling: serde_json::Map<String, serde_json::Value> = scaling
        .iter()
        .map(|&(n, v)| (n.to_owned(), json!(v)))
        .collect();
    gripmap::request::tyre::read(json!({"model": "magic_formula", "tir_id": id,
        "pressure": lo + pressure * (hi - lo), "scaling": scaling}))
    .expect("a valid tyre object")
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 24, ..Default::default() })]

    /// MAPs of the Magic Formula presets over random pressures (anywhere in each file's
    /// range, front and rear apart), λ scalings of grip and stiffness, and loads (mass
    /// and downforce scaled): no panic, nothing non-finite, every point a verified
    /// solution re-evaluated without the solver.
    #[test]
    fn random_pressures_scalings_and_loads_give_verified_maps(
        preset in proptest::sample::select(vec!["formula-mf", "gp2-mf", "fsae-mf"]),
        front_pressure in 0.0..=1.0_f64,
        rear_pressure in 0.0..=1.0_f64,
        lmuy in 0.5..1.5_f64,
        lmux in 0.5..1.5_f64,
        lky in 0.5..2.0_f64,
        lfzo in 0.7..1.3_f64,
        mass_factor in 0.8..1.25_f64,
        downforce_factor in 0.0..1.5_f64,
        ax in -0.5..0.5_f64,
    ) {
        let mut s = setup(preset);
        let id = |t: &gripmap::setup::TyreModel| {
            t.magic_formula().and_then(|m| m.fields().tir_id.clone()).expect("a built-in")
        };
        let scaling = [("LMUY", lmuy), ("lmux", lmux), ("LKY", lky), ("LFZO", lfzo)];
        s.front.tyre = mf_tyre(&id(&s.front.tyre), front_pressure, &scaling);
        s.rear.tyre = mf_tyre(&id(&s.rear.tyre), rear_pressure, &scaling[..2]);
        s.mass *= mass_factor;
        s.aero.front_downforce_area *= downforce_factor;
        s.aero.rear_downforce_area *= downforce_factor;
        proptest::prop_assert_eq!(gripmap::request::validate(&s), Ok(()));
        let grid = gripmap::setup::Grid {
            speeds: vec![15.0, 35.0, 55.0],
            steer_deg: gripmap::setup::StepRange { from: 0.0, to: 8.0, step: 0.5 },
            steer_lines_deg: vec![1.0, 3.0],
            ay_levels: vec![4.0, 12.0],
        };
        let m = map(&s, &grid, ax);
        let points = all_points(&m);
        proptest::prop_assert!(!points.is_empty());
        for p in points {
            let r = reevaluate(&s, ax, p);
            proptest::prop_assert!(r <= 1e-9, "{}: residual {} at u {} δ {}", preset, r, p.u, p.delta_deg);
            let numbers = [p.r, p.v, p.beta_deg, p.ay, p.ax, p.omega_h, p.delta_omega, p.n_x,
                p.alpha1_deg, p.alpha2_deg, p.drive_force];
            proptest::prop_assert!(numbers.iter().all(|x| x.is_finite()), "{}: {:?}", preset, numbers);
            for w in [p.wheels.fl, p.wheels.fr, p.wheels.rl, p.wheels.rr] {
                proptest::prop_assert!([w.z, w.fx, w.fy, w.sigma_x, w.sigma_y].iter().all(|x| x.is_finite()));
            }
        }
        let surface = &m.handling_surface;
        proptest::prop_assert!(surface.x.iter().chain(&surface.y).chain(&surface.z).all(|x| x.is_finite()));
    }
}
