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
