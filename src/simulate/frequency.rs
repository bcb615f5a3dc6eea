//! The steady-state frequency response of yaw rate, lateral acceleration and β to
//! the steering-wheel angle δ_v (model.md section 17), from the linearisations of
//! section 13 with δ as input ([`crate::solve::stability::StateSpace`]).

use nalgebra::{Complex, DMatrix, DVector, SVector};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

use crate::map::{SinglePointError, Target, solve_point};
use crate::model::Vehicle;
use crate::setup::SetUp;
use crate::solve::stability::{self, StabilityError, StateSpace};

/// Which linearisation of section 13.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Linearisation {
    /// States u, v, r with the differential housing speed held (the simulation's
    /// inputs).
    #[default]
    HousingSpeed,
    /// States v, r at constant forward speed.
    ConstantSpeed,
}

/// Gain and phase of one output over the frequencies.
#[derive(Clone, Debug, Default, PartialEq, Serialize, ToSchema)]
pub struct Response {
    /// |H(j2πf)| per radian of steering-wheel angle (units of the output per rad).
    pub gain: Vec<f64>,
    /// arg H(j2πf), deg, continuous over the frequencies (0 at low frequency for a
    /// response in phase with the steer).
    pub phase_deg: Vec<f64>,
}

/// The frequency response at one operating point.
#[derive(Clone, Debug, PartialEq, Serialize, ToSchema)]
pub struct FrequencyResponse {
    /// Forward speed of the operating point, m/s.
    pub u: f64,
    /// Road-wheel steer of the operating point, deg.
    pub delta_deg: f64,
    /// The linearisation used.
    pub linearisation: Linearisation,
    /// Frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Yaw rate r per rad of δ_v, 1/s (the same number as (deg/s)/deg).
    pub yaw_rate: Response,
    /// Lateral acceleration v̇ + u r per rad of δ_v, m/s² per rad.
    pub ay: Response,
    /// β = v/u per rad of δ_v, rad/rad.
    pub beta: Response,
}

/// Why no frequency response.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FrequencyError {
    /// The operating point could not be found.
    #[error("operating point: {0}")]
    Point(#[from] SinglePointError),
    /// The linearisation is not defined there.
    #[error(transparent)]
    Singular(#[from] StabilityError),
}

/// Outputs y = C x + D δ of a state space with S states.
struct Outputs<const S: usize> {
    c: [SVector<f64, S>; 3],
    d: [f64; 3],
}

/// H(jω) = C (jω I − A)⁻¹ B + D for each output, per rad of δ (dynamic matrices:
/// a complex LU over a generic static size needs bounds nalgebra does not give
/// const generics).
fn transfer<const S: usize>(
    sys: &StateSpace<S>,
    out: &Outputs<S>,
    omega: f64,
) -> Option<[Complex<f64>; 3]> {
    let a = DMatrix::from_fn(S, S, |i, j| {
        let diagonal = if i == j { omega } else { 0.0 };
        Complex::new(-sys.a[(i, j)], diagonal)
    });
    let b = DVector::from_fn(S, |i, _| Complex::new(sys.b[i], 0.0));
    let x = a.lu().solve(&b)?;
    Some([0, 1, 2].map(|k| {
        out.c[k]
            .iter()
            .zip(x.iter())
            .fold(Complex::new(out.d[k], 0.0), |acc, (c, x)| acc + x * *c)
    }))
}

/// The frequency response of `setup` at the steady state (u in m/s, road-wheel
/// `delta_deg`, `ax_pseudo` m/s²) at `frequencies_hz`.
pub fn frequency_response(
    setup: &SetUp,
    u: f64,
    delta_deg: f64,
    ax_pseudo: f64,
    linearisation: Linearisation,
    frequencies_hz: &[f64],
    cancelled: &dyn Fn() -> bool,
) -> Result<FrequencyResponse, FrequencyError> {
    let p = solve_point(setup, u, ax_pseudo, Target::SteerDeg(delta_deg), cancelled)?;
    let vehicle = Vehicle::new(setup);
    let x = [p.v, p.r, p.omega_h, p.delta_omega, p.n_x];
    let delta = delta_deg.to_radians();
    let (v, r) = (p.v, p.r);
    // dδ/dδ_v = τ1: per radian of steering-wheel angle.
    let tau = vehicle.steering_ratio;
    let responses: Vec<[Complex<f64>; 3]> = match linearisation {
        Linearisation::HousingSpeed => {
            let sys = stability::housing_speed_system(&vehicle, u, ax_pseudo, x, delta)?;
            // x = (u, v, r): r; a_y = v̇ + u r; β = v/u.
            let row = sys.a.row(1).transpose();
            let out = Outputs {
                c: [
                    SVector::from([0.0, 0.0, 1.0]),
                    row + SVector::from([r, 0.0, u]),
                    SVector::from([-v / (u * u), 1.0 / u, 0.0]),
                ],
                d: [0.0, sys.b[1], 0.0],
            };
            responses(&sys, &out, frequencies_hz)?
        }
        Linearisation::ConstantSpeed => {
            let sys = stability::constant_speed_system(&vehicle, u, ax_pseudo, x, delta)?;
            // x = (v, r).
            let row = sys.a.row(0).transpose();
            let out = Outputs {
                c: [
                    SVector::from([0.0, 1.0]),
                    row + SVector::from([0.0, u]),
                    SVector::from([1.0 / u, 0.0]),
                ],
                d: [0.0, sys.b[0], 0.0],
            };
            responses(&sys, &out, frequencies_hz)?
        }
    };
    let response = |k: usize| {
        let mut gain = Vec::with_capacity(responses.len());
        let mut phase_deg: Vec<f64> = Vec::with_capacity(responses.len());
        for h in &responses {
            let h = h[k] * tau;
            gain.push(h.norm());
            let mut phase = h.arg().to_degrees();
            // Continuous: the branch nearest the previous frequency's.
            if let Some(&last) = phase_deg.last() {
                phase += 360.0 * ((last - phase) / 360.0).round();
            }
            phase_deg.push(phase);
        }
        Response { gain, phase_deg }
    };
    Ok(FrequencyResponse {
        u,
        delta_deg,
        linearisation,
        frequency_hz: frequencies_hz.to_vec(),
        yaw_rate: response(0),
        ay: response(1),
        beta: response(2),
    })
}

fn responses<const S: usize>(
    sys: &StateSpace<S>,
    out: &Outputs<S>,
    frequencies_hz: &[f64],
) -> Result<Vec<[Complex<f64>; 3]>, StabilityError> {
    frequencies_hz
        .iter()
        .map(|f| transfer(sys, out, std::f64::consts::TAU * f).ok_or(StabilityError::Singular))
        .collect()
}

/// `points` frequencies from `from` to `to` (Hz, both > 0), evenly spaced in log f.
pub fn log_spaced(from: f64, to: f64, points: usize) -> Vec<f64> {
    if points == 1 {
        return vec![from];
    }
    let (a, b) = (from.ln(), to.ln());
    (0..points)
        .map(|k| {
            // The ends exactly as asked.
            if k == 0 {
                from
            } else if k + 1 == points {
                to
            } else {
                (a + (b - a) * k as f64 / (points - 1) as f64).exp()
            }
        })
        .collect()
}
