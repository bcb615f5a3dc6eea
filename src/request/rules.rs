//! The vocabulary of request rules: a [`Range`] of allowed values with its unit, and
//! the [`FieldError`] a violated rule gives, readable by people (`message`) and by
//! programs (`min`, `max`, `min_exclusive`, `max_exclusive`, `got`, `unit`).

use std::fmt;

/// One violated rule: where, what is wrong and, for a number out of its range, the
/// range and the value received.
#[derive(Clone, Debug, PartialEq, serde::Serialize, utoipa::ToSchema)]
pub struct FieldError {
    /// JSON path of the offending value, dot-separated with `[k]` for array elements
    /// (`setup.front.tire.friction`, `speeds[3]`); empty for the body itself.
    pub path: String,
    /// What the value must be, with the value received, e.g.
    /// `must be between 50 and 5000 kg (got 20)`.
    pub message: String,
    /// Range errors: the lower bound, in `unit`; absent when unbounded below.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub min: Option<f64>,
    /// Range errors: the upper bound, in `unit`; absent when unbounded above.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub max: Option<f64>,
    /// Range errors: whether `min` itself is excluded.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub min_exclusive: Option<bool>,
    /// Range errors: whether `max` itself is excluded.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub max_exclusive: Option<bool>,
    /// Range errors: the number received, in `unit` (null when it was not finite).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub got: Option<f64>,
    /// Range errors: the unit of `min`, `max` and `got` (`kg`, `m/s²`, `deg`,
    /// `N m/rad`), `""` when dimensionless.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub unit: Option<&'static str>,
}

impl FieldError {
    /// A violation at `path` (see [`FieldError::path`]) without range details.
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            message: message.into(),
            min: None,
            max: None,
            min_exclusive: None,
            max_exclusive: None,
            got: None,
            unit: None,
        }
    }

    /// `got` out of `range` at `path`, with the message "must be … (got …)".
    pub fn out_of_range(path: impl Into<String>, range: &Range, got: f64) -> Self {
        let message = if got.is_finite() {
            format!("must be {} (got {})", range.describe(), num(got))
        } else {
            format!("must be finite and {} (got {})", range.describe(), num(got))
        };
        let (min, min_exclusive) = range.lo.value();
        let (max, max_exclusive) = range.hi.value();
        Self {
            min,
            max,
            min_exclusive: Some(min_exclusive),
            max_exclusive: Some(max_exclusive),
            got: Some(got),
            unit: Some(range.unit),
            ..Self::new(path, message)
        }
    }

    /// The same error located inside `prefix` (`setup`, `entries[2]`): its path
    /// becomes `prefix.path` (or `prefix[k]…` for an array element path).
    pub fn within(self, prefix: &str) -> Self {
        Self {
            path: join(prefix, &self.path),
            ..self
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            f.write_str(&self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

/// `parent.child`, `parent[k]`, or the one that is not empty.
pub fn join(parent: &str, child: &str) -> String {
    match child {
        "" | "." => parent.to_owned(),
        c if parent.is_empty() => c.to_owned(),
        c if c.starts_with('[') => format!("{parent}{c}"),
        c => format!("{parent}.{c}"),
    }
}

/// One end of a [`Range`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// No limit on this side.
    Unbounded,
    /// The value itself is allowed.
    Inclusive(f64),
    /// The value itself is not allowed.
    Exclusive(f64),
}

impl Bound {
    /// The bound's value (None when unbounded) and whether it is exclusive.
    pub fn value(self) -> (Option<f64>, bool) {
        match self {
            Bound::Unbounded => (None, false),
            Bound::Inclusive(x) => (Some(x), false),
            Bound::Exclusive(x) => (Some(x), true),
        }
    }
}

/// The allowed values of one number, with its unit ("" when dimensionless).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lower end.
    pub lo: Bound,
    /// Upper end.
    pub hi: Bound,
    /// Unit of both ends and of the value, for messages and machine-readable errors.
    pub unit: &'static str,
}

impl Range {
    /// `lo ≤ x ≤ hi`.
    pub const fn between(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self {
            lo: Bound::Inclusive(lo),
            hi: Bound::Inclusive(hi),
            unit,
        }
    }

    /// `lo < x ≤ hi`.
    pub const fn above_to(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self {
            lo: Bound::Exclusive(lo),
            hi: Bound::Inclusive(hi),
            unit,
        }
    }

    /// `x > lo`.
    pub const fn above(lo: f64, unit: &'static str) -> Self {
        Self {
            lo: Bound::Exclusive(lo),
            hi: Bound::Unbounded,
            unit,
        }
    }

    /// `x ≥ lo`.
    pub const fn at_least(lo: f64, unit: &'static str) -> Self {
        Self {
            lo: Bound::Inclusive(lo),
            hi: Bound::Unbounded,
            unit,
        }
    }

    /// Whether `x` is finite and lies in the range.
    pub fn contains(&self, x: f64) -> bool {
        let lo_ok = match self.lo {
            Bound::Unbounded => true,
            Bound::Inclusive(lo) => x >= lo,
            Bound::Exclusive(lo) => x > lo,
        };
        let hi_ok = match self.hi {
            Bound::Unbounded => true,
            Bound::Inclusive(hi) => x <= hi,
            Bound::Exclusive(hi) => x < hi,
        };
        x.is_finite() && lo_ok && hi_ok
    }

    /// `Ok` when `x` lies in the range, else the error at `path`.
    pub fn check(&self, path: &str, x: f64) -> Result<f64, FieldError> {
        if self.contains(x) {
            Ok(x)
        } else {
            Err(FieldError::out_of_range(path, self, x))
        }
    }

    /// The range in words, e.g. "between 50 and 5000 kg", "greater than 0 N".
    pub fn describe(&self) -> String {
        use Bound::{Exclusive as Ex, Inclusive as In, Unbounded as Un};
        let words = match (self.lo, self.hi) {
            (In(lo), In(hi)) => format!("between {} and {}", num(lo), num(hi)),
            (Ex(lo), In(hi)) => format!("greater than {} and at most {}", num(lo), num(hi)),
            (In(lo), Ex(hi)) => format!("at least {} and less than {}", num(lo), num(hi)),
            (Ex(lo), Ex(hi)) => format!("strictly between {} and {}", num(lo), num(hi)),
            (In(lo), Un) => format!("at least {}", num(lo)),
            (Ex(lo), Un) => format!("greater than {}", num(lo)),
            (Un, In(hi)) => format!("at most {}", num(hi)),
            (Un, Ex(hi)) => format!("less than {}", num(hi)),
            (Un, Un) => "a number".to_owned(),
        };
        if self.unit.is_empty() {
            words
        } else {
            format!("{words} {}", self.unit)
        }
    }
}

/// A number as a user would write it: `20`, `0.05`, and `1e300` rather than 301
/// digits (f64's `Display` never uses an exponent).
pub fn num(x: f64) -> String {
    let magnitude = x.abs();
    if !x.is_finite() || x == 0.0 || (1e-4..1e16).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_errors_carry_bounds_value_and_unit() {
        let e = FieldError::out_of_range("u", &Range::above_to(0.0, 150.0, "m/s"), 151.0);
        assert_eq!(
            e.message,
            "must be greater than 0 and at most 150 m/s (got 151)"
        );
        assert_eq!(
            serde_json::to_value(&e).expect("serialisable"),
            serde_json::json!({"path": "u", "message": e.message, "min": 0.0, "max": 150.0,
                "min_exclusive": true, "max_exclusive": false, "got": 151.0, "unit": "m/s"})
        );
        let open = FieldError::out_of_range("k", &Range::above(0.0, ""), -1.0);
        let v = serde_json::to_value(&open).expect("serialisable");
        assert!(v.get("max").is_none(), "{v}");
        assert_eq!(v["unit"], "");
    }

    #[test]
    fn plain_errors_have_no_range_members() {
        let v = serde_json::to_value(FieldError::new("preset", "give one")).expect("json");
        assert_eq!(
            v,
            serde_json::json!({"path": "preset", "message": "give one"})
        );
    }

    #[test]
    fn huge_values_are_printed_with_an_exponent() {
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(0.05), "0.05");
        assert_eq!(num(-3.5), "-3.5");
        assert_eq!(num(f64::NAN), "NaN");
    }

    #[test]
    fn join_nests_paths() {
        assert_eq!(join("setup", "front.track"), "setup.front.track");
        assert_eq!(join("entries", "[2]"), "entries[2]");
        assert_eq!(join("", "u"), "u");
        assert_eq!(join("setup", ""), "setup");
    }
}
