//! Helpers shared by the HTTP tests.

use gripmap::api::{Config, app};
use serde_json::Value;

/// Starts the service with `config` on an ephemeral loopback port (axum's plain
/// server; `hardening` drives the binary's own [`gripmap::api::server`]); returns its
/// base URL, `http://127.0.0.1:PORT`.
pub async fn start(config: Config) -> String {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
        .await
        .expect("bind");
    let addr = listener.local_addr().expect("address");
    let router = app(config).expect("compute pool starts");
    tokio::spawn(async move { axum::serve(listener, router).await.expect("serves") });
    format!("http://{addr}")
}

/// A response header's value as text, empty when absent.
pub fn header(response: &reqwest::Response, name: impl reqwest::header::AsHeaderName) -> String {
    response
        .headers()
        .get(name)
        .map(|v| v.to_str().unwrap().to_owned())
        .unwrap_or_default()
}

/// POSTs `body` as `application/json` to `base` + `path`; the status and the JSON
/// answer.
pub async fn post_json(base: &str, path: &str, body: &Value) -> (u16, Value) {
    let response = reqwest::Client::new()
        .post(format!("{base}{path}"))
        .json(body)
        .send()
        .await
        .expect("request");
    let status = response.status().as_u16();
    (status, response.json().await.expect("a JSON answer"))
}
