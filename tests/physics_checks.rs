//! The checks of model.md section 11, each its own test.

mod common;

use common::{all_points, map, reevaluate, setup};
use gripmap::map::{Point, Target, solve_point};
use gripmap::model::{GRAVITY, Vehicle};
use gripmap::setup::{Differential, Grid, SetUp, StepRange};
use gripmap::solve::Problem;
use gripmap::solve::continuation::straight_running;
use nalgebra::{SMatrix, SVector};

fn point(s: &SetUp, u: f64, delta_deg: f64) -> Point {
    solve_point(s, u, 0.0, Target::SteerDeg(delta_deg), &|| false).expect("on the primary branch")
}

fn small_grid(to: f64, step: f64) -> Grid {
    Grid {
        speeds: vec![15.0, 30.0, 45.0, 60.0],
        steer_deg: StepRange {
            from: 0.0,
            to,
            step,
        },
        steer_lines_deg: vec![1.0, 3.0],
        ay_levels: vec![3.0, 9.0, 15.0],
    }
}

fn assert_mirrored(a: &Point, b: &Point) {
    let close = |x: f64, y: f64, what: &str| {
        assert!(
            (x - y).abs() <= 1e-8 * (1.0 + x.abs()),
            "{what}: {x} vs {y} at u {} δ {}",
            a.u,
            a.delta_deg
        );
    };
    for (x, y, what) in [
        (a.r, -b.r, "r"),
        (a.v, -b.v, "v"),
        (a.rho, -b.rho, "rho"),
        (a.beta_deg, -b.beta_deg, "beta"),
        (a.ay, -b.ay, "ay"),
        (a.n_d, -b.n_d, "n_d"),
        (a.n_x, -b.n_x, "n_x"),
        (a.delta_omega, -b.delta_omega, "delta_omega"),
        (a.omega_h, b.omega_h, "omega_h"),
        (a.drive_force, b.drive_force, "drive_force"),
    ] {
        close(x, y, what);
    }
    // left and right wheels swap: same load and slip magnitude, mirrored forces
    for (l, r) in [
        (a.wheels.fl, b.wheels.fr),
        (a.wheels.fr, b.wheels.fl),
        (a.wheels.rl, b.wheels.rr),
        (a.wheels.rr, b.wheels.rl),
    ] {
        close(l.z, r.z, "z");
        close(l.fx, r.fx, "fx");
        close(l.fy, -r.fy, "fy");
        close(l.gamma_deg, -r.gamma_deg, "gamma");
        close(l.delta_deg, -r.delta_deg, "wheel delta");
    }
}

#[test]
fn steer_reversal_mirrors_the_solution() {
    for id in ["formula", "gp2", "road"] {
        let s = setup(id);
        for (u, d) in [(20.0, 2.0), (35.0, 5.0), (50.0, 1.5)] {
            let left = point(&s, u, d);
            let right = point(&s, u, -d);
            assert!(
                left.r > 0.0 && left.ay > 0.0 && left.rho > 0.0,
                "a left turn has r, ã_y, ρ > 0"
            );
            assert_mirrored(&left, &right);
        }
    }
}

#[test]
fn straight_running_has_no_yaw_and_drive_balances_drag() {
    for id in ["formula", "gp2", "fsae", "road"] {
        let mut s = setup(id);
        s.front.static_toe_deg = 0.0;
        s.rear.static_toe_deg = 0.0;
        for u in [10.0, 40.0, 70.0] {
            let p = point(&s, u, 0.0);
            let w = s.mass * GRAVITY;
            assert!(
                p.r.abs() < 1e-12 && p.v.abs() < 1e-12,
                "{id} {u}: r {} v {}",
                p.r,
                p.v
            );
            assert!(p.delta_omega.abs() < 1e-12 && p.n_x.abs() < 1e-9 * w * s.wheelbase);
            let drag = 0.5 * s.aero.air_density * s.aero.drag_area * u * u;
            assert!(
                (p.drive_force - drag).abs() <= 1e-9 * w,
                "{id} {u}: {} vs {drag}",
                p.drive_force
            );
        }
    }
    // with toe the car is still straight, but the toed tyres add drag of their own
    let s = setup("formula");
    let p = point(&s, 40.0, 0.0);
    assert!(p.r.abs() < 1e-12 && p.v.abs() < 1e-12);
    let drag = 0.5 * s.aero.air_density * s.aero.drag_area * 1600.0;
    assert!(
        p.drive_force > drag + 1.0,
        "toe drag: {} vs {drag}",
        p.drive_force
    );
}

/// The single-track set-up of the linear-limit check: no aero, no toe, no roll steer,
/// no camber thrust, open differential.
fn linear_setup() -> SetUp {
    let mut s = setup("formula");
    s.aero.front_downforce_area = 0.0;
    s.aero.rear_downforce_area = 0.0;
    s.aero.drag_area = 0.0;
    for axle in [&mut s.front, &mut s.rear] {
        axle.static_toe_deg = 0.0;
        axle.roll_steer = 0.0;
        axle.tyre
            .theoretical_slip_mut()
            .expect("a section 4 tyre")
            .camber_slip_ratio = 0.0;
    }
    s.driveline.differential = Differential::Open;
    s
}

/// 1/(l + (m u²/l)(a2/C1 − a1/C2)) with C_i = 2K(Z_i^0), from the set-up alone.
fn single_track_gain(s: &SetUp, u: f64) -> f64 {
    let l = s.wheelbase;
    let a2 = s.front_weight_fraction * l;
    let a1 = l - a2;
    let stiffness = |t: &gripmap::setup::TyreParams, z: f64| {
        let q = t.stiffness_peak_load_ratio;
        t.slip_stiffness * (2.0 * (z / (q * t.nominal_load)).atan()).sin()
            / (2.0 * (1.0 / q).atan()).sin()
    };
    let w = s.mass * GRAVITY;
    let c1 = 2.0
        * stiffness(
            s.front.tyre.theoretical_slip().expect("a section 4 tyre"),
            w * a2 / (2.0 * l),
        );
    let c2 = 2.0
        * stiffness(
            s.rear.tyre.theoretical_slip().expect("a section 4 tyre"),
            w * a1 / (2.0 * l),
        );
    1.0 / (l + s.mass * u * u / l * (a2 / c1 - a1 / c2))
}

#[test]
fn curvature_gain_tends_to_the_single_track_value() {
    let s = linear_setup();
    let delta = 0.001_f64;
    for u in [5.0, 20.0, 40.0, 60.0] {
        let p = point(&s, u, delta);
        let gain = p.rho / delta.to_radians();
        let expected = single_track_gain(&s, u);
        assert!(
            ((gain - expected) / expected).abs() < 1e-5,
            "u {u}: {gain} vs {expected}"
        );
    }
}

#[test]
fn exact_slope_at_straight_running_is_the_single_track_gain() {
    // Implicit-function theorem at δ = 0: dy/dδ = −J_y⁻¹ J_δ, with ρ = (r l/u)/l.
    let s = linear_setup();
    let vehicle = Vehicle::new(&s);
    for u in [5.0, 20.0, 40.0, 60.0] {
        let problem = Problem {
            vehicle: &vehicle,
            u,
            ax_pseudo: 0.0,
        };
        let y0 = straight_running(&problem)
            .expect("straight running solves")
            .y;
        let (_, jac) = problem.jacobian(&y0);
        let jy: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
        let jd: SVector<f64, 5> = jac.column(5).into_owned();
        let dy = jy.lu().solve(&(-jd)).expect("regular at straight running");
        let slope = dy[1] / s.wheelbase;
        let expected = single_track_gain(&s, u);
        assert!(
            ((slope - expected) / expected).abs() < 1e-9,
            "u {u}: {slope} vs {expected}"
        );
    }
}

#[test]
fn open_differential_has_no_yaw_moment() {
    let s = setup("formula");
    let m = map(&s, &small_grid(12.0, 0.5), 0.0);
    let tol = 1e-9 * s.mass * GRAVITY * s.rear.track;
    let points = all_points(&m);
    assert!(points.len() > 100);
    for p in points {
        assert!(
            p.n_d.abs() <= tol,
            "n_d {} at u {} δ {}",
            p.n_d,
            p.u,
            p.delta_deg
        );
    }
}

#[test]
fn limited_slip_bias_stays_within_the_torque_bias_ratio() {
    let s = setup("gp2");
    let Differential::LimitedSlip { efficiency, .. } = s.driveline.differential else {
        panic!("gp2 has a limited-slip differential")
    };
    for ax in [-0.5, 0.0, 0.5] {
        let m = map(&s, &small_grid(10.0, 0.5), ax);
        let mut biased = 0;
        for p in all_points(&m).into_iter().filter(|p| p.delta_deg > 0.0) {
            let ratio = p.wheels.rr.fx / p.wheels.rl.fx;
            assert!(
                ratio >= efficiency * (1.0 - 1e-9) && ratio <= (1.0 + 1e-9) / efficiency,
                "ratio {ratio} at u {} δ {} ax {ax}",
                p.u,
                p.delta_deg
            );
            biased += usize::from((ratio - 1.0).abs() > 0.1);
        }
        assert!(
            biased > 10,
            "the differential does bias torque somewhere ({biased})"
        );
    }
}

#[test]
fn limited_slip_with_full_efficiency_is_open() {
    let mut lsd = setup("gp2");
    lsd.driveline.differential = Differential::LimitedSlip {
        efficiency: 1.0,
        sharpness: 1000.0,
    };
    let mut open = lsd.clone();
    open.driveline.differential = Differential::Open;
    for (u, d) in [(20.0, 3.0), (40.0, 2.0), (60.0, 1.0)] {
        let a = point(&lsd, u, d);
        let b = point(&open, u, d);
        for (x, y) in [
            (a.r, b.r),
            (a.v, b.v),
            (a.delta_omega, b.delta_omega),
            (a.omega_h, b.omega_h),
        ] {
            assert!((x - y).abs() < 1e-9 * (1.0 + x.abs()), "{x} vs {y}");
        }
        assert!(a.n_d.abs() < 1e-6);
    }
}

/// The bias law F_x22 = η^(ζ s) F_x21 keeps both rear forces of one sign, so η → 0
/// approaches the locked differential where the locked solution's rear forces share a
/// sign (here: fast and lightly steered, both wheels driving against the drag). Where a
/// locked axle brakes one wheel and drives the other (9 m/s, 18°) no torque-bias law can
/// follow it: there the faster wheel's force goes to zero instead.
#[test]
fn limited_slip_approaches_locked_as_efficiency_vanishes() {
    let base = setup("road");
    let (u, d) = (54.0, 3.0);
    let locked = point(&base, u, d);
    assert!(
        locked.wheels.rl.fx > 0.0 && locked.wheels.rr.fx > 0.0,
        "both rear wheels drive"
    );
    let mut gaps = Vec::new();
    for eta in [0.5, 0.1, 1e-2, 1e-4, 1e-8] {
        let mut s = base.clone();
        s.driveline.differential = Differential::LimitedSlip {
            efficiency: eta,
            sharpness: 1000.0,
        };
        let p = point(&s, u, d);
        gaps.push(((p.n_d - locked.n_d).abs(), p.delta_omega.abs()));
    }
    for w in gaps.windows(2) {
        assert!(
            w[1].0 < w[0].0 && w[1].1 < w[0].1,
            "approach is monotone: {gaps:?}"
        );
    }
    let (gap, dw) = *gaps.last().expect("five efficiencies");
    assert!(
        gap < 0.1 * locked.n_d.abs(),
        "η = 1e-8 within 10 % of locked: {gaps:?}"
    );
    assert!(dw < 1e-3, "wheel speeds nearly equal: {dw}");
}

#[test]
fn load_transfer_balances_the_overturning_moment_at_every_point() {
    for id in ["formula", "fsae", "road"] {
        let s = setup(id);
        let m = map(&s, &small_grid(10.0, 1.0), 0.0);
        for p in all_points(&m) {
            let w = &p.wheels;
            let moment =
                (w.fr.z - w.fl.z) / 2.0 * s.front.track + (w.rr.z - w.rl.z) / 2.0 * s.rear.track;
            let expected = s.mass * p.ay * s.cg_height;
            assert!(
                (moment - expected).abs() <= 1e-9 * s.mass * GRAVITY,
                "{id}: {moment} vs {expected}"
            );
        }
    }
}

#[test]
fn locked_differential_opposes_tight_turns_and_helps_fast_ones() {
    let s = setup("road");
    let slow = point(&s, 9.0, 18.0);
    assert!(
        slow.r > 0.0 && slow.n_d < 0.0,
        "n_d {} opposes r {}",
        slow.n_d,
        slow.r
    );
    // outer rear brakes, inner rear drives
    assert!(slow.wheels.rr.fx < 0.0 && slow.wheels.rl.fx > 0.0);
    let fast = point(&s, 54.0, 3.0);
    assert!(
        fast.r > 0.0 && fast.n_d > 0.0,
        "n_d {} follows r {}",
        fast.n_d,
        fast.r
    );
}

#[test]
fn every_point_of_a_map_passes_the_acceptance_test() {
    let s = setup("gp2");
    let m = map(&s, &small_grid(10.0, 0.25), 0.5);
    for p in all_points(&m) {
        let r = reevaluate(&s, 0.5, p);
        assert!(r <= 1e-9, "residual {r} at u {} δ {}", p.u, p.delta_deg);
        assert!(
            (p.residual - r).abs() < 1e-12,
            "reported residual is the real one"
        );
    }
}

/// A solve at a lateral acceleration is the first point of the primary branch with
/// u r = ay: the same state as the solve at that point's steer, for left and right
/// turns, and beyond the limit it is refused.
#[test]
fn solve_at_a_lateral_acceleration_finds_the_branch_point() {
    let s = setup("formula");
    for (u, ay) in [(40.0, 5.0), (40.0, 20.0), (60.0, 30.0), (20.0, -12.0)] {
        let p = solve_point(&s, u, 0.0, Target::Ay(ay), &|| false).expect("below the limit");
        assert!((p.ay - ay).abs() <= 1e-9 * ay.abs(), "ay {} vs {ay}", p.ay);
        let same = point(&s, u, p.delta_deg);
        assert!(
            (same.r - p.r).abs() < 1e-9 && (same.v - p.v).abs() < 1e-9,
            "u {u} ay {ay}"
        );
    }
    let beyond = solve_point(&s, 40.0, 0.0, Target::Ay(23.0), &|| false);
    assert!(
        matches!(
            beyond,
            Err(gripmap::map::SinglePointError::BeyondLimit { .. })
        ),
        "{beyond:?}"
    );
}
