//! The grid of a MAP: speeds, steer grid, steer lines and lateral-acceleration levels.
//!
//! Kept beside the set-up (a preset carries a default grid that fits its car), never
//! inside it.

use serde::{Deserialize, Serialize};

/// Evenly spaced values `from, from + step, …` up to and including `to`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct StepRange {
    /// First value.
    pub from: f64,
    /// Last value (included when it lies on the grid, to within 1e-9 of a step).
    pub to: f64,
    /// Spacing, > 0.
    pub step: f64,
}

impl StepRange {
    /// The values of the range, in increasing order. The last value is exactly `to`
    /// when `to` lies on the grid (rounding of `from + k step` is not carried into it).
    pub fn values(&self) -> Vec<f64> {
        let n = self.count().saturating_sub(1);
        let span = (self.to - self.from) / self.step;
        let mut values: Vec<f64> = (0..=n).map(|k| self.from + k as f64 * self.step).collect();
        if let Some(last) = values.last_mut()
            && (span - n as f64).abs() < 1e-9
        {
            *last = self.to;
        }
        values
    }

    /// How many values [`StepRange::values`] gives (count), without making them; 0 for
    /// a range that is not finite or has no positive step.
    pub fn count(&self) -> usize {
        let span = (self.to - self.from) / self.step;
        if !(span.is_finite() && self.step > 0.0) {
            return 0;
        }
        // `as` saturates for a span too large to count.
        (span + 1e-9).floor().max(0.0) as usize + 1
    }

    /// Every whole degree (or whole unit) in (from, to]: the constant-steer lines a
    /// steer grid gets when the request names none. Empty for a range that is not an
    /// increasing span of at most 360 units (which validation then reports).
    pub fn whole_units(&self) -> Vec<f64> {
        let (from, to) = (self.from, self.to);
        if !(from.is_finite() && to.is_finite() && from < to && to - from <= 360.0) {
            return Vec::new();
        }
        let first = from.floor() as i64 + 1;
        let last = to.floor() as i64;
        (first..=last).map(|d| d as f64).collect()
    }
}

/// The requested grid of one MAP.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Grid {
    /// Forward speeds u of the constant-speed lines, m/s, increasing.
    pub speeds: Vec<f64>,
    /// Road-wheel steer grid δ of the constant-speed lines, deg.
    pub steer_deg: StepRange,
    /// Road-wheel steer δ of the constant-steer lines, deg.
    pub steer_lines_deg: Vec<f64>,
    /// Levels ã_y of the constant-lateral-acceleration lines, m/s².
    pub ay_levels: Vec<f64>,
}

impl Grid {
    /// Steady-state solves this grid asks for (count): speeds × (steer grid values +
    /// steer lines + ay levels). With per-wheel output (`wheels`) every point carries
    /// four wheels' data and the answer doubles, so it counts twice (issue 8 B.2): the
    /// limit bounds the work and the answer alike.
    pub fn solve_count(&self, wheels: bool) -> u64 {
        let per_speed = self.steer_deg.count() + self.steer_lines_deg.len() + self.ay_levels.len();
        let solves = (self.speeds.len() as u64).saturating_mul(per_speed as u64);
        if wheels {
            solves.saturating_mul(2)
        } else {
            solves
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn range(from: f64, to: f64, step: f64) -> StepRange {
        StepRange { from, to, step }
    }

    #[test]
    fn count_is_the_number_of_values() {
        for r in [
            range(0.0, 12.0, 0.05),
            range(0.0, 1.0, 0.3),
            range(2.0, 2.0, 1.0),
            range(0.1, 0.7, 0.1),
        ] {
            assert_eq!(r.count(), r.values().len(), "{r:?}");
        }
        assert_eq!(range(0.0, 12.0, 0.05).count(), 241);
        assert_eq!(range(0.0, 1.0, 0.0).count(), 0);
        assert_eq!(range(0.0, f64::INFINITY, 1.0).count(), 0);
    }

    #[test]
    fn whole_units_exclude_from_and_include_to() {
        assert_eq!(range(0.0, 3.0, 1.0).whole_units(), vec![1.0, 2.0, 3.0]);
        assert_eq!(range(0.5, 2.5, 1.0).whole_units(), vec![1.0, 2.0]);
        assert!(range(3.0, 1.0, 1.0).whole_units().is_empty());
        assert!(range(0.0, f64::INFINITY, 1.0).whole_units().is_empty());
    }

    #[test]
    fn wheels_double_the_count() {
        let grid = Grid {
            speeds: vec![20.0, 30.0, 40.0],
            steer_deg: range(0.0, 10.0, 0.5),
            steer_lines_deg: vec![1.0, 2.0],
            ay_levels: vec![5.0],
        };
        assert_eq!(grid.solve_count(false), 3 * (21 + 2 + 1));
        assert_eq!(grid.solve_count(true), 2 * 3 * (21 + 2 + 1));
    }
}
