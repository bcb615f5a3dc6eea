//! `/v1/sensitivity` (issue 11 item 3): the answer's shape, its limits those of the
//! MAP, the section 15 figures through HTTP, points beyond the limit, and 422s naming
//! the field.

use crate::util::{post_json, start};
use gripmap::api::Config;
use serde_json::json;

#[tokio::test]
async fn the_answer_has_the_issue_shape_and_the_maps_limits() {
    let base = start(Config::default()).await;
    let (status, s) = post_json(
        &base,
        "/v1/sensitivity",
        &json!({"preset": "formula", "speeds": [40], "steer_deg": {"from": 0, "to": 12, "step": 0.5},
                "fields": ["mass", "front.static_camber_deg", "yaw_inertia"],
                "points": [{"u": 40, "delta_deg": 1}]}),
    )
    .await;
    assert_eq!(status, 200, "{s}");
    assert_eq!(s["limits"][0]["kind"], "maximum");
    let ay = s["limits"][0]["ay"].as_f64().expect("a limit");
    assert!((ay - 22.5173).abs() < 1e-4, "{ay}");
    let (status, map) = post_json(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "speeds": [40], "steer_deg": {"from": 0, "to": 12, "step": 0.5},
                "steer_lines_deg": [], "ay_levels": []}),
    )
    .await;
    assert_eq!(status, 200, "{map}");
    assert_eq!(
        map["lines"]["constant_speed"][0]["limit"]["ay"],
        s["limits"][0]["ay"]
    );
    let mass = &s["fields"][0];
    assert_eq!(mass["path"], "mass");
    assert_eq!(mass["unit"], "kg");
    let value = mass["value"].as_f64().expect("value");
    let d = mass["d_limit_ay"][0].as_f64().expect("a derivative");
    assert!((d + 0.0130516).abs() < 1e-4 * 0.0130516, "{d}");
    let e = mass["elasticity"][0].as_f64().expect("an elasticity");
    assert!((e - value / ay * d).abs() < 1e-12 * e.abs(), "{e}");
    let one = mass["one_percent"][0].as_f64().expect("one percent");
    assert!((one - 0.01 * value * d).abs() < 1e-12 * one.abs(), "{one}");
    assert_eq!(s["fields"][1]["unit"], "deg");
    assert_eq!(s["fields"][2]["d_limit_ay"][0], 0.0);
    let p = &s["points"][0];
    assert!(
        p["d_rho"]["mass"].as_f64().expect("d_rho").is_finite(),
        "{p}"
    );
    assert!(p["d_beta"]["front.static_camber_deg"].is_number(), "{p}");
    assert_eq!(p["d_rho"]["yaw_inertia"], 0.0);
    assert!(p.get("reason").is_none(), "{p}");
    assert_eq!(s["stats"]["fields"], 3);
    assert_eq!(s["stats"]["points"], 1);
}

#[tokio::test]
async fn the_default_fields_are_every_numeric_field_and_a_fold_is_second_order() {
    let base = start(Config::default()).await;
    let (status, s) = post_json(
        &base,
        "/v1/sensitivity",
        // gp2 at 50 m/s folds at 2.16°: a point at 5° is past its primary branch
        &json!({"preset": "gp2", "speeds": [50],
                "points": [{"u": 50, "delta_deg": 5}, {"u": 50, "delta_deg": 2}]}),
    )
    .await;
    assert_eq!(status, 200, "{s}");
    assert_eq!(s["limits"][0]["kind"], "fold");
    let fields = s["fields"].as_array().expect("fields");
    let find = |path: &str| {
        fields
            .iter()
            .find(|f| f["path"] == path)
            .unwrap_or_else(|| panic!("{path}"))
    };
    let friction = find("rear.tire.friction")["d_limit_ay"][0]
        .as_f64()
        .expect("derivative");
    assert!((friction - 43.800).abs() < 1e-4 * 43.8, "{friction}");
    // gp2 has rigid tyres (no tire_radial_stiffness) or not: null fields are never listed
    assert!(fields.iter().all(|f| f["value"].is_number()));
    assert!(fields.len() > 30, "{}", fields.len());
    let far = &s["points"][0];
    assert!(far["d_rho"].is_null() && far["d_beta"].is_null(), "{far}");
    assert!(
        far["reason"]
            .as_str()
            .expect("a reason")
            .contains("beyond the limit"),
        "{far}"
    );
    let near = &s["points"][1];
    assert_eq!(
        near["d_rho"].as_object().map(|m| m.len()),
        Some(fields.len()),
        "{near}"
    );
}

#[tokio::test]
async fn bad_requests_are_422s_naming_the_field() {
    let base = start(Config::default()).await;
    for (body, path) in [
        (
            json!({"preset": "gp2", "fields": ["mass", "rear.nope"]}),
            "fields[1]",
        ),
        (
            json!({"preset": "gp2", "fields": ["mass", "mass"]}),
            "fields[1]",
        ),
        // a field left null (here by the patch) has no derivative
        (
            json!({"preset": "gp2", "patch": {"front": {"camber_arm": null}}, "fields": ["front.camber_arm"]}),
            "fields[0]",
        ),
        (
            json!({"preset": "gp2", "points": [{"u": 0, "delta_deg": 1}]}),
            "points[0].u",
        ),
        (
            json!({"preset": "gp2", "points": [{"u": 40, "delta_deg": 90}]}),
            "points[0].delta_deg",
        ),
        (
            json!({"preset": "gp2", "longitudinal_acceleration": 9}),
            "longitudinal_acceleration",
        ),
    ] {
        let (status, answer) = post_json(&base, "/v1/sensitivity", &body).await;
        assert_eq!(status, 422, "{body}: {answer}");
        assert_eq!(
            answer["error"]["fields"][0]["path"], path,
            "{body}: {answer}"
        );
    }
}
