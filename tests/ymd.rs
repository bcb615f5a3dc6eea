//! The yaw moment diagram (model.md section 16): its figures, its points re-evaluated,
//! the trim points against `/v1/solve`'s steady states, the largest trimmed ã_y
//! against the MAP's limit, and the exact derivatives against central differences.

use gripmap::map::{self, MapRequest, Point, Target, solve_point};
use gripmap::model::{Rates, Vehicle};
use gripmap::setup::{Grid, SetUp, StepRange, presets::preset};
use gripmap::ymd::problem::YmdProblem;
use gripmap::ymd::{self, Ymd, YmdRequest};

fn setup(id: &str) -> SetUp {
    preset(id).expect("a preset").setup.clone()
}

fn range(from: f64, to: f64, step: f64) -> StepRange {
    StepRange { from, to, step }
}

fn diagram(id: &str, u: f64, beta: StepRange, steer: StepRange) -> (YmdRequest, Ymd) {
    let request = YmdRequest {
        setup: setup(id),
        u,
        ax_pseudo: 0.0,
        beta_deg: beta,
        steer_deg: steer,
    };
    let ymd = ymd::compute(&request, &|_, _| {}, &|| false).expect("not cancelled");
    (request, ymd)
}

/// `got` equals a figure printed with `decimals` decimals, to half a unit of its
/// last digit (never looser than 1e-6 relative for the figures of section 16).
fn assert_figure(what: &str, got: f64, figure: f64, half_unit: f64) {
    assert!(
        (got - figure).abs() <= half_unit,
        "{what}: {got} against {figure} (±{half_unit})"
    );
}

/// The point (ã_y, N) at (β, δ) of a diagram.
fn at(ymd: &Ymd, beta_deg: f64, delta_deg: f64) -> (f64, f64) {
    let line = ymd
        .constant_beta
        .iter()
        .find(|l| l.beta_deg == beta_deg)
        .expect("a β line");
    let k = line
        .rows
        .points
        .iter()
        .position(|p| p.delta_deg == delta_deg)
        .expect("a δ point");
    (line.rows.points[k].ay, line.rows.yaw_moment[k])
}

#[test]
fn section_16_figures() {
    let (_, ymd) = diagram(
        "formula",
        40.0,
        range(-3.0, 3.0, 0.5),
        range(-2.0, 4.0, 0.5),
    );
    let (ay, n) = at(&ymd, 0.0, 1.0);
    assert_figure("ay(0°, 1°)", ay, 3.937277, 5e-7);
    assert_figure("N(0°, 1°)", n, 2143.111, 5e-4);
    let (ay, n) = at(&ymd, -1.0, 2.0);
    assert_figure("ay(−1°, 2°)", ay, 15.099329, 5e-7);
    assert_figure("N(−1°, 2°)", n, -1488.570, 5e-4);
    let trims: Vec<usize> = (0..ymd.trim.points.len())
        .filter(|&k| ymd.trim.points[k].delta_deg == 1.0)
        .collect();
    assert_eq!(trims.len(), 1, "one trim point on δ = 1°");
    let k = trims[0];
    let p = &ymd.trim.points[k];
    assert_figure("trim β at δ = 1°", p.beta_deg, -0.277428, 5e-7);
    assert_figure("trim ay at δ = 1°", p.ay, 6.663509, 5e-7);
    let dn_dbeta = ymd.trim.dn_dbeta[k].expect("∂N/∂β");
    let dn_ddelta = ymd.trim.dn_ddelta[k].expect("∂N/∂δ");
    assert_figure("∂N/∂β", dn_dbeta, 4.11282e5, 0.5);
    assert_figure("∂N/∂δ", dn_ddelta, 1.24347e5, 0.5);
}

/// Every grid point solves the section 16 residuals: its reported fields put back into
/// the transient residual (ṙ = N/J_z, v̇ = u̇ = 0) leave at most 1e-9 of m g (forces)
/// and m g l (moments); C_N is N/(m g l); its β and δ are the grid's.
#[test]
fn grid_points_solve_the_residuals() {
    let (request, ymd) = diagram("gp2", 50.0, range(-4.0, 4.0, 1.0), range(-6.0, 6.0, 1.0));
    let vehicle = Vehicle::new(&request.setup);
    let scale = vehicle.residual_scale();
    let mut count = 0;
    for line in &ymd.constant_beta {
        for (k, p) in line.rows.points.iter().enumerate() {
            assert_eq!(p.beta_deg, line.beta_deg);
            assert!((p.v - request.u * line.beta_deg.to_radians()).abs() < 1e-12);
            let n = line.rows.yaw_moment[k];
            let rates = Rates {
                r_dot: n / request.setup.yaw_inertia,
                ..Rates::zero()
            };
            let x = [p.v, p.r, p.omega_h, p.delta_omega, p.n_x];
            let eq = vehicle.transient(request.u, 0.0, x, p.delta_deg.to_radians(), rates);
            for (r, s) in eq.residual.iter().zip(scale) {
                assert!(
                    (r / s).abs() <= 1e-9,
                    "residual {r} at ({}, {})",
                    p.beta_deg,
                    p.delta_deg
                );
            }
            let cn = n / (vehicle.weight() * request.setup.wheelbase);
            assert!((line.rows.cn[k] - cn).abs() <= 1e-15 * (1.0 + cn.abs()));
            assert_eq!(p.stable, None, "a YMD point is not a steady state");
            count += 1;
        }
    }
    assert!(count > 100, "{count} points");
    // The constant-δ lines are the same points regrouped.
    let regrouped: usize = ymd.constant_steer.iter().map(|l| l.rows.len()).sum();
    assert_eq!(regrouped, count);
    assert_eq!(ymd.stats.failures as usize, 9 * 13 - count);
}

/// On every constant-δ line the trim point of the primary branch is the steady state
/// `/v1/solve` gives at the same (u, δ): β within 1e-9°, ã_y within 1e-9 relative.
/// A second crossing (past a fold the branch comes back to smaller steers: `gp2` at
/// 50 m/s folds at 2.16°) is the other steady state at that δ, an unstable one.
#[test]
fn trim_points_are_the_steady_states() {
    for (id, u) in [("formula", 40.0), ("gp2", 50.0), ("road", 25.0)] {
        let (request, ymd) = diagram(id, u, range(-6.0, 6.0, 1.0), range(-4.0, 8.0, 1.0));
        let mut matched = 0;
        for line in &ymd.constant_steer {
            let delta = line.delta_deg;
            let on_line: Vec<_> = ymd
                .trim
                .points
                .iter()
                .filter(|p| p.delta_deg == delta)
                .collect();
            let Ok(steady) =
                solve_point(&request.setup, u, 0.0, Target::SteerDeg(delta), &|| false)
            else {
                assert!(
                    on_line.iter().all(|p| p.stable == Some(false)),
                    "{id} δ {delta}"
                );
                continue;
            };
            if !(-6.0..=6.0).contains(&steady.beta_deg) {
                continue;
            }
            let (same, other): (Vec<&&Point>, Vec<&&Point>) = on_line
                .iter()
                .partition(|p| (p.beta_deg - steady.beta_deg).abs() <= 1e-9);
            assert_eq!(same.len(), 1, "{id} δ {delta}: trims {on_line:?}");
            let p = same[0];
            assert!((p.ay - steady.ay).abs() <= 1e-9 * steady.ay.abs().max(1e-3));
            assert_eq!(p.stable, steady.stable, "{id} δ {delta}");
            for q in other {
                assert!((q.beta_deg - steady.beta_deg).abs() > 1e-3);
                assert_eq!(
                    q.stable,
                    Some(false),
                    "{id} δ {delta}: a second trim at β {}",
                    q.beta_deg
                );
            }
            matched += 1;
        }
        assert!(matched >= 5, "{id}: {matched} δ lines matched");
    }
}

/// The largest trimmed ã_y is the MAP's limit at that speed, within 1e-4 relative,
/// for an interior maximum (`formula`, 40 m/s) and a fold (`gp2`, 50 m/s); and no
/// located trim point exceeds it.
#[test]
fn largest_trimmed_ay_is_the_map_limit() {
    for (id, u) in [("formula", 40.0), ("gp2", 50.0)] {
        let (request, ymd) = diagram(id, u, range(-5.0, 5.0, 1.0), range(-12.0, 12.0, 1.0));
        let map = map::compute(
            &MapRequest {
                setup: request.setup.clone(),
                grid: Grid {
                    speeds: vec![u],
                    steer_deg: range(0.0, 12.0, 0.25),
                    steer_lines_deg: vec![],
                    ay_levels: vec![],
                },
                ax_pseudo: 0.0,
            },
            &|_, _| {},
            &|| false,
        )
        .expect("a MAP");
        let limit = map.lines.constant_speed[0]
            .limit
            .as_ref()
            .expect("a limit")
            .ay;
        let trim = ymd.max_trim_ay.as_ref().expect("a largest trimmed ã_y");
        assert!(
            (trim.ay - limit).abs() <= 1e-4 * limit,
            "{id}: {} against the MAP's {limit}",
            trim.ay
        );
        for p in &ymd.trim.points {
            assert!(
                p.ay.abs() <= trim.ay.abs() * (1.0 + 1e-9),
                "{id}: trim {}",
                p.ay
            );
        }
        let max_ay = ymd.max_ay.as_ref().expect("a largest ã_y");
        assert!(
            max_ay.ay.abs() >= trim.ay.abs() * 0.9,
            "{id}: grid max {}",
            max_ay.ay
        );
        // the grids are symmetric and so are the cars: the left turn is reported
        assert!(
            max_ay.ay > 0.0 && trim.ay > 0.0,
            "{id}: {} and {}",
            max_ay.ay,
            trim.ay
        );
    }
}

/// ∂N/∂β and ∂N/∂δ at the trim points match central differences of N with the
/// diagram's unknowns re-solved (step 1e-6 rad), to 1e-5 relative.
#[test]
fn moment_derivatives_match_central_differences() {
    let (request, ymd) = diagram(
        "formula",
        40.0,
        range(-4.0, 4.0, 1.0),
        range(-3.0, 6.0, 1.0),
    );
    let vehicle = Vehicle::new(&request.setup);
    let problem = YmdProblem {
        vehicle: &vehicle,
        u: 40.0,
        ax_pseudo: 0.0,
    };
    let h = 1e-6;
    assert!(ymd.trim.points.len() >= 8);
    for (k, p) in ymd.trim.points.iter().enumerate() {
        let z = problem.scaled(&[p.v, p.r, p.omega_h, p.delta_omega, p.n_x], 0.0);
        let (beta, delta) = ((p.v / p.u), p.delta_deg.to_radians());
        let n = |b: f64, d: f64| {
            let s = problem.solve(z, b, d, 20).expect("solved");
            problem.si(&s.z, b).1 * request.setup.yaw_inertia
        };
        let fd_beta = (n(beta + h, delta) - n(beta - h, delta)) / (2.0 * h);
        let fd_delta = (n(beta, delta + h) - n(beta, delta - h)) / (2.0 * h);
        for (exact, fd, what) in [
            (ymd.trim.dn_dbeta[k], fd_beta, "∂N/∂β"),
            (ymd.trim.dn_ddelta[k], fd_delta, "∂N/∂δ"),
        ] {
            let exact = exact.expect("defined");
            assert!(
                (exact - fd).abs() <= 1e-5 * fd.abs(),
                "{what} at δ {}: {exact} against {fd}",
                p.delta_deg
            );
        }
    }
}

/// A β range that does not contain 0 is still reached from β = 0: its lines are those
/// of a range that does, point for point.
#[test]
fn a_range_without_zero_is_reached_from_zero() {
    let (_, inside) = diagram("formula", 40.0, range(-3.0, 3.0, 0.5), range(0.0, 3.0, 1.0));
    let (_, outside) = diagram("formula", 40.0, range(2.0, 3.0, 0.5), range(1.0, 3.0, 1.0));
    for line in &outside.constant_beta {
        let other = inside
            .constant_beta
            .iter()
            .find(|l| l.beta_deg == line.beta_deg)
            .expect("the same β");
        assert_eq!(line.rows.len(), 3);
        for (k, p) in line.rows.points.iter().enumerate() {
            let j = other
                .rows
                .points
                .iter()
                .position(|q| q.delta_deg == p.delta_deg)
                .expect("the same δ");
            let (a, b) = (line.rows.yaw_moment[k], other.rows.yaw_moment[j]);
            assert!((a - b).abs() <= 1e-6 * (1.0 + b.abs()), "N {a} against {b}");
            assert!((p.r - other.rows.points[j].r).abs() <= 1e-9);
        }
    }
}
