//! The one error type of the service and its JSON body:
//! `{"error": {"code", "message", "fields": [{"path", "message", …}], "more_fields"}}`.
//!
//! Every code is an [`ErrorCode`] with one HTTP status; the OpenAPI document lists the
//! codes (with their statuses) from the same enum, so the two cannot drift.

use std::collections::BTreeMap;

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use utoipa::openapi::schema::{ObjectBuilder, Schema, Type};
use utoipa::openapi::{RefOr, ResponseBuilder};

use crate::request::FieldError;

/// Most field errors one answer lists; the number left out is `more_fields`.
pub const MAX_FIELD_ERRORS: usize = 20;

/// The stable, machine-readable code of an error, each with one HTTP status;
/// serialised as [`ErrorCode::as_str`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ErrorCode {
    /// 400: the body is not JSON (line and column in the message).
    MalformedJson,
    /// 400: the CSV upload is not UTF-8 or not CSV.
    MalformedCsv,
    /// 400: the request body could not be read.
    UnreadableBody,
    /// 400: a path segment could not be decoded.
    InvalidPath,
    /// 403: a browser request from another site, not allowed by `--cors-origin`.
    CrossSiteRequest,
    /// 403: the `Host` header is not in the allowlist (`--allowed-host`).
    HostNotAllowed,
    /// 404: no such preset; the message names the known ones.
    UnknownPreset,
    /// 404: no such route.
    NotFound,
    /// 405: the route exists, the method does not.
    MethodNotAllowed,
    /// 413: the body is over the size limit.
    BodyTooLarge,
    /// 415: the body's `Content-Type` is not one the endpoint accepts.
    UnsupportedMediaType,
    /// 422: wrong types, unknown or missing members, values out of range: every
    /// failing field is listed by JSON path (at most 20, the rest counted in
    /// `more_fields`).
    InvalidInput,
    /// 422: the grid asks for more solves than `--max-solves` allows (counted before
    /// computing).
    TooManySolves,
    /// 422: the answer would have more values than the service allows.
    OutputTooLarge,
    /// 422: `/v1/solve` asked for a point past the line's limit (the limit is in the
    /// message).
    BeyondLimit,
    /// 422: `/v1/solve` found no steady state on the primary branch.
    NoSolution,
    /// 500: a bug of the service.
    Internal,
    /// 503: the compute queue is full; retry after `Retry-After` seconds.
    QueueFull,
    /// 503: the computation passed `--deadline-ms` and was stopped.
    DeadlineExceeded,
    /// 503: the computation was stopped before it finished.
    Cancelled,
    /// 400: `If-Match` is not one strong ETag as the library answers them.
    MalformedIfMatch,
    /// 401: the library needs a bearer token, and this one is missing or not live.
    Unauthorized,
    /// 403: the token's role is too low for this request.
    InsufficientRole,
    /// 403: the library has no token and the server is not on a loopback address.
    LibraryLocked,
    /// 404: no saved set-up has this name.
    SetupNotFound,
    /// 404: the set-up has no such version.
    VersionNotFound,
    /// 409: saving a version of a deleted set-up.
    SetupDeleted,
    /// 409: restoring a set-up that is not deleted.
    SetupNotDeleted,
    /// 410: the set-up was deleted (an admin can restore it).
    SetupGone,
    /// 412: `If-Match` is not the latest version's ETag (`ETag` is the latest's).
    PreconditionFailed,
    /// 428: the set-up exists: saving a version needs `If-Match`.
    PreconditionRequired,
    /// 429: too many failed authentications from this address; retry after
    /// `Retry-After` seconds.
    TooManyFailedAuthentications,
    /// 503: the library's database is not available.
    LibraryUnavailable,
}

impl Serialize for ErrorCode {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

impl ErrorCode {
    /// Every code, in the order of the documentation.
    pub const ALL: [ErrorCode; 33] = [
        Self::MalformedJson,
        Self::MalformedCsv,
        Self::UnreadableBody,
        Self::InvalidPath,
        Self::CrossSiteRequest,
        Self::HostNotAllowed,
        Self::UnknownPreset,
        Self::NotFound,
        Self::MethodNotAllowed,
        Self::BodyTooLarge,
        Self::UnsupportedMediaType,
        Self::InvalidInput,
        Self::TooManySolves,
        Self::OutputTooLarge,
        Self::BeyondLimit,
        Self::NoSolution,
        Self::Internal,
        Self::QueueFull,
        Self::DeadlineExceeded,
        Self::Cancelled,
        Self::MalformedIfMatch,
        Self::Unauthorized,
        Self::InsufficientRole,
        Self::LibraryLocked,
        Self::SetupNotFound,
        Self::VersionNotFound,
        Self::SetupDeleted,
        Self::SetupNotDeleted,
        Self::SetupGone,
        Self::PreconditionFailed,
        Self::PreconditionRequired,
        Self::TooManyFailedAuthentications,
        Self::LibraryUnavailable,
    ];

    /// The HTTP status answered with this code.
    pub const fn status(self) -> StatusCode {
        match self {
            Self::MalformedJson | Self::MalformedCsv | Self::UnreadableBody | Self::InvalidPath => {
                StatusCode::BAD_REQUEST
            }
            Self::CrossSiteRequest | Self::HostNotAllowed => StatusCode::FORBIDDEN,
            Self::UnknownPreset | Self::NotFound => StatusCode::NOT_FOUND,
            Self::MethodNotAllowed => StatusCode::METHOD_NOT_ALLOWED,
            Self::BodyTooLarge => StatusCode::PAYLOAD_TOO_LARGE,
            Self::UnsupportedMediaType => StatusCode::UNSUPPORTED_MEDIA_TYPE,
            Self::InvalidInput
            | Self::TooManySolves
            | Self::OutputTooLarge
            | Self::BeyondLimit
            | Self::NoSolution => StatusCode::UNPROCESSABLE_ENTITY,
            Self::Internal => StatusCode::INTERNAL_SERVER_ERROR,
            Self::QueueFull
            | Self::DeadlineExceeded
            | Self::Cancelled
            | Self::LibraryUnavailable => StatusCode::SERVICE_UNAVAILABLE,
            Self::MalformedIfMatch => StatusCode::BAD_REQUEST,
            Self::Unauthorized => StatusCode::UNAUTHORIZED,
            Self::InsufficientRole | Self::LibraryLocked => StatusCode::FORBIDDEN,
            Self::SetupNotFound | Self::VersionNotFound => StatusCode::NOT_FOUND,
            Self::SetupDeleted | Self::SetupNotDeleted => StatusCode::CONFLICT,
            Self::SetupGone => StatusCode::GONE,
            Self::PreconditionFailed => StatusCode::PRECONDITION_FAILED,
            Self::PreconditionRequired => StatusCode::PRECONDITION_REQUIRED,
            Self::TooManyFailedAuthentications => StatusCode::TOO_MANY_REQUESTS,
        }
    }

    /// The code as it is serialised (`malformed_json`): its one spelling, used by
    /// `Serialize`, the log and the OpenAPI document alike.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::MalformedJson => "malformed_json",
            Self::MalformedCsv => "malformed_csv",
            Self::UnreadableBody => "unreadable_body",
            Self::InvalidPath => "invalid_path",
            Self::CrossSiteRequest => "cross_site_request",
            Self::HostNotAllowed => "host_not_allowed",
            Self::UnknownPreset => "unknown_preset",
            Self::NotFound => "not_found",
            Self::MethodNotAllowed => "method_not_allowed",
            Self::BodyTooLarge => "body_too_large",
            Self::UnsupportedMediaType => "unsupported_media_type",
            Self::InvalidInput => "invalid_input",
            Self::TooManySolves => "too_many_solves",
            Self::OutputTooLarge => "output_too_large",
            Self::BeyondLimit => "beyond_limit",
            Self::NoSolution => "no_solution",
            Self::Internal => "internal",
            Self::QueueFull => "queue_full",
            Self::DeadlineExceeded => "deadline_exceeded",
            Self::Cancelled => "cancelled",
            Self::MalformedIfMatch => "malformed_if_match",
            Self::Unauthorized => "unauthorized",
            Self::InsufficientRole => "insufficient_role",
            Self::LibraryLocked => "library_locked",
            Self::SetupNotFound => "setup_not_found",
            Self::VersionNotFound => "version_not_found",
            Self::SetupDeleted => "setup_deleted",
            Self::SetupNotDeleted => "setup_not_deleted",
            Self::SetupGone => "setup_gone",
            Self::PreconditionFailed => "precondition_failed",
            Self::PreconditionRequired => "precondition_required",
            Self::TooManyFailedAuthentications => "too_many_failed_authentications",
            Self::LibraryUnavailable => "library_unavailable",
        }
    }

    /// What the code means, for the OpenAPI document.
    pub fn description(self) -> &'static str {
        match self {
            Self::MalformedJson => "the body is not JSON (line and column in the message)",
            Self::MalformedCsv => "the CSV upload is not UTF-8 or not CSV",
            Self::UnreadableBody => "the request body could not be read",
            Self::InvalidPath => "a path segment could not be decoded",
            Self::CrossSiteRequest => {
                "a browser request from another site, not allowed by `--cors-origin`"
            }
            Self::HostNotAllowed => "the `Host` header is not allowed (`--allowed-host`)",
            Self::UnknownPreset => "no such preset; the message names the known ones",
            Self::NotFound => "no such route",
            Self::MethodNotAllowed => "the route exists, the method does not",
            Self::BodyTooLarge => "the body is over the size limit (`GET /v1/limits`)",
            Self::UnsupportedMediaType => "the `Content-Type` is not one the endpoint accepts",
            Self::InvalidInput => {
                "wrong types, unknown or missing members, values out of range: every failing \
                 field by JSON path (at most 20; `more_fields` counts the rest)"
            }
            Self::TooManySolves => {
                "the grid asks for more solves than allowed (`GET /v1/limits`), counted \
                 before computing"
            }
            Self::OutputTooLarge => "the answer would have more values than allowed",
            Self::BeyondLimit => {
                "`/v1/solve` (or the starting point of `/v1/simulate`, \
                 `/v1/frequency-response`) past the line's limit (the limit in the message)"
            }
            Self::NoSolution => {
                "no steady state on the primary branch (`/v1/solve`, the starting point of \
                 `/v1/simulate` or `/v1/frequency-response`), or a simulation could not \
                 continue"
            }
            Self::Internal => "a bug of the service",
            Self::QueueFull => "the compute queue is full; retry after `Retry-After` seconds",
            Self::DeadlineExceeded => "the computation passed the deadline and was stopped",
            Self::Cancelled => "the computation was stopped before it finished",
            Self::MalformedIfMatch => "`If-Match` is not one strong ETag of a version",
            Self::Unauthorized => {
                "the library needs `Authorization: Bearer <token>` with a live token"
            }
            Self::InsufficientRole => "the token's role is too low for this request",
            Self::LibraryLocked => {
                "the library has no token and the server is not on a loopback address \
                 (the message says how to add one)"
            }
            Self::SetupNotFound => "no saved set-up has this name",
            Self::VersionNotFound => "the set-up has no such version",
            Self::SetupDeleted => "the set-up was deleted: restore it before saving a version",
            Self::SetupNotDeleted => "the set-up is not deleted",
            Self::SetupGone => "the set-up was deleted (an admin can restore it)",
            Self::PreconditionFailed => {
                "`If-Match` is not the latest version's ETag (the `ETag` header is the latest's)"
            }
            Self::PreconditionRequired => "the set-up exists: saving a version needs `If-Match`",
            Self::TooManyFailedAuthentications => {
                "too many failed authentications from this address; retry after `Retry-After` seconds"
            }
            Self::LibraryUnavailable => "the library's database is not available",
        }
    }
}

impl std::fmt::Display for ErrorCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl utoipa::PartialSchema for ErrorCode {
    /// A string enum of every code; the description gives each code's status and
    /// meaning.
    fn schema() -> RefOr<Schema> {
        let mut description = String::from("Stable error code; each has one HTTP status:\n");
        for code in Self::ALL {
            description.push_str(&format!(
                "- `{code}` ({}): {}\n",
                code.status().as_u16(),
                code.description()
            ));
        }
        ObjectBuilder::new()
            .schema_type(Type::String)
            .enum_values(Some(Self::ALL.map(Self::as_str)))
            .description(Some(description))
            .into()
    }
}

impl utoipa::ToSchema for ErrorCode {}

/// An error answered to a client: a stable [`ErrorCode`] (which fixes the HTTP
/// status), a human message and, for input errors, the offending fields.
#[derive(Clone, Debug, PartialEq)]
pub struct AppError {
    /// Stable code; its [`ErrorCode::status`] is the HTTP status.
    pub code: ErrorCode,
    /// What went wrong, in words.
    pub message: String,
    /// Offending fields, as JSON paths relative to the request body (at most
    /// [`MAX_FIELD_ERRORS`]).
    pub fields: Vec<FieldError>,
    /// Field errors found beyond the [`MAX_FIELD_ERRORS`] listed (count).
    pub more_fields: usize,
    /// Seconds after which a retry may succeed (`Retry-After`), for 503s.
    pub retry_after: Option<u32>,
    /// The `ETag` header of the answer: a set-up's latest version, for 412s.
    pub etag: Option<String>,
}

/// The JSON body of an error: `{"error": {...}}`.
#[derive(Serialize, utoipa::ToSchema)]
pub struct ErrorBody<'a> {
    /// The error.
    #[schema(inline = false)]
    pub error: ErrorDetail<'a>,
}

/// What went wrong.
#[derive(Serialize, utoipa::ToSchema)]
pub struct ErrorDetail<'a> {
    /// Stable code (its HTTP status is fixed, see [`ErrorCode`]).
    pub code: ErrorCode,
    /// In words.
    pub message: &'a str,
    /// The offending fields, as JSON paths relative to the request body; at most 20.
    pub fields: &'a [FieldError],
    /// How many more fields failed than are listed (count); present only when > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub more_fields: Option<usize>,
}

impl AppError {
    /// An error without field details.
    pub fn new(code: ErrorCode, message: impl Into<String>) -> Self {
        Self {
            code,
            message: message.into(),
            fields: Vec::new(),
            more_fields: 0,
            retry_after: None,
            etag: None,
        }
    }

    /// The HTTP status of the response (the code's).
    pub fn status(&self) -> StatusCode {
        self.code.status()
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
        // Serialising these plain types to a `Value` cannot fail (string keys only).
        serde_json::to_value(ErrorBody {
            error: ErrorDetail {
                code: self.code,
                message: &self.message,
                fields: &self.fields,
                more_fields: (self.more_fields > 0).then_some(self.more_fields),
            },
        })
        .unwrap_or_else(
            |_| serde_json::json!({"error": {"code": self.code, "message": self.message}}),
        )
    }

    /// 400 `malformed_json`: the body is not JSON (line and column are 1-based).
    pub fn malformed_json(line: usize, column: usize, message: &str) -> Self {
        Self::new(
            ErrorCode::MalformedJson,
            format!("malformed JSON at line {line}, column {column}: {message}"),
        )
    }

    /// 422 `invalid_input`: wrong types, unknown or missing fields, values out of
    /// range; the first [`MAX_FIELD_ERRORS`] failing fields are listed, the rest
    /// counted in `more_fields`.
    pub fn invalid_input(mut fields: Vec<FieldError>) -> Self {
        let message = match fields.len() {
            1 => format!("invalid input: {}", fields[0]),
            n => format!("invalid input: {n} fields are wrong"),
        };
        let more_fields = fields.len().saturating_sub(MAX_FIELD_ERRORS);
        fields.truncate(MAX_FIELD_ERRORS);
        Self {
            fields,
            more_fields,
            ..Self::new(ErrorCode::InvalidInput, message)
        }
    }

    /// 404 `unknown_preset`, naming the known presets.
    pub fn unknown_preset(id: &str) -> Self {
        crate::request::RequestError::UnknownPreset(id.to_owned()).into()
    }

    /// 413 `body_too_large`, naming the limit.
    pub fn body_too_large(limit: usize) -> Self {
        Self::new(
            ErrorCode::BodyTooLarge,
            format!("request body exceeds the limit of {limit} bytes"),
        )
    }

    /// 422 `too_many_solves`: the grid asks for more steady-state solves than allowed.
    pub fn too_many_solves(asked: u64, limit: u64) -> Self {
        Self::new(
            ErrorCode::TooManySolves,
            format!(
                "the grid asks for {asked} solves (speeds × (steer grid values + steer lines \
                 + ay levels), twice with `wheels`, times the entries of a comparison); the \
                 limit is {limit}"
            ),
        )
    }

    /// 404 `not_found`: no such route.
    pub fn not_found(path: &str) -> Self {
        Self::new(
            ErrorCode::NotFound,
            format!("no route {path}; see GET / for the endpoints"),
        )
    }

    /// 500 `internal`: a bug of the service (a worker task failed).
    pub fn internal(message: impl Into<String>) -> Self {
        Self::new(ErrorCode::Internal, message)
    }

    // The request guards and the answer-size bound.

    /// 415 `unsupported_media_type`: a POST body whose `Content-Type` is not one the
    /// endpoint reads (`expected` lists them).
    pub fn unsupported_media_type(expected: &str) -> Self {
        Self::new(
            ErrorCode::UnsupportedMediaType,
            format!("the request body must be sent with Content-Type {expected}"),
        )
    }

    /// 403 `cross_site_request`: a browser request from another site's page.
    pub fn cross_site_request() -> Self {
        Self::new(
            ErrorCode::CrossSiteRequest,
            "cross-site requests are refused unless their origin is allowed by --cors-origin",
        )
    }

    /// 403 `host_not_allowed`: the `Host` header names a host not in the allowlist.
    pub fn host_not_allowed() -> Self {
        Self::new(
            ErrorCode::HostNotAllowed,
            "the Host header is not an allowed host (see --allowed-host)",
        )
    }

    /// 422 `output_too_large`: the answer would have more values than allowed.
    pub fn output_too_large(values: u64, limit: u64) -> Self {
        Self::new(
            ErrorCode::OutputTooLarge,
            format!(
                "the answer would have {values} values (rows × channels); the limit is {limit}"
            ),
        )
    }

    /// 503 `cancelled`: the computation was stopped before it finished.
    pub fn cancelled() -> Self {
        Self::new(ErrorCode::Cancelled, "the computation was cancelled")
    }
}

impl std::fmt::Display for AppError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({}): {}", self.code, self.status(), self.message)
    }
}

impl std::error::Error for AppError {}

impl From<crate::request::RequestError> for AppError {
    fn from(e: crate::request::RequestError) -> Self {
        use crate::request::RequestError as E;
        match e {
            E::Invalid(fields) => Self::invalid_input(fields),
            e @ E::UnknownPreset(_) => Self::new(ErrorCode::UnknownPreset, e.to_string()),
            E::TooManySolves { asked, limit } => Self::too_many_solves(asked, limit),
            E::Internal(message) => Self::internal(message),
        }
    }
}

impl IntoResponse for AppError {
    fn into_response(self) -> Response {
        let mut response = (self.status(), axum::Json(self.body())).into_response();
        if let Some(seconds) = self.retry_after {
            response
                .headers_mut()
                .insert(header::RETRY_AFTER, HeaderValue::from(seconds));
        }
        if let Some(etag) = self
            .etag
            .as_deref()
            .and_then(|e| HeaderValue::from_str(e).ok())
        {
            response.headers_mut().insert(header::ETAG, etag);
        }
        if self.code == ErrorCode::Unauthorized {
            response
                .headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
        }
        response
    }
}

/// The error answers an operation can give, as OpenAPI responses: one per status,
/// its description naming the codes. Implemented by the marker types below, each a
/// list of [`ErrorCode`]s, so the document says exactly which codes each route sends.
pub trait ErrorSet {
    /// The codes of this set.
    const CODES: &'static [ErrorCode];
}

/// The responses of an [`ErrorSet`], for `impl utoipa::IntoResponses`.
fn responses_of(codes: &[ErrorCode]) -> BTreeMap<String, RefOr<utoipa::openapi::Response>> {
    let mut by_status: BTreeMap<u16, Vec<ErrorCode>> = BTreeMap::new();
    for &code in codes {
        by_status
            .entry(code.status().as_u16())
            .or_default()
            .push(code);
    }
    by_status
        .into_iter()
        .map(|(status, codes)| {
            let names: Vec<String> = codes
                .iter()
                .map(|c| format!("`{c}`: {}", c.description()))
                .collect();
            let mut builder = ResponseBuilder::new()
                .description(names.join("; "))
                .content(
                    "application/json",
                    utoipa::openapi::ContentBuilder::new()
                        .schema(Some(RefOr::Ref(utoipa::openapi::Ref::from_schema_name(
                            "ErrorBody",
                        ))))
                        .build(),
                );
            if codes.contains(&ErrorCode::QueueFull)
                || codes.contains(&ErrorCode::TooManyFailedAuthentications)
            {
                builder = builder.header(
                    "Retry-After",
                    utoipa::openapi::HeaderBuilder::new()
                        .schema(Some(ObjectBuilder::new().schema_type(Type::Integer)))
                        .description(Some("Seconds after which a retry may succeed (queue_full)"))
                        .build(),
                );
            }
            (status.to_string(), RefOr::T(builder.build()))
        })
        .collect()
}

macro_rules! error_set {
    ($(#[$doc:meta])* $name:ident = [$($code:ident),* $(,)?]) => {
        $(#[$doc])*
        pub struct $name;

        impl ErrorSet for $name {
            const CODES: &'static [ErrorCode] = &[$(ErrorCode::$code),*];
        }

        impl utoipa::IntoResponses for $name {
            fn responses() -> BTreeMap<String, RefOr<utoipa::openapi::Response>> {
                responses_of(Self::CODES)
            }
        }
    };
}

error_set!(
    /// Errors of the MAP endpoints (`/v1/map`, `/v1/compare`, `/v1/sweep`, `/v1/ymd` and
    /// their streams, `/v1/sensitivity`). Like every compute route that takes a car,
    /// the library's refusals of a `saved` set-up: 401 (a token is needed and missing
    /// or not live), 403 `library_locked`, 404 (no such name or version), 410 (deleted),
    /// 429, 503 `library_unavailable`.
    MapErrors = [
        MalformedJson, UnreadableBody, CrossSiteRequest, HostNotAllowed, UnknownPreset,
        BodyTooLarge, UnsupportedMediaType, InvalidInput, TooManySolves, Internal, QueueFull,
        DeadlineExceeded, Cancelled,
        Unauthorized, LibraryLocked, SetupNotFound, VersionNotFound, SetupGone,
        TooManyFailedAuthentications, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors of `/v1/solve`.
    SolveErrors = [
        MalformedJson, UnreadableBody, CrossSiteRequest, HostNotAllowed, UnknownPreset,
        BodyTooLarge, UnsupportedMediaType, InvalidInput, BeyondLimit, NoSolution, Internal,
        QueueFull, DeadlineExceeded, Cancelled,
        Unauthorized, LibraryLocked, SetupNotFound, VersionNotFound, SetupGone,
        TooManyFailedAuthentications, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors of `/v1/simulate` and `/v1/frequency-response`.
    SimulateErrors = [
        MalformedJson, UnreadableBody, CrossSiteRequest, HostNotAllowed, UnknownPreset,
        BodyTooLarge, UnsupportedMediaType, InvalidInput, BeyondLimit, NoSolution, Internal,
        QueueFull, DeadlineExceeded, Cancelled,
        Unauthorized, LibraryLocked, SetupNotFound, VersionNotFound, SetupGone,
        TooManyFailedAuthentications, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors of `/v1/setup/analyze`.
    AnalyzeErrors = [
        MalformedJson, UnreadableBody, CrossSiteRequest, HostNotAllowed, UnknownPreset,
        BodyTooLarge, UnsupportedMediaType, InvalidInput, Internal,
        Unauthorized, LibraryLocked, SetupNotFound, VersionNotFound, SetupGone,
        TooManyFailedAuthentications, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors of `/v1/kinematics`.
    KinematicsErrors = [
        MalformedJson, MalformedCsv, UnreadableBody, CrossSiteRequest, HostNotAllowed,
        BodyTooLarge, UnsupportedMediaType, InvalidInput, OutputTooLarge, Internal, QueueFull,
        DeadlineExceeded, Cancelled,
    ]
);
error_set!(
    /// Errors of `GET /v1/presets/{id}`.
    PresetErrors = [InvalidPath, HostNotAllowed, UnknownPreset, Internal]
);
error_set!(
    /// Errors of `GET /v1/presets/{id}/map`.
    PresetMapErrors = [
        InvalidPath, HostNotAllowed, UnknownPreset, InvalidInput, TooManySolves, Internal, QueueFull,
        DeadlineExceeded, Cancelled,
    ]
);
error_set!(
    /// Errors of `GET /v1/tires/{id}`.
    TyreErrors = [InvalidPath, HostNotAllowed, NotFound, Internal]
);
error_set!(
    /// Errors of `POST /v1/tires/forces` and `POST /v1/tires/curves`.
    TyreComputeErrors = [
        MalformedJson, UnreadableBody, CrossSiteRequest, HostNotAllowed, BodyTooLarge,
        UnsupportedMediaType, InvalidInput, Internal, QueueFull, DeadlineExceeded, Cancelled,
    ]
);
error_set!(
    /// Errors of the library's reading endpoints (`GET /v1/setups…`, the diff).
    LibraryReadErrors = [
        MalformedJson, UnreadableBody, InvalidPath, CrossSiteRequest, HostNotAllowed,
        BodyTooLarge, UnsupportedMediaType, InvalidInput, Unauthorized, InsufficientRole,
        LibraryLocked, SetupNotFound, VersionNotFound, SetupGone, TooManyFailedAuthentications,
        Internal, QueueFull, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors of `PUT /v1/setups/{name}` and the tags.
    LibraryWriteErrors = [
        MalformedJson, MalformedIfMatch, UnreadableBody, InvalidPath, CrossSiteRequest,
        HostNotAllowed, UnknownPreset, BodyTooLarge, UnsupportedMediaType, InvalidInput,
        Unauthorized, InsufficientRole, LibraryLocked, SetupNotFound, SetupDeleted, SetupGone,
        PreconditionFailed, PreconditionRequired, TooManyFailedAuthentications, Internal,
        QueueFull, DeadlineExceeded, Cancelled, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors of the library's admin endpoints (delete, restore).
    LibraryAdminErrors = [
        InvalidPath, InvalidInput, CrossSiteRequest, HostNotAllowed, UnsupportedMediaType, Unauthorized,
        InsufficientRole, LibraryLocked, SetupNotFound, SetupNotDeleted, SetupGone,
        TooManyFailedAuthentications, Internal, LibraryUnavailable,
    ]
);
error_set!(
    /// Errors every route may answer (`GET` routes without their own list).
    CommonErrors = [HostNotAllowed, Internal]
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_serialise_as_their_names() {
        for code in ErrorCode::ALL {
            assert_eq!(
                serde_json::to_value(code).expect("serialisable"),
                serde_json::json!(code.as_str())
            );
        }
    }

    #[test]
    fn field_errors_are_capped_and_counted() {
        let fields: Vec<FieldError> = (0..25)
            .map(|k| FieldError::new(format!("speeds[{k}]"), "bad"))
            .collect();
        let e = AppError::invalid_input(fields);
        let body = e.body();
        assert_eq!(body["error"]["fields"].as_array().map(Vec::len), Some(20));
        assert_eq!(body["error"]["more_fields"], 5);
        assert_eq!(
            body["error"]["message"],
            "invalid input: 25 fields are wrong"
        );
        let one = AppError::invalid_input(vec![FieldError::new("u", "bad")]).body();
        assert!(one["error"].get("more_fields").is_none(), "{one}");
    }
}
