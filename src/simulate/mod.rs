//! Transient simulation of the full model (7.30) (model.md section 17): the index-1
//! DAE y = (u, v, r), w = (u̇, v̇, ṙ, Δω, N_X), y' = w[0..3], 0 = G(y, w, δ(t),
//! ω_h(t)), G being R1–R5 of [`Vehicle::transient`], integrated by an L-stable SDIRK
//! method with error control ([`sdirk`]) from a steady state of section 3, and the
//! steady-state frequency response of the linearisations of section 13
//! ([`frequency`]).

pub mod csv;
pub mod frequency;
pub mod manoeuvre;
pub mod sdirk;

use nalgebra::{SMatrix, SVector};
use num_dual::{DualSVec64, jacobian};
use serde::Serialize;
use utoipa::ToSchema;

use crate::map::{SinglePointError, Target, solve_point};
use crate::model::tyre::Tyre;
use crate::model::{GRAVITY, Rates, Vehicle};
use crate::setup::SetUp;
pub use frequency::{FrequencyResponse, Linearisation, frequency_response};
pub use manoeuvre::{Inputs, Manoeuvre};
use sdirk::{Counters, Dae, IntegrationError, Step, Tolerances, W, Y};

/// Most output samples of one simulation.
pub const MAX_OUTPUT_POINTS: usize = 100_000;
/// Most integration steps (accepted and rejected) of one simulation: a few seconds
/// of work, bounding a request such as a 970 Hz sine over 780 s (schemathesis'
/// case), which ends as 422 `no_solution` ("more than 200000 steps").
pub const MAX_STEPS: usize = 200_000;
/// Values per output sample of an answer: the series' 27 columns and the
/// trajectory's 3.
pub const COLUMNS: u64 = 30;
/// Default relative tolerance of the local error.
pub const DEFAULT_RTOL: f64 = 1e-6;

/// What to simulate (validated: see `request::simulate`).
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    /// Initial forward speed u_0, m/s.
    pub u0: f64,
    /// Initial road-wheel steer δ_0, deg (0: straight running).
    pub delta0_deg: f64,
    /// Pseudo longitudinal acceleration a_x^p, m/s² (the slope of section 3).
    pub ax_pseudo: f64,
    /// The inputs over time.
    pub manoeuvre: Manoeuvre,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Output step, s (the end time is always an output sample).
    pub output_step_s: f64,
    /// Relative tolerance of the local error.
    pub rtol: f64,
}

/// Why a simulation gave no answer.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimulationError {
    /// The initial steady state could not be found.
    #[error("initial state: {0}")]
    Initial(#[from] SinglePointError),
    /// The integration stopped (the car left the model's domain, say).
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// Time histories at the output samples (model.md sections 7 and 17), one array
/// per field.
#[derive(Clone, Debug, Default, PartialEq, Serialize, ToSchema)]
pub struct Series {
    /// Time, s.
    pub t: Vec<f64>,
    /// Road-wheel steer δ (the input), deg.
    pub delta_deg: Vec<f64>,
    /// Steering-wheel angle δ_v = δ/τ1, deg.
    pub steering_wheel_deg: Vec<f64>,
    /// Differential housing speed ω_h (the input), rad/s.
    pub omega_h: Vec<f64>,
    /// Forward speed u, m/s.
    pub u: Vec<f64>,
    /// Lateral speed of G v, m/s.
    pub v: Vec<f64>,
    /// Yaw rate r, rad/s.
    pub r: Vec<f64>,
    /// Curvature r/u, 1/m.
    pub rho: Vec<f64>,
    /// u/r, m; null at r = 0.
    pub radius: Vec<Option<f64>>,
    /// degrees(v/u), deg.
    pub beta_deg: Vec<f64>,
    /// Lateral acceleration of G as an accelerometer measures it, v̇ + u r, m/s².
    pub ay: Vec<f64>,
    /// Longitudinal acceleration u̇ − v r + a_x^p, m/s².
    pub ax: Vec<f64>,
    /// u̇, m/s².
    pub u_dot: Vec<f64>,
    /// v̇, m/s².
    pub v_dot: Vec<f64>,
    /// ṙ, rad/s².
    pub r_dot: Vec<f64>,
    /// lρ (dimensionless).
    pub l_over_r: Vec<f64>,
    /// degrees(δ − lρ), deg.
    pub handling_deg: Vec<f64>,
    /// Half the right–left rear wheel speed difference Δω, rad/s.
    pub delta_omega: Vec<f64>,
    /// Yaw moment of the longitudinal force components N_X, N m.
    pub n_x: Vec<f64>,
    /// Yaw moment of the differential t2/2 (F_x22 − F_x21), N m.
    pub n_d: Vec<f64>,
    /// Yaw moment of the front lateral forces t1/2 (F_y11 sin δ11 − F_y12 sin δ12), N m.
    pub n_f: Vec<f64>,
    /// Front apparent slip degrees(δ − (v + r a1)/u), deg.
    pub alpha1_deg: Vec<f64>,
    /// Rear apparent slip degrees(−(v − r a2)/u), deg.
    pub alpha2_deg: Vec<f64>,
    /// Rear drive force F_x21 + F_x22, N.
    pub drive_force: Vec<f64>,
    /// Some wheel load Z_ij < 0.
    pub wheel_lift: Vec<bool>,
    /// Some wheel's tyre is used outside its file's ranges (model.md section 12).
    pub tire_outside_range: Vec<bool>,
    /// Largest scaled residual of R1–R5 at the sample (dimensionless).
    pub residual: Vec<f64>,
}

/// The path of G from ψ = X = Y = 0, by the trapezoidal rule on the output samples
/// (model.md section 10).
#[derive(Clone, Debug, Default, PartialEq, Serialize, ToSchema)]
pub struct Trajectory {
    /// X, m (the initial heading).
    pub x: Vec<f64>,
    /// Y, m (to the left).
    pub y: Vec<f64>,
    /// Heading ψ, deg.
    pub psi_deg: Vec<f64>,
}

/// How the integration went.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, ToSchema)]
pub struct SimulationStats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (error too large, or a stage's Newton did not converge).
    pub rejected_steps: usize,
    /// Newton iterations (stages, initial state and output samples).
    pub newton_iterations: usize,
    /// Wall-clock time of the simulation, ms.
    pub time_ms: f64,
}

/// The answer of a simulation.
#[derive(Clone, Debug, PartialEq, Serialize, ToSchema)]
pub struct SimulationResult {
    /// Time histories at the output samples.
    pub series: Series,
    /// The path of G.
    pub trajectory: Trajectory,
    /// Integration statistics.
    pub stats: SimulationStats,
}

/// The DAE of one simulation: the vehicle's transient residual at the inputs of time t.
struct VehicleDae<'a, T: Tyre> {
    vehicle: &'a Vehicle<T>,
    ax_pseudo: f64,
    inputs: &'a Inputs,
    w_scale: W,
}

impl<T: Tyre> Dae for VehicleDae<'_, T> {
    fn residual(&self, t: f64, y: &Y, w: &W) -> W {
        let (delta, omega_h) = self.inputs.at(t);
        W::from(self.vehicle.scaled_transient(
            y[0],
            self.ax_pseudo,
            [y[1], y[2], omega_h, w[3], w[4]],
            delta,
            Rates {
                u_dot: w[0],
                v_dot: w[1],
                r_dot: w[2],
            },
        ))
    }

    fn jacobian(&self, t: f64, y: &Y, w: &W) -> (SMatrix<f64, 5, 3>, SMatrix<f64, 5, 5>) {
        let (delta, omega_h) = self.inputs.at(t);
        let z = SVector::<f64, 8>::from([y[0], y[1], y[2], w[0], w[1], w[2], w[3], w[4]]);
        let (_, jac) = jacobian(
            |z: SVector<DualSVec64<8>, 8>| {
                SVector::from(self.vehicle.scaled_transient(
                    z[0],
                    self.ax_pseudo,
                    [z[1], z[2], omega_h.into(), z[6], z[7]],
                    delta.into(),
                    Rates {
                        u_dot: z[3],
                        v_dot: z[4],
                        r_dot: z[5],
                    },
                ))
            },
            &z,
        );
        (
            jac.fixed_columns::<3>(0).into_owned(),
            jac.fixed_columns::<5>(3).into_owned(),
        )
    }

    fn w_scale(&self) -> W {
        self.w_scale
    }
}

/// One output sample: time, inputs and unknowns.
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    delta: f64,
    omega_h: f64,
    y: Y,
    w: W,
}

/// Runs `simulation` of `setup` from the steady state at (u_0, δ_0). `cancelled` is
/// polled once per step.
pub fn simulate(
    setup: &SetUp,
    simulation: &Simulation,
    cancelled: &dyn Fn() -> bool,
) -> Result<SimulationResult, SimulationError> {
    let start = std::time::Instant::now();
    let s = simulation;
    let initial = solve_point(
        setup,
        s.u0,
        s.ax_pseudo,
        Target::SteerDeg(s.delta0_deg),
        cancelled,
    )?;
    let vehicle = Vehicle::new(setup);
    let inputs = s.manoeuvre.inputs(s.delta0_deg, initial.omega_h);
    let l = vehicle.wheelbase;
    let dae = VehicleDae {
        vehicle: &vehicle,
        ax_pseudo: s.ax_pseudo,
        inputs: &inputs,
        w_scale: W::from([
            GRAVITY,
            GRAVITY,
            GRAVITY / l,
            s.u0 / vehicle.rolling_radius,
            vehicle.weight() * l,
        ]),
    };
    let y0 = Y::from([s.u0, initial.v, initial.r]);
    let guess = W::from([0.0, 0.0, 0.0, initial.delta_omega, initial.n_x]);
    // The inputs at t = 0 are the steady state's unless a table starts ω_h elsewhere:
    // the accelerations are solved for either way.
    let (w0, k0) =
        sdirk::consistent(&dae, 0.0, &y0, guess).ok_or(IntegrationError::Algebraic { t: 0.0 })?;
    let tol = Tolerances {
        rtol: s.rtol,
        // Absolute floors: 1e-2 u_0 for v (β of 0.01 rad), 1e-2 u_0/l for r.
        atol: [
            s.rtol * s.u0,
            s.rtol * 1e-2 * s.u0,
            s.rtol * 1e-2 * s.u0 / l,
        ],
        max_step: s.duration_s,
    };
    let times = output_times(s.duration_s, s.output_step_s);
    let mut samples = Vec::with_capacity(times.len());
    let sample = |t: f64, y: Y, w: W| {
        let (delta, omega_h) = inputs.at(t);
        Sample {
            t,
            delta,
            omega_h,
            y,
            w,
        }
    };
    samples.push(sample(0.0, y0, w0));
    let mut next = 1;
    let on_step = |step: &Step, counters: &mut Counters| {
        while next < times.len() && times[next] <= step.t[1] {
            let t = times[next];
            let y = if t == step.t[1] {
                step.y[1]
            } else {
                step.interpolate(t)
            };
            let (w, k) = sdirk::output_w(&dae, step, t, &y)
                .or_else(|| sdirk::consistent(&dae, t, &y, step.w[1]))
                .ok_or(IntegrationError::Algebraic { t })?;
            counters.newton_iterations += k;
            samples.push(sample(t, y, w));
            next += 1;
        }
        Ok(())
    };
    let counters = sdirk::integrate(
        &dae,
        0.0,
        y0,
        w0,
        s.duration_s,
        &inputs.breakpoints,
        &tol,
        MAX_STEPS,
        cancelled,
        on_step,
    )?;
    let series = series(&vehicle, s.ax_pseudo, &samples);
    let trajectory = trajectory(&series);
    Ok(SimulationResult {
        series,
        trajectory,
        stats: SimulationStats {
            steps: counters.steps,
            rejected_steps: counters.rejected_steps,
            newton_iterations: counters.newton_iterations + k0,
            time_ms: start.elapsed().as_secs_f64() * 1e3,
        },
    })
}

/// Output times 0, Δt, 2Δt, … and `duration` exactly (a multiple of Δt within 1e-9
/// Δt of the end is the end).
pub fn output_times(duration: f64, step: f64) -> Vec<f64> {
    let n = output_points(duration, step);
    let mut times: Vec<f64> = (0..n - 1).map(|k| k as f64 * step).collect();
    times.push(duration);
    times
}

/// The number of output samples of `duration` at `step` (s), the end included.
pub fn output_points(duration: f64, step: f64) -> usize {
    let intervals = duration / step;
    let whole = intervals.floor();
    // Samples 0 … whole·Δt, and the end unless it is (nearly) the last multiple.
    let n = whole as usize + 1;
    if intervals - whole <= 1e-9 { n } else { n + 1 }
}

/// The section 7 fields at each sample.
fn series<T: Tyre>(vehicle: &Vehicle<T>, ax_pseudo: f64, samples: &[Sample]) -> Series {
    let mut s = Series::default();
    let [t1, t2] = vehicle.track;
    let l = vehicle.wheelbase;
    let rs = vehicle.residual_scale();
    for p in samples {
        let [u, v, r] = [p.y[0], p.y[1], p.y[2]];
        let [u_dot, v_dot, r_dot, delta_omega, n_x] = [p.w[0], p.w[1], p.w[2], p.w[3], p.w[4]];
        let eq = vehicle.transient(
            u,
            ax_pseudo,
            [v, r, p.omega_h, delta_omega, n_x],
            p.delta,
            Rates {
                u_dot,
                v_dot,
                r_dot,
            },
        );
        let w = eq.wheels;
        let rho = r / u;
        s.t.push(p.t);
        s.delta_deg.push(p.delta.to_degrees());
        s.steering_wheel_deg
            .push((p.delta / vehicle.steering_ratio).to_degrees());
        s.omega_h.push(p.omega_h);
        s.u.push(u);
        s.v.push(v);
        s.r.push(r);
        s.rho.push(rho);
        s.radius.push((r != 0.0).then(|| u / r));
        s.beta_deg.push((v / u).to_degrees());
        s.ay.push(v_dot + u * r);
        s.ax.push(eq.ax);
        s.u_dot.push(u_dot);
        s.v_dot.push(v_dot);
        s.r_dot.push(r_dot);
        s.l_over_r.push(l * rho);
        s.handling_deg.push((p.delta - l * rho).to_degrees());
        s.delta_omega.push(delta_omega);
        s.n_x.push(n_x);
        s.n_d.push(t2 / 2.0 * (w[3].fx - w[2].fx));
        s.n_f
            .push(t1 / 2.0 * (w[0].fy * w[0].delta.sin() - w[1].fy * w[1].delta.sin()));
        s.alpha1_deg
            .push((p.delta - (v + r * vehicle.a1) / u).to_degrees());
        s.alpha2_deg.push((-(v - r * vehicle.a2) / u).to_degrees());
        s.drive_force.push(w[2].fx + w[3].fx);
        s.wheel_lift.push(w.iter().any(|w| w.z < 0.0));
        s.tire_outside_range.push(vehicle.tyre_outside_range(&w));
        s.residual.push(
            (0..5)
                .map(|k| (eq.residual[k] / rs[k]).abs())
                .fold(0.0, f64::max),
        );
    }
    s
}

/// ψ, X, Y by the trapezoidal rule on the samples (model.md section 10).
fn trajectory(s: &Series) -> Trajectory {
    let (psi, x, y) = crate::analysis::kinematics::path(&s.t, &s.u, &s.v, &s.r);
    Trajectory {
        x,
        y,
        psi_deg: psi.into_iter().map(f64::to_degrees).collect(),
    }
}

#[cfg(test)]
mod tests;
