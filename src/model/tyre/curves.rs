//! The characteristic curves of one tyre (issue 10, `POST /v1/tires/curves`): F_y(α)
//! and F_x(κ) at a few loads, the combined-slip envelope and the peak lateral
//! friction against load. Pure: numbers in, numbers out. Zero camber throughout,
//! forces in the tyre's own frame (ISO-W for a Magic Formula file, no mirroring).

use super::{AnyTyre, Tyre, WheelSide};

/// Samples of each swept curve (α, κ) and of the envelope.
const SAMPLES: usize = 61;
/// Loads of the μ_y(F_z) curve, from 0.2 to 2 × the nominal load.
const MU_LOADS: usize = 19;

/// F_y against α at one load.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct FyAlpha {
    /// Vertical load, N.
    pub fz: f64,
    /// Slip angle α, deg.
    pub alpha_deg: Vec<f64>,
    /// Lateral force, N (null where the model's force is not finite).
    #[schema(value_type = Vec<Option<f64>>)]
    pub fy: Vec<f64>,
}

/// F_x against κ at one load.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct FxKappa {
    /// Vertical load, N.
    pub fz: f64,
    /// Practical longitudinal slip κ (dimensionless).
    pub kappa: Vec<f64>,
    /// Longitudinal force, N (null where the model's force is not finite).
    #[schema(value_type = Vec<Option<f64>>)]
    pub fx: Vec<f64>,
}

/// The combined-slip envelope at one load: the forces along the ellipse in slip space
/// whose semi-axes are the slips of the pure-slip peaks (κ of peak F_x, α of peak
/// |F_y| at this load), a closed loop.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct Ellipse {
    /// Vertical load, N.
    pub fz: f64,
    /// Longitudinal force, N (null where the model's force is not finite).
    #[schema(value_type = Vec<Option<f64>>)]
    pub fx: Vec<f64>,
    /// Lateral force, N (null where the model's force is not finite).
    #[schema(value_type = Vec<Option<f64>>)]
    pub fy: Vec<f64>,
}

/// Peak lateral friction coefficient against load.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct MuYLoad {
    /// Vertical loads, N.
    pub fz: Vec<f64>,
    /// max over α of |F_y|/F_z (pure lateral slip, dimensionless).
    pub mu_y: Vec<f64>,
}

/// Every curve of a tyre.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
#[schema(as = TireCurves)]
pub struct Curves {
    /// F_y(α), one per load.
    pub fy_alpha: Vec<FyAlpha>,
    /// F_x(κ), one per load.
    pub fx_kappa: Vec<FxKappa>,
    /// Combined-slip envelope, one per load.
    pub ellipse: Vec<Ellipse>,
    /// μ_y against load.
    pub mu_y_load: MuYLoad,
}

/// The sweeps of the curves: α over ±`alpha_max` (rad), κ over `kappa` (min, max).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sweeps {
    /// Nominal load, N (the μ_y(F_z) curve spans 0.2–2 × this).
    pub nominal_load: f64,
    /// Largest |α|, rad.
    pub alpha_max: f64,
    /// κ range.
    pub kappa: (f64, f64),
}

impl AnyTyre {
    /// `(F_x, F_y)` in N for load `fz` (N, > 0), practical slip `kappa`, slip angle
    /// `alpha` (rad) and inclination `gamma` (rad), in the tyre's own frame: a Magic
    /// Formula file's equations as written (no mirroring, no lift-off smoothing); the
    /// section 4 tyre at the theoretical slips σ_x = −κ/(1 + κ), σ_y = tan α/(1 + κ).
    pub fn forces_at_slip(&self, fz: f64, kappa: f64, alpha: f64, gamma: f64) -> (f64, f64) {
        match self {
            Self::MagicFormula(mf) => mf.forces_in_file_frame(fz, kappa, alpha, gamma),
            Self::TheoreticalSlip(t) => {
                let sigma_x = -kappa / (1.0 + kappa);
                let sigma_y = alpha.tan() * (1.0 + sigma_x);
                t.forces(WheelSide::Left, fz, gamma, sigma_x, sigma_y)
            }
        }
    }

    /// The default sweeps: α over ±ALPMAX (±15° without), κ over KPUMIN–KPUMAX (±0.3
    /// without), the file's Fz0' or the section 4 tyre's `nominal_load`.
    pub fn default_sweeps(&self) -> Sweeps {
        match self {
            Self::MagicFormula(mf) => {
                let [_, (kmin, kmax), (amin, amax), _] = mf.input_ranges();
                let alpha_max = match (amin, amax) {
                    (Some(lo), Some(hi)) => lo.abs().max(hi.abs()),
                    (None, Some(x)) | (Some(x), None) => x.abs(),
                    (None, None) => 15f64.to_radians(),
                };
                Sweeps {
                    nominal_load: mf.nominal_load(),
                    alpha_max,
                    kappa: (kmin.unwrap_or(-0.3), kmax.unwrap_or(0.3)),
                }
            }
            Self::TheoreticalSlip(t) => Sweeps {
                nominal_load: t.nominal_load(),
                alpha_max: 15f64.to_radians(),
                kappa: (-0.3, 0.3),
            },
        }
    }
}

/// `n` evenly spaced values from `lo` to `hi`.
fn spaced(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
}

/// The curves of `tyre` at `loads` (N, each > 0) over `sweeps`.
pub fn curves(tyre: &AnyTyre, loads: &[f64], sweeps: Sweeps) -> Curves {
    let alphas: Vec<f64> = spaced(-sweeps.alpha_max, sweeps.alpha_max, SAMPLES).collect();
    let kappas: Vec<f64> = spaced(sweeps.kappa.0, sweeps.kappa.1, SAMPLES).collect();
    let fy_alpha: Vec<FyAlpha> = loads
        .iter()
        .map(|&fz| FyAlpha {
            fz,
            alpha_deg: alphas.iter().map(|a| a.to_degrees()).collect(),
            fy: alphas
                .iter()
                .map(|&a| tyre.forces_at_slip(fz, 0.0, a, 0.0).1)
                .collect(),
        })
        .collect();
    let fx_kappa: Vec<FxKappa> = loads
        .iter()
        .map(|&fz| FxKappa {
            fz,
            kappa: kappas.clone(),
            fx: kappas
                .iter()
                .map(|&k| tyre.forces_at_slip(fz, k, 0.0, 0.0).0)
                .collect(),
        })
        .collect();
    let ellipse = fy_alpha
        .iter()
        .zip(&fx_kappa)
        .map(|(lateral, longitudinal)| {
            let alpha_peak = peak_at(&alphas, &lateral.fy);
            let kappa_peak = peak_at(&kappas, &longitudinal.fx);
            let (fx, fy) = spaced(0.0, std::f64::consts::TAU, SAMPLES)
                .map(|t| {
                    let kappa = kappa_peak * t.cos();
                    let alpha = alpha_peak * t.sin();
                    tyre.forces_at_slip(lateral.fz, kappa, alpha, 0.0)
                })
                .unzip();
            Ellipse {
                fz: lateral.fz,
                fx,
                fy,
            }
        })
        .collect();
    let mu_loads: Vec<f64> = spaced(
        0.2 * sweeps.nominal_load,
        2.0 * sweeps.nominal_load,
        MU_LOADS,
    )
    .collect();
    let mu_y = mu_loads
        .iter()
        .map(|&fz| {
            alphas
                .iter()
                .map(|&a| tyre.forces_at_slip(fz, 0.0, a, 0.0).1.abs() / fz)
                .fold(0.0, f64::max)
        })
        .collect();
    Curves {
        fy_alpha,
        fx_kappa,
        ellipse,
        mu_y_load: MuYLoad { fz: mu_loads, mu_y },
    }
}

/// |x| at the largest |f| of a sampled curve.
fn peak_at(x: &[f64], f: &[f64]) -> f64 {
    x.iter()
        .zip(f)
        .fold((0.0, 0.0), |(bx, bf), (&xi, &fi)| {
            if fi.abs() > bf {
                (xi.abs(), fi.abs())
            } else {
                (bx, bf)
            }
        })
        .0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::tyre::tir::TirFile;
    use crate::model::tyre::{MagicFormula6, MfOptions};

    fn mf61() -> AnyTyre {
        let file = TirFile::parse(include_str!("../../../tyres/MagicFormula61_Parameters.tir"))
            .expect("reads");
        AnyTyre::MagicFormula(Box::new(
            MagicFormula6::new(&file, &MfOptions::default()).expect("builds"),
        ))
    }

    #[test]
    fn default_sweeps_are_the_files_ranges() {
        let sweeps = mf61().default_sweeps();
        assert_eq!(sweeps.alpha_max, 0.96);
        assert_eq!(sweeps.kappa, (-1.0, 1.0));
        assert_eq!(sweeps.nominal_load, 6752.0);
    }

    #[test]
    fn curves_are_the_tyres_forces() {
        let tyre = mf61();
        let sweeps = tyre.default_sweeps();
        let c = curves(&tyre, &[3000.0, 6752.0], sweeps);
        assert_eq!(c.fy_alpha.len(), 2);
        let lateral = &c.fy_alpha[1];
        assert_eq!(lateral.alpha_deg.len(), SAMPLES);
        assert!((lateral.alpha_deg[0] + 0.96f64.to_degrees()).abs() < 1e-12);
        for (k, &a) in lateral.alpha_deg.iter().enumerate() {
            let want = tyre.forces_at_slip(6752.0, 0.0, a.to_radians(), 0.0).1;
            assert!((lateral.fy[k] - want).abs() <= 1e-9 * want.abs().max(1.0));
        }
        // ISO-W: positive α, negative F_y.
        assert!(lateral.fy[SAMPLES - 1] < 0.0 && lateral.fy[0] > 0.0);
        let longitudinal = &c.fx_kappa[0];
        assert!(longitudinal.fx[SAMPLES - 1] > 0.0 && longitudinal.fx[0] < 0.0);
        // The envelope is closed and passes through the pure-slip peaks' region.
        let e = &c.ellipse[1];
        assert!((e.fx[0] - e.fx[SAMPLES - 1]).abs() < 1e-6 * e.fx[0].abs());
        let peak_fy = lateral.fy.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let envelope_fy = e.fy.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        assert!((envelope_fy - peak_fy).abs() < 0.05 * peak_fy);
        // μ_y(F_z) at the nominal load is the F_y(α) curve's peak over the load.
        let k = c
            .mu_y_load
            .fz
            .iter()
            .position(|&f| (f - 6752.0).abs() < 1.0);
        if let Some(k) = k {
            assert!((c.mu_y_load.mu_y[k] - peak_fy / 6752.0).abs() < 1e-9);
        }
        assert_eq!(c.mu_y_load.fz.len(), MU_LOADS);
    }

    #[test]
    fn a_section_4_tyre_has_curves_too() {
        let params: crate::setup::TyreParams = serde_json::from_value(serde_json::json!({
            "nominal_load": 3000.0, "friction": 1.6, "slip_stiffness": 9e4
        }))
        .expect("params");
        let tyre = AnyTyre::TheoreticalSlip(super::super::MagicFormulaV1::new(&params));
        let sweeps = tyre.default_sweeps();
        assert_eq!(sweeps.nominal_load, 3000.0);
        let c = curves(&tyre, &[3000.0], sweeps);
        let peak = c.fy_alpha[0].fy.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        assert!(
            (peak / 3000.0 - 1.6).abs() < 0.02,
            "μ_0 = 1.6, got {}",
            peak / 3000.0
        );
    }
}
