//! `POST /v1/compare`: several set-ups (or one car in several conditions) on one
//! grid, each a full MAP, with per-speed differences to the first entry.

use axum::Extension;
use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::body::JsonBody;
use super::error::AppError;
use super::error::MapErrors;
use super::map::{MapResponse, map_body};
use super::openapi::StreamLine;
use super::{AppState, JobContext, Solves, compute, stream};
use crate::map::{self, Map, MapRequest, line_count};
use crate::request::compare::CompareBody;
use crate::request::compare::{ValidatedComparison, parse_compare};

/// The MAPs of every entry, in order, with progress over all their lines.
fn compute_all(
    parsed: &ValidatedComparison,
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

fn render(parsed: &ValidatedComparison, maps: &[Map]) -> Result<Vec<u8>, AppError> {
    serde_json::to_vec(&body(parsed, maps))
        .map_err(|e| AppError::internal(format!("serialising the comparison: {e}")))
}

/// The comparison as a stream's result.
fn render_into(
    parsed: &ValidatedComparison,
    maps: &[Map],
    out: &mut stream::ResultWriter,
) -> Result<(), AppError> {
    stream::write_json(out, &body(parsed, maps))
}

/// The body of `/v1/compare`.
fn body<'a>(parsed: &'a ValidatedComparison, maps: &'a [Map]) -> CompareResponse<'a> {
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
                longitudinal_acceleration: e.request.ax_pseudo,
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
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let (solves, bytes) = compute(&state, move |job| {
        let parsed = parse_compare(body.value()?, max_solves)?;
        let solves = Solves(planned_solves(&parsed));
        let maps = compute_all(&parsed, job, &|_, _| {})?;
        Ok((solves, render(&parsed, &maps)?))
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
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let prepare = move || {
        let parsed = parse_compare(body.value()?, max_solves)?;
        let solves = planned_solves(&parsed);
        Ok((parsed, solves))
    };
    stream::respond(&state, prepare, move |parsed, job, progress, out| {
        let maps = compute_all(&parsed, job, progress)?;
        render_into(&parsed, &maps, out)
    })
    .await
}

/// The solves every entry's grid asks for, for the request log.
fn planned_solves(parsed: &ValidatedComparison) -> u64 {
    parsed
        .entries
        .iter()
        .map(|e| e.request.grid.solve_count(false))
        .sum()
}
