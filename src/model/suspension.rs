//! Roll and lateral load transfer with compliant tyres (model.md section 5).
//!
//! Everything here is linear in the axle lateral forces (Y1, Y2), so the map is
//! precomputed once per set-up as coefficients and applied with two multiply-adds.

use super::{Mixed, Param};
use crate::setup::{Axle, SetUp};

/// Coefficients `[c1, c2]` of a quantity equal to `c1 Y1 + c2 Y2` (`S`: the scalar of
/// the set-up's constants, `f64` unless derivatives with respect to them are wanted).
pub type Linear<S = f64> = [S; 2];

/// The linear roll / load-transfer map of one set-up, (7.19)–(7.21) with the exact q^b.
#[derive(Clone, Debug)]
pub struct RollMap<S = f64> {
    /// ΔZ_i per axle (N per N of axle lateral force): the load transfer, outer wheel
    /// gains, the ξ_ij of (3.152').
    pub load_transfer: [Linear<S>; 2],
    /// ΔZ_i^Y = Y_i q_i / t_i, the part through the links (N per N).
    pub load_transfer_links: [Linear<S>; 2],
    /// Suspension roll angles φ_i^s (rad per N).
    pub roll_suspension: [Linear<S>; 2],
    /// Tyre roll angles φ_i^p (rad per N); zero with rigid tyres.
    pub roll_tyre: [Linear<S>; 2],
    /// Spring moments M_i = k_φi^s φ_i^s (N m per N).
    pub spring_moment: [Linear<S>; 2],
}

/// Roll stiffnesses of one axle, N m/rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleRollStiffness<S = f64> {
    /// Suspension (springs and bars) k_φi^s.
    pub suspension: S,
    /// Tyres k_φi^p = p_i t_i²/2; infinite for rigid tyres.
    pub tyre: S,
    /// The two in series, k_φi.
    pub total: S,
}

impl AxleRollStiffness {
    /// Roll stiffnesses of one axle.
    pub fn of(axle: &Axle) -> Self {
        Self::of_fields(axle, "", &mut |_, v| v)
    }
}

impl<S: Param> AxleRollStiffness<S> {
    /// [`AxleRollStiffness::of`] with each set-up field read through `field(path,
    /// value)` (paths relative to the axle, as `roll_stiffness`).
    pub fn of_fields(axle: &Axle, prefix: &str, field: &mut dyn FnMut(&str, f64) -> S) -> Self {
        let one = S::from(1.0);
        let track = field(&format!("{prefix}track"), axle.track);
        let tyre = axle
            .tyre_radial_stiffness
            .map_or(S::from(f64::INFINITY), |p| {
                field(&format!("{prefix}tire_radial_stiffness"), p) * track * track / 2.0
            });
        let k = field(&format!("{prefix}roll_stiffness"), axle.roll_stiffness);
        // In series, 1/(1/k + 1/k^p); for a stiffness so small that 1/k overflows
        // (a subnormal k, which the contract's "> 0" allows), the product form, which
        // does not, so that the axles' shares of the roll stiffness stay defined.
        let total = if (one / k).re().is_finite() {
            one / (one / k + one / tyre)
        } else if tyre.re().is_finite() {
            k * tyre / (k + tyre)
        } else {
            k
        };
        Self {
            suspension: k,
            tyre,
            total,
        }
    }

    /// 1/k_φi^p, rad per N m (0 for rigid tyres).
    fn tyre_compliance(&self) -> S {
        S::from(1.0) / self.tyre
    }
}

/// Roll angles and load transfers at one pair of axle lateral forces.
#[derive(Clone, Copy, Debug)]
pub struct Roll<D> {
    /// Lateral load transfer ΔZ_i, N (the wheel with j = 2, at y = −t/2, gains it).
    pub load_transfer: [D; 2],
    /// Suspension roll φ_i^s, rad.
    pub roll_suspension: [D; 2],
    /// Tyre roll φ_i^p, rad.
    pub roll_tyre: [D; 2],
}

impl RollMap {
    /// Builds the map from a set-up.
    pub fn new(setup: &SetUp) -> Self {
        Self::from_fields(setup, &mut |_, v| v)
    }
}

impl<S: Param> RollMap<S> {
    /// [`RollMap::new`] with each set-up field read through `field(path, value)`.
    pub fn from_fields(setup: &SetUp, field: &mut dyn FnMut(&str, f64) -> S) -> Self {
        let one = S::from(1.0);
        let h = field("cg_height", setup.cg_height);
        let axles = [(&setup.front, "front."), (&setup.rear, "rear.")];
        let k = axles.map(|(a, prefix)| AxleRollStiffness::of_fields(a, prefix, field));
        let q = axles
            .map(|(a, prefix)| field(&format!("{prefix}roll_center_height"), a.roll_center_height));
        let t = axles.map(|(a, prefix)| field(&format!("{prefix}track"), a.track));
        let k_sum = k[0].total + k[1].total;
        let w = k.map(|a| a.tyre_compliance());
        // M1 = (k1/k) T + (k1 k2/k) D with T = Y1(h − q1) + Y2(h − q2),
        // D = Y2 q2/k2^p − Y1 q1/k1^p; M2 = T − M1.
        let share = k[0].total / k_sum;
        let series = k[0].total * k[1].total / k_sum;
        let torque: Linear<S> = [h - q[0], h - q[1]];
        let m1 = [
            share * torque[0] - series * q[0] * w[0],
            share * torque[1] + series * q[1] * w[1],
        ];
        let m2 = [torque[0] - m1[0], torque[1] - m1[1]];
        let spring_moment = [m1, m2];
        // Y_i q_i as a linear form: axle i's own force only.
        let link = |i: usize| -> Linear<S> {
            let mut c = [S::from(0.0); 2];
            c[i] = q[i];
            c
        };
        let axle_moment = |i: usize| add(link(i), spring_moment[i]);
        Self {
            load_transfer: [0, 1].map(|i| scale(axle_moment(i), one / t[i])),
            load_transfer_links: [0, 1].map(|i| scale(link(i), one / t[i])),
            roll_suspension: [0, 1].map(|i| scale(spring_moment[i], one / k[i].suspension)),
            roll_tyre: [0, 1].map(|i| scale(axle_moment(i), w[i])),
            spring_moment,
        }
    }

    /// Roll angles and load transfers for axle lateral forces `y` (N).
    #[inline]
    pub fn at<D: Mixed<S>>(&self, y: [D; 2]) -> Roll<D> {
        let apply = |c: Linear<S>| y[0] * c[0] + y[1] * c[1];
        Roll {
            load_transfer: self.load_transfer.map(apply),
            roll_suspension: self.roll_suspension.map(apply),
            roll_tyre: self.roll_tyre.map(apply),
        }
    }
}

fn add<S: Param>(a: Linear<S>, b: Linear<S>) -> Linear<S> {
    [a[0] + b[0], a[1] + b[1]]
}

fn scale<S: Param>(a: Linear<S>, s: S) -> Linear<S> {
    [a[0] * s, a[1] * s]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::presets;

    fn fsae() -> SetUp {
        presets::preset("fsae")
            .expect("fsae preset ships")
            .setup
            .clone()
    }

    #[test]
    fn load_transfer_balances_the_overturning_moment() {
        // Y h = ΔZ_1 t1 + ΔZ_2 t2 for any split of the lateral force.
        let s = fsae();
        let map = RollMap::new(&s);
        for y in [[1000.0, 0.0], [0.0, 1000.0], [700.0, -300.0]] {
            let roll = map.at::<f64>(y);
            let lhs = (y[0] + y[1]) * s.cg_height;
            let rhs = roll.load_transfer[0] * s.front.track + roll.load_transfer[1] * s.rear.track;
            assert!((lhs - rhs).abs() < 1e-9 * lhs.abs().max(1.0));
        }
    }

    #[test]
    fn body_roll_angle_is_shared_by_both_axles() {
        let s = fsae();
        let roll = RollMap::new(&s).at::<f64>([600.0, 800.0]);
        let front = roll.roll_suspension[0] + roll.roll_tyre[0];
        let rear = roll.roll_suspension[1] + roll.roll_tyre[1];
        assert!((front - rear).abs() < 1e-12, "{front} vs {rear}");
        assert!(front > 0.0, "a left-turn force rolls the body to φ > 0");
    }

    #[test]
    fn rigid_tyres_reduce_to_the_classical_split() {
        // With rigid tyres ΔZ_i t_i = Y_i q_i + (k_i/k) (Y1 (h − q1) + Y2 (h − q2)).
        let mut s = fsae();
        s.front.tyre_radial_stiffness = None;
        s.rear.tyre_radial_stiffness = None;
        let map = RollMap::new(&s);
        let y = [500.0, 700.0];
        let roll = map.at::<f64>(y);
        let k1 = s.front.roll_stiffness;
        let k2 = s.rear.roll_stiffness;
        let t = y[0] * (s.cg_height - s.front.roll_center_height)
            + y[1] * (s.cg_height - s.rear.roll_center_height);
        let dz1 = (y[0] * s.front.roll_center_height + k1 / (k1 + k2) * t) / s.front.track;
        assert!((roll.load_transfer[0] - dz1).abs() < 1e-9);
        assert_eq!(roll.roll_tyre, [0.0, 0.0]);
    }

    #[test]
    fn tyre_roll_stiffness_is_p_t_squared_over_two() {
        let s = fsae();
        let k = AxleRollStiffness::of(&s.front);
        assert!((k.tyre - 85_000.0 * 1.21 * 1.21 / 2.0).abs() < 1e-9);
        assert!((1.0 / k.total - (1.0 / k.tyre + 1.0 / k.suspension)).abs() < 1e-15);
    }
}
