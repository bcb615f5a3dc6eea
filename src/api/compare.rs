//! `POST /v1/compare`: several set-ups (or one car in several conditions) on one
//! grid, each a full MAP, with per-speed differences to the first entry.

use axum::extract::State;
use axum::response::Response;
use serde::Serialize;

use super::access::Credentials;
use super::body::JsonBody;
use super::cache::{CacheStatus, compute_cached};
use super::error::AppError;
use super::error::MapErrors;
use super::map::{MapResponse, map_body};
use super::openapi::StreamLine;
use super::{AppState, JobContext, Solves, saved, stream};
use crate::map::Quantities;
use crate::map::compare::Entry;
use crate::map::{self, Difference, Map, Stats, line_count};
use crate::request::compare::CompareBody;
use crate::request::compare::{ComparisonEntry, ValidatedComparison, parse_compare};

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
    differences: Vec<Difference>,
    /// Counts over all entries (the sum of their computation times).
    stats: Stats,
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
    let entry = |(e, map): (&'a ComparisonEntry, &'a Map)| Entry {
        label: &e.label,
        request: &e.request,
        map,
    };
    let mut entries = parsed.entries.iter().zip(maps).map(entry);
    let baseline = entries.next();
    CompareResponse {
        differences: baseline
            .map(|b| entries.map(|e| Difference::new(e, b)).collect())
            .unwrap_or_default(),
        entries: parsed
            .entries
            .iter()
            .zip(maps)
            .map(|(e, m)| EntryOut {
                label: &e.label,
                longitudinal_acceleration: e.request.ax_pseudo,
                map: map_body(
                    &e.request,
                    m,
                    parsed.wheels,
                    Quantities::ALL,
                    e.saved.as_ref(),
                ),
            })
            .collect(),
        stats: Stats::total(maps.iter().map(|m| &m.stats)),
    }
}

/// Several set-ups, or one car in several conditions (power-off, steady, power-on),
/// on one grid: every entry's MAP and, per speed, the difference of each other entry's
/// limit ã_y and curvature gain to the first entry's. An entry may name a saved
/// version (`"saved": "name@3"`), fetched once per distinct address; its MAP's
/// provenance names it.
#[utoipa::path(post, path = "/v1/compare", tag = "maps", request_body = CompareBody, responses(
        (status = 200, description = "The comparison", body = CompareResponse,
            headers(("X-Gripmap-Cache" = CacheStatus, description = "Whether the answer came from the cache of answers naming saved versions"))),
        MapErrors,
))]
pub async fn post_compare(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let (input, key) = saved::cacheable_input(&state, &credentials, body, "/v1/compare").await?;
    compute_cached(&state, key, move |job| {
        let parsed = read_compare(input, max_solves)?;
        let solves = Solves(planned_solves(&parsed));
        let maps = compute_all(&parsed, job, &|_, _| {})?;
        Ok((solves, render(&parsed, &maps)?))
    })
    .await
}

/// The comparison as NDJSON: progress over all entries' lines, then `{"result": …}`
/// (the body of `/v1/compare`) or `{"error": …}`.
#[utoipa::path(post, path = "/v1/compare/stream", tag = "maps", request_body = CompareBody, responses(
        (status = 200, description = "NDJSON lines", content_type = "application/x-ndjson", body = StreamLine),
        MapErrors,
))]
pub async fn post_compare_stream(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let input = saved::input(&state, &credentials, body).await?;
    let prepare = move || {
        let parsed = read_compare(input, max_solves)?;
        let solves = planned_solves(&parsed);
        Ok((parsed, solves))
    };
    stream::respond(&state, prepare, move |parsed, job, progress, out| {
        let maps = compute_all(&parsed, job, progress)?;
        render_into(&parsed, &maps, out)
    })
    .await
}

/// A comparison body read and validated in the job, with the saved versions it
/// names.
fn read_compare(input: saved::Input, max_solves: u64) -> Result<ValidatedComparison, AppError> {
    let (value, saved) = input.read()?;
    Ok(parse_compare(value, max_solves, &saved)?)
}

/// The solves every entry's grid asks for, for the request log.
fn planned_solves(parsed: &ValidatedComparison) -> u64 {
    parsed
        .entries
        .iter()
        .map(|e| e.request.grid.solve_count(false))
        .sum()
}
