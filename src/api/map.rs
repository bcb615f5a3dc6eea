//! `POST /v1/map`: a whole MAP for a set-up or a preset.

use axum::Extension;
use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::body::{Car, Fields, JsonBody};
use super::error::AppError;
use super::error::MapErrors;
use super::openapi::{MapBody, StreamLine};
use super::{AppState, Solves, compute, stream};
use crate::map::{self, Map, MapRequest, Point, PointColumns};
use crate::request::Range;
use crate::request::validate_grid;
use crate::setup::{Grid, SetUp, StepRange};

/// Members a map request may have.
pub(crate) const MEMBERS: &[&str] = &[
    "setup",
    "preset",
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

/// A parsed, validated map request.
struct Parsed {
    request: MapRequest,
    wheels: bool,
}

fn parse(body: serde_json::Value, max_solves: u64) -> Result<Parsed, AppError> {
    let mut fields = Fields::new(body, MEMBERS)?;
    let car = fields.take_car()?;
    let grid = GridParts::take(&mut fields);
    let ax = take_longitudinal_acceleration(&mut fields);
    let wheels: Option<bool> = fields.take("wheels");
    let grid = grid.resolve(default_grid(car.as_ref()), &mut fields);
    fields.check()?;
    let (Some(car), Some(grid)) = (car, grid) else {
        // `check` passed, so the car and the grid were resolved; be safe regardless.
        return Err(AppError::internal("request has no car or grid"));
    };
    check_solve_count(solve_count(&grid), max_solves)?;
    Ok(Parsed {
        request: MapRequest {
            setup: car.setup,
            grid,
            longitudinal_acceleration: ax.unwrap_or(0.0),
        },
        wheels: wheels.unwrap_or(false),
    })
}

/// The optional grid members of a request (`speeds`, `steer_deg`, `steer_lines_deg`,
/// `ay_levels`), before defaults are filled in.
pub(crate) struct GridParts {
    speeds: Option<Vec<f64>>,
    steer_deg: Option<StepRange>,
    steer_lines_deg: Option<Vec<f64>>,
    ay_levels: Option<Vec<f64>>,
}

impl GridParts {
    /// Takes the grid members out of `fields`.
    pub(crate) fn take(fields: &mut Fields) -> Self {
        Self {
            speeds: fields.take_values("speeds", MAX_SPEEDS),
            steer_deg: fields.take_range("steer_deg"),
            steer_lines_deg: fields.take_list("steer_lines_deg", MAX_STEER_LINES),
            ay_levels: fields.take_list("ay_levels", MAX_AY_LEVELS),
        }
    }

    /// The grid, with what the request left out taken from `defaults`; its
    /// violations are recorded in `fields` (then `None`).
    pub(crate) fn resolve(self, defaults: Grid, fields: &mut Fields) -> Option<Grid> {
        let steer_lines_deg = match (self.steer_lines_deg, &self.steer_deg) {
            (Some(lines), _) => lines,
            // A steer grid without steer lines: a line at every whole degree of it.
            (None, Some(range)) => whole_degrees(range.from, range.to),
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
pub(crate) fn default_grid(car: Option<&Car>) -> Grid {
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
pub(crate) fn take_longitudinal_acceleration(fields: &mut Fields) -> Option<f64> {
    fields.take_number("longitudinal_acceleration", &LONGITUDINAL_ACCELERATION)
}

/// 422 `too_many_solves` when `asked` exceeds `limit`.
pub(crate) fn check_solve_count(asked: u64, limit: u64) -> Result<(), AppError> {
    if asked > limit {
        Err(AppError::too_many_solves(asked, limit))
    } else {
        Ok(())
    }
}

/// Every whole degree in (from, to]; empty for a range that is not a valid steer range
/// (which `validate_grid` then reports).
fn whole_degrees(from: f64, to: f64) -> Vec<f64> {
    if !(from.is_finite() && to.is_finite() && from < to && to - from <= 360.0) {
        return Vec::new();
    }
    let first = from.floor() as i64 + 1;
    let last = to.floor() as i64;
    (first..=last).map(|d| d as f64).collect()
}

/// Solves a grid asks for: speeds × (steer grid values + steer lines + ay levels).
/// Call only on a validated grid (the steer range is then bounded).
pub fn solve_count(grid: &Grid) -> u64 {
    let per_speed =
        grid.steer_deg.values().len() + grid.steer_lines_deg.len() + grid.ay_levels.len();
    (grid.speeds.len() as u64).saturating_mul(per_speed as u64)
}

/// The body of a computed MAP.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct MapResponse<'a> {
    /// Constant-speed, constant-steer and constant-ã_y lines.
    lines: Lines,
    /// Vertices (ã_y m/s², lρ, handling_deg deg) at the grid points and triangles.
    handling_surface: &'a map::HandlingSurface,
    /// The physical-grip read-off (model.md section 8).
    physical_grip: &'a map::PhysicalGrip,
    /// Counts of the computation.
    stats: MapStats,
    /// What the MAP was computed from.
    provenance: Provenance<'a>,
}

/// The lines of a MAP.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct Lines {
    /// One line per requested speed, in increasing speed.
    constant_speed: Vec<SpeedLineOut>,
    /// One line per requested steer line.
    constant_steer: Vec<SteerLineOut>,
    /// One line per requested ã_y level.
    constant_ay: Vec<AyLineOut>,
}

/// A constant-speed line.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct SpeedLineOut {
    /// Forward speed, m/s.
    u: f64,
    /// Why the primary branch ends: `fold` (the car cannot hold a larger steer),
    /// `range` (end of the steer grid) or `no_solution`.
    end: &'static str,
    /// The point of largest ã_y on the primary branch, located to 1e-4 relative;
    /// null only when not even straight running solves.
    limit: Option<Point>,
    /// The limit is a lower bound: ã_y was still rising where the line ended.
    limit_is_bound: bool,
    /// The grid points reached, with the limit (and the fold) inserted in δ order.
    points: PointColumns,
}

/// A constant-steer line.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct SteerLineOut {
    /// Road-wheel steer, deg.
    delta_deg: f64,
    /// The primary-branch points at this δ, in increasing speed (speeds whose branch
    /// does not reach δ are absent).
    points: PointColumns,
}

/// A constant-ã_y line.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct AyLineOut {
    /// Lateral acceleration level, m/s².
    ay: f64,
    /// On each speed's primary branch the first point with u r = ay, in increasing
    /// speed (only speeds whose limit reaches the level).
    points: PointColumns,
}

/// Counts of the computation.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct MapStats {
    /// Newton solves made (continuation, refinement, requested points).
    solves: u64,
    /// Requested points on a branch that could not be verified (absent).
    failures: u64,
    /// Wall time of the computation, ms.
    time_ms: f64,
}

/// What the MAP was computed from.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct Provenance<'a> {
    /// The validated set-up, defaults filled in.
    setup: &'a SetUp,
    /// The grid, defaults filled in.
    grid: &'a Grid,
    /// Pseudo longitudinal acceleration a_x^p, m/s².
    longitudinal_acceleration: f64,
    /// The gripmap version.
    version: &'static str,
}

/// The response body of a computed MAP, compact JSON.
fn render(request: &MapRequest, map: &Map, wheels: bool) -> Result<Vec<u8>, AppError> {
    serde_json::to_vec(&map_body(request, map, wheels))
        .map_err(|e| AppError::internal(format!("serialising the MAP: {e}")))
}

/// The body of `/v1/map` for a computed MAP (also each entry of `/v1/compare`).
pub(crate) fn map_body<'a>(request: &'a MapRequest, map: &'a Map, wheels: bool) -> MapResponse<'a> {
    let lines = Lines {
        constant_speed: map
            .constant_speed
            .iter()
            .map(|line| SpeedLineOut {
                u: line.u,
                end: line.end.as_str(),
                limit: line.limit.clone(),
                limit_is_bound: line.limit_is_bound,
                points: PointColumns::new(&line.points, wheels),
            })
            .collect(),
        constant_steer: map
            .constant_steer
            .iter()
            .map(|line| SteerLineOut {
                delta_deg: line.delta_deg,
                points: PointColumns::new(&line.points, wheels),
            })
            .collect(),
        constant_ay: map
            .constant_ay
            .iter()
            .map(|line| AyLineOut {
                ay: line.ay,
                points: PointColumns::new(&line.points, wheels),
            })
            .collect(),
    };
    MapResponse {
        lines,
        handling_surface: &map.handling_surface,
        physical_grip: &map.physical_grip,
        stats: MapStats {
            solves: map.stats.solves,
            failures: map.stats.failures,
            time_ms: map.stats.time_ms,
        },
        provenance: Provenance {
            setup: &request.setup,
            grid: &request.grid,
            longitudinal_acceleration: request.longitudinal_acceleration,
            version: env!("CARGO_PKG_VERSION"),
        },
    }
}

/// A MAP request body computed on the calling thread, as `/v1/map` answers it: the
/// command line's `gripmap map` writes exactly what the service would.
pub fn compute_json(
    body: serde_json::Value,
    max_solves: u64,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<u8>, AppError> {
    let parsed = parse(body, max_solves)?;
    let map =
        map::compute(&parsed.request, progress, &|| false).map_err(|_| AppError::cancelled())?;
    render(&parsed.request, &map, parsed.wheels)
}

/// The whole MAP as one JSON body: constant-speed lines (each with its limit and why
/// it ends), constant-steer and constant-ã_y lines (columnar points), the handling
/// surface, the physical-grip read-off, counts and provenance.
#[utoipa::path(post, path = "/v1/map", tag = "maps", request_body = MapBody, responses(
        (status = 200, description = "The MAP", body = MapResponse),
        MapErrors,
))]
pub async fn post_map(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<Response, AppError> {
    let parsed = parse(body, state.config.max_solves)?;
    let solves = Solves(solve_count(&parsed.request.grid));
    let bytes = compute(&state, move |job| {
        let map = map::compute(&parsed.request, &|_, _| {}, &|| job.cancelled())
            .map_err(|_| job.stop_reason())?;
        render(&parsed.request, &map, parsed.wheels)
    })
    .await?;
    Ok((
        [(header::CONTENT_TYPE, "application/json")],
        Extension(solves),
        bytes,
    )
        .into_response())
}

/// The MAP as NDJSON: `{"progress": {"done", "total"}}` lines as speed lines finish,
/// then one `{"result": …}` (the body of `/v1/map`) or `{"error": …}`. Input errors
/// and a full queue are answered before streaming, as by `/v1/map`.
#[utoipa::path(post, path = "/v1/map/stream", tag = "maps", request_body = MapBody, responses(
        (status = 200, description = "NDJSON lines", content_type = "application/x-ndjson", body = StreamLine),
        MapErrors,
))]
pub async fn post_map_stream(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<Response, AppError> {
    let parsed = parse(body, state.config.max_solves)?;
    let solves = solve_count(&parsed.request.grid);
    stream::respond(&state, solves, move |job, progress, out| {
        let map = map::compute(&parsed.request, progress, &|| job.cancelled())
            .map_err(|_| job.stop_reason())?;
        stream::write_json(out, &map_body(&parsed.request, &map, parsed.wheels))
    })
    .await
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_degrees_exclude_from_and_include_to() {
        assert_eq!(whole_degrees(0.0, 3.0), vec![1.0, 2.0, 3.0]);
        assert_eq!(whole_degrees(0.5, 2.5), vec![1.0, 2.0]);
        assert!(whole_degrees(3.0, 1.0).is_empty());
        assert!(whole_degrees(0.0, f64::INFINITY).is_empty());
    }
}
