//! The body of `/v1/compare`: 2 to 6 entries (a label, a car, a_x^p) on one grid,
//! validated, with the solve count of all entries checked.

use serde::Deserialize;
use utoipa::ToSchema;

use super::RequestError;
use super::body::{CarMembers, SetUpPatch, Speeds, SteerRange, parse_body};
use super::map::{
    GridMembers, LONGITUDINAL_ACCELERATION, check_solve_count, default_grid, grid_lists,
};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::validate::Report;
use crate::map::MapRequest;
use crate::setup::SetUp;

/// Entries a comparison may have: a baseline and up to five others.
pub const ENTRIES: std::ops::RangeInclusive<usize> = 2..=6;
/// Longest label, characters.
pub const MAX_LABEL: usize = 60;

/// Body of `POST /v1/compare`: 2 to 6 entries on one grid; the first is the
/// baseline. Grid members default to the first entry's preset grid.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CompareBody {
    /// The cars compared, the baseline first.
    pub entries: Vec<CompareEntry>,
    /// Speeds of the constant-speed lines, m/s.
    pub speeds: Option<Speeds>,
    /// Road-wheel steer grid, deg.
    pub steer_deg: Option<SteerRange>,
    /// Road-wheel steer of the constant-steer lines, deg; default every whole degree
    /// of the steer range.
    pub steer_lines_deg: Option<Vec<f64>>,
    /// Levels of the constant-lateral-acceleration lines, m/s².
    pub ay_levels: Option<Vec<f64>>,
    /// Include per-wheel data in the line columns; default false.
    pub wheels: Option<bool>,
}

/// One entry of a comparison: a car and its condition. Give exactly one of `setup`
/// and `preset` (the preset optionally with a `patch`).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CompareEntry {
    /// Label, 1–60 characters; default `A`, `B`, … by position.
    pub label: Option<String>,
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Pseudo longitudinal acceleration a_x^p of this entry, m/s²; default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
}

impl Ruled for CompareBody {
    const COMPONENT: &'static str = "CompareBody";
    const RULES: &'static [FieldRule<Self>] = &[];
    const LISTS: &'static [ListRule<Self>] =
        &grid_lists::<Self>(|b| b.steer_lines_deg.as_deref(), |b| b.ay_levels.as_deref());
}

impl Ruled for CompareEntry {
    const COMPONENT: &'static str = "CompareEntry";
    const RULES: &'static [FieldRule<Self>] = &[FieldRule {
        name: "longitudinal_acceleration",
        range: LONGITUDINAL_ACCELERATION,
        get: |e| e.ax_pseudo,
    }];
}

/// One validated entry of a comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct ComparisonEntry {
    /// Its label, 1–60 characters.
    pub label: String,
    /// Its set-up, the shared grid and its own a_x^p.
    pub request: MapRequest,
    /// The saved version its set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

/// A validated comparison: 2 to 6 entries on one grid, the first the baseline.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedComparison {
    /// The entries, in request order.
    pub entries: Vec<ComparisonEntry>,
    /// Per-wheel data in the answer.
    pub wheels: bool,
}

/// A `/v1/compare` body read and validated, the solve count of all entries checked
/// against `max_solves`.
pub fn parse_compare(
    body: serde_json::Value,
    max_solves: u64,
    saved: &SavedSetUps,
) -> Result<ValidatedComparison, RequestError> {
    parse_body::<CompareBody>(body)?.validate(max_solves, saved)
}

impl CompareBody {
    /// The entry count first (a long list is one error, its entries unread), then
    /// every range and consistency error, then the solve count of all entries.
    pub fn validate(
        self,
        max_solves: u64,
        saved: &SavedSetUps,
    ) -> Result<ValidatedComparison, RequestError> {
        let mut report = Report::default();
        let n = self.entries.len();
        if !ENTRIES.contains(&n) {
            report.push(
                "entries",
                format!(
                    "must hold {} to {} entries (got {n})",
                    ENTRIES.start(),
                    ENTRIES.end()
                ),
            );
        }
        // The body's own rules, reported after the grid's (which repeat some of
        // them) so that the grid's errors keep its members' order.
        let mut rules = Report::default();
        rules.rules("", &self);
        let entries = if ENTRIES.contains(&n) {
            self.entries
        } else {
            Vec::new()
        };
        let mut resolved = Vec::with_capacity(entries.len());
        for (k, entry) in entries.into_iter().enumerate() {
            let prefix = format!("entries[{k}]");
            report.rules(&prefix, &entry);
            let label = match entry.label {
                Some(l) if (1..=MAX_LABEL).contains(&l.chars().count()) => Some(l),
                Some(_) => {
                    report.push(
                        format!("{prefix}.label"),
                        format!("must be 1 to {MAX_LABEL} characters long"),
                    );
                    None
                }
                None => Some(char::from(b'A' + (k % 26) as u8).to_string()),
            };
            let car = CarMembers {
                setup: entry.setup,
                preset: entry.preset,
                saved: entry.saved,
                patch: entry.patch,
                versions: saved,
            }
            .resolve(&prefix, &mut report)?;
            if let (Some(label), Some(car)) = (label, car) {
                resolved.push((label, car, entry.ax_pseudo.unwrap_or(0.0)));
            }
        }
        let first_car = resolved.first().map(|(_, car, _)| car);
        let grid = GridMembers {
            speeds: self.speeds,
            steer_deg: self.steer_deg,
            steer_lines_deg: self.steer_lines_deg,
            ay_levels: self.ay_levels,
        }
        .resolve(default_grid(first_car), &mut report);
        if let Err(errors) = rules.finish() {
            report.absorb_new(errors);
        }
        report.finish().map_err(RequestError::Invalid)?;
        let Some(grid) = grid else {
            return Err(RequestError::Internal(
                "comparison without a grid".to_owned(),
            ));
        };
        let wheels = self.wheels.unwrap_or(false);
        let asked = grid
            .solve_count(wheels)
            .saturating_mul(resolved.len() as u64);
        check_solve_count(asked, max_solves)?;
        let entries = resolved
            .into_iter()
            .map(|(label, car, ax_pseudo)| ComparisonEntry {
                label,
                request: MapRequest {
                    setup: car.setup,
                    grid: grid.clone(),
                    ax_pseudo,
                },
                saved: car.saved,
            })
            .collect();
        Ok(ValidatedComparison { entries, wheels })
    }
}
