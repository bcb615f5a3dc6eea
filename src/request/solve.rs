//! The body of `/v1/solve`: a set-up, a speed and exactly one target (a steer or a
//! lateral acceleration), validated.

use super::map::LONGITUDINAL_ACCELERATION;
use super::{Fields, Range, RequestError};
use crate::map::Target;
use crate::setup::SetUp;

/// Members a solve request may have.
pub const MEMBERS: &[&str] = &[
    "setup",
    "preset",
    "patch",
    "u",
    "delta_deg",
    "ay",
    "longitudinal_acceleration",
];

/// Forward speed, m/s (as for MAP grids).
pub const SPEED: Range = Range::above_to(0.0, 150.0, "m/s");
/// Road-wheel steer of a steer target, deg (as for MAP grids).
pub const STEER_DEG: Range = Range::between(-45.0, 45.0, "deg");
/// Lateral acceleration of an ã_y target, m/s² (as for MAP ay levels; 0 is refused
/// apart).
pub const AY: Range = Range::between(-100.0, 100.0, "m/s²");

/// A validated `/v1/solve` request.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedSolve {
    /// The set-up.
    pub setup: SetUp,
    /// Forward speed u, m/s.
    pub u: f64,
    /// Pseudo longitudinal acceleration a_x^p, m/s².
    pub ax: f64,
    /// The steer (deg) or lateral acceleration (m/s²) to solve at.
    pub target: Target,
}

/// A `/v1/solve` body taken apart and validated, every failing member reported.
pub fn parse_solve(body: serde_json::Value) -> Result<ValidatedSolve, RequestError> {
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
        return Err(RequestError::Internal(
            "incomplete solve request".to_owned(),
        ));
    };
    Ok(ValidatedSolve {
        setup: car.setup,
        u,
        ax: ax.unwrap_or(0.0),
        target,
    })
}
