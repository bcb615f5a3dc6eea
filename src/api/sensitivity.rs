//! `POST /v1/sensitivity`: exact derivatives of every speed line's limit ã_y and of
//! ρ, β at points with respect to set-up fields (model.md section 15, issue 11 item
//! 3), computed on the compute pool.

use std::time::Instant;

use axum::extract::State;
use axum::response::Response;

use super::access::Credentials;
use super::body::JsonBody;
use super::error::{AppError, MapErrors};
use super::saved::{self, WithProvenance};
use super::{AppState, Solves, compute_json};
use crate::map::sensitivity::{SensitivityAnswer, sensitivities};
use crate::request::sensitivity::{SensitivityBody, ValidatedSensitivity, parse_sensitivity, unit};

/// The answer of `/v1/sensitivity` (with the saved version it was computed from).
pub type SensitivityResponse = WithProvenance<SensitivityAnswer>;

/// The answer of a validated request; `cancelled` is polled while the lines trace.
///
/// # Errors
/// [`crate::solve::continuation::Cancelled`] when `cancelled` said so.
pub fn answer(
    parsed: &ValidatedSensitivity,
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<SensitivityAnswer, crate::solve::continuation::Cancelled> {
    let started = Instant::now();
    let result = sensitivities(
        &parsed.setup,
        &parsed.fields,
        &parsed.speeds,
        &parsed.steer_deg.values(),
        parsed.ax_pseudo,
        &parsed.points,
        cancelled,
    )?;
    let units: Vec<&'static str> = parsed.fields.iter().map(|f| unit(&f.path)).collect();
    Ok(SensitivityAnswer::new(
        &result,
        &parsed.fields,
        &units,
        &parsed.points,
        started.elapsed().as_secs_f64() * 1e3,
    ))
}

#[utoipa::path(post, path = "/v1/sensitivity", tag = "maps", request_body = SensitivityBody, responses(
        (status = 200, description = "The sensitivities", body = SensitivityResponse),
        MapErrors,
))]
/// `POST /v1/sensitivity`: the body parsed, validated and computed on the pool.
pub async fn post_sensitivity(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let input = saved::input(&state, &credentials, body).await?;
    compute_json(&state, move |job| {
        let (value, saved) = input.read()?;
        let parsed = parse_sensitivity(value, &saved)?;
        let answer = answer(&parsed, &|| job.cancelled()).map_err(|_| job.stop_reason())?;
        let solves = Solves(answer.stats.solves);
        let answer = WithProvenance::new(answer, parsed.saved);
        let bytes = serde_json::to_vec(&answer)
            .map_err(|e| AppError::internal(format!("serialising the sensitivities: {e}")))?;
        Ok((solves, bytes))
    })
    .await
}
