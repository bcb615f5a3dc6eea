//! The steady-state equilibrium of the double-track model: residuals R1–R5 of
//! model.md section 3, evaluated in the order the contract lists.
//!
//! Unknowns (SI): `x = [v, r, ω_h, Δω, N_X]` — lateral speed of G (m/s), yaw rate
//! (rad/s), differential housing speed as a rear-wheel speed (rad/s), half the
//! right–left rear wheel speed difference (rad/s), yaw moment of the longitudinal force
//! components (N m). Inputs: forward speed `u` (m/s), road-wheel steer `δ` (rad) and
//! the pseudo longitudinal acceleration `a_x^p` (m/s²).

use super::differential::Differential;
use super::suspension::RollMap;
use super::tyre::{AnyTyre, MagicFormulaV1, SetUpTyre, Tyre, TyreLaw, WheelSide};
use super::{GRAVITY, Mixed, Param, Scalar};
use crate::setup::SetUp;
use crate::setup::TyreModel;

/// Radians per degree, the factor of `f64::to_radians` (so that the `f64` constants
/// are what they were).
const RAD_PER_DEG: f64 = std::f64::consts::PI / 180.0;

/// A set-up turned into the constants of the model, ready to evaluate residuals.
///
/// `S` is the scalar of the constants: `f64` for every solve, or a dual number of
/// [`crate::model::SetUpDual`] whose derivatives are with respect to set-up fields
/// ([`Vehicle::with_field_derivatives`], model.md section 15).
#[derive(Clone, Debug)]
pub struct Vehicle<T = AnyTyre, S = f64> {
    /// m, kg.
    pub(crate) mass: S,
    /// a1 (G to front axle), m.
    pub(crate) a1: S,
    /// a2 (G to rear axle), m.
    pub(crate) a2: S,
    /// l = a1 + a2, m.
    pub(crate) wheelbase: S,
    /// h, m.
    pub(crate) cg_height: S,
    /// J_z, kg m² (only transients need it: model.md section 13).
    pub(crate) yaw_inertia: S,
    /// t_i, m.
    pub(crate) track: [S; 2],
    /// 1 − t_i/(2 c_i): camber change per radian of suspension roll (1 for c_i = ∞).
    camber_gain: [S; 2],
    /// γ_i^0, rad.
    static_camber: [S; 2],
    /// δ_i^0, rad (toe-in positive).
    static_toe: [S; 2],
    /// Roll steer s_i, rad/rad.
    roll_steer: [S; 2],
    /// τ1 (dimensionless).
    pub(crate) steering_ratio: S,
    /// ε1 t1/(2 l), 1/rad: the Ackermann term A = this · δ².
    ackermann_term: S,
    /// ζ_i = ½ ρ_a S_a C_zi, N s²/m².
    pub(crate) downforce: [S; 2],
    /// ½ ρ_a S_a C_x, N s²/m².
    pub(crate) drag: S,
    /// r_2, m.
    pub(crate) rolling_radius: S,
    /// The law R5.
    pub(crate) differential: Differential<S>,
    /// The linear roll / load-transfer map.
    pub(crate) roll: RollMap<S>,
    /// Front and rear tyre.
    tyres: [T; 2],
}

/// One wheel at a solved (or trial) state.
#[derive(Clone, Copy, Debug)]
pub struct WheelState<D> {
    /// Vertical load Z_ij, N (negative: lifted off).
    pub z: D,
    /// Camber γ_ij, rad.
    pub gamma: D,
    /// Steer δ_ij, rad.
    pub delta: D,
    /// Theoretical longitudinal slip σ_x (dimensionless).
    pub sigma_x: D,
    /// Theoretical lateral slip σ_y (dimensionless).
    pub sigma_y: D,
    /// Longitudinal force in the wheel frame, N.
    pub fx: D,
    /// Lateral force in the wheel frame, N.
    pub fy: D,
}

/// The accelerations of a transient (model.md section 13): the steady state has all
/// three 0.
#[derive(Clone, Copy, Debug)]
pub struct Rates<D> {
    /// u̇, m/s² (0 at constant speed).
    pub u_dot: D,
    /// v̇, m/s².
    pub v_dot: D,
    /// ṙ, rad/s².
    pub r_dot: D,
}

impl<D: Scalar> Rates<D> {
    /// The steady state's: u̇ = v̇ = ṙ = 0.
    pub fn zero() -> Self {
        Self {
            u_dot: D::from(0.0),
            v_dot: D::from(0.0),
            r_dot: D::from(0.0),
        }
    }
}

/// Everything evaluated at one trial state.
#[derive(Clone, Copy, Debug)]
pub struct Equilibrium<D> {
    /// Wheels 11, 12, 21, 22 (front left, front right, rear left, rear right).
    pub wheels: [WheelState<D>; 4],
    /// R1 (N), R2 (N), R3 (N m), R4 (N m), R5 (as a force, N).
    pub residual: [D; 5],
    /// ã_y = u r, m/s².
    pub ay: D,
    /// a_x = −v r + a_x^p, m/s².
    pub ax: D,
}

impl Vehicle<AnyTyre> {
    /// The model of a set-up with its axles' tyres (the section 4 tyre or a Magic
    /// Formula 6.x tyre, already read and checked with the set-up).
    pub fn new(setup: &SetUp) -> Self {
        let tyres = [&setup.front, &setup.rear].map(|a| a.tyre.build());
        Self::with_tyres(setup, tyres)
    }
}

impl<T: Tyre> Vehicle<T> {
    /// The model of a set-up with the given front and rear tyres.
    pub fn with_tyres(setup: &SetUp, tyres: [T; 2]) -> Self {
        Self::from_fields(setup, tyres, &mut |_, v| v)
    }
    /// Whether some wheel of a solved state uses its tyre outside the range the tyre
    /// was fitted on (model.md section 12's `tire_outside_range`; wheels in the order
    /// of [`Equilibrium::wheels`]).
    pub fn tyre_outside_range(&self, wheels: &[WheelState<f64>; 4]) -> bool {
        wheels.iter().enumerate().any(|(k, w)| {
            let side = if k % 2 == 0 {
                WheelSide::Left
            } else {
                WheelSide::Right
            };
            self.tyres[k / 2].outside_range(side, w.z, w.gamma, w.sigma_x, w.sigma_y)
        })
    }
}

impl<T, S: Param> Vehicle<T, S> {
    /// The model of a set-up with the given tyres, each numeric field read through
    /// `field(path, value)` (`path` the field's JSON path, as `rear.roll_stiffness`;
    /// `value` in the field's own unit, degrees for `_deg` fields): the identity for
    /// [`Vehicle::with_tyres`], a seeded dual number for derivatives.
    pub fn from_fields(
        setup: &SetUp,
        tyres: [T; 2],
        field: &mut dyn FnMut(&str, f64) -> S,
    ) -> Self {
        let one = S::from(1.0);
        let l = field("wheelbase", setup.wheelbase);
        let a2 = field("front_weight_fraction", setup.front_weight_fraction) * l;
        let axles = [(&setup.front, "front."), (&setup.rear, "rear.")];
        let air_density = field("aero.air_density", setup.aero.air_density);
        let mut zeta = |path: &str, area: f64| air_density * 0.5 * field(path, area);
        let downforce = [
            zeta("aero.front_downforce_area", setup.aero.front_downforce_area),
            zeta("aero.rear_downforce_area", setup.aero.rear_downforce_area),
        ];
        let drag = zeta("aero.drag_area", setup.aero.drag_area);
        let track = axles.map(|(a, prefix)| field(&format!("{prefix}track"), a.track));
        Self {
            mass: field("mass", setup.mass),
            a1: l - a2,
            a2,
            wheelbase: l,
            cg_height: field("cg_height", setup.cg_height),
            yaw_inertia: field("yaw_inertia", setup.yaw_inertia),
            track,
            // (7.15): Δγ_i = −((t_i/2 − c_i)/c_i) φ_i^s + φ_i^p = (1 − t_i/(2 c_i)) φ_i^s + φ_i^p
            camber_gain: [0, 1].map(|i| {
                let (a, prefix) = axles[i];
                a.camber_arm.map_or(one, |c| {
                    -(track[i] / (field(&format!("{prefix}camber_arm"), c) * 2.0)) + 1.0
                })
            }),
            static_camber: axles.map(|(a, prefix)| {
                field(&format!("{prefix}static_camber_deg"), a.static_camber_deg) * RAD_PER_DEG
            }),
            static_toe: axles.map(|(a, prefix)| {
                field(&format!("{prefix}static_toe_deg"), a.static_toe_deg) * RAD_PER_DEG
            }),
            roll_steer: axles
                .map(|(a, prefix)| field(&format!("{prefix}roll_steer"), a.roll_steer)),
            steering_ratio: field("steering.ratio", setup.steering.ratio),
            ackermann_term: field("steering.ackermann", setup.steering.ackermann) * track[0]
                / (l * 2.0),
            downforce,
            drag,
            rolling_radius: field("driveline.rolling_radius", setup.driveline.rolling_radius),
            differential: Differential::from_fields(&setup.driveline.differential, field),
            roll: RollMap::from_fields(setup, field),
            tyres,
        }
    }

    /// m g, N: the force scale of the residuals.
    pub fn weight(&self) -> S {
        self.mass * GRAVITY
    }

    /// Static load of one wheel of each axle, N: m g a2/(2l), m g a1/(2l).
    pub fn static_wheel_load(&self) -> [S; 2] {
        let w = self.weight() / (self.wheelbase * 2.0);
        [w * self.a2, w * self.a1]
    }

    /// Scale factors from the scaled unknowns `[v/u, r l/u, ω_h r_2/u, Δω r_2/u,
    /// N_X/(m g l)]` to SI `[v, r, ω_h, Δω, N_X]` at forward speed `u` (m/s).
    pub fn unknown_scale(&self, u: f64) -> [S; 5] {
        let omega = S::from(u) / self.rolling_radius;
        [
            S::from(u),
            S::from(u) / self.wheelbase,
            omega,
            omega,
            self.weight() * self.wheelbase,
        ]
    }

    /// Scale of the residuals R1–R5: m g for forces, m g l for moments.
    pub fn residual_scale(&self) -> [S; 5] {
        let f = self.weight();
        let m = f * self.wheelbase;
        [f, f, m, m, f]
    }
}

impl<T: TyreLaw<S>, S: Param> Vehicle<T, S> {
    /// The residuals divided by [`Self::residual_scale`], at scaled unknowns `xi`.
    #[inline]
    pub fn scaled_residual<D: Mixed<S>>(
        &self,
        u: f64,
        ax_pseudo: f64,
        xi: [D; 5],
        delta: D,
    ) -> [D; 5] {
        let scale = self.unknown_scale(u);
        let x = [0, 1, 2, 3, 4].map(|k| xi[k] * scale[k]);
        let r = self.equilibrium(u, ax_pseudo, x, delta).residual;
        let rs = self.residual_scale();
        [0, 1, 2, 3, 4].map(|k| r[k] / rs[k])
    }

    /// The residuals of [`Self::transient`] divided by [`Self::residual_scale`], at SI
    /// unknowns: what the linearisations of the steady state (stability, gradients)
    /// differentiate, scaled as the solver scales its residuals.
    #[inline]
    pub fn scaled_transient<D: Mixed<S>>(
        &self,
        u: D,
        ax_pseudo: f64,
        x: [D; 5],
        delta: D,
        rates: Rates<D>,
    ) -> [D; 5] {
        let r = self.transient(u, ax_pseudo, x, delta, rates).residual;
        let rs = self.residual_scale();
        [0, 1, 2, 3, 4].map(|k| r[k] / rs[k])
    }

    /// Evaluates the model at SI unknowns `x = [v, r, ω_h, Δω, N_X]`, forward speed `u`
    /// (m/s), pseudo longitudinal acceleration `ax_pseudo` (m/s²) and road-wheel steer
    /// `delta` (rad).
    #[inline]
    pub fn equilibrium<D: Mixed<S>>(
        &self,
        u: f64,
        ax_pseudo: f64,
        x: [D; 5],
        delta: D,
    ) -> Equilibrium<D> {
        self.transient(D::from(u), ax_pseudo, x, delta, Rates::zero())
    }

    /// The residuals of a transient (model.md section 13) at forward speed `u` (m/s,
    /// a scalar so that derivatives with respect to it are exact): as
    /// [`Self::equilibrium`], with a_x = u̇ − v r + a_x^p, the lateral acceleration
    /// a_y = v̇ + u r in R2 and in the axle forces, and J_z ṙ in R3 and in the
    /// axle-force split. With zero rates it is the steady state, to the last bit.
    pub fn transient<D: Mixed<S>>(
        &self,
        u: D,
        ax_pseudo: f64,
        x: [D; 5],
        delta: D,
        rates: Rates<D>,
    ) -> Equilibrium<D> {
        let [v, r, omega_h, delta_omega, n_x] = x;
        let Rates {
            u_dot,
            v_dot,
            r_dot,
        } = rates;
        let m = self.mass;
        let l = self.wheelbase;
        let j_z = self.yaw_inertia;
        // 1. accelerations (ã_y = u r; the transient adds v̇ to a_y)
        let ay = r * u;
        let ax = -(v * r) + ax_pseudo + u_dot;
        // 2. axle lateral forces from equilibrium (7.7): Y1 = (m a2 a_y + J_z ṙ − N_X)/l,
        // Y2 = (m a1 a_y − J_z ṙ + N_X)/l, the transient terms added apart
        let y1 = (ay * (m * self.a2) - n_x) / l + (v_dot * (m * self.a2) + r_dot * j_z) / l;
        let y2 = (ay * (m * self.a1) + n_x) / l + (v_dot * (m * self.a1) - r_dot * j_z) / l;
        // 3. roll and lateral load transfer (section 5)
        let roll = self.roll.at([y1, y2]);
        // 4. vertical loads (7.17)
        let static_axle = self.static_wheel_load().map(|z| z * 2.0);
        let longitudinal = ax * (m * self.cg_height / l);
        let half = [
            (-longitudinal + static_axle[0] + u * self.downforce[0] * u) * 0.5,
            (longitudinal + static_axle[1] + u * self.downforce[1] * u) * 0.5,
        ];
        // 5. camber (7.15), (6.17')
        let camber_change =
            [0, 1].map(|i| roll.roll_suspension[i] * self.camber_gain[i] + roll.roll_tyre[i]);
        // 6. steer angles (7.16): τ1 δ_v = δ, A = ε1 t1/(2l) δ²
        let ackermann = delta * delta * self.ackermann_term;
        let roll_steer = [0, 1].map(|i| roll.roll_suspension[i] * self.roll_steer[i]);
        let steer = [
            delta + ackermann - self.static_toe[0] + roll_steer[0],
            delta - ackermann + self.static_toe[0] + roll_steer[0],
            roll_steer[1] - self.static_toe[1],
            roll_steer[1] + self.static_toe[1],
        ];
        let omega_rear = [omega_h - delta_omega, omega_h + delta_omega];
        let zero = D::from(0.0);
        let mut wheels = [WheelState {
            z: zero,
            gamma: zero,
            delta: zero,
            sigma_x: zero,
            sigma_y: zero,
            fx: zero,
            fy: zero,
        }; 4];
        let (mut fx_total, mut fy_total, mut yaw, mut yaw_longitudinal) = (zero, zero, zero, zero);
        for (k, wheel) in wheels.iter_mut().enumerate() {
            let (i, j) = (k / 2, k % 2);
            let side = if j == 0 { 1.0 } else { -1.0 };
            let x_i = if i == 0 { self.a1 } else { -self.a2 };
            let y_j = self.track[i] * side / 2.0;
            let z = half[i] - roll.load_transfer[i] * side;
            let gamma = camber_change[i] - self.static_camber[i] * side;
            let d = steer[k];
            // 7. contact-point velocity, vehicle then wheel frame
            let vx = -(r * y_j) + u;
            let vy = v + r * x_i;
            let (sin, cos) = d.sin_cos();
            let vcx = vx * cos + vy * sin;
            let vcy = -(vx * sin) + vy * cos;
            // 8. theoretical slips (7.10), (7.13)
            let (sigma_x, sigma_y) = if i == 0 {
                (zero, vcy / vcx)
            } else {
                let rolling = omega_rear[j] * self.rolling_radius;
                ((vcx - rolling) / rolling, vcy / rolling)
            };
            // 9. tyre forces, wheel frame; 10. into the vehicle frame
            let wheel_side = if j == 0 {
                WheelSide::Left
            } else {
                WheelSide::Right
            };
            let (fx, fy) = self.tyres[i].law(wheel_side, z, gamma, sigma_x, sigma_y);
            let x_force = fx * cos - fy * sin;
            let y_force = fx * sin + fy * cos;
            fx_total += x_force;
            fy_total += y_force;
            yaw += y_force * x_i - x_force * y_j;
            yaw_longitudinal -= x_force * y_j;
            *wheel = WheelState {
                z,
                gamma,
                delta: d,
                sigma_x,
                sigma_y,
                fx,
                fy,
            };
        }
        // 11. drag
        let drag = u * self.drag * u;
        let locked_scale = self.weight() * self.rolling_radius;
        let residual = [
            fx_total - drag - ax * m,
            fy_total - r * (u * m) - v_dot * m,
            yaw - r_dot * j_z,
            n_x - yaw_longitudinal,
            self.differential
                .residual(wheels[2].fx, wheels[3].fx, delta_omega, locked_scale),
        ];
        Equilibrium {
            wheels,
            residual,
            ay,
            ax,
        }
    }
}

impl<S: crate::model::SetUpDual> Vehicle<SetUpTyre<S>, S> {
    /// The model of a set-up whose constants carry derivatives: `field(path, value)`
    /// returns each numeric field as a dual number (seeded for the fields wanted,
    /// constant for the others). A section 4 tyre's parameters are fields
    /// (`front.tire.friction`, …), a Magic Formula tyre's pressure and λ scalings
    /// LMUX, LMUY, LKX, LKY (`front.tire.pressure`, `front.tire.scaling.LMUY`).
    pub fn with_field_derivatives(setup: &SetUp, field: &mut dyn FnMut(&str, f64) -> S) -> Self {
        let tyres =
            [(&setup.front, "front.tire."), (&setup.rear, "rear.tire.")].map(|(axle, prefix)| {
                match &axle.tyre {
                    TyreModel::TheoreticalSlip(p) => {
                        SetUpTyre::TheoreticalSlip(MagicFormulaV1::from_fields(p, prefix, field))
                    }
                    TyreModel::MagicFormula(mf) => {
                        SetUpTyre::MagicFormula(Box::new(mf.tyre().with_fields(prefix, field)))
                    }
                }
            });
        Self::from_fields(setup, tyres, field)
    }
}
