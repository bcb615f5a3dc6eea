//! The points of the yaw moment diagram in rows (as computed) and in columns (as
//! reported): the section 7 point fields of [`Point`] (written by [`Columns`], so
//! they are the MAP's columns to the byte) and the diagram's own columns beside them.

use serde::Serialize;

use super::problem::{YmdProblem, YmdSolution};
use crate::map::{Columns, Point};
use crate::model::GRAVITY;
use crate::model::tyre::Tyre;

/// Points of the diagram, with their yaw moment.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct YmdRows {
    /// The section 7 fields (`beta_deg` and `delta_deg` exactly the grid values).
    pub points: Vec<Point>,
    /// N = J_z ṙ, N m.
    pub yaw_moment: Vec<f64>,
    /// C_N = N/(m g l) (dimensionless).
    pub cn: Vec<f64>,
}

impl YmdRows {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Appends `point`, whose YMD solution of `problem` is `s`.
    pub fn push<T: Tyre>(&mut self, point: Point, problem: &YmdProblem<'_, T>, s: &YmdSolution) {
        let cn = s.z[4];
        self.yaw_moment
            .push(cn * problem.vehicle.weight() * problem.vehicle.wheelbase);
        self.cn.push(cn);
        self.points.push(point);
    }

    /// Appends point `k` of `other`.
    pub fn push_from(&mut self, other: &YmdRows, k: usize) {
        self.points.push(other.points[k].clone());
        self.yaw_moment.push(other.yaw_moment[k]);
        self.cn.push(other.cn[k]);
    }

    /// The rows as reported: columns, per-wheel ones when `wheels`.
    pub fn columns(&self, wheels: bool) -> YmdColumns<'_> {
        YmdColumns {
            points: Columns::new(&self.points, wheels),
            ay_g: ay_g(&self.points),
            yaw_moment: &self.yaw_moment,
            cn: &self.cn,
        }
    }
}

fn ay_g(points: &[Point]) -> Vec<f64> {
    points.iter().map(|p| p.ay / GRAVITY).collect()
}

/// Points of the yaw moment diagram as columns: every column of a MAP line's points
/// (model.md section 7; `beta_deg` and `delta_deg` are the grid's, the modes and
/// gradients of a steady state are null) and the diagram's own.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = YmdPointColumns)]
pub struct YmdColumns<'a> {
    /// The section 7 columns.
    #[serde(flatten)]
    pub points: Columns<'a>,
    /// ã_y/g (dimensionless; g = 9.81 m/s²).
    pub ay_g: Vec<f64>,
    /// Yaw moment N = J_z ṙ, N m (positive: counter-clockwise seen from above).
    pub yaw_moment: &'a [f64],
    /// Yaw moment coefficient C_N = N/(m g l) (dimensionless).
    pub cn: &'a [f64],
}

/// The trim points (N = 0): steady states of model.md section 3, with their
/// stability and control derivatives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TrimRows {
    /// The steady states, as `/v1/solve` reports them (without its `stability`).
    pub points: Vec<Point>,
    /// ∂N/∂β with δ held, N m per rad; `None` where the Jacobian is singular.
    pub dn_dbeta: Vec<Option<f64>>,
    /// ∂N/∂δ with β held, N m per rad; `None` as `dn_dbeta`.
    pub dn_ddelta: Vec<Option<f64>>,
}

impl TrimRows {
    /// The trim points as reported: columns, per-wheel ones when `wheels`.
    pub fn columns(&self, wheels: bool) -> TrimColumns<'_> {
        TrimColumns {
            points: Columns::new(&self.points, wheels),
            ay_g: ay_g(&self.points),
            dn_dbeta: &self.dn_dbeta,
            dn_ddelta: &self.dn_ddelta,
        }
    }
}

/// The trim points as columns: the columns of a MAP line's points (they are steady
/// states, with their modes and gradients) and the diagram's derivatives.
#[derive(Serialize, utoipa::ToSchema)]
#[schema(as = YmdTrimColumns)]
pub struct TrimColumns<'a> {
    /// The section 7 columns.
    #[serde(flatten)]
    pub points: Columns<'a>,
    /// ã_y/g (dimensionless).
    pub ay_g: Vec<f64>,
    /// Stability derivative ∂N/∂β at constant δ, N m per rad, exact (total: r, ω_h,
    /// Δω, N_X and ṙ re-solved); null where not defined.
    pub dn_dbeta: &'a [Option<f64>],
    /// Control derivative ∂N/∂δ at constant β (road-wheel δ), N m per rad, exact;
    /// null where not defined.
    pub dn_ddelta: &'a [Option<f64>],
}
