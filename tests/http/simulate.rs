//! `/v1/simulate` and `/v1/frequency-response` (issue 12 item 2): the answer's shape
//! (columnar, the end time exactly), the section 17 check the service can show on its
//! own (a steady state stays steady, the yaw rate's gain of a sine matching the
//! frequency response), and the refusals naming their fields.

use std::time::Duration;

use crate::util::{post_json, start};
use gripmap::api::Config;
use serde_json::{Value, json};

fn paths(body: &Value) -> Vec<String> {
    body["error"]["fields"]
        .as_array()
        .expect("fields")
        .iter()
        .map(|f| f["path"].as_str().expect("path").to_owned())
        .collect()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

#[tokio::test]
async fn a_step_steer_answers_columns_to_the_end_time() {
    let base = start(Config::default()).await;
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40},
            "manoeuvre": {"type": "step_steer", "delta_deg": 1, "at_s": 0.2, "rise_s": 0.1},
            "duration_s": 2.05, "output_step_s": 0.1}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    let t = floats(&body["series"]["t"]);
    assert_eq!(t.len(), 22);
    assert_eq!(t[21], 2.05);
    assert!((t[20] - 2.0).abs() < 1e-12);
    for (name, column) in body["series"].as_object().expect("series") {
        assert_eq!(column.as_array().expect("column").len(), 22, "{name}");
    }
    for name in ["x", "y", "psi_deg"] {
        assert_eq!(body["trajectory"][name].as_array().expect(name).len(), 22);
    }
    // ay = v̇ + u r; the steer was 0 before at_s, 1° after the rise.
    let s = &body["series"];
    let (u, r, v_dot, ay) = (
        floats(&s["u"]),
        floats(&s["r"]),
        floats(&s["v_dot"]),
        floats(&s["ay"]),
    );
    for k in 0..22 {
        assert!((ay[k] - (v_dot[k] + u[k] * r[k])).abs() < 1e-9 * (1.0 + ay[k].abs()));
    }
    let delta = floats(&s["delta_deg"]);
    assert_eq!((delta[0], delta[2], delta[21]), (0.0, 0.0, 1.0));
    assert!(r[21] > 0.1, "turns left");
    let stats = &body["stats"];
    assert!(stats["steps"].as_u64().expect("steps") > 5);
    for k in ["rejected_steps", "newton_iterations", "time_ms"] {
        assert!(stats[k].is_number(), "{k}");
    }
}

#[tokio::test]
async fn a_steady_state_stays_and_a_sine_matches_the_frequency_response() {
    let base = start(Config::default()).await;
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40, "delta_deg": 1},
            "manoeuvre": {"type": "table", "t": [0, 10], "delta_deg": [1, 1]},
            "duration_s": 10, "output_step_s": 1}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    let (status, solve) = post_json(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "u": 40, "delta_deg": 1}),
    )
    .await;
    assert_eq!(status, 200);
    let r = floats(&body["series"]["r"]);
    let want = solve["r"].as_f64().expect("r");
    for x in r {
        assert!((x - want).abs() <= 1e-9 * want, "{x} vs {want}");
    }
    // A 0.01° sine at 2 Hz: the yaw rate's amplitude after the transient.
    let (f, cycles) = (2.0, 12.0);
    let (status, sim) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40},
            "manoeuvre": {"type": "sine_steer", "amplitude_deg": 0.01, "frequency_hz": f, "cycles": cycles},
            "duration_s": cycles / f, "output_step_s": 0.002, "rtol": 1e-8}),
    )
    .await;
    assert_eq!(status, 200);
    let (status, fr) = post_json(
        &base,
        "/v1/frequency-response",
        &json!({"preset": "formula", "u": 40, "frequencies_hz": {"from": f, "to": f, "points": 1}}),
    )
    .await;
    assert_eq!(status, 200, "{fr}");
    let t = floats(&sim["series"]["t"]);
    let r = floats(&sim["series"]["r"]);
    let sw = floats(&sim["series"]["steering_wheel_deg"]);
    // Over whole periods after 3 s: amplitude = sqrt(2 · mean square), about zero mean.
    let tail: Vec<usize> = (0..t.len())
        .filter(|&k| t[k] >= 3.0 && t[k] < 6.0)
        .collect();
    let rms =
        |x: &[f64]| (tail.iter().map(|&k| x[k] * x[k]).sum::<f64>() / tail.len() as f64).sqrt();
    let gain = rms(&r) / rms(&sw).to_radians();
    let want = fr["yaw_rate"]["gain"][0].as_f64().expect("gain");
    assert!((gain - want).abs() <= 1e-3 * want, "{gain} vs {want}");
}

#[tokio::test]
async fn frequency_response_is_log_spaced_with_both_linearisations() {
    let base = start(Config::default()).await;
    let mut gains = Vec::new();
    for lin in ["housing_speed", "constant_speed"] {
        let (status, fr) = post_json(
            &base,
            "/v1/frequency-response",
            &json!({"preset": "gp2", "u": 50, "delta_deg": 1, "linearisation": lin,
                "frequencies_hz": {"from": 0.1, "to": 10, "points": 3}}),
        )
        .await;
        assert_eq!(status, 200, "{fr}");
        let f = floats(&fr["frequency_hz"]);
        assert_eq!(f.len(), 3);
        assert!((f[1] - 1.0).abs() < 1e-12 && f[0] == 0.1 && f[2] == 10.0);
        assert_eq!(fr["linearisation"], lin);
        for k in ["yaw_rate", "ay", "beta"] {
            assert_eq!(fr[k]["gain"].as_array().expect("gain").len(), 3);
            assert_eq!(fr[k]["phase_deg"].as_array().expect("phase").len(), 3);
        }
        gains.push(floats(&fr["yaw_rate"]["gain"]));
    }
    // At δ = 1° the housing speed moves with the steer: the two differ, a little.
    let (a, b) = (gains[0][0], gains[1][0]);
    assert!(a != b && (a - b).abs() < 0.1 * b, "{a} vs {b}");
}

#[tokio::test]
async fn bad_input_is_refused_naming_the_fields() {
    let base = start(Config::default()).await;
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40},
            "manoeuvre": {"type": "table", "t": [0, 2, 1], "delta_deg": [0, 1, 1]},
            "duration_s": -1, "output_step_s": 0.1}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(body["error"]["code"], "invalid_input");
    assert_eq!(paths(&body), ["duration_s", "manoeuvre.t[2]"]);
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40},
            "manoeuvre": {"type": "step_steer", "delta_deg": 1, "at_s": 0, "rise_s": 0.001},
            "duration_s": 100, "output_step_s": 0.0001}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(paths(&body), ["manoeuvre.rise_s", "output_step_s"]);
    // A table must start at the initial steer.
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40, "delta_deg": 0.5},
            "manoeuvre": {"type": "table", "t": [0, 1], "delta_deg": [0, 1]},
            "duration_s": 1, "output_step_s": 0.1}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(paths(&body), ["manoeuvre.delta_deg[0]"]);
    // Missing members and a reversed frequency range.
    let (status, body) = post_json(&base, "/v1/simulate", &json!({"preset": "formula"})).await;
    assert_eq!(status, 422);
    assert_eq!(
        paths(&body),
        ["initial", "manoeuvre", "duration_s", "output_step_s"]
    );
    let (status, body) = post_json(
        &base,
        "/v1/frequency-response",
        &json!({"preset": "formula", "u": 40, "frequencies_hz": {"from": 5, "to": 1, "points": 10}}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(paths(&body), ["frequencies_hz.to"]);
    // What schemathesis found: a subnormal duration and step (they panicked the step
    // size's clamp) are refused; a count written 3.0 is a count.
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "gp2", "initial": {"u": 149},
            "manoeuvre": {"type": "sine_steer", "amplitude_deg": 0, "cycles": 5e-324, "frequency_hz": 5e-324},
            "duration_s": 5e-324, "output_step_s": 5e-324, "rtol": 1e-10}),
    )
    .await;
    assert_eq!(status, 422, "{body}");
    assert_eq!(paths(&body), ["duration_s", "output_step_s"]);
    let (status, body) = post_json(
        &base,
        "/v1/frequency-response",
        &json!({"preset": "formula", "u": 40, "frequencies_hz": {"from": 1, "to": 2, "points": 3.0}}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    let (status, body) = post_json(
        &base,
        "/v1/frequency-response",
        &json!({"preset": "formula", "u": 40, "frequencies_hz": {"from": 1, "to": 2, "points": 2.5}}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(paths(&body), ["frequencies_hz.points"]);
    // Past the limit: the initial steady state does not exist.
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "gp2", "initial": {"u": 50, "delta_deg": 3},
            "manoeuvre": {"type": "ramp_steer", "to_deg": 0, "ramp_s": 1},
            "duration_s": 1, "output_step_s": 0.1}),
    )
    .await;
    assert_eq!(status, 422, "{body}");
    assert_eq!(body["error"]["code"], "beyond_limit");
}

#[tokio::test]
async fn simulate_honours_the_deadline() {
    let mut config = Config::default();
    config.pool.deadline = Duration::from_millis(20);
    let base = start(config).await;
    // A long sine at 20 Hz with a tight tolerance takes far longer than 20 ms.
    let (status, body) = post_json(
        &base,
        "/v1/simulate",
        &json!({"preset": "formula", "initial": {"u": 40},
            "manoeuvre": {"type": "sine_steer", "amplitude_deg": 1, "frequency_hz": 20, "cycles": 20000},
            "duration_s": 1000, "output_step_s": 0.1, "rtol": 1e-10}),
    )
    .await;
    assert_eq!(status, 503, "{body}");
    assert_eq!(body["error"]["code"], "deadline_exceeded");
}
