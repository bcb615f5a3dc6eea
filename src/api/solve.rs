//! `POST /v1/solve`: one steady state at a speed and a steer or lateral acceleration.

use axum::extract::State;
use axum::{Extension, Json};

use super::access::Credentials;
use super::body::JsonBody;
use super::error::SolveErrors;
use super::error::{AppError, ErrorCode};
use super::saved::{self, WithProvenance};
use super::{AppState, Solves, compute};
use crate::map::{Point, SinglePointError, solve_point};
use crate::request::solve::SolveBody;
use crate::request::solve::{ValidatedSolve, parse_solve};

/// The steady state of `/v1/solve` (with the saved version it was computed from).
pub type SolveAnswer = WithProvenance<Point>;

/// One steady state on the primary branch (continued from δ = 0) at a speed and a
/// steer or lateral acceleration, with every field and the per-wheel loads, slips and
/// forces; 422 `beyond_limit` (the limit in the message) past the line's limit.
#[utoipa::path(post, path = "/v1/solve", tag = "maps", request_body = SolveBody, responses(
        (status = 200, description = "The steady state", body = SolveAnswer),
        SolveErrors,
))]
pub async fn post_solve(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<(Extension<Solves>, Json<WithProvenance<Point>>), AppError> {
    let input = saved::input(&state, &credentials, body).await?;
    let point = compute(&state, move |job| {
        let (value, saved) = input.read()?;
        let ValidatedSolve {
            setup,
            u,
            ax,
            target,
            saved,
        } = parse_solve(value, &saved)?;
        let point =
            solve_point(&setup, u, ax, target, &|| job.cancelled()).map_err(|e| match e {
                SinglePointError::Cancelled(_) => job.stop_reason(),
                other => solve_error(other),
            })?;
        Ok(WithProvenance::new(point, saved))
    })
    .await?;
    Ok((Extension(Solves(1)), Json(point)))
}

/// The response to a failed single solve.
fn solve_error(err: SinglePointError) -> AppError {
    match err {
        SinglePointError::BeyondLimit { .. } => {
            AppError::new(ErrorCode::BeyondLimit, err.to_string())
        }
        SinglePointError::NoSolution(_) => AppError::new(ErrorCode::NoSolution, err.to_string()),
        SinglePointError::Cancelled(_) => AppError::cancelled(),
    }
}
