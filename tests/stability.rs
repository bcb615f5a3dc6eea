//! The stability figures of model.md section 13 (issue 11): the constant-speed
//! eigenvalues of the linearised transient equations at solved steady states.

use approx::assert_relative_eq;
use gripmap::map::{Target, solve_point};
use gripmap::model::Vehicle;
use gripmap::setup::preset;
use gripmap::solve::stability::{ConstantSpeedModes, constant_speed};

/// The constant-speed modes of preset `id` at speed `u` (m/s) and steer `delta_deg`.
fn modes(id: &str, u: f64, delta_deg: f64) -> ConstantSpeedModes {
    let setup = &preset(id).expect("preset").setup;
    let point = solve_point(setup, u, 0.0, Target::SteerDeg(delta_deg), &|| false)
        .unwrap_or_else(|e| panic!("{id} at {u} m/s, {delta_deg}°: {e}"));
    let x = [
        point.v,
        point.r,
        point.omega_h,
        point.delta_omega,
        point.n_x,
    ];
    constant_speed(&Vehicle::new(setup), u, 0.0, x, delta_deg.to_radians()).expect("modes")
}

#[test]
fn formula_at_40_m_s_and_1_deg_is_an_oscillatory_stable_pair() {
    let m = modes("formula", 40.0, 1.0);
    let [l1, l2] = m.eigenvalues;
    assert_relative_eq!(l1.re, -18.4953, max_relative = 1e-4);
    assert_relative_eq!(l1.im, 6.2895, max_relative = 1e-4);
    assert_relative_eq!(l2.re, -18.4953, max_relative = 1e-4);
    assert_relative_eq!(l2.im, -6.2895, max_relative = 1e-4);
    assert!(m.stable() && m.oscillatory());
    // With the housing speed held, a third (real) mode in u.
    let setup = &preset("formula").expect("preset").setup;
    let point = solve_point(setup, 40.0, 0.0, Target::SteerDeg(1.0), &|| false).expect("point");
    let x = [
        point.v,
        point.r,
        point.omega_h,
        point.delta_omega,
        point.n_x,
    ];
    let h = gripmap::solve::stability::housing_speed(
        &Vehicle::new(setup),
        40.0,
        0.0,
        x,
        1.0_f64.to_radians(),
    )
    .expect("modes");
    let [l1, l2, l3] = h.eigenvalues;
    assert_relative_eq!(l1.re, -8.2270, max_relative = 1e-4);
    assert_eq!(l1.im, 0.0);
    assert_relative_eq!(l2.re, -18.4764, max_relative = 1e-4);
    assert_relative_eq!(l2.im, 6.2197, max_relative = 1e-4);
    assert_relative_eq!(l3.re, -18.4764, max_relative = 1e-4);
    assert_relative_eq!(l3.im, -6.2197, max_relative = 1e-4);
    assert!(h.stable() && !h.oscillatory());
}

#[test]
fn gp2_at_50_m_s_loses_stability_at_its_fold() {
    let m = modes("gp2", 50.0, 1.0);
    let [l1, l2] = m.eigenvalues;
    assert_relative_eq!(l1.re, -8.1464, max_relative = 1e-4);
    assert_relative_eq!(l2.re, -21.1060, max_relative = 1e-4);
    assert_eq!((l1.im, l2.im), (0.0, 0.0));
    let m = modes("gp2", 50.0, 2.16);
    let [l1, l2] = m.eigenvalues;
    assert_relative_eq!(l1.re, -0.3560, max_relative = 1e-3);
    assert_relative_eq!(l2.re, -3.9810, max_relative = 1e-4);
    assert!(m.stable());
    // At the fold (2.16179°) the slow eigenvalue reaches zero. A fold is a
    // saddle-node: along the branch the eigenvalue goes as the square root of the
    // distance in steer to the fold, which a point 20 times nearer shows.
    let fold = 2.16179;
    let near = modes("gp2", 50.0, 2.1617);
    assert!(!near.oscillatory() && near.stable(), "{near:?}");
    let expected = l1.re * ((fold - 2.1617) / (fold - 2.16_f64)).sqrt();
    assert_relative_eq!(near.eigenvalues[0].re, expected, max_relative = 0.1);
}

/// The gradients of section 14 at `formula`, 40 m/s, δ = 1°.
#[test]
fn formula_gradients_at_40_m_s_and_1_deg() {
    use gripmap::solve::gradients::gradients;
    let setup = &preset("formula").expect("preset").setup;
    let point = solve_point(setup, 40.0, 0.0, Target::SteerDeg(1.0), &|| false).expect("point");
    let x = [
        point.v,
        point.r,
        point.omega_h,
        point.delta_omega,
        point.n_x,
    ];
    let vehicle = Vehicle::new(setup);
    let g = gradients(&vehicle, 40.0, 0.0, x, 1.0_f64.to_radians()).expect("gradients");
    assert_relative_eq!(g.rho_ay, -1.21067e-4, max_relative = 1e-5);
    assert_relative_eq!(g.rho_delta_v, 0.0276284, max_relative = 1e-5);
    assert_relative_eq!(g.beta_ay, -1.32325e-3, max_relative = 1e-5);
    assert_relative_eq!(g.beta_delta_v, 0.0187686, max_relative = 1e-5);
    assert_relative_eq!(g.handling_ay, 4.38196e-4, max_relative = 1e-5);
    assert_relative_eq!(g.handling_lrho, 0.0645478, max_relative = 1e-5);
    // Null at δ = 0, where ã_y does not change with u.
    assert_eq!(gradients(&vehicle, 40.0, 0.0, [0.0; 5], 0.0), None);
}

/// The stability loss of a constant-speed line, and a fine scan of the modes along it.
fn loss_and_scan(id: &str, u: f64, delta_end_deg: f64) {
    use gripmap::solve::Problem;
    use gripmap::solve::continuation::{End, trace};
    use gripmap::solve::refine::at_delta;
    use gripmap::solve::stability::{LossKind, stability_loss};
    let setup = &preset(id).expect("preset").setup;
    let vehicle = Vehicle::new(setup);
    let problem = Problem {
        vehicle: &vehicle,
        u,
        ax_pseudo: 0.0,
    };
    let branch = trace(&problem, delta_end_deg.to_radians(), &|| false).expect("traced");
    let loss = stability_loss(&problem, &branch);
    let stable_at = |delta_deg: f64| {
        at_delta(&problem, &branch, delta_deg.to_radians())
            .ok()
            .map(|s| {
                let (x, delta) = problem.si(&s.y);
                constant_speed(&vehicle, u, 0.0, x, delta)
                    .expect("modes")
                    .stable()
            })
    };
    // Every scanned point before the loss is stable; just after it (when on the
    // branch) the modes are unstable.
    let end = loss.map_or(delta_end_deg, |l| l.delta.to_degrees());
    let step = 0.01;
    let mut delta_deg = step;
    while delta_deg < end - step {
        if let Some(stable) = stable_at(delta_deg) {
            assert!(
                stable,
                "{id} {u} m/s: unstable at {delta_deg}° before the loss at {end}°"
            );
        }
        delta_deg += step;
    }
    match loss {
        Some(l)
            if branch.end == End::Fold
                && (l.delta - branch.points.last().expect("fold").y[5]).abs() < 1e-12 =>
        {
            assert_eq!(l.kind, LossKind::Real, "a loss at the fold is real");
        }
        Some(l) => {
            // Located to 1e-6°: stable 2e-6° before (unless unstable from straight
            // running), unstable just after.
            if l.delta.to_degrees() > 1e-3 {
                let before = stable_at(l.delta.to_degrees() - 2e-6);
                assert_eq!(
                    before,
                    Some(true),
                    "{id} {u} m/s: unstable just before {l:?}"
                );
            }
            let after = stable_at(l.delta.to_degrees() + 1e-5);
            assert_ne!(
                after,
                Some(true),
                "{id} {u} m/s: stable just past the loss {l:?}"
            );
        }
        None => assert_ne!(
            branch.end,
            End::Fold,
            "a line ending at a fold loses stability"
        ),
    }
}

#[test]
fn gp2_at_50_m_s_loses_stability_at_the_fold() {
    use gripmap::solve::Problem;
    use gripmap::solve::continuation::trace;
    use gripmap::solve::stability::{LossKind, stability_loss};
    let setup = &preset("gp2").expect("preset").setup;
    let vehicle = Vehicle::new(setup);
    let problem = Problem {
        vehicle: &vehicle,
        u: 50.0,
        ax_pseudo: 0.0,
    };
    let branch = trace(&problem, 12.0_f64.to_radians(), &|| false).expect("traced");
    let loss = stability_loss(&problem, &branch).expect("a loss");
    assert_eq!(loss.kind, LossKind::Real);
    assert_relative_eq!(loss.delta.to_degrees(), 2.16179, max_relative = 1e-5);
    loss_and_scan("gp2", 50.0, 12.0);
}

/// Every preset over a range of speeds: stable lines, losses at the fold, a line
/// unstable from straight running (fsae at 80 m/s) and an oscillatory loss before the
/// fold (road at 45 m/s, δ ≈ 7.14°).
#[test]
fn stability_losses_agree_with_a_scan_of_the_modes() {
    for id in ["formula", "gp2", "fsae", "road"] {
        for u in [10.0, 20.0, 30.0, 45.0, 60.0, 80.0] {
            loss_and_scan(id, u, 40.0);
        }
    }
    use gripmap::solve::Problem;
    use gripmap::solve::continuation::trace;
    use gripmap::solve::stability::{LossKind, stability_loss};
    let setup = &preset("road").expect("preset").setup;
    let vehicle = Vehicle::new(setup);
    let problem = Problem {
        vehicle: &vehicle,
        u: 45.0,
        ax_pseudo: 0.0,
    };
    let branch = trace(&problem, 40.0_f64.to_radians(), &|| false).expect("traced");
    let loss = stability_loss(&problem, &branch).expect("a loss");
    assert_eq!(loss.kind, LossKind::Oscillatory);
    let fold = branch.points.last().expect("points").y[5];
    assert!(
        loss.delta < fold - 1e-3,
        "{loss:?} before the fold at {fold}"
    );
}

mod common;

/// The presets with a section 4 tyre and their Magic Formula variants.
const PRESETS: [&str; 7] = [
    "formula",
    "gp2",
    "fsae",
    "road",
    "formula-mf",
    "gp2-mf",
    "fsae-mf",
];

/// At every fold of every preset's default MAP a real eigenvalue is zero within 1e-6
/// of the scale of the eigenvalues (issue 11's check; model.md section 13: the
/// determinant of the state matrix is that of the residuals' Jacobian, singular at a
/// fold), the point says `stable: false` and its gradients are null (section 14).
#[test]
fn every_fold_has_a_zero_real_eigenvalue() {
    use gripmap::solve::continuation::End;
    let mut folds = 0;
    for id in PRESETS {
        let m = common::map(&common::setup(id), &common::default_grid(id), 0.0);
        for line in m.lines.constant_speed.iter().filter(|l| l.end == End::Fold) {
            let fold = line.points.last().expect("a fold point");
            let what = format!("{id} at {} m/s, fold at {}°", line.u, fold.delta_deg);
            assert_eq!(fold.stable, Some(false), "{what}");
            assert_eq!(fold.rho_ay, None, "{what}: no gradients at a fold");
            assert_eq!(fold.handling_ay, None, "{what}");
            let eig = [
                (fold.eig1_re.expect("modes"), fold.eig1_im.expect("modes")),
                (fold.eig2_re.expect("modes"), fold.eig2_im.expect("modes")),
            ];
            let scale = eig.iter().map(|(re, im)| re.hypot(*im)).fold(0.0, f64::max);
            let zero = eig
                .iter()
                .filter(|(_, im)| *im == 0.0)
                .map(|(re, _)| re.abs())
                .fold(f64::INFINITY, f64::min);
            assert!(zero <= 1e-6 * scale, "{what}: eigenvalues {eig:?}");
            folds += 1;
        }
    }
    assert!(
        folds >= 10,
        "the default MAPs have folds to check ({folds})"
    );
}

/// Each line's `stability_loss` in the MAP answer lies between its last stable grid
/// point and its first unstable one; a line without a loss is stable throughout and
/// does not end at a fold; the limit's `stability` object agrees with its columns.
#[test]
fn line_stability_losses_agree_with_their_points() {
    use gripmap::solve::continuation::End;
    let mut losses = 0;
    for id in PRESETS {
        let m = common::map(&common::setup(id), &common::default_grid(id), 0.0);
        for line in &m.lines.constant_speed {
            let what = format!("{id} at {} m/s", line.u);
            let grid: Vec<_> = line
                .grid
                .iter()
                .flatten()
                .map(|&k| &line.points[k])
                .collect();
            match line.stability_loss {
                None => {
                    assert_ne!(line.end, End::Fold, "{what}");
                    assert!(grid.iter().all(|p| p.stable == Some(true)), "{what}");
                }
                Some(loss) => {
                    losses += 1;
                    let before =
                        |p: &&&gripmap::map::Point| p.delta_deg.abs() < loss.delta_deg.abs();
                    assert!(
                        grid.iter().filter(before).all(|p| p.stable == Some(true)),
                        "{what}: unstable before the loss {loss:?}"
                    );
                    if let Some(after) = grid.iter().find(|p| !before(p)) {
                        assert_ne!(after.stable, Some(true), "{what}: stable after {loss:?}");
                    }
                }
            }
            if let Some(limit) = &line.limit {
                let s = limit
                    .stability
                    .as_ref()
                    .expect("the limit's stability object");
                let c = s.constant_speed.as_ref().expect("constant-speed modes");
                assert_eq!(Some(c.stable), limit.stable, "{what}");
                assert_eq!(
                    c.eigenvalues[0],
                    [limit.eig1_re.unwrap(), limit.eig1_im.unwrap()]
                );
                assert_eq!(
                    s.housing_speed
                        .as_ref()
                        .expect("housing modes")
                        .eigenvalues
                        .len(),
                    3
                );
            }
        }
    }
    assert!(
        losses >= 10,
        "the default MAPs lose stability somewhere ({losses})"
    );
}

/// A steer line's point at a grid δ is that speed line's grid point (the line reuses
/// it instead of solving again): the same numbers, to the bit.
#[test]
fn steer_line_points_on_the_grid_are_the_grid_points() {
    let m = common::map(&common::setup("gp2"), &common::default_grid("gp2"), 0.0);
    let mut compared = 0;
    for steer in &m.lines.constant_steer {
        for p in &steer.points {
            let line = m
                .lines
                .constant_speed
                .iter()
                .find(|l| l.u == p.u)
                .expect("its speed line");
            if let Some(g) = line.points.iter().find(|g| g.delta_deg == steer.delta_deg) {
                assert_eq!(p, g, "{} m/s at {}°", p.u, steer.delta_deg);
                compared += 1;
            }
        }
    }
    assert!(compared > 100, "{compared} points compared");
}
