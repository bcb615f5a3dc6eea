//! The extractors of the service: [`JsonBody`] (size limit; the JSON is parsed later,
//! in the compute pool) and [`Query`], whose rejections are JSON errors. Reading a
//! body into its type is [`crate::request::body`]'s job.

use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, FailedToBufferBody};
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use serde::de::DeserializeOwned;
use serde_json::Value;

use super::AppState;
use super::error::{AppError, ErrorCode};
use crate::request::FieldError;
use crate::request::parse::message_without_position;

/// A request body of at most [`super::Config::max_body_bytes`] (else 413
/// `body_too_large`), not yet parsed: [`JsonBody::value`] parses it, in the compute
/// pool, so a large body never costs the async workers more than its reading.
#[derive(Clone, Debug, PartialEq)]
pub struct JsonBody(pub Bytes);

impl JsonBody {
    /// The body as JSON, or 400 `malformed_json` with line and column.
    pub fn value(&self) -> Result<Value, AppError> {
        serde_json::from_slice(&self.0).map_err(|err| {
            AppError::malformed_json(err.line(), err.column(), &message_without_position(&err))
        })
    }
}

impl FromRequest<AppState> for JsonBody {
    type Rejection = AppError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let limit = state.config.max_body_bytes;
        let bytes = Bytes::from_request(req, state)
            .await
            .map_err(|rejection| match rejection {
                BytesRejection::FailedToBufferBody(FailedToBufferBody::LengthLimitError(_)) => {
                    AppError::body_too_large(limit)
                }
                other => AppError::new(ErrorCode::UnreadableBody, other.body_text()),
            })?;
        Ok(JsonBody(bytes))
    }
}

/// The query string of a request deserialised as `T`. Rejections are [`AppError`]s
/// (422 `invalid_input` naming the parameter), never axum's plain-text answers.
#[derive(Clone, Debug, PartialEq)]
pub struct Query<T>(pub T);

impl<T: DeserializeOwned, S: Send + Sync> FromRequestParts<S> for Query<T> {
    type Rejection = AppError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, Self::Rejection> {
        let query = parts.uri.query().unwrap_or_default();
        let deserializer =
            serde_urlencoded::Deserializer::new(form_urlencoded::parse(query.as_bytes()));
        serde_path_to_error::deserialize(deserializer)
            .map(Query)
            .map_err(|err| {
                let message = err.inner().to_string();
                let path = crate::request::parse::field_path(&err.path().to_string(), &message);
                AppError::invalid_input(vec![FieldError::new(path, message)])
            })
    }
}
