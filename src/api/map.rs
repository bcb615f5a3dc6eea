//! `POST /v1/map`: a whole MAP for a set-up or a preset.

use axum::extract::State;
use axum::response::Response;
use serde::Serialize;

use super::access::Credentials;
use super::body::JsonBody;
use super::cache::{CacheStatus, compute_cached};
use super::error::AppError;
use super::error::MapErrors;
use super::openapi::StreamLine;
use super::{AppState, JobContext, Solves, saved, stream};
use crate::map::{self, Columns, Map, MapRequest, Quantities};
use crate::request::map::parse_map;
use crate::request::map::{MapBody, ValidatedMap};
use crate::request::saved::{SavedRef, SavedSetUps};
use crate::setup::{Grid, SetUp};

// The domain's products, the lines' points transposed to columns, and the envelope.
/// The body of a computed MAP.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct MapResponse<'a> {
    /// Constant-speed, constant-steer and constant-ã_y lines.
    #[schema(value_type = map::Lines)]
    lines: map::Lines<Columns<'a>>,
    /// Vertices (ã_y m/s², lρ, handling_deg deg) at the grid points and triangles.
    handling_surface: &'a map::HandlingSurface,
    /// The physical-grip read-off (model.md section 8).
    physical_grip: &'a map::PhysicalGrip,
    /// The small-steer behaviour over speed: the exact curvature gain at δ = 0 and
    /// the characteristic (understeer) or critical (oversteer) speed.
    understeer: &'a map::UndersteerSummary,
    /// Counts of the computation.
    stats: &'a map::Stats,
    /// What the MAP was computed from.
    provenance: Provenance<'a>,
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
    /// The saved version the set-up is (or was patched from); absent for a posted
    /// set-up or a preset.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    saved: Option<&'a SavedRef>,
}

/// The response body of a computed MAP, compact JSON: what `/v1/map` answers and
/// `gripmap map` writes.
pub fn render_json(
    request: &MapRequest,
    map: &Map,
    wheels: bool,
    quantities: Quantities,
) -> serde_json::Result<Vec<u8>> {
    serde_json::to_vec(&map_body(request, map, wheels, quantities, None))
}

/// The body of `/v1/map` for `map`, computed as `parsed` asks.
fn body_of<'a>(parsed: &'a ValidatedMap, map: &'a Map) -> MapResponse<'a> {
    map_body(
        &parsed.request,
        map,
        parsed.wheels,
        parsed.quantities,
        parsed.saved.as_ref(),
    )
}

/// The body of `/v1/map` for a computed MAP (also each entry of `/v1/compare`), its
/// lines' columns holding `quantities` (and the wheels' when `wheels`).
pub(crate) fn map_body<'a>(
    request: &'a MapRequest,
    map: &'a Map,
    wheels: bool,
    quantities: Quantities,
    saved: Option<&'a SavedRef>,
) -> MapResponse<'a> {
    MapResponse {
        lines: map.lines.columns(wheels, quantities),
        handling_surface: &map.handling_surface,
        physical_grip: &map.physical_grip,
        understeer: &map.understeer,
        stats: &map.stats,
        provenance: Provenance {
            setup: &request.setup,
            grid: &request.grid,
            longitudinal_acceleration: request.ax_pseudo,
            version: env!("CARGO_PKG_VERSION"),
            saved,
        },
    }
}

/// The whole MAP as one JSON body: constant-speed lines (each with its limit and why
/// it ends), constant-steer and constant-ã_y lines (columnar points), the handling
/// surface, the physical-grip read-off, counts and provenance. The car may be a
/// saved version of the set-up library (`"saved": "name@3"`; with tokens in the
/// library that needs a bearer token of role `read`); its provenance then names it.
#[utoipa::path(post, path = "/v1/map", tag = "maps", request_body = MapBody, responses(
        (status = 200, description = "The MAP", body = MapResponse,
            headers(("X-Gripmap-Cache" = CacheStatus, description = "Whether the answer came from the cache of answers naming saved versions"))),
        MapErrors,
))]
pub async fn post_map(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let (input, key) = saved::cacheable_input(&state, &credentials, body, "/v1/map").await?;
    compute_cached(&state, key, move |job| {
        answer(&read_map(input, max_solves)?, job)
    })
    .await
}

/// The MAP of a validated body, computed in `job` and encoded as `/v1/map` answers it,
/// with the solves it plans (also `GET /v1/presets/{id}/map`'s).
pub(super) fn answer(
    parsed: &ValidatedMap,
    job: &JobContext,
) -> Result<(Solves, Vec<u8>), AppError> {
    let solves = Solves(parsed.request.grid.solve_count(false));
    let map = map::compute(&parsed.request, &|_, _| {}, &|| job.cancelled())
        .map_err(|_| job.stop_reason())?;
    let bytes = serde_json::to_vec(&body_of(parsed, &map))
        .map_err(|e| AppError::internal(format!("serialising the MAP: {e}")))?;
    Ok((solves, bytes))
}

/// A MAP body read and validated in the job, with the saved versions it names.
fn read_map(
    input: saved::Input,
    max_solves: u64,
) -> Result<crate::request::map::ValidatedMap, AppError> {
    let (value, saved): (_, SavedSetUps) = input.read()?;
    Ok(parse_map(value, max_solves, &saved)?)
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
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let input = saved::input(&state, &credentials, body).await?;
    let prepare = move || {
        let parsed = read_map(input, max_solves)?;
        let solves = parsed.request.grid.solve_count(false);
        Ok((parsed, solves))
    };
    stream::respond(&state, prepare, move |parsed, job, progress, out| {
        let map = map::compute(&parsed.request, progress, &|| job.cancelled())
            .map_err(|_| job.stop_reason())?;
        stream::write_json(out, &body_of(&parsed, &map))
    })
    .await
}
