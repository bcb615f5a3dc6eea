//! The body of `/v1/sensitivity` (model.md section 15, issue 11 item 3): a car,
//! speeds, a steer range, optionally the set-up fields (by JSON path; default every
//! numeric field) and (u, δ) points; and which set-up fields have derivatives.

use serde::Deserialize;
use serde_json::Value;
use utoipa::ToSchema;

use super::body::{CarMembers, SetUpPatch, Speeds, SteerRange, parse_body};
use super::map::{LONGITUDINAL_ACCELERATION, MAX_SPEEDS, default_grid};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::solve::{SPEED, STEER_DEG};
use super::validate::Report;
use super::{RequestError, validate_grid};
use crate::map::sensitivity::Field;
use crate::setup::{
    Aero, Axle, Differential, Driveline, Grid, SetUp, Steering, StepRange, TyreModel, TyreParams,
};

/// Most (u, δ) points one request may ask for.
pub const MAX_POINTS: usize = 1_000;
/// Most fields one request may name.
pub const MAX_FIELDS: usize = 200;

/// Body of `POST /v1/sensitivity`. Give exactly one of `setup` and `preset` (the
/// preset optionally with a `patch`); `speeds` and `steer_deg` default to the
/// preset's grid (the `formula` grid for a custom set-up).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SensitivityBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Speeds of the lines whose limits are differentiated, m/s.
    pub speeds: Option<Speeds>,
    /// Road-wheel steer range of every line, deg (the limit is looked for up to its
    /// end, as in a MAP with this grid).
    pub steer_deg: Option<SteerRange>,
    /// Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
    /// The set-up fields to differentiate with respect to, by path
    /// (`rear.roll_stiffness`, `front.tire.friction`); default: every numeric field
    /// of the set-up after defaults are filled (null fields skipped; a Magic Formula
    /// tyre has `pressure`, Pa, and `scaling.LMUX`, `scaling.LMUY`, `scaling.LKX`,
    /// `scaling.LKY`, not its file's raw coefficients). At most 200.
    pub fields: Option<Vec<String>>,
    /// Points (u, δ) at which dρ/dp and dβ/dp are wanted; at most 1000.
    pub points: Option<Vec<SensitivityPoint>>,
}

/// A steady state on the primary branch, by speed and steer.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SensitivityPoint {
    /// Forward speed u, m/s.
    pub u: f64,
    /// Road-wheel steer δ, deg.
    pub delta_deg: f64,
}

impl Ruled for SensitivityBody {
    const COMPONENT: &'static str = "SensitivityBody";
    const RULES: &'static [FieldRule<Self>] = &[FieldRule {
        name: "longitudinal_acceleration",
        range: LONGITUDINAL_ACCELERATION,
        get: |b| b.ax_pseudo,
    }];
}

impl Ruled for SensitivityPoint {
    const COMPONENT: &'static str = "SensitivityPoint";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "u",
            range: SPEED,
            get: |p| Some(p.u),
        },
        FieldRule {
            name: "delta_deg",
            range: STEER_DEG,
            get: |p| Some(p.delta_deg),
        },
    ];
    const LISTS: &'static [ListRule<Self>] = &[];
}

/// A validated `/v1/sensitivity` request.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedSensitivity {
    /// The set-up.
    pub setup: SetUp,
    /// The fields, with their values in the set-up.
    pub fields: Vec<Field>,
    /// Speeds, m/s.
    pub speeds: Vec<f64>,
    /// Steer grid, deg.
    pub steer_deg: StepRange,
    /// a_x^p, m/s².
    pub ax_pseudo: f64,
    /// Points (u in m/s, δ in deg).
    pub points: Vec<(f64, f64)>,
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

/// A `/v1/sensitivity` body read and validated.
pub fn parse_sensitivity(
    body: Value,
    saved: &SavedSetUps,
) -> Result<ValidatedSensitivity, RequestError> {
    parse_body::<SensitivityBody>(body)?.validate(saved)
}

impl SensitivityBody {
    /// Every range and consistency error of the body.
    pub fn validate(self, saved: &SavedSetUps) -> Result<ValidatedSensitivity, RequestError> {
        let mut report = Report::default();
        report.rules("", &self);
        let points = self.points.unwrap_or_default();
        if points.len() > MAX_POINTS {
            report.push(
                "points",
                format!("at most {MAX_POINTS} points (got {})", points.len()),
            );
        } else {
            for (k, p) in points.iter().enumerate() {
                report.rules(&format!("points[{k}]"), p);
            }
        }
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        let defaults = default_grid(car.as_ref());
        let speeds = match self.speeds {
            Some(speeds) => speeds.values("speeds", MAX_SPEEDS, &mut report),
            None => Some(defaults.speeds.clone()),
        };
        let steer_deg: StepRange = self.steer_deg.map_or(defaults.steer_deg, Into::into);
        let grid = Grid {
            speeds: speeds.clone().unwrap_or_default(),
            steer_deg: steer_deg.clone(),
            steer_lines_deg: vec![],
            ay_levels: vec![],
        };
        if speeds.is_some()
            && let Err(errors) = validate_grid(&grid)
        {
            report.absorb_new(errors);
        }
        let available = car.as_ref().map(|c| default_fields(&c.setup));
        let fields = match (&self.fields, &available) {
            (Some(paths), Some(available)) => {
                if paths.len() > MAX_FIELDS {
                    report.push(
                        "fields",
                        format!("at most {MAX_FIELDS} fields (got {})", paths.len()),
                    );
                }
                let mut chosen = Vec::with_capacity(paths.len());
                for (k, path) in paths.iter().enumerate() {
                    match available.iter().find(|f| &f.path == path) {
                        Some(f) if chosen.contains(f) => {
                            report.push(format!("fields[{k}]"), format!("`{path}` is named twice"));
                        }
                        Some(f) => chosen.push(f.clone()),
                        None => report.push(
                            format!("fields[{k}]"),
                            format!(
                                "`{path}` is not a numeric field of this set-up with a derivative (dot-separated JSON names, like `rear.roll_stiffness`; null fields and Magic Formula tyre members have none)"
                            ),
                        ),
                    }
                }
                chosen
            }
            (None, Some(available)) => available.clone(),
            _ => vec![],
        };
        report.finish().map_err(RequestError::Invalid)?;
        let Some(car) = car else {
            return Err(RequestError::Internal(
                "a sensitivity request without a car".to_owned(),
            ));
        };
        Ok(ValidatedSensitivity {
            setup: car.setup,
            fields,
            speeds: speeds.unwrap_or_default(),
            steer_deg,
            ax_pseudo: self.ax_pseudo.unwrap_or(0.0),
            points: points.iter().map(|p| (p.u, p.delta_deg)).collect(),
            saved: car.saved,
        })
    }
}

/// The unit of the set-up field at `path` (as the rules tables state it; `m` for a
/// camber arm), `""` for a dimensionless one.
pub fn unit(path: &str) -> &'static str {
    fn find<T: Ruled>(name: &str) -> Option<&'static str> {
        T::RULES
            .iter()
            .find(|r| r.name == name)
            .map(|r| r.range.unit)
    }
    let segments: Vec<&str> = path.split('.').collect();
    let found = match segments.as_slice() {
        [name] => find::<SetUp>(name),
        ["steering", name] => find::<Steering>(name),
        ["aero", name] => find::<Aero>(name),
        ["driveline", "differential", name] => find::<Differential>(name),
        ["driveline", name] => find::<Driveline>(name),
        [_, "camber_arm"] => Some("m"),
        [_, "tire", "pressure"] => Some("Pa"),
        [_, "tire", "scaling", _] => Some(""),
        [_, "tire", name] => find::<TyreParams>(name),
        [_, name] => find::<Axle>(name),
        _ => None,
    };
    found.unwrap_or("")
}

/// Every numeric field of `setup` after its defaults are filled, by JSON path in
/// document order: the default list of a sensitivity request. Fields left null (rigid
/// tyres, an infinite camber arm) are skipped; a Magic Formula tyre has its pressure
/// (the file's INFLPRES when the set-up gives none) and its λ scalings LMUX, LMUY,
/// LKX, LKY (the file's or the set-up's), not its file's raw coefficients.
pub fn default_fields(setup: &SetUp) -> Vec<Field> {
    fn walk(setup: &SetUp, value: &Value, prefix: &str, out: &mut Vec<Field>) {
        match value {
            Value::Object(members) => {
                let axle = match prefix {
                    "front.tire" => Some(&setup.front),
                    "rear.tire" => Some(&setup.rear),
                    _ => None,
                };
                if let Some(TyreModel::MagicFormula(mf)) = axle.map(|a| &a.tyre) {
                    out.extend(mf.tyre().differentiable_fields().into_iter().map(
                        |(name, value)| Field {
                            path: format!("{prefix}.{name}"),
                            value,
                        },
                    ));
                    return;
                }
                for (name, member) in members {
                    walk(setup, member, &super::rules::join(prefix, name), out);
                }
            }
            Value::Number(n) => {
                if let Some(value) = n.as_f64() {
                    out.push(Field {
                        path: prefix.to_owned(),
                        value,
                    });
                }
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    if let Ok(value) = serde_json::to_value(setup) {
        walk(setup, &value, "", &mut out);
    }
    out
}

/// `fields` and `points` with their `maxItems` in the document.
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::Schema;
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut("SensitivityBody") {
        for (name, max) in [("fields", MAX_FIELDS), ("points", MAX_POINTS)] {
            if let Some(RefOr::T(Schema::Array(list))) = body.properties.get_mut(name) {
                list.max_items = Some(max);
            }
        }
    }
}
