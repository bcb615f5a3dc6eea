//! The extractors of the service: [`JsonBody`] (size limit, JSON syntax) and
//! [`Query`], whose rejections are JSON errors. Taking a body apart is
//! [`crate::request::fields`]'s job.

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

/// A request body parsed as JSON. Rejections are [`AppError`]s: 413 `body_too_large`
/// over [`super::Config::max_body_bytes`], 400 `malformed_json` with line and column.
#[derive(Clone, Debug, PartialEq)]
pub struct JsonBody(pub Value);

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
        serde_json::from_slice(&bytes).map(JsonBody).map_err(|err| {
            AppError::malformed_json(err.line(), err.column(), &message_without_position(&err))
        })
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
