//! `/v1/ymd` (issue 12 item 1): the answer's shape, its trim points against
//! `/v1/solve`, its refusals (422 naming the field, the solve budget) and the stream.

use crate::util::{post_json, start};
use gripmap::api::Config;
use serde_json::{Value, json};

fn body() -> Value {
    json!({"preset": "formula", "u": 40,
           "beta_deg": {"from": -6, "to": 4, "step": 1},
           "steer_deg": {"from": -2, "to": 8, "step": 1}})
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

#[tokio::test]
async fn the_diagram_has_its_lines_and_its_trim_points_are_the_steady_states() {
    let base = start(Config::default()).await;
    let (status, ymd) = post_json(&base, "/v1/ymd", &body()).await;
    assert_eq!(status, 200, "{ymd}");
    assert_eq!(ymd["u"], 40.0);
    let beta_lines = ymd["constant_beta"].as_array().expect("β lines");
    let steer_lines = ymd["constant_steer"].as_array().expect("δ lines");
    assert_eq!((beta_lines.len(), steer_lines.len()), (11, 11));
    for line in beta_lines {
        assert_eq!(line["end"], "range", "{}", line["beta_deg"]);
        let p = &line["points"];
        let n = p["ay"].as_array().expect("ay").len();
        assert_eq!(n, 11);
        for column in [
            "beta_deg",
            "delta_deg",
            "ay_g",
            "yaw_moment",
            "cn",
            "rho",
            "n_x",
        ] {
            assert_eq!(p[column].as_array().map(Vec::len), Some(n), "{column}");
        }
        assert!(
            numbers(&p["beta_deg"])
                .iter()
                .all(|&b| b == line["beta_deg"])
        );
        let (ay, ay_g) = (numbers(&p["ay"]), numbers(&p["ay_g"]));
        assert!(
            ay.iter()
                .zip(&ay_g)
                .all(|(a, g)| (a / 9.81 - g).abs() < 1e-15)
        );
        assert!(
            p["stable"]
                .as_array()
                .expect("stable")
                .iter()
                .all(Value::is_null)
        );
    }
    // section 16: (β, δ) = (0°, 1°) has ã_y = 3.937277 and N = 2143.111 N m
    let zero = &beta_lines[6]["points"];
    assert_eq!(zero["delta_deg"][3], 1.0);
    assert!((zero["ay"][3].as_f64().expect("ay") - 3.937277).abs() < 5e-7);
    assert!((zero["yaw_moment"][3].as_f64().expect("N") - 2143.111).abs() < 5e-4);

    let trim = &ymd["trim"];
    let deltas = numbers(&trim["delta_deg"]);
    assert!(deltas.len() >= 8, "{trim}");
    for column in ["dn_dbeta", "dn_ddelta", "ay_g", "beta_deg", "stable"] {
        assert_eq!(trim[column].as_array().map(Vec::len), Some(deltas.len()));
    }
    for (k, &delta) in deltas.iter().enumerate() {
        let (status, steady) = post_json(
            &base,
            "/v1/solve",
            &json!({"preset": "formula", "u": 40, "delta_deg": delta}),
        )
        .await;
        assert_eq!(status, 200, "{steady}");
        let beta = trim["beta_deg"][k].as_f64().expect("β");
        let ay = trim["ay"][k].as_f64().expect("ay");
        let steady_ay = steady["ay"].as_f64().expect("ay");
        assert!((beta - steady["beta_deg"].as_f64().expect("β")).abs() <= 1e-9);
        assert!((ay - steady_ay).abs() <= 1e-9 * steady_ay.abs().max(1e-3));
        assert!(trim["dn_dbeta"][k].as_f64().expect("∂N/∂β") > 0.0);
    }
    let max_trim = &ymd["max_trim_ay"];
    let limit = max_trim["ay"].as_f64().expect("the largest trimmed ã_y");
    assert!((limit - 22.5173).abs() < 1e-3, "{max_trim}");
    assert_eq!(max_trim["limit_is_bound"], false);
    assert!(ymd["max_ay"]["ay"].as_f64().expect("max ã_y").abs() >= 0.9 * limit);
    assert_eq!(ymd["stats"]["failures"], 0);
    assert_eq!(ymd["provenance"]["beta_deg"]["step"], 1.0);
}

#[tokio::test]
async fn bad_diagrams_are_422s_naming_the_field() {
    let base = start(Config::default()).await;
    let with = |member: &str, value: Value| {
        let mut b = body();
        b[member] = value;
        b
    };
    let without = |member: &str| {
        let mut b = body();
        b.as_object_mut().expect("object").remove(member);
        b
    };
    for (body, path) in [
        (without("u"), "u"),
        (with("u", json!(-1)), "u"),
        (
            with("beta_deg", json!({"from": 3, "to": 1, "step": 1})),
            "beta_deg.to",
        ),
        (
            with("steer_deg", json!({"from": -50, "to": 1, "step": 1})),
            "steer_deg.from",
        ),
        (
            with("steer_deg", json!({"from": 0, "to": 1, "step": 0.001})),
            "steer_deg.step",
        ),
        (
            with("longitudinal_acceleration", json!(6)),
            "longitudinal_acceleration",
        ),
        (with("beta_deg", json!([1, 2, 3])), "beta_deg"),
    ] {
        let (status, answer) = post_json(&base, "/v1/ymd", &body).await;
        assert_eq!(status, 422, "{body}: {answer}");
        assert_eq!(
            answer["error"]["fields"][0]["path"], path,
            "{body}: {answer}"
        );
    }
    // Without grids: the defaults, β −8…8° and δ −10…10° by 1°.
    let (status, answer) = post_json(&base, "/v1/ymd", &without("beta_deg")).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(answer["constant_beta"].as_array().map(Vec::len), Some(17));
    assert_eq!(answer["provenance"]["beta_deg"]["from"], -8.0);
    let small = start(Config {
        max_solves: 100,
        ..Config::default()
    })
    .await;
    let (status, answer) = post_json(&small, "/v1/ymd", &body()).await;
    assert_eq!(status, 422, "{answer}");
    assert_eq!(answer["error"]["code"], "too_many_solves", "{answer}");
}

#[tokio::test]
async fn the_stream_counts_the_lines_then_gives_the_result() {
    let base = start(Config::default()).await;
    let text = reqwest::Client::new()
        .post(format!("{base}/v1/ymd/stream"))
        .json(&body())
        .send()
        .await
        .expect("request")
        .text()
        .await
        .expect("body");
    let lines: Vec<Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("NDJSON"))
        .collect();
    let (last, progress) = lines.split_last().expect("lines");
    // 11 constant-β lines and the trim step
    assert!((1..=12).contains(&progress.len()), "{text}");
    assert!(progress.iter().all(|p| p["progress"]["total"] == 12));
    let mut result = last["result"].clone();
    let (status, mut plain) = post_json(&base, "/v1/ymd", &body()).await;
    assert_eq!(status, 200);
    result["stats"]["time_ms"] = json!(0);
    plain["stats"]["time_ms"] = json!(0);
    assert!(
        result == plain,
        "the stream's result differs from /v1/ymd's"
    );
}
