//! `/v1/setup/analyze` and `/v1/kinematics` over HTTP, including bad input.

use crate::util::{post_json, start};
use gripmap::api::Config;
use serde_json::{Value, json};

async fn post_csv(base: &str, path: &str, csv: String, accept: &str) -> reqwest::Response {
    reqwest::Client::new()
        .post(format!("{base}{path}"))
        .header("content-type", "text/csv")
        .header("accept", accept)
        .body(csv)
        .send()
        .await
        .expect("request")
}

fn paths(body: &Value) -> Vec<String> {
    body["error"]["fields"]
        .as_array()
        .map(|f| {
            f.iter()
                .filter_map(|e| e["path"].as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default()
}

fn close(a: &Value, b: f64) -> bool {
    a.as_f64()
        .is_some_and(|a| (a - b).abs() <= 1e-9 * b.abs().max(1.0))
}

#[tokio::test]
async fn analyze_gives_the_gp2_exercise_loads() {
    let base = start(Config::default()).await;
    let (status, r) = post_json(
        &base,
        "/v1/setup/analyze",
        &json!({"preset": "gp2", "speeds_kmh": [0, 150, 300], "lateral_acceleration": 15}),
    )
    .await;
    assert_eq!(status, 200, "{r}");
    assert!(close(&r["static_loads"]["front"], 680.0 * 9.81 * 0.44));
    assert!(close(&r["static_loads"]["rear"], 680.0 * 9.81 * 0.56));
    let fast = &r["speeds"][2];
    let u = 300.0 / 3.6;
    assert!(close(&fast["u"], u));
    assert!(close(&fast["aero"]["front"], 0.5 * 1.25 * 1.5 * u * u));
    assert!(close(&fast["aero"]["rear"], 0.5 * 1.25 * 2.1 * u * u));
    assert!(close(&fast["drag"], 0.5 * 1.25 * 1.1 * u * u));
    assert!(close(&fast["aero_front_balance"], 1.5 / 3.6));
    assert!(
        r["speeds"][0]["aero_front_balance"].is_null(),
        "no aero load at rest"
    );
    let lateral = &r["lateral"];
    let transfer = lateral["front"]["load_transfer"].as_f64().expect("ΔZ1") * 1.5
        + lateral["rear"]["load_transfer"].as_f64().expect("ΔZ2") * 1.45;
    assert!(
        (transfer - 680.0 * 15.0 * 0.3).abs() < 1e-6,
        "Y h = ΔZ1 t1 + ΔZ2 t2"
    );
    assert!(r["load_transfer_coefficients"]["xi_11"].is_number());
}

#[tokio::test]
async fn analyze_reports_every_bad_field() {
    let base = start(Config::default()).await;
    // A body of the right shape: every range and consistency error at once.
    let body = json!({"preset": "formula", "patch": {"name": ""}, "speeds_kmh": [0, -5],
        "lateral_acceleration": 1, "lateral_force": 2});
    let (status, r) = post_json(&base, "/v1/setup/analyze", &body).await;
    assert_eq!(status, 422);
    assert_eq!(r["error"]["code"], "invalid_input");
    let p = paths(&r);
    for want in ["speeds_kmh[1]", "lateral_force", "setup.name"] {
        assert!(p.iter().any(|q| q == want), "{want} in {p:?}");
    }
    // A body of the wrong shape: its first structural error, with its path.
    let body = json!({"preset": "formula", "speeds_kmh": [0, -5], "x": 1});
    let (status, r) = post_json(&base, "/v1/setup/analyze", &body).await;
    assert_eq!(status, 422);
    assert_eq!(paths(&r), ["x"]);
}

fn circle_json() -> Value {
    // steady circle: u = 20 m/s, r = 0.5 rad/s, β̂ = 0, a_y = u r = 10, a_x = 0; then stop turning
    let n = 50;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * 0.01).collect();
    let r: Vec<f64> = (0..n).map(|k| if k < n - 1 { 0.5 } else { 0.0 }).collect();
    json!({"t": t, "u": vec![20.0; n], "beta_hat_deg": vec![0.0; n], "r": r, "ax": vec![0.0; n],
           "ay": r.iter().map(|r| 20.0 * r).collect::<Vec<_>>(), "r_dot": vec![0.0; n], "mass": 680.0, "yaw_inertia": 700.0})
}

#[tokio::test]
async fn kinematics_from_json_with_nulls_where_undefined() {
    let base = start(Config::default()).await;
    let (status, c) = post_json(&base, "/v1/kinematics", &circle_json()).await;
    assert_eq!(status, 200, "{c}");
    assert!(close(&c["velocity_center_y"][0], 40.0));
    assert!(close(&c["velocity_center_x"][0], 0.0));
    assert!(close(&c["path_radius"][0], 40.0));
    assert!(close(&c["a_n"][0], 10.0));
    assert!(close(&c["accel_center_y"][0], 40.0));
    assert!(close(&c["x_n"][0], 0.0));
    // the last sample has r = 0: the velocity centre is at infinity, a_n = 0
    assert!(
        c["velocity_center_y"][49].is_null()
            && c["path_radius"][49].is_null()
            && c["x_n"][49].is_null()
    );
    assert_eq!(c["r_dot_estimated"][0], false);
    assert_eq!(c["t"].as_array().map(Vec::len), Some(50));
}

#[tokio::test]
async fn kinematics_rejects_bad_samples_naming_column_and_row() {
    let base = start(Config::default()).await;
    let mut unsorted = circle_json();
    unsorted["t"][3] = json!(0.01);
    let (status, r) = post_json(&base, "/v1/kinematics", &unsorted).await;
    assert_eq!((status, paths(&r)), (422, vec!["t[3]".to_owned()]), "{r}");
    let mut short = circle_json();
    short["ay"].as_array_mut().expect("array").pop();
    let (status, r) = post_json(&base, "/v1/kinematics", &short).await;
    assert_eq!((status, paths(&r)), (422, vec!["ay".to_owned()]), "{r}");
    let mut null = circle_json();
    null["r"][7] = Value::Null;
    let (status, r) = post_json(&base, "/v1/kinematics", &null).await;
    assert_eq!(status, 422);
    assert_eq!(paths(&r), vec!["r[7]".to_owned()], "{r}");
    let (status, r) = post_json(&base, "/v1/kinematics", &json!({"t": [0.0]})).await;
    assert_eq!(status, 422);
    assert_eq!(paths(&r).len(), 5, "five missing columns: {r}");
}

fn csv_rows(n: usize) -> String {
    let mut csv = String::from("\"t\",u,extra,beta_hat_deg,r,ax,ay\r\n");
    for k in 0..n {
        csv.push_str(&format!("{},20,\"x, y\",0,0.5,0,10\r\n", k as f64 * 0.01));
    }
    csv
}

#[tokio::test]
async fn kinematics_from_csv_in_and_out() {
    let base = start(Config::default()).await;
    let r = post_csv(
        &base,
        "/v1/kinematics?mass=680&yaw_inertia=700",
        csv_rows(30),
        "application/json",
    )
    .await;
    assert_eq!(r.status().as_u16(), 200);
    let c: Value = r.json().await.expect("json");
    assert!(close(&c["velocity_center_y"][10], 40.0));
    assert_eq!(c["r_dot_estimated"][10], true, "ṙ estimated from r(t)");
    assert!(close(&c["r_dot"][10], 0.0));
    assert!(c["x_n"][10].is_number(), "mass and inertia from the query");
    let out = post_csv(&base, "/v1/kinematics", csv_rows(5), "text/csv").await;
    assert!(
        out.headers()["content-type"]
            .to_str()
            .expect("ascii")
            .starts_with("text/csv")
    );
    let text = out.text().await.expect("text");
    let header = text.lines().next().expect("header");
    assert!(
        header.starts_with("t,") && header.contains("velocity_center_y"),
        "{header}"
    );
    assert_eq!(text.lines().count(), 6);
}

/// B.10: both answers `/v1/kinematics` gives (JSON, and CSV for `Accept: text/csv`) are
/// documented content types of its 200.
#[tokio::test]
async fn kinematics_answers_are_in_documented_content_types() {
    let base = start(Config::default()).await;
    let doc: Value = reqwest::get(format!("{base}/openapi.json"))
        .await
        .expect("document")
        .json()
        .await
        .expect("json");
    let content = &doc["paths"]["/v1/kinematics"]["post"]["responses"]["200"]["content"];
    for accept in ["application/json", "text/csv"] {
        let out = post_csv(&base, "/v1/kinematics", csv_rows(5), accept).await;
        assert_eq!(out.status().as_u16(), 200);
        let sent = out.headers()["content-type"].to_str().expect("ascii");
        let media = sent.split(';').next().expect("a media type").trim();
        assert!(
            content.get(media).is_some(),
            "{media} (asked {accept}) is not documented: {content}"
        );
    }
}

#[tokio::test]
async fn kinematics_csv_errors_name_the_column_and_row() {
    let base = start(Config::default()).await;
    let missing = post_csv(
        &base,
        "/v1/kinematics",
        "t,u,beta_hat_deg,r,ax\n0,1,0,0,0\n".into(),
        "application/json",
    )
    .await;
    assert_eq!(missing.status().as_u16(), 422);
    let body: Value = missing.json().await.expect("json");
    assert_eq!(paths(&body), vec!["ay".to_owned()]);
    let bad = post_csv(
        &base,
        "/v1/kinematics",
        "t,u,beta_hat_deg,r,ax,ay\n0,1,0,0,0,0\n0.1,fast,0,0,0,0\n".into(),
        "application/json",
    )
    .await;
    assert_eq!(bad.status().as_u16(), 422);
    let body: Value = bad.json().await.expect("json");
    assert_eq!(paths(&body), vec!["u[1]".to_owned()], "{body}");
    assert!(
        body["error"]["message"]
            .as_str()
            .expect("message")
            .contains("row 2")
    );
    let ragged = post_csv(
        &base,
        "/v1/kinematics",
        "t,u,beta_hat_deg,r,ax,ay\n0,1,0\n".into(),
        "application/json",
    )
    .await;
    assert_eq!(ragged.status().as_u16(), 400);
    let bad_option = post_csv(
        &base,
        "/v1/kinematics?r_dot_window_s=-1",
        csv_rows(5),
        "application/json",
    )
    .await;
    assert_eq!(bad_option.status().as_u16(), 422);
}

#[tokio::test]
async fn kinematics_takes_uploads_larger_than_other_bodies_up_to_its_limit() {
    let base = start(Config::default()).await;
    let big = csv_rows(100_000);
    assert!(
        big.len() > 2 * 1024 * 1024,
        "over the 2 MiB of other bodies"
    );
    let r = post_csv(&base, "/v1/kinematics", big, "application/json").await;
    assert_eq!(r.status().as_u16(), 200);
    let small_limit = start(Config {
        max_upload_bytes: 1000,
        ..Config::default()
    })
    .await;
    let r = post_csv(
        &small_limit,
        "/v1/kinematics",
        csv_rows(100),
        "application/json",
    )
    .await;
    assert_eq!(r.status().as_u16(), 413);
    let body: Value = r.json().await.expect("json");
    assert_eq!(body["error"]["code"], "body_too_large");
}

/// The media type is case-insensitive and its parameters are ignored, alike for the
/// content-type guard and for the handler that tells CSV from JSON: an upload the
/// guard lets through as CSV is read as CSV.
#[tokio::test]
async fn a_csv_upload_is_recognised_whatever_the_case_of_its_type() {
    let base = start(Config::default()).await;
    let r = reqwest::Client::new()
        .post(format!("{base}/v1/kinematics"))
        .header("content-type", "Text/CSV; charset=utf-8")
        .body(csv_rows(10))
        .send()
        .await
        .expect("request");
    assert_eq!(r.status().as_u16(), 200);
    let c: Value = r.json().await.expect("json");
    assert!(close(&c["velocity_center_y"][5], 40.0));
}

/// The contract allows any roll stiffness > 0: even a subnormal one gives defined
/// load-transfer coefficients (1/k overflowed to ∞ and made them 0/0, found by
/// schemathesis).
#[tokio::test]
async fn a_subnormal_roll_stiffness_keeps_the_coefficients_defined() {
    let base = start(Config::default()).await;
    let body = json!({"preset": "formula", "patch": {"front": {"roll_stiffness": 5e-324},
        "rear": {"roll_stiffness": 5e-324}}});
    let (status, r) = post_json(&base, "/v1/setup/analyze", &body).await;
    assert_eq!(status, 200, "{r}");
    for xi in ["xi_11", "xi_12", "xi_21", "xi_22"] {
        assert!(
            r["load_transfer_coefficients"][xi].is_number(),
            "{xi}: {}",
            r["load_transfer_coefficients"]
        );
    }
}
