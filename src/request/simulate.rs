//! The bodies of `/v1/simulate` (a manoeuvre from a steady state, model.md section
//! 17) and `/v1/frequency-response` (the linearisations' response to the steer),
//! validated.

use serde::Deserialize;
use utoipa::ToSchema;

use super::body::{CarMembers, SetUpPatch, parse_body};
use super::map::LONGITUDINAL_ACCELERATION;
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::solve::{SPEED, STEER_DEG};
use super::validate::Report;
use super::{Range, RequestError};
use crate::setup::SetUp;
use crate::simulate::frequency::log_spaced;
use crate::simulate::{
    DEFAULT_RTOL, Linearisation, MAX_OUTPUT_POINTS, Manoeuvre, Simulation, output_points,
};

/// Simulated time, s.
pub const DURATION: Range = Range::between(0.001, 3600.0, "s");
/// Output step, s.
pub const OUTPUT_STEP: Range = Range::between(1e-4, 3600.0, "s");
/// A time within a manoeuvre, s.
pub const TIME: Range = Range::between(0.0, 3600.0, "s");
/// Duration of a ramp or a step's rise, s.
pub const RISE: Range = Range::between(0.01, 3600.0, "s");
/// Relative tolerance of the integrator.
pub const RTOL: Range = Range::between(1e-10, 1e-3, "");
/// Amplitude of a sine steer, deg.
pub const AMPLITUDE: Range = Range::between(0.0, 45.0, "deg");
/// Frequency of a sine steer or of a frequency response, Hz.
pub const FREQUENCY: Range = Range::above_to(0.0, 1000.0, "Hz");
/// Periods of a sine steer.
pub const CYCLES: Range = Range::above_to(0.0, 100_000.0, "");
/// Housing speed of a table, rad/s.
pub const OMEGA_H: Range = Range::above_to(0.0, 10_000.0, "rad/s");
/// Most rows of a manoeuvre table.
pub const MAX_TABLE_ROWS: usize = 100_000;
/// Most frequencies of a frequency response.
pub const MAX_FREQUENCIES: usize = 10_000;
/// Number of frequencies.
pub const FREQUENCY_POINTS: Range = Range::between(1.0, MAX_FREQUENCIES as f64, "");

/// Body of `POST /v1/simulate`: a car (exactly one of `setup` and `preset`, the
/// preset optionally with a `patch`), the initial steady state, a manoeuvre, the
/// duration and the output step (at most 100000 output samples).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// The initial steady state (required).
    #[schema(required = true, nullable = false)]
    pub initial: Option<InitialState>,
    /// The inputs over time (required).
    #[schema(required = true, nullable = false)]
    pub manoeuvre: Option<Manoeuvre>,
    /// Simulated time, s (required).
    #[schema(required = true, nullable = false)]
    pub duration_s: Option<f64>,
    /// Output step, s (required); the end time is always a sample.
    #[schema(required = true, nullable = false)]
    pub output_step_s: Option<f64>,
    /// Relative tolerance of the integrator's local error; default 1e-6.
    pub rtol: Option<f64>,
    /// Pseudo longitudinal acceleration a_x^p, m/s² (the slope of section 3); default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
}

/// The initial steady state: at forward speed `u` and road-wheel steer `delta_deg`
/// (default 0: straight running).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialState {
    /// Forward speed u_0, m/s.
    pub u: f64,
    /// Road-wheel steer δ_0, deg; default 0.
    pub delta_deg: Option<f64>,
}

impl Ruled for SimulateBody {
    const COMPONENT: &'static str = "SimulateBody";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "duration_s",
            range: DURATION,
            get: |b| b.duration_s,
        },
        FieldRule {
            name: "output_step_s",
            range: OUTPUT_STEP,
            get: |b| b.output_step_s,
        },
        FieldRule {
            name: "rtol",
            range: RTOL,
            get: |b| b.rtol,
        },
        FieldRule {
            name: "longitudinal_acceleration",
            range: LONGITUDINAL_ACCELERATION,
            get: |b| b.ax_pseudo,
        },
    ];
}

impl Ruled for InitialState {
    const COMPONENT: &'static str = "InitialState";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "u",
            range: SPEED,
            get: |b| Some(b.u),
        },
        FieldRule {
            name: "delta_deg",
            range: STEER_DEG,
            get: |b| b.delta_deg,
        },
    ];
}

impl Ruled for Manoeuvre {
    const COMPONENT: &'static str = "Manoeuvre";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "to_deg",
            range: STEER_DEG,
            get: |m| match m {
                Manoeuvre::RampSteer { to_deg, .. } => Some(*to_deg),
                _ => None,
            },
        },
        FieldRule {
            name: "ramp_s",
            range: RISE,
            get: |m| match m {
                Manoeuvre::RampSteer { ramp_s, .. } => Some(*ramp_s),
                _ => None,
            },
        },
        FieldRule {
            name: "delta_deg",
            range: STEER_DEG,
            get: |m| match m {
                Manoeuvre::StepSteer { delta_deg, .. } => Some(*delta_deg),
                _ => None,
            },
        },
        FieldRule {
            name: "at_s",
            range: TIME,
            get: |m| match m {
                Manoeuvre::StepSteer { at_s, .. } => Some(*at_s),
                _ => None,
            },
        },
        FieldRule {
            name: "rise_s",
            range: RISE,
            get: |m| match m {
                Manoeuvre::StepSteer { rise_s, .. } => Some(*rise_s),
                _ => None,
            },
        },
        FieldRule {
            name: "amplitude_deg",
            range: AMPLITUDE,
            get: |m| match m {
                Manoeuvre::SineSteer { amplitude_deg, .. } => Some(*amplitude_deg),
                _ => None,
            },
        },
        FieldRule {
            name: "frequency_hz",
            range: FREQUENCY,
            get: |m| match m {
                Manoeuvre::SineSteer { frequency_hz, .. } => Some(*frequency_hz),
                _ => None,
            },
        },
        FieldRule {
            name: "cycles",
            range: CYCLES,
            get: |m| match m {
                Manoeuvre::SineSteer { cycles, .. } => Some(*cycles),
                _ => None,
            },
        },
    ];
    const LISTS: &'static [ListRule<Self>] = &[
        ListRule {
            name: "t",
            min_items: 2,
            max_items: MAX_TABLE_ROWS,
            item: TIME,
            get: |m| match m {
                Manoeuvre::Table { t, .. } => Some(t),
                _ => None,
            },
        },
        ListRule {
            name: "delta_deg",
            min_items: 2,
            max_items: MAX_TABLE_ROWS,
            item: STEER_DEG,
            get: |m| match m {
                Manoeuvre::Table { delta_deg, .. } => Some(delta_deg),
                _ => None,
            },
        },
        ListRule {
            name: "omega_h",
            min_items: 2,
            max_items: MAX_TABLE_ROWS,
            item: OMEGA_H,
            get: |m| match m {
                Manoeuvre::Table { omega_h, .. } => omega_h.as_deref(),
                _ => None,
            },
        },
    ];
}

/// A validated `/v1/simulate` request.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedSimulate {
    /// The set-up.
    pub setup: SetUp,
    /// What to simulate.
    pub simulation: Simulation,
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

/// A `/v1/simulate` body read and validated, every range and consistency error
/// reported.
pub fn parse_simulate(
    body: serde_json::Value,
    saved: &SavedSetUps,
) -> Result<ValidatedSimulate, RequestError> {
    parse_body::<SimulateBody>(body)?.validate(saved)
}

/// Records the consistency errors of a manoeuvre from initial steer `delta0` (deg).
fn check_manoeuvre(m: &Manoeuvre, delta0: f64, report: &mut Report) {
    let before = report.len();
    report.rules("manoeuvre", m);
    if report.len() > before {
        return;
    }
    let steer_within = |path: &str, d: f64, report: &mut Report| {
        if !STEER_DEG.contains(d) {
            report.push(
                path,
                format!("takes the steer to {d}°, outside {}", STEER_DEG.describe()),
            );
        }
    };
    match m {
        Manoeuvre::RampSteer { .. } => {}
        Manoeuvre::StepSteer { delta_deg, .. } => {
            steer_within("manoeuvre.delta_deg", delta0 + delta_deg, report);
        }
        Manoeuvre::SineSteer { amplitude_deg, .. } => {
            steer_within("manoeuvre.amplitude_deg", delta0 + amplitude_deg, report);
            steer_within("manoeuvre.amplitude_deg", delta0 - amplitude_deg, report);
        }
        Manoeuvre::Table {
            t,
            delta_deg,
            omega_h,
        } => {
            if t[0] != 0.0 {
                report.push("manoeuvre.t[0]", format!("must be 0 (got {})", t[0]));
            }
            if let Some(k) = (1..t.len()).find(|&k| t[k] <= t[k - 1]) {
                report.push(
                    format!("manoeuvre.t[{k}]"),
                    format!(
                        "times must increase: {} does not exceed t[{}] = {}",
                        t[k],
                        k - 1,
                        t[k - 1]
                    ),
                );
            }
            if delta_deg.len() != t.len() {
                report.push(
                    "manoeuvre.delta_deg",
                    format!(
                        "must have as many items as t ({}, got {})",
                        t.len(),
                        delta_deg.len()
                    ),
                );
            } else if (delta_deg[0] - delta0).abs() > 1e-9 {
                report.push(
                    "manoeuvre.delta_deg[0]",
                    format!(
                        "a table starts at the initial steer initial.delta_deg = {delta0} (got {})",
                        delta_deg[0]
                    ),
                );
            }
            if let Some(omega) = omega_h
                && omega.len() != t.len()
            {
                report.push(
                    "manoeuvre.omega_h",
                    format!(
                        "must have as many items as t ({}, got {})",
                        t.len(),
                        omega.len()
                    ),
                );
            }
        }
    }
}

impl SimulateBody {
    /// Every range and consistency error of the body.
    pub fn validate(self, saved: &SavedSetUps) -> Result<ValidatedSimulate, RequestError> {
        let mut report = Report::default();
        report.rules("", &self);
        if let Some(initial) = &self.initial {
            report.rules("initial", initial);
        }
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        for (present, name, what) in [
            (
                self.initial.is_some(),
                "initial",
                "the initial state {u, delta_deg?}",
            ),
            (self.manoeuvre.is_some(), "manoeuvre", "the manoeuvre"),
            (self.duration_s.is_some(), "duration_s", "simulated time, s"),
            (
                self.output_step_s.is_some(),
                "output_step_s",
                "output step, s",
            ),
        ] {
            if !present {
                report.push(name, format!("missing field `{name}` ({what})"));
            }
        }
        let delta0 = self
            .initial
            .as_ref()
            .and_then(|i| i.delta_deg)
            .unwrap_or(0.0);
        if let Some(m) = &self.manoeuvre
            && STEER_DEG.contains(delta0)
        {
            check_manoeuvre(m, delta0, &mut report);
        }
        if let (Some(d), Some(s)) = (self.duration_s, self.output_step_s)
            && DURATION.contains(d)
            && OUTPUT_STEP.contains(s)
        {
            let n = output_points(d, s);
            if n > MAX_OUTPUT_POINTS {
                report.push(
                    "output_step_s",
                    format!(
                        "gives {n} output samples (duration_s/output_step_s + 1), more than \
                         {MAX_OUTPUT_POINTS}: take a larger step or a shorter duration"
                    ),
                );
            }
        }
        report.finish().map_err(RequestError::Invalid)?;
        let (Some(car), Some(initial), Some(manoeuvre), Some(duration_s), Some(output_step_s)) = (
            car,
            self.initial,
            self.manoeuvre,
            self.duration_s,
            self.output_step_s,
        ) else {
            return Err(RequestError::Internal(
                "incomplete simulate request".to_owned(),
            ));
        };
        Ok(ValidatedSimulate {
            setup: car.setup,
            simulation: Simulation {
                u0: initial.u,
                delta0_deg: delta0,
                ax_pseudo: self.ax_pseudo.unwrap_or(0.0),
                manoeuvre,
                duration_s,
                output_step_s,
                rtol: self.rtol.unwrap_or(DEFAULT_RTOL),
            },
            saved: car.saved,
        })
    }
}

/// Body of `POST /v1/frequency-response`: a car, the operating point (a steady state
/// at `u` and `delta_deg`, default straight running), log-spaced frequencies and the
/// linearisation.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct FrequencyResponseBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Forward speed of the operating point, m/s (required).
    #[schema(required = true, nullable = false)]
    pub u: Option<f64>,
    /// Road-wheel steer of the operating point, deg; default 0.
    pub delta_deg: Option<f64>,
    /// The frequencies (required).
    #[schema(required = true, nullable = false)]
    pub frequencies_hz: Option<FrequencyRange>,
    /// `housing_speed` (default: states u, v, r, the differential housing speed held)
    /// or `constant_speed` (states v, r).
    pub linearisation: Option<Linearisation>,
    /// Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
}

/// `points` frequencies from `from` to `to`, evenly spaced in log f.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct FrequencyRange {
    /// Lowest frequency, Hz.
    pub from: f64,
    /// Highest frequency, Hz (at least `from`).
    pub to: f64,
    /// Number of frequencies (1 to 10000; 1 gives `from` only).
    #[schema(value_type = u32)]
    pub points: f64,
}

impl Ruled for FrequencyResponseBody {
    const COMPONENT: &'static str = "FrequencyResponseBody";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "u",
            range: SPEED,
            get: |b| b.u,
        },
        FieldRule {
            name: "delta_deg",
            range: STEER_DEG,
            get: |b| b.delta_deg,
        },
        FieldRule {
            name: "longitudinal_acceleration",
            range: LONGITUDINAL_ACCELERATION,
            get: |b| b.ax_pseudo,
        },
    ];
}

impl Ruled for FrequencyRange {
    const COMPONENT: &'static str = "FrequencyRange";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "from",
            range: FREQUENCY,
            get: |b| Some(b.from),
        },
        FieldRule {
            name: "to",
            range: FREQUENCY,
            get: |b| Some(b.to),
        },
        FieldRule {
            name: "points",
            range: FREQUENCY_POINTS,
            get: |b| Some(b.points),
        },
    ];
}

/// A validated `/v1/frequency-response` request.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedFrequencyResponse {
    /// The set-up.
    pub setup: SetUp,
    /// Forward speed, m/s.
    pub u: f64,
    /// Road-wheel steer, deg.
    pub delta_deg: f64,
    /// Pseudo longitudinal acceleration, m/s².
    pub ax_pseudo: f64,
    /// The linearisation.
    pub linearisation: Linearisation,
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

/// A `/v1/frequency-response` body read and validated.
pub fn parse_frequency_response(
    body: serde_json::Value,
    saved: &SavedSetUps,
) -> Result<ValidatedFrequencyResponse, RequestError> {
    parse_body::<FrequencyResponseBody>(body)?.validate(saved)
}

impl FrequencyResponseBody {
    /// Every range and consistency error of the body.
    pub fn validate(self, saved: &SavedSetUps) -> Result<ValidatedFrequencyResponse, RequestError> {
        let mut report = Report::default();
        report.rules("", &self);
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        if self.u.is_none() {
            report.push("u", "missing field `u` (forward speed, m/s)");
        }
        match &self.frequencies_hz {
            None => report.push(
                "frequencies_hz",
                "missing field `frequencies_hz` ({from, to, points}, Hz)",
            ),
            Some(range) => {
                let before = report.len();
                report.rules("frequencies_hz", range);
                if range.points.fract() != 0.0 {
                    report.push(
                        "frequencies_hz.points",
                        format!("must be a whole number (got {})", range.points),
                    );
                }
                if report.len() == before && range.to < range.from {
                    report.push(
                        "frequencies_hz.to",
                        format!(
                            "must be at least from = {} Hz (got {})",
                            range.from, range.to
                        ),
                    );
                }
            }
        }
        report.finish().map_err(RequestError::Invalid)?;
        let (Some(car), Some(u), Some(range)) = (car, self.u, self.frequencies_hz) else {
            return Err(RequestError::Internal(
                "incomplete frequency-response request".to_owned(),
            ));
        };
        Ok(ValidatedFrequencyResponse {
            setup: car.setup,
            u,
            delta_deg: self.delta_deg.unwrap_or(0.0),
            ax_pseudo: self.ax_pseudo.unwrap_or(0.0),
            linearisation: self.linearisation.unwrap_or_default(),
            // A whole number from 1 to 10000 (checked above).
            frequencies_hz: log_spaced(range.from, range.to, range.points as usize),
            saved: car.saved,
        })
    }
}

/// Every variant of the manoeuvre takes only its own members (the server refuses
/// others): `additionalProperties: false` on each.
pub fn close_manoeuvre_variants(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::{AdditionalProperties, Schema};
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(Schema::OneOf(one_of))) = components.schemas.get_mut("Manoeuvre") {
        for item in &mut one_of.items {
            if let RefOr::T(Schema::Object(variant)) = item {
                variant.additional_properties =
                    Some(Box::new(AdditionalProperties::FreeForm(false)));
            }
        }
    }
}
