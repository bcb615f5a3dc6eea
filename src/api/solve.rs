//! `POST /v1/solve`: one steady state at a speed and a steer or lateral acceleration.

use axum::extract::State;
use axum::http::StatusCode;
use axum::{Extension, Json};

use super::body::{Fields, JsonBody};
use super::error::AppError;
use super::map::MAX_LONGITUDINAL_ACCELERATION;
use super::openapi::{ComputeErrors, SolveBody};
use super::{AppState, Solves, compute};
use crate::map::{Point, SinglePointError, Target, solve_point};

/// Members a solve request may have.
pub(crate) const MEMBERS: &[&str] = &[
    "setup",
    "preset",
    "u",
    "delta_deg",
    "ay",
    "longitudinal_acceleration",
];

/// Largest forward speed, m/s (as for MAP grids).
const MAX_SPEED: f64 = 150.0;
/// Largest |δ| of a steer target, deg (as for MAP grids).
const MAX_STEER_DEG: f64 = 45.0;
/// Largest |ã_y| of a lateral-acceleration target, m/s² (as for MAP ay levels).
const MAX_AY: f64 = 100.0;

/// One steady state on the primary branch (continued from δ = 0) at a speed and a
/// steer or lateral acceleration, with every field and the per-wheel loads, slips and
/// forces; 422 `beyond_limit` (the limit in the message) past the line's limit.
#[utoipa::path(post, path = "/v1/solve", tag = "maps", request_body = SolveBody, responses(
        (status = 200, description = "The steady state", body = Point),
        ComputeErrors,
))]
pub async fn post_solve(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<(Extension<Solves>, Json<Point>), AppError> {
    let mut fields = Fields::new(body, MEMBERS)?;
    let car = fields.take_car()?;
    let u_given = fields.has("u");
    let u = match fields.take::<f64>("u") {
        Some(u) if u > 0.0 && u <= MAX_SPEED => Some(u),
        Some(u) => {
            fields.error("u", format!("must be in (0, {MAX_SPEED}] m/s (got {u})"));
            None
        }
        None => {
            if !u_given {
                fields.error("u", "missing field `u` (forward speed, m/s)");
            }
            None
        }
    };
    let target = match (fields.has("delta_deg"), fields.has("ay")) {
        (true, true) => {
            fields.error("ay", "give either `delta_deg` or `ay`, not both");
            None
        }
        (false, false) => {
            fields.error(
                "delta_deg",
                "missing: give `delta_deg` (deg) or `ay` (m/s²)",
            );
            None
        }
        (true, false) => fields
            .take_number("delta_deg", -MAX_STEER_DEG, MAX_STEER_DEG, "deg")
            .map(Target::SteerDeg),
        (false, true) => match fields.take_number("ay", -MAX_AY, MAX_AY, "m/s²") {
            Some(0.0) => {
                fields.error(
                    "ay",
                    "must not be 0 (ask for delta_deg = 0 for straight running)",
                );
                None
            }
            other => other.map(Target::Ay),
        },
    };
    let ax = fields.take_number(
        "longitudinal_acceleration",
        -MAX_LONGITUDINAL_ACCELERATION,
        MAX_LONGITUDINAL_ACCELERATION,
        "m/s²",
    );
    fields.check()?;
    let (Some(car), Some(u), Some(target)) = (car, u, target) else {
        // `check` passed, so every part was given and valid; be safe regardless.
        return Err(AppError::internal("incomplete solve request"));
    };
    let ax = ax.unwrap_or(0.0);
    let point = compute(&state, move |job| {
        solve_point(&car.setup, u, ax, target, &|| job.cancelled()).map_err(|e| match e {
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
        SinglePointError::BeyondLimit { .. } => AppError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "beyond_limit",
            err.to_string(),
        ),
        SinglePointError::NoSolution(_) => AppError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "no_solution",
            err.to_string(),
        ),
        SinglePointError::Cancelled(_) => AppError::cancelled(),
    }
}
