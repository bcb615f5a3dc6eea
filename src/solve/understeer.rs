//! The linear (small-steer) behaviour of a set-up over speed: the curvature gain
//! dρ/dδ at δ = 0 and constant speed, exact by the implicit-function theorem on the
//! straight-running steady state, and the two speeds the engineer reads off it
//! (issue 11, the "Understeer" figure):
//! - the **characteristic speed**, where the gain has fallen to half its kinematic
//!   value 1/l (an understeering car);
//! - the **critical speed**, where the gain becomes infinite (an oversteering car:
//!   straight running loses stability there, a real eigenvalue crossing zero).
//!
//! With downforce the gain is not 1/(l + K u²) (the axle characteristics change with
//! speed), so both are found by root-finding over speed, on the reciprocal
//! h(u) = 1/(l dρ/dδ): it is 1 for a neutral car, passes 2 at the characteristic speed
//! and passes 0 (smoothly, where the Jacobian is singular) at the critical speed.

use super::continuation::straight_running;
use super::problem::{DELTA, Problem, YAW_RATE};
use crate::model::Vehicle;
use crate::model::tyre::Tyre;
use nalgebra::SMatrix;

/// Lowest speed of the search, m/s.
pub const SEARCH_FROM: f64 = 2.0;
/// Highest speed of the search, m/s (540 km/h: beyond every car's top speed).
pub const SEARCH_TO: f64 = 150.0;
/// Speed step of the scan that brackets the crossings, m/s.
const SCAN_STEP: f64 = 2.0;
/// The crossings are located to this speed, m/s.
const SPEED_TOLERANCE: f64 = 1e-9;

/// The two speeds of the linear behaviour (model.md section 14's gain at δ = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Understeer {
    /// The lowest speed of the search where l dρ/dδ at δ = 0 falls to ½ (m/s), or
    /// `None` when it does not in [`SEARCH_FROM`, `SEARCH_TO`].
    pub characteristic_speed: Option<f64>,
    /// The lowest speed of the search where dρ/dδ at δ = 0 becomes infinite (m/s), or
    /// `None` when it does not in [`SEARCH_FROM`, `SEARCH_TO`].
    pub critical_speed: Option<f64>,
}

/// Why the gain could not be computed at a speed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum GainError {
    /// Straight running does not solve at this speed.
    #[error("straight running does not solve at {0} m/s")]
    NoStraightRunning(f64),
    /// The residuals' Jacobian is singular with respect to the unknowns and the steer
    /// enters nothing (no gain is defined).
    #[error("the curvature gain is not defined at {0} m/s")]
    Undefined(f64),
}

/// h(u) = 1/(l dρ/dδ) at δ = 0 and forward speed `u` (m/s), dimensionless: the
/// kinematic gain 1/l over the car's. 1 for a neutral car, > 1 understeering, < 1
/// oversteering, 0 at the critical speed (finite through it).
///
/// dy/dδ = −J⁻¹ ∂R/∂δ on the scaled unknowns, and the scaled yaw rate is r l/u, so
/// l dρ/dδ = d(r l/u)/dδ = −(adj J ∂R/∂δ)₁ / det J: its reciprocal is −det J over a
/// cofactor sum, which is smooth where det J crosses zero.
pub fn gain_ratio_reciprocal<T: Tyre>(
    vehicle: &Vehicle<T>,
    u: f64,
    ax_pseudo: f64,
) -> Result<f64, GainError> {
    let problem = Problem {
        vehicle,
        u,
        ax_pseudo,
    };
    let solution = straight_running(&problem).map_err(|_| GainError::NoStraightRunning(u))?;
    let (_, jac) = problem.jacobian(&solution.y);
    let j: SMatrix<f64, 5, 5> = jac.fixed_columns::<5>(0).into_owned();
    let j_delta = jac.column(DELTA).into_owned();
    // Cramer's rule for the yaw-rate component of J dy = −∂R/∂δ:
    // dy₁ = −det(J with column 1 replaced by ∂R/∂δ) / det J.
    let mut replaced = j;
    replaced.set_column(YAW_RATE, &j_delta);
    let numerator = -replaced.determinant();
    let h = j.determinant() / numerator;
    if h.is_finite() {
        Ok(h)
    } else {
        Err(GainError::Undefined(u))
    }
}

/// Searches [`SEARCH_FROM`, `SEARCH_TO`] for the characteristic and the critical speed
/// of the set-up at pseudo longitudinal acceleration `ax_pseudo` (m/s²). A speed
/// where the gain is undefined ends the scan there (what was found below it stands).
pub fn understeer<T: Tyre>(vehicle: &Vehicle<T>, ax_pseudo: f64) -> Understeer {
    let h = |u: f64| gain_ratio_reciprocal(vehicle, u, ax_pseudo).ok();
    let mut found = Understeer {
        characteristic_speed: None,
        critical_speed: None,
    };
    let Some(mut h_prev) = h(SEARCH_FROM) else {
        return found;
    };
    let mut u_prev = SEARCH_FROM;
    let steps = ((SEARCH_TO - SEARCH_FROM) / SCAN_STEP).round() as usize;
    for k in 1..=steps {
        let u = SEARCH_FROM + k as f64 * SCAN_STEP;
        let Some(h_u) = h(u) else {
            break;
        };
        // h rising through 2: the gain falls through half the kinematic one.
        if found.characteristic_speed.is_none() && h_prev < 2.0 && h_u >= 2.0 {
            found.characteristic_speed = crossing(&h, u_prev, u, h_prev - 2.0, 2.0);
        }
        // h falling through 0: the gain grows without bound.
        if found.critical_speed.is_none() && h_prev > 0.0 && h_u <= 0.0 {
            found.critical_speed = crossing(&h, u_prev, u, h_prev, 0.0);
        }
        if found.characteristic_speed.is_some() && found.critical_speed.is_some() {
            break;
        }
        (u_prev, h_prev) = (u, h_u);
    }
    found
}

/// The speed in [a, b] where `h(u) = level`, given g(a) = h(a) − level (≠ 0) and a
/// sign change of g over [a, b]: the Illinois variant of regula falsi, to
/// [`SPEED_TOLERANCE`]. `None` if h fails inside the bracket.
fn crossing(h: &dyn Fn(f64) -> Option<f64>, a: f64, b: f64, g_a: f64, level: f64) -> Option<f64> {
    let (mut a, mut b) = (a, b);
    let mut g_a = g_a;
    let mut g_b = h(b)? - level;
    if g_b == 0.0 {
        return Some(b);
    }
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * g_b - b * g_a) / (g_b - g_a);
        let g_c = h(c)? - level;
        if g_c == 0.0 {
            return Some(c);
        }
        if (g_c < 0.0) == (g_b < 0.0) {
            (b, g_b) = (c, g_c);
            if side == -1 {
                g_a *= 0.5;
            }
            side = -1;
        } else {
            (a, g_a) = (c, g_c);
            if side == 1 {
                g_b *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() < SPEED_TOLERANCE {
            break;
        }
    }
    Some(if g_a.abs() < g_b.abs() { a } else { b })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::presets::{preset, presets};
    use crate::solve::{Constraint, newton};

    /// l ρ/δ of the steady state at a small steer δ (rad): the gain ratio by a solve,
    /// the definition the implicit-function theorem must agree with.
    fn solved_gain_ratio(vehicle: &Vehicle, u: f64, delta: f64) -> f64 {
        let problem = Problem {
            vehicle,
            u,
            ax_pseudo: 0.0,
        };
        let start = straight_running(&problem).unwrap().y;
        let s = newton::solve(&problem, start, Constraint::Delta(delta), 40).unwrap();
        // y₁ = r l/u = l ρ.
        s.y[YAW_RATE] / delta
    }

    #[test]
    fn the_gain_agrees_with_a_small_steer_solve_at_every_preset() {
        for preset in presets() {
            let vehicle = Vehicle::new(&preset.setup);
            for u in [10.0, 30.0, 60.0] {
                let h = gain_ratio_reciprocal(&vehicle, u, 0.0).unwrap();
                // Central differences in δ of l ρ cancel its even part; two of them
                // (Richardson) cancel the δ² error of the cubic term, which is large
                // near a critical speed (fsae at 60 m/s).
                let central = |d: f64| {
                    0.5 * (solved_gain_ratio(&vehicle, u, d) + solved_gain_ratio(&vehicle, u, -d))
                };
                let by_solve = (4.0 * central(5e-6) - central(1e-5)) / 3.0;
                let rel = (1.0 / h - by_solve).abs() / by_solve.abs();
                assert!(
                    rel < 1e-6,
                    "{} at {u}: 1/h {} solve {by_solve}",
                    preset.id,
                    1.0 / h
                );
            }
        }
    }

    #[test]
    fn at_the_characteristic_speed_the_gain_is_half_the_kinematic_one() {
        let mut setup = preset("road").unwrap().setup.clone();
        setup.aero.front_downforce_area = 0.0;
        setup.aero.rear_downforce_area = 0.0;
        let vehicle = Vehicle::new(&setup);
        let found = understeer(&vehicle, 0.0);
        let u = found
            .characteristic_speed
            .expect("the road car understeers");
        // Without downforce, the drag's thrust on the rear tyres makes it oversteer
        // only far above (115 m/s).
        assert!(
            found.critical_speed.is_some_and(|c| c > 2.0 * u),
            "{found:?}"
        );
        assert!((SEARCH_FROM..SEARCH_TO).contains(&u));
        let ratio = solved_gain_ratio(&vehicle, u, 1e-6);
        assert!((ratio - 0.5).abs() < 1e-6, "at {u} m/s l ρ/δ = {ratio}");
    }

    #[test]
    fn at_the_critical_speed_straight_running_has_a_zero_eigenvalue() {
        // The fsae car oversteers more and more with speed.
        let vehicle = Vehicle::new(&preset("fsae").unwrap().setup);
        let found = understeer(&vehicle, 0.0);
        let u = found.critical_speed.expect("the tail-heavy car oversteers");
        assert!(found.characteristic_speed.is_none());
        let problem = Problem {
            vehicle: &vehicle,
            u,
            ax_pseudo: 0.0,
        };
        let s = straight_running(&problem).unwrap();
        let (x, delta) = problem.si(&s.y);
        let modes = crate::solve::stability::constant_speed(&vehicle, u, 0.0, x, delta).unwrap();
        let scale = modes
            .eigenvalues
            .iter()
            .map(|e| e.re.abs().max(e.im.abs()))
            .fold(0.0, f64::max);
        let smallest = modes
            .eigenvalues
            .iter()
            .map(|e| e.re.abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            smallest < 1e-6 * scale,
            "{:?} at {u} m/s",
            modes.eigenvalues
        );
        // Just below it straight running is stable, just above it is not.
        for (du, stable) in [(-0.5, true), (0.5, false)] {
            let problem = Problem {
                u: u + du,
                ..problem
            };
            let s = straight_running(&problem).unwrap();
            let (x, delta) = problem.si(&s.y);
            let m =
                crate::solve::stability::constant_speed(&vehicle, u + du, 0.0, x, delta).unwrap();
            assert_eq!(m.stable(), stable, "{:?} at {} m/s", m.eigenvalues, u + du);
        }
    }
}
