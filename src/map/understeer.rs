//! The MAP's linear-behaviour summary: the exact curvature gain dρ/dδ at δ = 0 at every
//! requested speed, and the characteristic or critical speed of the set-up
//! ([`crate::solve::understeer`]).

use crate::model::Vehicle;
use crate::model::tyre::Tyre;
use crate::solve::understeer::{self, SEARCH_FROM, SEARCH_TO, gain_ratio_reciprocal};
use serde::Serialize;

/// The small-steer behaviour over speed.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct UndersteerSummary {
    /// Lowest speed where the curvature gain dρ/dδ at δ = 0 has fallen to half its
    /// kinematic value 1/l (an understeering car: above it, the same steer gives less
    /// than half the curvature it gives when parking), m/s; null when it does not
    /// within `search_to`.
    pub characteristic_speed: Option<f64>,
    /// Lowest speed where that gain becomes infinite (an oversteering car: straight
    /// running is unstable above it), m/s; null when it does not within `search_to`.
    pub critical_speed: Option<f64>,
    /// The speeds searched, from and to, m/s (the model has no power limit, so a
    /// speed above the car's top speed is still the model's answer).
    pub search: [f64; 2],
    /// The wheelbase l, m (the kinematic gain is 1/l).
    pub wheelbase: f64,
    /// dρ/dδ at δ = 0 at each requested speed (exact, implicit-function theorem),
    /// 1/(m rad) of road-wheel steer; null where straight running does not solve or
    /// the gain is infinite. It is the derivative at δ = 0: with a limited-slip
    /// differential of large `sharpness` χ it holds only while χ Δω ≪ 1 (steers of
    /// hundredths of a degree for χ = 1000 s).
    pub curvature_gain: Vec<Option<f64>>,
}

impl UndersteerSummary {
    /// The summary at the requested `speeds` (m/s) and pseudo longitudinal
    /// acceleration `ax_pseudo` (m/s²).
    pub fn new<T: Tyre>(vehicle: &Vehicle<T>, speeds: &[f64], ax_pseudo: f64) -> Self {
        let found = understeer::understeer(vehicle, ax_pseudo);
        let l = vehicle.wheelbase;
        Self {
            characteristic_speed: found.characteristic_speed,
            critical_speed: found.critical_speed,
            search: [SEARCH_FROM, SEARCH_TO],
            wheelbase: l,
            curvature_gain: speeds
                .iter()
                .map(|&u| {
                    let h = gain_ratio_reciprocal(vehicle, u, ax_pseudo).ok()?;
                    let gain = 1.0 / (h * l);
                    gain.is_finite().then_some(gain)
                })
                .collect(),
        }
    }
}
