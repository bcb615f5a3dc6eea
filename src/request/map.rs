//! The body of `/v1/map` (and the grid of `/v1/compare`): the car, the grid with its
//! defaults, a_x^p and `wheels`, validated, with the solve count checked.

use serde::Deserialize;
use utoipa::ToSchema;

use super::body::{CarMembers, ResolvedSetUp, SetUpPatch, Speeds, SteerRange, parse_body};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::validate::{AY_LEVEL, Report, STEER_LINE};
use super::{Range, RequestError, validate_grid};
use crate::map::{MapRequest, QUANTITIES, Quantities};
use crate::setup::{Grid, SetUp, StepRange};

/// Most speeds a request may list, or a `{"from", "to", "step"}` range expand to.
pub const MAX_SPEEDS: usize = 10_000;
/// Most constant-steer lines a request may list.
pub const MAX_STEER_LINES: usize = 1_000;
/// Most constant-ã_y levels a request may list.
pub const MAX_AY_LEVELS: usize = 1_000;

/// The pseudo longitudinal acceleration a_x^p accepted, m/s².
pub const LONGITUDINAL_ACCELERATION: Range = Range::between(-5.0, 5.0, "m/s²");

/// Body of `POST /v1/map`. Give exactly one of `setup` and `preset` (the preset
/// optionally with a `patch`); every grid member defaults to the preset's grid (the
/// `formula` grid for a custom set-up).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MapBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id (`GET /v1/presets` lists them).
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Speeds of the constant-speed lines, m/s.
    pub speeds: Option<Speeds>,
    /// Road-wheel steer grid of the constant-speed lines, deg.
    pub steer_deg: Option<SteerRange>,
    /// Road-wheel steer of the constant-steer lines, deg; default every whole degree
    /// of the steer range.
    pub steer_lines_deg: Option<Vec<f64>>,
    /// Levels of the constant-lateral-acceleration lines, m/s².
    pub ay_levels: Option<Vec<f64>>,
    /// Pseudo longitudinal acceleration a_x^p, m/s² (+0.5 power-on, −0.5 power-off);
    /// default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
    /// Include per-wheel loads, slips and forces in the line columns; default false.
    pub wheels: Option<bool>,
    /// The point quantities the lines' columns carry, by name (`u`, `delta_deg`,
    /// `rho`, … as in `PointColumns`); default every one. A client that draws a few
    /// of the 34 has a fraction of the answer to read; each line's `limit` stays
    /// whole.
    #[schema(min_items = 1, max_items = 64)]
    pub points: Option<Vec<String>>,
}

/// The most names `points` may list (each quantity once, and some repeats).
pub const MAX_POINT_NAMES: usize = 64;

impl Ruled for MapBody {
    const COMPONENT: &'static str = "MapBody";
    const RULES: &'static [FieldRule<Self>] = &[FieldRule {
        name: "longitudinal_acceleration",
        range: LONGITUDINAL_ACCELERATION,
        get: |b| b.ax_pseudo,
    }];
    const LISTS: &'static [ListRule<Self>] =
        &grid_lists::<Self>(|b| b.steer_lines_deg.as_deref(), |b| b.ay_levels.as_deref());
}

/// The rules of a body's grid lists (`steer_lines_deg`, `ay_levels`): their most items
/// and their items' ranges, which [`validate_grid`] checks again on the grid built
/// from them (the same constants, so an item out of range is reported once).
pub const fn grid_lists<T>(
    steer_lines_deg: fn(&T) -> Option<&[f64]>,
    ay_levels: fn(&T) -> Option<&[f64]>,
) -> [ListRule<T>; 2] {
    [
        ListRule {
            name: "steer_lines_deg",
            min_items: 0,
            max_items: MAX_STEER_LINES,
            item: STEER_LINE,
            get: steer_lines_deg,
        },
        ListRule {
            name: "ay_levels",
            min_items: 0,
            max_items: MAX_AY_LEVELS,
            item: AY_LEVEL,
            get: ay_levels,
        },
    ]
}

/// A parsed, validated map request: what to compute and whether the answer has
/// per-wheel data.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedMap {
    /// The set-up, grid and a_x^p.
    pub request: MapRequest,
    /// Per-wheel loads, slips and forces in the answer.
    pub wheels: bool,
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
    /// The point quantities the answer's lines carry.
    pub quantities: Quantities,
}

/// A `/v1/map` body read and validated, the solve count checked against `max_solves`;
/// `saved` holds the saved versions it names (empty without a library).
pub fn parse_map(
    body: serde_json::Value,
    max_solves: u64,
    saved: &SavedSetUps,
) -> Result<ValidatedMap, RequestError> {
    parse_body::<MapBody>(body)?.validate(max_solves, saved)
}

impl MapBody {
    /// Every range and consistency error of the body, then the solve count against
    /// `max_solves`; `saved` holds the saved versions the body names.
    pub fn validate(
        self,
        max_solves: u64,
        saved: &SavedSetUps,
    ) -> Result<ValidatedMap, RequestError> {
        let mut report = Report::default();
        // The body's own rules, reported after the grid's (which repeat some of
        // them) so that the grid's errors keep its members' order.
        let mut rules = Report::default();
        rules.rules("", &self);
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        let grid = GridMembers {
            speeds: self.speeds,
            steer_deg: self.steer_deg,
            steer_lines_deg: self.steer_lines_deg,
            ay_levels: self.ay_levels,
        }
        .resolve(default_grid(car.as_ref()), &mut report);
        let quantities = point_quantities(self.points.as_deref(), &mut report);
        if let Err(errors) = rules.finish() {
            report.absorb_new(errors);
        }
        report.finish().map_err(RequestError::Invalid)?;
        let (Some(car), Some(grid)) = (car, grid) else {
            // `finish` passed, so the car and the grid were resolved; be safe regardless.
            return Err(RequestError::Internal(
                "request has no car or grid".to_owned(),
            ));
        };
        let wheels = self.wheels.unwrap_or(false);
        check_solve_count(grid.solve_count(wheels), max_solves)?;
        Ok(ValidatedMap {
            request: MapRequest {
                setup: car.setup,
                grid,
                ax_pseudo: self.ax_pseudo.unwrap_or(0.0),
            },
            wheels,
            saved: car.saved,
            quantities,
        })
    }
}

/// The quantities `points` names (every one without it); its errors go to `report`.
fn point_quantities(points: Option<&[String]>, report: &mut Report) -> Quantities {
    let Some(names) = points else {
        return Quantities::ALL;
    };
    if names.is_empty() || names.len() > MAX_POINT_NAMES {
        report.push(
            "points",
            format!(
                "must name 1 to {MAX_POINT_NAMES} point quantities (got {}); leave it out for all of them",
                names.len()
            ),
        );
        return Quantities::ALL;
    }
    match Quantities::named(names.iter().map(String::as_str)) {
        Ok(quantities) => quantities,
        Err((k, name)) => {
            report.push(
                format!("points[{k}]"),
                format!(
                    "{name:?} is not a point quantity; one of {}",
                    QUANTITIES.join(", ")
                ),
            );
            Quantities::ALL
        }
    }
}

/// The optional grid members of a request (`speeds`, `steer_deg`, `steer_lines_deg`,
/// `ay_levels`), before defaults are filled in.
pub struct GridMembers {
    /// Speeds, m/s.
    pub speeds: Option<Speeds>,
    /// Steer grid, deg.
    pub steer_deg: Option<SteerRange>,
    /// Constant-steer lines, deg.
    pub steer_lines_deg: Option<Vec<f64>>,
    /// Constant-ã_y levels, m/s².
    pub ay_levels: Option<Vec<f64>>,
}

impl GridMembers {
    /// The grid, with what the request left out taken from `defaults`; its violations
    /// are recorded in `report` (then `None`). The body's rules have already reported
    /// lists over their length (checked here with the defaults in their place, so their
    /// items are never looked at) and items out of range (reported once).
    pub fn resolve(self, defaults: Grid, report: &mut Report) -> Option<Grid> {
        let before = report.len();
        let within = |list: Option<Vec<f64>>, max: usize| list.filter(|l| l.len() <= max);
        let speeds = match self.speeds {
            Some(speeds) => speeds.values("speeds", MAX_SPEEDS, report),
            None => Some(defaults.speeds.clone()),
        };
        let steer_deg: Option<StepRange> = self.steer_deg.map(Into::into);
        let steer_lines_deg = match (within(self.steer_lines_deg, MAX_STEER_LINES), &steer_deg) {
            (Some(lines), _) => lines,
            // A steer grid without steer lines: a line at every whole degree of it
            // (within the lines' range: a steer grid beyond it is its own error).
            (None, Some(range)) => range
                .whole_units()
                .into_iter()
                .filter(|&delta| STEER_LINE.contains(delta))
                .collect(),
            (None, None) => defaults.steer_lines_deg.clone(),
        };
        let grid = Grid {
            speeds: speeds.clone().unwrap_or(defaults.speeds),
            steer_deg: steer_deg.unwrap_or(defaults.steer_deg),
            steer_lines_deg,
            ay_levels: within(self.ay_levels, MAX_AY_LEVELS).unwrap_or(defaults.ay_levels),
        };
        if let Err(errors) = validate_grid(&grid) {
            report.absorb_new(errors);
        }
        (speeds.is_some() && report.len() == before).then_some(grid)
    }
}

/// The grid defaults of a request's car: its preset's grid, else the `formula` grid
/// (also when the car itself was wrong, so the grid is still checked).
pub fn default_grid(car: Option<&ResolvedSetUp>) -> Grid {
    match car {
        Some(car) => car.default_grid.clone(),
        None => crate::setup::preset("formula")
            .map(|p| p.grid.clone())
            .unwrap_or_else(|| Grid {
                speeds: vec![],
                steer_deg: StepRange {
                    from: 0.0,
                    to: 1.0,
                    step: 1.0,
                },
                steer_lines_deg: vec![],
                ay_levels: vec![],
            }),
    }
}

/// [`RequestError::TooManySolves`] when `asked` exceeds `limit`.
pub fn check_solve_count(asked: u64, limit: u64) -> Result<(), RequestError> {
    if asked > limit {
        Err(RequestError::TooManySolves { asked, limit })
    } else {
        Ok(())
    }
}
