//! `POST /v1/compare`: several set-ups (or one car in several conditions) on one
//! grid, each a full MAP, with per-speed differences to the first entry.

use axum::Extension;
use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::body::{Fields, JsonBody};
use super::error::AppError;
use super::error::MapErrors;
use super::map::{
    GridParts, MapResponse, check_solve_count, default_grid, map_body, solve_count,
    take_longitudinal_acceleration,
};
use super::openapi::{CompareBody, StreamLine};
use super::{AppState, JobContext, Solves, compute, stream};
use crate::map::{self, Map, MapRequest, line_count};

/// Members a compare request may have.
pub(crate) const MEMBERS: &[&str] = &[
    "entries",
    "speeds",
    "steer_deg",
    "steer_lines_deg",
    "ay_levels",
    "wheels",
];
/// Members of one entry.
pub(crate) const ENTRY_MEMBERS: &[&str] =
    &["label", "setup", "preset", "longitudinal_acceleration"];
/// Entries a comparison may have: a baseline and up to five others.
pub const ENTRIES: std::ops::RangeInclusive<usize> = 2..=6;
/// Longest label, characters.
const MAX_LABEL: usize = 60;

/// One parsed entry.
struct Entry {
    label: String,
    request: MapRequest,
}

/// A parsed, validated comparison.
struct Parsed {
    entries: Vec<Entry>,
    wheels: bool,
}

fn parse(body: serde_json::Value, max_solves: u64) -> Result<Parsed, AppError> {
    let mut fields = Fields::new(body, MEMBERS)?;
    // The count is checked before any entry is looked at (a long list is one error).
    let given = fields.has("entries");
    if let Some(n) = fields.array_len("entries")
        && !ENTRIES.contains(&n)
    {
        fields.error("entries", entries_message(n));
        fields.discard("entries");
    }
    let mut k = 0;
    let entries = fields.take_each("entries", ENTRY_MEMBERS, |entry| {
        let default_label = char::from(b'A' + (k % 26) as u8).to_string();
        k += 1;
        let label = match entry.take::<String>("label") {
            Some(l) if (1..=MAX_LABEL).contains(&l.chars().count()) => Some(l),
            Some(_) => {
                entry.error("label", format!("must be 1 to {MAX_LABEL} characters long"));
                None
            }
            None if entry.has("label") => None,
            None => Some(default_label),
        };
        let car = entry.take_car()?;
        let ax = take_longitudinal_acceleration(entry);
        Ok(label
            .zip(car)
            .map(|(label, car)| (label, car, ax.unwrap_or(0.0))))
    })?;
    let grid = GridParts::take(&mut fields);
    let wheels: Option<bool> = fields.take("wheels");
    let first_car = entries
        .as_ref()
        .and_then(|e| e.first())
        .map(|(_, car, _)| car);
    let grid = grid.resolve(default_grid(first_car), &mut fields);
    if !given {
        fields.error("entries", "missing: a list of 2 to 6 entries");
    }
    fields.check()?;
    let (entries, Some(grid)) = (entries.unwrap_or_default(), grid) else {
        return Err(AppError::internal("comparison without a grid"));
    };
    let asked = solve_count(&grid).saturating_mul(entries.len() as u64);
    check_solve_count(asked, max_solves)?;
    let entries = entries
        .into_iter()
        .map(|(label, car, ax)| Entry {
            label,
            request: MapRequest {
                setup: car.setup,
                grid: grid.clone(),
                longitudinal_acceleration: ax,
            },
        })
        .collect();
    Ok(Parsed {
        entries,
        wheels: wheels.unwrap_or(false),
    })
}

/// The error of a list of `n` entries, outside [`ENTRIES`].
fn entries_message(n: usize) -> String {
    format!(
        "must hold {} to {} entries (got {n})",
        ENTRIES.start(),
        ENTRIES.end()
    )
}

/// The MAPs of every entry, in order, with progress over all their lines.
fn compute_all(
    parsed: &Parsed,
    job: &JobContext,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<Map>, AppError> {
    let total: usize = parsed
        .entries
        .iter()
        .map(|e| line_count(&e.request.grid))
        .sum();
    let mut done = 0;
    let mut maps = Vec::with_capacity(parsed.entries.len());
    for entry in &parsed.entries {
        let offset = done;
        let m = map::compute(&entry.request, &|d, _| progress(offset + d, total), &|| {
            job.cancelled()
        })
        .map_err(|_| job.stop_reason())?;
        done += line_count(&entry.request.grid);
        maps.push(m);
    }
    Ok(maps)
}

/// Every entry's MAP and the differences to the baseline.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct CompareResponse<'a> {
    /// Every entry's MAP, in request order.
    entries: Vec<EntryOut<'a>>,
    /// One per entry after the first.
    differences: Vec<Difference<'a>>,
    /// Counts over all entries.
    stats: CompareStats,
}

/// One entry's MAP.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct EntryOut<'a> {
    /// The entry's label.
    label: &'a str,
    /// Its pseudo longitudinal acceleration, m/s².
    longitudinal_acceleration: f64,
    /// Its MAP (the body of `/v1/map`).
    map: MapResponse<'a>,
}

/// Per-speed differences of one entry to the baseline; null where a line has no value.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct Difference<'a> {
    /// This entry's label.
    label: &'a str,
    /// The baseline's label.
    baseline: &'a str,
    /// Speeds, m/s.
    u: Vec<f64>,
    /// This entry's limit ã_y per speed, m/s².
    limit_ay: Vec<Option<f64>>,
    /// Its limit ã_y minus the baseline's, m/s².
    limit_ay_diff: Vec<Option<f64>>,
    /// Its curvature gain ρ/δ at the grid's first non-zero δ, 1/(m rad).
    curvature_gain: Vec<Option<f64>>,
    /// Its curvature gain minus the baseline's, 1/(m rad).
    curvature_gain_diff: Vec<Option<f64>>,
}

/// Counts over all entries.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct CompareStats {
    /// Newton solves over all entries.
    solves: u64,
    /// Unverified requested points over all entries.
    failures: u64,
    /// Sum of the entries' computation times, ms.
    time_ms: f64,
}

/// Limit ã_y (m/s²) of every speed line.
fn limits(map: &Map) -> Vec<Option<f64>> {
    map.constant_speed
        .iter()
        .map(|l| l.limit.as_ref().map(|p| p.ay))
        .collect()
}

/// Curvature gain ρ/δ (1/(m rad)) of every speed line at the grid's first non-zero δ.
fn curvature_gains(map: &Map, request: &MapRequest) -> Vec<Option<f64>> {
    let deltas = request.grid.steer_deg.values();
    let first = deltas.iter().position(|&d| d != 0.0);
    map.constant_speed
        .iter()
        .map(|l| {
            let j = first?;
            let p = &l.points[(*l.grid.get(j)?)?];
            Some(p.rho / deltas[j].to_radians())
        })
        .collect()
}

fn minus(a: &[Option<f64>], b: &[Option<f64>]) -> Vec<Option<f64>> {
    a.iter().zip(b).map(|(a, b)| Some((*a)? - (*b)?)).collect()
}

fn render(parsed: &Parsed, maps: &[Map]) -> Result<Vec<u8>, AppError> {
    serde_json::to_vec(&body(parsed, maps))
        .map_err(|e| AppError::internal(format!("serialising the comparison: {e}")))
}

/// The comparison as a stream's result.
fn render_into(
    parsed: &Parsed,
    maps: &[Map],
    out: &mut stream::ResultWriter,
) -> Result<(), AppError> {
    stream::write_json(out, &body(parsed, maps))
}

/// The body of `/v1/compare`.
fn body<'a>(parsed: &'a Parsed, maps: &'a [Map]) -> CompareResponse<'a> {
    let base = (&parsed.entries[0], &maps[0]);
    let base_limits = limits(base.1);
    let base_gains = curvature_gains(base.1, &base.0.request);
    let differences = parsed.entries.iter().zip(maps).skip(1).map(|(entry, m)| {
        let limit_ay = limits(m);
        let curvature_gain = curvature_gains(m, &entry.request);
        Difference {
            label: &entry.label,
            baseline: &base.0.label,
            u: entry.request.grid.speeds.clone(),
            limit_ay_diff: minus(&limit_ay, &base_limits),
            curvature_gain_diff: minus(&curvature_gain, &base_gains),
            limit_ay,
            curvature_gain,
        }
    });
    CompareResponse {
        differences: differences.collect(),
        entries: parsed
            .entries
            .iter()
            .zip(maps)
            .map(|(e, m)| EntryOut {
                label: &e.label,
                longitudinal_acceleration: e.request.longitudinal_acceleration,
                map: map_body(&e.request, m, parsed.wheels),
            })
            .collect(),
        stats: CompareStats {
            solves: maps.iter().map(|m| m.stats.solves).sum(),
            failures: maps.iter().map(|m| m.stats.failures).sum(),
            time_ms: maps.iter().map(|m| m.stats.time_ms).sum(),
        },
    }
}

/// Several set-ups, or one car in several conditions (power-off, steady, power-on),
/// on one grid: every entry's MAP and, per speed, the difference of each other entry's
/// limit ã_y and curvature gain to the first entry's.
#[utoipa::path(post, path = "/v1/compare", tag = "maps", request_body = CompareBody, responses(
        (status = 200, description = "The comparison", body = CompareResponse),
        MapErrors,
))]
pub async fn post_compare(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<Response, AppError> {
    let parsed = parse(body, state.config.max_solves)?;
    let solves = Solves(planned_solves(&parsed));
    let bytes = compute(&state, move |job| {
        let maps = compute_all(&parsed, job, &|_, _| {})?;
        render(&parsed, &maps)
    })
    .await?;
    Ok((
        [(header::CONTENT_TYPE, "application/json")],
        Extension(solves),
        bytes,
    )
        .into_response())
}

/// The comparison as NDJSON: progress over all entries' lines, then `{"result": …}`
/// (the body of `/v1/compare`) or `{"error": …}`.
#[utoipa::path(post, path = "/v1/compare/stream", tag = "maps", request_body = CompareBody, responses(
        (status = 200, description = "NDJSON lines", content_type = "application/x-ndjson", body = StreamLine),
        MapErrors,
))]
pub async fn post_compare_stream(
    State(state): State<AppState>,
    JsonBody(body): JsonBody,
) -> Result<Response, AppError> {
    let parsed = parse(body, state.config.max_solves)?;
    let solves = planned_solves(&parsed);
    stream::respond(&state, solves, move |job, progress, out| {
        let maps = compute_all(&parsed, job, progress)?;
        render_into(&parsed, &maps, out)
    })
    .await
}

/// The solves every entry's grid asks for, for the request log.
fn planned_solves(parsed: &Parsed) -> u64 {
    parsed
        .entries
        .iter()
        .map(|e| super::map::solve_count(&e.request.grid))
        .sum()
}
