//! No input makes the service answer 500 or panic: random JSON bodies, with members
//! the endpoints know and members they do not, sent to every POST endpoint in process.

use std::time::Duration;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use gripmap::api::{Config, PoolConfig, app};
use proptest::prelude::*;
use serde_json::{Map, Value, json};
use tower::ServiceExt;

const ENDPOINTS: [&str; 7] = [
    "/v1/map",
    "/v1/map/stream",
    "/v1/solve",
    "/v1/compare",
    "/v1/setup/analyze",
    "/v1/kinematics",
    "/v1/compare/stream",
];

/// Member names the endpoints know, and some they do not.
const KEYS: [&str; 24] = [
    "setup",
    "preset",
    "speeds",
    "steer_deg",
    "steer_lines_deg",
    "ay_levels",
    "longitudinal_acceleration",
    "wheels",
    "u",
    "delta_deg",
    "ay",
    "entries",
    "label",
    "from",
    "to",
    "step",
    "speeds_kmh",
    "lateral_force",
    "t",
    "r",
    "mass",
    "name",
    "front",
    "x",
];

fn leaf() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        (-1e3..1e3_f64).prop_map(Value::from),
        prop::sample::select(vec![0.0, -1.0, 1e308, -1e308, 5e-324, 1.0, 45.0, 150.0])
            .prop_map(Value::from),
        prop::sample::select(vec!["formula", "gp2", "road", "fsae", "kart", "", "open"])
            .prop_map(Value::from),
    ]
}

fn value() -> impl Strategy<Value = Value> {
    leaf().prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::vec((prop::sample::select(KEYS.to_vec()), inner), 0..6).prop_map(
                |kv| Value::Object(
                    kv.into_iter()
                        .map(|(k, v)| (k.to_owned(), v))
                        .collect::<Map<_, _>>()
                )
            ),
        ]
    })
}

fn config() -> Config {
    Config {
        max_solves: 5_000,
        pool: PoolConfig {
            threads: 2,
            queue: 64,
            deadline: Duration::from_secs(5),
        },
        ..Config::default()
    }
}

fn send(
    router: &axum::Router,
    path: &str,
    body: String,
    content_type: &str,
) -> (StatusCode, Vec<u8>) {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("runtime");
    runtime.block_on(async {
        let request = Request::post(path)
            .header("content-type", content_type)
            .body(Body::from(body))
            .expect("request");
        let response = router.clone().oneshot(request).await.expect("infallible");
        let status = response.status();
        let bytes = axum::body::to_bytes(response.into_body(), usize::MAX)
            .await
            .expect("body");
        (status, bytes.to_vec())
    })
}

fn check(status: StatusCode, bytes: &[u8], what: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        status != StatusCode::INTERNAL_SERVER_ERROR,
        "500 for {}: {}",
        what,
        String::from_utf8_lossy(bytes)
    );
    if status.is_client_error() || status.is_server_error() {
        let body: Value = serde_json::from_slice(bytes)
            .map_err(|e| TestCaseError::fail(format!("error body is not JSON: {e}")))?;
        prop_assert!(body["error"]["code"].is_string(), "error code for {}", what);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn random_json_never_gives_a_500(body in value(), endpoint in prop::sample::select(ENDPOINTS.to_vec())) {
        let router = app(config()).expect("pool");
        let (status, bytes) = send(&router, endpoint, body.to_string(), "application/json");
        check(status, &bytes, &format!("{endpoint} {body}"))?;
    }

    #[test]
    fn random_csv_never_gives_a_500(rows in prop::collection::vec(prop::collection::vec(
        prop::sample::select(vec!["0", "1", "-1", "0.5", "x", "", "\"q,\"", "1e400", "nan"]), 0..8), 0..6),
        header in prop::sample::subsequence(vec!["t", "u", "beta_hat_deg", "r", "ax", "ay", "r_dot", "extra"], 0..8)) {
        let router = app(config()).expect("pool");
        let mut csv = header.join(",");
        for row in &rows {
            csv.push('\n');
            csv.push_str(&row.join(","));
        }
        let (status, bytes) = send(&router, "/v1/kinematics", csv.clone(), "text/csv");
        check(status, &bytes, &csv)?;
    }
}

#[test]
fn truncated_and_odd_bodies_are_4xx() {
    let router = app(config()).expect("pool");
    for body in [
        "",
        "{",
        "[]",
        "null",
        "\"formula\"",
        "{\"preset\": \"formula\",}",
        "{\"preset\": 1e999}",
    ] {
        for endpoint in ENDPOINTS {
            let (status, bytes) = send(&router, endpoint, body.to_owned(), "application/json");
            assert!(status.is_client_error(), "{endpoint} {body:?}: {status}");
            let v: Value = serde_json::from_slice(&bytes).expect("JSON error");
            assert!(v["error"]["code"].is_string(), "{v}");
        }
    }
    // a valid body still works through the same path
    let (status, _) = send(
        &router,
        "/v1/solve",
        json!({"preset": "formula", "u": 30, "delta_deg": 2}).to_string(),
        "application/json",
    );
    assert_eq!(status, StatusCode::OK);
}
