//! `POST /v1/setup/analyze` (closed-form set-up quantities, model.md section 9) and
//! `POST /v1/kinematics` (telemetry math channels, section 10, JSON or CSV).

use axum::Json;
use axum::body::Bytes;
use axum::extract::{FromRequest, Request, State};
use axum::http::{HeaderMap, header};
use axum::response::{IntoResponse, Response};

use super::access::Credentials;
use super::body::{JsonBody, Query};
use super::error::{AnalyzeErrors, KinematicsErrors};
use super::error::{AppError, ErrorCode};
use super::saved::{self, WithProvenance};
use super::{AppState, JobContext, compute};
use crate::analysis::{self, Channels, KinematicsError, KinematicsOptions, Samples, SetUpAnalysis};
use crate::request::FieldError;
use crate::request::analyze::AnalyzeBody;
use crate::request::kinematics::{KinematicsBody, KinematicsQuery, parse_kinematics};

/// The answer of `/v1/setup/analyze` (with the saved version analysed).
pub type AnalyzeAnswer = WithProvenance<SetUpAnalysis>;

/// Static and aerodynamic axle loads and balance per speed, roll stiffnesses (also
/// with rigid tyres), the no-roll axis height, the load-transfer coefficients ξ_ij and,
/// for a lateral acceleration or force, the roll angles and lateral load transfers with
/// their split into link and spring parts.
#[utoipa::path(post, path = "/v1/setup/analyze", tag = "analysis", request_body = AnalyzeBody, responses(
    (status = 200, description = "The analysis", body = AnalyzeAnswer),
    AnalyzeErrors))]
pub async fn post_analyze(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Json<WithProvenance<SetUpAnalysis>>, AppError> {
    let input = saved::input(&state, &credentials, body).await?;
    let analysis = compute(&state, move |_| {
        let (value, saved) = input.read()?;
        let (analysis, saved) = crate::request::analyze::analyze_json(value, &saved)?;
        Ok(WithProvenance::new(analysis, saved))
    })
    .await?;
    Ok(Json(analysis))
}

/// A kinematics upload: the raw body (up to `max_upload_bytes`) and its type.
pub struct Upload {
    csv: bool,
    bytes: Bytes,
}

impl FromRequest<AppState> for Upload {
    type Rejection = AppError;

    async fn from_request(req: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let csv = is_csv(req.headers());
        let limit = state.config.max_upload_bytes;
        let bytes = axum::body::to_bytes(req.into_body(), limit)
            .await
            .map_err(|_| AppError::body_too_large(limit))?;
        Ok(Self { csv, bytes })
    }
}

fn is_csv(headers: &HeaderMap) -> bool {
    super::layers::has_media_type(headers, "text/csv")
}

fn wants_csv(headers: &HeaderMap) -> bool {
    headers
        .get(header::ACCEPT)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.contains("text/csv"))
}

/// Math channels of telemetry: lateral speed, slip angle, the velocity centre C, speed,
/// tangential and normal accelerations, path radius, ṙ (given or estimated by a local
/// quadratic fit), the acceleration centre K, the acceleration of C, x_N (with mass and
/// yaw inertia) and the trajectory of G. The body is JSON (columns as arrays, options
/// as members) or `text/csv` (a header naming the columns, options in the query
/// string), up to 32 MiB. Undefined values are null. `Accept: text/csv` answers CSV.
#[utoipa::path(post, path = "/v1/kinematics", tag = "analysis",
    params(KinematicsQuery),
    request_body(content(
        (KinematicsBody = "application/json"),
        (String = "text/csv", example = "t,u,beta_hat_deg,r,ax,ay\n0,20,0,0.5,0,10\n0.01,20,0,0.5,0,10\n"))),
    responses(
        (status = 200, description = "The channels: columnar JSON, or with `Accept: text/csv` \
            CSV (a header row naming the channels, one row per sample, undefined cells empty)",
            content((Channels = "application/json"), (String = "text/csv"))),
        KinematicsErrors))]
pub async fn post_kinematics(
    State(state): State<AppState>,
    Query(query): Query<KinematicsQuery>,
    headers: HeaderMap,
    upload: Upload,
) -> Result<Response, AppError> {
    // The query is checked whatever the body (the document gives its bounds for every
    // upload; a JSON body carries its own options).
    let csv_options = query.validate()?;
    let csv_out = wants_csv(&headers);
    let max_values = state.config.max_output_values;
    let (content_type, bytes) = compute(&state, move |job| {
        let (samples, options) = if upload.csv {
            let text = std::str::from_utf8(&upload.bytes).map_err(|e| {
                AppError::new(
                    ErrorCode::MalformedCsv,
                    format!("the CSV is not UTF-8: {e}"),
                )
            })?;
            let options = csv_options;
            (
                analysis::parse_csv(text).map_err(kinematics_error)?,
                options,
            )
        } else {
            json_samples(&upload.bytes)?
        };
        drop(upload);
        let values = samples.t.len() as u64 * CHANNEL_COUNT;
        if values > max_values {
            return Err(AppError::output_too_large(values, max_values));
        }
        stop_if_cancelled(job)?;
        let channels = analysis::channels(&samples, &options).map_err(kinematics_error)?;
        drop(samples);
        stop_if_cancelled(job)?;
        render_channels(&channels, csv_out, job)
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, content_type)], bytes).into_response())
}

/// Arrays in a JSON answer of `/v1/kinematics`: the members of [`Channels`].
const CHANNEL_COUNT: u64 = 19;

fn stop_if_cancelled(job: &JobContext) -> Result<(), AppError> {
    if job.cancelled() {
        Err(job.stop_reason())
    } else {
        Ok(())
    }
}

/// The answer's content type and bytes, rendered in the pool; JSON rendering stops
/// when the job is cancelled or its deadline passes.
fn render_channels(
    channels: &Channels,
    csv: bool,
    job: &JobContext,
) -> Result<(&'static str, Vec<u8>), AppError> {
    if csv {
        return Ok((
            "text/csv; charset=utf-8",
            analysis::to_csv(channels).into_bytes(),
        ));
    }
    let mut out = CheckedWriter {
        bytes: Vec::new(),
        checked_at: 0,
        job,
    };
    match serde_json::to_writer(&mut out, channels) {
        Ok(()) => Ok(("application/json", out.bytes)),
        Err(e) if e.is_io() => Err(job.stop_reason()),
        Err(e) => Err(AppError::internal(format!("serialising the channels: {e}"))),
    }
}

/// A buffer that fails a write once its job is cancelled (checked every MiB).
struct CheckedWriter<'a> {
    bytes: Vec<u8>,
    checked_at: usize,
    job: &'a JobContext,
}

impl std::io::Write for CheckedWriter<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.bytes.len() - self.checked_at >= 1 << 20 {
            self.checked_at = self.bytes.len();
            if self.job.cancelled() {
                return Err(std::io::Error::other("the job was stopped"));
            }
        }
        self.bytes.extend_from_slice(buf);
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// Samples and options from a JSON body.
fn json_samples(bytes: &[u8]) -> Result<(Samples, KinematicsOptions), AppError> {
    let value: serde_json::Value = serde_json::from_slice(bytes).map_err(|e| {
        AppError::malformed_json(
            e.line(),
            e.column(),
            &crate::request::parse::message_without_position(&e),
        )
    })?;
    Ok(parse_kinematics(value)?)
}

/// The response to bad samples: 422 naming the column (and row), 400 for bad CSV text.
fn kinematics_error(e: KinematicsError) -> AppError {
    let message = e.to_string();
    let path = match &e {
        KinematicsError::NoSamples => "t".to_owned(),
        KinematicsError::LengthMismatch { column, .. }
        | KinematicsError::MissingColumn { column }
        | KinematicsError::DuplicateColumn { column } => (*column).to_owned(),
        KinematicsError::NonFinite { column, index } => format!("{column}[{index}]"),
        KinematicsError::DuplicateTime { index, .. }
        | KinematicsError::UnsortedTime { index, .. } => format!("t[{index}]"),
        KinematicsError::SlipAngleOutOfRange { index, .. } => format!("beta_hat_deg[{index}]"),
        KinematicsError::InvalidOption { option, .. } => (*option).to_owned(),
        KinematicsError::BadCell { column, row, .. } => format!("{column}[{}]", row - 1),
        KinematicsError::Csv { .. } => {
            return AppError::new(ErrorCode::MalformedCsv, message);
        }
    };
    AppError::invalid_input(vec![FieldError::new(path, message)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_channel_count_is_the_number_of_arrays_answered() {
        let json = serde_json::to_value(Channels::default()).expect("serialises");
        let members = json.as_object().expect("an object").len() as u64;
        assert_eq!(members, CHANNEL_COUNT);
    }
}
