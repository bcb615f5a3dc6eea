//! The one error type of the service and its JSON body:
//! `{"error": {"code", "message", "fields": [{"path", "message"}]}}`.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};

use crate::setup::FieldError;

/// An error answered to a client: an HTTP status, a stable machine-readable `code`,
/// a human message and, for input errors, every offending field.
#[derive(Clone, Debug, PartialEq)]
pub struct AppError {
    /// HTTP status of the response.
    pub status: StatusCode,
    /// Stable code (`malformed_json`, `invalid_input`, `unknown_preset`, …).
    pub code: &'static str,
    /// What went wrong, in words.
    pub message: String,
    /// Offending fields, as JSON paths relative to the request body.
    pub fields: Vec<FieldError>,
    /// Seconds after which a retry may succeed (`Retry-After`), for 503s.
    pub retry_after: Option<u32>,
}

impl AppError {
    /// An error without field details.
    pub fn new(status: StatusCode, code: &'static str, message: impl Into<String>) -> Self {
        Self {
            status,
            code,
            message: message.into(),
            fields: Vec::new(),
            retry_after: None,
        }
    }

    /// The same error with a `Retry-After` of `seconds`.
    pub fn with_retry_after(self, seconds: u32) -> Self {
        Self {
            retry_after: Some(seconds),
            ..self
        }
    }

    /// The JSON body `{"error": {...}}`, also used as the last line of a stream.
    pub fn body(&self) -> serde_json::Value {
        serde_json::json!({
            "error": { "code": self.code, "message": self.message, "fields": self.fields }
        })
    }

    /// 400 `malformed_json`: the body is not JSON (line and column are 1-based).
    pub fn malformed_json(line: usize, column: usize, message: &str) -> Self {
        Self::new(
            StatusCode::BAD_REQUEST,
            "malformed_json",
            format!("malformed JSON at line {line}, column {column}: {message}"),
        )
    }

    /// 422 `invalid_input`: wrong types, unknown or missing fields, values out of
    /// range; every failing field is listed.
    pub fn invalid_input(fields: Vec<FieldError>) -> Self {
        let message = match fields.len() {
            1 => format!("invalid input: {}", fields[0]),
            n => format!("invalid input: {n} fields are wrong"),
        };
        Self {
            fields,
            ..Self::new(StatusCode::UNPROCESSABLE_ENTITY, "invalid_input", message)
        }
    }

    /// 404 `unknown_preset`, naming the known presets.
    pub fn unknown_preset(id: &str) -> Self {
        let known: Vec<&str> = crate::setup::presets().iter().map(|p| p.id).collect();
        Self::new(
            StatusCode::NOT_FOUND,
            "unknown_preset",
            format!("unknown preset `{id}`; known presets: {}", known.join(", ")),
        )
    }

    /// 413 `body_too_large`, naming the limit.
    pub fn body_too_large(limit: usize) -> Self {
        Self::new(
            StatusCode::PAYLOAD_TOO_LARGE,
            "body_too_large",
            format!("request body exceeds the limit of {limit} bytes"),
        )
    }

    /// 422 `too_many_solves`: the grid asks for more steady-state solves than allowed.
    pub fn too_many_solves(asked: u64, limit: u64) -> Self {
        Self::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "too_many_solves",
            format!(
                "the grid asks for {asked} solves (speeds × (steer grid values + steer lines \
                 + ay levels)); the limit is {limit}"
            ),
        )
    }

    /// 404 `not_found`: no such route.
    pub fn not_found(path: &str) -> Self {
        Self::new(
            StatusCode::NOT_FOUND,
            "not_found",
            format!("no route {path}; see GET / for the endpoints"),
        )
    }

    /// 500 `internal`: a bug of the service (a worker task failed).
    pub fn internal(message: impl Into<String>) -> Self {
        Self::new(StatusCode::INTERNAL_SERVER_ERROR, "internal", message)
    }

    // The request guards and the answer-size bound.

    /// 415 `unsupported_media_type`: a POST body whose `Content-Type` is not one the
    /// endpoint reads (`expected` lists them).
    pub fn unsupported_media_type(expected: &str) -> Self {
        Self::new(
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
            "unsupported_media_type",
            format!("the request body must be sent with Content-Type {expected}"),
        )
    }

    /// 403 `cross_site_request`: a browser request from another site's page.
    pub fn cross_site_request() -> Self {
        Self::new(
            StatusCode::FORBIDDEN,
            "cross_site_request",
            "cross-site requests are refused unless their origin is allowed by --cors-origin",
        )
    }

    /// 403 `host_not_allowed`: the `Host` header names a host not in the allowlist.
    pub fn host_not_allowed() -> Self {
        Self::new(
            StatusCode::FORBIDDEN,
            "host_not_allowed",
            "the Host header is not an allowed host (see --allowed-host)",
        )
    }

    /// 422 `output_too_large`: the answer would have more values than allowed.
    pub fn output_too_large(values: u64, limit: u64) -> Self {
        Self::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "output_too_large",
            format!(
                "the answer would have {values} values (rows × channels); the limit is {limit}"
            ),
        )
    }

    /// 503 `cancelled`: the computation was stopped before it finished.
    pub fn cancelled() -> Self {
        Self::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "cancelled",
            "the computation was cancelled",
        )
    }
}

impl std::fmt::Display for AppError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({}): {}", self.code, self.status, self.message)
    }
}

impl std::error::Error for AppError {}

impl IntoResponse for AppError {
    fn into_response(self) -> Response {
        let mut response = (self.status, axum::Json(self.body())).into_response();
        if let Some(seconds) = self.retry_after {
            response
                .headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from(seconds));
        }
        response
    }
}
