//! The tyre object of an axle (model.md section 12), tagged by `model`:
//! `theoretical_slip` (the section 4 tyre, [`TyreParams`]; the default when `model` is
//! absent, so every set-up written before MF tyres means what it meant) or
//! `magic_formula` (a `.tir` file, posted or built in, with options).
//!
//! A [`MagicFormulaTyre`] exists only read and checked: it holds its parsed file and
//! the tyre model built from it, so building a vehicle cannot fail and each file is
//! read once per request. Reading is [`crate::request::tyre`]'s job.

use std::collections::BTreeMap;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::schema::TyreParams;
use crate::model::tyre::tir::TirFile;
use crate::model::tyre::{AnyTyre, MagicFormula6, MagicFormulaV1};

/// An axle's tyre, tagged by `model` (model.md section 12). JSON: the theoretical-slip
/// tyre's members (with `"model": "theoretical_slip"` or no `model`), or a
/// `"model": "magic_formula"` object.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
#[schema(as = Tire)]
#[serde(untagged)]
pub enum TyreModel {
    /// The section 4 tyre on the theoretical slip.
    TheoreticalSlip(TyreParams),
    /// A Magic Formula 6.1 / 6.2 tyre read from a `.tir` file.
    MagicFormula(Box<MagicFormulaTyre>),
}

/// The `model` tag of a theoretical-slip tyre (optional: it is the default).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum TheoreticalSlipTag {
    /// The section 4 tyre.
    TheoreticalSlip,
}

/// The `model` tag of a Magic Formula tyre.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum MagicFormulaTag {
    /// A Magic Formula 6.1 / 6.2 tyre read from a `.tir` file.
    MagicFormula,
}

/// A Magic Formula 6.1 / 6.2 tyre object as posted (model.md section 12): exactly one
/// of `tir` and `tir_id`, and options.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[schema(as = MagicFormulaTire)]
#[serde(deny_unknown_fields)]
pub struct MagicFormulaFields {
    /// `magic_formula`.
    pub model: MagicFormulaTag,
    /// The text of a `.tir` file (MSC ADAMS tyre property file, FITTYP 61 or 62).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tir: Option<String>,
    /// The id of a built-in tyre (`GET /v1/tires` lists them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tir_id: Option<String>,
    /// Inflation pressure, Pa; default the file's INFLPRES. Range: the file's
    /// PRESMIN–PRESMAX when it has them, else 0.3–3 × NOMPRES.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(exclusive_minimum = 0)]
    pub pressure: Option<f64>,
    /// MFeval's α* mode: α* = tan α and γ* = sin γ (else α* = α, γ* = γ).
    #[serde(default)]
    pub alpha_star: bool,
    /// λ overrides (dimensionless, each > 0 and ≤ 10) replacing the file's values;
    /// keys among the `[SCALING_COEFFICIENTS]` names (`LMUX`, `LMUY`, `LKX`, `LKY`, …).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub scaling: BTreeMap<String, f64>,
    /// SHA-256 of the file's text (hex). Answers fill it in; a request that gives it
    /// is refused unless the file has that hash (so a recorded set-up cannot silently
    /// run a changed built-in tyre).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tir_sha256: Option<String>,
}

/// A read and checked Magic Formula tyre object: the members as posted (with
/// `tir_sha256` filled in), the file and the tyre model built from them.
#[derive(Clone, Debug)]
pub struct MagicFormulaTyre {
    fields: MagicFormulaFields,
    file: Arc<TirFile>,
    tyre: MagicFormula6,
}

impl MagicFormulaTyre {
    /// Assembles a checked tyre object. Only the reader
    /// ([`crate::request::tyre::read_magic_formula`]) calls this, after every check.
    pub(crate) fn checked(
        fields: MagicFormulaFields,
        file: Arc<TirFile>,
        tyre: MagicFormula6,
    ) -> Self {
        Self { fields, file, tyre }
    }

    /// The members as posted, with `tir_sha256` filled in.
    pub fn fields(&self) -> &MagicFormulaFields {
        &self.fields
    }

    /// The file, read into SI units.
    pub fn file(&self) -> &TirFile {
        &self.file
    }

    /// The tyre model at the object's pressure, α* mode and λ overrides.
    pub fn tyre(&self) -> &MagicFormula6 {
        &self.tyre
    }
}

/// Two tyre objects are equal when their members are: the file and model follow.
impl PartialEq for MagicFormulaTyre {
    fn eq(&self, other: &Self) -> bool {
        self.fields == other.fields
    }
}

impl Serialize for MagicFormulaTyre {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.fields.serialize(serializer)
    }
}

/// Documented as the members it is read from.
impl utoipa::PartialSchema for MagicFormulaTyre {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        <MagicFormulaFields as utoipa::PartialSchema>::schema()
    }
}

impl utoipa::ToSchema for MagicFormulaTyre {
    fn name() -> std::borrow::Cow<'static, str> {
        <MagicFormulaFields as utoipa::ToSchema>::name()
    }

    fn schemas(
        schemas: &mut Vec<(
            String,
            utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
        )>,
    ) {
        <MagicFormulaFields as utoipa::ToSchema>::schemas(schemas);
    }
}

impl<'de> Deserialize<'de> for TyreModel {
    /// Reads and checks the object ([`crate::request::tyre::read`]). Errors name the
    /// member inside the tyre object in their message (`tir: line 212: …`); the set-up
    /// reader [`crate::request::parse::from_value`] reports them at their full paths.
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let value = serde_json::Value::deserialize(deserializer)?;
        crate::request::tyre::read(value).map_err(|error| {
            let parts: Vec<String> = error.errors().iter().map(ToString::to_string).collect();
            serde::de::Error::custom(parts.join("; "))
        })
    }
}

impl TyreModel {
    /// The force law of this tyre for the vehicle model.
    pub fn build(&self) -> AnyTyre {
        match self {
            Self::TheoreticalSlip(params) => AnyTyre::TheoreticalSlip(MagicFormulaV1::new(params)),
            Self::MagicFormula(mf) => AnyTyre::MagicFormula(Box::new(mf.tyre.clone())),
        }
    }

    /// The section 4 parameters, for a theoretical-slip tyre.
    pub fn theoretical_slip(&self) -> Option<&TyreParams> {
        match self {
            Self::TheoreticalSlip(params) => Some(params),
            Self::MagicFormula(_) => None,
        }
    }

    /// The section 4 parameters, for a theoretical-slip tyre, to edit.
    pub fn theoretical_slip_mut(&mut self) -> Option<&mut TyreParams> {
        match self {
            Self::TheoreticalSlip(params) => Some(params),
            Self::MagicFormula(_) => None,
        }
    }

    /// The Magic Formula tyre object, for one.
    pub fn magic_formula(&self) -> Option<&MagicFormulaTyre> {
        match self {
            Self::TheoreticalSlip(_) => None,
            Self::MagicFormula(mf) => Some(mf),
        }
    }
}
