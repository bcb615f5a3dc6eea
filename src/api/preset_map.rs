//! `GET /v1/presets/{id}/map`: a preset's MAP on its default grid, computed once per
//! process and then answered from memory.
//!
//! It is the answer of `POST /v1/map` to `{"preset": id}` (the same parsing,
//! computation and encoding; its `stats.time_ms` is the first computation's), as a
//! GET; with `?points=` naming the point quantities the lines carry, the answer to
//! `{"preset": id, "points": [...]}`. Two per preset are kept: every quantity's and
//! the page's figures' ([`FIGURE_POINTS`]), which the page's first visit asks for as
//! soon as its script runs (`boot.js`; 2.5 MB of JSON instead of 7.0); `serve`
//! computes both of that preset's at start, so a first visit costs no solve. Any
//! other choice is computed at each request (the store stays two answers a preset).
//! The encoded answer is kept with its brotli encoding, made once at a quality the
//! per-response compression cannot afford (7.0 MB of JSON to 2.77 MB, against
//! 3.13 MB at the fastest level), and a strong `ETag` of its bytes (`If-None-Match`
//! answers 304). A failed computation (a full queue, the deadline) is not kept: the
//! next request tries again.

use std::collections::HashMap;
use std::sync::Arc;

use axum::body::Bytes;
use axum::extract::rejection::PathRejection;
use axum::extract::{Path, State};
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::json;
use sha2::{Digest, Sha256};
use tokio::sync::OnceCell;
use utoipa::IntoParams;

use super::body::Query;
use super::cache::{CACHE_STATUS, CacheStatus};
use super::error::{AppError, ErrorCode, PresetMapErrors};
use super::{AppState, Solves, compute};
use crate::map::Quantities;
use crate::request::map::{ValidatedMap, parse_map};
use crate::request::saved::SavedSetUps;
use crate::setup::{preset, presets};

/// brotli's quality for the kept answers. A MAP's JSON is mostly the digits of floats
/// and compresses little better at higher levels (the brotli crate, the formula
/// preset's 7.0 MB on this 2-core machine): 3.13 MB at the service's per-response
/// level, 3.06 MB at 1 in 0.17 s, 2.77 MB at 4 in 0.7–1.1 s, 2.67 MB at 5 in 1.1 s,
/// 2.51 MB at 7 in 2.5 s. 4, once per preset and process (the page's at start).
const BROTLI_QUALITY: i32 = 4;

/// The preset the page shows on a first visit (`static/js/state.js`' `FIRST_PRESET`),
/// whose MAP the binary's `serve` computes at start ([`super::Config::warm_first_visit`]).
pub const FIRST_VISIT_PRESET: &str = "formula";

/// The point quantities the page's MAP figures draw (`static/js/state.js`'
/// `FIGURE_POINTS`, which a test holds equal): with `?points=` naming them, a preset's
/// answer is kept as the whole one is (the page's first visit asks for it: 2.5 MB of
/// JSON instead of 7.0).
pub const FIGURE_POINTS: &[&str] = &[
    "u",
    "delta_deg",
    "rho",
    "beta_deg",
    "ay",
    "l_over_r",
    "handling_deg",
    "n_d",
    "stable",
    "handling_ay",
];

/// The query of `GET /v1/presets/{id}/map`.
#[derive(Debug, Default, Deserialize, IntoParams)]
#[serde(deny_unknown_fields)]
#[into_params(parameter_in = Query)]
pub struct PresetMapQuery {
    /// The point quantities the lines' columns carry, comma-separated (as the MAP
    /// body's `points`); default every one. Kept from request to request with every
    /// quantity and with the page's figures'
    /// (`u,delta_deg,rho,beta_deg,ay,l_over_r,handling_deg,n_d,stable,handling_ay`,
    /// in any order), computed at each request for any other choice.
    pub points: Option<String>,
}

/// One preset's MAP, encoded.
#[derive(Debug)]
struct Encoded {
    /// The JSON body of `POST /v1/map` for `{"preset": id}` (with its `points`).
    json: Bytes,
    /// `json` in brotli, for an answer kept (one answered once is compressed by the
    /// service's per-response level).
    brotli: Option<Bytes>,
    /// A strong ETag: the first 16 bytes of the SHA-256 of `json`, in hex and quotes.
    etag: HeaderValue,
}

/// The presets' MAPs, each computed at its first request: with every point quantity
/// and with the figures' ([`FIGURE_POINTS`]).
#[derive(Debug)]
pub struct PresetMaps {
    maps: HashMap<(&'static str, Quantities), OnceCell<Arc<Encoded>>>,
}

impl Default for PresetMaps {
    fn default() -> Self {
        let figures = figure_quantities();
        Self {
            maps: presets()
                .iter()
                .flat_map(|p| {
                    [
                        ((p.id, Quantities::ALL), OnceCell::new()),
                        ((p.id, figures), OnceCell::new()),
                    ]
                })
                .collect(),
        }
    }
}

/// [`FIGURE_POINTS`] as quantities.
pub fn figure_quantities() -> Quantities {
    Quantities::named(FIGURE_POINTS.iter().copied()).unwrap_or(Quantities::ALL)
}

/// The MAP of a built-in car on its default grid (`GET /v1/presets/{id}`'s `grid`):
/// the answer of `POST /v1/map` to `{"preset": id}` (with `points`, to
/// `{"preset": id, "points": [...]}`). Computed at the first request and kept: later
/// ones cost no solve (`X-Gripmap-Cache: hit`) and carry the first computation's
/// `stats.time_ms`. In brotli when the client accepts it; `If-None-Match` with its
/// `ETag` answers 304.
#[utoipa::path(get, path = "/v1/presets/{id}/map", tag = "maps", operation_id = "get_preset_map",
    params(("id" = String, Path, description = "Preset id: formula, gp2, fsae or road"), PresetMapQuery),
    responses(
        (status = 200, description = "The MAP, as `POST /v1/map` answers it", body = super::map::MapResponse,
            headers(
                ("ETag" = String, description = "A strong tag of the answer's bytes"),
                ("X-Gripmap-Cache" = CacheStatus, description = "`hit` when kept from an earlier request"))),
        (status = 304, description = "The answer is the one tagged by `If-None-Match`"),
        PresetMapErrors))]
pub async fn get_map(
    State(state): State<AppState>,
    id: Result<Path<String>, PathRejection>,
    Query(query): Query<PresetMapQuery>,
    headers: HeaderMap,
) -> Result<Response, AppError> {
    let Path(id) = id.map_err(|e| AppError::new(ErrorCode::InvalidPath, e.body_text()))?;
    let preset = preset(&id).ok_or_else(|| AppError::unknown_preset(&id))?;
    let names: Option<Vec<&str>> = query
        .points
        .as_deref()
        .map(|list| list.split(',').collect());
    let (encoded, status, solves) = answer(&state, preset.id, names.as_deref()).await?;
    let brotli = encoded.brotli.as_ref().filter(|_| accepts_brotli(&headers));
    let mut response = if none_match(&headers, &encoded.etag) {
        StatusCode::NOT_MODIFIED.into_response()
    } else if let Some(brotli) = brotli {
        let mut response = brotli.clone().into_response();
        response
            .headers_mut()
            .insert(header::CONTENT_ENCODING, HeaderValue::from_static("br"));
        response
    } else {
        encoded.json.clone().into_response()
    };
    let out = response.headers_mut();
    out.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("application/json"),
    );
    out.insert(header::ETAG, encoded.etag.clone());
    out.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    out.insert(header::VARY, HeaderValue::from_static("accept-encoding"));
    out.insert(CACHE_STATUS, HeaderValue::from_static(status.as_str()));
    response.extensions_mut().insert(solves);
    Ok(response)
}

/// Computes and keeps preset `id`'s MAP as its first requests would, with the
/// figures' quantities (what the page's first visit asks for) and with every one (its
/// downloads), both at once. A failure (a full queue, say) is logged and not kept, so
/// a request tries again.
pub async fn warm(state: AppState, id: &'static str) {
    tokio::join!(
        warm_one(&state, id, Some(FIGURE_POINTS)),
        warm_one(&state, id, None)
    );
}

/// Computes and keeps preset `id`'s MAP with the quantities `points` (every one: `None`).
async fn warm_one(state: &AppState, id: &'static str, points: Option<&[&str]>) {
    let made = answer(state, id, points).await;
    let points = points.map_or("every quantity", |_| "the figures' quantities");
    match made {
        Ok((_, _, solves)) => {
            tracing::info!(
                preset = id,
                points,
                solves = solves.0,
                "a first visit's MAP is kept"
            );
        }
        Err(e) => {
            tracing::warn!(preset = id, points, error = %e, "a first visit's MAP was not computed at start");
        }
    }
}

/// Preset `id`'s MAP with the quantities `points` (every one: `None`), as
/// `GET /v1/presets/{id}/map` answers it: kept ([`kept`]) for every quantity and the
/// figures', computed for this request (`Miss`) for any other choice.
async fn answer(
    state: &AppState,
    id: &'static str,
    points: Option<&[&str]>,
) -> Result<(Arc<Encoded>, CacheStatus, Solves), AppError> {
    let body = match points {
        None => json!({ "preset": id }),
        // Each name once (repeats mean nothing, and the body takes at most 64 names).
        Some(list) => {
            let mut names: Vec<&str> = Vec::new();
            for name in list {
                if !names.contains(name) {
                    names.push(name);
                }
            }
            json!({ "preset": id, "points": names })
        }
    };
    let parsed = parse_map(body, state.config.max_solves, &SavedSetUps::default())?;
    match state.preset_maps.maps.get(&(id, parsed.quantities)) {
        Some(cell) => kept(state, cell, id, parsed).await,
        None => {
            let (solves, encoded) = encode(state, id, parsed, false).await?;
            Ok((encoded, CacheStatus::Miss, solves))
        }
    }
}

/// The MAP kept in `cell` (preset `id`'s, as `parsed` asks for it), computed first if
/// no request has (`Miss`, with its solves) or while another computes it (`Hit`:
/// this request waited, it did not compute).
async fn kept(
    state: &AppState,
    cell: &OnceCell<Arc<Encoded>>,
    id: &'static str,
    parsed: ValidatedMap,
) -> Result<(Arc<Encoded>, CacheStatus, Solves), AppError> {
    let mut status = CacheStatus::Hit;
    let mut solves = Solves(0);
    let encoded = cell
        .get_or_try_init(|| {
            status = CacheStatus::Miss;
            async {
                let (made, encoded) = encode(state, id, parsed, true).await?;
                solves = made;
                Ok::<_, AppError>(encoded)
            }
        })
        .await?
        .clone();
    Ok((encoded, status, solves))
}

/// Computes and encodes preset `id`'s MAP as `parsed` asks for it, on the pool (as
/// `POST /v1/map` would), with its solves; compressed in brotli when `keep`.
async fn encode(
    state: &AppState,
    id: &'static str,
    parsed: ValidatedMap,
    keep: bool,
) -> Result<(Solves, Arc<Encoded>), AppError> {
    let (made, encoded) = compute(state, move |job| {
        let (solves, json) = super::map::answer(&parsed, job)?;
        let brotli = keep
            .then(|| compress(&json))
            .transpose()
            .map_err(|e| AppError::internal(format!("compressing preset {id}'s MAP: {e}")))?;
        let digest = Sha256::digest(&json);
        let etag = HeaderValue::from_str(&format!("\"{}\"", hex::encode(&digest[..16])))
            .map_err(|e| AppError::internal(format!("preset {id}'s ETag: {e}")))?;
        Ok((
            solves,
            Encoded {
                json: Bytes::from(json),
                brotli: brotli.map(Bytes::from),
                etag,
            },
        ))
    })
    .await?;
    Ok((made, Arc::new(encoded)))
}

/// `json` in brotli at [`BROTLI_QUALITY`].
fn compress(json: &[u8]) -> std::io::Result<Vec<u8>> {
    let mut brotli = Vec::with_capacity(json.len() / 3);
    let params = brotli::enc::BrotliEncoderParams {
        quality: BROTLI_QUALITY,
        ..Default::default()
    };
    brotli::BrotliCompress(&mut &json[..], &mut brotli, &params)?;
    Ok(brotli)
}

/// Whether `If-None-Match` names `etag` (or is `*`).
fn none_match(headers: &HeaderMap, etag: &HeaderValue) -> bool {
    let Ok(tag) = etag.to_str() else {
        return false;
    };
    headers
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .map(|t| t.trim().trim_start_matches("W/"))
        .any(|t| t == tag || t == "*")
}

/// Whether `Accept-Encoding` takes `br` (by name or `*`, with a weight above 0).
fn accepts_brotli(headers: &HeaderMap) -> bool {
    headers
        .get_all(header::ACCEPT_ENCODING)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .filter_map(|coding| {
            let mut parts = coding.split(';').map(str::trim);
            let name = parts.next()?;
            let weight = parts
                .find_map(|p| p.strip_prefix("q="))
                .map_or(Some(1.0), |q| q.parse::<f64>().ok())?;
            Some((name, weight))
        })
        .any(|(name, weight)| (name.eq_ignore_ascii_case("br") || name == "*") && weight > 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(name: header::HeaderName, value: &str) -> HeaderMap {
        let mut headers = HeaderMap::new();
        headers.insert(name, HeaderValue::from_str(value).unwrap());
        headers
    }

    #[test]
    fn brotli_is_taken_by_name_or_star_unless_weighed_zero() {
        let accepts = |v| accepts_brotli(&with(header::ACCEPT_ENCODING, v));
        assert!(accepts("gzip, deflate, br, zstd"));
        assert!(accepts("BR;q=0.5"));
        assert!(accepts("*"));
        assert!(!accepts("gzip"));
        assert!(!accepts("br;q=0, gzip"));
        assert!(!accepts("br;q=x"));
        assert!(!accepts_brotli(&HeaderMap::new()));
    }

    #[test]
    fn if_none_match_names_the_tag_in_a_list_weak_or_star() {
        let tag = HeaderValue::from_static("\"ab12\"");
        let matches = |v| none_match(&with(header::IF_NONE_MATCH, v), &tag);
        assert!(matches("\"ab12\""));
        assert!(matches("\"x\", W/\"ab12\""));
        assert!(matches("*"));
        assert!(!matches("\"ab1\""));
        assert!(!none_match(&HeaderMap::new(), &tag));
    }
}
