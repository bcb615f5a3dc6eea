//! `POST /v1/simulate` (a manoeuvre of the full model from a steady state, model.md
//! section 17) and `POST /v1/frequency-response` (the linearisations' steady-state
//! response to the steering-wheel angle), on the compute pool.

use axum::extract::State;
use axum::response::Response;

use super::access::Credentials;
use super::body::JsonBody;
use super::error::{AppError, ErrorCode, SimulateErrors};
use super::saved::{self, WithProvenance};
use super::{AppState, Solves, compute_json};
use crate::map::SinglePointError;
use crate::request::simulate::{
    FrequencyResponseBody, SimulateBody, ValidatedFrequencyResponse, ValidatedSimulate,
    parse_frequency_response, parse_simulate,
};
use crate::simulate::frequency::FrequencyError;
use crate::simulate::sdirk::IntegrationError;
use crate::simulate::{
    COLUMNS, FrequencyResponse, SimulationError, SimulationResult, frequency_response,
    output_points, simulate,
};

/// The answer of `/v1/simulate` (with the saved version it was computed from).
pub type SimulateAnswer = WithProvenance<SimulationResult>;
/// The answer of `/v1/frequency-response` (with the saved version it was computed
/// from).
pub type FrequencyResponseAnswer = WithProvenance<FrequencyResponse>;

/// Runs a manoeuvre (`ramp_steer`, `step_steer`, `sine_steer` or a `table` of δ and
/// optionally ω_h) from the steady state at `initial` by an implicit, adaptive,
/// error-controlled integration of the index-1 DAE, and answers the time histories
/// at the output step (and at the end time exactly), the trajectory of G and the
/// integrator's counts. 422 `beyond_limit`/`no_solution` when the initial steady
/// state does not exist, `no_solution` when the integration cannot continue (the car
/// leaves the model's domain).
#[utoipa::path(post, path = "/v1/simulate", tag = "maps", request_body = SimulateBody, responses(
        (status = 200, description = "The time histories", body = SimulateAnswer),
        SimulateErrors,
))]
pub async fn post_simulate(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_values = state.config.max_output_values;
    let input = saved::input(&state, &credentials, body).await?;
    compute_json(&state, move |job| {
        let (value, saved) = input.read()?;
        let ValidatedSimulate {
            setup,
            simulation,
            saved,
        } = parse_simulate(value, &saved)?;
        let samples = output_points(simulation.duration_s, simulation.output_step_s) as u64;
        let values = samples * COLUMNS;
        if values > max_values {
            return Err(AppError::output_too_large(values, max_values));
        }
        let result = simulate(&setup, &simulation, &|| job.cancelled()).map_err(|e| match e {
            SimulationError::Initial(SinglePointError::Cancelled(_))
            | SimulationError::Integration(IntegrationError::Cancelled) => job.stop_reason(),
            SimulationError::Initial(e) => point_error(e),
            SimulationError::Integration(e) => AppError::new(
                ErrorCode::NoSolution,
                format!("the simulation stopped: {e}"),
            ),
        })?;
        let steps = (result.stats.steps + result.stats.rejected_steps) as u64;
        Ok((Solves(steps), to_json(&WithProvenance::new(result, saved))?))
    })
    .await
}

/// The steady-state frequency response of yaw rate, lateral acceleration (v̇ + u r)
/// and β to the steering-wheel angle δ_v at an operating point, from the
/// housing-speed (default) or constant-speed linearisation of model.md section 13:
/// gains per radian of δ_v, phases in degrees.
#[utoipa::path(post, path = "/v1/frequency-response", tag = "maps",
    request_body = FrequencyResponseBody, responses(
        (status = 200, description = "Gain and phase over frequency", body = FrequencyResponseAnswer),
        SimulateErrors,
))]
pub async fn post_frequency_response(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let input = saved::input(&state, &credentials, body).await?;
    compute_json(&state, move |job| {
        let (value, saved) = input.read()?;
        let ValidatedFrequencyResponse {
            setup,
            u,
            delta_deg,
            ax_pseudo,
            linearisation,
            frequencies_hz,
            saved,
        } = parse_frequency_response(value, &saved)?;
        let response = frequency_response(
            &setup,
            u,
            delta_deg,
            ax_pseudo,
            linearisation,
            &frequencies_hz,
            &|| job.cancelled(),
        )
        .map_err(|e| match e {
            FrequencyError::Point(SinglePointError::Cancelled(_)) => job.stop_reason(),
            FrequencyError::Point(e) => point_error(e),
            FrequencyError::Singular(e) => AppError::new(ErrorCode::NoSolution, e.to_string()),
        })?;
        Ok((Solves(1), to_json(&WithProvenance::new(response, saved))?))
    })
    .await
}

fn to_json<T: serde::Serialize>(value: &T) -> Result<Vec<u8>, AppError> {
    serde_json::to_vec(value).map_err(|e| AppError::new(ErrorCode::Internal, e.to_string()))
}

/// The response to an operating point or initial state that could not be found.
fn point_error(err: SinglePointError) -> AppError {
    match err {
        SinglePointError::BeyondLimit { .. } => {
            AppError::new(ErrorCode::BeyondLimit, err.to_string())
        }
        SinglePointError::NoSolution(_) => AppError::new(ErrorCode::NoSolution, err.to_string()),
        SinglePointError::Cancelled(_) => AppError::cancelled(),
    }
}
