//! `/v1/sweep` (issue 11 item 4): the limits of a set-up field's values are the
//! limits of the MAPs of those set-ups; a combination that breaks a rule keeps its
//! errors while the others are computed; the stream counts lines.

use crate::util::{post_json, start};
use gripmap::api::Config;
use serde_json::{Value, json};

/// The limits, limit kinds and stability-loss steers of the MAP of `gp2` with
/// `patch`, per speed, from `/v1/map`.
async fn map_lines(base: &str, patch: Value, speeds: &Value) -> Vec<(Value, Value)> {
    let (status, map) = post_json(
        base,
        "/v1/map",
        &json!({"preset": "gp2", "patch": patch, "speeds": speeds, "steer_lines_deg": [], "ay_levels": []}),
    )
    .await;
    assert_eq!(status, 200, "{map}");
    map["lines"]["constant_speed"]
        .as_array()
        .expect("lines")
        .iter()
        .map(|l| {
            (
                l["limit"]["ay"].clone(),
                l["stability_loss"]["delta_deg"].clone(),
            )
        })
        .collect()
}

#[tokio::test]
async fn two_fields_give_the_limits_of_the_maps_of_their_set_ups() {
    let base = start(Config::default()).await;
    let speeds = json!([25, 45, 70]);
    let (status, sweep) = post_json(
        &base,
        "/v1/sweep",
        &json!({"preset": "gp2", "speeds": speeds, "fields": [
            {"path": "rear.roll_stiffness", "values": [60000, 120000]},
            {"path": "aero.rear_downforce_area", "values": [0.5, 1.5]}]}),
    )
    .await;
    assert_eq!(status, 200, "{sweep}");
    let results = sweep["results"].as_array().expect("results");
    assert_eq!(results.len(), 4);
    assert_eq!(sweep["stats"]["lines"], 12);
    let mut kinds = std::collections::BTreeSet::new();
    for r in results {
        let (roll, rear) = (&r["values"][0], &r["values"][1]);
        let lines = map_lines(
            &base,
            json!({"rear": {"roll_stiffness": roll}, "aero": {"rear_downforce_area": rear}}),
            &speeds,
        )
        .await;
        for (k, (limit, loss)) in lines.iter().enumerate() {
            // the same trace and the same limit location: the same numbers
            assert_eq!(&r["limits"][k], limit, "{roll} {rear} speed {k}");
            assert_eq!(
                &r["stability_loss_delta_deg"][k], loss,
                "{roll} {rear} speed {k}"
            );
            kinds.insert(r["kinds"][k].as_str().expect("a kind").to_owned());
        }
    }
    // gp2 ends at interior maxima at low speed and at folds at high speed
    assert!(
        kinds.contains("maximum") && kinds.contains("fold"),
        "{kinds:?}"
    );
}

#[tokio::test]
async fn a_combination_that_breaks_a_rule_carries_its_errors() {
    let base = start(Config::default()).await;
    let (status, sweep) = post_json(
        &base,
        "/v1/sweep",
        &json!({"preset": "gp2", "speeds": [30, 50], "fields": [
            {"path": "rear.roll_center_height", "values": [0.05, 0.9, 0.1]}]}),
    )
    .await;
    assert_eq!(status, 200, "{sweep}");
    let r = &sweep["results"];
    assert_eq!(r[0]["limits"].as_array().map(Vec::len), Some(2));
    assert_eq!(r[2]["limits"].as_array().map(Vec::len), Some(2));
    assert!(r[1].get("limits").is_none(), "{}", r[1]);
    let error = &r[1]["errors"][0];
    assert_eq!(error["path"], "setup.rear.roll_center_height", "{error}");
    assert!(
        error["message"]
            .as_str()
            .expect("message")
            .contains("= 0.9")
    );
    assert_eq!(sweep["stats"]["lines"], 4);
}

#[tokio::test]
async fn bad_sweeps_are_422s_naming_the_field() {
    let base = start(Config::default()).await;
    for (body, path) in [
        (json!({"preset": "gp2", "fields": []}), "fields"),
        (
            json!({"preset": "gp2", "fields": [{"path": "rear.nope", "values": [1]}]}),
            "fields[0].path",
        ),
        (
            json!({"preset": "gp2", "fields": [{"path": "rear", "values": [1]}]}),
            "fields[0].path",
        ),
        (
            json!({"preset": "gp2", "fields": [{"path": "mass", "values": []}]}),
            "fields[0].values",
        ),
        (
            json!({"preset": "gp2", "fields": [{"path": "mass", "values": [1]}, {"path": "mass", "values": [2]}]}),
            "fields[1].path",
        ),
        (
            json!({"preset": "gp2", "fields": [{"path": "mass", "values": [1]}], "longitudinal_acceleration": 9}),
            "longitudinal_acceleration",
        ),
    ] {
        let (status, answer) = post_json(&base, "/v1/sweep", &body).await;
        assert_eq!(status, 422, "{body}: {answer}");
        assert_eq!(
            answer["error"]["fields"][0]["path"], path,
            "{body}: {answer}"
        );
    }
}

#[tokio::test]
async fn the_stream_counts_the_lines_then_gives_the_result() {
    let base = start(Config::default()).await;
    let text = reqwest::Client::new()
        .post(format!("{base}/v1/sweep/stream"))
        .json(&json!({"preset": "formula", "speeds": [30, 50, 70],
                      "fields": [{"path": "mass", "values": [600, 700]}]}))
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
    // a progress line per finished line, unless the client is slower (then some are
    // dropped, never the result)
    assert!((1..=6).contains(&progress.len()), "{text}");
    assert!(progress.iter().all(|p| p["progress"]["total"] == 6));
    assert_eq!(last["result"]["results"].as_array().map(Vec::len), Some(2));
    // a heavier car at the same downforce: less lateral acceleration at speed
    let limits = &last["result"]["results"];
    let at70 = |k: usize| limits[k]["limits"][2].as_f64().expect("a limit");
    assert!(at70(1) < at70(0), "{limits}");
}
