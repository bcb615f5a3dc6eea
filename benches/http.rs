//! The full HTTP round trip of a MAP: request, solve, JSON encoding, transfer and
//! reading the whole body, against the real service on loopback; and the same for a
//! saved version of the set-up library, computed (the cache off) and answered from
//! the MAP cache.
//!
//! Run with `cargo bench --bench http`.

use std::net::SocketAddr;

use criterion::{Criterion, criterion_group, criterion_main};
use gripmap::api::access::LibraryService;
use gripmap::api::{Config, app, app_with_library};
use gripmap::library::{Library, Location};
use serde_json::json;

fn round_trip(c: &mut Criterion) {
    let runtime = runtime();
    let base = runtime.block_on(serve(app(Config::default()).expect("pool")));
    let client = reqwest::Client::new();
    let mut group = c.benchmark_group("http_map");
    group.sample_size(20);
    let bodies = [
        // the formula preset's default grid: 20–80 m/s step 2, δ 0–15° step 0.05°
        ("formula_default_grid", json!({"preset": "formula"})),
        // the solver issue's reference grid: δ 0–12°
        (
            "formula_reference_grid",
            json!({"preset": "formula", "steer_deg": {"from": 0, "to": 12, "step": 0.05}}),
        ),
    ];
    for (name, body) in bodies {
        let body = body.to_string();
        group.bench_function(name, |b| {
            b.iter(|| post_map(&runtime, &client, &base, &body))
        });
    }
    group.finish();
}

/// The benchmarks' runtime: the server's tasks and the client's.
fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .expect("runtime")
}

/// `POST {base}/v1/map` with the JSON `body`, read to its end: the answer's
/// `X-Gripmap-Cache` and its length, bytes. Panics unless it is a success.
fn post_map(
    runtime: &tokio::runtime::Runtime,
    client: &reqwest::Client,
    base: &str,
    body: &str,
) -> (Option<reqwest::header::HeaderValue>, usize) {
    runtime.block_on(async {
        let response = client
            .post(format!("{base}/v1/map"))
            .header("content-type", "application/json")
            .body(body.to_owned())
            .send()
            .await
            .expect("request");
        assert!(response.status().is_success());
        let cache = response.headers().get("x-gripmap-cache").cloned();
        (cache, response.bytes().await.expect("body").len())
    })
}

/// Serves `router` on a loopback port; its base URL.
async fn serve(router: axum::Router) -> String {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().expect("address");
    tokio::spawn(async move {
        let service = router.into_make_service_with_connect_info::<SocketAddr>();
        axum::serve(listener, service).await.expect("serves")
    });
    format!("http://{addr}")
}

/// `POST /v1/map {"saved": "formula"}` (the formula preset saved as version 1, its
/// default grid: the body of `formula_default_grid` plus the library's access check
/// and fetch) on a server without the MAP cache, and on one with it, warm: a miss
/// against a hit.
fn saved_round_trip(c: &mut Criterion) {
    let runtime = runtime();
    let dir = tempfile::tempdir().expect("temp dir");
    let client = reqwest::Client::new();
    let (uncached, cached) = runtime.block_on(async {
        let library = Library::open(&Location::Sqlite(dir.path().join("lib.sqlite3")))
            .await
            .expect("opens");
        let router = |budget: u64| {
            let config = Config {
                map_cache_bytes: budget,
                ..Config::default()
            };
            let service = LibraryService::new(library.clone(), true, false, false);
            app_with_library(config, Some(service)).expect("app")
        };
        let uncached = serve(router(0)).await;
        let cached = serve(router(64 << 20)).await;
        let saved = client
            .put(format!("{uncached}/v1/setups/formula"))
            .json(&json!({"preset": "formula"}))
            .send()
            .await
            .expect("saves");
        assert!(saved.status().is_success(), "{}", saved.status());
        (uncached, cached)
    });
    let body = json!({"saved": "formula"}).to_string();
    let post = |base: &str| post_map(&runtime, &client, base, &body);
    // Warm the cache, and check that the two servers are what the names say.
    assert_eq!(
        post(&cached).0.as_ref().map(|v| v.as_bytes()),
        Some(&b"miss"[..])
    );
    assert_eq!(
        post(&cached).0.as_ref().map(|v| v.as_bytes()),
        Some(&b"hit"[..])
    );
    assert_eq!(
        post(&uncached).0.as_ref().map(|v| v.as_bytes()),
        Some(&b"miss"[..])
    );
    let mut group = c.benchmark_group("http_map_saved");
    group.sample_size(20);
    group.bench_function("formula_default_grid_miss", |b| b.iter(|| post(&uncached)));
    group.bench_function("formula_default_grid_hit", |b| b.iter(|| post(&cached)));
    group.finish();
}

criterion_group!(benches, round_trip, saved_round_trip);
criterion_main!(benches);
