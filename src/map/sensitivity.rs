//! Exact set-up sensitivities (model.md section 15, issue 11 item 3): for every speed,
//! the derivative of the line's limit ã_y with respect to every requested set-up
//! field, and the derivatives of ρ and β at given (u, δ) points.
//!
//! The limit is located by the ordinary trace ([`line::limit_state`]); its derivative
//! comes from the vehicle's constants as dual numbers over the fields
//! ([`Vehicle::with_field_derivatives`]), [`FIELD_CHUNK`] fields per forward pass,
//! with one factorisation per target:
//! - an interior maximum of ã_y (envelope theorem) and a range end: ∂ã_y/∂p at fixed
//!   δ, u ∂r/∂p with ∂x/∂p = −J⁻¹ ∂R/∂p;
//! - a fold: the extended system R = 0, J φ = 0, φ₀·φ = 1 in (x, δ, φ) differentiated
//!   (its matrix needs the derivatives of J φ, from a second-order pass:
//!   [`FoldDual`], first order in (y, p) over a first-order dual along φ).
//!
//! Derivatives are per unit of the field as posted, except angle fields (`_deg`),
//! whose derivatives are per radian.

use nalgebra::{SMatrix, SVector};
use num_dual::{Derivative, Dual64};
use rayon::prelude::*;
use serde::Serialize;

use super::line::{LimitKind, limit_state};
use crate::model::{FIELD_CHUNK, FOLD_FIELDS, FOLD_STATE, FieldDual, FoldDual, Vehicle};
use crate::setup::SetUp;
use crate::solve::Problem;
use crate::solve::continuation::{self, Cancelled};
use crate::solve::problem::{DELTA, Y, YAW_RATE};
use crate::solve::refine::{self, RefineError};

/// One set-up field to differentiate with respect to.
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    /// JSON path in the set-up, as `rear.roll_stiffness`.
    pub path: String,
    /// Its value in the set-up, in the field's unit (degrees for `_deg` fields).
    pub value: f64,
}

/// The limit of one speed line.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct SpeedLimit {
    /// Forward speed u, m/s.
    pub u: f64,
    /// The limit ã_y, m/s² (null when the line has no point).
    pub ay: Option<f64>,
    /// What the limit is; the derivatives of a `none` limit are null.
    pub kind: LimitKind,
}

/// The derivatives of one (u, δ) point's ρ and β.
#[derive(Clone, Debug, PartialEq)]
pub struct PointDerivatives {
    /// dρ/dp per field, 1/m per unit of the field.
    pub d_rho: Vec<f64>,
    /// dβ/dp per field, rad per unit of the field.
    pub d_beta: Vec<f64>,
}

/// The sensitivities of one request, in the order of its speeds, fields and points.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensitivities {
    /// Per speed.
    pub limits: Vec<SpeedLimit>,
    /// Per speed, d(limit ã_y)/dp per field (m/s² per unit of the field), or `None`.
    pub d_limit_ay: Vec<Option<Vec<f64>>>,
    /// Per point: the derivatives, or why there are none.
    pub points: Vec<Result<PointDerivatives, &'static str>>,
    /// Newton solves made (traces and point solves).
    pub solves: u64,
}

/// Why a point has no derivatives: it is not on the primary branch.
pub const BEYOND_LIMIT: &str =
    "beyond the limit: the primary branch at this speed does not reach this steer";
/// Why a point has no derivatives: it could not be solved.
pub const NOT_SOLVED: &str = "no steady state could be solved at this point";
/// Why a point has no derivatives: its Jacobian is singular (a fold).
pub const SINGULAR: &str =
    "the steady state is a fold (singular Jacobian): its derivatives are unbounded";

/// The answer of `/v1/sensitivity` and `gripmap sensitivity`.
#[derive(Clone, Debug, Serialize, utoipa::ToSchema)]
pub struct SensitivityAnswer {
    /// The limit of each speed line, in the order of the speeds.
    pub limits: Vec<SpeedLimit>,
    /// One entry per field, in the order asked for (default: the set-up's order).
    pub fields: Vec<FieldSensitivity>,
    /// One entry per requested point.
    pub points: Vec<PointSensitivity>,
    /// What the computation cost.
    pub stats: SensitivityStats,
}

/// The sensitivities of the limit to one set-up field, one value per speed (null
/// where the limit's kind is `none`).
#[derive(Clone, Debug, Serialize, utoipa::ToSchema)]
pub struct FieldSensitivity {
    /// The field's JSON path in the set-up, as `rear.roll_stiffness`.
    pub path: String,
    /// Its value in the set-up, in `unit`.
    pub value: f64,
    /// The field's unit (`deg` for angles, whose derivatives are per radian; empty
    /// when dimensionless).
    pub unit: &'static str,
    /// d(limit ã_y)/dp, m/s² per unit of the field (per rad for `_deg` fields).
    pub d_limit_ay: Vec<Option<f64>>,
    /// (p/ã*)(dã*/dp), dimensionless: the limit's relative change per relative change
    /// of the field (null also where ã* = 0).
    pub elasticity: Vec<Option<f64>>,
    /// The linear estimate of the change of the limit for a +1 % change of the field,
    /// m/s² (derivative × 1 % of the value).
    pub one_percent: Vec<Option<f64>>,
}

/// dρ/dp and dβ/dp at one (u, δ), by field path; null with a `reason` where the point
/// has none.
#[derive(Clone, Debug, Serialize, utoipa::ToSchema)]
pub struct PointSensitivity {
    /// Forward speed, m/s.
    pub u: f64,
    /// Road-wheel steer, deg.
    pub delta_deg: f64,
    /// dρ/dp, 1/m per unit of each field (per rad for `_deg` fields).
    pub d_rho: Option<std::collections::BTreeMap<String, f64>>,
    /// dβ/dp, rad per unit of each field (per rad for `_deg` fields).
    pub d_beta: Option<std::collections::BTreeMap<String, f64>>,
    /// Why the derivatives are null (beyond the limit, not solved, a fold).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub reason: Option<&'static str>,
}

/// What a sensitivity computation cost.
#[derive(Clone, Copy, Debug, Serialize, utoipa::ToSchema)]
pub struct SensitivityStats {
    /// Fields differentiated.
    pub fields: usize,
    /// Speed lines traced.
    pub speeds: usize,
    /// Points solved.
    pub points: usize,
    /// Newton solves made (traces count one per continuation step).
    pub solves: u64,
    /// Wall time of the computation, ms.
    pub time_ms: f64,
}

impl SensitivityAnswer {
    /// The answer of `result` for `fields` (each with its unit in `units`) and the
    /// requested `points` (u in m/s, δ in deg), computed in `time_ms`.
    pub fn new(
        result: &Sensitivities,
        fields: &[Field],
        units: &[&'static str],
        points: &[(f64, f64)],
        time_ms: f64,
    ) -> Self {
        let fields_out = fields
            .iter()
            .enumerate()
            .map(|(k, f)| {
                let d: Vec<Option<f64>> = result
                    .d_limit_ay
                    .iter()
                    .map(|d| d.as_ref().map(|d| d[k]))
                    .collect();
                // per unit of the field as posted (per degree for angles)
                let per_unit = |d: f64| d / per_radian(&f.path);
                let elasticity = d
                    .iter()
                    .zip(&result.limits)
                    .map(|(d, l)| match (d, l.ay) {
                        (Some(d), Some(ay)) if ay != 0.0 => Some(f.value / ay * per_unit(*d)),
                        _ => None,
                    })
                    .collect();
                let one_percent = d
                    .iter()
                    .map(|d| d.map(|d| per_unit(d) * 0.01 * f.value))
                    .collect();
                FieldSensitivity {
                    path: f.path.clone(),
                    value: f.value,
                    unit: units.get(k).copied().unwrap_or(""),
                    d_limit_ay: d,
                    elasticity,
                    one_percent,
                }
            })
            .collect();
        let by_path = |d: &[f64]| {
            fields
                .iter()
                .zip(d)
                // + 0.0: an exact zero is reported as 0, not −0
                .map(|(f, d)| (f.path.clone(), *d + 0.0))
                .collect::<std::collections::BTreeMap<_, _>>()
        };
        let points_out = points
            .iter()
            .zip(&result.points)
            .map(|(&(u, delta_deg), p)| match p {
                Ok(p) => PointSensitivity {
                    u,
                    delta_deg,
                    d_rho: Some(by_path(&p.d_rho)),
                    d_beta: Some(by_path(&p.d_beta)),
                    reason: None,
                },
                Err(reason) => PointSensitivity {
                    u,
                    delta_deg,
                    d_rho: None,
                    d_beta: None,
                    reason: Some(reason),
                },
            })
            .collect();
        Self {
            limits: result.limits.clone(),
            fields: fields_out,
            points: points_out,
            stats: SensitivityStats {
                fields: fields.len(),
                speeds: result.limits.len(),
                points: points.len(),
                solves: result.solves,
                time_ms,
            },
        }
    }
}

/// Whether `path` is an angle in degrees, whose derivatives are reported per radian.
pub fn is_degrees(path: &str) -> bool {
    path.ends_with("_deg")
}

/// The sensitivities of `setup` with respect to `fields` at `speeds` (m/s) over the
/// steer grid `grid_deg` (deg), pseudo longitudinal acceleration `ax_pseudo` (m/s²),
/// and at the points `points` (u in m/s, δ in deg). Speeds and points run in parallel
/// on the current rayon pool.
pub fn sensitivities(
    setup: &SetUp,
    fields: &[Field],
    speeds: &[f64],
    grid_deg: &[f64],
    ax_pseudo: f64,
    points: &[(f64, f64)],
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<Sensitivities, Cancelled> {
    let vehicle = Vehicle::new(setup);
    let per_speed = speeds
        .par_iter()
        .map(|&u| {
            let problem = Problem {
                vehicle: &vehicle,
                u,
                ax_pseudo,
            };
            let (state, branch) = limit_state(&problem, grid_deg, cancelled)?;
            let solves = u64::from(branch.solves) + 1;
            let (limit, d) = match state {
                None => (
                    SpeedLimit {
                        u,
                        ay: None,
                        kind: LimitKind::None,
                    },
                    None,
                ),
                Some((y, kind)) => {
                    let d = match kind {
                        LimitKind::None => None,
                        LimitKind::Maximum | LimitKind::Range => {
                            Some(fixed_delta(setup, &problem, fields, &y).0)
                        }
                        LimitKind::Fold => fold(setup, &problem, fields, &y),
                    };
                    let limit = SpeedLimit {
                        u,
                        ay: Some(problem.ay(&y)),
                        kind,
                    };
                    (limit, d)
                }
            };
            Ok((limit, d, solves))
        })
        .collect::<Result<Vec<_>, Cancelled>>()?;
    let point_results = points
        .par_iter()
        .map(|&(u, delta_deg)| point(setup, &vehicle, fields, u, delta_deg, ax_pseudo, cancelled))
        .collect::<Result<Vec<_>, Cancelled>>()?;
    let solves =
        per_speed.iter().map(|p| p.2).sum::<u64>() + point_results.iter().map(|p| p.1).sum::<u64>();
    let (limits, d_limit_ay) = per_speed.into_iter().map(|(l, d, _)| (l, d)).unzip();
    Ok(Sensitivities {
        limits,
        d_limit_ay,
        points: point_results.into_iter().map(|p| p.0).collect(),
        solves,
    })
}

/// The derivatives of ρ and β at (u, δ): on the primary branch traced to δ.
fn point(
    setup: &SetUp,
    vehicle: &Vehicle,
    fields: &[Field],
    u: f64,
    delta_deg: f64,
    ax_pseudo: f64,
    cancelled: &dyn Fn() -> bool,
) -> Result<(Result<PointDerivatives, &'static str>, u64), Cancelled> {
    let problem = Problem {
        vehicle,
        u,
        ax_pseudo,
    };
    let delta = delta_deg.to_radians();
    let solved = if delta == 0.0 {
        continuation::straight_running(&problem).map_err(|_| NOT_SOLVED)
    } else {
        let branch = continuation::trace(&problem, delta, cancelled)?;
        refine::at_delta(&problem, &branch, delta).map_err(|e| match e {
            RefineError::OutOfReach => BEYOND_LIMIT,
            _ => NOT_SOLVED,
        })
    };
    let result = solved.and_then(|s| {
        let (d_r, d_v) = fixed_delta(setup, &problem, fields, &s.y);
        if d_r.iter().chain(&d_v).all(|d| d.is_finite()) {
            // ρ = r/u, β = v/u at fixed u; d_r holds u ∂r/∂p.
            Ok(PointDerivatives {
                d_rho: d_r.iter().map(|d| d / (u * u)).collect(),
                d_beta: d_v.iter().map(|d| d / u).collect(),
            })
        } else {
            Err(SINGULAR)
        }
    });
    Ok((result, 1))
}

/// The seeded reader of set-up fields for [`Vehicle::with_field_derivatives`]:
/// `chunk[k]` gets the unit derivative `seed(value, k)`, every other field a constant.
fn seeded<'a, S: From<f64>>(
    chunk: &'a [Field],
    seed: impl Fn(f64, usize) -> S + 'a,
) -> impl FnMut(&str, f64) -> S + 'a {
    move |path, value| match chunk.iter().position(|f| f.path == path) {
        Some(k) => seed(value, k),
        None => S::from(value),
    }
}

/// Per field, in the field's unit, at the solution `y` with δ fixed: u ∂r/∂p (the
/// change of ã_y, m/s²) and ∂v/∂p (m/s), from ∂x/∂p = −J⁻¹ ∂R/∂p. Angle fields per
/// radian.
fn fixed_delta<T: crate::model::tyre::Tyre>(
    setup: &SetUp,
    problem: &Problem<'_, T>,
    fields: &[Field],
    y: &Y,
) -> (Vec<f64>, Vec<f64>) {
    let (_, jac) = problem.jacobian(y);
    let j: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
    let lu = j.lu();
    let us = problem.vehicle.unknown_scale(problem.u);
    let rs = problem.vehicle.residual_scale();
    let (x, delta) = problem.si(y);
    let mut d_ay = Vec::with_capacity(fields.len());
    let mut d_v = Vec::with_capacity(fields.len());
    for chunk in fields.chunks(FIELD_CHUNK) {
        let mut field = seeded(chunk, |v, k| {
            FieldDual::new(
                v,
                Derivative::derivative_generic(nalgebra::Const, nalgebra::U1, k),
            )
        });
        let dual = Vehicle::with_field_derivatives(setup, &mut field);
        let r = dual
            .equilibrium(
                problem.u,
                problem.ax_pseudo,
                x.map(FieldDual::from),
                FieldDual::from(delta),
            )
            .residual;
        let eps = r.map(|r| {
            r.eps
                .unwrap_generic(nalgebra::Const::<FIELD_CHUNK>, nalgebra::U1)
        });
        for (k, f) in chunk.iter().enumerate() {
            let rhs = SVector::<f64, 5>::from_fn(|i, _| -eps[i][k] / rs[i]);
            let dy = lu.solve(&rhs).unwrap_or_else(|| SVector::repeat(f64::NAN));
            let per_radian = per_radian(&f.path);
            d_ay.push(dy[YAW_RATE] * us[YAW_RATE] * problem.u * per_radian);
            d_v.push(dy[0] * us[0] * per_radian);
        }
    }
    (d_ay, d_v)
}

/// The factor from a derivative per unit of the field to the reported one: 180/π
/// for angle fields in degrees (per radian), 1 otherwise.
fn per_radian(path: &str) -> f64 {
    if is_degrees(path) {
        1.0_f64.to_degrees()
    } else {
        1.0
    }
}

/// d(ã_y at the fold)/dp per field: the Moore–Spence system of the fold in
/// (y, φ) — R(y) = 0, J(y) φ = 0, φ₀·φ = 1 — differentiated with respect to p and
/// solved by one adjoint (M^T w = e_r, dy_r/dp = −w·∂(R, Jφ, 0)/∂p). `None` when the
/// fold's matrix is singular (a degenerate fold).
fn fold<T: crate::model::tyre::Tyre>(
    setup: &SetUp,
    problem: &Problem<'_, T>,
    fields: &[Field],
    y: &Y,
) -> Option<Vec<f64>> {
    let (_, jac) = problem.jacobian(y);
    let j: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
    let svd = j.svd(false, true);
    let v_t = svd.v_t?;
    let smallest = svd.singular_values.imin();
    let phi: SVector<f64, 5> = v_t.row(smallest).transpose();
    let us = problem.vehicle.unknown_scale(problem.u);
    let rs = problem.vehicle.residual_scale();
    const N: usize = FOLD_STATE + FOLD_FIELDS;
    let state_seed = |k: usize| {
        let inner = Dual64::new(y[k], if k < 5 { phi[k] } else { 0.0 });
        FoldDual::new(
            inner,
            Derivative::derivative_generic(nalgebra::Const::<N>, nalgebra::U1, k),
        )
    };
    let mut w: Option<SVector<f64, 11>> = None;
    let mut out = Vec::with_capacity(fields.len());
    let chunks: Vec<&[Field]> = if fields.is_empty() {
        vec![&[]]
    } else {
        fields.chunks(FOLD_FIELDS).collect()
    };
    for chunk in chunks {
        let mut field = seeded(chunk, |v, k| {
            FoldDual::new(
                Dual64::from(v),
                Derivative::derivative_generic(nalgebra::Const::<N>, nalgebra::U1, FOLD_STATE + k),
            )
        });
        let dual = Vehicle::with_field_derivatives(setup, &mut field);
        let x = [0, 1, 2, 3, 4].map(|k| state_seed(k) * us[k]);
        let r = dual
            .equilibrium(problem.u, problem.ax_pseudo, x, state_seed(DELTA))
            .residual;
        // eps[i][k]: ∂(R_i/rs_i)/∂z_k (re) and its derivative along φ, ∂(Jφ)_i/∂z_k (eps)
        let eps = [0, 1, 2, 3, 4].map(|i| {
            r[i].eps.unwrap_generic(nalgebra::Const::<N>, nalgebra::U1) / Dual64::from(rs[i])
        });
        let w = match w {
            Some(w) => w,
            None => {
                let mut m = SMatrix::<f64, 11, 11>::zeros();
                for i in 0..5 {
                    for k in 0..6 {
                        m[(i, k)] = eps[i][k].re;
                        m[(5 + i, k)] = eps[i][k].eps;
                    }
                    for k in 0..5 {
                        m[(5 + i, 6 + k)] = eps[i][k].re;
                    }
                }
                for k in 0..5 {
                    m[(10, 6 + k)] = phi[k];
                }
                let mut e = SVector::<f64, 11>::zeros();
                e[YAW_RATE] = 1.0;
                let solved = m.transpose().lu().solve(&e)?;
                w = Some(solved);
                solved
            }
        };
        for (k, f) in chunk.iter().enumerate() {
            let b = SVector::<f64, 11>::from_fn(|i, _| match i {
                0..5 => eps[i][FOLD_STATE + k].re,
                5..10 => eps[i - 5][FOLD_STATE + k].eps,
                _ => 0.0,
            });
            let dy_r = -w.dot(&b);
            out.push(dy_r * us[YAW_RATE] * problem.u * per_radian(&f.path));
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::line::line_limit;
    use crate::request::sensitivity::default_fields;
    use crate::setup::presets;

    fn grid(to: f64, step: f64) -> Vec<f64> {
        let n = (to / step).round() as usize;
        (0..=n).map(|k| k as f64 * step).collect()
    }

    fn field(path: &str, setup: &SetUp) -> Field {
        default_fields(setup)
            .into_iter()
            .find(|f| f.path == path)
            .unwrap_or_else(|| panic!("{path} is a default field"))
    }

    /// The set-up with the field at `path` set to `value` (a Magic Formula tyre's
    /// `pressure` or `scaling.<λ>` added when the set-up leaves it to the file).
    fn with(setup: &SetUp, path: &str, value: f64) -> SetUp {
        let mut json = serde_json::to_value(setup).expect("a set-up serialises");
        let mut node = &mut json;
        let segments: Vec<&str> = path.split('.').collect();
        for (k, segment) in segments.iter().enumerate() {
            let members = node.as_object_mut().expect("an object on the path");
            if k + 1 == segments.len() {
                members.insert((*segment).to_owned(), value.into());
                break;
            }
            node = members
                .entry((*segment).to_owned())
                .or_insert_with(|| serde_json::json!({}));
        }
        serde_json::from_value(json).expect("the changed set-up reads back")
    }

    fn limit(setup: &SetUp, u: f64, grid_deg: &[f64]) -> f64 {
        line_limit(&Vehicle::new(setup), u, 0.0, grid_deg, &|| false)
            .expect("not cancelled")
            .ay
            .expect("the line has a limit")
    }

    fn close(got: f64, want: f64, rel: f64) {
        assert!((got - want).abs() <= rel * want.abs(), "{got} vs {want}");
    }

    #[test]
    fn section_15_figures() {
        let formula = &presets::preset("formula").expect("formula ships").setup;
        let paths = [
            "front_weight_fraction",
            "cg_height",
            "mass",
            "aero.rear_downforce_area",
        ];
        let fields: Vec<Field> = paths.iter().map(|p| field(p, formula)).collect();
        let s = sensitivities(
            formula,
            &fields,
            &[40.0],
            &grid(12.0, 0.5),
            0.0,
            &[],
            &|| false,
        )
        .expect("not cancelled");
        assert_eq!(s.limits[0].kind, LimitKind::Maximum);
        close(s.limits[0].ay.expect("a limit"), 22.5173, 1e-5);
        let d = s.d_limit_ay[0].as_ref().expect("derivatives");
        for (got, want) in d.iter().zip([-16.3388, -6.93328, -0.0130516, -0.0105938]) {
            close(*got, want, 1e-4);
        }
        let gp2 = &presets::preset("gp2").expect("gp2 ships").setup;
        let fields: Vec<Field> = ["rear.tire.friction", "aero.rear_downforce_area"]
            .iter()
            .map(|p| field(p, gp2))
            .collect();
        let grid_gp2 = presets::preset("gp2")
            .expect("gp2 ships")
            .grid
            .steer_deg
            .values();
        let s = sensitivities(gp2, &fields, &[50.0], &grid_gp2, 0.0, &[], &|| false)
            .expect("not cancelled");
        assert_eq!(s.limits[0].kind, LimitKind::Fold);
        close(s.limits[0].ay.expect("a limit"), 25.6809, 1e-5);
        let d = s.d_limit_ay[0].as_ref().expect("derivatives");
        for (got, want) in d.iter().zip([43.800, 16.887]) {
            close(*got, want, 1e-4);
        }
    }

    #[test]
    fn fields_that_cannot_change_a_steady_state_give_exactly_zero() {
        for id in ["formula", "gp2"] {
            let setup = &presets::preset(id).expect("preset ships").setup;
            let fields = vec![field("yaw_inertia", setup), field("steering.ratio", setup)];
            let s = sensitivities(
                setup,
                &fields,
                &[30.0, 50.0],
                &grid(12.0, 0.5),
                0.0,
                &[(30.0, 2.0)],
                &|| false,
            )
            .expect("not cancelled");
            for d in s.d_limit_ay.iter().flatten() {
                assert_eq!(d, &vec![0.0, 0.0], "{id}");
            }
            let p = s.points[0].as_ref().expect("the point solves");
            assert_eq!(p.d_rho, vec![0.0, 0.0]);
            assert_eq!(p.d_beta, vec![0.0, 0.0]);
        }
    }

    /// Every preset, every default field, at the first, a middle and the last speed of
    /// its default grid: the exact derivative against central differences of the
    /// limit with a relative step of 1e-4 (1e-4 absolute for a field at 0). The
    /// difference's truncation error is O(h²) (about 1e-8 relative); its noise is the
    /// limit's location error over the step, about 1e-12 ã/h: hence 1e-4 relative
    /// plus 1e-6 ã per unit of max(|p|, 1). gp2's fold-limited lines test the fold.
    #[test]
    fn every_preset_and_field_against_central_differences() {
        let mut kinds = std::collections::BTreeSet::new();
        for preset in presets::presets() {
            let setup = &preset.setup;
            let grid_deg = preset.grid.steer_deg.values();
            let speeds = &preset.grid.speeds;
            let speeds = [
                speeds[0],
                speeds[speeds.len() / 2],
                speeds[speeds.len() - 1],
            ];
            let fields = default_fields(setup);
            let s = sensitivities(setup, &fields, &speeds, &grid_deg, 0.0, &[], &|| false)
                .expect("not cancelled");
            for (k, &u) in speeds.iter().enumerate() {
                let limit0 = s.limits[k];
                kinds.insert(format!("{:?}", limit0.kind));
                let Some(d) = &s.d_limit_ay[k] else {
                    assert_eq!(limit0.kind, LimitKind::None);
                    continue;
                };
                let ay = limit0.ay.expect("a limit");
                assert_eq!(
                    ay,
                    limit(setup, u, &grid_deg),
                    "{} {u}: the limit is line_limit's",
                    preset.id
                );
                let checks: Vec<(String, f64, f64, f64)> = fields
                    .par_iter()
                    .zip(d)
                    .map(|(f, &exact)| {
                        let h = if f.value == 0.0 {
                            1e-4
                        } else {
                            1e-4 * f.value.abs()
                        };
                        let up = limit(&with(setup, &f.path, f.value + h), u, &grid_deg);
                        let down = limit(&with(setup, &f.path, f.value - h), u, &grid_deg);
                        let cd = (up - down) / (2.0 * h) * per_radian(&f.path);
                        (f.path.clone(), f.value, exact, cd)
                    })
                    .collect();
                for (path, value, exact, cd) in checks {
                    let tol = 1e-4 * exact.abs() + 1e-6 * ay.abs() / value.abs().max(1.0);
                    assert!(
                        (exact - cd).abs() <= tol,
                        "{} u {u} ({:?}) {path}: exact {exact} vs difference {cd}",
                        preset.id,
                        limit0.kind
                    );
                }
            }
        }
        assert!(
            kinds.contains("Fold") && kinds.contains("Maximum"),
            "{kinds:?}"
        );
    }

    /// The default fields are exactly the set-up fields the vehicle's constants read.
    #[test]
    fn default_fields_are_the_fields_the_model_reads() {
        for preset in presets::presets() {
            let mut read = std::collections::BTreeSet::new();
            let _ = Vehicle::with_field_derivatives(&preset.setup, &mut |path: &str, v| {
                read.insert(path.to_owned());
                FieldDual::from(v)
            });
            let defaults: std::collections::BTreeSet<String> = default_fields(&preset.setup)
                .into_iter()
                .map(|f| f.path)
                .collect();
            assert_eq!(defaults, read, "{}", preset.id);
            if preset.id.ends_with("-mf") {
                for name in [
                    "pressure",
                    "scaling.LMUX",
                    "scaling.LMUY",
                    "scaling.LKX",
                    "scaling.LKY",
                ] {
                    let path = format!("rear.tire.{name}");
                    assert!(defaults.contains(&path), "{} {path}", preset.id);
                }
            }
        }
    }
}
