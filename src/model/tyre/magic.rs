//! Tyre model v1 (model.md section 4): a Magic Formula on the theoretical slip, with
//! isotropic combined slip (forces collinear with the slip vector, as in the brush model).

use super::{Tyre, TyreLaw, WheelSide};
use crate::model::{FieldDual, FoldDual, Mixed, Param, Scalar, max_re};
use crate::setup::TyreParams;

/// Magic Formula on the theoretical slip, constants precomputed from [`TireParams`].
#[derive(Clone, Debug)]
pub struct MagicFormulaV1<S = f64> {
    /// Reference load Z_0, N.
    nominal_load: S,
    /// μ_0 Z_0, N: peak force at the reference load.
    peak_at_nominal: S,
    /// 1 + p_μ: exponent of the peak force in Z/Z_0.
    peak_exponent: S,
    /// K_0 / sin(2 atan(1/q_K)), N.
    stiffness_scale: S,
    /// 1/q_K.
    inv_peak_load_ratio: S,
    /// C.
    shape: S,
    /// E.
    curvature: S,
    /// s_γ, 1/rad.
    camber_slip_ratio: S,
    /// μ_γ, 1/rad².
    camber_grip_loss: S,
}

/// Smallest camber factor `1 − μ_γ γ²` of the peak force (model.md section 4).
const CAMBER_FACTOR_FLOOR: f64 = 0.05;

impl MagicFormulaV1 {
    /// Precomputes the constants of one tyre.
    pub fn new(p: &TyreParams) -> Self {
        Self::from_fields(p, "", &mut |_, v| v)
    }
}

impl<S: Param> MagicFormulaV1<S> {
    /// Reference load Z_0, N.
    pub fn nominal_load(&self) -> S {
        self.nominal_load
    }

    /// [`MagicFormulaV1::new`] with each parameter read through `field(path, value)`
    /// (paths `prefix` + the parameter's name, as `front.tire.friction`).
    pub fn from_fields(
        p: &TyreParams,
        prefix: &str,
        field: &mut dyn FnMut(&str, f64) -> S,
    ) -> Self {
        let mut f = |name: &str, v: f64| field(&format!("{prefix}{name}"), v);
        let one = S::from(1.0);
        let q = f("stiffness_peak_load_ratio", p.stiffness_peak_load_ratio);
        let nominal_load = f("nominal_load", p.nominal_load);
        Self {
            nominal_load,
            peak_at_nominal: f("friction", p.friction) * nominal_load,
            peak_exponent: f("friction_load_exponent", p.friction_load_exponent) + 1.0,
            stiffness_scale: f("slip_stiffness", p.slip_stiffness) / sin_two_atan(one / q),
            inv_peak_load_ratio: one / q,
            shape: f("shape_factor", p.shape_factor),
            curvature: f("curvature_factor", p.curvature_factor),
            camber_slip_ratio: f("camber_slip_ratio", p.camber_slip_ratio),
            camber_grip_loss: f("camber_grip_loss", p.camber_grip_loss),
        }
    }

    /// Smooth lift-off Z⁺ = Z_s ln(1 + exp(Z/Z_s)), written so it cannot overflow, and
    /// kept above 1e-6 Z_0 so that B stays finite.
    fn effective_load<D: Mixed<S>>(&self, z: D) -> D {
        let zs = self.nominal_load * 0.01;
        let positive = max_re(z, 0.0);
        let soft = (-(z.abs() / zs)).exp().ln_1p() * zs;
        max_re(positive + soft, 1e-6 * self.nominal_load.re())
    }
}

/// sin(2 atan(x)) = 2x/(1 + x²), exactly.
fn sin_two_atan<D: Scalar>(x: D) -> D {
    x * 2.0 / (x * x + 1.0)
}

impl Tyre for MagicFormulaV1 {
    #[inline]
    fn forces<D: Scalar>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D) {
        self.forces_with(side, z, gamma, sigma_x, sigma_y)
    }
}

macro_rules! dual_law {
    ($($t:ty),*) => {$(
        impl TyreLaw<$t> for MagicFormulaV1<$t> {
            #[inline]
            fn law<D: Mixed<$t>>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D) {
                self.forces_with(side, z, gamma, sigma_x, sigma_y)
            }
        }
    )*};
}
dual_law!(FieldDual, FoldDual);

impl<S: Param> MagicFormulaV1<S> {
    /// The force law of model.md section 4 with constants of type `S`.
    #[inline]
    fn forces_with<D: Mixed<S>>(
        &self,
        _side: WheelSide,
        z: D,
        gamma: D,
        sigma_x: D,
        sigma_y: D,
    ) -> (D, D) {
        let load_ratio = self.effective_load(z) / self.nominal_load;
        let camber_factor = max_re(
            -(gamma * gamma * self.camber_grip_loss) + 1.0,
            CAMBER_FACTOR_FLOOR,
        );
        // D = μ_0 Z_0 (Z⁺/Z_0)^(1+p_μ) max(1 − μ_γ γ², 0.05)
        let peak = load_ratio.pow_param(self.peak_exponent) * camber_factor * self.peak_at_nominal;
        // K = K_0 sin(2 atan(Z⁺/(q_K Z_0))) / sin(2 atan(1/q_K))
        let stiffness = sin_two_atan(load_ratio * self.inv_peak_load_ratio) * self.stiffness_scale;
        let b = stiffness / (peak * self.shape);
        let sigma_y_cambered = sigma_y + gamma * self.camber_slip_ratio;
        let sigma = (sigma_x * sigma_x + sigma_y_cambered * sigma_y_cambered + 1e-12).sqrt();
        let bs = b * sigma;
        let angle = (bs - (bs - bs.atan()) * self.curvature).atan() * self.shape;
        let force = peak * angle.sin();
        let per_slip = force / sigma;
        (-(per_slip * sigma_x), -(per_slip * sigma_y_cambered))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;

    fn slick() -> TyreParams {
        TyreParams {
            model: None,
            nominal_load: 3000.0,
            friction: 1.6,
            friction_load_exponent: -0.1,
            slip_stiffness: 90_000.0,
            stiffness_peak_load_ratio: 3.0,
            shape_factor: 1.5,
            curvature_factor: 0.3,
            camber_slip_ratio: 0.1,
            camber_grip_loss: 8.0,
        }
    }

    #[test]
    fn slope_at_zero_slip_is_the_slip_stiffness_at_nominal_load() {
        let tyre = MagicFormulaV1::new(&slick());
        let s = Dual64::from(0.0).derivative();
        let (_, fy) = tyre.forces(
            WheelSide::Left,
            Dual64::from(3000.0),
            Dual64::from(0.0),
            Dual64::from(0.0),
            s,
        );
        // F_y = −F σ_y/σ: slope −K_0 at Z_0 (the 1e-12 regulariser changes it by < 1e-9).
        assert!((fy.eps + 90_000.0).abs() < 1e-4, "slope {}", fy.eps);
    }

    #[test]
    fn slope_follows_the_load_law() {
        let tyre = MagicFormulaV1::new(&slick());
        let z = 6000.0;
        let s = Dual64::from(0.0).derivative();
        let (_, fy) = tyre.forces(
            WheelSide::Left,
            Dual64::from(z),
            Dual64::from(0.0),
            Dual64::from(0.0),
            s,
        );
        let expected = 90_000.0 * (2.0_f64 * (2.0_f64 / 3.0).atan()).sin()
            / (2.0_f64 * (1.0_f64 / 3.0).atan()).sin();
        assert!((fy.eps + expected).abs() < 1e-6 * expected);
    }

    #[test]
    fn peak_force_is_friction_times_load_with_load_exponent() {
        let tyre = MagicFormulaV1::new(&slick());
        let z = 4000.0;
        let peak = (0..4000)
            .map(|k| {
                tyre.forces::<f64>(WheelSide::Left, z, 0.0, 0.0, -(k as f64) * 1e-4)
                    .1
            })
            .fold(0.0, f64::max);
        let expected = 1.6 * 3000.0 * (z / 3000.0_f64).powf(0.9);
        assert!(
            (peak - expected).abs() < 1e-3 * expected,
            "{peak} vs {expected}"
        );
    }

    #[test]
    fn combined_slip_is_collinear_and_bounded_by_the_peak() {
        let tyre = MagicFormulaV1::new(&slick());
        let (fx, fy) = tyre.forces::<f64>(WheelSide::Left, 3000.0, 0.0, -0.03, -0.04);
        assert!(fx > 0.0 && fy > 0.0);
        assert!((fx / fy - 0.75).abs() < 1e-12);
        assert!((fx * fx + fy * fy).sqrt() <= 1.6 * 3000.0 + 1e-9);
    }

    #[test]
    fn positive_camber_pushes_towards_negative_y() {
        let tyre = MagicFormulaV1::new(&slick());
        let (_, fy) = tyre.forces::<f64>(WheelSide::Left, 3000.0, 0.05, 0.0, 0.0);
        assert!(fy < 0.0);
        // and camber scales the peak by 1 − 8·0.2² = 0.68: compare far in the sliding
        // range, where F → D sin(C π/2) whatever B is
        let flat = tyre
            .forces::<f64>(WheelSide::Left, 3000.0, 0.0, 0.0, -1e7)
            .1;
        let cambered = tyre
            .forces::<f64>(WheelSide::Left, 3000.0, 0.2, 0.0, -1e7)
            .1;
        assert!((cambered / flat - 0.68).abs() < 1e-6, "{}", cambered / flat);
    }

    #[test]
    fn lifted_wheel_gives_almost_no_force_and_stays_finite() {
        let tyre = MagicFormulaV1::new(&slick());
        for z in [-1e6, -3000.0, -300.0] {
            let (fx, fy) = tyre.forces::<f64>(WheelSide::Left, z, 0.0, -0.1, -0.1);
            assert!(fx.is_finite() && fy.is_finite());
            assert!(fx.abs() + fy.abs() < 0.002 * 3000.0, "z {z}: {fx} {fy}");
        }
        // smooth lift-off: at Z = 0 the effective load is Z_s ln 2
        let zp = tyre.effective_load::<f64>(0.0);
        assert!((zp - 30.0 * 2.0_f64.ln()).abs() < 1e-12);
        // far above zero it is the load itself
        assert!((tyre.effective_load::<f64>(3000.0) - 3000.0).abs() < 1e-9);
    }

    #[test]
    fn dual_and_real_evaluations_agree() {
        let tyre = MagicFormulaV1::new(&slick());
        let (fx, fy) = tyre.forces::<f64>(WheelSide::Left, 3500.0, -0.03, -0.02, 0.05);
        let d = |x: f64| Dual64::from(x);
        let (dx, dy) = tyre.forces(WheelSide::Left, d(3500.0), d(-0.03), d(-0.02), d(0.05));
        // the same arithmetic up to the last bit of powf
        assert!((dx.re - fx).abs() <= 1e-14 * fx.abs());
        assert!((dy.re - fy).abs() <= 1e-14 * fy.abs());
    }
}
