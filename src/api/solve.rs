//! `POST /v1/solve`: one steady state at a speed and a steer or lateral acceleration.

use axum::extract::State;
use axum::{Extension, Json};

use super::body::{Fields, JsonBody};
use super::error::SolveErrors;
use super::error::{AppError, ErrorCode};
use super::map::LONGITUDINAL_ACCELERATION;
use super::openapi::SolveBody;
use super::{AppState, Solves, compute};
use crate::map::{Point, SinglePointError, Target, solve_point};
use crate::request::Range;

/// Members a solve request may have.
pub(crate) const MEMBERS: &[&str] = &[
    "setup",
    "preset",
    "u",
    "delta_deg",
    "ay",
    "longitudinal_acceleration",
];

/// Forward speed, m/s (as for MAP grids).
const SPEED: Range = Range::above_to(0.0, 150.0, "m/s");
/// Road-wheel steer of a steer target, deg (as for MAP grids).
const STEER_DEG: Range = Range::between(-45.0, 45.0, "deg");
/// Lateral acceleration of an ã_y target, m/s² (as for MAP ay levels; 0 is refused
/// apart).
const AY: Range = Range::between(-100.0, 100.0, "m/s²");

/// One steady state on the primary branch (continued from δ = 0) at a speed and a
/// steer or lateral acceleration, with every field and the per-wheel loads, slips and
/// forces; 422 `beyond_limit` (the limit in the message) past the line's limit.
#[utoipa::path(post, path = "/v1/solve", tag = "maps", request_body = SolveBody, responses(
        (status = 200, description = "The steady state", body = Point),
        SolveErrors,
))]
pub async fn post_solve(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<(Extension<Solves>, Json<Point>), AppError> {
    let mut fields = Fields::new(body, MEMBERS)?;
    let car = fields.take_car()?;
    let u_given = fields.has("u");
    let u = fields.take_number("u", &SPEED);
    if !u_given {
        fields.error("u", "missing field `u` (forward speed, m/s)");
    }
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
            .take_number("delta_deg", &STEER_DEG)
            .map(Target::SteerDeg),
        (false, true) => match fields.take_number("ay", &AY) {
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
    let ax = fields.take_number("longitudinal_acceleration", &LONGITUDINAL_ACCELERATION);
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
        SinglePointError::BeyondLimit { .. } => {
            AppError::new(ErrorCode::BeyondLimit, err.to_string())
        }
        SinglePointError::NoSolution(_) => AppError::new(ErrorCode::NoSolution, err.to_string()),
        SinglePointError::Cancelled(_) => AppError::cancelled(),
    }
}
