//! The body of `/v1/map` (and each grid of `/v1/compare`): the set-up, the grid with
//! its defaults, a_x^p and `wheels`, validated, with the solve count checked.

use super::validate_grid;
use super::{Fields, Range, RequestError, ResolvedSetUp};
use crate::map::MapRequest;
use crate::setup::{Grid, StepRange};

/// Members a map request may have.
pub const MEMBERS: &[&str] = &[
    "setup",
    "preset",
    "patch",
    "speeds",
    "steer_deg",
    "steer_lines_deg",
    "ay_levels",
    "longitudinal_acceleration",
    "wheels",
];

/// Most speeds a request may list, or a `{"from", "to", "step"}` range expand to.
pub const MAX_SPEEDS: usize = 10_000;
/// Most constant-steer lines a request may list.
pub const MAX_STEER_LINES: usize = 1_000;
/// Most constant-ã_y levels a request may list.
pub const MAX_AY_LEVELS: usize = 1_000;

/// The pseudo longitudinal acceleration a_x^p accepted, m/s².
pub const LONGITUDINAL_ACCELERATION: Range = Range::between(-5.0, 5.0, "m/s²");

/// A parsed, validated map request: what to compute and whether the answer has
/// per-wheel data.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedMap {
    /// The set-up, grid and a_x^p.
    pub request: MapRequest,
    /// Per-wheel loads, slips and forces in the answer.
    pub wheels: bool,
}

/// A `/v1/map` body taken apart and validated: every failing member, then the solve
/// count against `max_solves`.
pub fn parse_map(body: serde_json::Value, max_solves: u64) -> Result<ValidatedMap, RequestError> {
    let mut fields = Fields::new(body, MEMBERS)?;
    let car = fields.take_car()?;
    let grid = GridParts::take(&mut fields);
    let ax = take_longitudinal_acceleration(&mut fields);
    let wheels: Option<bool> = fields.take("wheels");
    let grid = grid.resolve(default_grid(car.as_ref()), &mut fields);
    fields.check()?;
    let (Some(car), Some(grid)) = (car, grid) else {
        // `check` passed, so the car and the grid were resolved; be safe regardless.
        return Err(RequestError::Internal(
            "request has no car or grid".to_owned(),
        ));
    };
    let wheels = wheels.unwrap_or(false);
    check_solve_count(grid.solve_count(wheels), max_solves)?;
    Ok(ValidatedMap {
        request: MapRequest {
            setup: car.setup,
            grid,
            ax_pseudo: ax.unwrap_or(0.0),
        },
        wheels,
    })
}

/// The optional grid members of a request (`speeds`, `steer_deg`, `steer_lines_deg`,
/// `ay_levels`), before defaults are filled in.
pub struct GridParts {
    speeds: Option<Vec<f64>>,
    steer_deg: Option<StepRange>,
    steer_lines_deg: Option<Vec<f64>>,
    ay_levels: Option<Vec<f64>>,
}

impl GridParts {
    /// Takes the grid members out of `fields`.
    pub fn take(fields: &mut Fields) -> Self {
        Self {
            speeds: fields.take_values("speeds", MAX_SPEEDS),
            steer_deg: fields.take_range("steer_deg"),
            steer_lines_deg: fields.take_list("steer_lines_deg", MAX_STEER_LINES),
            ay_levels: fields.take_list("ay_levels", MAX_AY_LEVELS),
        }
    }

    /// The grid, with what the request left out taken from `defaults`; its
    /// violations are recorded in `fields` (then `None`).
    pub fn resolve(self, defaults: Grid, fields: &mut Fields) -> Option<Grid> {
        let steer_lines_deg = match (self.steer_lines_deg, &self.steer_deg) {
            (Some(lines), _) => lines,
            // A steer grid without steer lines: a line at every whole degree of it.
            (None, Some(range)) => range.whole_units(),
            (None, None) => defaults.steer_lines_deg,
        };
        let grid = Grid {
            speeds: self.speeds.unwrap_or(defaults.speeds),
            steer_deg: self.steer_deg.unwrap_or(defaults.steer_deg),
            steer_lines_deg,
            ay_levels: self.ay_levels.unwrap_or(defaults.ay_levels),
        };
        match validate_grid(&grid) {
            Ok(()) => Some(grid),
            Err(errors) => {
                fields.absorb("", errors);
                None
            }
        }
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

/// The optional `longitudinal_acceleration` member, m/s², within ±5.
pub fn take_longitudinal_acceleration(fields: &mut Fields) -> Option<f64> {
    fields.take_number("longitudinal_acceleration", &LONGITUDINAL_ACCELERATION)
}

/// [`RequestError::TooManySolves`] when `asked` exceeds `limit`.
pub fn check_solve_count(asked: u64, limit: u64) -> Result<(), RequestError> {
    if asked > limit {
        Err(RequestError::TooManySolves { asked, limit })
    } else {
        Ok(())
    }
}
