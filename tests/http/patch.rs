//! A set-up as a preset plus a JSON Merge Patch (issue 8 A), on every endpoint that
//! takes a set-up: the patched preset computes exactly what the same set-up posted
//! whole computes, errors name the merged set-up's paths and say the patch was
//! applied, and a patch that changes the differential's type replaces it whole.

use crate::util::{post_json as post, start};
use gripmap::api::Config;
use serde_json::{Value, json};

async fn preset_setup(base: &str, id: &str) -> Value {
    reqwest::get(format!("{base}/v1/presets/{id}"))
        .await
        .expect("request")
        .json::<Value>()
        .await
        .expect("JSON")["setup"]
        .clone()
}

/// `value` without its `time_ms` members (wall times differ between two runs).
fn timeless(value: &Value) -> Value {
    match value {
        Value::Object(m) => Value::Object(
            m.iter()
                .filter(|(k, _)| k.as_str() != "time_ms")
                .map(|(k, v)| (k.clone(), timeless(v)))
                .collect(),
        ),
        Value::Array(a) => Value::Array(a.iter().map(timeless).collect()),
        other => other.clone(),
    }
}

#[tokio::test]
async fn a_patched_preset_is_the_same_set_up_posted_whole() {
    let base = start(Config::default()).await;
    let mut whole = preset_setup(&base, "gp2").await;
    whole["rear"]["roll_stiffness"] = json!(150000.0);
    whole["aero"]["drag_area"] = json!(1.1);
    let patch = json!({"rear": {"roll_stiffness": 150000}, "aero": {"drag_area": 1.1}});
    let grid = json!({"speeds": [30, 50], "steer_deg": {"from": 0, "to": 6, "step": 0.5}});
    let with = |car: Value| {
        let mut body = grid.clone();
        for (k, v) in car.as_object().expect("object") {
            body[k] = v.clone();
        }
        body
    };
    // The MAP (with the gp2 grid defaults filled the same way: same preset).
    let (status, patched) = post(
        &base,
        "/v1/map",
        &with(json!({"preset": "gp2", "patch": patch})),
    )
    .await;
    assert_eq!(status, 200, "{patched}");
    assert_eq!(patched["provenance"]["setup"], whole);
    let (_, posted) = post(&base, "/v1/map", &with(json!({"setup": whole}))).await;
    assert!(timeless(&patched["lines"]) == timeless(&posted["lines"]));
    let (_, plain) = post(&base, "/v1/map", &with(json!({"preset": "gp2"}))).await;
    assert!(
        timeless(&patched["lines"]) != timeless(&plain["lines"]),
        "the patch changes the MAP"
    );

    // The other endpoints that take a set-up.
    let solve = |car: Value| {
        let mut body = json!({"u": 40, "delta_deg": 1});
        for (k, v) in car.as_object().expect("object") {
            body[k] = v.clone();
        }
        body
    };
    let (status, a) = post(
        &base,
        "/v1/solve",
        &solve(json!({"preset": "gp2", "patch": patch})),
    )
    .await;
    assert_eq!(status, 200, "{a}");
    let (_, b) = post(&base, "/v1/solve", &solve(json!({"setup": whole}))).await;
    assert_eq!(a, b);
    let (status, a) = post(
        &base,
        "/v1/setup/analyze",
        &json!({"preset": "gp2", "patch": patch, "speeds": [50]}),
    )
    .await;
    assert_eq!(status, 200, "{a}");
    let (_, b) = post(
        &base,
        "/v1/setup/analyze",
        &json!({"setup": whole, "speeds": [50]}),
    )
    .await;
    assert_eq!(a, b);
    let compare = json!({"entries": [{"preset": "gp2"}, {"label": "stiff", "preset": "gp2", "patch": patch}],
        "speeds": [30, 50], "steer_deg": {"from": 0, "to": 6, "step": 0.5}});
    let (status, c) = post(&base, "/v1/compare", &compare).await;
    assert_eq!(status, 200, "{c}");
    assert_eq!(c["entries"][1]["map"]["provenance"]["setup"], whole);
    assert_eq!(
        timeless(&c["entries"][1]["map"]["lines"]),
        timeless(&posted["lines"])
    );
}

#[tokio::test]
async fn patch_errors_name_the_merged_paths() {
    let base = start(Config::default()).await;
    let (status, body) = post(
        &base,
        "/v1/setup/analyze",
        &json!({"preset": "gp2", "patch": {"rear": {"roll_stiffness": -1}, "mass": 20}}),
    )
    .await;
    assert_eq!(status, 422);
    let fields = body["error"]["fields"].as_array().expect("fields");
    let paths: Vec<&str> = fields.iter().filter_map(|f| f["path"].as_str()).collect();
    assert_eq!(paths, ["setup.mass", "setup.rear.roll_stiffness"]);
    for f in fields {
        assert!(
            f["message"]
                .as_str()
                .expect("message")
                .ends_with("(in preset `gp2` with the patch applied)"),
            "{f}"
        );
    }
    assert_eq!(fields[1]["got"], -1.0);
    assert_eq!(fields[1]["unit"], "N m/rad");
    // A structural error in the patch, and null removing a required member.
    let (_, body) = post(
        &base,
        "/v1/setup/analyze",
        &json!({"preset": "gp2", "patch": {"front": {"grip": 1}}}),
    )
    .await;
    assert_eq!(body["error"]["fields"][0]["path"], "setup.front.grip");
    let (_, body) = post(
        &base,
        "/v1/setup/analyze",
        &json!({"preset": "gp2", "patch": {"mass": null}}),
    )
    .await;
    assert_eq!(body["error"]["fields"][0]["path"], "setup.mass");
    // null removes an optional member: its default applies.
    let (status, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "gp2", "speeds": [30],
        "patch": {"front": {"tire_radial_stiffness": null}}}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(
        body["provenance"]["setup"]["front"]["tire_radial_stiffness"],
        Value::Null
    );
}

#[tokio::test]
async fn a_patch_goes_with_a_preset_only_and_is_an_object() {
    let base = start(Config::default()).await;
    let setup = preset_setup(&base, "gp2").await;
    for body in [
        json!({"setup": setup, "patch": {"mass": 700}}),
        json!({"patch": {"mass": 700}}),
        json!({"preset": "gp2", "patch": [1]}),
        json!({"preset": "gp2", "patch": 7}),
    ] {
        let (status, answer) = post(&base, "/v1/setup/analyze", &body).await;
        assert_eq!(status, 422, "{body}");
        let paths: Vec<&str> = answer["error"]["fields"]
            .as_array()
            .expect("fields")
            .iter()
            .filter_map(|f| f["path"].as_str())
            .collect();
        assert!(paths.contains(&"patch"), "{body}: {answer}");
    }
}

#[tokio::test]
async fn a_patch_that_changes_the_differential_type_replaces_it_whole() {
    let base = start(Config::default()).await;
    // gp2 has a limited slip with an efficiency: merged, `open` would keep it (an error).
    let (status, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "gp2", "speeds": [30],
        "patch": {"driveline": {"differential": {"type": "open"}}}}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(
        body["provenance"]["setup"]["driveline"]["differential"],
        json!({"type": "open"})
    );
    // formula has an open differential: patching in a limited slip needs its parameters.
    let (status, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "formula", "speeds": [30],
        "patch": {"driveline": {"differential": {"type": "limited_slip", "efficiency": 0.5}}}}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    assert_eq!(
        body["provenance"]["setup"]["driveline"]["differential"],
        json!({"type": "limited_slip", "efficiency": 0.5, "sharpness": 1000.0})
    );
    // The same type merges: only the sharpness changes.
    let (status, body) = post(
        &base,
        "/v1/map",
        &json!({"preset": "gp2", "speeds": [30],
        "patch": {"driveline": {"differential": {"type": "limited_slip", "sharpness": 50}}}}),
    )
    .await;
    assert_eq!(status, 200, "{body}");
    let differential = &body["provenance"]["setup"]["driveline"]["differential"];
    assert_eq!(differential["sharpness"], 50.0);
    assert!(differential["efficiency"].is_number());
}
