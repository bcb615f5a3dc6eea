//! The bodies of `POST /v1/tires/forces` and `POST /v1/tires/curves` (issue 10,
//! model.md section 12): a tyre object as on an axle, and the points or loads to
//! evaluate it at, validated with every error naming its member.

use serde::Deserialize;
use serde_json::Value;
use utoipa::ToSchema;

use super::RequestError;
use super::body::parse_body;
use super::rules::{FieldError, Range};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::tyre::{TyreObjectError, pressure_range, read};
use super::validate::Report;
use crate::model::tyre::curves::{Curves, Sweeps, curves};
use crate::model::tyre::{AnyTyre, MagicFormula6, MfOptions, WheelSide};
use crate::setup::TyreModel;

/// Most points of one `/v1/tires/forces` request.
pub const MAX_POINTS: usize = 100_000;
/// Most loads of one `/v1/tires/curves` request.
pub const MAX_LOADS: usize = 20;
/// A vertical load, N.
pub const FZ: Range = Range::above_to(0.0, 1e6, "N");
/// A slip angle or inclination, deg.
pub const ANGLE_DEG: Range = Range::between(-89.0, 89.0, "deg");
/// A practical longitudinal slip κ (dimensionless).
pub const KAPPA: Range = Range::between(-1.0, 10.0, "");

/// The side of the car a tyre is evaluated on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// A left wheel (j = 1).
    Left,
    /// A right wheel (j = 2).
    Right,
}

/// The points of `/v1/tires/forces`: columns of equal length.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ForcePoints {
    /// Vertical loads F_z, N (each > 0).
    pub fz: Vec<f64>,
    /// Practical longitudinal slips κ (dimensionless).
    pub kappa: Vec<f64>,
    /// Slip angles α, deg.
    pub alpha_deg: Vec<f64>,
    /// Inclinations γ, deg (ISO-W, model.md section 1's sign).
    pub gamma_deg: Vec<f64>,
    /// Inflation pressures, Pa, overriding the tyre object's (Magic Formula tyres
    /// only; each within the file's range).
    pub pressure: Option<Vec<f64>>,
}

/// Body of `POST /v1/tires/forces`.
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ForcesBody {
    /// A tyre object, as on an axle.
    pub tire: TyreModel,
    /// The points, at most 100 000.
    pub points: ForcePoints,
    /// The wheel's side; default the file's own (nothing mirrored).
    pub side: Option<Side>,
}

/// Body of `POST /v1/tires/curves`.
#[derive(Clone, Debug, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CurvesBody {
    /// A tyre object, as on an axle.
    pub tire: TyreModel,
    /// Loads of the curves, N (at most 20); default 0.5, 1 and 1.5 × FNOMIN (or
    /// `nominal_load`).
    pub fz: Option<Vec<f64>>,
    /// Inflation pressure, Pa, overriding the tyre object's (Magic Formula tyres only).
    pub pressure: Option<f64>,
}

impl Ruled for ForcePoints {
    const COMPONENT: &'static str = "ForcePoints";
    const RULES: &'static [FieldRule<Self>] = &[];
    const LISTS: &'static [ListRule<Self>] = &[
        ListRule {
            name: "fz",
            min_items: 0,
            max_items: MAX_POINTS,
            item: FZ,
            get: |p| Some(&p.fz),
        },
        ListRule {
            name: "kappa",
            min_items: 0,
            max_items: MAX_POINTS,
            item: KAPPA,
            get: |p| Some(&p.kappa),
        },
        ListRule {
            name: "alpha_deg",
            min_items: 0,
            max_items: MAX_POINTS,
            item: ANGLE_DEG,
            get: |p| Some(&p.alpha_deg),
        },
        ListRule {
            name: "gamma_deg",
            min_items: 0,
            max_items: MAX_POINTS,
            item: ANGLE_DEG,
            get: |p| Some(&p.gamma_deg),
        },
    ];
}

impl Ruled for CurvesBody {
    const COMPONENT: &'static str = "CurvesBody";
    const RULES: &'static [FieldRule<Self>] = &[];
    const LISTS: &'static [ListRule<Self>] = &[ListRule {
        name: "fz",
        min_items: 1,
        max_items: MAX_LOADS,
        item: FZ,
        get: |b| b.fz.as_deref(),
    }];
}

/// Writes the tyre bodies' rules into their schemas: the points' and loads' tables,
/// and "a pressure only with a Magic Formula tyre" (`oneOf` a theoretical-slip tyre
/// without pressures and a Magic Formula one; a Magic Formula pressure's range is its
/// file's, see [`super::tyre::apply_bounds`]).
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use super::setup_rules::apply;
    use utoipa::openapi::schema::{ObjectBuilder, OneOfBuilder, Schema, Type};
    use utoipa::openapi::{Ref, RefOr};
    apply::<ForcePoints>(doc);
    apply::<CurvesBody>(doc);
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    let null = || ObjectBuilder::new().schema_type(Type::Null);
    let branches = |without_pressure: ObjectBuilder| {
        OneOfBuilder::new()
            .item(
                without_pressure
                    .title(Some("a theoretical_slip tyre"))
                    .property("tire", Ref::from_schema_name("TireParams")),
            )
            .item(
                ObjectBuilder::new()
                    .title(Some("a magic_formula tyre"))
                    .property("tire", Ref::from_schema_name("MagicFormulaTire")),
            )
    };
    let choices = [
        (
            "CurvesBody",
            branches(ObjectBuilder::new().property("pressure", null())),
        ),
        (
            "ForcesBody",
            branches(
                ObjectBuilder::new()
                    .property("points", ObjectBuilder::new().property("pressure", null())),
            ),
        ),
    ];
    for (component, choice) in choices {
        let Some(RefOr::T(Schema::Object(object))) = components.schemas.get(component) else {
            continue;
        };
        let schema = super::setup_rules::with_choice(object.clone(), choice);
        components
            .schemas
            .insert(component.to_owned(), RefOr::T(schema));
    }
}

/// The forces at each point: columns.
#[derive(Clone, Debug, PartialEq, serde::Serialize, ToSchema)]
pub struct ForceColumns {
    /// Longitudinal forces F_x, N.
    pub fx: Vec<f64>,
    /// Lateral forces F_y, N.
    pub fy: Vec<f64>,
    /// Whether each point lies within the file's FZ, κ, α and γ ranges (in the file's
    /// frame); always true for a theoretical_slip tyre.
    pub inside_range: Vec<bool>,
}

/// The answer of `POST /v1/tires/forces`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, ToSchema)]
pub struct ForcesAnswer {
    /// One entry per point.
    pub points: ForceColumns,
}

/// Reads a body with a `tire` member: its tyre problems at their paths (`tire.tir:
/// line 206: …`), then the body's first structural error.
fn parse_with_tyre<T: serde::de::DeserializeOwned>(body: Value) -> Result<T, RequestError> {
    if let Some(tyre) = body.get("tire") {
        match read(tyre.clone()) {
            Err(TyreObjectError::Shape(e)) => {
                return Err(RequestError::Invalid(vec![e.within("tire")]));
            }
            Err(TyreObjectError::Invalid(errors)) => {
                return Err(RequestError::Invalid(
                    errors.into_iter().map(|e| e.within("tire")).collect(),
                ));
            }
            Ok(_) => {}
        }
    }
    parse_body(body)
}

/// The errors recorded so far, leaving the report empty; `None` when there are none.
fn take_errors(report: &mut Report) -> Option<Vec<FieldError>> {
    std::mem::take(report).finish().err()
}

/// The tyre of `object` at `pressure` (Pa, overriding the object's), or the error at
/// `path`.
fn at_pressure(object: &TyreModel, pressure: f64, path: &str) -> Result<AnyTyre, FieldError> {
    let Some(mf) = object.magic_formula() else {
        return Err(FieldError::new(
            path,
            "a theoretical_slip tyre has no inflation pressure: leave it out",
        ));
    };
    let range = pressure_range(mf.file()).ok_or_else(|| {
        FieldError::new(
            path,
            "this file has no NOMPRES, so a pressure has no effect",
        )
    })?;
    range.check(path, pressure)?;
    let fields = mf.fields();
    let options = MfOptions {
        pressure: Some(pressure),
        alpha_star: fields.alpha_star,
        scaling: fields
            .scaling
            .iter()
            .map(|(k, &v)| (k.clone(), v))
            .collect(),
    };
    MagicFormula6::new(mf.file(), &options)
        .map(|t| AnyTyre::MagicFormula(Box::new(t)))
        .map_err(|e| FieldError::new(path, e.to_string()))
}

/// A `/v1/tires/forces` body read, validated and evaluated.
pub fn forces(body: Value) -> Result<ForcesAnswer, RequestError> {
    let body: ForcesBody = parse_with_tyre(body)?;
    let mut report = Report::default();
    let p = &body.points;
    let n = p.fz.len();
    if n > MAX_POINTS {
        report.push(
            "points.fz",
            format!("at most {MAX_POINTS} points (got {n})"),
        );
    }
    let pressure_len = p.pressure.as_ref().map(Vec::len);
    for (name, len) in [
        ("kappa", Some(p.kappa.len())),
        ("alpha_deg", Some(p.alpha_deg.len())),
        ("gamma_deg", Some(p.gamma_deg.len())),
        ("pressure", pressure_len),
    ] {
        if let Some(len) = len.filter(|&len| len != n) {
            report.push(
                format!("points.{name}"),
                format!("must have as many values as points.fz ({n}), got {len}"),
            );
        }
    }
    if let Some(e) = take_errors(&mut report) {
        return Err(RequestError::Invalid(e));
    }
    report.rules("points", p);
    super::validate::check_tyre(&mut report, "tire", &body.tire);
    // One tyre per distinct pressure (a sweep has few).
    let base = body.tire.build();
    let mut tyres: Vec<(f64, AnyTyre)> = Vec::new();
    let mut which = Vec::with_capacity(if pressure_len.is_some() { n } else { 0 });
    for (k, &pressure) in p.pressure.iter().flatten().enumerate() {
        if let Some(i) = tyres.iter().position(|(q, _)| *q == pressure) {
            which.push(i);
            continue;
        }
        match at_pressure(&body.tire, pressure, &format!("points.pressure[{k}]")) {
            Ok(t) => {
                tyres.push((pressure, t));
                which.push(tyres.len() - 1);
            }
            Err(e) => {
                report.absorb("", vec![e]);
                which.push(usize::MAX);
            }
        }
    }
    if let Some(e) = take_errors(&mut report) {
        return Err(RequestError::Invalid(e));
    }
    let side = body.side.map(|s| match s {
        Side::Left => WheelSide::Left,
        Side::Right => WheelSide::Right,
    });
    let mut out = ForceColumns {
        fx: Vec::with_capacity(n),
        fy: Vec::with_capacity(n),
        inside_range: Vec::with_capacity(n),
    };
    for k in 0..n {
        let tyre = which.get(k).map_or(&base, |&i| &tyres[i].1);
        let (fz, kappa) = (p.fz[k], p.kappa[k]);
        let (alpha, gamma) = (p.alpha_deg[k].to_radians(), p.gamma_deg[k].to_radians());
        let (fx, fy, outside) = match tyre {
            AnyTyre::MagicFormula(mf) => {
                let (fx, fy, side) = match side {
                    Some(side) => {
                        let (fx, fy) = mf.forces_on_side(side, fz, kappa, alpha, gamma);
                        (fx, fy, side)
                    }
                    None => {
                        let (fx, fy) = mf.forces_in_file_frame(fz, kappa, alpha, gamma);
                        // A side the file is not mirrored on: its own frame.
                        let own = if mf.mirrored(WheelSide::Left) {
                            WheelSide::Right
                        } else {
                            WheelSide::Left
                        };
                        (fx, fy, own)
                    }
                };
                (
                    fx,
                    fy,
                    mf.inputs_outside_range(side, fz, kappa, alpha, gamma),
                )
            }
            AnyTyre::TheoreticalSlip(_) => {
                let (fx, fy) = tyre.forces_at_slip(fz, kappa, alpha, gamma);
                (fx, fy, false)
            }
        };
        out.fx.push(fx);
        out.fy.push(fy);
        out.inside_range.push(!outside);
    }
    if out.fx.iter().chain(&out.fy).any(|f| !f.is_finite()) {
        return Err(RequestError::Internal(
            "a tyre force is not finite at these inputs".to_owned(),
        ));
    }
    Ok(ForcesAnswer { points: out })
}

/// A `/v1/tires/curves` body read, validated and evaluated.
pub fn curves_of(body: Value) -> Result<Curves, RequestError> {
    parse_with_tyre::<CurvesBody>(body)?.curves()
}

impl CurvesBody {
    /// The curves this body asks for, after its rules (the CLI builds the body).
    ///
    /// # Errors
    /// Every range error of the loads, the pressure and a theoretical-slip tyre.
    pub fn curves(self) -> Result<Curves, RequestError> {
        curves_of_body(self)
    }
}

/// The curves of a read body.
fn curves_of_body(body: CurvesBody) -> Result<Curves, RequestError> {
    let mut report = Report::default();
    let tyre = match body.pressure {
        None => Some(body.tire.build()),
        Some(p) => match at_pressure(&body.tire, p, "pressure") {
            Ok(t) => Some(t),
            Err(e) => {
                report.absorb("", vec![e]);
                None
            }
        },
    };
    report.rules("", &body);
    super::validate::check_tyre(&mut report, "tire", &body.tire);
    if let Some(errors) = take_errors(&mut report) {
        return Err(RequestError::Invalid(errors));
    }
    let Some(tyre) = tyre else {
        return Err(RequestError::Internal("a tyre without an error".to_owned()));
    };
    let sweeps: Sweeps = tyre.default_sweeps();
    let f0 = sweeps.nominal_load;
    let loads = body.fz.unwrap_or_else(|| vec![0.5 * f0, f0, 1.5 * f0]);
    Ok(curves(&tyre, &loads, sweeps))
}
