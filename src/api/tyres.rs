//! `GET /v1/tires`, `GET /v1/tires/{id}`, `POST /v1/tires/forces` and
//! `POST /v1/tires/curves`: the built-in tyres and any tyre object's forces and curves
//! (issue 10, model.md section 12).

use axum::Json;
use axum::extract::rejection::PathRejection;
use axum::extract::{Path, State};
use serde::Serialize;

use super::body::JsonBody;
use super::error::{AppError, ErrorCode};
use super::{AppState, compute};
use crate::model::tyre::curves::Curves;
use crate::model::tyre::library::{self, BuiltinTyre, TyreSummary};
use crate::model::tyre::tir::TyreSide;
use crate::request::tyres::{CurvesBody, ForcesAnswer, ForcesBody};

/// One built-in tyre of the list.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct TireSummary {
    /// Identifier, for `tir_id`.
    pub id: &'static str,
    /// Display name.
    pub name: &'static str,
    /// FITTYP (61 or 62).
    pub fittyp: u32,
    /// FNOMIN, N.
    pub fnomin: f64,
    /// TYRESIDE: `left`, `right` or `symmetric`.
    pub side: &'static str,
}

/// One built-in tyre in full.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct TireDetail {
    /// Its summary.
    #[serde(flatten)]
    pub summary: TireSummary,
    /// Where the file comes from and under which licence.
    pub attribution: &'static str,
    /// The `.tir` file's text.
    pub tir: &'static str,
}

fn side_name(side: TyreSide) -> &'static str {
    match side {
        TyreSide::Left => "left",
        TyreSide::Right => "right",
        TyreSide::Symmetric => "symmetric",
    }
}

fn summary(tyre: &BuiltinTyre) -> Result<TireSummary, AppError> {
    let TyreSummary {
        id,
        name,
        fittyp,
        fnomin,
        side,
    } = tyre
        .summary()
        .map_err(|e| AppError::internal(format!("built-in tyre {}: {e}", tyre.id)))?;
    Ok(TireSummary {
        id,
        name,
        fittyp,
        fnomin,
        side: side_name(side),
    })
}

/// The built-in tyres: id, display name, FITTYP, FNOMIN and side of each.
#[utoipa::path(get, path = "/v1/tires", tag = "tires", responses(
    (status = 200, description = "The built-in tyres", body = Vec<TireSummary>),
    super::error::CommonErrors))]
pub async fn list() -> Result<Json<Vec<TireSummary>>, AppError> {
    library::BUILTIN
        .iter()
        .map(summary)
        .collect::<Result<_, _>>()
        .map(Json)
}

/// One built-in tyre: its summary, its attribution and its file's text under `tir`.
#[utoipa::path(get, path = "/v1/tires/{id}", tag = "tires",
    params(("id" = String, Path, description = "Tyre id, as listed by GET /v1/tires")),
    responses(
        (status = 200, description = "The tyre", body = TireDetail),
        super::error::TyreErrors))]
pub async fn get(id: Result<Path<String>, PathRejection>) -> Result<Json<TireDetail>, AppError> {
    let Path(id) = id.map_err(|e| AppError::new(ErrorCode::InvalidPath, e.body_text()))?;
    let tyre = library::get(&id).ok_or_else(|| {
        let known: Vec<&str> = library::ids().collect();
        AppError::new(
            ErrorCode::NotFound,
            format!(
                "no built-in tyre `{id}`: the built-in tyres are {}",
                known.join(", ")
            ),
        )
    })?;
    Ok(Json(TireDetail {
        summary: summary(tyre)?,
        attribution: tyre.attribution,
        tir: tyre.tir,
    }))
}

/// F_x, F_y and whether each point lies within the file's ranges, for a tyre object
/// (Magic Formula or theoretical slip) at up to 100 000 points given as columns
/// (`fz` N, `kappa`, `alpha_deg`, `gamma_deg`, optional `pressure` Pa overriding the
/// object's). `side` (left or right) mirrors a file measured on the other side; by
/// default the file's own side, nothing mirrored.
#[utoipa::path(post, path = "/v1/tires/forces", tag = "tires", request_body = ForcesBody,
    responses(
        (status = 200, description = "The forces", body = ForcesAnswer),
        super::error::TyreComputeErrors))]
pub async fn post_forces(
    State(state): State<AppState>,
    body: JsonBody,
) -> Result<Json<ForcesAnswer>, AppError> {
    let body = body.value()?;
    compute(&state, move |_| {
        crate::request::tyres::forces(body).map_err(AppError::from)
    })
    .await
    .map(Json)
}

/// The curves of a tyre object: F_y(α) and F_x(κ) at each load (default 0.5, 1 and
/// 1.5 × FNOMIN or `nominal_load`; α over ±ALPMAX or ±15°, κ over KPUMIN–KPUMAX or
/// ±0.3), the combined-slip envelope at each load and the peak μ_y against load, at
/// zero camber in the tyre's own frame; `pressure` (Pa) overrides the object's.
#[utoipa::path(post, path = "/v1/tires/curves", tag = "tires", request_body = CurvesBody,
    responses(
        (status = 200, description = "The curves", body = Curves),
        super::error::TyreComputeErrors))]
pub async fn post_curves(body: JsonBody) -> Result<Json<Curves>, AppError> {
    crate::request::tyres::curves_of(body.value()?)
        .map(Json)
        .map_err(AppError::from)
}
