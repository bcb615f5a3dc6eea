//! The time histories of a simulation as CSV: one row per output sample, the
//! series' columns then the trajectory's, named as in the JSON.

use super::SimulationResult;

/// CSV text: a header of column names, then one row per sample (numbers in their
/// shortest round-trip form, `1e-13` style when small); `radius` is empty where it
/// is null, booleans are `true`/`false`.
pub fn to_csv(result: &SimulationResult) -> String {
    let s = &result.series;
    let p = &result.trajectory;
    let numbers: [(&str, &[f64]); 27] = [
        ("t", &s.t),
        ("delta_deg", &s.delta_deg),
        ("steering_wheel_deg", &s.steering_wheel_deg),
        ("omega_h", &s.omega_h),
        ("u", &s.u),
        ("v", &s.v),
        ("r", &s.r),
        ("rho", &s.rho),
        ("beta_deg", &s.beta_deg),
        ("ay", &s.ay),
        ("ax", &s.ax),
        ("u_dot", &s.u_dot),
        ("v_dot", &s.v_dot),
        ("r_dot", &s.r_dot),
        ("l_over_r", &s.l_over_r),
        ("handling_deg", &s.handling_deg),
        ("delta_omega", &s.delta_omega),
        ("n_x", &s.n_x),
        ("n_d", &s.n_d),
        ("n_f", &s.n_f),
        ("alpha1_deg", &s.alpha1_deg),
        ("alpha2_deg", &s.alpha2_deg),
        ("drive_force", &s.drive_force),
        ("residual", &s.residual),
        ("x", &p.x),
        ("y", &p.y),
        ("psi_deg", &p.psi_deg),
    ];
    let mut out = String::new();
    for (name, _) in &numbers {
        out.push_str(name);
        out.push(',');
    }
    out.push_str("radius,wheel_lift,tire_outside_range\n");
    for k in 0..s.t.len() {
        for (_, column) in &numbers {
            out.push_str(&format!("{:?}", column[k]));
            out.push(',');
        }
        if let Some(radius) = s.radius[k] {
            out.push_str(&format!("{radius:?}"));
        }
        out.push_str(&format!(
            ",{},{}\n",
            s.wheel_lift[k], s.tire_outside_range[k]
        ));
    }
    out
}
