//! `POST /v1/ymd`: the yaw moment diagram of a set-up at one speed (model.md section
//! 16), its constant-β lines in parallel on the compute pool; `/v1/ymd/stream` with
//! progress.

use axum::extract::State;
use axum::response::Response;
use serde::Serialize;

use super::access::Credentials;
use super::body::JsonBody;
use super::error::{AppError, MapErrors};
use super::openapi::StreamLine;
use super::{AppState, Solves, compute_json, saved, stream};
use crate::request::saved::SavedRef;
use crate::request::ymd::{ValidatedYmd, YmdBody, parse_ymd};
use crate::setup::{SetUp, StepRange};
use crate::ymd::{self, Ymd, YmdColumnsOut};

/// The body of a computed yaw moment diagram.
#[derive(Serialize, utoipa::ToSchema)]
pub(crate) struct YmdResponse<'a> {
    /// The diagram.
    #[serde(flatten)]
    #[schema(inline)]
    diagram: YmdColumnsOut<'a>,
    /// What the diagram was computed from.
    provenance: YmdProvenance<'a>,
}

/// What a yaw moment diagram was computed from.
#[derive(Serialize, utoipa::ToSchema)]
struct YmdProvenance<'a> {
    /// The validated set-up, defaults filled in.
    setup: &'a SetUp,
    /// The vehicle slip angle grid, deg.
    beta_deg: &'a StepRange,
    /// The road-wheel steer grid, deg.
    steer_deg: &'a StepRange,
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

fn answer<'a>(parsed: &'a ValidatedYmd, diagram: &'a Ymd) -> YmdResponse<'a> {
    let r = &parsed.request;
    YmdResponse {
        diagram: diagram.columns(parsed.wheels),
        provenance: YmdProvenance {
            setup: &r.setup,
            beta_deg: &r.beta_deg,
            steer_deg: &r.steer_deg,
            longitudinal_acceleration: r.ax_pseudo,
            version: env!("CARGO_PKG_VERSION"),
            saved: parsed.saved.as_ref(),
        },
    }
}

/// The response body of a computed diagram, compact JSON: what `/v1/ymd` answers and
/// `gripmap ymd` writes.
pub fn render_json(parsed: &ValidatedYmd, diagram: &Ymd) -> serde_json::Result<Vec<u8>> {
    serde_json::to_vec(&answer(parsed, diagram))
}

/// The yaw moment diagram at one speed (model.md section 16): over a grid of vehicle
/// slip angle β and road-wheel steer δ, the yaw moment N the car has in longitudinal
/// and lateral equilibrium but not in yaw. Lines of constant β (each traced from its
/// δ = 0 point, reached from β = 0) and of constant δ (columnar points with
/// `beta_deg`, `delta_deg`, `ay`, `ay_g`, `yaw_moment`, `cn` and the section 7
/// fields), the trim points (N = 0, the steady states) with ∂N/∂β and ∂N/∂δ, the
/// largest ã_y and the largest trimmed ã_y.
#[utoipa::path(post, path = "/v1/ymd", tag = "maps", request_body = YmdBody, responses(
        (status = 200, description = "The yaw moment diagram", body = YmdResponse),
        MapErrors,
))]
pub async fn post_ymd(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let input = saved::input(&state, &credentials, body).await?;
    compute_json(&state, move |job| {
        let parsed = read_ymd(input, max_solves)?;
        let diagram = ymd::compute(&parsed.request, &|_, _| {}, &|| job.cancelled())
            .map_err(|_| job.stop_reason())?;
        let bytes = render_json(&parsed, &diagram)
            .map_err(|e| AppError::internal(format!("serialising the diagram: {e}")))?;
        Ok((Solves(diagram.stats.solves), bytes))
    })
    .await
}

/// The yaw moment diagram as NDJSON: `{"progress": {"done", "total"}}` lines as
/// constant-β lines finish (the last step is the trim points), then one
/// `{"result": …}` (the body of `/v1/ymd`) or `{"error": …}`. Input errors and a full
/// queue are answered before streaming, as by `/v1/ymd`.
#[utoipa::path(post, path = "/v1/ymd/stream", tag = "maps", request_body = YmdBody, responses(
        (status = 200, description = "NDJSON lines", content_type = "application/x-ndjson", body = StreamLine),
        MapErrors,
))]
pub async fn post_ymd_stream(
    State(state): State<AppState>,
    credentials: Credentials,
    body: JsonBody,
) -> Result<Response, AppError> {
    let max_solves = state.config.max_solves;
    let input = saved::input(&state, &credentials, body).await?;
    let prepare = move || {
        let parsed = read_ymd(input, max_solves)?;
        let solves = parsed.request.point_count();
        Ok((parsed, solves))
    };
    stream::respond(&state, prepare, move |parsed, job, progress, out| {
        let diagram = ymd::compute(&parsed.request, progress, &|| job.cancelled())
            .map_err(|_| job.stop_reason())?;
        stream::write_json(out, &answer(&parsed, &diagram))
    })
    .await
}

/// A diagram body read and validated in the job, with the saved versions it names.
fn read_ymd(input: saved::Input, max_solves: u64) -> Result<ValidatedYmd, AppError> {
    let (value, saved) = input.read()?;
    Ok(parse_ymd(value, max_solves, &saved)?)
}
