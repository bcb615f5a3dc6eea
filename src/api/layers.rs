//! The middleware around every route, outermost first: request ids (a client's only
//! if well-formed), one structured log line per request, security headers, the `Host`
//! allowlist, CORS when configured, the cross-site and content-type guards, load
//! shedding in front of the compute routes, and compression at explicit fast levels.

use std::time::Instant;

use axum::Router;
use axum::extract::{Request, State};
use axum::http::{HeaderMap, HeaderName, HeaderValue, Method, header};
use axum::middleware::{self, Next};
use axum::response::{IntoResponse, Response};
use tower_http::compression::{
    CompressionLayer, CompressionLevel,
    predicate::{NotForContentType, Predicate, SizeAbove},
};
use tower_http::cors::CorsLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::set_header::SetResponseHeaderLayer;
use tracing::Instrument;

use super::{AppError, AppState, Solves};

/// The request-id header, set when the client sent none and echoed in the response.
pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");

/// The page's Content-Security-Policy: no inline script and no eval; Plotly injects
/// styles; image export needs `data:` and `blob:` images.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'self'; script-src 'self'; \
     style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self'; \
     worker-src 'self' blob:; object-src 'none'; base-uri 'none'; form-action 'self'; \
     frame-ancestors 'none'";

/// Routes whose work runs on the compute pool: shed before their body is read when
/// the pool is full.
const COMPUTE_PATHS: &[&str] = &[
    "/v1/map",
    "/v1/map/stream",
    "/v1/solve",
    "/v1/compare",
    "/v1/compare/stream",
    "/v1/kinematics",
    "/v1/setup/analyze",
];

/// How long a request refused by load shedding waits before its 503.
pub const SHED_PAUSE: std::time::Duration = std::time::Duration::from_millis(50);

/// Wraps the router in the service's middleware.
pub fn wrap(router: Router, cors: Option<CorsLayer>, state: AppState) -> Router {
    // brotli's default quality takes seconds on a 4.8 MB MAP. The fastest levels
    // (gzip 1, brotli 0) encode it in about 40 ms to 2.1–2.2 MB; brotli 2 already
    // costs 110 ms for 13 % less. Tiny bodies are not worth compressing.
    let compression = CompressionLayer::new()
        .quality(CompressionLevel::Fastest)
        .compress_when(SizeAbove::new(1024).and(NotForContentType::IMAGES));
    let router = router
        .layer(compression)
        .layer(middleware::from_fn_with_state(state.clone(), guard));
    let router = match cors {
        Some(cors) => router.layer(cors),
        None => router,
    };
    router
        .layer(middleware::from_fn_with_state(state, check_host))
        .layer(SetResponseHeaderLayer::if_not_present(
            header::CONTENT_SECURITY_POLICY,
            HeaderValue::from_static(CONTENT_SECURITY_POLICY),
        ))
        .layer(SetResponseHeaderLayer::if_not_present(
            header::X_CONTENT_TYPE_OPTIONS,
            HeaderValue::from_static("nosniff"),
        ))
        .layer(SetResponseHeaderLayer::if_not_present(
            header::REFERRER_POLICY,
            HeaderValue::from_static("no-referrer"),
        ))
        .layer(PropagateRequestIdLayer::new(REQUEST_ID))
        .layer(middleware::from_fn(log_request))
        .layer(SetRequestIdLayer::new(REQUEST_ID, MakeRequestUuid))
        .layer(middleware::map_request(drop_bad_request_id))
}

/// Whether a client's request id may be kept: 1–64 characters of `[A-Za-z0-9._-]`
/// (nothing that could forge a log field or bloat a response).
pub fn is_valid_request_id(id: &[u8]) -> bool {
    (1..=64).contains(&id.len())
        && id
            .iter()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'.' | b'_' | b'-'))
}

/// Removes a malformed `X-Request-Id`, so a fresh one is made.
async fn drop_bad_request_id(mut request: Request) -> Request {
    let headers = request.headers_mut();
    let ids = headers.get_all(&REQUEST_ID);
    let mut ids = ids.iter();
    let keep =
        matches!((ids.next(), ids.next()), (Some(id), None) if is_valid_request_id(id.as_bytes()));
    if !keep {
        headers.remove(&REQUEST_ID);
    }
    request
}

/// One `info` line per request, every part in its own field (client text never in
/// the message): method, path, status, duration, request id and, when the handler
/// reported them, the number of solves and whether the MAP cache answered. Streams are
/// logged when their head is sent.
async fn log_request(request: Request, next: Next) -> Response {
    let start = Instant::now();
    let method = request.method().clone();
    // The path of a parsed URI has no spaces or control characters; the query is left
    // out.
    let path = request.uri().path().to_owned();
    let id = request
        .headers()
        .get(&REQUEST_ID)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("-")
        .to_owned();
    let span = tracing::info_span!("request", request_id = %id);
    let response = next.run(request).instrument(span).await;
    let solves = response.extensions().get::<Solves>().map(|s| s.0);
    let cache = response
        .headers()
        .get(&super::cache::CACHE_STATUS)
        .and_then(|v| v.to_str().ok());
    tracing::info!(
        method = %method,
        path = %path,
        status = response.status().as_u16(),
        duration_ms = start.elapsed().as_secs_f64() * 1e3,
        request_id = %id,
        solves,
        cache,
        "request"
    );
    response
}

/// With `--require-token-for-compute`, a compute request (every POST outside the
/// library) needs a token as a `read` library request does.
async fn compute_access(
    state: &AppState,
    path: &str,
    headers: &HeaderMap,
    peer: Option<std::net::IpAddr>,
) -> Option<AppError> {
    let library = state.library.as_deref()?;
    if !library.require_token_for_compute || path.starts_with("/v1/setups") {
        return None;
    }
    let credentials = super::access::Credentials::from_headers(headers, peer);
    library
        .authorize(&credentials, crate::library::Role::Read)
        .await
        .err()
}

/// 403 `host_not_allowed` unless `Host` is in the allowlist (when there is one).
async fn check_host(State(state): State<AppState>, request: Request, next: Next) -> Response {
    let allowed = &state.config.allowed_hosts;
    if !allowed.is_empty() {
        let host = request
            .headers()
            .get(header::HOST)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("");
        if !host_allowed(host, allowed) {
            return AppError::host_not_allowed().into_response();
        }
    }
    next.run(request).await
}

/// Whether `host` (`name` or `name:port`) matches an entry: `name:port` exactly, or a
/// bare `name` on any port; names are case-insensitive.
pub fn host_allowed(host: &str, allowed: &[String]) -> bool {
    let name = strip_port(host);
    allowed.iter().any(|entry| {
        entry.eq_ignore_ascii_case(host)
            || (strip_port(entry) == entry && entry.eq_ignore_ascii_case(name))
    })
}

/// `name` of `name:port` (`[::1]` of `[::1]:8080`).
fn strip_port(host: &str) -> &str {
    match host.rfind(':') {
        Some(k) if !host[k..].contains(']') => &host[..k],
        _ => host,
    }
}

/// The guards of state-changing requests and the load shedding: on a POST, 403
/// `cross_site_request` for another site's page (unless its origin is allowed by
/// CORS), 415 `unsupported_media_type` for a body that is not JSON (or CSV where read),
/// and 503 `queue_full` on a compute route while the pool is full (after
/// [`SHED_PAUSE`]) — all before the body is read.
async fn guard(State(state): State<AppState>, request: Request, next: Next) -> Response {
    // The library's PUT and DELETE change state as a POST does.
    if !matches!(
        *request.method(),
        Method::POST | Method::PUT | Method::DELETE
    ) {
        return next.run(request).await;
    }
    let headers = request.headers();
    if is_cross_site(headers, &state.config.cors_origins) {
        return AppError::cross_site_request().into_response();
    }
    let path = request.uri().path();
    let csv_allowed = path == "/v1/kinematics";
    // A DELETE and a restore carry no body.
    let bodyless = request.method() == Method::DELETE
        || (path.starts_with("/v1/setups/") && path.ends_with("/restore"));
    if !bodyless && !content_type_ok(headers, csv_allowed) {
        let expected = if csv_allowed {
            "application/json or text/csv"
        } else {
            "application/json"
        };
        return AppError::unsupported_media_type(expected).into_response();
    }
    let peer = request
        .extensions()
        .get::<axum::extract::ConnectInfo<std::net::SocketAddr>>()
        .map(|c| c.0.ip());
    if let Some(refusal) = compute_access(&state, path, request.headers(), peer).await {
        return refusal.into_response();
    }
    if COMPUTE_PATHS.contains(&path) && state.pool.is_full() {
        // Clients that retry at once would spend on rejections the CPU the solves
        // need (64 such clients cut successful throughput to a quarter): pace them.
        // The pause holds a timer, not a thread.
        tokio::time::sleep(SHED_PAUSE).await;
        return state.pool.full_error().into_response();
    }
    next.run(request).await
}

/// A browser request made by another site's page: `Sec-Fetch-Site: cross-site`, or an
/// `Origin` other than the service's own (`Host`), unless that origin is allowed.
fn is_cross_site(headers: &HeaderMap, cors_origins: &[String]) -> bool {
    let origin = headers.get(header::ORIGIN).and_then(|v| v.to_str().ok());
    let allowed = |origin: Option<&str>| {
        origin.is_some_and(|o| cors_origins.iter().any(|c| c == "*" || c == o))
    };
    let fetch_site = headers.get("sec-fetch-site").map(HeaderValue::as_bytes);
    if fetch_site == Some(b"cross-site") && !allowed(origin) {
        return true;
    }
    let Some(origin) = origin else {
        // Not from a browser page (curl, a script), or a same-origin GET-like fetch.
        return false;
    };
    let host = headers
        .get(header::HOST)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("");
    let authority = origin.split_once("://").map_or(origin, |(_, rest)| rest);
    let own = !host.is_empty() && authority.eq_ignore_ascii_case(host);
    !own && !allowed(Some(origin))
}

/// Whether the body is declared `application/json` (or `text/csv` when allowed);
/// parameters such as `charset` are ignored.
fn content_type_ok(headers: &HeaderMap, csv_allowed: bool) -> bool {
    has_media_type(headers, "application/json")
        || (csv_allowed && has_media_type(headers, "text/csv"))
}

/// Whether the `Content-Type` names `media_type` (case-insensitive, parameters such
/// as `charset` ignored): the one reading of the header, for the guard and for the
/// handlers that take two types.
pub(crate) fn has_media_type(headers: &HeaderMap, media_type: &str) -> bool {
    headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.split(';').next())
        .is_some_and(|essence| essence.trim().eq_ignore_ascii_case(media_type))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn request_ids_are_short_and_plain() {
        assert!(is_valid_request_id(b"run-42.a_B"));
        assert!(is_valid_request_id(&[b'a'; 64]));
        assert!(!is_valid_request_id(&[b'a'; 65]));
        assert!(!is_valid_request_id(b""));
        assert!(!is_valid_request_id(b"abc method=DELETE"));
        assert!(!is_valid_request_id(b"a\"b"));
    }

    #[test]
    fn hosts_match_with_or_without_a_port() {
        let allowed = vec!["localhost:8080".to_owned(), "example.com".to_owned()];
        assert!(host_allowed("localhost:8080", &allowed));
        assert!(host_allowed("LOCALHOST:8080", &allowed));
        assert!(!host_allowed("localhost:9090", &allowed));
        assert!(!host_allowed("localhost", &allowed));
        assert!(host_allowed("example.com", &allowed));
        assert!(host_allowed("example.com:443", &allowed));
        assert!(!host_allowed("evil.example", &allowed));
        let v6 = vec!["[::1]:8080".to_owned()];
        assert!(host_allowed("[::1]:8080", &v6));
        assert!(!host_allowed("[::1]", &v6));
    }

    fn headers(pairs: &[(&'static str, &'static str)]) -> HeaderMap {
        let mut h = HeaderMap::new();
        for (k, v) in pairs {
            h.insert(*k, HeaderValue::from_static(v));
        }
        h
    }

    #[test]
    fn cross_site_is_another_origin_or_the_browser_saying_so() {
        let none: Vec<String> = Vec::new();
        assert!(!is_cross_site(
            &headers(&[("host", "127.0.0.1:8080")]),
            &none
        ));
        let own = headers(&[
            ("host", "127.0.0.1:8080"),
            ("origin", "http://127.0.0.1:8080"),
        ]);
        assert!(!is_cross_site(&own, &none));
        let other = headers(&[
            ("host", "127.0.0.1:8080"),
            ("origin", "https://evil.example"),
        ]);
        assert!(is_cross_site(&other, &none));
        assert!(!is_cross_site(&other, &["https://evil.example".to_owned()]));
        assert!(!is_cross_site(&other, &["*".to_owned()]));
        let said = headers(&[("host", "127.0.0.1:8080"), ("sec-fetch-site", "cross-site")]);
        assert!(is_cross_site(&said, &["*".to_owned()]));
    }
}
