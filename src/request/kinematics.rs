//! The JSON body and the CSV query string of `/v1/kinematics`: telemetry columns and
//! the options of the math channels (model.md section 10).

use serde::Deserialize;
use utoipa::{IntoParams, ToSchema};

use super::body::parse_body;
use super::rules::Bound;
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::validate::Report;
use super::{Range, RequestError};
use crate::analysis::{KinematicsOptions, Samples};

/// Most samples (rows) one request may hold; its answer has 19 channels of as many
/// values (the server's `--max-output-values` may allow fewer).
pub const MAX_SAMPLES: usize = 1_000_000;

/// Any finite value, in `unit`.
const fn any(unit: &'static str) -> Range {
    Range {
        lo: Bound::Unbounded,
        hi: Bound::Unbounded,
        unit,
    }
}

/// Mass m for x_N, kg (at most a set-up's largest mass).
const MASS: Range = Range::above_to(0.0, 5000.0, "kg");
/// Yaw inertia J_z for x_N, kg m² (at most a set-up's largest).
const YAW_INERTIA: Range = Range::above_to(0.0, 1e5, "kg m²");
/// Window of the ṙ estimate, s.
const R_DOT_WINDOW: Range = Range::above_to(0.0, 10.0, "s");

/// Body of a JSON `POST /v1/kinematics`: equal-length columns in time order, and
/// options.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct KinematicsBody {
    /// Time t, s, strictly increasing.
    #[schema(required = true, nullable = false)]
    pub t: Option<Vec<f64>>,
    /// Forward speed u of G, m/s.
    #[schema(required = true, nullable = false)]
    pub u: Option<Vec<f64>>,
    /// Measured vehicle slip angle β̂, deg, within (−90, 90).
    #[schema(required = true, nullable = false)]
    pub beta_hat_deg: Option<Vec<f64>>,
    /// Yaw rate r, rad/s.
    #[schema(required = true, nullable = false)]
    pub r: Option<Vec<f64>>,
    /// Longitudinal acceleration a_x of G (vehicle frame), m/s².
    #[schema(required = true, nullable = false)]
    pub ax: Option<Vec<f64>>,
    /// Lateral acceleration a_y of G (vehicle frame), m/s².
    #[schema(required = true, nullable = false)]
    pub ay: Option<Vec<f64>>,
    /// Front wheel steer, deg (optional).
    pub delta_deg: Option<Vec<f64>>,
    /// Yaw acceleration ṙ, rad/s² (optional; estimated when absent).
    pub r_dot: Option<Vec<f64>>,
    /// Mass m, kg, for x_N.
    pub mass: Option<f64>,
    /// Yaw inertia J_z, kg m², for x_N.
    pub yaw_inertia: Option<f64>,
    /// Window of the ṙ estimate, s (default 0.1).
    pub r_dot_window_s: Option<f64>,
}

/// Options of a CSV kinematics request, in the query string.
#[derive(Clone, Debug, Default, PartialEq, Deserialize, IntoParams)]
#[serde(deny_unknown_fields)]
#[into_params(parameter_in = Query)]
pub struct KinematicsQuery {
    /// CSV uploads: mass m, kg, for x_N.
    pub mass: Option<f64>,
    /// CSV uploads: yaw inertia J_z, kg m², for x_N.
    pub yaw_inertia: Option<f64>,
    /// CSV uploads: window of the ṙ estimate, s (default 0.1).
    pub r_dot_window_s: Option<f64>,
}

impl Ruled for KinematicsBody {
    const COMPONENT: &'static str = "KinematicsBody";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "mass",
            range: MASS,
            get: |b| b.mass,
        },
        FieldRule {
            name: "yaw_inertia",
            range: YAW_INERTIA,
            get: |b| b.yaw_inertia,
        },
        FieldRule {
            name: "r_dot_window_s",
            range: R_DOT_WINDOW,
            get: |b| b.r_dot_window_s,
        },
    ];
    const LISTS: &'static [ListRule<Self>] = &[
        column("t", any("s"), |b| b.t.as_deref()),
        column("u", any("m/s"), |b| b.u.as_deref()),
        column("beta_hat_deg", any("deg"), |b| b.beta_hat_deg.as_deref()),
        column("r", any("rad/s"), |b| b.r.as_deref()),
        column("ax", any("m/s²"), |b| b.ax.as_deref()),
        column("ay", any("m/s²"), |b| b.ay.as_deref()),
        column("delta_deg", any("deg"), |b| b.delta_deg.as_deref()),
        column("r_dot", any("rad/s²"), |b| b.r_dot.as_deref()),
    ];
}

/// A column of 1 to [`MAX_SAMPLES`] values.
const fn column(
    name: &'static str,
    item: Range,
    get: fn(&KinematicsBody) -> Option<&[f64]>,
) -> ListRule<KinematicsBody> {
    ListRule {
        name,
        min_items: 1,
        max_items: MAX_SAMPLES,
        item,
        get,
    }
}

impl Ruled for KinematicsQuery {
    const COMPONENT: &'static str = "KinematicsQuery";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "mass",
            range: MASS,
            get: |q| q.mass,
        },
        FieldRule {
            name: "yaw_inertia",
            range: YAW_INERTIA,
            get: |q| q.yaw_inertia,
        },
        FieldRule {
            name: "r_dot_window_s",
            range: R_DOT_WINDOW,
            get: |q| q.r_dot_window_s,
        },
    ];
}

/// Samples and options from a JSON body (already parsed as a value).
pub fn parse_kinematics(
    body: serde_json::Value,
) -> Result<(Samples, KinematicsOptions), RequestError> {
    let body: KinematicsBody = parse_body(body)?;
    let mut report = Report::default();
    report.rules("", &body);
    let required = [
        ("t", &body.t),
        ("u", &body.u),
        ("beta_hat_deg", &body.beta_hat_deg),
        ("r", &body.r),
        ("ax", &body.ax),
        ("ay", &body.ay),
    ];
    for (name, column) in required {
        if column.is_none() {
            report.push(name, format!("missing column `{name}`"));
        }
    }
    report.finish().map_err(RequestError::Invalid)?;
    let (Some(t), Some(u), Some(beta_hat_deg), Some(r), Some(ax), Some(ay)) =
        (body.t, body.u, body.beta_hat_deg, body.r, body.ax, body.ay)
    else {
        return Err(RequestError::Internal(
            "kinematics columns missing after the check".to_owned(),
        ));
    };
    let options = options(body.mass, body.yaw_inertia, body.r_dot_window_s);
    let samples = Samples {
        t,
        u,
        beta_hat_deg,
        r,
        ax,
        ay,
        delta_deg: body.delta_deg,
        r_dot: body.r_dot,
    };
    Ok((samples, options))
}

impl KinematicsQuery {
    /// The options of a CSV upload, or their range errors.
    pub fn validate(&self) -> Result<KinematicsOptions, RequestError> {
        let mut report = Report::default();
        report.rules("", self);
        report.finish().map_err(RequestError::Invalid)?;
        Ok(options(self.mass, self.yaw_inertia, self.r_dot_window_s))
    }
}

fn options(
    mass: Option<f64>,
    yaw_inertia: Option<f64>,
    r_dot_window_s: Option<f64>,
) -> KinematicsOptions {
    KinematicsOptions {
        mass,
        yaw_inertia,
        r_dot_window_s: r_dot_window_s.unwrap_or(KinematicsOptions::default().r_dot_window_s),
    }
}
