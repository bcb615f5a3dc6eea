//! The cache of MAP answers naming saved versions (issue 13 item 7): a repeated
//! request is a `hit` with the same bytes, anything else that changes the answer a
//! `miss`; `name` (the latest) is resolved before the cache; access and the versions'
//! existence are checked before it (410, 401 even when the answer is kept); a budget
//! of 0 disables it and a small one evicts. On SQLite always, and on PostgreSQL when
//! `GRIPMAP_TEST_DATABASE_URL` names a server.

use gripmap::api::Config;
use gripmap::library::{Library, Location, Role, SetupName};
use reqwest::header::HeaderMap;
use reqwest::{Method, StatusCode};
use serde_json::{Value, json};

use super::library::{Server, call, code, etag, serve_with};
use super::saved::{grid, with};

/// The same number of points at other speeds: an answer of about the same size.
fn other_grid() -> Value {
    json!({"speeds": [25, 45], "steer_deg": {"from": 0, "to": 3, "step": 0.5},
           "steer_lines_deg": [1], "ay_levels": [5]})
}

/// A server with a fresh SQLite library and a MAP cache of `budget` bytes.
async fn start(budget: u64, loopback: bool) -> Server {
    let dir = tempfile::tempdir().expect("temp dir");
    let library = Library::open(&Location::Sqlite(dir.path().join("lib.sqlite3")))
        .await
        .expect("opens");
    serve_with(config(budget), library, dir, loopback, false).await
}

fn config(budget: u64) -> Config {
    Config {
        map_cache_bytes: budget,
        ..Config::default()
    }
}

/// A server on a new database of `GRIPMAP_TEST_DATABASE_URL`'s server, or `None`.
async fn postgres(budget: u64) -> Option<Server> {
    let library = crate::support_postgres::library().await?;
    let dir = tempfile::tempdir().expect("temp dir");
    Some(serve_with(config(budget), library, dir, true, false).await)
}

/// What a POST answered: status, the cache header (`""` when absent), the body's
/// bytes.
struct Answer {
    status: StatusCode,
    cache: String,
    bytes: Vec<u8>,
}

impl Answer {
    fn json(&self) -> Value {
        serde_json::from_slice(&self.bytes).expect("JSON")
    }

    /// The answer without the computation's time (`stats.time_ms`), which differs from
    /// one computation to the next.
    fn timeless(&self) -> Value {
        let mut answer = self.json();
        if let Some(stats) = answer.get_mut("stats").and_then(Value::as_object_mut) {
            stats.remove("time_ms");
        }
        answer
    }
}

/// POSTs `body` (text, sent as it is) to `path`, with `token` as a bearer token.
async fn post_text(s: &Server, path: &str, body: String, token: Option<&str>) -> Answer {
    post_to(&s.base, path, body, token).await
}

/// [`post_text`] to the server at `base` (for tasks that cannot borrow the server).
async fn post_to(base: &str, path: &str, body: String, token: Option<&str>) -> Answer {
    let mut request = reqwest::Client::new()
        .post(format!("{base}{path}"))
        .header("content-type", "application/json")
        .body(body);
    if let Some(token) = token {
        request = request.bearer_auth(token);
    }
    let response = request.send().await.expect("request");
    let status = response.status();
    let cache = cache_header(response.headers());
    let bytes = response.bytes().await.expect("body").to_vec();
    Answer {
        status,
        cache,
        bytes,
    }
}

fn cache_header(headers: &HeaderMap) -> String {
    headers
        .get("x-gripmap-cache")
        .map(|v| v.to_str().unwrap().to_owned())
        .unwrap_or_default()
}

async fn post(s: &Server, path: &str, body: &Value) -> Answer {
    post_text(s, path, body.to_string(), None).await
}

/// Saves `car` (the formula preset, then a stiffer rear for each further call);
/// the new version's ETag.
async fn save(s: &Server, token: Option<&str>, if_match: Option<&str>, rear: f64) -> String {
    let headers: Vec<(&str, &str)> = if_match.map(|e| ("if-match", e)).into_iter().collect();
    let body = json!({"preset": "formula", "patch": {"rear": {"roll_stiffness": rear}}});
    let (status, headers, answer) = call(
        s,
        Method::PUT,
        "/v1/setups/car",
        Some(&body),
        token,
        &headers,
    )
    .await;
    assert_eq!(status, StatusCode::CREATED, "{answer}");
    etag(&headers)
}

/// Checks that `answer` is a 200 whose cache header is `cache`.
#[track_caller]
fn expect(answer: &Answer, cache: &str) {
    assert_eq!(
        (answer.status, answer.cache.as_str()),
        (StatusCode::OK, cache),
        "{}",
        String::from_utf8_lossy(&answer.bytes[..answer.bytes.len().min(300)])
    );
}

async fn repeated_requests(s: &Server) {
    save(s, None, None, 90_000.0).await;
    let body = with(grid(), json!({"saved": "car@1"}));
    let first = post(s, "/v1/map", &body).await;
    expect(&first, "miss");
    let again = post(s, "/v1/map", &body).await;
    expect(&again, "hit");
    assert!(again.bytes == first.bytes, "a hit is the miss's bytes");
    assert_eq!(first.json()["provenance"]["saved"]["version"], 1);
    // The same body written otherwise (members reordered, white space, the address
    // in another case): the same answer, kept.
    let respelled = r#"{ "ay_levels": [5], "steer_lines_deg": [1], "saved": "CAR@1",
        "steer_deg": {"step": 0.5, "to": 3, "from": 0}, "speeds": [20, 40] }"#;
    let respelled = post_text(s, "/v1/map", respelled.to_owned(), None).await;
    expect(&respelled, "hit");
    assert!(respelled.bytes == first.bytes);
    // Another grid, an option, a patch: each its own answer.
    for other in [
        with(other_grid(), json!({"saved": "car@1"})),
        with(
            grid(),
            json!({"saved": "car@1", "longitudinal_acceleration": 0.5}),
        ),
        with(grid(), json!({"saved": "car@1", "patch": {"mass": 700}})),
    ] {
        let answer = post(s, "/v1/map", &other).await;
        expect(&answer, "miss");
        assert!(answer.bytes != first.bytes, "{other}");
        expect(&post(s, "/v1/map", &other).await, "hit");
    }
    // A body naming no saved version is never kept.
    let preset = with(grid(), json!({"preset": "formula"}));
    expect(&post(s, "/v1/map", &preset).await, "miss");
    expect(&post(s, "/v1/map", &preset).await, "miss");
    // Identical misses at once may all compute; every one gets the same answer.
    let concurrent = with(grid(), json!({"saved": "car@1", "ay_levels": [4, 6]}));
    let answers = at_once(s, &concurrent, 4).await;
    for answer in &answers {
        assert_eq!(answer.status, StatusCode::OK);
        assert!(answer.timeless() == answers[0].timeless());
    }
    expect(&post(s, "/v1/map", &concurrent).await, "hit");

    // A comparison naming saved versions is kept too, and is not a MAP's answer.
    save(s, None, Some(&etag_of(s, 1).await), 120_000.0).await;
    let compare = with(
        grid(),
        json!({"entries": [{"saved": "car@1"}, {"label": "stiff", "saved": "car@2"}]}),
    );
    let first = post(s, "/v1/compare", &compare).await;
    expect(&first, "miss");
    let again = post(s, "/v1/compare", &compare).await;
    expect(&again, "hit");
    assert!(again.bytes == first.bytes);
    let entries = &again.json()["entries"];
    assert_eq!(entries[0]["map"]["provenance"]["saved"]["version"], 1);
    assert_eq!(entries[1]["map"]["provenance"]["saved"]["version"], 2);
    // The versions swapped between the entries: another comparison.
    let swapped = with(
        grid(),
        json!({"entries": [{"saved": "car@2"}, {"label": "stiff", "saved": "car@1"}]}),
    );
    expect(&post(s, "/v1/compare", &swapped).await, "miss");
    // A saved entry beside a preset is kept; the preset alone is not.
    let mixed = with(
        grid(),
        json!({"entries": [{"preset": "gp2"}, {"saved": "car@1"}]}),
    );
    expect(&post(s, "/v1/compare", &mixed).await, "miss");
    expect(&post(s, "/v1/compare", &mixed).await, "hit");
    // Streams are not cached (and say nothing of it).
    let stream = post(s, "/v1/map/stream", &body).await;
    assert_eq!((stream.status, stream.cache.as_str()), (StatusCode::OK, ""));
}

/// `n` copies of `body` POSTed to `/v1/map` at once.
async fn at_once(s: &Server, body: &Value, n: usize) -> Vec<Answer> {
    let mut tasks = tokio::task::JoinSet::new();
    for _ in 0..n {
        let (base, text) = (s.base.clone(), body.to_string());
        tasks.spawn(async move { post_to(&base, "/v1/map", text, None).await });
    }
    tasks.join_all().await
}

/// The ETag of `car@version`.
async fn etag_of(s: &Server, version: i64) -> String {
    let path = format!("/v1/setups/car/versions/{version}");
    let (_, headers, _) = call(s, Method::GET, &path, None, None, &[]).await;
    etag(&headers)
}

#[tokio::test]
async fn a_repeated_request_is_answered_from_the_cache_with_the_same_bytes() {
    repeated_requests(&start(64 << 20, true).await).await;
    if let Some(s) = postgres(64 << 20).await {
        repeated_requests(&s).await;
    }
}

async fn latest_and_deleted(s: &Server) {
    let etag1 = save(s, None, None, 90_000.0).await;
    let latest = with(grid(), json!({"saved": "car"}));
    let v1 = post(s, "/v1/map", &latest).await;
    expect(&v1, "miss");
    expect(&post(s, "/v1/map", &latest).await, "hit");
    // A new version: `car` now resolves to it, so its answer is computed, and names it.
    let etag2 = save(s, None, Some(&etag1), 120_000.0).await;
    let v2 = post(s, "/v1/map", &latest).await;
    expect(&v2, "miss");
    assert_eq!(
        v2.json()["provenance"]["saved"],
        json!({"name": "car", "version": 2, "etag": etag2})
    );
    assert_ne!(v2.json()["lines"], v1.json()["lines"]);
    expect(&post(s, "/v1/map", &latest).await, "hit");
    // `car@1` is the answer `car` had while 1 was the latest, to the byte.
    let pinned = post(s, "/v1/map", &with(grid(), json!({"saved": "car@1"}))).await;
    expect(&pinned, "hit");
    assert!(pinned.bytes == v1.bytes);
    assert_eq!(
        pinned.json()["provenance"]["saved"],
        json!({"name": "car", "version": 1, "etag": etag1})
    );

    // Deleted: 410 though the answer is kept, on the map and in a comparison; once
    // restored, the kept answer again.
    let car = SetupName::new("car").unwrap();
    s.library.delete(&car, "test").await.unwrap();
    let compare = with(
        grid(),
        json!({"entries": [{"saved": "car@1"}, {"preset": "gp2"}]}),
    );
    let gone = post(s, "/v1/map", &latest).await;
    assert_eq!(
        (gone.status, code(&gone.json()), gone.cache.as_str()),
        (StatusCode::GONE, "setup_gone", "")
    );
    let gone = post(s, "/v1/compare", &compare).await;
    assert_eq!(gone.status, StatusCode::GONE);
    s.library.restore(&car).await.unwrap();
    let back = post(s, "/v1/map", &latest).await;
    expect(&back, "hit");
    assert!(back.bytes == v2.bytes);
    // A version that does not exist is a 404 however much is kept.
    let missing = post(s, "/v1/map", &with(grid(), json!({"saved": "car@3"}))).await;
    assert_eq!(missing.status, StatusCode::NOT_FOUND);
}

#[tokio::test]
async fn the_latest_is_resolved_before_the_cache_and_a_deleted_set_up_is_gone() {
    latest_and_deleted(&start(64 << 20, true).await).await;
    if let Some(s) = postgres(64 << 20).await {
        latest_and_deleted(&s).await;
    }
}

#[tokio::test]
async fn a_kept_answer_still_needs_a_token() {
    let s = start(64 << 20, false).await;
    let write = s.library.add_token("writer", Role::Write).await.unwrap();
    let read = s.library.add_token("reader", Role::Read).await.unwrap();
    save(&s, Some(&write), None, 90_000.0).await;
    let body = with(grid(), json!({"saved": "car@1"})).to_string();
    expect(
        &post_text(&s, "/v1/map", body.clone(), Some(&read)).await,
        "miss",
    );
    let kept = post_text(&s, "/v1/map", body.clone(), Some(&read)).await;
    expect(&kept, "hit");
    for token in [None, Some("gm_not_a_token")] {
        let refused = post_text(&s, "/v1/map", body.clone(), token).await;
        assert_eq!(
            (
                refused.status,
                code(&refused.json()),
                refused.cache.as_str()
            ),
            (StatusCode::UNAUTHORIZED, "unauthorized", ""),
            "{token:?}"
        );
    }
    // Another token of any role gets the kept answer; a revoked one nothing.
    expect(
        &post_text(&s, "/v1/map", body.clone(), Some(&write)).await,
        "hit",
    );
    s.library.revoke_token("reader").await.unwrap();
    let revoked = post_text(&s, "/v1/map", body, Some(&read)).await;
    assert_eq!(revoked.status, StatusCode::UNAUTHORIZED);
}

#[tokio::test]
async fn a_budget_of_zero_never_hits() {
    let s = start(0, true).await;
    save(&s, None, None, 90_000.0).await;
    let body = with(grid(), json!({"saved": "car@1"}));
    let first = post(&s, "/v1/map", &body).await;
    for _ in 0..3 {
        let answer = post(&s, "/v1/map", &body).await;
        expect(&answer, "miss");
        // Computed again (another `stats.time_ms`), to the same answer.
        assert!(answer.timeless() == first.timeless());
    }
    let compare = with(
        grid(),
        json!({"entries": [{"saved": "car@1"}, {"preset": "gp2"}]}),
    );
    for _ in 0..2 {
        expect(&post(&s, "/v1/compare", &compare).await, "miss");
    }
}

#[tokio::test]
async fn a_small_budget_evicts_and_an_answer_beyond_it_is_not_kept() {
    // The answers' sizes, from a server that keeps nothing.
    let probe = start(0, true).await;
    save(&probe, None, None, 90_000.0).await;
    let a = with(grid(), json!({"saved": "car@1"}));
    let b = with(other_grid(), json!({"saved": "car@1"}));
    let size_a = post(&probe, "/v1/map", &a).await.bytes.len() as u64;
    let size_b = post(&probe, "/v1/map", &b).await.bytes.len() as u64;
    let larger = size_a.max(size_b);
    assert!(size_a + size_b > larger * 3 / 2, "{size_a} {size_b}");

    // Room for one answer and a half: each is kept, the two are not.
    let s = start(larger * 3 / 2, true).await;
    save(&s, None, None, 90_000.0).await;
    expect(&post(&s, "/v1/map", &a).await, "miss");
    expect(&post(&s, "/v1/map", &a).await, "hit");
    expect(&post(&s, "/v1/map", &b).await, "miss");
    expect(&post(&s, "/v1/map", &b).await, "hit");
    expect(&post(&s, "/v1/map", &a).await, "miss");
    expect(&post(&s, "/v1/map", &a).await, "hit");

    // Room for less than one answer: computed every time, never kept.
    let s = start(larger / 2, true).await;
    save(&s, None, None, 90_000.0).await;
    for _ in 0..3 {
        expect(&post(&s, "/v1/map", &a).await, "miss");
    }
}
