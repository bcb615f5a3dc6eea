//! `POST /v1/solve`: one steady state at a speed and a steer or lateral acceleration.

use axum::extract::State;
use axum::{Extension, Json};

use super::body::JsonBody;
use super::error::SolveErrors;
use super::error::{AppError, ErrorCode};
use super::{AppState, Solves, compute};
use crate::map::{Point, SinglePointError, solve_point};
use crate::request::solve::SolveBody;
use crate::request::solve::{ValidatedSolve, parse_solve};

/// One steady state on the primary branch (continued from δ = 0) at a speed and a
/// steer or lateral acceleration, with every field and the per-wheel loads, slips and
/// forces; 422 `beyond_limit` (the limit in the message) past the line's limit.
#[utoipa::path(post, path = "/v1/solve", tag = "maps", request_body = SolveBody, responses(
        (status = 200, description = "The steady state", body = Point),
        SolveErrors,
))]
pub async fn post_solve(
    State(state): State<AppState>,
    body: JsonBody,
) -> Result<(Extension<Solves>, Json<Point>), AppError> {
    let point = compute(&state, move |job| {
        let ValidatedSolve {
            setup,
            u,
            ax,
            target,
        } = parse_solve(body.value()?)?;
        solve_point(&setup, u, ax, target, &|| job.cancelled()).map_err(|e| match e {
            SinglePointError::Cancelled(_) => job.stop_reason(),
            other => solve_error(other),
        })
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
