//! The checks of model.md section 17.

use super::*;
use crate::setup::presets::preset;

fn formula() -> SetUp {
    preset("formula").expect("formula preset").setup.clone()
}

fn ramp(ramp_s: f64, rtol: f64) -> SimulationResult {
    let sim = Simulation {
        u0: 40.0,
        delta0_deg: 0.0,
        ax_pseudo: 0.0,
        manoeuvre: Manoeuvre::RampSteer {
            to_deg: 2.0,
            ramp_s,
        },
        duration_s: ramp_s,
        output_step_s: 0.1,
        rtol,
    };
    simulate(&formula(), &sim, &|| false).expect("simulates")
}

fn last(v: &[f64]) -> f64 {
    *v.last().expect("samples")
}

/// (ρ_ss − ρ)/ρ_ss at the end of a ramp, ρ_ss the steady state at (u(t_end), 2°).
fn lag(result: &SimulationResult) -> f64 {
    let u = last(&result.series.u);
    let ss = solve_point(&formula(), u, 0.0, Target::SteerDeg(2.0), &|| false).expect("steady");
    (ss.rho - last(&result.series.rho)) / ss.rho
}

#[test]
fn ramp_of_20_s_lags_the_steady_state_as_radau_does() {
    let result = ramp(20.0, DEFAULT_RTOL);
    let lag = lag(&result);
    let u = last(&result.series.u);
    eprintln!("20 s ramp: lag {lag:e}, u {u}, stats {:?}", result.stats);
    assert!((7.5e-4..=8.5e-4).contains(&lag), "lag {lag:e}");
    assert!((u - 39.92779).abs() < 1e-4, "u(20 s) = {u}");
    assert_eq!(last(&result.series.t), 20.0);
    assert_eq!(result.series.t.len(), 201);
    // Every sample satisfies R1–R5 (the algebraic unknowns solved at the sample).
    let worst = result
        .series
        .residual
        .iter()
        .fold(0.0, |a: f64, &b| a.max(b));
    assert!(worst <= sdirk::OUTPUT_RESIDUAL, "residual {worst:e}");
}

#[test]
fn ramp_of_40_s_lags_about_half_as_much() {
    let lag = lag(&ramp(40.0, DEFAULT_RTOL));
    eprintln!("40 s ramp: lag {lag:e}");
    assert!((3.7e-4..=4.3e-4).contains(&lag), "lag {lag:e}");
}

#[test]
fn tighter_tolerance_changes_the_end_little() {
    let a = ramp(20.0, 1e-6);
    let b = ramp(20.0, 1e-8);
    assert!(b.stats.steps > a.stats.steps);
    for (name, x, y) in [
        ("u", &a.series.u, &b.series.u),
        ("v", &a.series.v, &b.series.v),
        ("r", &a.series.r, &b.series.r),
        ("ay", &a.series.ay, &b.series.ay),
    ] {
        let (x, y) = (last(x), last(y));
        assert!((x - y).abs() <= 1e-5 * y.abs(), "{name}: {x} vs {y}");
    }
}

#[test]
fn steady_state_stays_steady() {
    let sim = Simulation {
        u0: 40.0,
        delta0_deg: 1.0,
        ax_pseudo: 0.0,
        manoeuvre: Manoeuvre::StepSteer {
            delta_deg: 0.0,
            at_s: 1.0,
            rise_s: 1.0,
        },
        duration_s: 10.0,
        output_step_s: 0.5,
        rtol: DEFAULT_RTOL,
    };
    let result = simulate(&formula(), &sim, &|| false).expect("simulates");
    let s = &result.series;
    for (name, x) in [("u", &s.u), ("v", &s.v), ("r", &s.r)] {
        let drift = x.iter().map(|y| (y - x[0]).abs()).fold(0.0, f64::max) / x[0].abs();
        assert!(drift <= 1e-9, "{name} drifts by {drift:e}");
    }
    assert!(s.r[0] > 0.1, "a turn, not straight running");
}

fn with_differential(differential: serde_json::Value) -> SetUp {
    let mut value = serde_json::to_value(formula()).expect("serialises");
    value["driveline"]["differential"] = differential;
    serde_json::from_value(value).expect("a set-up")
}

fn step_steps(setup: &SetUp) -> SimulationResult {
    let sim = Simulation {
        u0: 40.0,
        delta0_deg: 0.0,
        ax_pseudo: 0.0,
        manoeuvre: Manoeuvre::StepSteer {
            delta_deg: 2.0,
            at_s: 0.5,
            rise_s: 0.1,
        },
        duration_s: 5.0,
        output_step_s: 0.01,
        rtol: DEFAULT_RTOL,
    };
    simulate(setup, &sim, &|| false).expect("simulates")
}

#[test]
fn stiff_differentials_take_few_more_steps() {
    let open = step_steps(&formula());
    let locked = step_steps(&with_differential(serde_json::json!({"type": "locked"})));
    let lsd = step_steps(&with_differential(
        serde_json::json!({"type": "limited_slip", "efficiency": 0.6, "sharpness": 1e5}),
    ));
    eprintln!(
        "open {:?}\nlocked {:?}\nlsd {:?}",
        open.stats, locked.stats, lsd.stats
    );
    for (name, r) in [("locked", &locked), ("limited slip", &lsd)] {
        assert!(
            r.stats.steps < 10 * open.stats.steps,
            "{name}: {:?}",
            r.stats
        );
        // The differential law holds along the way: Δω = 0 when locked.
        assert!(r.series.residual.iter().all(|&x| x < 1e-9), "{name}");
    }
    assert!(locked.series.delta_omega.iter().all(|&d| d.abs() < 1e-9));
    // And the locked car turns less than the open one (it pushes).
    assert!(last(&locked.series.r) < last(&open.series.r));
}

#[test]
fn small_sine_gain_matches_the_frequency_response() {
    let (f, amplitude_deg, cycles) = (1.0, 0.01, 8.0);
    let sim = Simulation {
        u0: 40.0,
        delta0_deg: 0.0,
        ax_pseudo: 0.0,
        manoeuvre: Manoeuvre::SineSteer {
            amplitude_deg,
            frequency_hz: f,
            cycles,
        },
        duration_s: cycles / f,
        output_step_s: 0.005,
        rtol: 1e-8,
    };
    let setup = formula();
    let result = simulate(&setup, &sim, &|| false).expect("simulates");
    let fr = frequency_response(
        &setup,
        40.0,
        0.0,
        0.0,
        Linearisation::HousingSpeed,
        &[f],
        &|| false,
    )
    .expect("response");
    let s = &result.series;
    // Least squares a sin ωt + b cos ωt + c over the last four periods.
    let omega = std::f64::consts::TAU * f;
    let tau = Vehicle::new(&setup).steering_ratio;
    let input = amplitude_deg.to_radians() / tau;
    let fit = |x: &[f64]| {
        let mut m = nalgebra::Matrix3::<f64>::zeros();
        let mut rhs = nalgebra::Vector3::<f64>::zeros();
        for (k, &t) in s.t.iter().enumerate() {
            if t < 4.0 / f {
                continue;
            }
            let basis = nalgebra::Vector3::new((omega * t).sin(), (omega * t).cos(), 1.0);
            m += basis * basis.transpose();
            rhs += basis * x[k];
        }
        let c = m.lu().solve(&rhs).expect("fit");
        (c[0].hypot(c[1]) / input, c[1].atan2(c[0]).to_degrees())
    };
    let beta: Vec<f64> = s.beta_deg.iter().map(|b| b.to_radians()).collect();
    for (name, x, response) in [
        ("yaw rate", &s.r, &fr.yaw_rate),
        ("ay", &s.ay, &fr.ay),
        ("beta", &beta, &fr.beta),
    ] {
        let (gain, phase) = fit(x);
        let want = response.gain[0];
        eprintln!(
            "{name}: gain {gain} vs {want}, phase {phase} vs {}",
            response.phase_deg[0]
        );
        assert!(
            (gain - want).abs() <= 1e-3 * want,
            "{name}: {gain} vs {want}"
        );
        assert!((phase - response.phase_deg[0]).abs() < 0.1, "{name} phase");
    }
}

#[test]
fn frequency_response_starts_at_the_steady_state_gain() {
    // At low frequency the yaw-rate gain is the steady-state ∂r/∂δ_v: here from a
    // central difference of two steady states (an independent check; at δ = 0 both
    // linearisations agree, u not changing to first order).
    let setup = formula();
    let eps = 1e-3;
    let rho = |d: f64| {
        solve_point(&setup, 40.0, 0.0, Target::SteerDeg(d), &|| false)
            .expect("point")
            .rho
    };
    let tau = Vehicle::new(&setup).steering_ratio;
    let want = 40.0 * (rho(eps) - rho(-eps)) / (2.0 * eps.to_radians()) * tau;
    for lin in [Linearisation::HousingSpeed, Linearisation::ConstantSpeed] {
        let fr = frequency_response(&setup, 40.0, 0.0, 0.0, lin, &[1e-4, 10.0], &|| false)
            .expect("response");
        let gain = fr.yaw_rate.gain[0];
        assert!(
            (gain - want).abs() < 1e-6 * want,
            "{lin:?}: {gain} vs {want}"
        );
        assert!(fr.yaw_rate.phase_deg[0].abs() < 0.01);
        // Lagging at 10 Hz.
        assert!(fr.yaw_rate.phase_deg[1] < -10.0, "{lin:?}");
        // ay = u r at low frequency.
        assert!((fr.ay.gain[0] - 40.0 * gain).abs() < 1e-5 * 40.0 * gain);
    }
}

#[test]
fn state_space_shares_the_stability_matrices() {
    let setup = formula();
    let vehicle = Vehicle::new(&setup);
    let p = solve_point(&setup, 40.0, 0.0, Target::SteerDeg(1.0), &|| false).expect("point");
    let x = [p.v, p.r, p.omega_h, p.delta_omega, p.n_x];
    let d = 1.0_f64.to_radians();
    use crate::solve::stability as st;
    let h = st::housing_speed_system(&vehicle, 40.0, 0.0, x, d).expect("system");
    let hm = st::housing_speed_matrix(&vehicle, 40.0, 0.0, x, d).expect("matrix");
    assert!((h.a - hm).amax() <= 1e-12 * hm.amax());
    let c = st::constant_speed_system(&vehicle, 40.0, 0.0, x, d).expect("system");
    let cm = st::constant_speed_matrix(&vehicle, 40.0, 0.0, x, d).expect("matrix");
    assert!((c.a - cm).amax() <= 1e-12 * cm.amax());
    // B against a steady-state fact: along the steady states at constant u,
    // A ∂(v, r)/∂δ + B = 0 (∂(v, r)/∂δ by a central difference of two solves).
    let eps = 1e-4;
    let at = |d: f64| solve_point(&setup, 40.0, 0.0, Target::SteerDeg(d), &|| false).expect("p");
    let (hi, lo) = (at(1.0 + eps), at(1.0 - eps));
    let step = 2.0 * eps.to_radians();
    let x_delta = nalgebra::Vector2::new((hi.v - lo.v) / step, (hi.r - lo.r) / step);
    let residual = c.a * x_delta + c.b;
    assert!(
        residual.amax() <= 1e-5 * c.b.amax(),
        "{residual} vs {}",
        c.b
    );
}

#[test]
fn columns_counts_the_answer_per_sample() {
    let result = ramp(20.0, DEFAULT_RTOL);
    let json = serde_json::to_value(&result).expect("serialises");
    let count = |k: &str| json[k].as_object().expect("object").len() as u64;
    assert_eq!(count("series") + count("trajectory"), COLUMNS);
    let n = result.series.t.len();
    for (name, column) in json["series"].as_object().expect("object") {
        assert_eq!(column.as_array().expect("array").len(), n, "{name}");
    }
}

#[test]
fn csv_has_every_column_and_row() {
    let result = ramp(20.0, DEFAULT_RTOL);
    let text = csv::to_csv(&result);
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    assert_eq!(header.len() as u64, COLUMNS);
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), result.series.t.len());
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let end = rows.last().expect("rows");
    assert_eq!(end[col("t")].parse::<f64>().expect("t"), 20.0);
    assert_eq!(
        end[col("r")].parse::<f64>().expect("r"),
        last(&result.series.r)
    );
    assert_eq!(
        end[col("x")].parse::<f64>().expect("x"),
        last(&result.trajectory.x)
    );
    // Straight running at t = 0: radius empty.
    assert_eq!(rows[0][col("radius")], "");
}
