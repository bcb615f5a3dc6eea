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
