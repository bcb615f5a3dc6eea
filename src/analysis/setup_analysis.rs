//! Closed-form quantities of a set-up (model.md section 9): axle loads at rest and with
//! aerodynamic downforce, roll stiffnesses, the no-roll axis, the load-transfer
//! coefficients and, for a given lateral force, the roll angles and load transfers.
//!
//! Roll and load transfer are not re-derived here: they come from the linear map of
//! section 5, [`RollMap`], and the stiffnesses from [`AxleRollStiffness`].
//!
//! The set-up is taken as validated ([`crate::request::validate()`]): l > 0, m > 0,
//! k_φi^s > 0, t_i > 0. Speeds and the lateral input must be finite.

use serde::Serialize;

use crate::model::GRAVITY;
use crate::model::suspension::{AxleRollStiffness, Linear, RollMap};
use crate::setup::SetUp;

/// The lateral input of the roll analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lateral {
    /// Lateral acceleration a_y of G, m/s²; the force is Y = m a_y.
    Acceleration(f64),
    /// Lateral force Y at G, N.
    Force(f64),
}

/// A quantity per axle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct AxleLoads {
    /// Front axle (axle 1), N.
    pub front: f64,
    /// Rear axle (axle 2), N.
    pub rear: f64,
}

/// Vertical loads and drag at one forward speed, running straight.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct SpeedLoads {
    /// Forward speed u, m/s.
    pub u: f64,
    /// Aerodynamic downforce per axle Z_i^a = ζ_i u², ζ_i = ½ ρ_a S_a C_zi, N.
    pub aero: AxleLoads,
    /// Aerodynamic drag X_a = ½ ρ_a S_a C_x u², N.
    pub drag: f64,
    /// Axle totals Z_i^0 + Z_i^a, N.
    pub total: AxleLoads,
    /// Front share of the total vertical load, (Z_1^0 + Z_1^a)/(Z^0 + Z^a), dimensionless.
    pub front_balance: f64,
    /// Front share of the downforce alone, Z_1^a/(Z_1^a + Z_2^a), dimensionless;
    /// `null` when there is no downforce (u = 0 or no downforce areas).
    pub aero_front_balance: Option<f64>,
}

/// Roll stiffnesses of one axle, N m/rad.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct AxleRollStiffnesses {
    /// Suspension (springs and bars) k_φi^s, N m/rad.
    pub suspension: f64,
    /// Tyres k_φi^p = p_i t_i²/2, N m/rad; `null` for rigid tyres (infinite).
    #[serde(rename = "tire")]
    pub tyre: Option<f64>,
    /// Suspension and tyres in series, 1/k_φi = 1/k_φi^s + 1/k_φi^p, N m/rad.
    pub total: f64,
}

/// Roll stiffnesses of the car, N m/rad.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct RollStiffnesses {
    /// Front axle, N m/rad.
    pub front: AxleRollStiffnesses,
    /// Rear axle, N m/rad.
    pub rear: AxleRollStiffnesses,
    /// k_φ = k_φ1 + k_φ2, N m/rad.
    pub total: f64,
    /// k_φ with rigid tyres, k_φ1^s + k_φ2^s, N m/rad.
    #[serde(rename = "total_rigid_tires")]
    pub total_rigid_tyres: f64,
}

/// The coefficients ξ_ij of ΔZ_i = ξ_i1 Y1 + ξ_i2 Y2 (N of load transfer per N of axle
/// lateral force, dimensionless); the wheel at y = −t_i/2 gains ΔZ_i.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct LoadTransferCoefficients {
    /// ξ_11: front load transfer per N of front lateral force, dimensionless.
    pub xi_11: f64,
    /// ξ_12: front load transfer per N of rear lateral force, dimensionless.
    pub xi_12: f64,
    /// ξ_21: rear load transfer per N of front lateral force, dimensionless.
    pub xi_21: f64,
    /// ξ_22: rear load transfer per N of rear lateral force, dimensionless.
    pub xi_22: f64,
}

/// Roll and load transfer of one axle under the lateral force.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct AxleLateralResponse {
    /// Axle lateral force Y_i (Y1 = Y a2/l, Y2 = Y a1/l), N.
    pub lateral_force: f64,
    /// Suspension roll φ_i^s = M_i/k_φi^s, rad.
    pub roll_suspension: f64,
    /// Suspension roll φ_i^s, deg.
    pub roll_suspension_deg: f64,
    /// Tyre roll φ_i^p = (Y_i q_i + M_i)/k_φi^p, rad (0 for rigid tyres).
    #[serde(rename = "roll_tire")]
    pub roll_tyre: f64,
    /// Tyre roll φ_i^p, deg.
    #[serde(rename = "roll_tire_deg")]
    pub roll_tyre_deg: f64,
    /// Spring moment M_i = k_φi^s φ_i^s on the body, N m.
    pub spring_moment: f64,
    /// Lateral load transfer ΔZ_i = ΔZ_i^Y + ΔZ_i^L, N.
    pub load_transfer: f64,
    /// Part through the links, ΔZ_i^Y = Y_i q_i/t_i, N.
    pub load_transfer_links: f64,
    /// Part through springs and tyres, ΔZ_i^L = M_i/t_i, N.
    pub load_transfer_springs: f64,
}

/// Roll and load transfer under a lateral force Y at G (N_X = 0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct LateralResponse {
    /// Lateral force Y at G, N.
    pub lateral_force: f64,
    /// Lateral acceleration a_y = Y/m, m/s².
    pub ay: f64,
    /// Body roll angle φ = φ_i^s + φ_i^p (the same for both axles), rad.
    pub roll: f64,
    /// Body roll angle φ, deg.
    pub roll_deg: f64,
    /// Front axle.
    pub front: AxleLateralResponse,
    /// Rear axle.
    pub rear: AxleLateralResponse,
    /// Front share of the load transfer ΔZ_1/(ΔZ_1 + ΔZ_2), dimensionless; `null`
    /// when the sum is 0 (no lateral force).
    pub front_load_transfer_share: Option<f64>,
}

/// Everything model.md section 9 lists for one set-up.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct SetUpAnalysis {
    /// Static axle loads Z_1^0 = m g a2/l, Z_2^0 = m g a1/l, N.
    pub static_loads: AxleLoads,
    /// Loads and drag at each requested speed, in request order.
    pub speeds: Vec<SpeedLoads>,
    /// Roll stiffnesses, N m/rad.
    pub roll_stiffness: RollStiffnesses,
    /// Height of the no-roll axis under G, q = (q1 a2 + q2 a1)/l, m.
    pub no_roll_axis_height: f64,
    /// ξ_ij of ΔZ_i = ξ_i1 Y1 + ξ_i2 Y2, dimensionless.
    pub load_transfer_coefficients: LoadTransferCoefficients,
    /// Roll and load transfer under the requested lateral force; `null` if none.
    pub lateral: Option<LateralResponse>,
}

/// Analyses `setup` at forward `speeds` (m/s) and, if given, under a lateral
/// acceleration (m/s²) or force (N) at G.
pub fn analyze(setup: &SetUp, speeds: &[f64], lateral: Option<Lateral>) -> SetUpAnalysis {
    let geometry = Geometry::of(setup);
    let roll = RollMap::new(setup);
    let static_loads = static_loads(setup, &geometry);
    let xi = roll.load_transfer;
    SetUpAnalysis {
        static_loads,
        speeds: speeds
            .iter()
            .map(|&u| speed_loads(setup, static_loads, u))
            .collect(),
        roll_stiffness: roll_stiffnesses(setup),
        no_roll_axis_height: no_roll_axis_height(setup, &geometry),
        load_transfer_coefficients: LoadTransferCoefficients {
            xi_11: xi[0][0],
            xi_12: xi[0][1],
            xi_21: xi[1][0],
            xi_22: xi[1][1],
        },
        lateral: lateral.map(|input| lateral_response(setup, &geometry, &roll, input)),
    }
}

/// Longitudinal position of G: l = a1 + a2, a2 = (a2/l) l.
struct Geometry {
    /// a1, G to front axle, m.
    a1: f64,
    /// a2, G to rear axle, m.
    a2: f64,
    /// l, m.
    wheelbase: f64,
}

impl Geometry {
    fn of(setup: &SetUp) -> Self {
        let l = setup.wheelbase;
        let a2 = setup.front_weight_fraction * l;
        Self {
            a1: l - a2,
            a2,
            wheelbase: l,
        }
    }
}

/// Z_1^0 = m g a2/l, Z_2^0 = m g a1/l.
fn static_loads(setup: &SetUp, g: &Geometry) -> AxleLoads {
    let weight = setup.mass * GRAVITY;
    AxleLoads {
        front: weight * g.a2 / g.wheelbase,
        rear: weight * g.a1 / g.wheelbase,
    }
}

/// (7.18): Z_i^a = ζ_i u², X_a = ½ ρ_a S_a C_x u², and the balances.
fn speed_loads(setup: &SetUp, static_loads: AxleLoads, u: f64) -> SpeedLoads {
    let aero = &setup.aero;
    // ½ ρ_a u² times an area gives the force.
    let dynamic_pressure = 0.5 * aero.air_density * u * u;
    let downforce = AxleLoads {
        front: dynamic_pressure * aero.front_downforce_area,
        rear: dynamic_pressure * aero.rear_downforce_area,
    };
    let total = AxleLoads {
        front: static_loads.front + downforce.front,
        rear: static_loads.rear + downforce.rear,
    };
    SpeedLoads {
        u,
        aero: downforce,
        drag: dynamic_pressure * aero.drag_area,
        total,
        // Z^0 + Z^a ≥ m g > 0 for a validated set-up, so the share is defined.
        front_balance: total.front / (total.front + total.rear),
        aero_front_balance: share(downforce.front, downforce.rear),
    }
}

/// `a/(a + b)`, or `None` where that is not a finite number (a + b = 0).
fn share(a: f64, b: f64) -> Option<f64> {
    let sum = a + b;
    let ratio = a / sum;
    (sum != 0.0 && ratio.is_finite()).then_some(ratio)
}

/// Section 5: k_φi^p, k_φi in series, k_φ, and k_φ with rigid tyres.
fn roll_stiffnesses(setup: &SetUp) -> RollStiffnesses {
    let [front, rear] = [&setup.front, &setup.rear].map(|axle| {
        let k = AxleRollStiffness::of(axle);
        AxleRollStiffnesses {
            suspension: k.suspension,
            // Rigid tyres have k_φi^p = ∞, reported as null.
            tyre: k.tyre.is_finite().then_some(k.tyre),
            total: k.total,
        }
    });
    RollStiffnesses {
        front,
        rear,
        total: front.total + rear.total,
        total_rigid_tyres: front.suspension + rear.suspension,
    }
}

/// q = (q1 a2 + q2 a1)/l: the no-roll axis height under G.
fn no_roll_axis_height(setup: &SetUp, g: &Geometry) -> f64 {
    (setup.front.roll_center_height * g.a2 + setup.rear.roll_center_height * g.a1) / g.wheelbase
}

/// Y = m a_y (or given), Y1 = Y a2/l, Y2 = Y a1/l, through the linear map of section 5.
fn lateral_response(
    setup: &SetUp,
    g: &Geometry,
    roll: &RollMap,
    input: Lateral,
) -> LateralResponse {
    let (force, ay) = match input {
        Lateral::Acceleration(ay) => (setup.mass * ay, ay),
        Lateral::Force(y) => (y, y / setup.mass),
    };
    let y = [force * g.a2 / g.wheelbase, force * g.a1 / g.wheelbase];
    let [front, rear] = [0, 1].map(|i| axle_response(roll, y, i));
    // One body: φ = φ_1^s + φ_1^p = φ_2^s + φ_2^p (RollMap makes the two equal).
    let phi = front.roll_suspension + front.roll_tyre;
    LateralResponse {
        lateral_force: force,
        ay,
        roll: phi,
        roll_deg: phi.to_degrees(),
        front,
        rear,
        front_load_transfer_share: share(front.load_transfer, rear.load_transfer),
    }
}

/// Axle `i` (0 front, 1 rear) under axle lateral forces `y` = [Y1, Y2], N.
fn axle_response(roll: &RollMap, y: [f64; 2], i: usize) -> AxleLateralResponse {
    let apply = |c: Linear| c[0] * y[0] + c[1] * y[1];
    let roll_suspension = apply(roll.roll_suspension[i]);
    let roll_tyre = apply(roll.roll_tyre[i]);
    let links = apply(roll.load_transfer_links[i]);
    let load_transfer = apply(roll.load_transfer[i]);
    AxleLateralResponse {
        lateral_force: y[i],
        roll_suspension,
        roll_suspension_deg: roll_suspension.to_degrees(),
        roll_tyre,
        roll_tyre_deg: roll_tyre.to_degrees(),
        spring_moment: apply(roll.spring_moment[i]),
        load_transfer,
        load_transfer_links: links,
        // ΔZ_i^L = M_i/t_i = ΔZ_i − ΔZ_i^Y.
        load_transfer_springs: load_transfer - links,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::presets;
    use approx::assert_relative_eq;

    fn preset(id: &str) -> SetUp {
        presets::preset(id).expect("preset ships").setup.clone()
    }

    const KMH: f64 = 1.0 / 3.6;

    /// Expected loads of the GP2 exercise (7.7.4), by hand: m = 680 kg, a2/l = 0.44,
    /// ρ_a = 1.25 kg/m³, S C_z1 = 1.5 m², S C_z2 = 2.1 m², S C_x = 1.1 m².
    fn gp2_expected(u: f64) -> (f64, f64, f64) {
        let front = 680.0 * 9.81 * 0.44 + 0.5 * 1.25 * 1.5 * u * u;
        let rear = 680.0 * 9.81 * 0.56 + 0.5 * 1.25 * 2.1 * u * u;
        let drag = 0.5 * 1.25 * 1.1 * u * u;
        (front, rear, drag)
    }

    #[test]
    fn gp2_static_loads() {
        let a = analyze(&preset("gp2"), &[], None);
        assert_relative_eq!(a.static_loads.front, 2935.152, epsilon = 1e-9);
        assert_relative_eq!(a.static_loads.rear, 3735.648, epsilon = 1e-9);
        assert!(a.speeds.is_empty());
        assert_eq!(a.lateral, None);
    }

    #[test]
    fn gp2_axle_loads_at_0_150_and_300_kmh() {
        let speeds = [0.0, 150.0 * KMH, 300.0 * KMH];
        let a = analyze(&preset("gp2"), &speeds, None);
        assert_eq!(a.speeds.len(), 3);
        for (row, &u) in a.speeds.iter().zip(&speeds) {
            let (front, rear, drag) = gp2_expected(u);
            assert_eq!(row.u, u);
            assert_relative_eq!(row.total.front, front, max_relative = 1e-12);
            assert_relative_eq!(row.total.rear, rear, max_relative = 1e-12);
            assert_relative_eq!(row.drag, drag, max_relative = 1e-12, epsilon = 1e-12);
            assert_relative_eq!(
                row.front_balance,
                front / (front + rear),
                max_relative = 1e-12
            );
        }
        // Worked figures: ζ1 = 0.9375, ζ2 = 1.3125, ζ_x = 0.6875 N s²/m².
        let at_150 = &a.speeds[1];
        assert_relative_eq!(at_150.aero.front, 1627.604, epsilon = 1e-3);
        assert_relative_eq!(at_150.aero.rear, 2278.646, epsilon = 1e-3);
        assert_relative_eq!(at_150.drag, 1193.576, epsilon = 1e-3);
        assert_relative_eq!(at_150.total.front, 4562.756, epsilon = 1e-3);
        assert_relative_eq!(at_150.total.rear, 6014.294, epsilon = 1e-3);
        let at_300 = &a.speeds[2];
        assert_relative_eq!(at_300.total.front, 9445.569, epsilon = 1e-3);
        assert_relative_eq!(at_300.total.rear, 12850.231, epsilon = 1e-3);
        assert_relative_eq!(at_300.drag, 4774.306, epsilon = 1e-3);
    }

    #[test]
    fn aero_balance_is_the_downforce_area_split_and_null_at_rest() {
        let a = analyze(&preset("gp2"), &[0.0, 50.0], None);
        assert_eq!(a.speeds[0].aero_front_balance, None);
        assert_relative_eq!(a.speeds[0].front_balance, 0.44, max_relative = 1e-12);
        let balance = a.speeds[1].aero_front_balance.expect("downforce at 50 m/s");
        assert_relative_eq!(balance, 1.5 / 3.6, max_relative = 1e-12);
    }

    #[test]
    fn no_downforce_areas_give_null_aero_balance() {
        let a = analyze(&preset("road"), &[40.0], None);
        assert_eq!(
            a.speeds[0].aero,
            AxleLoads {
                front: 0.0,
                rear: 0.0
            }
        );
        assert_eq!(a.speeds[0].aero_front_balance, None);
    }

    /// The FSAE exercise (7.7.5–7.7.6), written out by hand from section 5 without
    /// [`RollMap`].
    struct Fsae {
        y: [f64; 2],
        k_tyre: [f64; 2],
        k_axle: [f64; 2],
        spring_moment: [f64; 2],
        load_transfer: [f64; 2],
    }

    fn fsae_by_hand() -> Fsae {
        let (m, h, l) = (305.0, 0.32, 0.816 + 0.724);
        let (t1, t2, q1, q2) = (1.21, 1.11, 0.025, 0.045);
        let (ks1, ks2, p) = (21740.6, 22322.2, 85000.0);
        let y = m * 1.4 * 9.81; // Y = m μ g
        let (y1, y2) = (y * 0.724 / l, y * 0.816 / l);
        let (kp1, kp2) = (p * t1 * t1 / 2.0, p * t2 * t2 / 2.0);
        let k1 = 1.0 / (1.0 / ks1 + 1.0 / kp1);
        let k2 = 1.0 / (1.0 / ks2 + 1.0 / kp2);
        let k = k1 + k2;
        let torque = y1 * (h - q1) + y2 * (h - q2); // T
        let d = y2 * q2 / kp2 - y1 * q1 / kp1; // D
        let m1 = k1 / k * torque + k1 * k2 / k * d;
        let m2 = torque - m1;
        Fsae {
            y: [y1, y2],
            k_tyre: [kp1, kp2],
            k_axle: [k1, k2],
            spring_moment: [m1, m2],
            load_transfer: [(y1 * q1 + m1) / t1, (y2 * q2 + m2) / t2],
        }
    }

    #[test]
    fn fsae_roll_stiffnesses() {
        let a = analyze(&preset("fsae"), &[], None);
        let k = a.roll_stiffness;
        let hand = fsae_by_hand();
        assert_relative_eq!(hand.k_tyre[0], 62224.25, max_relative = 1e-12);
        assert_relative_eq!(hand.k_tyre[1], 52364.25, max_relative = 1e-12);
        assert_relative_eq!(
            k.front.tyre.expect("compliant"),
            62224.25,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            k.rear.tyre.expect("compliant"),
            52364.25,
            max_relative = 1e-12
        );
        assert_eq!(k.front.suspension, 21740.6);
        // 1/k_φ1 = 1/21740.6 + 1/62224.25 → 16111.41 N m/rad; rear 15650.57 N m/rad.
        assert_relative_eq!(k.front.total, hand.k_axle[0], max_relative = 1e-12);
        assert_relative_eq!(k.front.total, 16111.41, epsilon = 0.01);
        assert_relative_eq!(k.rear.total, hand.k_axle[1], max_relative = 1e-12);
        assert_relative_eq!(k.rear.total, 15650.57, epsilon = 0.01);
        assert_relative_eq!(
            k.total,
            hand.k_axle[0] + hand.k_axle[1],
            max_relative = 1e-12
        );
        assert_relative_eq!(k.total_rigid_tyres, 21740.6 + 22322.2, max_relative = 1e-12);
    }

    #[test]
    fn fsae_no_roll_axis_height() {
        let a = analyze(&preset("fsae"), &[], None);
        let q = (0.025 * 0.724 + 0.045 * 0.816) / 1.54;
        assert_relative_eq!(a.no_roll_axis_height, q, max_relative = 1e-12);
    }

    #[test]
    fn fsae_load_transfers_at_the_grip_limit() {
        let a = analyze(
            &preset("fsae"),
            &[],
            Some(Lateral::Acceleration(1.4 * GRAVITY)),
        );
        let hand = fsae_by_hand();
        let lat = a.lateral.expect("lateral input given");
        assert_relative_eq!(lat.lateral_force, 4188.87, max_relative = 1e-12);
        for (axle, i) in [(&lat.front, 0), (&lat.rear, 1)] {
            assert_relative_eq!(axle.lateral_force, hand.y[i], max_relative = 1e-12);
            assert_relative_eq!(
                axle.load_transfer,
                hand.load_transfer[i],
                max_relative = 1e-9
            );
            assert_relative_eq!(
                axle.spring_moment,
                hand.spring_moment[i],
                max_relative = 1e-9
            );
        }
        // The worked figures: ΔZ_1 ≈ 547.44 N, ΔZ_2 ≈ 610.85 N.
        assert_relative_eq!(lat.front.load_transfer, 547.44, epsilon = 0.01);
        assert_relative_eq!(lat.rear.load_transfer, 610.85, epsilon = 0.01);
        let share = hand.load_transfer[0] / (hand.load_transfer[0] + hand.load_transfer[1]);
        let got = lat.front_load_transfer_share.expect("non-zero transfer");
        assert_relative_eq!(got, share, max_relative = 1e-9);
    }

    #[test]
    fn fsae_roll_angles_satisfy_the_equations_of_section_5() {
        let s = preset("fsae");
        let lat = analyze(&s, &[], Some(Lateral::Acceleration(1.4 * GRAVITY)))
            .lateral
            .expect("lateral input given");
        let hand = fsae_by_hand();
        let t = [1.21, 1.11];
        let q = [0.025, 0.045];
        for (axle, i) in [(&lat.front, 0), (&lat.rear, 1)] {
            // φ_i^s = M_i/k_φi^s; k_φi^p φ_i^p = Y_i q_i + M_i = ΔZ_i t_i.
            let ks = [21740.6, 22322.2][i];
            assert_relative_eq!(
                axle.roll_suspension,
                hand.spring_moment[i] / ks,
                max_relative = 1e-9
            );
            let tyre_moment = hand.y[i] * q[i] + hand.spring_moment[i];
            assert_relative_eq!(
                axle.roll_tyre * hand.k_tyre[i],
                tyre_moment,
                max_relative = 1e-9
            );
            assert_relative_eq!(axle.load_transfer * t[i], tyre_moment, max_relative = 1e-9);
            assert_relative_eq!(
                axle.load_transfer_links,
                hand.y[i] * q[i] / t[i],
                max_relative = 1e-12
            );
            assert_relative_eq!(
                axle.load_transfer_springs,
                hand.spring_moment[i] / t[i],
                max_relative = 1e-9
            );
            assert_relative_eq!(axle.roll_tyre_deg, axle.roll_tyre.to_degrees());
            assert_relative_eq!(axle.roll_suspension_deg, axle.roll_suspension.to_degrees());
        }
        // One body roll angle, shared by both axles.
        let rear_phi = lat.rear.roll_suspension + lat.rear.roll_tyre;
        assert_relative_eq!(lat.roll, rear_phi, max_relative = 1e-12);
        assert_relative_eq!(lat.roll_deg, lat.roll.to_degrees());
        assert!(lat.roll > 0.0, "a left-turn force rolls the body to φ > 0");
        // φ_1^s ≈ 0.028204 rad, φ_1^p ≈ 0.010645 rad, φ ≈ 0.038849 rad = 2.2259°.
        assert_relative_eq!(lat.front.roll_suspension, 0.028204, epsilon = 1e-6);
        assert_relative_eq!(lat.front.roll_tyre, 0.010645, epsilon = 1e-6);
        assert_relative_eq!(lat.roll_deg, 2.2259, epsilon = 1e-4);
        // Body: M_1 + M_2 = Y1 (h − q1) + Y2 (h − q2).
        let torque = hand.y[0] * (0.32 - q[0]) + hand.y[1] * (0.32 - q[1]);
        assert_relative_eq!(
            lat.front.spring_moment + lat.rear.spring_moment,
            torque,
            max_relative = 1e-12
        );
    }

    #[test]
    fn load_transfers_balance_the_overturning_moment() {
        // Y h = ΔZ_1 t1 + ΔZ_2 t2 on every preset, for accelerations and forces.
        for p in presets::presets() {
            let s = &p.setup;
            for input in [Lateral::Acceleration(12.0), Lateral::Force(-3000.0)] {
                let lat = analyze(s, &[], Some(input)).lateral.expect("given");
                let lhs = lat.lateral_force * s.cg_height;
                let rhs =
                    lat.front.load_transfer * s.front.track + lat.rear.load_transfer * s.rear.track;
                assert_relative_eq!(lhs, rhs, max_relative = 1e-12);
                assert_relative_eq!(
                    lat.front.load_transfer,
                    lat.front.load_transfer_links + lat.front.load_transfer_springs,
                    max_relative = 1e-12
                );
            }
        }
    }

    #[test]
    fn coefficients_reproduce_the_load_transfers() {
        let s = preset("gp2");
        let a = analyze(&s, &[], Some(Lateral::Force(5000.0)));
        let xi = a.load_transfer_coefficients;
        let lat = a.lateral.expect("given");
        let (y1, y2) = (lat.front.lateral_force, lat.rear.lateral_force);
        assert_relative_eq!(y1, 5000.0 * 0.44, max_relative = 1e-12);
        assert_relative_eq!(y2, 5000.0 * 0.56, max_relative = 1e-12);
        assert_relative_eq!(
            lat.front.load_transfer,
            xi.xi_11 * y1 + xi.xi_12 * y2,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            lat.rear.load_transfer,
            xi.xi_21 * y1 + xi.xi_22 * y2,
            max_relative = 1e-12
        );
        assert_relative_eq!(lat.ay, 5000.0 / 680.0, max_relative = 1e-12);
    }

    #[test]
    fn force_and_acceleration_inputs_agree() {
        let s = preset("fsae");
        let by_ay = analyze(&s, &[], Some(Lateral::Acceleration(10.0))).lateral;
        let by_force = analyze(&s, &[], Some(Lateral::Force(3050.0))).lateral;
        let (a, b) = (by_ay.expect("given"), by_force.expect("given"));
        assert_relative_eq!(a.roll, b.roll, max_relative = 1e-12);
        assert_relative_eq!(
            a.front.load_transfer,
            b.front.load_transfer,
            max_relative = 1e-12
        );
        assert_relative_eq!(b.ay, 10.0, max_relative = 1e-12);
    }

    #[test]
    fn rigid_tyres_have_null_tyre_stiffness_and_no_tyre_roll() {
        let mut s = preset("fsae");
        s.front.tyre_radial_stiffness = None;
        s.rear.tyre_radial_stiffness = None;
        let a = analyze(&s, &[], Some(Lateral::Acceleration(10.0)));
        let k = a.roll_stiffness;
        assert_eq!(k.front.tyre, None);
        assert_eq!(k.front.total, k.front.suspension);
        assert_eq!(k.total, k.total_rigid_tyres);
        let lat = a.lateral.expect("given");
        assert_eq!(lat.front.roll_tyre, 0.0);
        assert_eq!(lat.rear.roll_tyre, 0.0);
        // Classical split: ΔZ_1 t1 = Y1 q1 + (k1/k) (Y1 (h − q1) + Y2 (h − q2)).
        let (y1, y2) = (lat.front.lateral_force, lat.rear.lateral_force);
        let torque = y1 * (0.32 - 0.025) + y2 * (0.32 - 0.045);
        let dz1 = (y1 * 0.025 + 21740.6 / (21740.6 + 22322.2) * torque) / 1.21;
        assert_relative_eq!(lat.front.load_transfer, dz1, max_relative = 1e-12);
    }

    #[test]
    fn zero_lateral_force_has_null_share() {
        let lat = analyze(&preset("gp2"), &[], Some(Lateral::Acceleration(0.0)))
            .lateral
            .expect("given");
        assert_eq!(lat.roll, 0.0);
        assert_eq!(lat.front_load_transfer_share, None);
    }

    #[test]
    fn serializes_with_null_for_undefined_values() {
        let a = analyze(&preset("road"), &[0.0], Some(Lateral::Acceleration(0.0)));
        let json = serde_json::to_value(&a).expect("plain data serialises");
        assert!(json["speeds"][0]["aero_front_balance"].is_null());
        assert!(json["lateral"]["front_load_transfer_share"].is_null());
        assert!(json["roll_stiffness"]["total_rigid_tires"].is_number());
        assert!(json["load_transfer_coefficients"]["xi_12"].is_number());
        let none = serde_json::to_value(analyze(&preset("road"), &[], None))
            .expect("plain data serialises");
        assert!(none["lateral"].is_null());
    }
}
