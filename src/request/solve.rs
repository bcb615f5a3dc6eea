//! The body of `/v1/solve`: a car, a speed and exactly one target (a steer or a
//! lateral acceleration), validated.

use serde::Deserialize;
use utoipa::ToSchema;

use super::body::{CarMembers, SetUpPatch, parse_body};
use super::map::LONGITUDINAL_ACCELERATION;
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, Ruled};
use super::validate::Report;
use super::{Range, RequestError};
use crate::map::Target;
use crate::setup::SetUp;

/// Forward speed, m/s (as for MAP grids).
pub const SPEED: Range = Range::above_to(0.0, 150.0, "m/s");
/// Road-wheel steer of a steer target, deg (as for MAP grids).
pub const STEER_DEG: Range = Range::between(-45.0, 45.0, "deg");
/// Lateral acceleration of an ã_y target, m/s² (as for MAP ay levels; 0 is refused
/// apart).
pub const AY: Range = Range::between(-100.0, 100.0, "m/s²");

/// Body of `POST /v1/solve`: a car (exactly one of `setup` and `preset`, the preset
/// optionally with a `patch`), a speed, and exactly one of `delta_deg` and `ay`.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SolveBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Forward speed, m/s (required).
    #[schema(required = true, nullable = false)]
    pub u: Option<f64>,
    /// Road-wheel steer δ, deg (negative: a right turn).
    pub delta_deg: Option<f64>,
    /// Lateral acceleration ã_y = u r, m/s², not 0 (negative: a right turn).
    pub ay: Option<f64>,
    /// Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
}

impl Ruled for SolveBody {
    const COMPONENT: &'static str = "SolveBody";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "u",
            range: SPEED,
            get: |b| b.u,
        },
        FieldRule {
            name: "delta_deg",
            range: STEER_DEG,
            get: |b| b.delta_deg,
        },
        FieldRule {
            name: "ay",
            range: AY,
            get: |b| b.ay,
        },
        FieldRule {
            name: "longitudinal_acceleration",
            range: LONGITUDINAL_ACCELERATION,
            get: |b| b.ax_pseudo,
        },
    ];
}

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
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

/// A `/v1/solve` body read and validated, every range and consistency error reported.
pub fn parse_solve(
    body: serde_json::Value,
    saved: &SavedSetUps,
) -> Result<ValidatedSolve, RequestError> {
    parse_body::<SolveBody>(body)?.validate(saved)
}

impl SolveBody {
    /// Every range and consistency error of the body.
    pub fn validate(self, saved: &SavedSetUps) -> Result<ValidatedSolve, RequestError> {
        let mut report = Report::default();
        report.rules("", &self);
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        if self.u.is_none() {
            report.push("u", "missing field `u` (forward speed, m/s)");
        }
        let target = match (self.delta_deg, self.ay) {
            (Some(_), Some(_)) => {
                report.push("ay", "give either `delta_deg` or `ay`, not both");
                None
            }
            (None, None) => {
                report.push(
                    "delta_deg",
                    "missing: give `delta_deg` (deg) or `ay` (m/s²)",
                );
                None
            }
            (Some(delta), None) => Some(Target::SteerDeg(delta)),
            (None, Some(0.0)) => {
                report.push(
                    "ay",
                    "must not be 0 (ask for delta_deg = 0 for straight running)",
                );
                None
            }
            (None, Some(ay)) => Some(Target::Ay(ay)),
        };
        report.finish().map_err(RequestError::Invalid)?;
        let (Some(car), Some(u), Some(target)) = (car, self.u, target) else {
            // `finish` passed, so every part was given and valid; be safe regardless.
            return Err(RequestError::Internal(
                "incomplete solve request".to_owned(),
            ));
        };
        Ok(ValidatedSolve {
            setup: car.setup,
            u,
            ax: self.ax_pseudo.unwrap_or(0.0),
            target,
            saved: car.saved,
        })
    }
}
