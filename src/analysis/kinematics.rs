//! Kinematics of telemetry: the "mathematical channels" of model.md section 10,
//! computed from measured samples of one car.
//!
//! Input per sample: time t (s), forward speed u (m/s), vehicle slip angle β̂ (deg),
//! yaw rate r (rad/s), accelerations a_x, a_y of G in the vehicle frame (m/s²),
//! optionally the front steer δ (deg) and the yaw acceleration ṙ (rad/s²). Output, per
//! sample: v = u tan β̂, β = v/u, the velocity centre C (S, R), V, a_t, a_n, the path
//! radius R_G, ṙ (given or estimated), the acceleration centre K, the acceleration of
//! C, x_N and the trajectory (ψ, X, Y).
//!
//! - [`channels`]: validate the samples and compute every channel.
//! - [`parse_csv`] / [`to_csv`]: samples in, channels out, as CSV text.
//!
//! No channel is ever NaN or ±∞: a value that is undefined at a sample (S and R at
//! r = 0, R_G at a_n = 0, ...) is `None`.

mod csv_io;
mod point;
mod r_dot;
mod trajectory;
mod validate;

use serde::{Deserialize, Serialize};

pub use csv_io::{parse_csv, to_csv};
pub use trajectory::path;

/// Measured samples, one equal-length column per quantity, in time order.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Samples {
    /// Time t, s, strictly increasing.
    pub t: Vec<f64>,
    /// Forward speed u of G, m/s.
    pub u: Vec<f64>,
    /// Measured vehicle slip angle β̂ at G, deg, within (−90°, 90°).
    pub beta_hat_deg: Vec<f64>,
    /// Yaw rate r, rad/s (positive counter-clockwise seen from above).
    pub r: Vec<f64>,
    /// Longitudinal acceleration a_x of G in the vehicle frame, m/s².
    pub ax: Vec<f64>,
    /// Lateral acceleration a_y of G in the vehicle frame, m/s².
    pub ay: Vec<f64>,
    /// Front wheel steer δ_1, deg (optional; validated, not used by any channel).
    #[serde(default)]
    pub delta_deg: Option<Vec<f64>>,
    /// Measured yaw acceleration ṙ, rad/s² (optional; estimated from r(t) if absent).
    #[serde(default)]
    pub r_dot: Option<Vec<f64>>,
}

impl Samples {
    /// Every present column with its name, required ones first.
    fn columns(&self) -> Vec<(&'static str, &[f64])> {
        let mut columns = vec![
            ("t", self.t.as_slice()),
            ("u", &self.u),
            ("beta_hat_deg", &self.beta_hat_deg),
            ("r", &self.r),
            ("ax", &self.ax),
            ("ay", &self.ay),
        ];
        if let Some(delta) = &self.delta_deg {
            columns.push(("delta_deg", delta));
        }
        if let Some(r_dot) = &self.r_dot {
            columns.push(("r_dot", r_dot));
        }
        columns
    }
}

/// Options of [`channels`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct KinematicsOptions {
    /// Car mass m, kg, for x_N (optional; > 0).
    #[serde(default)]
    pub mass: Option<f64>,
    /// Yaw moment of inertia J_z, kg m², for x_N (optional; > 0).
    #[serde(default)]
    pub yaw_inertia: Option<f64>,
    /// Width of the window of the local quadratic fit that estimates ṙ, s (> 0,
    /// default 0.1).
    #[serde(default = "default_r_dot_window_s")]
    pub r_dot_window_s: f64,
}

fn default_r_dot_window_s() -> f64 {
    0.1
}

impl Default for KinematicsOptions {
    fn default() -> Self {
        Self {
            mass: None,
            yaw_inertia: None,
            r_dot_window_s: default_r_dot_window_s(),
        }
    }
}

/// The mathematical channels, one column per quantity, one entry per sample; `None`
/// where the quantity is undefined at that sample.
#[derive(Clone, Debug, Default, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Channels {
    /// Time t, s (passed through).
    pub t: Vec<f64>,
    /// Lateral velocity of G, v = u tan β̂, m/s.
    pub v: Vec<Option<f64>>,
    /// β = v/u expressed in degrees (β · 180/π), deg; `None` at u = 0.
    pub beta_deg: Vec<Option<f64>>,
    /// S = −v/r, x of the velocity centre C in the vehicle frame, m; `None` at r = 0.
    pub velocity_center_x: Vec<Option<f64>>,
    /// R = u/r, y of the velocity centre C in the vehicle frame, m; `None` at r = 0.
    pub velocity_center_y: Vec<Option<f64>>,
    /// V = √(u² + v²), speed of G, m/s.
    pub speed: Vec<Option<f64>>,
    /// Tangential acceleration a_t = (u a_x + v a_y)/V, m/s²; `None` at V = 0.
    pub a_t: Vec<Option<f64>>,
    /// Centripetal acceleration a_n = (u a_y − v a_x)/V, m/s²; `None` at V = 0.
    pub a_n: Vec<Option<f64>>,
    /// Radius of curvature of G's path R_G = V²/a_n, m; `None` at a_n = 0.
    pub path_radius: Vec<Option<f64>>,
    /// Yaw acceleration ṙ, rad/s² (given, or estimated; `None` only when estimated from
    /// a single sample).
    pub r_dot: Vec<Option<f64>>,
    /// Whether `r_dot` was estimated from r(t) rather than given.
    pub r_dot_estimated: Vec<bool>,
    /// x_K = (r² a_x − ṙ a_y)/(r⁴ + ṙ²), x of the acceleration centre K, m; `None` at
    /// r⁴ + ṙ² = 0.
    pub accel_center_x: Vec<Option<f64>>,
    /// y_K = (r² a_y + ṙ a_x)/(r⁴ + ṙ²), y of the acceleration centre K, m; `None` at
    /// r⁴ + ṙ² = 0.
    pub accel_center_y: Vec<Option<f64>>,
    /// a_Cx = a_x − ṙ R − r² S, x acceleration of the velocity centre C, m/s²; `None`
    /// at r = 0.
    pub a_c_x: Vec<Option<f64>>,
    /// a_Cy = a_y + ṙ S − r² R, y acceleration of the velocity centre C, m/s²; `None`
    /// at r = 0.
    pub a_c_y: Vec<Option<f64>>,
    /// x_N = J_z ṙ/(m a_y), distance of the lateral force ahead of G, m; `None` at
    /// a_y = 0 and everywhere unless both mass and yaw inertia are given.
    pub x_n: Vec<Option<f64>>,
    /// Yaw angle ψ = ∫ r dt from ψ = 0 at the first sample, deg.
    pub psi_deg: Vec<Option<f64>>,
    /// X of G in the earth frame, ∫ (u cos ψ − v sin ψ) dt from 0, m.
    pub x: Vec<Option<f64>>,
    /// Y of G in the earth frame, ∫ (u sin ψ + v cos ψ) dt from 0, m.
    pub y: Vec<Option<f64>>,
}

impl Channels {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// What is wrong with samples, options or CSV text. Sample indices are 0-based (a CSV
/// data row is the index + 1); CSV rows are 1-based data rows (the header is row 0).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum KinematicsError {
    /// No sample at all.
    #[error("no samples: at least one is needed")]
    NoSamples,
    /// A column's length differs from that of `t`.
    #[error(
        "column `{column}` has {len} values but `t` has {expected}: sample index {index} \
         is missing from one of them"
    )]
    LengthMismatch {
        /// The column.
        column: &'static str,
        /// Its length.
        len: usize,
        /// The length of `t`.
        expected: usize,
        /// The first sample index that only one of the two has.
        index: usize,
    },
    /// A NaN or infinite value.
    #[error(
        "column `{column}` at sample index {index} (CSV data row {}) is not a finite number",
        .index + 1
    )]
    NonFinite {
        /// The column.
        column: &'static str,
        /// 0-based sample index.
        index: usize,
    },
    /// A time equal to the one before.
    #[error(
        "column `t` at sample index {index} (CSV data row {}) repeats the time {t} s of \
         the sample before: times must be strictly increasing", .index + 1
    )]
    DuplicateTime {
        /// 0-based sample index.
        index: usize,
        /// The repeated time, s.
        t: f64,
    },
    /// A time earlier than the one before.
    #[error(
        "column `t` at sample index {index} (CSV data row {}): {t} s comes before \
         {previous} s of the sample before: times must be strictly increasing", .index + 1
    )]
    UnsortedTime {
        /// 0-based sample index.
        index: usize,
        /// The time, s.
        t: f64,
        /// The time of the sample before, s.
        previous: f64,
    },
    /// |β̂| ≥ 90°, where v = u tan β̂ is undefined.
    #[error(
        "column `beta_hat_deg` at sample index {index} (CSV data row {}): {value}° is \
         not within (−90°, 90°)", .index + 1
    )]
    SlipAngleOutOfRange {
        /// 0-based sample index.
        index: usize,
        /// The slip angle, deg.
        value: f64,
    },
    /// An option that must be a positive finite number is not.
    #[error("option `{option}` must be a positive finite number, got {value}")]
    InvalidOption {
        /// The option's name.
        option: &'static str,
        /// Its value.
        value: f64,
    },
    /// A required CSV column is absent from the header.
    #[error("CSV header has no column `{column}`")]
    MissingColumn {
        /// The column.
        column: &'static str,
    },
    /// A CSV header names a known column twice.
    #[error("CSV header names column `{column}` more than once")]
    DuplicateColumn {
        /// The column.
        column: &'static str,
    },
    /// A CSV cell of a known column that is not a finite number.
    #[error("column `{column}` at CSV data row {row}: `{cell}` is not a finite number")]
    BadCell {
        /// The column.
        column: &'static str,
        /// 1-based data row.
        row: usize,
        /// The cell's text (trimmed).
        cell: String,
    },
    /// CSV text that is not well formed (for instance a row with another number of
    /// fields than the header).
    #[error(
        "malformed CSV{}: {message}",
        .line.map(|l| format!(" at line {l}")).unwrap_or_default()
    )]
    Csv {
        /// 1-based line of the text, header included, when known.
        line: Option<u64>,
        /// What the CSV reader reported.
        message: String,
    },
}

/// Computes every channel of model.md section 10 from `samples`.
///
/// ṙ is taken from `samples.r_dot` when given, otherwise estimated by a local quadratic
/// least-squares fit of r(t) over `options.r_dot_window_s` (see [`Channels::r_dot`]).
/// x_N is computed only when both `options.mass` and `options.yaw_inertia` are given.
pub fn channels(
    samples: &Samples,
    options: &KinematicsOptions,
) -> Result<Channels, KinematicsError> {
    validate::check(samples, options)?;
    let (r_dot, r_dot_estimated) = match &samples.r_dot {
        Some(given) => (
            given.iter().copied().map(Some).collect(),
            vec![false; given.len()],
        ),
        None => (
            r_dot::estimate(&samples.t, &samples.r, options.r_dot_window_s),
            vec![true; samples.t.len()],
        ),
    };
    // J_z/m, m², when both are given.
    let inertia_per_mass = options.yaw_inertia.zip(options.mass).map(|(j, m)| j / m);
    let mut out = Channels {
        t: samples.t.clone(),
        r_dot_estimated,
        ..Channels::default()
    };
    for (k, &r_dot_k) in r_dot.iter().enumerate() {
        let measured = point::Measured::of(samples, k);
        point::Point::of(&measured, r_dot_k, inertia_per_mass).push_to(&mut out);
    }
    out.r_dot = r_dot;
    let path = trajectory::integrate(samples);
    out.psi_deg = path.psi_deg;
    out.x = path.x;
    out.y = path.y;
    Ok(out)
}

/// `Some(x)` if `x` is finite.
fn finite(x: f64) -> Option<f64> {
    // `+ 0.0` turns −0 (S = −v/r at v = 0) into 0, which reads better in a channel.
    x.is_finite().then_some(x + 0.0)
}

/// `numerator/denominator`, `None` at a zero denominator or a non-finite result.
fn ratio(numerator: f64, denominator: f64) -> Option<f64> {
    if denominator == 0.0 {
        None
    } else {
        finite(numerator / denominator)
    }
}

#[cfg(test)]
mod tests;
