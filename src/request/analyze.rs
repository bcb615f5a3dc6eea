//! The body of `/v1/setup/analyze`: a car, speeds and a lateral load, validated, and
//! the closed-form analysis of model.md section 9 (pure, no solve).

use serde::Deserialize;
use utoipa::ToSchema;

use super::body::{CarMembers, SetUpPatch, parse_body};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::validate::Report;
use super::{Range, RequestError};
use crate::analysis::{self, Lateral, SetUpAnalysis};
use crate::setup::SetUp;

/// Most speeds one analysis may list (in each of `speeds` and `speeds_kmh`).
pub const MAX_SPEEDS: usize = 1000;
/// Speeds of an analysis, m/s.
pub const SPEED_MS: Range = Range::between(0.0, 540.0, "m/s");
/// Speeds of an analysis, km/h.
pub const SPEED_KMH: Range = Range::between(0.0, 540.0, "km/h");
/// Lateral acceleration of an analysis, m/s².
pub const LATERAL_ACCELERATION: Range = Range::between(-100.0, 100.0, "m/s²");
/// Lateral force of an analysis, N.
pub const LATERAL_FORCE: Range = Range::between(-1e6, 1e6, "N");

/// Body of `POST /v1/setup/analyze`: a car (exactly one of `setup` and `preset`, the
/// preset optionally with a `patch`), optional speeds and optionally one of a lateral
/// acceleration and a lateral force (at G, split between the axles as the static
/// weight is, N_X = 0).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AnalyzeBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Speeds for the aerodynamic loads, m/s.
    pub speeds: Option<Vec<f64>>,
    /// The same in km/h (merged with `speeds`).
    pub speeds_kmh: Option<Vec<f64>>,
    /// Lateral acceleration a_y, m/s² (Y = m a_y).
    pub lateral_acceleration: Option<f64>,
    /// Lateral force Y at G, N.
    pub lateral_force: Option<f64>,
}

impl Ruled for AnalyzeBody {
    const COMPONENT: &'static str = "AnalyzeBody";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "lateral_acceleration",
            range: LATERAL_ACCELERATION,
            get: |b| b.lateral_acceleration,
        },
        FieldRule {
            name: "lateral_force",
            range: LATERAL_FORCE,
            get: |b| b.lateral_force,
        },
    ];
    const LISTS: &'static [ListRule<Self>] = &[
        ListRule {
            name: "speeds",
            min_items: 0,
            max_items: MAX_SPEEDS,
            item: SPEED_MS,
            get: |b| b.speeds.as_deref(),
        },
        ListRule {
            name: "speeds_kmh",
            min_items: 0,
            max_items: MAX_SPEEDS,
            item: SPEED_KMH,
            get: |b| b.speeds_kmh.as_deref(),
        },
    ];
}

/// The analysis of a request body, as `/v1/setup/analyze` answers it, and the saved
/// version it analysed (`saved` holds the versions the body names).
pub fn analyze_json(
    body: serde_json::Value,
    saved: &SavedSetUps,
) -> Result<(SetUpAnalysis, Option<SavedRef>), RequestError> {
    parse_body::<AnalyzeBody>(body)?.analyze(saved)
}

impl AnalyzeBody {
    /// The analysis and the saved version analysed, or every range and consistency
    /// error of the body.
    pub fn analyze(
        self,
        saved: &SavedSetUps,
    ) -> Result<(SetUpAnalysis, Option<SavedRef>), RequestError> {
        let mut report = Report::default();
        report.rules("", &self);
        if self.lateral_acceleration.is_some() && self.lateral_force.is_some() {
            report.push(
                "lateral_force",
                "give either `lateral_acceleration` or `lateral_force`, not both",
            );
        }
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        report.finish().map_err(RequestError::Invalid)?;
        let Some(car) = car else {
            return Err(RequestError::Internal("analysis without a car".to_owned()));
        };
        // `speeds` (m/s) and `speeds_kmh` (km/h), merged in increasing order.
        let mut speeds: Vec<f64> = self.speeds.unwrap_or_default();
        speeds.extend(self.speeds_kmh.unwrap_or_default().iter().map(|v| v / 3.6));
        speeds.sort_by(f64::total_cmp);
        let lateral = match (self.lateral_acceleration, self.lateral_force) {
            (Some(a), _) => Some(Lateral::Acceleration(a)),
            (None, Some(y)) => Some(Lateral::Force(y)),
            (None, None) => None,
        };
        Ok((analysis::analyze(&car.setup, &speeds, lateral), car.saved))
    }
}
