//! The HTTP service: an axum [`Router`] built by [`app`], separate from the binary so
//! tests drive it on a real socket.
//!
//! Endpoints: `GET /` (a page listing the endpoints), `GET /healthz`,
//! `GET /v1/presets`, `GET /v1/presets/{id}`, `GET /v1/presets/{id}/map` (a preset's
//! MAP, kept), `POST /v1/map`, `POST /v1/solve`.
//! Every error is JSON, `{"error": {"code", "message", "fields"}}` ([`AppError`]).
//! The CPU-bound solves run on blocking threads, never on the async workers.

pub mod access;
pub mod analysis;
pub mod assets;
pub mod body;
pub mod cache;
pub mod compare;
pub mod error;
pub mod layers;
pub mod library;
pub mod map;
pub mod openapi;
pub mod pool;
pub mod preset_map;
pub mod presets;
pub mod saved;
pub mod sensitivity;
pub mod server;
pub mod simulate;
pub mod solve;
pub mod stream;
pub mod sweep;
pub mod tyres;
pub mod ymd;

pub use error::{AppError, ErrorCode};
pub use pool::{ComputePool, JobContext, PoolConfig, PoolStatus};

use std::sync::Arc;

use axum::Json;
use axum::Router;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::header;
use axum::http::{Method, Uri};
use axum::response::IntoResponse;
use axum::routing::get;
use utoipa::OpenApi;
use utoipa_axum::router::OpenApiRouter;
use utoipa_axum::routes;

/// Limits of the service.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    /// Largest request body accepted, bytes (413 `body_too_large` above).
    pub max_body_bytes: usize,
    /// Largest number of solves a MAP request may ask for (422 `too_many_solves`
    /// above): entries × speeds × (steer grid values + steer lines + ay levels).
    pub max_solves: u64,
    /// Largest telemetry upload accepted by `/v1/kinematics`, bytes.
    pub max_upload_bytes: usize,
    /// The compute pool: threads, queue length, deadline.
    pub pool: PoolConfig,
    /// Origins allowed by CORS (and to POST cross-site); `*` allows any origin (without
    /// credentials); empty (the default) sends no CORS headers.
    pub cors_origins: Vec<String>,
    /// Largest number of values (rows × channels) a `/v1/kinematics` or `/v1/simulate`
    /// answer may have
    /// (422 `output_too_large` above, before computing).
    pub max_output_values: u64,
    /// Streams (`/v1/map/stream`, `/v1/compare/stream`) open at once; more get 503
    /// `queue_full`.
    pub max_streams: usize,
    /// `Host` values accepted (`name` matches any port, `name:port` that port only);
    /// empty accepts every host. See [`default_allowed_hosts`].
    pub allowed_hosts: Vec<String>,
    /// Budget of the cache of `/v1/map` and `/v1/compare` answers that name saved
    /// versions, bytes (answers, keys and a fixed overhead per entry); 0 disables it.
    /// See [`cache`].
    pub map_cache_bytes: u64,
    /// Whether the router, once made, computes the page's first-visit MAP
    /// ([`preset_map::FIRST_VISIT_PRESET`]'s, kept for `GET /v1/presets/{id}/map`) on
    /// the pool at once, so the first visitor does not wait for it: the binary's
    /// `serve` does; off by default (tests make many routers).
    pub warm_first_visit: bool,
}

/// The hosts accepted by default on `addr`: on a loopback address `localhost`,
/// `127.0.0.1` and `[::1]` with its port (DNS rebinding cannot reach the service by
/// another name); on any other address every host (a proxy or a probe sends its own).
pub fn default_allowed_hosts(addr: std::net::SocketAddr) -> Vec<String> {
    if !addr.ip().is_loopback() {
        return Vec::new();
    }
    let port = addr.port();
    ["localhost", "127.0.0.1", "[::1]"]
        .iter()
        .flat_map(|name| {
            // Clients leave out the default port.
            let bare = (port == 80).then(|| (*name).to_owned());
            std::iter::once(format!("{name}:{port}")).chain(bare)
        })
        .collect()
}

/// The number of steady-state solves behind a response, in its extensions, for the
/// request log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Solves(pub u64);

impl Default for Config {
    /// 2 MiB bodies (32 MiB telemetry uploads), 250 000 solves, the default pool, no
    /// CORS, 20 million output values, 32 streams, any host, a 64 MiB MAP cache (13
    /// answers of the formula preset's default grid, 4.8 MB each).
    ///
    /// 20 million values: a 32 MiB CSV log of six columns at 2–4 decimals has about
    /// 42 bytes a row, so 792 000 rows, times the 19 channels of
    /// [`crate::analysis::Channels`]: 15 million values (measured: a 254 MB JSON
    /// answer in 4.6 s, peak memory 480 MB). The limit leaves room for logs written
    /// tighter, down to 32 bytes a row (1.05 million rows).
    fn default() -> Self {
        Self {
            max_body_bytes: 2 * 1024 * 1024,
            max_solves: 250_000,
            max_upload_bytes: 32 * 1024 * 1024,
            pool: PoolConfig::default(),
            cors_origins: Vec::new(),
            max_output_values: 20_000_000,
            max_streams: 32,
            allowed_hosts: Vec::new(),
            map_cache_bytes: 64 * 1024 * 1024,
            warm_first_visit: false,
        }
    }
}

/// State shared by the handlers.
#[derive(Clone, Debug)]
pub struct AppState {
    /// The limits.
    pub config: Arc<Config>,
    /// Where the solves run.
    pub pool: Arc<ComputePool>,
    /// One permit per open stream (`max_streams`).
    pub streams: Arc<tokio::sync::Semaphore>,
    /// The set-up library, when the server runs one.
    pub library: Option<Arc<access::LibraryService>>,
    /// Answers naming saved versions, when the budget is not 0.
    pub map_cache: Option<Arc<cache::MapCache>>,
    /// The presets' MAPs on their default grids, each kept from its first request.
    pub preset_maps: Arc<preset_map::PresetMaps>,
}

/// The service's router, with its limits. Fails (`InvalidInput`, naming the option)
/// on an origin that is not `*` or `scheme://host[:port]`, or if the compute threads
/// cannot be started.
pub fn app(config: Config) -> std::io::Result<Router> {
    app_with_library(config, None)
}

/// [`app`] with the set-up library (`/v1/setups…` answer 503 `library_unavailable`
/// without one).
pub fn app_with_library(
    config: Config,
    library: Option<access::LibraryService>,
) -> std::io::Result<Router> {
    let cors = cors_layer(&config.cors_origins)?;
    let pool = Arc::new(ComputePool::new(config.pool)?);
    let max_body = config.max_body_bytes;
    let state = AppState {
        streams: Arc::new(tokio::sync::Semaphore::new(config.max_streams.max(1))),
        map_cache: cache::MapCache::new(config.map_cache_bytes).map(Arc::new),
        preset_maps: Arc::default(),
        config: Arc::new(config),
        pool,
        library: library.map(Arc::new),
    };
    let state_for_layers = state.clone();
    if state.config.warm_first_visit
        && let Ok(runtime) = tokio::runtime::Handle::try_current()
    {
        runtime.spawn(preset_map::warm(
            state.clone(),
            preset_map::FIRST_VISIT_PRESET,
        ));
    }
    let (api, _) = routes().split_for_parts();
    let router = api
        .route("/openapi.yaml", get(openapi_yaml))
        .route("/openapi.json", get(openapi_json))
        .merge(assets::routes())
        .fallback(fallback)
        .method_not_allowed_fallback(method_not_allowed)
        .layer(DefaultBodyLimit::max(max_body))
        .with_state(state);
    Ok(layers::wrap(router, cors, state_for_layers))
}

/// The documented routes, with their OpenAPI description.
fn routes() -> OpenApiRouter<AppState> {
    OpenApiRouter::with_openapi(openapi::ApiDoc::openapi())
        .routes(routes!(healthz))
        .routes(routes!(limits))
        .routes(routes!(presets::list))
        .routes(routes!(presets::get))
        .routes(routes!(preset_map::get_map))
        .routes(routes!(tyres::list))
        .routes(routes!(tyres::get))
        .routes(routes!(tyres::post_forces))
        .routes(routes!(tyres::post_curves))
        .routes(routes!(map::post_map))
        .routes(routes!(map::post_map_stream))
        .routes(routes!(solve::post_solve))
        .routes(routes!(compare::post_compare))
        .routes(routes!(compare::post_compare_stream))
        .routes(routes!(sensitivity::post_sensitivity))
        .routes(routes!(sweep::post_sweep))
        .routes(routes!(sweep::post_sweep_stream))
        .routes(routes!(ymd::post_ymd))
        .routes(routes!(ymd::post_ymd_stream))
        .routes(routes!(simulate::post_simulate))
        .routes(routes!(simulate::post_frequency_response))
        .routes(routes!(analysis::post_analyze))
        .routes(routes!(analysis::post_kinematics))
        .routes(routes!(library::list))
        .routes(routes!(library::get, library::put, library::delete))
        .routes(routes!(library::versions))
        .routes(routes!(library::version))
        .routes(routes!(library::tags))
        .routes(routes!(library::restore))
        .routes(routes!(library::post_diff))
}

/// `GET /openapi.yaml`: the OpenAPI 3.1 document (the same as `openapi.yaml` at the
/// repository root).
async fn openapi_yaml() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "application/yaml")],
        openapi::yaml(),
    )
}

/// `GET /openapi.json`: the same OpenAPI 3.1 document as JSON.
async fn openapi_json() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "application/json")],
        openapi::json(),
    )
}

/// The limits of this server's configuration, for clients that check a request before
/// sending it.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
pub struct Limits {
    /// Most steady-state solves one MAP or comparison may ask for (count); above it
    /// 422 `too_many_solves`.
    pub max_solves: u64,
    /// Largest JSON request body, bytes; above it 413 `body_too_large`.
    pub max_body_bytes: usize,
    /// Largest `/v1/kinematics` upload, bytes; above it 413 `body_too_large`.
    pub max_upload_bytes: usize,
    /// How many entries a comparison holds (count).
    pub compare_entries: CountRange,
}

/// An inclusive range of counts.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
pub struct CountRange {
    /// Fewest (count).
    pub min: usize,
    /// Most (count).
    pub max: usize,
}

/// The limits of this server (they depend on its options): solves per request, body
/// and upload sizes, entries of a comparison.
#[utoipa::path(get, path = "/v1/limits", tag = "service", responses(
    (status = 200, description = "The limits", body = Limits),
    error::CommonErrors))]
async fn limits(State(state): State<AppState>) -> Json<Limits> {
    let config = &state.config;
    Json(Limits {
        max_solves: config.max_solves,
        max_body_bytes: config.max_body_bytes,
        max_upload_bytes: config.max_upload_bytes,
        compare_entries: CountRange {
            min: *crate::request::compare::ENTRIES.start(),
            max: *crate::request::compare::ENTRIES.end(),
        },
    })
}

/// CORS for the configured origins, or none; `*` is any origin, never with
/// credentials.
fn cors_layer(origins: &[String]) -> std::io::Result<Option<tower_http::cors::CorsLayer>> {
    use tower_http::cors::{AllowOrigin, CorsLayer};
    if origins.is_empty() {
        return Ok(None);
    }
    let allow = if origins.iter().any(|o| o == "*") {
        AllowOrigin::any()
    } else {
        let values = origins
            .iter()
            .map(|o| parse_origin(o))
            .collect::<Result<Vec<_>, _>>()?;
        AllowOrigin::list(values)
    };
    Ok(Some(
        CorsLayer::new()
            .allow_origin(allow)
            .allow_methods([Method::GET, Method::POST])
            .allow_headers([header::CONTENT_TYPE, layers::REQUEST_ID]),
    ))
}

/// An origin as browsers send it: `http://host[:port]` or `https://…`, no path.
fn parse_origin(origin: &str) -> std::io::Result<axum::http::HeaderValue> {
    let invalid = || {
        std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "--cors-origin `{origin}` is not `*` or an origin like `https://example.com:8443`"
            ),
        )
    };
    let uri: Uri = origin.parse().map_err(|_| invalid())?;
    let scheme_ok = matches!(uri.scheme_str(), Some("http" | "https"));
    let bare = uri.path_and_query().is_none_or(|p| p.as_str() == "/") && !origin.ends_with('/');
    if !scheme_ok || uri.host().is_none() || !bare {
        return Err(invalid());
    }
    origin.parse().map_err(|_| invalid())
}

/// Runs `work` on the compute pool: waits for a slot (503 when the queue is full),
/// stops at the deadline, and is cancelled if the returned future is dropped (the
/// client went away).
pub(crate) async fn compute<T: Send + 'static>(
    state: &AppState,
    work: impl FnOnce(&JobContext) -> Result<T, AppError> + Send + 'static,
) -> Result<T, AppError> {
    let slot = state.pool.admit().await?;
    state.pool.spawn(slot, work).result().await?
}

/// [`compute`] for a job that answers JSON bytes and the solves it made: the answer
/// with its content type, and the solves for the request log.
pub(crate) async fn compute_json(
    state: &AppState,
    work: impl FnOnce(&JobContext) -> Result<(Solves, Vec<u8>), AppError> + Send + 'static,
) -> Result<axum::response::Response, AppError> {
    let (solves, bytes) = compute(state, work).await?;
    Ok((
        [(header::CONTENT_TYPE, "application/json")],
        axum::Extension(solves),
        bytes,
    )
        .into_response())
}

/// Status, version and the compute pool's counters. Never touches the pool, so it
/// answers at once however busy the solvers are.
#[utoipa::path(get, path = "/healthz", tag = "service", responses(
    (status = 200, description = "The service is up", body = openapi::Health)))]
async fn healthz(State(state): State<AppState>) -> Json<openapi::Health> {
    let pool = state.pool.status();
    Json(openapi::Health {
        status: "ok",
        version: env!("CARGO_PKG_VERSION"),
        in_flight: pool.in_flight,
        queued: pool.queued,
        cancelled_total: pool.cancelled_total,
    })
}

/// Any other route: 404 `not_found`.
async fn fallback(uri: Uri) -> AppError {
    AppError::not_found(uri.path())
}

/// A known route with the wrong method: 405 `method_not_allowed`.
async fn method_not_allowed(method: Method, uri: Uri) -> AppError {
    AppError::new(
        ErrorCode::MethodNotAllowed,
        format!(
            "{method} is not allowed on {}; see GET / for the endpoints",
            uri.path()
        ),
    )
}
