//! `{"saved": "name@3"}` in place of a set-up on the compute routes (issue 13 item 3):
//! a saved version computes exactly as its set-up posted inline, the answer's
//! provenance names the version, `name` alone is the latest; the library's refusals
//! (404, 410, 422 naming the member) and its access rules (item 4) apply. On SQLite
//! always, and on PostgreSQL when `GRIPMAP_TEST_DATABASE_URL` names a server.

use gripmap::library::{Role, SetupName};
use reqwest::{Method, StatusCode};
use serde_json::{Value, json};

use super::library::{Server, call, code, etag, serve, start};

/// A small grid, so that a debug build computes a MAP quickly.
pub(super) fn grid() -> Value {
    json!({"speeds": [20, 40], "steer_deg": {"from": 0, "to": 3, "step": 0.5},
           "steer_lines_deg": [1], "ay_levels": [5]})
}

/// `base` with the members of `extra`.
pub(super) fn with(base: Value, extra: Value) -> Value {
    let mut base = base;
    if let (Some(b), Value::Object(e)) = (base.as_object_mut(), extra) {
        b.extend(e);
    }
    base
}

async fn post(s: &Server, path: &str, body: &Value, token: Option<&str>) -> (StatusCode, Value) {
    let (status, _, answer) = call(s, Method::POST, path, Some(body), token, &[]).await;
    (status, answer)
}

/// The answer without `provenance.saved` (what a posted set-up's answer has).
fn without_saved(mut answer: Value) -> Value {
    if let Some(p) = answer.get_mut("provenance").and_then(Value::as_object_mut) {
        p.remove("saved");
    }
    answer
}

/// Saves `car` v1 (the formula preset) and v2 (a stiffer rear); their ETags.
async fn save_two_versions(s: &Server, token: Option<&str>) -> (String, String) {
    let (status, h1, v1) = call(
        s,
        Method::PUT,
        "/v1/setups/car",
        Some(&json!({"preset": "formula"})),
        token,
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{v1}");
    let etag1 = etag(&h1);
    let (status, h2, v2) = call(
        s,
        Method::PUT,
        "/v1/setups/car",
        Some(&json!({"preset": "formula", "patch": {"rear": {"roll_stiffness": 120000}}})),
        token,
        &[("if-match", etag1.as_str())],
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{v2}");
    (etag1, etag(&h2))
}

async fn maps_of_saved_versions(s: &Server) {
    let (etag1, etag2) = save_two_versions(s, None).await;
    let (_, _, stored1) = call(s, Method::GET, "/v1/setups/car/versions/1", None, None, &[]).await;

    // A saved version's MAP is the MAP of its set-up posted inline, to the bit.
    let (status, saved) = post(s, "/v1/map", &with(grid(), json!({"saved": "car@1"})), None).await;
    assert_eq!(status, StatusCode::OK, "{saved}");
    let (status, inline) = post(
        s,
        "/v1/map",
        &with(grid(), json!({"setup": stored1["setup"]})),
        None,
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{inline}");
    assert_eq!(
        serde_json::to_string(&saved["lines"]).unwrap(),
        serde_json::to_string(&inline["lines"]).unwrap()
    );
    assert_eq!(
        saved["provenance"]["saved"],
        json!({"name": "car", "version": 1, "etag": etag1})
    );
    assert!(
        inline["provenance"].get("saved").is_none(),
        "{}",
        inline["provenance"]
    );
    assert_eq!(
        without_saved(saved.clone())["provenance"],
        inline["provenance"]
    );

    // `name` alone is the latest; version 1 differs from it after the change.
    let (status, latest) = post(s, "/v1/map", &with(grid(), json!({"saved": "CAR"})), None).await;
    assert_eq!(status, StatusCode::OK, "{latest}");
    assert_eq!(
        latest["provenance"]["saved"],
        json!({"name": "car", "version": 2, "etag": etag2})
    );
    assert_ne!(latest["lines"], saved["lines"]);
    // A patch on a saved version works as on a preset: v1 patched is v2.
    let patched = with(
        grid(),
        json!({"saved": "car@1", "patch": {"rear": {"roll_stiffness": 120000}}}),
    );
    let (status, patched) = post(s, "/v1/map", &patched, None).await;
    assert_eq!(status, StatusCode::OK, "{patched}");
    assert_eq!(patched["lines"], latest["lines"]);
    assert_eq!(patched["provenance"]["saved"]["version"], 1);

    // A comparison of two saved versions, each entry's provenance naming its own.
    let compare = with(
        grid(),
        json!({"entries": [{"saved": "car@1"}, {"label": "stiff", "saved": "car@2"}]}),
    );
    let (status, compared) = post(s, "/v1/compare", &compare, None).await;
    assert_eq!(status, StatusCode::OK, "{compared}");
    assert_eq!(
        compared["entries"][0]["map"]["provenance"]["saved"]["version"],
        1
    );
    assert_eq!(
        compared["entries"][1]["map"]["provenance"]["saved"]["version"],
        2
    );
    assert_eq!(compared["entries"][0]["map"]["lines"], saved["lines"]);
    assert_eq!(compared["entries"][1]["map"]["lines"], latest["lines"]);

    // A PUT may copy a saved version.
    let (status, _, copy) = call(
        s,
        Method::PUT,
        "/v1/setups/copy",
        Some(&json!({"saved": "car@1", "note": "from car@1"})),
        None,
        &[],
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{copy}");
    let (_, _, copied) = call(s, Method::GET, "/v1/setups/copy", None, None, &[]).await;
    assert_eq!(copied["setup"], stored1["setup"]);
}

#[tokio::test]
async fn a_saved_version_computes_as_its_set_up_posted_inline() {
    maps_of_saved_versions(&start(true, false).await).await;
    if let Some(s) = postgres_server().await {
        maps_of_saved_versions(&s).await;
    }
}

/// Every other route that takes a car: the answer names the version and is the
/// answer to the same set-up posted inline; streams name it in their result line.
#[tokio::test]
async fn every_compute_route_takes_a_saved_set_up() {
    let s = start(true, false).await;
    save_two_versions(&s, None).await;
    let (_, _, stored) = call(&s, Method::GET, "/v1/setups/car", None, None, &[]).await;
    let setup = stored["setup"].clone();
    let beta = json!({"from": -2, "to": 2, "step": 1});
    let routes: Vec<(&str, Value)> = vec![
        ("/v1/solve", json!({"u": 30, "delta_deg": 1})),
        ("/v1/setup/analyze", json!({"speeds": [30]})),
        (
            "/v1/ymd",
            json!({"u": 30, "beta_deg": beta, "steer_deg": beta}),
        ),
        (
            "/v1/sweep",
            json!({"speeds": [30], "fields": [{"path": "mass", "values": [600, 650]}]}),
        ),
        (
            "/v1/sensitivity",
            json!({"speeds": [30], "fields": ["mass"]}),
        ),
        (
            "/v1/simulate",
            json!({"initial": {"u": 30}, "manoeuvre": {"type": "step_steer", "delta_deg": 0.5,
                   "at_s": 0.1, "rise_s": 0.1}, "duration_s": 0.3, "output_step_s": 0.1}),
        ),
        (
            "/v1/frequency-response",
            json!({"u": 30, "frequencies_hz": {"from": 0.5, "to": 2, "points": 3}}),
        ),
    ];
    for (path, body) in routes {
        let (status, saved) =
            post(&s, path, &with(body.clone(), json!({"saved": "car"})), None).await;
        assert_eq!(status, StatusCode::OK, "{path}: {saved}");
        assert_eq!(
            saved["provenance"]["saved"]["version"], 2,
            "{path}: {saved}"
        );
        let (status, inline) = post(&s, path, &with(body, json!({"setup": setup})), None).await;
        assert_eq!(status, StatusCode::OK, "{path}: {inline}");
        // The answers differ only by the provenance (and a sweep's, sensitivity's or
        // simulation's time).
        let mut saved = without_saved(saved);
        let mut inline = inline;
        for answer in [&mut saved, &mut inline] {
            if answer["provenance"] == json!({}) {
                answer.as_object_mut().unwrap().remove("provenance");
            }
            if let Some(stats) = answer.get_mut("stats").and_then(Value::as_object_mut) {
                stats.remove("time_ms");
            }
        }
        assert_eq!(saved, inline, "{path}");
    }
    let grid = grid();
    let beta = json!({"from": -2, "to": 2, "step": 1});
    let streams = [
        (
            "/v1/map/stream",
            with(grid.clone(), json!({"saved": "car@1"})),
        ),
        (
            "/v1/compare/stream",
            with(
                grid,
                json!({"entries": [{"saved": "car@1"}, {"saved": "car"}]}),
            ),
        ),
        (
            "/v1/ymd/stream",
            json!({"saved": "car@1", "u": 30, "beta_deg": beta, "steer_deg": beta}),
        ),
        (
            "/v1/sweep/stream",
            json!({"saved": "car@1", "speeds": [30], "fields": [{"path": "mass", "values": [600]}]}),
        ),
    ];
    for (path, body) in streams {
        let response = reqwest::Client::new()
            .post(format!("{}{path}", s.base))
            .json(&body)
            .send()
            .await
            .unwrap();
        assert_eq!(response.status(), StatusCode::OK, "{path}");
        let text = response.text().await.unwrap();
        let last: Value = serde_json::from_str(text.lines().last().unwrap()).unwrap();
        let result = &last["result"];
        let provenance = match path {
            "/v1/compare/stream" => &result["entries"][1]["map"]["provenance"],
            _ => &result["provenance"],
        };
        let version = if path == "/v1/compare/stream" { 2 } else { 1 };
        assert_eq!(provenance["saved"]["version"], version, "{path}: {last}");
    }
    // A posted set-up's answer has no provenance where it had none.
    let (_, solved) = post(
        &s,
        "/v1/solve",
        &json!({"preset": "formula", "u": 30, "delta_deg": 1}),
        None,
    )
    .await;
    assert!(solved.get("provenance").is_none(), "{solved}");
}

#[tokio::test]
async fn unknown_deleted_and_malformed_saved_set_ups_are_refused_by_name() {
    let s = start(true, false).await;
    save_two_versions(&s, None).await;
    let cases: Vec<(Value, StatusCode, &str, &str)> = vec![
        (
            json!({"saved": "car@99"}),
            StatusCode::NOT_FOUND,
            "version_not_found",
            "saved",
        ),
        (
            json!({"saved": "nothing"}),
            StatusCode::NOT_FOUND,
            "setup_not_found",
            "saved",
        ),
        (
            json!({"saved": "bad@0"}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "saved",
        ),
        (
            json!({"saved": "a/b"}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "saved",
        ),
        (
            json!({"saved": 3}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "saved",
        ),
        (
            json!({"saved": "car", "preset": "formula"}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "saved",
        ),
        (
            json!({"saved": "car", "setup": gripmap::setup::preset("formula").unwrap().setup}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "saved",
        ),
        (
            json!({"saved": "car", "patch": {"mass": -1}}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "setup.mass",
        ),
        (
            json!({"entries": [{"preset": "formula"}, {"saved": "car@9"}]}),
            StatusCode::NOT_FOUND,
            "version_not_found",
            "entries[1].saved",
        ),
        (
            json!({"entries": [{"preset": "formula"}, {"saved": "car@x"}]}),
            StatusCode::UNPROCESSABLE_ENTITY,
            "invalid_input",
            "entries[1].saved",
        ),
    ];
    for (body, status, error, path) in cases {
        let route = if body.get("entries").is_some() {
            "/v1/compare"
        } else {
            "/v1/map"
        };
        let (got, answer) = post(&s, route, &with(grid(), body.clone()), None).await;
        assert_eq!((got, code(&answer)), (status, error), "{body}: {answer}");
        assert_eq!(
            answer["error"]["fields"][0]["path"], path,
            "{body}: {answer}"
        );
        if status == StatusCode::NOT_FOUND {
            let address = body
                .get("saved")
                .or(body["entries"][1].get("saved"))
                .unwrap();
            assert!(
                answer["error"]["message"]
                    .as_str()
                    .unwrap()
                    .contains(address.as_str().unwrap()),
                "{answer}"
            );
        }
    }
    // Written with a `\u` escape in the text, the member is found all the same.
    let escaped = r#"{"\u0073aved": "car@99", "speeds": [20]}"#;
    let response = reqwest::Client::new()
        .post(format!("{}/v1/map", s.base))
        .header("content-type", "application/json")
        .body(escaped)
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), StatusCode::NOT_FOUND);
    // Deleted: 410, until restored.
    let car = SetupName::new("car").unwrap();
    s.library.delete(&car, "t").await.unwrap();
    let (status, answer) = post(
        &s,
        "/v1/solve",
        &json!({"saved": "car@1", "u": 30, "delta_deg": 1}),
        None,
    )
    .await;
    assert_eq!(
        (status, code(&answer)),
        (StatusCode::GONE, "setup_gone"),
        "{answer}"
    );
    s.library.restore(&car).await.unwrap();
    let (status, _) = post(
        &s,
        "/v1/solve",
        &json!({"saved": "car@1", "u": 30, "delta_deg": 1}),
        None,
    )
    .await;
    assert_eq!(status, StatusCode::OK);
}

/// Item 4 on compute: with tokens, naming a saved set-up needs a live token of role
/// `read` or more (the lowest role, so no live token has too little: each passes);
/// without, 401, as with a revoked one. Other compute requests stay open. Without
/// tokens off loopback, `saved` is `library_locked` while compute works.
#[tokio::test]
async fn a_saved_set_up_needs_a_token_once_the_library_has_one() {
    let s = start(false, false).await;
    let admin = s.library.add_token("boss", Role::Admin).await.unwrap();
    let read = s.library.add_token("reader", Role::Read).await.unwrap();
    let write = s.library.add_token("writer", Role::Write).await.unwrap();
    save_two_versions(&s, Some(&write)).await;
    let body = json!({"saved": "car", "u": 30, "delta_deg": 1});
    for (token, expected) in [
        (None, StatusCode::UNAUTHORIZED),
        (Some(&read), StatusCode::OK),
        (Some(&write), StatusCode::OK),
        (Some(&admin), StatusCode::OK),
    ] {
        let (status, headers, answer) = call(
            &s,
            Method::POST,
            "/v1/solve",
            Some(&body),
            token.map(String::as_str),
            &[],
        )
        .await;
        assert_eq!(status, expected, "{token:?}: {answer}");
        if status == StatusCode::UNAUTHORIZED {
            assert_eq!(headers.get("www-authenticate").unwrap(), "Bearer");
            assert_eq!(code(&answer), "unauthorized");
        }
    }
    let (status, answer) = post(&s, "/v1/solve", &body, Some("gm_not_a_token")).await;
    assert_eq!(
        (status, code(&answer)),
        (StatusCode::UNAUTHORIZED, "unauthorized")
    );
    // Compute without `saved` stays open.
    let open = json!({"preset": "formula", "u": 30, "delta_deg": 1});
    let (status, _) = post(&s, "/v1/solve", &open, None).await;
    assert_eq!(status, StatusCode::OK);
    // A revoked token stops at once.
    s.library.revoke_token("reader").await.unwrap();
    let (status, _) = post(&s, "/v1/solve", &body, Some(&read)).await;
    assert_eq!(status, StatusCode::UNAUTHORIZED);

    let locked = start(false, false).await;
    let (status, answer) = post(&locked, "/v1/solve", &body, None).await;
    assert_eq!(
        (status, code(&answer)),
        (StatusCode::FORBIDDEN, "library_locked")
    );
    let (status, _) = post(&locked, "/v1/solve", &open, None).await;
    assert_eq!(status, StatusCode::OK);
}

#[tokio::test]
async fn without_a_library_a_saved_set_up_is_unavailable() {
    let base = super::util::start(gripmap::api::Config::default()).await;
    let (status, answer) = super::util::post_json(
        &base,
        "/v1/solve",
        &json!({"saved": "car", "u": 30, "delta_deg": 1}),
    )
    .await;
    assert_eq!(
        (status, code(&answer)),
        (503, "library_unavailable"),
        "{answer}"
    );
    // A body that only mentions the word is computed as before.
    let (status, answer) = super::util::post_json(
        &base,
        "/v1/compare",
        &with(
            grid(),
            json!({"entries": [{"label": "saved", "preset": "formula"}, {"preset": "gp2"}]}),
        ),
    )
    .await;
    assert_eq!(status, 200, "{answer}");
}

/// A server whose library is a new database on `GRIPMAP_TEST_DATABASE_URL`'s server,
/// or `None` (with a message) when it names none.
async fn postgres_server() -> Option<Server> {
    let library = crate::support_postgres::library().await?;
    Some(serve(library, tempfile::tempdir().expect("temp dir"), true, false).await)
}
