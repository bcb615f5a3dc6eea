//! The manoeuvres of model.md section 17: the road-wheel steer δ(t) and the
//! differential housing speed ω_h(t) over time.

use serde::Deserialize;
use utoipa::ToSchema;

/// A manoeuvre: steer angles are road-wheel δ in degrees; ω_h is held at the initial
/// steady state's unless a `table` gives it.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Manoeuvre {
    /// δ from the initial δ to `to_deg` linearly over `ramp_s`, then held.
    RampSteer {
        /// Final road-wheel steer, deg.
        to_deg: f64,
        /// Duration of the ramp, s.
        ramp_s: f64,
    },
    /// δ raised by `delta_deg` (added to the initial δ) linearly from `at_s` over
    /// `rise_s`, then held.
    StepSteer {
        /// The step, deg (added to the initial δ).
        delta_deg: f64,
        /// Start of the rise, s.
        at_s: f64,
        /// Duration of the rise, s (at least 0.01).
        rise_s: f64,
    },
    /// δ = δ_0 + A sin(2π f t) for `cycles` periods, then δ_0.
    SineSteer {
        /// Amplitude A, deg.
        amplitude_deg: f64,
        /// Frequency f, Hz.
        frequency_hz: f64,
        /// Number of periods.
        cycles: f64,
    },
    /// Piecewise linear δ (absolute, starting at the initial δ) and optionally ω_h
    /// over strictly increasing times from 0; the last values are held after the
    /// last time.
    Table {
        /// Times, s (strictly increasing, the first 0).
        t: Vec<f64>,
        /// Road-wheel steer at each time, deg (the first equal to the initial δ).
        delta_deg: Vec<f64>,
        /// Housing speed at each time, rad/s (absent: held at the initial
        /// steady state's).
        #[serde(default)]
        omega_h: Option<Vec<f64>>,
    },
}

/// One input over time.
#[derive(Clone, Debug, PartialEq)]
enum Profile {
    /// Linear from `from` at `t0` to `to` at `t1`, constant outside.
    Ramp {
        from: f64,
        to: f64,
        t0: f64,
        t1: f64,
    },
    /// `base + amplitude sin(omega t)` until `end`, then `base`.
    Sine {
        base: f64,
        amplitude: f64,
        omega: f64,
        end: f64,
    },
    /// Piecewise linear through (t, value), constant outside.
    Table { t: Vec<f64>, values: Vec<f64> },
}

impl Profile {
    fn constant(value: f64) -> Self {
        Self::Ramp {
            from: value,
            to: value,
            t0: 0.0,
            t1: 1.0,
        }
    }

    fn at(&self, time: f64) -> f64 {
        match self {
            Self::Ramp { from, to, t0, t1 } => {
                let s = ((time - t0) / (t1 - t0)).clamp(0.0, 1.0);
                from + (to - from) * s
            }
            Self::Sine {
                base,
                amplitude,
                omega,
                end,
            } => {
                if time < *end {
                    base + amplitude * (omega * time).sin()
                } else {
                    *base
                }
            }
            Self::Table { t, values } => {
                let k = t.partition_point(|&x| x <= time);
                if k == 0 {
                    values[0]
                } else if k == t.len() {
                    values[k - 1]
                } else {
                    let s = (time - t[k - 1]) / (t[k] - t[k - 1]);
                    values[k - 1] + (values[k] - values[k - 1]) * s
                }
            }
        }
    }
}

/// The inputs of a simulation over time, with the times where they have a kink.
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    delta: Profile,
    omega_h: Profile,
    /// Times where an input's slope jumps, s (increasing).
    pub breakpoints: Vec<f64>,
}

impl Inputs {
    /// (δ in rad, ω_h in rad/s) at time `t` (s).
    pub fn at(&self, t: f64) -> (f64, f64) {
        (self.delta.at(t), self.omega_h.at(t))
    }
}

impl Manoeuvre {
    /// The inputs from the initial road-wheel steer `delta0_deg` (deg) and housing
    /// speed `omega_h0` (rad/s). The manoeuvre is assumed validated.
    pub fn inputs(&self, delta0_deg: f64, omega_h0: f64) -> Inputs {
        let d0 = delta0_deg.to_radians();
        let mut omega_h = Profile::constant(omega_h0);
        let (delta, mut breakpoints) = match self {
            Self::RampSteer { to_deg, ramp_s } => (
                Profile::Ramp {
                    from: d0,
                    to: to_deg.to_radians(),
                    t0: 0.0,
                    t1: *ramp_s,
                },
                vec![*ramp_s],
            ),
            Self::StepSteer {
                delta_deg,
                at_s,
                rise_s,
            } => (
                Profile::Ramp {
                    from: d0,
                    to: d0 + delta_deg.to_radians(),
                    t0: *at_s,
                    t1: at_s + rise_s,
                },
                vec![*at_s, at_s + rise_s],
            ),
            Self::SineSteer {
                amplitude_deg,
                frequency_hz,
                cycles,
            } => {
                let end = cycles / frequency_hz;
                (
                    Profile::Sine {
                        base: d0,
                        amplitude: amplitude_deg.to_radians(),
                        omega: std::f64::consts::TAU * frequency_hz,
                        end,
                    },
                    vec![end],
                )
            }
            Self::Table {
                t,
                delta_deg,
                omega_h: omega,
            } => {
                if let Some(omega) = omega {
                    omega_h = Profile::Table {
                        t: t.clone(),
                        values: omega.clone(),
                    };
                }
                (
                    Profile::Table {
                        t: t.clone(),
                        values: delta_deg.iter().map(|d| d.to_radians()).collect(),
                    },
                    t.clone(),
                )
            }
        };
        breakpoints.retain(|&b| b > 0.0);
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
        Inputs {
            delta,
            omega_h,
            breakpoints,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profiles_follow_their_definitions() {
        let ramp = Manoeuvre::RampSteer {
            to_deg: 2.0,
            ramp_s: 20.0,
        }
        .inputs(0.0, 100.0);
        assert_eq!(ramp.at(10.0), (1.0_f64.to_radians(), 100.0));
        assert_eq!(ramp.at(30.0).0, 2.0_f64.to_radians());
        assert_eq!(ramp.breakpoints, vec![20.0]);
        let step = Manoeuvre::StepSteer {
            delta_deg: 1.0,
            at_s: 1.0,
            rise_s: 0.5,
        }
        .inputs(0.5, 1.0);
        assert_eq!(step.at(0.9).0, 0.5_f64.to_radians());
        assert!((step.at(1.25).0 - 1.0_f64.to_radians()).abs() < 1e-15);
        assert_eq!(step.at(2.0).0, 1.5_f64.to_radians());
        let sine = Manoeuvre::SineSteer {
            amplitude_deg: 1.0,
            frequency_hz: 2.0,
            cycles: 1.5,
        }
        .inputs(0.0, 1.0);
        assert!((sine.at(0.125).0 - 1.0_f64.to_radians()).abs() < 1e-15);
        assert_eq!(sine.at(0.8).0, 0.0);
        assert_eq!(sine.breakpoints, vec![0.75]);
        let table = Manoeuvre::Table {
            t: vec![0.0, 1.0, 3.0],
            delta_deg: vec![0.0, 1.0, 1.0],
            omega_h: Some(vec![100.0, 100.0, 110.0]),
        }
        .inputs(0.0, 50.0);
        assert!((table.at(0.5).0 - 0.5_f64.to_radians()).abs() < 1e-15);
        assert_eq!(table.at(2.0).1, 105.0);
        assert_eq!(table.at(9.0), (1.0_f64.to_radians(), 110.0));
        assert_eq!(table.breakpoints, vec![1.0, 3.0]);
    }
}
