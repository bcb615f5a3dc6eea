//! The body of `/v1/setup/analyze`: a set-up, speeds and a lateral load, validated,
//! and the closed-form analysis of model.md section 9 (pure, no solve).

use super::{Fields, Range, RequestError};
use crate::analysis::{self, Lateral, SetUpAnalysis};

/// Members a set-up analysis request may have.
pub const ANALYZE_MEMBERS: &[&str] = &[
    "setup",
    "preset",
    "patch",
    "speeds",
    "speeds_kmh",
    "lateral_acceleration",
    "lateral_force",
];

/// Most speeds one analysis may list (in each of `speeds` and `speeds_kmh`).
pub const MAX_SPEEDS: usize = 1000;
/// Speeds of an analysis, m/s.
pub const SPEED_MS: Range = Range::between(0.0, 540.0, "m/s");
/// Speeds of an analysis, km/h.
pub const SPEED_KMH: Range = Range::between(0.0, 540.0, "km/h");
/// Lateral acceleration of an analysis, m/s².
pub const LATERAL_ACCELERATION: Range = Range::between(-100.0, 100.0, "m/s²");
/// Lateral force of an analysis, N.
pub const LATERAL_FORCE: Range = Range::between(-1e6, 1e6, "N");

/// The analysis of a request body, as `/v1/setup/analyze` answers it (also used by
/// `gripmap analyze`).
pub fn analyze_json(body: serde_json::Value) -> Result<SetUpAnalysis, RequestError> {
    let mut fields = Fields::new(body, ANALYZE_MEMBERS)?;
    let car = fields.take_car()?;
    let speeds = take_speeds(&mut fields);
    let lateral = take_lateral(&mut fields);
    fields.check()?;
    let Some(car) = car else {
        return Err(RequestError::Internal("analysis without a car".to_owned()));
    };
    Ok(analysis::analyze(&car.setup, &speeds, lateral))
}

/// `speeds` (m/s) and `speeds_kmh` (km/h), merged in increasing order; none by default.
fn take_speeds(fields: &mut Fields) -> Vec<f64> {
    let mut speeds = Vec::new();
    for (key, factor, range) in [
        ("speeds", 1.0, SPEED_MS),
        ("speeds_kmh", 1.0 / 3.6, SPEED_KMH),
    ] {
        let Some(list) = fields.take_list::<f64>(key, MAX_SPEEDS) else {
            continue;
        };
        for (k, &v) in list.iter().enumerate() {
            match range.check(&format!("{key}[{k}]"), v) {
                Ok(v) => speeds.push(v * factor),
                Err(e) => fields.push(e),
            }
        }
    }
    speeds.sort_by(f64::total_cmp);
    speeds
}

/// At most one of `lateral_acceleration` (m/s², |a_y| ≤ 100) and `lateral_force` (N).
fn take_lateral(fields: &mut Fields) -> Option<Lateral> {
    if fields.has("lateral_acceleration") && fields.has("lateral_force") {
        fields.error(
            "lateral_force",
            "give either `lateral_acceleration` or `lateral_force`, not both",
        );
        return None;
    }
    if let Some(a) = fields.take_number("lateral_acceleration", &LATERAL_ACCELERATION) {
        return Some(Lateral::Acceleration(a));
    }
    fields
        .take_number("lateral_force", &LATERAL_FORCE)
        .map(Lateral::Force)
}
