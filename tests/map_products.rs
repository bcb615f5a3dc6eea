//! The MAP products of model.md section 8 on the presets' default grids.

mod common;

use common::{all_points, default_grid, map, reevaluate, reference_grid, setup};
use gripmap::map::{Map, MapRequest, compute, line_count};
use gripmap::model::Vehicle;
use gripmap::solve::Problem;
use gripmap::solve::continuation::{Cancelled, End, trace};
use gripmap::solve::refine::at_delta;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

const PRESETS: [&str; 4] = ["formula", "gp2", "fsae", "road"];

fn preset_map(id: &str) -> Map {
    map(&setup(id), &default_grid(id), 0.0)
}

#[test]
fn every_point_of_every_preset_map_is_a_verified_solution() {
    for id in PRESETS {
        let s = setup(id);
        let m = preset_map(id);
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
            let numbers = [
                p.r,
                p.v,
                p.beta_deg,
                p.rho,
                p.ay,
                p.ax,
                p.handling_deg,
                p.omega_h,
                p.n_x,
                p.n_d,
                p.n_f,
                p.alpha1_deg,
                p.alpha2_deg,
                p.drive_force,
            ];
            assert!(
                numbers.iter().all(|x| x.is_finite()),
                "{id}: finite outputs"
            );
            assert!(p.radius.is_none_or(f64::is_finite));
            assert_eq!(p.radius.is_none(), p.rho == 0.0);
        }
    }
}

#[test]
fn lines_hit_the_requested_values_exactly() {
    let m = preset_map("gp2");
    let grid = default_grid("gp2");
    let deltas = grid.steer_deg.values();
    for line in &m.lines.constant_speed {
        assert_eq!(line.grid.len(), deltas.len());
        for (k, at) in line.grid.iter().enumerate() {
            if let Some(at) = at {
                let p = &line.points[*at];
                assert!((p.delta_deg - deltas[k]).abs() < 1e-12 && p.u == line.u);
            }
        }
        assert!(
            line.points
                .windows(2)
                .all(|w| w[0].delta_deg <= w[1].delta_deg),
            "δ order"
        );
        if line.end == End::Range {
            assert_eq!(
                line.points.last().map(|p| p.delta_deg),
                deltas.last().copied()
            );
        }
    }
    for steer in &m.lines.constant_steer {
        assert!(!steer.points.is_empty());
        for p in &steer.points {
            assert!((p.delta_deg - steer.delta_deg).abs() < 1e-12);
        }
    }
    for level in &m.lines.constant_ay {
        for p in &level.points {
            assert!(
                (p.ay - level.ay).abs() <= 1e-9 * level.ay,
                "{} vs {}",
                p.ay,
                level.ay
            );
        }
    }
}

#[test]
fn ay_levels_cross_exactly_the_speeds_whose_limit_reaches_them() {
    let m = preset_map("formula");
    for level in &m.lines.constant_ay {
        let reaching: Vec<f64> = m
            .lines
            .constant_speed
            .iter()
            .filter(|l| l.limit.as_ref().is_some_and(|p| p.ay >= level.ay))
            .map(|l| l.u)
            .collect();
        let crossed: Vec<f64> = level.points.iter().map(|p| p.u).collect();
        assert_eq!(crossed, reaching, "level {}", level.ay);
        // the first crossing: no earlier grid point of that speed line reaches the level
        for p in &level.points {
            let line = m
                .lines
                .constant_speed
                .iter()
                .find(|l| l.u == p.u)
                .expect("its line");
            assert!(
                line.points
                    .iter()
                    .filter(|q| q.delta_deg < p.delta_deg)
                    .all(|q| q.ay < level.ay + 1e-9)
            );
        }
    }
    // low levels cross every speed, the highest only the fast ones (the physical grip)
    assert_eq!(
        m.lines.constant_ay[0].points.len(),
        m.lines.constant_speed.len()
    );
    let top = m.lines.constant_ay.last().expect("levels");
    assert!(
        top.points.len() < m.lines.constant_speed.len() / 2
            && top.points.iter().all(|p| p.u > 50.0)
    );
}

/// The limit is the largest ã_y on the primary branch to 1e-4 relative: scan the branch
/// finely around it with solves at fixed δ.
#[test]
fn limits_are_located_to_1e_4_relative() {
    for (id, u) in [
        ("formula", 40.0),
        ("formula", 70.0),
        ("gp2", 50.0),
        ("fsae", 15.0),
        ("road", 30.0),
    ] {
        let s = setup(id);
        let grid = default_grid(id);
        let last = grid.steer_deg.values().last().copied().expect("grid");
        let vehicle = Vehicle::new(&s);
        let problem = Problem {
            vehicle: &vehicle,
            u,
            ax_pseudo: 0.0,
        };
        let branch = trace(&problem, last.to_radians(), &|| false).expect("not cancelled");
        let m = map(
            &s,
            &gripmap::setup::Grid {
                speeds: vec![u],
                ..grid
            },
            0.0,
        );
        let line = &m.lines.constant_speed[0];
        let limit = line.limit.as_ref().expect("a limit");
        let reach = line.points.last().expect("points").delta_deg;
        let mut best = f64::NEG_INFINITY;
        for k in -400..=400 {
            let d = limit.delta_deg + k as f64 * 0.001;
            if d <= 0.0 || d > reach {
                continue;
            }
            let sol = at_delta(&problem, &branch, d.to_radians()).expect("on the branch");
            best = best.max(problem.ay(&sol.y));
        }
        assert!(
            best <= limit.ay * (1.0 + 1e-4),
            "{id} {u}: scan {best} above limit {}",
            limit.ay
        );
        assert!(
            best >= limit.ay * (1.0 - 1e-4),
            "{id} {u}: limit {} not reached by scan {best}",
            limit.ay
        );
    }
}

#[test]
fn handling_surface_joins_neighbouring_grid_points() {
    let m = preset_map("formula");
    let s = &m.handling_surface;
    let vertices: usize = m
        .lines
        .constant_speed
        .iter()
        .map(|l| l.grid.iter().flatten().count())
        .sum();
    assert_eq!(s.x.len(), vertices);
    assert!(s.y.len() == vertices && s.z.len() == vertices);
    let cells: usize = m
        .lines
        .constant_speed
        .windows(2)
        .map(|w| {
            (0..w[0].grid.len() - 1)
                .filter(|&j| {
                    w[0].grid[j].is_some()
                        && w[0].grid[j + 1].is_some()
                        && w[1].grid[j].is_some()
                        && w[1].grid[j + 1].is_some()
                })
                .count()
        })
        .sum();
    assert_eq!(s.i.len(), 2 * cells);
    assert!(s.i.len() == s.j.len() && s.j.len() == s.k.len());
    assert!(
        s.i.iter()
            .chain(&s.j)
            .chain(&s.k)
            .all(|&v| (v as usize) < vertices)
    );
    // vertices are (ã_y, lρ, handling_deg) of the grid points
    let first =
        &m.lines.constant_speed[0].points[m.lines.constant_speed[0].grid[10].expect("solved")];
    let v = m.lines.constant_speed[0].grid[..10]
        .iter()
        .flatten()
        .count();
    assert_eq!(
        (s.x[v], s.y[v], s.z[v]),
        (first.ay, first.l_over_r, first.handling_deg)
    );
}

#[test]
fn physical_grip_read_off() {
    let m = map(&setup("formula"), &reference_grid(), 0.0);
    let g = &m.physical_grip;
    let all = g.reached_by_all.as_ref().expect("every line has a limit");
    let min = m
        .lines
        .constant_speed
        .iter()
        .map(|l| l.limit.as_ref().expect("limit").ay)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(all.ay, min);
    assert_eq!(all.u, 20.0);
    assert!(all.is_bound, "the 20 m/s line is still rising at 12°");
    let nd = g.no_downforce.as_ref().expect("solves");
    assert_eq!(nd.u, 20.0);
    assert!(nd.ay < all.ay, "downforce helps even at 20 m/s");
    assert!((nd.ay_g - nd.ay / 9.81).abs() < 1e-12);
    assert!(
        nd.ay_g > 1.3 && nd.ay_g < 1.7,
        "about the tyres' μ: {}",
        nd.ay_g
    );
}

#[test]
fn result_does_not_depend_on_the_thread_count() {
    let s = setup("gp2");
    let grid = gripmap::setup::Grid {
        speeds: vec![20.0, 30.0, 40.0, 50.0, 60.0],
        ..default_grid("gp2")
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        let mut m = pool.install(|| map(&s, &grid, 0.5));
        m.stats.time_ms = 0.0;
        m
    };
    assert_eq!(run(1), run(3));
}

#[test]
fn progress_counts_every_line_and_cancellation_stops_the_work() {
    let request = MapRequest {
        setup: setup("formula"),
        grid: reference_grid(),
        ax_pseudo: 0.0,
    };
    let seen = Mutex::new(Vec::new());
    compute(
        &request,
        &|done, total| seen.lock().expect("lock").push((done, total)),
        &|| false,
    )
    .expect("runs");
    let mut seen = seen.into_inner().expect("lock");
    seen.sort();
    let total = line_count(&request.grid);
    assert_eq!(seen, (1..=total).map(|d| (d, total)).collect::<Vec<_>>());

    let polls = AtomicUsize::new(0);
    let result = compute(&request, &|_, _| {}, &|| {
        polls.fetch_add(1, Ordering::Relaxed) > 5
    });
    assert_eq!(result.err(), Some(Cancelled));
}

/// Above an oversteering car's critical speed the branch from straight running turns
/// the other way (ã_y < 0 for δ > 0) and folds: the limit is straight running itself.
#[test]
fn limit_of_a_line_that_turns_away_is_straight_running() {
    let mut s = setup("fsae");
    s.mass = 213.5;
    s.yaw_inertia = 77.0;
    s.cg_height = 0.15;
    s.front_weight_fraction = 0.35;
    s.front.roll_stiffness = 6522.18;
    s.rear.roll_stiffness = 6696.66;
    for a in [&mut s.front, &mut s.rear] {
        a.static_camber_deg = 0.0;
        a.static_toe_deg = 0.0;
        a.tyre
            .theoretical_slip_mut()
            .expect("a section 4 tyre")
            .friction = 0.8;
    }
    s.aero.front_downforce_area = 0.45;
    s.aero.rear_downforce_area = 1.13;
    s.aero.drag_area = 0.0;
    s.driveline.differential = gripmap::setup::Differential::Open;
    let grid = gripmap::setup::Grid {
        speeds: vec![36.0, 65.0],
        ..default_grid("fsae")
    };
    let m = map(&s, &grid, 0.0);
    let slow = &m.lines.constant_speed[0];
    assert!(slow.limit.as_ref().expect("limit").ay > 5.0);
    let fast = &m.lines.constant_speed[1];
    assert_eq!(fast.end, End::Fold);
    let limit = fast.limit.as_ref().expect("limit");
    assert_eq!((limit.ay, limit.delta_deg), (0.0, 0.0));
    assert!(
        fast.points.iter().all(|p| p.ay <= 0.0),
        "the branch turns away"
    );
    assert_eq!(
        m.physical_grip.reached_by_all.as_ref().map(|g| g.ay),
        Some(0.0)
    );
}

#[test]
fn the_understeer_summary_agrees_with_the_lines_near_straight_running() {
    // A steer grid of small steps: ρ/δ of the first points tends to the exact gain. Not
    // for the limited-slip cars (gp2, fsae): their law is smooth but steep, ζ =
    // atan(χ Δω)/(π/2) with χ = 1000 s, so it leaves its linear range at steers of
    // about 0.01° (the unit tests of `solve::understeer` check every preset at 1e-5 rad).
    for id in ["formula", "road"] {
        let mut grid = default_grid(id);
        grid.steer_deg.to = 0.2;
        grid.steer_deg.step = 0.1;
        grid.steer_lines_deg.clear();
        grid.ay_levels.clear();
        let m = map(&setup(id), &grid, 0.0);
        let summary = &m.understeer;
        assert_eq!(summary.curvature_gain.len(), grid.speeds.len());
        for (line, gain) in m.lines.constant_speed.iter().zip(&summary.curvature_gain) {
            let gain = gain.expect("straight running solves on every preset's grid");
            let secant = |j: usize| {
                let p = &line.points[line.grid[j].expect("the small steers solve")];
                p.rho / p.delta_deg.to_radians()
            };
            // ρ/δ = K (1 + c δ²) + O(δ⁴): Richardson on δ = 0.1° and 0.2° leaves O(δ⁴)
            // (1e-6 relative for the formula car at 74 m/s, c ≈ 340), and a MAP point is
            // accurate to its residual (≤ 1e-9 scaled), a few 1e-6 of ρ at these steers.
            let extrapolated = (4.0 * secant(1) - secant(2)) / 3.0;
            assert!(
                (extrapolated - gain).abs() < 2e-5 * gain.abs(),
                "{id} at {} m/s: ρ/δ extrapolated {extrapolated} gain {gain}",
                line.u
            );
        }
        // A critical speed is one of an oversteering car: above it (or its search's
        // end) the gain is negative, below it positive.
        if let Some(c) = summary.critical_speed {
            for (u, gain) in grid.speeds.iter().zip(&summary.curvature_gain) {
                if let Some(g) = gain {
                    assert_eq!(*g > 0.0, *u < c, "{id} at {u} m/s, critical {c}");
                }
            }
        }
    }
}
