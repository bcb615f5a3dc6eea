//! The body of `/v1/ymd` (model.md section 16): a car, one speed, a β grid and a δ
//! grid, validated, with the grid's size checked against the solve budget.

use serde::{Deserialize, Deserializer};
use utoipa::ToSchema;

use super::body::{CarMembers, SetUpPatch, parse_body, range_object};
use super::map::{LONGITUDINAL_ACCELERATION, check_solve_count};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, Ruled};
use super::solve::SPEED;
use super::validate::Report;
use super::{Bound, Range, RequestError};
use crate::setup::{SetUp, StepRange};
use crate::ymd::YmdRequest;

/// `from` of a β or δ grid of the diagram, deg (below `to`, so below 45).
pub const ANGLE_FROM: Range = Range {
    lo: Bound::Inclusive(-45.0),
    hi: Bound::Exclusive(45.0),
    unit: "deg",
};
/// `to` of a β or δ grid of the diagram, deg (above `from`, so above −45).
pub const ANGLE_TO: Range = Range {
    lo: Bound::Exclusive(-45.0),
    hi: Bound::Inclusive(45.0),
    unit: "deg",
};
/// Most intervals of one grid over its largest span (90°) at its smallest step.
const MAX_INTERVALS: f64 = 2_000.0;
/// `step` of a β or δ grid, deg: at least 90/2000, so a grid has at most 2001 values.
pub const ANGLE_STEP: Range = Range::between(90.0 / MAX_INTERVALS, 90.0, "deg");

/// An angle grid of the yaw moment diagram, deg: `from`, `from + step`, … up to `to`,
/// with −45 ≤ `from` < `to` ≤ 45 (negative and positive values alike).
#[derive(Clone, Copy, Debug, PartialEq, ToSchema)]
pub struct AngleRange {
    /// First value, deg.
    pub from: f64,
    /// Last value, deg (greater than `from`).
    pub to: f64,
    /// Spacing, deg.
    pub step: f64,
}

impl<'de> Deserialize<'de> for AngleRange {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let r = range_object(deserializer, "an object {\"from\", \"to\", \"step\"} (deg)")?;
        Ok(AngleRange {
            from: r.from,
            to: r.to,
            step: r.step,
        })
    }
}

impl Ruled for AngleRange {
    const COMPONENT: &'static str = "AngleRange";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "from",
            range: ANGLE_FROM,
            get: |r| Some(r.from),
        },
        FieldRule {
            name: "to",
            range: ANGLE_TO,
            get: |r| Some(r.to),
        },
        FieldRule {
            name: "step",
            range: ANGLE_STEP,
            get: |r| Some(r.step),
        },
    ];
}

/// Body of `POST /v1/ymd`: a car (exactly one of `setup` and `preset`, the preset
/// optionally with a `patch`), the speed and the two grids (each with a default). The diagram has
/// (β values) × (δ values) points, at most the server's solve budget.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct YmdBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Forward speed u, m/s (required).
    #[schema(required = true, nullable = false)]
    pub u: Option<f64>,
    /// Vehicle slip angle grid β, deg (v = u·radians(β)); default −8…8 step 1.
    pub beta_deg: Option<AngleRange>,
    /// Road-wheel steer grid δ, deg; default −10…10 step 1.
    pub steer_deg: Option<AngleRange>,
    /// Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
    /// Include per-wheel loads, slips and forces in the columns; default false.
    pub wheels: Option<bool>,
}

impl Ruled for YmdBody {
    const COMPONENT: &'static str = "YmdBody";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "u",
            range: SPEED,
            get: |b| b.u,
        },
        FieldRule {
            name: "longitudinal_acceleration",
            range: LONGITUDINAL_ACCELERATION,
            get: |b| b.ax_pseudo,
        },
    ];
}

/// A validated `/v1/ymd` request.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedYmd {
    /// What to compute.
    pub request: YmdRequest,
    /// Per-wheel data in the answer.
    pub wheels: bool,
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

/// A `/v1/ymd` body read and validated, the grid's points checked against
/// `max_solves`.
pub fn parse_ymd(
    body: serde_json::Value,
    max_solves: u64,
    saved: &SavedSetUps,
) -> Result<ValidatedYmd, RequestError> {
    parse_body::<YmdBody>(body)?.validate(max_solves, saved)
}

/// The β grid of a request that gives none, deg.
pub const DEFAULT_BETA: AngleRange = AngleRange {
    from: -8.0,
    to: 8.0,
    step: 1.0,
};
/// The δ grid of a request that gives none, deg.
pub const DEFAULT_STEER: AngleRange = AngleRange {
    from: -10.0,
    to: 10.0,
    step: 1.0,
};

/// Checks one grid (`path` is `beta_deg` or `steer_deg`): its table, and `to` > `from`.
fn check_range(report: &mut Report, path: &str, r: AngleRange) {
    report.rules(path, &r);
    if r.from.is_finite() && r.to.is_finite() && r.to <= r.from {
        report.push(
            format!("{path}.to"),
            format!(
                "must be greater than {path}.from ({} deg) (got {})",
                r.from, r.to
            ),
        );
    }
}

impl YmdBody {
    /// Every range and consistency error of the body, then the diagram's points
    /// against `max_solves`.
    pub fn validate(
        self,
        max_solves: u64,
        saved: &SavedSetUps,
    ) -> Result<ValidatedYmd, RequestError> {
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
        let beta = self.beta_deg.unwrap_or(DEFAULT_BETA);
        let steer = self.steer_deg.unwrap_or(DEFAULT_STEER);
        check_range(&mut report, "beta_deg", beta);
        check_range(&mut report, "steer_deg", steer);
        report.finish().map_err(RequestError::Invalid)?;
        let (Some(car), Some(u)) = (car, self.u) else {
            // `finish` passed, so every part was given and valid; be safe regardless.
            return Err(RequestError::Internal("incomplete ymd request".to_owned()));
        };
        let grid = |r: AngleRange| StepRange {
            from: r.from,
            to: r.to,
            step: r.step,
        };
        let request = YmdRequest {
            setup: car.setup,
            u,
            ax_pseudo: self.ax_pseudo.unwrap_or(0.0),
            beta_deg: grid(beta),
            steer_deg: grid(steer),
        };
        check_solve_count(request.point_count(), max_solves)?;
        Ok(ValidatedYmd {
            request,
            wheels: self.wheels.unwrap_or(false),
            saved: car.saved,
        })
    }
}

/// Writes the grids' bounds into the document and closes their objects (`range_object`
/// refuses any member but `from`, `to` and `step`).
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::{AdditionalProperties, Schema};
    super::setup_rules::apply::<YmdBody>(doc);
    super::setup_rules::apply::<AngleRange>(doc);
    if let Some(RefOr::T(Schema::Object(range))) = doc
        .components
        .as_mut()
        .and_then(|c| c.schemas.get_mut("AngleRange"))
    {
        range.additional_properties = Some(Box::new(AdditionalProperties::FreeForm(false)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn paths(body: serde_json::Value) -> Vec<String> {
        match parse_ymd(body, 250_000, &SavedSetUps::default()) {
            Err(RequestError::Invalid(errors)) => errors.into_iter().map(|e| e.path).collect(),
            other => panic!("expected field errors, got {other:?}"),
        }
    }

    #[test]
    fn every_field_error_is_named() {
        let got = paths(json!({
            "preset": "formula",
            "u": 0,
            "beta_deg": {"from": 2, "to": 1, "step": 0.01},
            "longitudinal_acceleration": 9,
        }));
        assert_eq!(
            got,
            [
                "u",
                "longitudinal_acceleration",
                "beta_deg.step",
                "beta_deg.to",
            ]
        );
        assert_eq!(
            paths(json!({"preset": "formula", "u": 40,
                "beta_deg": {"from": -50, "to": 5, "step": 1},
                "steer_deg": {"from": -5, "to": 46, "step": 1}})),
            ["beta_deg.from", "steer_deg.to"]
        );
    }

    #[test]
    fn the_grid_is_bounded_by_the_solve_budget() {
        let body = json!({"preset": "formula", "u": 40,
            "beta_deg": {"from": -10, "to": 10, "step": 0.1},
            "steer_deg": {"from": -10, "to": 10, "step": 0.1}});
        assert_eq!(
            parse_ymd(body.clone(), 10_000, &SavedSetUps::default()),
            Err(RequestError::TooManySolves {
                asked: 201 * 201,
                limit: 10_000
            })
        );
        let ok = parse_ymd(body, 250_000, &SavedSetUps::default()).expect("within the budget");
        assert_eq!(ok.request.point_count(), 201 * 201);
        assert_eq!(ok.request.deltas()[100], 0.0);
    }
}
