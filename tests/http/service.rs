//! The service under load and at its limits, on a real socket: streaming, compare,
//! the bounded queue, deadlines, cancellation, shutdown, concurrency, middleware.

use std::time::Duration;

use crate::util::start;
use gripmap::api::{Config, PoolConfig, app};
use serde_json::{Value, json};

fn pool(threads: usize, queue: usize, deadline_ms: u64) -> Config {
    Config {
        pool: PoolConfig {
            threads,
            queue,
            deadline: Duration::from_millis(deadline_ms),
        },
        max_solves: u64::MAX,
        ..Config::default()
    }
}

/// A MAP request that takes seconds on one thread (1.8 million solves).
fn heavy() -> Value {
    json!({"preset": "formula", "speeds": {"from": 20, "to": 80, "step": 0.1},
           "steer_deg": {"from": 0, "to": 15, "step": 0.005}, "steer_lines_deg": [], "ay_levels": []})
}

fn small() -> Value {
    json!({"preset": "formula", "speeds": [30, 50], "steer_deg": {"from": 0, "to": 10, "step": 0.5}, "ay_levels": [5, 15]})
}

async fn post(base: &str, path: &str, body: &Value) -> reqwest::Response {
    reqwest::Client::new()
        .post(format!("{base}{path}"))
        .json(body)
        .send()
        .await
        .expect("request")
}

async fn health(base: &str) -> Value {
    reqwest::get(format!("{base}/healthz"))
        .await
        .expect("healthz")
        .json()
        .await
        .expect("json")
}

/// Polls `/healthz` until `check` holds (at most 10 s).
async fn until(base: &str, check: impl Fn(&Value) -> bool) -> Value {
    for _ in 0..200 {
        let h = health(base).await;
        if check(&h) {
            return h;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    panic!(
        "healthz never satisfied the condition: {}",
        health(base).await
    );
}

/// The paths of an error body's fields.
fn error_paths(body: &Value) -> Vec<&str> {
    body["error"]["fields"]
        .as_array()
        .expect("fields")
        .iter()
        .filter_map(|f| f["path"].as_str())
        .collect()
}

fn lines(text: &str) -> Vec<Value> {
    text.lines()
        .map(|l| serde_json::from_str(l).expect("each line is JSON"))
        .collect()
}

#[tokio::test]
async fn map_stream_sends_progress_then_the_result() {
    let base = start(Config::default()).await;
    let response = post(&base, "/v1/map/stream", &small()).await;
    assert_eq!(response.status().as_u16(), 200);
    assert_eq!(response.headers()["content-type"], "application/x-ndjson");
    let lines = lines(&response.text().await.expect("body"));
    let (last, progress) = lines.split_last().expect("lines");
    // two speed lines and the no-downforce line of the grip read-off
    assert_eq!(progress.len(), 3);
    let mut done: Vec<u64> = progress
        .iter()
        .map(|p| p["progress"]["done"].as_u64().expect("done"))
        .collect();
    done.sort_unstable();
    assert_eq!(done, [1, 2, 3]);
    assert!(progress.iter().all(|p| p["progress"]["total"] == 3));
    // the result is the body of /v1/map
    let plain: Value = post(&base, "/v1/map", &small())
        .await
        .json()
        .await
        .expect("json");
    let mut streamed = last["result"].clone();
    for body in [&mut streamed, &mut plain.clone()] {
        body["stats"]["time_ms"] = json!(0);
    }
    let mut plain = plain;
    plain["stats"]["time_ms"] = json!(0);
    assert_eq!(streamed, plain);
}

#[tokio::test]
async fn map_stream_reports_input_errors_before_streaming() {
    let base = start(Config::default()).await;
    let response = post(
        &base,
        "/v1/map/stream",
        &json!({"preset": "formula", "speeds": [-1]}),
    )
    .await;
    assert_eq!(response.status().as_u16(), 422);
    let body: Value = response.json().await.expect("json");
    assert_eq!(body["error"]["code"], "invalid_input");
    assert_eq!(body["error"]["fields"][0]["path"], "speeds[0]");
}

#[tokio::test]
async fn compare_gives_per_speed_differences_to_the_baseline() {
    let base = start(Config::default()).await;
    let body = json!({"entries": [
            {"label": "steady", "preset": "road"},
            {"label": "same", "preset": "road"},
            {"label": "power-on", "preset": "road", "longitudinal_acceleration": 0.5}],
        "speeds": [9, 30, 54]});
    let response = post(&base, "/v1/compare", &body).await;
    assert_eq!(response.status().as_u16(), 200);
    let r: Value = response.json().await.expect("json");
    assert_eq!(r["entries"].as_array().map(Vec::len), Some(3));
    assert_eq!(r["entries"][2]["longitudinal_acceleration"], 0.5);
    let same = &r["differences"][0];
    assert_eq!(
        (same["label"].as_str(), same["baseline"].as_str()),
        (Some("same"), Some("steady"))
    );
    assert!(
        same["limit_ay_diff"]
            .as_array()
            .expect("array")
            .iter()
            .all(|d| d == 0.0)
    );
    assert!(
        same["curvature_gain_diff"]
            .as_array()
            .expect("array")
            .iter()
            .all(|d| d == 0.0)
    );
    let on = &r["differences"][1];
    for k in 0..3 {
        let limit = r["entries"][2]["map"]["lines"]["constant_speed"][k]["limit"]["ay"]
            .as_f64()
            .expect("limit");
        let base_limit = r["entries"][0]["map"]["lines"]["constant_speed"][k]["limit"]["ay"]
            .as_f64()
            .expect("limit");
        assert_eq!(on["limit_ay"][k].as_f64(), Some(limit));
        // (serde_json's float parsing may differ from the printed value in the last bit)
        let diff = on["limit_ay_diff"][k].as_f64().expect("diff");
        assert!((diff - (limit - base_limit)).abs() < 1e-12);
        // ρ/δ at the first non-zero grid δ (0.1° for the road preset)
        let rho = r["entries"][2]["map"]["lines"]["constant_speed"][k]["points"]["rho"][1]
            .as_f64()
            .expect("rho");
        let gain = on["curvature_gain"][k].as_f64().expect("gain");
        assert!((gain - rho / 0.1_f64.to_radians()).abs() < 1e-12);
    }
    assert!(
        on["limit_ay_diff"]
            .as_array()
            .expect("array")
            .iter()
            .any(|d| d.as_f64().is_some_and(|d| d.abs() > 0.01))
    );
    // The stability-loss steer and ã_y of each speed line, and the understeer gradient
    // at each ã_y level, are the entry's own MAP's, the differences the baseline's.
    for (d, entry) in [(same, 1), (on, 2)] {
        let lines = &r["entries"][entry]["map"]["lines"];
        let base_lines = &r["entries"][0]["map"]["lines"];
        for k in 0..3 {
            let loss = &lines["constant_speed"][k]["stability_loss"];
            let base_loss = &base_lines["constant_speed"][k]["stability_loss"];
            assert_eq!(d["stability_loss_delta_deg"][k], loss["delta_deg"]);
            assert_eq!(d["stability_loss_ay"][k], loss["ay"]);
            match (loss["ay"].as_f64(), base_loss["ay"].as_f64()) {
                (Some(a), Some(b)) => {
                    let diff = d["stability_loss_ay_diff"][k].as_f64().expect("diff");
                    assert!((diff - (a - b)).abs() < 1e-12);
                }
                _ => assert!(d["stability_loss_ay_diff"][k].is_null()),
            }
        }
        let levels = lines["constant_ay"].as_array().expect("levels");
        assert!(!levels.is_empty());
        assert_eq!(
            d["understeer_gradient"].as_array().map(Vec::len),
            Some(levels.len())
        );
        for (j, level) in levels.iter().enumerate() {
            let us = level["points"]["u"].as_array().expect("u");
            for (k, speed) in [9.0, 30.0, 54.0].iter().enumerate() {
                let at = us.iter().position(|u| u.as_f64() == Some(*speed));
                let expected =
                    at.map_or(Value::Null, |i| level["points"]["handling_ay"][i].clone());
                assert_eq!(
                    d["understeer_gradient"][j][k], expected,
                    "level {j} speed {speed}"
                );
            }
        }
    }
    assert!(
        same["understeer_gradient_diff"]
            .as_array()
            .expect("array")
            .iter()
            .flat_map(|l| l.as_array().expect("array"))
            .all(|d| d.is_null() || d == 0.0)
    );
    assert!(
        on["understeer_gradient_diff"][0]
            .as_array()
            .expect("array")
            .iter()
            .any(|d| d.as_f64().is_some_and(|d| d != 0.0))
    );
}

#[tokio::test]
async fn compare_reports_every_bad_field_with_its_entry() {
    let base = start(Config::default()).await;
    let body = json!({"entries": [{"preset": "formula", "label": ""},
        {"preset": "formula", "patch": {"mass": 1}, "longitudinal_acceleration": 9}],
        "speeds": [30, -5]});
    let response = post(&base, "/v1/compare", &body).await;
    assert_eq!(response.status().as_u16(), 422);
    let r: Value = response.json().await.expect("json");
    assert_eq!(r["error"]["code"], "invalid_input");
    let paths = error_paths(&r);
    for p in [
        "speeds[1]",
        "entries[0].label",
        "entries[1].longitudinal_acceleration",
        "entries[1].setup.mass",
    ] {
        assert!(paths.contains(&p), "{p} in {paths:?}");
    }
    // The first structural error, with its entry.
    let body = json!({"entries": [{"preset": "formula", "bad": 1}, {"preset": "gp2"}]});
    let r: Value = post(&base, "/v1/compare", &body)
        .await
        .json()
        .await
        .expect("json");
    assert_eq!(error_paths(&r), ["entries[0].bad"]);
    let one = post(
        &base,
        "/v1/compare",
        &json!({"entries": [{"preset": "formula"}]}),
    )
    .await;
    assert_eq!(one.status().as_u16(), 422);
}

#[tokio::test]
async fn compare_stream_counts_the_lines_of_every_entry() {
    let base = start(Config::default()).await;
    let body = json!({"entries": [{"preset": "formula"}, {"preset": "gp2"}], "speeds": [30, 50]});
    let text = post(&base, "/v1/compare/stream", &body)
        .await
        .text()
        .await
        .expect("body");
    let lines = lines(&text);
    let (last, progress) = lines.split_last().expect("lines");
    assert_eq!(progress.len(), 6);
    assert!(progress.iter().all(|p| p["progress"]["total"] == 6));
    assert_eq!(last["result"]["entries"][1]["label"], "B");
}

#[tokio::test]
async fn a_full_queue_answers_503_with_retry_after_while_healthz_answers() {
    let base = start(pool(1, 0, 60_000)).await;
    let running = tokio::spawn({
        let base = base.clone();
        async move { post(&base, "/v1/map", &heavy()).await.status().as_u16() }
    });
    until(&base, |h| h["in_flight"] == 1).await;
    let refused = post(&base, "/v1/map", &small()).await;
    assert_eq!(refused.status().as_u16(), 503);
    assert_eq!(refused.headers()["retry-after"], "1");
    let body: Value = refused.json().await.expect("json");
    assert_eq!(body["error"]["code"], "queue_full");
    // healthz never waits for the pool
    assert_eq!(health(&base).await["status"], "ok");
    running.abort();
    until(&base, |h| h["in_flight"] == 0).await;
}

#[tokio::test]
async fn a_queued_request_waits_for_its_slot() {
    let base = start(pool(1, 4, 60_000)).await;
    let first = tokio::spawn({
        let base = base.clone();
        async move { post(&base, "/v1/map", &small()).await.status().as_u16() }
    });
    let second = post(&base, "/v1/map", &small()).await.status().as_u16();
    assert_eq!((first.await.expect("joins"), second), (200, 200));
}

#[tokio::test]
async fn the_deadline_stops_the_work_with_503() {
    let base = start(pool(1, 0, 50)).await;
    let response = post(&base, "/v1/map", &heavy()).await;
    assert_eq!(response.status().as_u16(), 503);
    let body: Value = response.json().await.expect("json");
    assert_eq!(body["error"]["code"], "deadline_exceeded");
    assert!(
        body["error"]["message"]
            .as_str()
            .expect("message")
            .contains("50 ms")
    );
    let h = until(&base, |h| h["in_flight"] == 0).await;
    assert_eq!(h["cancelled_total"], 1);
    // and the stream says so in its last line
    let text = post(&base, "/v1/map/stream", &heavy())
        .await
        .text()
        .await
        .expect("body");
    let last = lines(&text).pop().expect("a line");
    assert_eq!(last["error"]["code"], "deadline_exceeded");
}

#[tokio::test]
async fn a_client_that_goes_away_cancels_its_computation() {
    let base = start(pool(1, 0, 60_000)).await;
    let client = reqwest::Client::builder()
        .timeout(Duration::from_millis(300))
        .build()
        .expect("client");
    let gone = client
        .post(format!("{base}/v1/map"))
        .json(&heavy())
        .send()
        .await;
    assert!(gone.is_err(), "the client gave up");
    let h = until(&base, |h| h["cancelled_total"] == 1 && h["in_flight"] == 0).await;
    assert_eq!(h["queued"], 0);
    // the pool is free again
    assert_eq!(
        post(&base, "/v1/map", &small()).await.status().as_u16(),
        200
    );
}

#[tokio::test]
async fn a_stream_reader_that_goes_away_cancels_its_computation() {
    let base = start(pool(1, 0, 60_000)).await;
    let mut response = post(&base, "/v1/map/stream", &heavy()).await;
    let first = response
        .chunk()
        .await
        .expect("a chunk")
        .expect("not the end");
    assert!(first.starts_with(b"{\"progress\""));
    drop(response);
    until(&base, |h| h["cancelled_total"] == 1 && h["in_flight"] == 0).await;
}

#[tokio::test]
async fn concurrent_requests_all_get_the_same_answer() {
    let base = start(pool(2, 8, 60_000)).await;
    let requests = (0..6).map(|_| {
        let base = base.clone();
        tokio::spawn(async move {
            let mut v: Value = post(&base, "/v1/map", &small())
                .await
                .json()
                .await
                .expect("json");
            v["stats"]["time_ms"] = json!(0);
            v
        })
    });
    let mut answers = Vec::new();
    for r in requests {
        answers.push(r.await.expect("joins"));
    }
    assert!(
        answers
            .iter()
            .all(|a| a == &answers[0] && a["lines"]["constant_speed"].is_array())
    );
}

#[tokio::test]
async fn shutdown_finishes_in_flight_requests_and_refuses_new_ones() {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().expect("address");
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(async move {
        axum::serve(listener, app(pool(2, 4, 60_000)).expect("pool"))
            .with_graceful_shutdown(async {
                let _ = stopped.await;
            })
            .await
    });
    let base = format!("http://{addr}");
    // about a second of work: long enough to be seen in flight
    let body = json!({"preset": "formula", "speeds": {"from": 20, "to": 80, "step": 0.25},
        "steer_deg": {"from": 0, "to": 15, "step": 0.01}});
    let in_flight = tokio::spawn({
        let base = base.clone();
        async move { post(&base, "/v1/map", &body).await.status().as_u16() }
    });
    until(&base, |h| h["in_flight"] == 1).await;
    stop.send(()).expect("server listening");
    assert_eq!(
        in_flight.await.expect("joins"),
        200,
        "the in-flight request completed"
    );
    server.await.expect("joins").expect("clean shutdown");
    assert!(
        reqwest::get(format!("{base}/healthz")).await.is_err(),
        "new connections are refused"
    );
}

#[tokio::test]
async fn responses_carry_request_ids_and_compress_when_asked() {
    let base = start(Config::default()).await;
    let client = reqwest::Client::new();
    let response = client
        .get(format!("{base}/healthz"))
        .header("x-request-id", "abc-123")
        .send()
        .await
        .expect("ok");
    assert_eq!(response.headers()["x-request-id"], "abc-123");
    let generated = client
        .get(format!("{base}/healthz"))
        .send()
        .await
        .expect("ok");
    assert_eq!(generated.headers()["x-request-id"].len(), 36, "a UUID");
    let compressed = client
        .post(format!("{base}/v1/map"))
        .header("accept-encoding", "gzip")
        .json(&small())
        .send()
        .await
        .expect("ok");
    assert_eq!(compressed.headers()["content-encoding"], "gzip");
    assert!(
        compressed
            .headers()
            .get("access-control-allow-origin")
            .is_none(),
        "CORS is off by default"
    );
}

#[tokio::test]
async fn cors_allows_only_the_configured_origins() {
    let base = start(Config {
        cors_origins: vec!["http://pit.example".into()],
        ..Config::default()
    })
    .await;
    let client = reqwest::Client::new();
    let allowed = client
        .get(format!("{base}/healthz"))
        .header("origin", "http://pit.example")
        .send()
        .await
        .expect("ok");
    assert_eq!(
        allowed.headers()["access-control-allow-origin"],
        "http://pit.example"
    );
    let other = client
        .get(format!("{base}/healthz"))
        .header("origin", "http://elsewhere.example")
        .send()
        .await
        .expect("ok");
    assert!(other.headers().get("access-control-allow-origin").is_none());
}

#[tokio::test]
async fn the_openapi_document_is_served_and_matches_the_repository_copy() {
    let base = start(Config::default()).await;
    let response = reqwest::get(format!("{base}/openapi.yaml"))
        .await
        .expect("ok");
    assert_eq!(response.status().as_u16(), 200);
    assert_eq!(response.headers()["content-type"], "application/yaml");
    let text = response.text().await.expect("body");
    assert_eq!(text, include_str!("../../openapi.yaml"));
    assert!(text.starts_with("openapi: 3.1"));
}

#[tokio::test]
async fn grid_and_other_field_errors_are_reported_together() {
    let base = start(Config::default()).await;
    let body = json!({"preset": "formula", "speeds": [30, -50], "steer_deg": {"from": 0, "to": 90, "step": 1},
        "longitudinal_acceleration": 9, "ay_levels": [0]});
    let response = post(&base, "/v1/map", &body).await;
    assert_eq!(response.status().as_u16(), 422);
    let r: Value = response.json().await.expect("json");
    let paths = error_paths(&r);
    for p in [
        "speeds[1]",
        "steer_deg.to",
        "longitudinal_acceleration",
        "ay_levels[0]",
    ] {
        assert!(paths.contains(&p), "{p} in {paths:?}");
    }
}

#[tokio::test]
async fn solve_at_a_lateral_acceleration() {
    let base = start(Config::default()).await;
    let r = post(
        &base,
        "/v1/solve",
        &json!({"preset": "formula", "u": 40, "ay": 20}),
    )
    .await;
    assert_eq!(r.status().as_u16(), 200);
    let p: Value = r.json().await.expect("json");
    assert!((p["ay"].as_f64().expect("ay") - 20.0).abs() < 1e-8, "{p}");
    assert!(p["wheels"]["rr"]["z"].is_number());
}
