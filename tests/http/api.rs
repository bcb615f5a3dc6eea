//! The HTTP API on a real socket: every endpoint and every error code.

use crate::util::start;
use gripmap::api::Config;
use serde_json::{Value, json};

async fn get(base: &str, path: &str) -> (u16, Value) {
    let response = reqwest::get(format!("{base}{path}")).await.unwrap();
    let status = response.status().as_u16();
    (status, response.json().await.unwrap())
}

async fn post_raw(base: &str, path: &str, body: impl Into<reqwest::Body>) -> (u16, Value) {
    let response = reqwest::Client::new()
        .post(format!("{base}{path}"))
        .header("content-type", "application/json")
        .body(body)
        .send()
        .await
        .unwrap();
    let status = response.status().as_u16();
    (status, response.json().await.unwrap())
}

async fn post(base: &str, path: &str, body: &Value) -> (u16, Value) {
    post_raw(base, path, body.to_string()).await
}

fn error_code(body: &Value) -> &str {
    body["error"]["code"].as_str().unwrap_or("<no error code>")
}

fn error_paths(body: &Value) -> Vec<&str> {
    body["error"]["fields"]
        .as_array()
        .map(|fields| fields.iter().filter_map(|f| f["path"].as_str()).collect())
        .unwrap_or_default()
}

#[tokio::test]
async fn healthz_reports_ok_and_version() {
    let base = start(Config::default()).await;
    let (status, body) = get(&base, "/healthz").await;
    assert_eq!(status, 200);
    assert_eq!(body["status"], "ok");
    assert_eq!(body["version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(
        (body["in_flight"].as_u64(), body["queued"].as_u64()),
        (Some(0), Some(0))
    );
    assert_eq!(body["cancelled_total"].as_u64(), Some(0));
}

#[tokio::test]
async fn index_page_is_served_as_html() {
    let base = start(Config::default()).await;
    let response = reqwest::get(format!("{base}/")).await.unwrap();
    assert_eq!(response.status().as_u16(), 200);
    let content_type = response.headers()["content-type"]
        .to_str()
        .unwrap()
        .to_owned();
    assert!(content_type.starts_with("text/html"), "{content_type}");
    let text = response.text().await.unwrap();
    assert!(text.contains("<title>gripmap"), "{text}");
}

#[tokio::test]
async fn presets_list_and_one_preset() {
    let base = start(Config::default()).await;
    let (status, list) = get(&base, "/v1/presets").await;
    assert_eq!(status, 200);
    let list = list.as_array().unwrap();
    assert!(list.len() >= 4);
    let formula = list.iter().find(|p| p["id"] == "formula").unwrap();
    assert!(formula["name"].is_string() && formula["description"].is_string());

    let (status, one) = get(&base, "/v1/presets/formula").await;
    assert_eq!(status, 200);
    assert_eq!(one["id"], "formula");
    assert_eq!(one["name"], formula["name"]);
    assert!(one["setup"]["mass"].as_f64().unwrap() > 0.0);
    assert!(!one["grid"]["speeds"].as_array().unwrap().is_empty());
}

#[tokio::test]
async fn unknown_preset_is_404() {
    let base = start(Config::default()).await;
    let (status, body) = get(&base, "/v1/presets/tractor").await;
    assert_eq!(status, 404);
    assert_eq!(error_code(&body), "unknown_preset");

    let (status, body) = post(&base, "/v1/map", &json!({"preset": "tractor"})).await;
    assert_eq!(status, 404);
    assert_eq!(error_code(&body), "unknown_preset");
}

#[tokio::test]
async fn unknown_route_is_json_404() {
    let base = start(Config::default()).await;
    let (status, body) = get(&base, "/v2/nothing").await;
    assert_eq!(status, 404);
    assert_eq!(error_code(&body), "not_found");

    let (status, body) = get(&base, "/v1/map").await;
    assert_eq!(status, 405);
    assert_eq!(error_code(&body), "method_not_allowed");
}

#[tokio::test]
async fn small_map_of_the_formula_car() {
    let base = start(Config::default()).await;
    let request = json!({
        "preset": "formula",
        "speeds": [30, 50],
        "steer_deg": {"from": 0, "to": 10, "step": 0.5},
        "ay_levels": [5, 15],
    });
    let (status, body) = post(&base, "/v1/map", &request).await;
    assert_eq!(status, 200, "{body}");
    let lines = body["lines"]["constant_speed"].as_array().unwrap();
    assert_eq!(lines.len(), 2);
    for line in lines {
        let end = line["end"].as_str().unwrap();
        assert!(["fold", "range", "no_solution"].contains(&end), "{end}");
        let points = &line["points"];
        let n = points["delta_deg"].as_array().unwrap().len();
        assert!(n > 0);
        assert_eq!(points["ay"].as_array().unwrap().len(), n);
        assert!(points.get("wheels").is_none());
        assert!(line["limit"]["ay"].as_f64().unwrap() > 10.0);
        assert!(line["limit_is_bound"].is_boolean());
    }
    // Steer lines default to every whole degree of the steer grid: 1..=10.
    let steer = body["lines"]["constant_steer"].as_array().unwrap();
    assert_eq!(steer.len(), 10);
    assert_eq!(steer[0]["delta_deg"], 1.0);
    assert_eq!(body["lines"]["constant_ay"].as_array().unwrap().len(), 2);
    assert!(body["handling_surface"].is_object());
    assert!(body["physical_grip"].is_object());
    assert!(body["stats"]["solves"].as_u64().unwrap() > 0);
    let provenance = &body["provenance"];
    assert_eq!(provenance["grid"]["speeds"], json!([30.0, 50.0]));
    assert_eq!(provenance["longitudinal_acceleration"], 0.0);
    assert_eq!(provenance["version"], env!("CARGO_PKG_VERSION"));
    assert!(provenance["setup"]["mass"].is_number());
}

#[tokio::test]
async fn map_with_wheels_and_a_speed_range() {
    let base = start(Config::default()).await;
    let request = json!({
        "preset": "formula",
        "speeds": {"from": 30, "to": 40, "step": 10},
        "steer_deg": {"from": 0, "to": 4, "step": 1},
        "steer_lines_deg": [2],
        "ay_levels": [],
        "wheels": true,
    });
    let (status, body) = post(&base, "/v1/map", &request).await;
    assert_eq!(status, 200, "{body}");
    let lines = body["lines"]["constant_speed"].as_array().unwrap();
    assert_eq!(lines.len(), 2);
    assert!(lines[0]["points"]["wheels"].is_object());
    assert_eq!(body["lines"]["constant_steer"].as_array().unwrap().len(), 1);
}

#[tokio::test]
async fn solve_one_point_of_the_formula_car() {
    let base = start(Config::default()).await;
    let request = json!({"preset": "formula", "u": 40, "delta_deg": 1});
    let (status, body) = post(&base, "/v1/solve", &request).await;
    assert_eq!(status, 200, "{body}");
    let rho = body["rho"].as_f64().unwrap();
    assert!((rho - 0.004164693).abs() < 1e-8, "rho = {rho}");
    assert!(body["wheels"]["fl"]["z"].is_number());
}

#[tokio::test]
async fn solve_beyond_the_limit_is_422() {
    let base = start(Config::default()).await;
    let request = json!({"preset": "formula", "u": 20, "ay": 60});
    let (status, body) = post(&base, "/v1/solve", &request).await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "beyond_limit");
    assert!(body["error"]["message"].as_str().unwrap().contains("limit"));
}

#[tokio::test]
async fn solve_needs_exactly_one_target_and_a_valid_speed() {
    let base = start(Config::default()).await;
    let request = json!({"preset": "formula", "u": 0, "delta_deg": 1, "ay": 5});
    let (status, body) = post(&base, "/v1/solve", &request).await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "invalid_input");
    let paths = error_paths(&body);
    assert!(paths.contains(&"u") && paths.contains(&"ay"), "{paths:?}");
}

#[tokio::test]
async fn malformed_json_is_400_with_position() {
    let base = start(Config::default()).await;
    let (status, body) =
        post_raw(&base, "/v1/map", "{\n  \"preset\": \"formula\",\n  oops\n}").await;
    assert_eq!(status, 400);
    assert_eq!(error_code(&body), "malformed_json");
    let message = body["error"]["message"].as_str().unwrap();
    assert!(
        message.contains("line 3") && message.contains("column 3"),
        "{message}"
    );
}

#[tokio::test]
async fn three_bad_set_up_fields_are_all_listed() {
    let base = start(Config::default()).await;
    let (_, formula) = get(&base, "/v1/presets/formula").await;
    let mut setup = formula["setup"].clone();
    setup["mass"] = json!(10);
    setup["wheelbase"] = json!(100);
    setup["front_weight_fraction"] = json!(0.99);
    let (status, body) = post(&base, "/v1/map", &json!({"setup": setup})).await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "invalid_input");
    let paths = error_paths(&body);
    for path in [
        "setup.mass",
        "setup.wheelbase",
        "setup.front_weight_fraction",
    ] {
        assert!(paths.contains(&path), "{path} missing from {paths:?}");
    }
}

#[tokio::test]
async fn unknown_and_mistyped_fields_are_422_with_paths() {
    let base = start(Config::default()).await;
    for (request, path) in [
        (json!({"preset": "formula", "speedz": [30]}), "speedz"),
        (json!({"preset": "formula", "wheels": "yes"}), "wheels"),
        (
            json!({"preset": "formula", "speeds": [30, "x"]}),
            "speeds[1]",
        ),
        (
            json!({"preset": "formula", "steer_deg": [0, 10, 1]}),
            "steer_deg",
        ),
        (json!({"setup": [1, 2]}), "setup"),
        (json!({"preset": "formula", "patch": "x"}), "patch"),
    ] {
        let (status, body) = post(&base, "/v1/map", &request).await;
        assert_eq!(status, 422, "{request}");
        assert_eq!(error_code(&body), "invalid_input");
        assert_eq!(error_paths(&body), [path], "{request}: {body}");
    }

    let (_, formula) = get(&base, "/v1/presets/formula").await;
    let mut setup = formula["setup"].clone();
    setup["front"]["colour"] = json!("red");
    let (status, body) = post(
        &base,
        "/v1/solve",
        &json!({"setup": setup, "u": 30, "delta_deg": 1}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "invalid_input");
    assert!(
        error_paths(&body)
            .iter()
            .any(|p| p.starts_with("setup.front")),
        "{body}"
    );
}

#[tokio::test]
async fn bad_grid_values_are_422_with_body_paths() {
    let base = start(Config::default()).await;
    let request = json!({
        "preset": "formula",
        "speeds": [30, -5],
        "steer_deg": {"from": 0, "to": 10, "step": -1},
        "longitudinal_acceleration": 9,
    });
    let (status, body) = post(&base, "/v1/map", &request).await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "invalid_input");
    let paths = error_paths(&body);
    assert!(paths.contains(&"longitudinal_acceleration"), "{paths:?}");

    let request = json!({"preset": "formula", "speeds": [30, -5], "steer_deg": {"from": 0, "to": 10, "step": -1}});
    let (status, body) = post(&base, "/v1/map", &request).await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "invalid_input");
    let paths = error_paths(&body);
    assert!(
        paths.contains(&"speeds[1]") && paths.contains(&"steer_deg.step"),
        "{paths:?}"
    );

    let request = json!({"preset": "formula", "speeds": {"from": 1, "to": 100, "step": 1e-300}});
    let (status, body) = post(&base, "/v1/map", &request).await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "invalid_input");
    assert!(error_paths(&body).contains(&"speeds.step"), "{body}");
}

#[tokio::test]
async fn body_over_the_limit_is_413() {
    let base = start(Config {
        max_body_bytes: 64,
        ..Config::default()
    })
    .await;
    let big = json!({"preset": "formula", "speeds": vec![30.0; 40]});
    let (status, body) = post(&base, "/v1/map", &big).await;
    assert_eq!(status, 413);
    assert_eq!(error_code(&body), "body_too_large");
    assert!(body["error"]["message"].as_str().unwrap().contains("64"));
}

#[tokio::test]
async fn too_many_solves_is_422() {
    let base = start(Config {
        max_solves: 10,
        ..Config::default()
    })
    .await;
    let (status, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "speeds": [30, 50]}),
    )
    .await;
    assert_eq!(status, 422);
    assert_eq!(error_code(&body), "too_many_solves");
    assert!(
        body["error"]["message"]
            .as_str()
            .unwrap()
            .contains("limit is 10")
    );
}

#[tokio::test]
async fn non_object_bodies_are_422() {
    let base = start(Config::default()).await;
    for body in ["[]", "3", "null", "\"formula\""] {
        let (status, answer) = post_raw(&base, "/v1/map", body).await;
        assert_eq!(status, 422, "{body}");
        assert_eq!(error_code(&answer), "invalid_input");
    }
    let (status, answer) = post_raw(&base, "/v1/solve", "").await;
    assert_eq!(status, 400);
    assert_eq!(error_code(&answer), "malformed_json");
}
