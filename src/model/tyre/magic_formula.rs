//! The Magic Formula 6.1 / 6.2 tyre of model.md section 12, read from a `.tir` file:
//! steady-state F_x and F_y (Pacejka 2012, 4.E1–4.E67 in MFeval's form: turn slip off,
//! A_μ = 1, no speed terms), generic over the scalar so Jacobians stay exact.

use super::tir::{TirFile, TyreSide};
use super::{Tyre, TyreLaw, WheelSide};
use crate::model::{FieldDual, FoldDual, Mixed, Param, Scalar, max_re};

/// ε of section 12, added with the sign of the quantity in the denominators of B_x,
/// B_y and SH_y.
const EPSILON: f64 = 1e-6;

/// The scaling coefficients (λ) a `scaling` override may name.
pub const SCALING_NAMES: [&str; 25] = [
    "LFZO", "LCX", "LMUX", "LEX", "LKX", "LHX", "LVX", "LCY", "LMUY", "LEY", "LKY", "LKYC", "LKZC",
    "LHY", "LVY", "LTR", "LRES", "LXAL", "LYKA", "LVYKA", "LS", "LMX", "LVMX", "LMY", "LMP",
];

/// Why a Magic Formula tyre could not be built from a file and its options.
#[derive(Clone, Debug, thiserror::Error, PartialEq)]
pub enum MfError {
    /// A `scaling` key that is not a λ name.
    #[error("scaling: {0} is not a scaling coefficient")]
    UnknownScaling(String),
    /// A λ override or pressure that is not finite and > 0.
    #[error("{name} must be finite and > 0, got {value}")]
    NotPositive {
        /// The λ name, or `pressure`.
        name: String,
        /// The value given (dimensionless for λ, Pa for the pressure).
        value: f64,
    },
}

/// Options of a Magic Formula tyre object (section 12).
#[derive(Clone, Debug, Default)]
pub struct MfOptions {
    /// Inflation pressure, Pa (`None`: the file's INFLPRES).
    pub pressure: Option<f64>,
    /// MFeval's α* mode: α* = tan α and γ* = sin γ (else α* = α, γ* = γ).
    pub alpha_star: bool,
    /// λ overrides (dimensionless), replacing the file's values.
    pub scaling: Vec<(String, f64)>,
}

/// The coefficients used by the force equations, with the λ folded in where they are
/// constants. Names as in the `.tir` file.
#[allow(non_snake_case)]
#[derive(Clone, Debug)]
struct Coefficients {
    PCX1: f64,
    PDX1: f64,
    PDX2: f64,
    PDX3: f64,
    PEX1: f64,
    PEX2: f64,
    PEX3: f64,
    PEX4: f64,
    PKX1: f64,
    PKX2: f64,
    PKX3: f64,
    PHX1: f64,
    PHX2: f64,
    PVX1: f64,
    PVX2: f64,
    PPX1: f64,
    PPX2: f64,
    PPX3: f64,
    PPX4: f64,
    PCY1: f64,
    PDY1: f64,
    PDY2: f64,
    PDY3: f64,
    PEY1: f64,
    PEY2: f64,
    PEY3: f64,
    PEY4: f64,
    PEY5: f64,
    PKY1: f64,
    PKY2: f64,
    PKY3: f64,
    PKY4: f64,
    PKY5: f64,
    PKY6: f64,
    PKY7: f64,
    PHY1: f64,
    PHY2: f64,
    PVY1: f64,
    PVY2: f64,
    PVY3: f64,
    PVY4: f64,
    PPY1: f64,
    PPY2: f64,
    PPY3: f64,
    PPY4: f64,
    PPY5: f64,
    RBX1: f64,
    RBX2: f64,
    RBX3: f64,
    RCX1: f64,
    REX1: f64,
    REX2: f64,
    RHX1: f64,
    RBY1: f64,
    RBY2: f64,
    RBY3: f64,
    RBY4: f64,
    RCY1: f64,
    REY1: f64,
    REY2: f64,
    RHY1: f64,
    RHY2: f64,
    RVY1: f64,
    RVY2: f64,
    RVY3: f64,
    RVY4: f64,
    RVY5: f64,
    RVY6: f64,
    LCX: f64,
    LMUX: f64,
    LEX: f64,
    LKX: f64,
    LHX: f64,
    LVX: f64,
    LCY: f64,
    LMUY: f64,
    LEY: f64,
    LKY: f64,
    LKYC: f64,
    LHY: f64,
    LVY: f64,
    LXAL: f64,
    LYKA: f64,
    LVYKA: f64,
}

/// The validity ranges of a file (`None`: unbounded on that side). SI units.
#[derive(Clone, Copy, Debug)]
struct Range {
    min: Option<f64>,
    max: Option<f64>,
}

impl Range {
    fn contains(self, x: f64) -> bool {
        self.min.is_none_or(|m| x >= m) && self.max.is_none_or(|m| x <= m)
    }
}

/// A Magic Formula 6.1 / 6.2 tyre (model.md section 12), ready to evaluate.
#[derive(Clone, Debug)]
pub struct MagicFormula6<S = f64> {
    c: Coefficients,
    /// Fz0' = LFZO · FNOMIN, N.
    fz0: f64,
    /// dpi = (p − NOMPRES)/NOMPRES at the tyre's pressure (0 without NOMPRES).
    dpi: S,
    /// The λ scalings a sensitivity differentiates: LMUX, LMUY, LKX, LKY (the same
    /// values as in `c`, of the constants' scalar).
    lambda: [S; 4],
    /// The tyre's pressure (Pa) and the file's NOMPRES, when both are known (what
    /// `dpi` is made of).
    pressure: Option<(f64, f64)>,
    alpha_star: bool,
    /// The side the file's tyre was measured on.
    side: TyreSide,
    /// F_z (N), κ, α (rad), γ (rad) ranges.
    ranges: [Range; 4],
}

/// sgn with sgn 0 = 0, on the real part.
fn sgn<D: Scalar>(x: D) -> f64 {
    let r = x.re();
    if r > 0.0 {
        1.0
    } else if r < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// x + ε sgn x, with +ε at exactly 0.
fn plus_eps<D: Scalar>(x: D) -> D {
    if x.re() < 0.0 {
        x - EPSILON
    } else {
        x + EPSILON
    }
}

/// min(E, 1) on the real part.
fn cap_one<D: Scalar>(e: D) -> D {
    if e.re() > 1.0 { D::from(1.0) } else { e }
}

/// The Magic Formula `sin`-argument core: C atan(B x − E(B x − atan B x)).
fn shape<D: Scalar>(b: D, c: D, e: D, x: D) -> D {
    let bx = b * x;
    (bx - e * (bx - bx.atan())).atan() * c
}

impl MagicFormula6 {
    /// Builds the tyre of a read file with its options.
    ///
    /// # Errors
    /// An unknown λ name, or a λ or pressure that is not finite and > 0.
    pub fn new(file: &TirFile, options: &MfOptions) -> Result<Self, MfError> {
        let mut overrides = Vec::with_capacity(options.scaling.len());
        for (name, value) in &options.scaling {
            let upper = name.to_ascii_uppercase();
            if !SCALING_NAMES.contains(&upper.as_str()) {
                return Err(MfError::UnknownScaling(name.clone()));
            }
            if !(value.is_finite() && *value > 0.0) {
                return Err(MfError::NotPositive {
                    name: upper,
                    value: *value,
                });
            }
            overrides.push((upper, *value));
        }
        let k = |name: &str| {
            overrides
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map_or_else(|| file.coefficient(name), |&(_, v)| v)
        };
        let pressure = match (options.pressure.or(file.inflpres), file.nompres) {
            (Some(p), Some(nom)) => {
                if !(p.is_finite() && p > 0.0) {
                    return Err(MfError::NotPositive {
                        name: "pressure".into(),
                        value: p,
                    });
                }
                Some((p, nom))
            }
            _ => None,
        };
        let dpi = pressure.map_or(0.0, |(p, nom)| (p - nom) / nom);
        let range = |lo: &str, hi: &str| Range {
            min: file.get(lo),
            max: file.get(hi),
        };
        macro_rules! coefficients {
            ($($n:ident),* $(,)?) => { Coefficients { $($n: k(stringify!($n))),* } };
        }
        let c = coefficients!(
            PCX1, PDX1, PDX2, PDX3, PEX1, PEX2, PEX3, PEX4, PKX1, PKX2, PKX3, PHX1, PHX2, PVX1,
            PVX2, PPX1, PPX2, PPX3, PPX4, PCY1, PDY1, PDY2, PDY3, PEY1, PEY2, PEY3, PEY4, PEY5,
            PKY1, PKY2, PKY3, PKY4, PKY5, PKY6, PKY7, PHY1, PHY2, PVY1, PVY2, PVY3, PVY4, PPY1,
            PPY2, PPY3, PPY4, PPY5, RBX1, RBX2, RBX3, RCX1, REX1, REX2, RHX1, RBY1, RBY2, RBY3,
            RBY4, RCY1, REY1, REY2, RHY1, RHY2, RVY1, RVY2, RVY3, RVY4, RVY5, RVY6, LCX, LMUX, LEX,
            LKX, LHX, LVX, LCY, LMUY, LEY, LKY, LKYC, LHY, LVY, LXAL, LYKA, LVYKA,
        );
        Ok(Self {
            lambda: [c.LMUX, c.LMUY, c.LKX, c.LKY],
            c,
            fz0: k("LFZO") * file.fnomin,
            dpi,
            pressure,
            alpha_star: options.alpha_star,
            side: file.side,
            ranges: [
                range("FZMIN", "FZMAX"),
                range("KPUMIN", "KPUMAX"),
                range("ALPMIN", "ALPMAX"),
                range("CAMMIN", "CAMMAX"),
            ],
        })
    }

    /// The set-up fields of this tyre a sensitivity differentiates, relative to the
    /// tyre object: `pressure` (Pa, when the file has NOMPRES) and `scaling.LMUX`,
    /// `scaling.LMUY`, `scaling.LKX`, `scaling.LKY` (dimensionless), with their values.
    pub fn differentiable_fields(&self) -> Vec<(String, f64)> {
        let pressure = self.pressure.map(|(p, _)| ("pressure".to_owned(), p));
        let lambda = LAMBDA_NAMES
            .iter()
            .zip(self.lambda)
            .map(|(n, v)| (format!("scaling.{n}"), v));
        pressure.into_iter().chain(lambda).collect()
    }

    /// This tyre with its pressure and λ scalings read through `field(path, value)`
    /// (paths `prefix` + [`Self::differentiable_fields`]' names).
    pub fn with_fields<S: Param>(
        &self,
        prefix: &str,
        field: &mut dyn FnMut(&str, f64) -> S,
    ) -> MagicFormula6<S> {
        let dpi = self.pressure.map_or(S::from(0.0), |(p, nom)| {
            (field(&format!("{prefix}pressure"), p) - nom) / nom
        });
        let mut k = 0;
        let lambda = self.lambda.map(|v| {
            let s = field(&format!("{prefix}scaling.{}", LAMBDA_NAMES[k]), v);
            k += 1;
            s
        });
        MagicFormula6 {
            c: self.c.clone(),
            fz0: self.fz0,
            dpi,
            lambda,
            pressure: self.pressure,
            alpha_star: self.alpha_star,
            side: self.side,
            ranges: self.ranges,
        }
    }
}

/// The λ names of [`MagicFormula6::differentiable_fields`], in `lambda`'s order.
const LAMBDA_NAMES: [&str; 4] = ["LMUX", "LMUY", "LKX", "LKY"];

impl<S: Param> MagicFormula6<S> {
    /// Fz0' = LFZO · FNOMIN, N.
    pub fn nominal_load(&self) -> f64 {
        self.fz0
    }

    /// The file's validity ranges `(min, max)` of F_z (N), κ, α (rad) and γ (rad), in
    /// that order (FZMIN–FZMAX, KPUMIN–KPUMAX, ALPMIN–ALPMAX, CAMMIN–CAMMAX); `None`
    /// where the file gives no bound.
    pub fn input_ranges(&self) -> [(Option<f64>, Option<f64>); 4] {
        self.ranges.map(|r| (r.min, r.max))
    }

    /// Whether a wheel on `side` sees the file's tyre mirrored.
    pub fn mirrored(&self, side: WheelSide) -> bool {
        matches!(
            (self.side, side),
            (TyreSide::Left, WheelSide::Right) | (TyreSide::Right, WheelSide::Left)
        )
    }

    /// `(F_x, F_y)` in N, ISO-W, in the file's own frame (no mirroring), for load `fz`
    /// (N, > 0), practical slip `kappa`, slip angle `alpha` (rad) and inclination
    /// `gamma` (rad): the section 12 equations exactly.
    pub fn forces_in_file_frame<D: Mixed<S>>(&self, fz: D, kappa: D, alpha: D, gamma: D) -> (D, D) {
        let c = &self.c;
        let dpi = self.dpi;
        let [lmux, lmuy, lkx, lky] = self.lambda;
        let one_s = S::from(1.0);
        let (a_s, g_s) = if self.alpha_star {
            (alpha.tan(), gamma.sin())
        } else {
            (alpha, gamma)
        };
        let one = D::from(1.0);
        let dfz = (fz - self.fz0) / self.fz0;

        // Pure longitudinal slip.
        let shx = (dfz * c.PHX2 + c.PHX1) * c.LHX;
        let kx = kappa + shx;
        let cx = D::from(c.PCX1 * c.LCX);
        let mux = (dfz * c.PDX2 + c.PDX1)
            * (one_s + dpi * c.PPX3 + dpi * c.PPX4 * dpi)
            * (one - gamma * gamma * c.PDX3)
            * lmux;
        let dx = mux * fz;
        let ex = cap_one(
            (dfz * c.PEX2 + dfz * dfz * c.PEX3 + c.PEX1) * (1.0 - c.PEX4 * sgn(kx)) * c.LEX,
        );
        let kxk = fz
            * (dfz * c.PKX2 + c.PKX1)
            * (dfz * c.PKX3).exp()
            * (one_s + dpi * c.PPX1 + dpi * c.PPX2 * dpi)
            * lkx;
        let bx = kxk / plus_eps(cx * dx);
        let svx = fz * (dfz * c.PVX2 + c.PVX1) * c.LVX * lmux;
        let fx0 = dx * shape(bx, cx, ex, kx).sin() + svx;

        // Pure lateral slip.
        let cy = D::from(c.PCY1 * c.LCY);
        let gs2 = g_s * g_s;
        let muy = (dfz * c.PDY2 + c.PDY1)
            * (one_s + dpi * c.PPY3 + dpi * c.PPY4 * dpi)
            * (one - gs2 * c.PDY3)
            * lmuy;
        let dy = muy * fz;
        let load_term =
            ((fz / self.fz0) / ((gs2 * c.PKY5 + c.PKY2) * (one_s + dpi * c.PPY2))).atan();
        let kya = (one - g_s.abs() * c.PKY3)
            * (load_term * c.PKY4).sin()
            * (S::from(c.PKY1 * self.fz0) * (one_s + dpi * c.PPY1) * lky);
        let kyg0 = fz * (dfz * c.PKY7 + c.PKY6) * ((one_s + dpi * c.PPY5) * c.LKYC);
        let svyg = fz * (dfz * c.PVY4 + c.PVY3) * g_s * (lmuy * c.LKYC);
        let shy = (dfz * c.PHY2 + c.PHY1) * c.LHY + (kyg0 * g_s - svyg) / plus_eps(kya);
        let svy = fz * (dfz * c.PVY2 + c.PVY1) * (lmuy * c.LVY) + svyg;
        let ay = a_s + shy;
        let ey = cap_one(
            (dfz * c.PEY2 + c.PEY1)
                * (one + gs2 * c.PEY5 - (g_s * c.PEY4 + c.PEY3) * sgn(ay))
                * c.LEY,
        );
        let by = kya / plus_eps(cy * dy);
        let fy0 = dy * shape(by, cy, ey, ay).sin() + svy;

        // Combined slip.
        let g = |b: D, c: D, e: D, x: D| shape(b, c, e, x).cos();
        let bxa = (gs2 * c.RBX3 + c.RBX1) * (kappa * c.RBX2).atan().cos() * c.LXAL;
        let cxa = D::from(c.RCX1);
        let exa = cap_one(dfz * c.REX2 + c.REX1);
        let shxa = D::from(c.RHX1);
        let fx = fx0 * g(bxa, cxa, exa, a_s + shxa) / g(bxa, cxa, exa, shxa);
        let byk = (gs2 * c.RBY4 + c.RBY1) * ((a_s - c.RBY3) * c.RBY2).atan().cos() * c.LYKA;
        let cyk = D::from(c.RCY1);
        let eyk = cap_one(dfz * c.REY2 + c.REY1);
        let shyk = dfz * c.RHY2 + c.RHY1;
        let dvyk = muy * fz * (dfz * c.RVY2 + g_s * c.RVY3 + c.RVY1) * (a_s * c.RVY4).atan().cos();
        let svyk = dvyk * ((kappa * c.RVY6).atan() * c.RVY5).sin() * c.LVYKA;
        let fy = fy0 * g(byk, cyk, eyk, kappa + shyk) / g(byk, cyk, eyk, shyk) + svyk;
        (fx, fy)
    }

    /// `(F_x, F_y)` in N for a wheel on `side`, mirroring the file's tyre when it was
    /// measured on the other side: F_x(κ, α, γ) = F_x,file(κ, −α, −γ),
    /// F_y(κ, α, γ) = −F_y,file(κ, −α, −γ). Units as [`Self::forces_in_file_frame`].
    pub fn forces_on_side<D: Mixed<S>>(
        &self,
        side: WheelSide,
        fz: D,
        kappa: D,
        alpha: D,
        gamma: D,
    ) -> (D, D) {
        if self.mirrored(side) {
            let (fx, fy) = self.forces_in_file_frame(fz, kappa, -alpha, -gamma);
            (fx, -fy)
        } else {
            self.forces_in_file_frame(fz, kappa, alpha, gamma)
        }
    }

    /// The MF inputs of section 12 from the model's variables: (Z⁺ in N, κ, α in rad).
    /// Z⁺ = Z_s ln(1 + exp(Z/Z_s)) with Z_s = 0.01 Fz0', floored at 1e-6 Fz0';
    /// κ = −σ_x/(1 + σ_x); α = atan(σ_y/(1 + σ_x)).
    pub fn inputs<D: Scalar>(&self, z: D, sigma_x: D, sigma_y: D) -> (D, D, D) {
        let zs = 0.01 * self.fz0;
        let positive = max_re(z, 0.0);
        let soft = (-(z.abs() / zs)).exp().ln_1p() * zs;
        let fz = max_re(positive + soft, 1e-6 * self.fz0);
        let rolling = sigma_x + 1.0;
        (fz, -(sigma_x / rolling), (sigma_y / rolling).atan())
    }

    /// Whether the MF inputs of a wheel on `side` (load `z` in N before lift-off
    /// smoothing, theoretical slips, camber `gamma` in rad) lie outside the file's
    /// FZMIN–FZMAX, KPUMIN–KPUMAX, ALPMIN–ALPMAX or CAMMIN–CAMMAX, checked on Z⁺, κ,
    /// α, γ in the file's own frame (after mirroring). Missing bounds do not bound.
    pub fn tyre_outside_range(
        &self,
        side: WheelSide,
        z: f64,
        gamma: f64,
        sigma_x: f64,
        sigma_y: f64,
    ) -> bool {
        let (fz, kappa, alpha) = self.inputs(z, sigma_x, sigma_y);
        self.inputs_outside_range(side, fz, kappa, alpha, gamma)
    }

    /// Whether MF inputs (load `fz` in N, practical slip `kappa`, slip angle `alpha`
    /// and inclination `gamma` in rad) of a wheel on `side` lie outside the file's
    /// ranges, checked in the file's own frame (after mirroring).
    pub fn inputs_outside_range(
        &self,
        side: WheelSide,
        fz: f64,
        kappa: f64,
        alpha: f64,
        gamma: f64,
    ) -> bool {
        let (alpha, gamma) = if self.mirrored(side) {
            (-alpha, -gamma)
        } else {
            (alpha, gamma)
        };
        ![fz, kappa, alpha, gamma]
            .iter()
            .zip(self.ranges)
            .all(|(&x, r)| r.contains(x))
    }
}

macro_rules! dual_law {
    ($($t:ty),*) => {$(
        impl TyreLaw<$t> for MagicFormula6<$t> {
            #[inline]
            fn law<D: Mixed<$t>>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D) {
                let (fz, kappa, alpha) = self.inputs(z, sigma_x, sigma_y);
                self.forces_on_side(side, fz, kappa, alpha, gamma)
            }
        }
    )*};
}
dual_law!(FieldDual, FoldDual);

impl Tyre for MagicFormula6 {
    fn forces<D: Scalar>(&self, side: WheelSide, z: D, gamma: D, sigma_x: D, sigma_y: D) -> (D, D) {
        let (fz, kappa, alpha) = self.inputs(z, sigma_x, sigma_y);
        self.forces_on_side(side, fz, kappa, alpha, gamma)
    }

    fn outside_range(
        &self,
        side: WheelSide,
        z: f64,
        gamma: f64,
        sigma_x: f64,
        sigma_y: f64,
    ) -> bool {
        self.tyre_outside_range(side, z, gamma, sigma_x, sigma_y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::Dual64;
    use proptest::prelude::*;

    const MF61: &str = include_str!("../../../tyres/MagicFormula61_Parameters.tir");

    fn tyre(options: &MfOptions) -> MagicFormula6 {
        MagicFormula6::new(&TirFile::parse(MF61).unwrap(), options).unwrap()
    }

    fn close(got: f64, want: f64) {
        assert!(
            (got - want).abs() <= 1e-6 * want.abs(),
            "got {got}, want {want} (rel {:e})",
            (got - want).abs() / want.abs()
        );
    }

    #[test]
    fn section_12_table() {
        // (F_z, κ, α, γ, p, F_x, F_y)
        let rows: [(f64, f64, f64, f64, f64, f64, f64); 4] = [
            (6752.0, 0.05, 0.0, 0.0, 260_000.0, 7471.078083, 33.037361),
            (6752.0, 0.0, 0.05, 0.05, 260_000.0, 43.354098, -5663.850081),
            (
                6752.0,
                -0.10,
                0.10,
                0.0,
                260_000.0,
                -5046.736297,
                -4646.385678,
            ),
            (
                11467.336565736936,
                -0.003474120845512968,
                -0.1308848743268327,
                0.0,
                244_866.798_440_848_16,
                -406.9555777074839,
                10719.221444551993,
            ),
        ];
        for (fz, kappa, alpha, gamma, p, fx, fy) in rows {
            let t = tyre(&MfOptions {
                pressure: Some(p),
                alpha_star: true,
                scaling: vec![],
            });
            let (gx, gy) = t.forces_in_file_frame(fz, kappa, alpha, gamma);
            close(gx, fx);
            close(gy, fy);
        }
    }

    #[test]
    fn section_12_scaled_point() {
        let t = tyre(&MfOptions {
            pressure: Some(220_000.0),
            alpha_star: true,
            scaling: vec![("LMUX".into(), 1.1), ("lmuy".into(), 0.9)],
        });
        let (fx, fy) = t.forces_in_file_frame(4000.0, 0.0, 0.08, 0.02);
        close(fx, 10.805945);
        close(fy, -3694.246942);
    }

    #[test]
    fn bad_options_are_errors() {
        let file = TirFile::parse(MF61).unwrap();
        let with = |scaling: Vec<(String, f64)>| {
            MagicFormula6::new(
                &file,
                &MfOptions {
                    scaling,
                    ..MfOptions::default()
                },
            )
            .unwrap_err()
        };
        assert_eq!(
            with(vec![("PKY1".into(), 2.0)]),
            MfError::UnknownScaling("PKY1".into())
        );
        assert!(matches!(
            with(vec![("LMUY".into(), 0.0)]),
            MfError::NotPositive { .. }
        ));
    }

    #[test]
    fn a_right_file_on_a_left_wheel_is_mirrored() {
        let t = tyre(&MfOptions::default());
        for &(kappa, alpha, gamma) in &[(0.05, 0.03, 0.02), (-0.1, -0.08, -0.04), (0.0, 0.1, 0.0)] {
            let fz = 5000.0_f64;
            let (rx, ry) = t.forces_on_side(WheelSide::Right, fz, kappa, alpha, gamma);
            let (fx0, fy0) = t.forces_in_file_frame(fz, kappa, alpha, gamma);
            assert_eq!((rx, ry), (fx0, fy0), "own side: as in the file");
            let (lx, ly) = t.forces_on_side(WheelSide::Left, fz, kappa, alpha, gamma);
            let (mx, my) = t.forces_in_file_frame(fz, kappa, -alpha, -gamma);
            assert_eq!((lx, ly), (mx, -my));
            // The file is asymmetric, so mirroring visibly changes the force.
            assert!((ly - ry).abs() > 1.0 || (ly + ry).abs() > 1.0);
            // Mirror symmetry: left wheel at (α, γ) = −(right wheel at (−α, −γ)).
            let (ox, oy) = t.forces_on_side(WheelSide::Right, fz, kappa, -alpha, -gamma);
            assert_eq!((lx, ly), (ox, -oy));
        }
        // A file with no TYRESIDE is never mirrored.
        let text = MF61.replace("TYRESIDE                 =    'RIGHT'", "");
        let sym =
            MagicFormula6::new(&TirFile::parse(&text).unwrap(), &MfOptions::default()).unwrap();
        assert_eq!(
            sym.forces_on_side(WheelSide::Left, 5000.0, 0.0, 0.05, 0.02),
            sym.forces_on_side(WheelSide::Right, 5000.0, 0.0, 0.05, 0.02)
        );
    }

    #[test]
    fn inputs_map_theoretical_slips() {
        let t = tyre(&MfOptions::default());
        let (fz, kappa, alpha) = t.inputs(5000.0_f64, -0.05, 0.1);
        assert!((fz - 5000.0).abs() < 1e-9);
        close(kappa, 0.05 / 0.95);
        close(alpha, (0.1f64 / 0.95).atan());
        // Lifted off: the load stays positive and small.
        let (fz, ..) = t.inputs(-5000.0_f64, 0.0, 0.0);
        assert!(fz > 0.0 && fz <= 1e-3 * 6752.0);
        assert!(fz >= 1e-6 * 6752.0);
    }

    #[test]
    fn outside_range_is_checked_in_the_file_frame() {
        let t = tyre(&MfOptions::default());
        assert!(!t.tyre_outside_range(WheelSide::Right, 5000.0, 0.0, 0.0, 0.1));
        assert!(t.tyre_outside_range(WheelSide::Right, 20_000.0, 0.0, 0.0, 0.0));
        // CAMMIN −0.26, CAMMAX 0.26 in the sample: read them rather than assume.
        let file = TirFile::parse(MF61).unwrap();
        let cam_max = file.get("CAMMAX").unwrap();
        let cam_min = file.get("CAMMIN").unwrap();
        let g = cam_max + 0.01;
        assert!(t.tyre_outside_range(WheelSide::Right, 5000.0, g, 0.0, 0.0));
        // On the left wheel, γ is mirrored before it is compared.
        assert_eq!(
            t.tyre_outside_range(WheelSide::Left, 5000.0, g, 0.0, 0.0),
            -g < cam_min
        );
    }

    proptest! {
        #[test]
        fn forces_finite_with_exact_derivatives(
            z in -5_000.0f64..25_000.0,
            gamma in -0.3f64..0.3,
            sigma_x in -0.5f64..0.5,
            sigma_y in -0.8f64..0.8,
            p in 150_000.0f64..450_000.0,
            lmuy in 0.3f64..3.0,
            alpha_star in any::<bool>(),
            left in any::<bool>(),
        ) {
            let t = tyre(&MfOptions {
                pressure: Some(p),
                alpha_star,
                scaling: vec![("LMUY".into(), lmuy)],
            });
            let side = if left { WheelSide::Left } else { WheelSide::Right };
            let (fx, fy) = t.forces(side, z, gamma, sigma_x, sigma_y);
            prop_assert!(fx.is_finite() && fy.is_finite());
            // d/dσ_y by dual numbers against a central difference.
            let (dx, dy) = t.forces(
                side,
                Dual64::from(z),
                Dual64::from(gamma),
                Dual64::from(sigma_x),
                Dual64::from(sigma_y).derivative(),
            );
            prop_assert!(dx.re.is_finite() && dy.eps.is_finite() && dx.eps.is_finite());
            let h = 1e-6;
            let (xp, yp) = t.forces(side, z, gamma, sigma_x, sigma_y + h);
            let (xm, ym) = t.forces(side, z, gamma, sigma_x, sigma_y - h);
            let (cx, cy) = ((xp - xm) / (2.0 * h), (yp - ym) / (2.0 * h));
            // The sgn switches in E_x, E_y leave the slope continuous (B x − E(B x −
            // atan B x) has slope B at x = 0 whatever E), so a tight tolerance holds.
            prop_assert!((dy.eps - cy).abs() <= 1e-5 * cy.abs().max(1.0),
                "dFy/dσy {} vs {}", dy.eps, cy);
            prop_assert!((dx.eps - cx).abs() <= 1e-5 * cx.abs().max(1.0),
                "dFx/dσy {} vs {}", dx.eps, cx);
        }
    }
}
