//! `POST /v1/sweep`: the limit (and stability-loss steer) of every speed line for
//! every combination of one or two set-up fields' values (issue 11 item 4), as
//! limit-only lines on the compute pool; `/v1/sweep/stream` with progress.

use std::time::Instant;

use axum::extract::State;
use axum::response::Response;
use serde::Serialize;

use super::access::Credentials;
use super::body::JsonBody;
use super::error::{AppError, MapErrors};
use super::openapi::StreamLine;
use super::saved::{self, SavedProvenance};
use super::{AppState, JobContext, Solves, compute_json, stream};
use crate::map::line::{LimitKind, LineLimit};
use crate::map::sweep::{SweepLines, limits};
use crate::request::FieldError;
use crate::request::sweep::{SweepBody, ValidatedSweep, parse_sweep};

/// The answer of `/v1/sweep`.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct SweepResponse<'a> {
    /// The swept fields, in the request's order.
    fields: Vec<SweptField<'a>>,
    /// Speeds of the lines, m/s; each result has one value per speed.
    speeds: &'a [f64],
    /// One per combination of values, the first field's values outermost.
    results: Vec<SweepResult<'a>>,
    /// Counts and time.
    stats: SweepStats,
    /// The saved version swept (absent for a posted set-up or a preset).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    provenance: Option<SavedProvenance>,
}

/// A swept field.
#[derive(Serialize, utoipa::ToSchema)]
struct SweptField<'a> {
    /// Its path in the set-up.
    path: &'a str,
    /// Its values, in its unit.
    values: &'a [f64],
}

/// The lines of one combination of values.
#[derive(Serialize, utoipa::ToSchema)]
struct SweepResult<'a> {
    /// One value per field.
    values: &'a [f64],
    /// Per speed: the line's limit ã_y, m/s² (model.md section 9; 0 when straight
    /// running is the limit, kind `none`), null when the line has no solution; absent
    /// when the combination's set-up is invalid.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    limits: Option<Vec<Option<f64>>>,
    /// Per speed: what the limit is (`maximum`, `fold`, `range`: a lower bound,
    /// `none`); absent as `limits`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    kinds: Option<Vec<LimitKind>>,
    /// Per speed: the steer where the car stops being stable, deg (model.md section
    /// 13), null where the whole line is stable; absent as `limits`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    stability_loss_delta_deg: Option<Vec<Option<f64>>>,
    /// Per speed: ã_y at the stability loss, m/s²; absent as `limits`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    stability_loss_ay: Option<Vec<Option<f64>>>,
    /// The rules this combination's set-up breaks (it was not computed).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    errors: Option<&'a [FieldError]>,
}

/// Counts of a sweep.
#[derive(Serialize, utoipa::ToSchema)]
struct SweepStats {
    /// Combinations of values.
    combinations: usize,
    /// Limit lines computed (valid combinations × speeds).
    lines: usize,
    /// Newton solves made.
    solves: u64,
    /// Wall time of the computation, ms.
    time_ms: f64,
}

/// Every line of the sweep, with progress.
fn compute_sweep(
    parsed: &ValidatedSweep,
    job: &JobContext,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(SweepLines, f64), AppError> {
    let started = Instant::now();
    let setups: Vec<_> = parsed
        .combinations
        .iter()
        .map(|c| c.setup.as_ref().ok())
        .collect();
    let grid_deg = parsed.steer_deg.values();
    let lines = limits(
        &setups,
        &parsed.speeds,
        &grid_deg,
        parsed.ax_pseudo,
        progress,
        &|| job.cancelled(),
    )
    .map_err(|_| job.stop_reason())?;
    Ok((lines, started.elapsed().as_secs_f64() * 1e3))
}

fn answer<'a>(
    parsed: &'a ValidatedSweep,
    lines: &[Option<Vec<LineLimit>>],
    time_ms: f64,
) -> SweepResponse<'a> {
    let results = parsed
        .combinations
        .iter()
        .zip(lines)
        .map(|(c, lines)| {
            let per_speed = |f: fn(&LineLimit) -> Option<f64>| {
                lines.as_ref().map(|l| l.iter().map(f).collect::<Vec<_>>())
            };
            SweepResult {
                values: &c.values,
                limits: per_speed(|l| l.ay),
                kinds: lines.as_ref().map(|l| l.iter().map(|l| l.kind).collect()),
                stability_loss_delta_deg: per_speed(|l| l.stability_loss.map(|s| s.delta_deg)),
                stability_loss_ay: per_speed(|l| l.stability_loss.map(|s| s.ay)),
                errors: c.setup.as_ref().err().map(Vec::as_slice),
            }
        })
        .collect();
    SweepResponse {
        fields: parsed
            .paths
            .iter()
            .zip(&parsed.values)
            .map(|(path, values)| SweptField { path, values })
            .collect(),
        speeds: &parsed.speeds,
        results,
        stats: SweepStats {
            combinations: parsed.combinations.len(),
            lines: parsed.line_count(),
            solves: lines.iter().flatten().flatten().map(|l| l.solves).sum(),
            time_ms,
        },
        provenance: SavedProvenance::of(parsed.saved.clone()),
    }
}

/// A sweep of one or two set-up fields: for every combination of their values, the
/// limit ã_y of each speed line, what kind of limit it is, and where the line loses
/// stability. A combination whose set-up breaks a rule carries its `errors`; the
/// others are computed.
#[utoipa::path(post, path = "/v1/sweep", tag = "maps", request_body = SweepBody, responses(
        (status = 200, description = "The sweep", body = SweepResponse),
        MapErrors,
))]
pub async fn post_sweep(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let input = saved::input(&state, &credentials, body).await?;
    compute_json(&state, move |job| {
        let parsed = read_sweep(input)?;
        let (lines, time_ms) = compute_sweep(&parsed, job, &|_, _| {})?;
        let answer = answer(&parsed, &lines, time_ms);
        let solves = Solves(answer.stats.solves);
        let bytes = serde_json::to_vec(&answer)
            .map_err(|e| AppError::internal(format!("serialising the sweep: {e}")))?;
        Ok((solves, bytes))
    })
    .await
}

/// The sweep as NDJSON: progress over its lines, then `{"result": …}` (the body of
/// `/v1/sweep`) or `{"error": …}`.
#[utoipa::path(post, path = "/v1/sweep/stream", tag = "maps", request_body = SweepBody, responses(
        (status = 200, description = "NDJSON lines", content_type = "application/x-ndjson", body = StreamLine),
        MapErrors,
))]
pub async fn post_sweep_stream(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let input = saved::input(&state, &credentials, body).await?;
    let prepare = move || {
        let parsed = read_sweep(input)?;
        // The request log's planned solves: a sweep's are known only once computed,
        // so each of its lines counts as one.
        let lines = parsed.line_count() as u64;
        Ok((parsed, lines))
    };
    stream::respond(&state, prepare, move |parsed, job, progress, out| {
        let (lines, time_ms) = compute_sweep(&parsed, job, progress)?;
        stream::write_json(out, &answer(&parsed, &lines, time_ms))
    })
    .await
}

/// A sweep body read and validated in the job, with the saved versions it names.
fn read_sweep(input: saved::Input) -> Result<ValidatedSweep, AppError> {
    let (value, saved) = input.read()?;
    Ok(parse_sweep(value, &saved)?)
}
