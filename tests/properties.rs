//! Property tests over random valid set-ups and small grids: no panic, nothing
//! non-finite, every returned point a verified solution.

mod common;

use common::{all_points, map, reevaluate, setup};
use gripmap::request::validate;
use gripmap::setup::{Differential, Grid, SetUp, StepRange};
use proptest::prelude::*;

fn differential() -> impl Strategy<Value = Differential> {
    prop_oneof![
        Just(Differential::Open),
        Just(Differential::Locked),
        (0.15..1.0_f64, 100.0..3000.0_f64).prop_map(|(efficiency, sharpness)| {
            Differential::LimitedSlip {
                efficiency,
                sharpness,
            }
        }),
    ]
}

prop_compose! {
    fn random_setup()(
        id in prop::sample::select(vec!["formula", "gp2", "fsae", "road"]),
        mass in 0.7..1.4_f64,
        cg_height in 0.15..0.6_f64,
        front in 0.35..0.6_f64,
        downforce in (0.0..3.0_f64, 0.0..3.0_f64, 0.0..1.5_f64),
        roll in (0.3..3.0_f64, 0.3..3.0_f64),
        friction in (0.8..2.0_f64, 0.8..2.0_f64),
        toe in (-0.3..0.3_f64, -0.3..0.3_f64),
        camber in (-4.0..0.5_f64, -4.0..0.5_f64),
        rigid in any::<bool>(),
        differential in differential(),
    ) -> SetUp {
        let mut s = setup(id);
        s.mass *= mass;
        s.yaw_inertia *= mass;
        s.cg_height = cg_height;
        s.front_weight_fraction = front;
        (s.aero.front_downforce_area, s.aero.rear_downforce_area, s.aero.drag_area) = downforce;
        s.front.roll_stiffness *= roll.0;
        s.rear.roll_stiffness *= roll.1;
        s.front.tyre.theoretical_slip_mut().expect("a section 4 tyre").friction = friction.0;
        s.rear.tyre.theoretical_slip_mut().expect("a section 4 tyre").friction = friction.1;
        s.front.static_toe_deg = toe.0;
        s.rear.static_toe_deg = toe.1;
        s.front.static_camber_deg = camber.0;
        s.rear.static_camber_deg = camber.1;
        if rigid {
            s.front.tyre_radial_stiffness = None;
            s.rear.tyre_radial_stiffness = None;
        }
        s.driveline.differential = differential;
        s
    }
}

prop_compose! {
    fn small_grid()(
        first in 8.0..40.0_f64,
        spacing in 5.0..20.0_f64,
        to in 4.0..20.0_f64,
        step in 0.25..1.5_f64,
    ) -> Grid {
        Grid {
            speeds: vec![first, first + spacing, first + 2.0 * spacing],
            steer_deg: StepRange { from: 0.0, to, step },
            steer_lines_deg: vec![1.0, 3.0],
            ay_levels: vec![2.0, 8.0, 16.0],
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn random_setups_give_verified_finite_maps(s in random_setup(), grid in small_grid(), ax in -1.0..1.0_f64) {
        // valid by construction: the strategies stay inside model.md's ranges
        prop_assert_eq!(validate(&s), Ok(()));
        let m = map(&s, &grid, ax);
        prop_assert_eq!(m.lines.constant_speed.len(), grid.speeds.len());
        let points = all_points(&m);
        prop_assert!(!points.is_empty());
        for p in points {
            let r = reevaluate(&s, ax, p);
            prop_assert!(r <= 1e-9, "residual {} at u {} δ {}", r, p.u, p.delta_deg);
            let numbers = [p.r, p.v, p.beta_deg, p.rho, p.ay, p.ax, p.l_over_r, p.handling_deg,
                p.omega_h, p.delta_omega, p.n_x, p.n_d, p.n_f, p.alpha1_deg, p.alpha2_deg,
                p.drive_force, p.residual, p.steering_wheel_deg];
            prop_assert!(numbers.iter().all(|x| x.is_finite()));
            prop_assert!(p.radius.is_none_or(f64::is_finite));
            for w in [p.wheels.fl, p.wheels.fr, p.wheels.rl, p.wheels.rr] {
                prop_assert!([w.z, w.gamma_deg, w.delta_deg, w.sigma_x, w.sigma_y, w.fx, w.fy].iter().all(|x| x.is_finite()));
            }
        }
        let surface = &m.handling_surface;
        prop_assert!(surface.x.iter().chain(&surface.y).chain(&surface.z).all(|x| x.is_finite()));
        if let Some(g) = &m.physical_grip.reached_by_all {
            // never below straight running, which is on every primary branch
            prop_assert!(g.ay.is_finite() && g.ay >= 0.0);
        }
    }
}

/// (ρ, ã_y, β, lρ) of the steady state at (u, δ), m/s and deg; `None` beyond the
/// line's reach.
fn state(s: &SetUp, u: f64, delta_deg: f64) -> Option<[f64; 4]> {
    use gripmap::map::{Target, solve_point};
    let p = solve_point(s, u, 0.0, Target::SteerDeg(delta_deg), &|| false).ok()?;
    Some([p.rho, p.ay, p.v / p.u, p.l_over_r])
}

/// The six gradients of section 14 from central differences of [`state`] in u and δ
/// with relative step `h`, turned into the derivatives at constant δ_v, ã_y or lρ by
/// the chain rule, each with the size of the terms that make it (for a tolerance):
/// `[(rho_ay, size), (beta_ay, …), (rho_delta_v, …), (beta_delta_v, …),
/// (handling_ay, …), (handling_lrho, …)]`. `dd_dv` is dδ/dδ_v.
fn differenced(s: &SetUp, u: f64, delta_deg: f64, h: f64, dd_dv: f64) -> Option<[(f64, f64); 6]> {
    let (hu, hd) = (h * u, h * delta_deg);
    let up = state(s, u + hu, delta_deg)?;
    let um = state(s, u - hu, delta_deg)?;
    let dp = state(s, u, delta_deg + hd)?;
    let dm = state(s, u, delta_deg - hd)?;
    // d/du and d/dδ (per rad) of ρ, ã_y, β, lρ
    let d_u: [f64; 4] = std::array::from_fn(|k| (up[k] - um[k]) / (2.0 * hu));
    let d_d: [f64; 4] = std::array::from_fn(|k| (dp[k] - dm[k]) / (2.0 * hd.to_radians()));
    let (rho, ay, beta, lrho) = (0, 1, 2, 3);
    // at constant δ_v: along u
    let along_u = |k: usize| (d_u[k] / d_u[ay], (d_u[k] / d_u[ay]).abs());
    // at constant ã_y: δ with u following, du/dδ = −ã_y,δ / ã_y,u
    let follow = -d_d[ay] / d_u[ay];
    let along_ay = |k: usize| {
        (
            (d_d[k] + d_u[k] * follow) * dd_dv,
            (d_d[k].abs() + (d_u[k] * follow).abs()) * dd_dv.abs(),
        )
    };
    // the handling surface z = δ − lρ over (ã_y, lρ):
    // [z_u, z_δ] = [z_a, z_q] [[a_u, a_δ], [q_u, q_δ]]
    let (z_u, z_d) = (-d_u[lrho], 1.0 - d_d[lrho]);
    let (a_u, a_d, q_u, q_d) = (d_u[ay], d_d[ay], d_u[lrho], d_d[lrho]);
    let det = a_u * q_d - a_d * q_u;
    let z_a = (
        (z_u * q_d - z_d * q_u) / det,
        ((z_u * q_d).abs() + (z_d * q_u).abs()) / det.abs(),
    );
    let z_q = (
        (z_d * a_u - z_u * a_d) / det,
        ((z_d * a_u).abs() + (z_u * a_d).abs()) / det.abs(),
    );
    Some([
        along_u(rho),
        along_u(beta),
        along_ay(rho),
        along_ay(beta),
        z_a,
        z_q,
    ])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// The six gradients of every point (model.md section 14, exact by the implicit
    /// function theorem) agree with central differences of our own solves. The
    /// tolerance is set by the difference step: 1e-6 of the size of the terms (the
    /// differences' rounding, about 1e-8 relative at a step of 5e-5) plus the change
    /// of the estimate from step 1e-4 to 5e-5 (its truncation, large where a sharp
    /// limited-slip differential bends the response).
    #[test]
    fn gradients_agree_with_central_differences(
        s in random_setup(),
        u in 15.0..50.0_f64,
        delta_deg in 0.3..3.0_f64,
    ) {
        use gripmap::map::{Target, solve_point};
        let p = solve_point(&s, u, 0.0, Target::SteerDeg(delta_deg), &|| false);
        prop_assume!(p.is_ok());
        let p = p.expect("solved");
        prop_assume!(p.rho_ay.is_some());
        let dd_dv = p.delta_deg / p.steering_wheel_deg;
        let coarse = differenced(&s, u, delta_deg, 1e-4, dd_dv);
        let fine = differenced(&s, u, delta_deg, 5e-5, dd_dv);
        prop_assume!(coarse.is_some() && fine.is_some());
        let (coarse, fine) = (coarse.expect("solved"), fine.expect("solved"));
        let exact = [p.rho_ay, p.beta_ay, p.rho_delta_v, p.beta_delta_v, p.handling_ay, p.handling_lrho];
        let names = ["rho_ay", "beta_ay", "rho_delta_v", "beta_delta_v", "handling_ay", "handling_lrho"];
        for k in 0..6 {
            let exact = exact[k].expect("a gradient off δ = 0 and off the fold");
            let ((c, _), (f, size)) = (coarse[k], fine[k]);
            let tolerance = 1e-6 * size.max(exact.abs()) + (c - f).abs();
            prop_assert!(
                (exact - f).abs() <= tolerance,
                "{}: exact {} vs differences {} (step 1e-4: {}) at u {} δ {}",
                names[k], exact, f, c, u, delta_deg
            );
        }
    }
}
