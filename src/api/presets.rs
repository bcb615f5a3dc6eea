//! `GET /v1/presets` and `GET /v1/presets/{id}`: the built-in cars.

use axum::Json;
use axum::extract::Path;
use axum::extract::rejection::PathRejection;
use serde::Serialize;

use super::error::{AppError, ErrorCode};
use crate::setup::{Grid, SetUp, preset, presets};

/// One entry of the preset list.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PresetSummary {
    /// Identifier (`formula`, `gp2`, …).
    pub id: &'static str,
    /// The car's name (the set-up's `name`).
    pub name: String,
    /// One line saying what the car is.
    pub description: &'static str,
}

/// One preset in full: its set-up and default grid.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct PresetDetail {
    /// Identifier.
    pub id: &'static str,
    /// The car's name.
    pub name: String,
    /// One line saying what the car is.
    pub description: &'static str,
    /// The set-up, every field given.
    pub setup: &'static SetUp,
    /// The default MAP grid for this car.
    pub grid: &'static Grid,
}

/// The built-in cars: id, name and a one-line description.
#[utoipa::path(get, path = "/v1/presets", tag = "presets", responses(
    (status = 200, description = "The presets", body = Vec<PresetSummary>)))]
pub async fn list() -> Json<Vec<PresetSummary>> {
    Json(
        presets()
            .iter()
            .map(|p| PresetSummary {
                id: p.id,
                name: p.setup.name.clone(),
                description: p.description,
            })
            .collect(),
    )
}

/// One built-in car: its set-up (every field given) and its default grid.
#[utoipa::path(get, path = "/v1/presets/{id}", tag = "presets",
    params(("id" = String, Path, description = "Preset id: formula, gp2, fsae or road")),
    responses(
        (status = 200, description = "The preset", body = PresetDetail),
        super::error::PresetErrors))]
pub async fn get(id: Result<Path<String>, PathRejection>) -> Result<Json<PresetDetail>, AppError> {
    let Path(id) = id.map_err(|e| AppError::new(ErrorCode::InvalidPath, e.body_text()))?;
    let p = preset(&id).ok_or_else(|| AppError::unknown_preset(&id))?;
    Ok(Json(PresetDetail {
        id: p.id,
        name: p.setup.name.clone(),
        description: p.description,
        setup: &p.setup,
        grid: &p.grid,
    }))
}
