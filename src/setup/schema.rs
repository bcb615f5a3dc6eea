//! The set-up a user posts (model.md section 2): types, serde defaults, units.
//!
//! Field names are the JSON names. Angles whose name ends in `_deg` are in degrees;
//! everything else is SI. Ranges are checked by [`crate::request::validate()`], whose
//! tables ([`crate::request::setup_rules`]) also put them in the OpenAPI schema.

use serde::{Deserialize, Serialize};

use super::tyre::{TheoreticalSlipTag, TyreModel};

/// A complete car set-up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SetUp {
    /// Label, 1–200 characters.
    #[schema(min_length = 1, max_length = 200)]
    pub name: String,
    /// Total mass m with driver, kg.
    pub mass: f64,
    /// Yaw moment of inertia J_z, kg m².
    pub yaw_inertia: f64,
    /// Height h of the centre of mass G, m.
    pub cg_height: f64,
    /// Wheelbase l = a1 + a2, m.
    pub wheelbase: f64,
    /// Static front axle share of the weight, a2/l (dimensionless).
    pub front_weight_fraction: f64,
    /// Front axle (axle 1).
    pub front: Axle,
    /// Rear axle (axle 2), the driven one.
    pub rear: Axle,
    /// Steering system.
    #[serde(default)]
    pub steering: Steering,
    /// Aerodynamic loads.
    #[serde(default)]
    pub aero: Aero,
    /// Driven rear axle and differential.
    pub driveline: Driveline,
}

/// One axle: geometry, roll stiffness, alignment and tyre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    /// Track t_i, m.
    pub track: f64,
    /// Height q_i of the no-roll centre, m; at most this set-up's `cg_height` (a rule
    /// the schema's maximum, the largest `cg_height`, cannot state).
    pub roll_center_height: f64,
    /// Suspension roll stiffness k_φi^s (springs and bars), N m/rad.
    pub roll_stiffness: f64,
    /// Radial stiffness p_i of one tyre, N/m; `None` means rigid tyres.
    #[serde(default, rename = "tire_radial_stiffness")]
    pub tyre_radial_stiffness: Option<f64>,
    /// Camber arm c_i of (7.15), m, positive inboard; not 0; `None` (null) = infinite
    /// (wheel stays parallel to the body).
    #[serde(default)]
    pub camber_arm: Option<f64>,
    /// Static camber γ_i^0, deg, negative = top of wheel towards the centreline.
    #[serde(default)]
    pub static_camber_deg: f64,
    /// Static toe δ_i^0, deg, positive = toe-in.
    #[serde(default)]
    pub static_toe_deg: f64,
    /// Roll steer of both wheels per radian of suspension roll φ_i^s, rad/rad
    /// (positive steers into the turn).
    #[serde(default)]
    pub roll_steer: f64,
    /// The tyre, tagged by `model` (model.md sections 4 and 12).
    #[serde(rename = "tire")]
    pub tyre: TyreModel,
}

/// Parameters of the v1 tyre: a Magic Formula on the theoretical slip (model.md section 4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[schema(as = TireParams)]
#[serde(deny_unknown_fields)]
pub struct TyreParams {
    /// `theoretical_slip`, or absent: this tyre is the default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<TheoreticalSlipTag>,
    /// Reference load Z_0, N.
    pub nominal_load: f64,
    /// Peak friction coefficient μ_0 at Z_0 (dimensionless).
    pub friction: f64,
    /// Load exponent p_μ of the friction, μ ∝ (Z/Z_0)^p_μ (dimensionless).
    #[serde(default)]
    pub friction_load_exponent: f64,
    /// Slip stiffness K_0 = dF/dσ at σ = 0 and Z = Z_0, N (per unit slip).
    pub slip_stiffness: f64,
    /// Load of peak slip stiffness divided by Z_0, q_K (dimensionless).
    #[serde(default = "default_stiffness_peak_load_ratio")]
    pub stiffness_peak_load_ratio: f64,
    /// Magic Formula shape factor C (dimensionless).
    #[serde(default = "default_shape_factor")]
    pub shape_factor: f64,
    /// Magic Formula curvature factor E (dimensionless, < 1).
    #[serde(default)]
    pub curvature_factor: f64,
    /// Equivalent lateral slip per radian of camber, s_γ (1/rad).
    #[serde(default)]
    pub camber_slip_ratio: f64,
    /// Loss of peak force per rad² of camber, μ_γ (1/rad²).
    #[serde(default)]
    pub camber_grip_loss: f64,
}

fn default_stiffness_peak_load_ratio() -> f64 {
    3.0
}

fn default_shape_factor() -> f64 {
    1.5
}

/// Steering system of (7.16).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Steering {
    /// τ1: road-wheel angle per steering-wheel angle (a 12:1 rack is 0.0833), dimensionless.
    #[serde(default = "default_steering_ratio")]
    pub ratio: f64,
    /// Ackermann coefficient ε1 of (7.16); 0 = parallel steer (dimensionless).
    #[serde(default)]
    pub ackermann: f64,
}

fn default_steering_ratio() -> f64 {
    1.0
}

impl Default for Steering {
    fn default() -> Self {
        Self {
            ratio: default_steering_ratio(),
            ackermann: 0.0,
        }
    }
}

/// Aerodynamic downforce and drag, (7.18).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Aero {
    /// Air density ρ_a, kg/m³.
    #[serde(default = "default_air_density")]
    pub air_density: f64,
    /// Front downforce area S_a C_z1, m².
    #[serde(default)]
    pub front_downforce_area: f64,
    /// Rear downforce area S_a C_z2, m².
    #[serde(default)]
    pub rear_downforce_area: f64,
    /// Drag area S_a C_x, m².
    #[serde(default)]
    pub drag_area: f64,
}

fn default_air_density() -> f64 {
    1.225
}

impl Default for Aero {
    fn default() -> Self {
        Self {
            air_density: default_air_density(),
            front_downforce_area: 0.0,
            rear_downforce_area: 0.0,
            drag_area: 0.0,
        }
    }
}

/// The driven rear axle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Driveline {
    /// Rolling radius r_2 of the driven wheels, m.
    pub rolling_radius: f64,
    /// Differential law (model.md section 6).
    pub differential: Differential,
}

/// The differential, tagged by `type`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Differential {
    /// Equal torques on both wheels.
    Open,
    /// Equal wheel speeds.
    Locked,
    /// Torque bias (7.25)–(7.26).
    LimitedSlip {
        /// Internal efficiency η_h, 0 < η_h ≤ 1 (torque bias ratio 1/η_h), dimensionless.
        efficiency: f64,
        /// Sharpness χ of the lock transition, s (at most 1e6 s, a bound model.md does
        /// not state: a thousand times the default).
        #[serde(default = "default_sharpness")]
        sharpness: f64,
    },
}

fn default_sharpness() -> f64 {
    1000.0
}
