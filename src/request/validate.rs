//! Range and consistency checks of a [`SetUp`] (model.md sections 2 and 4) and of a
//! MAP [`Grid`].
//!
//! Every rule is checked and every violation reported, so a user fixes a set-up in one
//! round trip instead of one field at a time. Paths are JSON paths relative to the
//! checked object (`front.tire.friction`, `speeds[3]`).

use super::rules::{Bound, FieldError, Range, join, num};
use super::setup_rules::{FieldRule, ListRule, NonZeroRule, ROLL_CENTER_HEIGHT, Ruled};
use crate::setup::{Axle, Grid, SetUp, StepRange, TyreModel};

/// Checks every rule of model.md section 2 (set-up) and section 4 (tyre) plus the
/// physical-consistency rules, and returns all violations, in field order.
///
/// Consistency rules: each axle's `roll_center_height` must not exceed `cg_height`;
/// a tyre's `camber_grip_loss` must keep its peak force factor `1 − μ_γ γ²` above
/// zero for |γ| ≤ 10°.
pub fn validate(setup: &SetUp) -> Result<(), Vec<FieldError>> {
    let mut report = Report::default();
    check_setup(&mut report, setup);
    report.finish()
}

/// The unit of every numeric field of `setup` that a rules table constrains, by JSON
/// path (`rear.roll_stiffness` → `N m/rad`; `""` for dimensionless), read from the same
/// tables [`validate`] walks, so a diff's units are the schema's.
pub fn field_units(setup: &SetUp) -> std::collections::BTreeMap<String, &'static str> {
    let mut report = Report {
        units: Some(std::collections::BTreeMap::new()),
        ..Report::default()
    };
    check_setup(&mut report, setup);
    report.units.unwrap_or_default()
}

/// Every rule of a set-up, recorded in `report`.
fn check_setup(report: &mut Report, setup: &SetUp) {
    check_name(report, &setup.name);
    report.rules("", setup);
    check_axle(report, "front", &setup.front, setup.cg_height);
    check_axle(report, "rear", &setup.rear, setup.cg_height);
    report.rules("steering", &setup.steering);
    report.rules("aero", &setup.aero);
    report.rules("driveline", &setup.driveline);
    report.rules("driveline.differential", &setup.driveline.differential);
}

/// Checks a MAP grid and returns all violations: `speeds` non-empty, each in
/// (0, 150] m/s and strictly increasing; `steer_deg` with 0 ≤ `from` < `to` ≤ 45 deg and
/// `step` > 0 and ≥ (`to` − `from`)/10000 (at most 10 001 steer values per line);
/// `steer_lines_deg` within 0…45 deg; `ay_levels` in (0, 100] m/s². Every number
/// must be finite.
pub fn validate_grid(grid: &Grid) -> Result<(), Vec<FieldError>> {
    let mut report = Report::default();
    check_speeds(&mut report, &grid.speeds);
    check_steer_range(&mut report, &grid.steer_deg);
    for (k, &delta) in grid.steer_lines_deg.iter().enumerate() {
        report.number(&format!("steer_lines_deg[{k}]"), delta, STEER_LINE);
    }
    for (k, &level) in grid.ay_levels.iter().enumerate() {
        report.number(&format!("ay_levels[{k}]"), level, AY_LEVEL);
    }
    report.finish()
}

/// The message of a list over its `maxItems`.
pub fn too_many_items(max_items: usize, got: usize) -> String {
    format!("must have at most {max_items} items (got {got})")
}

// ---------------------------------------------------------------------------------
// Grid ranges, and the set-up rules a range table cannot state.

const NAME_CHARS: std::ops::RangeInclusive<usize> = 1..=200;

/// Largest camber the grip-loss consistency rule covers, deg.
const CAMBER_GRIP_CHECK_DEG: f64 = 10.0;

/// Speeds of a MAP grid, m/s.
pub const SPEED: Range = Range {
    lo: Bound::Exclusive(0.0),
    hi: Bound::Inclusive(150.0),
    unit: "m/s",
};
/// `steer_deg.from` of a MAP grid, deg.
pub const STEER_FROM: Range = Range {
    lo: Bound::Inclusive(0.0),
    hi: Bound::Exclusive(45.0),
    unit: "deg",
};
/// `steer_deg.to` of a MAP grid, deg.
pub const STEER_TO: Range = Range::above_to(0.0, 45.0, "deg");
/// `steer_deg.step` of a MAP grid, deg.
pub const STEER_STEP: Range = Range::between(45.0 / MAX_STEER_INTERVALS, 45.0, "deg");
/// Steer intervals of a line over the largest span at the smallest step: a finer step
/// would make one constant-speed line cost more than 10 000 solves.
const MAX_STEER_INTERVALS: f64 = 10_000.0;
/// Road-wheel steer of a constant-steer line, deg.
pub const STEER_LINE: Range = Range::between(0.0, 45.0, "deg");
/// Level of a constant-ã_y line, m/s².
pub const AY_LEVEL: Range = Range {
    lo: Bound::Exclusive(0.0),
    hi: Bound::Inclusive(100.0),
    unit: "m/s²",
};

// ---------------------------------------------------------------------------------
// Set-up rules, one function per object.

fn check_name(report: &mut Report, name: &str) {
    // Counted in chars, not bytes, so a name in any script gets the same allowance.
    let chars = name.chars().count();
    if !NAME_CHARS.contains(&chars) {
        report.push(
            "name",
            format!(
                "must be {} to {} characters long (got {chars})",
                NAME_CHARS.start(),
                NAME_CHARS.end()
            ),
        );
    }
}

fn check_axle(report: &mut Report, axle_path: &str, axle: &Axle, cg_height: f64) {
    report.rules(axle_path, axle);
    let path = |field: &str| format!("{axle_path}.{field}");
    if ROLL_CENTER_HEIGHT.contains(axle.roll_center_height) {
        check_roll_center_below_cg(
            report,
            &path("roll_center_height"),
            axle.roll_center_height,
            cg_height,
        );
    }
    check_tyre(report, &path("tire"), &axle.tyre);
}

/// Consistency: a no-roll centre above G would make the body lean into the turn,
/// outside what section 5 models. Skipped when `cg_height` is not finite (that is
/// reported at `cg_height`).
fn check_roll_center_below_cg(report: &mut Report, path: &str, q: f64, cg_height: f64) {
    if cg_height.is_finite() && q > cg_height {
        report.push(
            path,
            format!(
                "must not exceed cg_height ({} m): the roll centre would lie above the \
                 centre of mass (got {})",
                num(cg_height),
                num(q)
            ),
        );
    }
}

/// A Magic Formula tyre was checked when it was read (its rules depend on its file,
/// see [`super::tyre`]); the section 4 tyre is checked here (for a set-up, and for
/// the tyre bodies of `/v1/tires/*`).
pub(crate) fn check_tyre(report: &mut Report, tyre_path: &str, tyre: &TyreModel) {
    let Some(tyre) = tyre.theoretical_slip() else {
        return;
    };
    report.rules(tyre_path, tyre);
    check_camber_grip_keeps_force(
        report,
        &format!("{tyre_path}.camber_grip_loss"),
        tyre.camber_grip_loss,
    );
}

/// Consistency: the peak force factor `1 − μ_γ γ²` of section 4 must stay above zero
/// for every camber within ±10°, else the tyre loses all its grip at a plausible
/// camber (the model's 0.05 floor would hide it). The 0–30 range implies this; it is
/// kept as its own rule so the reason is stated even if the range is widened.
fn check_camber_grip_keeps_force(report: &mut Report, path: &str, mu_gamma: f64) {
    let gamma_max = CAMBER_GRIP_CHECK_DEG.to_radians();
    // Non-finite values are already reported by the range check.
    if mu_gamma.is_finite() && mu_gamma * gamma_max * gamma_max >= 1.0 {
        report.push(
            path,
            format!(
                "makes the peak force factor 1 − μ_γ γ² reach zero within ±{}° of camber: \
                 must be below 1/({}° in rad)² = {:.2} 1/rad² (got {})",
                num(CAMBER_GRIP_CHECK_DEG),
                num(CAMBER_GRIP_CHECK_DEG),
                1.0 / (gamma_max * gamma_max),
                num(mu_gamma)
            ),
        );
    }
}

// ---------------------------------------------------------------------------------
// Grid rules.

fn check_speeds(report: &mut Report, speeds: &[f64]) {
    if speeds.is_empty() {
        report.push("speeds", "must contain at least one speed");
    }
    for (k, &u) in speeds.iter().enumerate() {
        report.number(&format!("speeds[{k}]"), u, SPEED);
    }
    for (k, pair) in speeds.windows(2).enumerate() {
        let (previous, u) = (pair[0], pair[1]);
        // Non-finite speeds are already reported; `!(u > previous)` would repeat them.
        if previous.is_finite() && u.is_finite() && u <= previous {
            report.push(
                format!("speeds[{}]", k + 1),
                format!(
                    "must be greater than the previous speed {} m/s: speeds must increase \
                     strictly (got {})",
                    num(previous),
                    num(u)
                ),
            );
        }
    }
}

fn check_steer_range(report: &mut Report, range: &StepRange) {
    report.number("steer_deg.from", range.from, STEER_FROM);
    report.number("steer_deg.to", range.to, STEER_TO);
    if range.from.is_finite() && range.to.is_finite() && range.to <= range.from {
        report.push(
            "steer_deg.to",
            format!(
                "must be greater than steer_deg.from ({} deg) (got {})",
                num(range.from),
                num(range.to)
            ),
        );
    }
    // A step of at least 45/10000 deg over a span of at most 45 deg: at most 10 001
    // steer values per line, a bound the schema states.
    report.number("steer_deg.step", range.step, STEER_STEP);
}

// ---------------------------------------------------------------------------------
// Machinery: ranges and the error collector.

/// Collects violations; never stops at the first.
/// The violations found so far by a validation.
#[derive(Debug, Default)]
pub struct Report {
    errors: Vec<FieldError>,
    /// When recording ([`field_units`]): the unit of every number checked, by path.
    units: Option<std::collections::BTreeMap<String, &'static str>>,
}

impl Report {
    /// Records an error at `path`.
    pub fn push(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.errors.push(FieldError::new(path, message));
    }

    /// Records `errors` found inside member `prefix` (`""` for the root).
    pub fn absorb(&mut self, prefix: &str, errors: Vec<FieldError>) {
        self.errors
            .extend(errors.into_iter().map(|e| e.within(prefix)));
    }

    /// Records those of `errors` not recorded already (the same path and message):
    /// a rule checked both on a body and on what it builds is reported once.
    pub fn absorb_new(&mut self, errors: Vec<FieldError>) {
        for e in errors {
            if !self.errors.contains(&e) {
                self.errors.push(e);
            }
        }
    }

    /// The number of violations recorded so far.
    pub fn len(&self) -> usize {
        self.errors.len()
    }

    /// Whether no violation was recorded.
    pub fn is_empty(&self) -> bool {
        self.errors.is_empty()
    }

    /// Checks that `value` is finite and in `range`; returns whether it is, so that
    /// rules depending on this value can be skipped instead of piling up messages.
    pub fn number(&mut self, path: &str, value: f64, range: Range) -> bool {
        if let Some(units) = &mut self.units {
            units.insert(path.to_owned(), range.unit);
        }
        match range.check(path, value) {
            Ok(_) => true,
            Err(error) => {
                self.errors.push(error);
                false
            }
        }
    }

    /// Checks every rule of `T`'s tables on `value`, paths under `prefix`. A list over
    /// its most items is one error; its items are then not looked at.
    pub fn rules<T: Ruled>(&mut self, prefix: &str, value: &T) {
        for FieldRule { name, range, get } in T::RULES {
            if let Some(x) = get(value) {
                self.number(&join(prefix, name), x, *range);
            }
        }
        for ListRule {
            name,
            min_items,
            max_items,
            item,
            get,
        } in T::LISTS
        {
            let Some(items) = get(value) else { continue };
            let path = join(prefix, name);
            if items.len() < *min_items {
                self.push(
                    path,
                    format!("must have at least {min_items} items (got {})", items.len()),
                );
                continue;
            }
            if items.len() > *max_items {
                self.push(path, too_many_items(*max_items, items.len()));
                continue;
            }
            for (k, &x) in items.iter().enumerate() {
                self.number(&format!("{path}[{k}]"), x, *item);
            }
        }
        for NonZeroRule { name, allowed, get } in T::NON_ZERO {
            match get(value) {
                Some(x) if !x.is_finite() => self.push(
                    join(prefix, name),
                    format!("must be finite and {allowed} (got {})", num(x)),
                ),
                Some(0.0) => self.push(join(prefix, name), format!("must be {allowed} (got 0)")),
                _ => {}
            }
        }
    }

    /// All violations, or `Ok` when there were none.
    pub fn finish(self) -> Result<(), Vec<FieldError>> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(self.errors)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{Aero, Differential, Driveline, Steering, TyreModel, TyreParams};

    // ----- helpers ---------------------------------------------------------------

    /// A valid set-up with every optional feature switched on (tyre compliance,
    /// camber arm, limited slip), and with both roll centres low enough that the
    /// cg_height bounds can be tested without tripping the consistency rule.
    fn base() -> SetUp {
        let tyre = TyreParams {
            model: None,
            nominal_load: 3000.0,
            friction: 1.6,
            friction_load_exponent: -0.1,
            slip_stiffness: 90_000.0,
            stiffness_peak_load_ratio: 3.0,
            shape_factor: 1.5,
            curvature_factor: 0.3,
            camber_slip_ratio: 0.1,
            camber_grip_loss: 8.0,
        };
        let axle = Axle {
            track: 1.5,
            roll_center_height: 0.03,
            roll_stiffness: 150_000.0,
            tyre_radial_stiffness: Some(270_000.0),
            camber_arm: Some(2.0),
            static_camber_deg: -3.0,
            static_toe_deg: 0.1,
            roll_steer: 0.0,
            tyre: TyreModel::TheoreticalSlip(tyre),
        };
        SetUp {
            name: "test car".to_owned(),
            mass: 700.0,
            yaw_inertia: 900.0,
            cg_height: 0.3,
            wheelbase: 3.0,
            front_weight_fraction: 0.45,
            front: axle.clone(),
            rear: Axle {
                roll_center_height: 0.04,
                ..axle
            },
            steering: Steering {
                ratio: 0.1,
                ackermann: 0.0,
            },
            aero: Aero {
                air_density: 1.225,
                front_downforce_area: 1.5,
                rear_downforce_area: 2.0,
                drag_area: 1.0,
            },
            driveline: Driveline {
                rolling_radius: 0.33,
                differential: Differential::LimitedSlip {
                    efficiency: 0.4,
                    sharpness: 1000.0,
                },
            },
        }
    }

    /// The base's section 4 tyre on `axle`, to edit.
    fn tyre(axle: &mut Axle) -> &mut TyreParams {
        axle.tyre
            .theoretical_slip_mut()
            .expect("the base has section 4 tyres")
    }

    fn paths(errors: &[FieldError]) -> Vec<&str> {
        errors.iter().map(|e| e.path.as_str()).collect()
    }

    fn errors_of(setup: &SetUp) -> Vec<FieldError> {
        validate(setup).err().unwrap_or_default()
    }

    fn down(x: f64) -> f64 {
        x.next_down()
    }

    fn up(x: f64) -> f64 {
        x.next_up()
    }

    /// The one check behind every per-field test: each `accepted` value gives a valid
    /// set-up, each `rejected` value and NaN, +∞ and −∞ give exactly one error, at
    /// `path`.
    fn check(path: &str, set: fn(&mut SetUp, f64), accepted: &[f64], rejected: &[f64]) {
        for &value in accepted {
            let mut setup = base();
            set(&mut setup, value);
            assert_eq!(
                validate(&setup),
                Ok(()),
                "{path} = {value} must be accepted"
            );
        }
        let non_finite = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        for &value in rejected.iter().chain(&non_finite) {
            let mut setup = base();
            set(&mut setup, value);
            let errors = errors_of(&setup);
            assert_eq!(paths(&errors), [path], "{path} = {value}: {errors:?}");
        }
    }

    fn set_diff(setup: &mut SetUp, efficiency: Option<f64>, sharpness: Option<f64>) {
        if let Differential::LimitedSlip {
            efficiency: e,
            sharpness: s,
        } = &mut setup.driveline.differential
        {
            *e = efficiency.unwrap_or(*e);
            *s = sharpness.unwrap_or(*s);
        }
    }

    // ----- the base and the message format ----------------------------------------

    #[test]
    fn base_set_up_is_valid() {
        assert_eq!(validate(&base()), Ok(()));
    }

    #[test]
    fn message_states_range_and_value() {
        let mut setup = base();
        setup.mass = 20.0;
        let errors = errors_of(&setup);
        assert_eq!(errors.len(), 1, "{errors:?}");
        let e = &errors[0];
        assert_eq!(
            (e.path.as_str(), e.message.as_str()),
            ("mass", "must be between 50 and 5000 kg (got 20)")
        );
        assert_eq!(
            (e.min, e.max, e.got, e.unit),
            (Some(50.0), Some(5000.0), Some(20.0), Some("kg"))
        );
        assert_eq!(
            (e.min_exclusive, e.max_exclusive),
            (Some(false), Some(false))
        );
    }

    #[test]
    fn message_of_non_finite_value_says_finite() {
        let mut setup = base();
        tyre(&mut setup.front).slip_stiffness = f64::INFINITY;
        let errors = errors_of(&setup);
        let messages: Vec<(&str, &str)> = errors
            .iter()
            .map(|e| (e.path.as_str(), e.message.as_str()))
            .collect();
        assert_eq!(
            messages,
            [(
                "front.tire.slip_stiffness",
                "must be finite and greater than 0 and at most 10000000 N (got inf)"
            )]
        );
    }

    // ----- top level ---------------------------------------------------------------

    #[test]
    fn name_is_1_to_200_chars() {
        let with_name = |name: String| {
            let mut setup = base();
            setup.name = name;
            errors_of(&setup)
        };
        // 200 two-byte chars are 400 bytes: counting bytes would reject this name.
        assert_eq!(with_name("é".repeat(200)), []);
        assert_eq!(with_name("x".to_owned()), []);
        assert_eq!(paths(&with_name("é".repeat(201))), ["name"]);
        let empty = with_name(String::new());
        assert_eq!(paths(&empty), ["name"]);
        assert_eq!(empty[0].message, "must be 1 to 200 characters long (got 0)");
    }

    #[test]
    fn mass_50_to_5000_kg() {
        check(
            "mass",
            |s, v| s.mass = v,
            &[50.0, 5000.0],
            &[down(50.0), up(5000.0)],
        );
    }

    #[test]
    fn yaw_inertia_positive_up_to_1e5() {
        check(
            "yaw_inertia",
            |s, v| s.yaw_inertia = v,
            &[up(0.0), 1e5],
            &[0.0, -1.0, up(1e5)],
        );
    }

    #[test]
    fn cg_height_0_05_to_2_m() {
        check(
            "cg_height",
            |s, v| s.cg_height = v,
            &[0.05, 2.0],
            &[down(0.05), up(2.0)],
        );
    }

    #[test]
    fn wheelbase_0_5_to_6_m() {
        check(
            "wheelbase",
            |s, v| s.wheelbase = v,
            &[0.5, 6.0],
            &[down(0.5), up(6.0)],
        );
    }

    #[test]
    fn front_weight_fraction_0_2_to_0_8() {
        check(
            "front_weight_fraction",
            |s, v| s.front_weight_fraction = v,
            &[0.2, 0.8],
            &[down(0.2), up(0.8)],
        );
    }

    // ----- axles -------------------------------------------------------------------

    #[test]
    fn track_0_5_to_3_m() {
        check(
            "front.track",
            |s, v| s.front.track = v,
            &[0.5, 3.0],
            &[down(0.5), up(3.0)],
        );
        check(
            "rear.track",
            |s, v| s.rear.track = v,
            &[0.5, 3.0],
            &[down(0.5), up(3.0)],
        );
    }

    #[test]
    fn roll_center_height_at_least_minus_0_3_m() {
        check(
            "front.roll_center_height",
            |s, v| s.front.roll_center_height = v,
            &[-0.3],
            &[down(-0.3)],
        );
        check(
            "rear.roll_center_height",
            |s, v| s.rear.roll_center_height = v,
            &[-0.3],
            &[down(-0.3)],
        );
    }

    #[test]
    fn roll_center_must_not_exceed_cg_height() {
        // base cg_height = 0.3 m: equal is allowed, anything above is not.
        check(
            "front.roll_center_height",
            |s, v| s.front.roll_center_height = v,
            &[0.3],
            &[up(0.3)],
        );
        check(
            "rear.roll_center_height",
            |s, v| s.rear.roll_center_height = v,
            &[0.3],
            &[up(0.3)],
        );
    }

    #[test]
    fn lowering_cg_below_roll_center_is_reported_at_the_roll_center() {
        let mut setup = base();
        setup.cg_height = 0.06; // in range; above the front roll centre (0.03 m)
        setup.rear.roll_center_height = 0.1;
        let errors = errors_of(&setup);
        assert_eq!(paths(&errors), ["rear.roll_center_height"]);
        assert_eq!(
            errors[0].message,
            "must not exceed cg_height (0.06 m): the roll centre would lie above the \
             centre of mass (got 0.1)"
        );
    }

    #[test]
    fn roll_center_rule_is_skipped_when_cg_height_is_not_finite() {
        let mut setup = base();
        setup.cg_height = f64::NAN;
        assert_eq!(paths(&errors_of(&setup)), ["cg_height"]);
    }

    #[test]
    fn roll_stiffness_positive() {
        check(
            "front.roll_stiffness",
            |s, v| s.front.roll_stiffness = v,
            &[up(0.0), 1e8],
            &[0.0, up(1e8)],
        );
        check(
            "rear.roll_stiffness",
            |s, v| s.rear.roll_stiffness = v,
            &[up(0.0)],
            &[0.0],
        );
    }

    #[test]
    fn tire_radial_stiffness_positive_or_none() {
        check(
            "front.tire_radial_stiffness",
            |s, v| s.front.tyre_radial_stiffness = Some(v),
            &[up(0.0), 1e9],
            &[0.0, -1.0, up(1e9)],
        );
        check(
            "rear.tire_radial_stiffness",
            |s, v| s.rear.tyre_radial_stiffness = Some(v),
            &[up(0.0)],
            &[0.0],
        );
        let mut rigid = base();
        rigid.front.tyre_radial_stiffness = None;
        rigid.rear.tyre_radial_stiffness = None;
        assert_eq!(validate(&rigid), Ok(()));
    }

    #[test]
    fn camber_arm_non_zero_or_none() {
        check(
            "front.camber_arm",
            |s, v| s.front.camber_arm = Some(v),
            &[-0.5, up(0.0), down(0.0)],
            &[0.0, -0.0],
        );
        check(
            "rear.camber_arm",
            |s, v| s.rear.camber_arm = Some(v),
            &[3.0],
            &[0.0],
        );
        let mut parallel = base();
        parallel.front.camber_arm = None;
        assert_eq!(validate(&parallel), Ok(()));
    }

    #[test]
    fn static_camber_minus_10_to_10_deg() {
        check(
            "front.static_camber_deg",
            |s, v| s.front.static_camber_deg = v,
            &[-10.0, 10.0],
            &[down(-10.0), up(10.0)],
        );
        check(
            "rear.static_camber_deg",
            |s, v| s.rear.static_camber_deg = v,
            &[-10.0, 10.0],
            &[down(-10.0), up(10.0)],
        );
    }

    #[test]
    fn static_toe_minus_5_to_5_deg() {
        check(
            "front.static_toe_deg",
            |s, v| s.front.static_toe_deg = v,
            &[-5.0, 5.0],
            &[down(-5.0), up(5.0)],
        );
        check(
            "rear.static_toe_deg",
            |s, v| s.rear.static_toe_deg = v,
            &[-5.0, 5.0],
            &[down(-5.0), up(5.0)],
        );
    }

    #[test]
    fn roll_steer_minus_1_to_1() {
        check(
            "front.roll_steer",
            |s, v| s.front.roll_steer = v,
            &[-1.0, 1.0],
            &[down(-1.0), up(1.0)],
        );
        check(
            "rear.roll_steer",
            |s, v| s.rear.roll_steer = v,
            &[-1.0, 1.0],
            &[down(-1.0), up(1.0)],
        );
    }

    // ----- tyres -------------------------------------------------------------------

    #[test]
    fn nominal_load_positive() {
        check(
            "front.tire.nominal_load",
            |s, v| tyre(&mut s.front).nominal_load = v,
            &[up(0.0), 1e5],
            &[0.0, up(1e5)],
        );
        check(
            "rear.tire.nominal_load",
            |s, v| tyre(&mut s.rear).nominal_load = v,
            &[up(0.0)],
            &[0.0],
        );
    }

    #[test]
    fn friction_0_1_to_3() {
        check(
            "front.tire.friction",
            |s, v| tyre(&mut s.front).friction = v,
            &[0.1, 3.0],
            &[down(0.1), up(3.0)],
        );
        check(
            "rear.tire.friction",
            |s, v| tyre(&mut s.rear).friction = v,
            &[0.1, 3.0],
            &[down(0.1), up(3.0)],
        );
    }

    #[test]
    fn friction_load_exponent_minus_1_to_0_5() {
        check(
            "front.tire.friction_load_exponent",
            |s, v| tyre(&mut s.front).friction_load_exponent = v,
            &[-1.0, 0.5],
            &[down(-1.0), up(0.5)],
        );
        check(
            "rear.tire.friction_load_exponent",
            |s, v| tyre(&mut s.rear).friction_load_exponent = v,
            &[-1.0, 0.5],
            &[down(-1.0), up(0.5)],
        );
    }

    #[test]
    fn slip_stiffness_positive() {
        check(
            "front.tire.slip_stiffness",
            |s, v| tyre(&mut s.front).slip_stiffness = v,
            &[up(0.0), 1e7],
            &[0.0, up(1e7)],
        );
        check(
            "rear.tire.slip_stiffness",
            |s, v| tyre(&mut s.rear).slip_stiffness = v,
            &[up(0.0)],
            &[0.0],
        );
    }

    #[test]
    fn stiffness_peak_load_ratio_0_5_to_20() {
        check(
            "front.tire.stiffness_peak_load_ratio",
            |s, v| tyre(&mut s.front).stiffness_peak_load_ratio = v,
            &[0.5, 20.0],
            &[down(0.5), up(20.0)],
        );
        check(
            "rear.tire.stiffness_peak_load_ratio",
            |s, v| tyre(&mut s.rear).stiffness_peak_load_ratio = v,
            &[0.5, 20.0],
            &[down(0.5), up(20.0)],
        );
    }

    #[test]
    fn shape_factor_1_to_2() {
        check(
            "front.tire.shape_factor",
            |s, v| tyre(&mut s.front).shape_factor = v,
            &[1.0, 2.0],
            &[down(1.0), up(2.0)],
        );
        check(
            "rear.tire.shape_factor",
            |s, v| tyre(&mut s.rear).shape_factor = v,
            &[1.0, 2.0],
            &[down(1.0), up(2.0)],
        );
    }

    #[test]
    fn curvature_factor_minus_10_to_below_1() {
        check(
            "front.tire.curvature_factor",
            |s, v| tyre(&mut s.front).curvature_factor = v,
            &[-10.0, down(1.0)],
            &[down(-10.0), 1.0],
        );
        check(
            "rear.tire.curvature_factor",
            |s, v| tyre(&mut s.rear).curvature_factor = v,
            &[-10.0, down(1.0)],
            &[down(-10.0), 1.0],
        );
        let mut setup = base();
        tyre(&mut setup.front).curvature_factor = 1.0;
        assert_eq!(
            errors_of(&setup)[0].message,
            "must be at least -10 and less than 1 (got 1)"
        );
    }

    #[test]
    fn camber_slip_ratio_0_to_1() {
        check(
            "front.tire.camber_slip_ratio",
            |s, v| tyre(&mut s.front).camber_slip_ratio = v,
            &[0.0, 1.0],
            &[down(0.0), up(1.0)],
        );
        check(
            "rear.tire.camber_slip_ratio",
            |s, v| tyre(&mut s.rear).camber_slip_ratio = v,
            &[0.0, 1.0],
            &[down(0.0), up(1.0)],
        );
    }

    #[test]
    fn camber_grip_loss_0_to_30() {
        check(
            "front.tire.camber_grip_loss",
            |s, v| tyre(&mut s.front).camber_grip_loss = v,
            &[0.0, 30.0],
            &[down(0.0), up(30.0)],
        );
        check(
            "rear.tire.camber_grip_loss",
            |s, v| tyre(&mut s.rear).camber_grip_loss = v,
            &[0.0, 30.0],
            &[down(0.0), up(30.0)],
        );
    }

    #[test]
    fn camber_grip_loss_must_keep_peak_force_within_10_deg() {
        // Threshold 1/(10° in rad)² = 32.828… 1/rad², tested on the rule alone because
        // the 0–30 range already rejects every value that reaches it.
        let threshold = 1.0 / 10f64.to_radians().powi(2);
        let run = |mu: f64| {
            let mut report = Report::default();
            check_camber_grip_keeps_force(&mut report, "front.tire.camber_grip_loss", mu);
            report.errors
        };
        assert_eq!(run(threshold * 0.999_999), []);
        assert_eq!(run(30.0), []);
        assert_eq!(run(f64::NAN), [], "left to the range check");
        let at = run(threshold * 1.000_001);
        assert_eq!(paths(&at), ["front.tire.camber_grip_loss"]);
        assert!(at[0].message.contains("32.83"), "{}", at[0].message);
    }

    #[test]
    fn camber_grip_loss_40_gives_range_and_consistency_messages() {
        let mut setup = base();
        tyre(&mut setup.rear).camber_grip_loss = 40.0;
        let errors = errors_of(&setup);
        assert_eq!(
            paths(&errors),
            ["rear.tire.camber_grip_loss", "rear.tire.camber_grip_loss"]
        );
        assert_eq!(
            errors[0].message,
            "must be between 0 and 30 1/rad² (got 40)"
        );
        assert!(
            errors[1].message.starts_with(
                "makes the peak force factor 1 − μ_γ γ² reach zero within ±10° of camber"
            ),
            "{}",
            errors[1].message
        );
    }

    // ----- steering, aero, driveline ------------------------------------------------

    #[test]
    fn steering_ratio_0_02_to_1() {
        check(
            "steering.ratio",
            |s, v| s.steering.ratio = v,
            &[0.02, 1.0],
            &[down(0.02), up(1.0)],
        );
    }

    #[test]
    fn ackermann_minus_2_to_2() {
        check(
            "steering.ackermann",
            |s, v| s.steering.ackermann = v,
            &[-2.0, 2.0],
            &[down(-2.0), up(2.0)],
        );
    }

    #[test]
    fn air_density_0_5_to_1_5() {
        check(
            "aero.air_density",
            |s, v| s.aero.air_density = v,
            &[0.5, 1.5],
            &[down(0.5), up(1.5)],
        );
    }

    #[test]
    fn aero_areas_0_to_10() {
        check(
            "aero.front_downforce_area",
            |s, v| s.aero.front_downforce_area = v,
            &[0.0, 1e1],
            &[down(0.0), up(1e1)],
        );
        check(
            "aero.rear_downforce_area",
            |s, v| s.aero.rear_downforce_area = v,
            &[0.0, 10.0],
            &[down(0.0), up(10.0)],
        );
        check(
            "aero.drag_area",
            |s, v| s.aero.drag_area = v,
            &[0.0, 10.0],
            &[down(0.0), up(10.0)],
        );
    }

    #[test]
    fn rolling_radius_0_1_to_1_m() {
        check(
            "driveline.rolling_radius",
            |s, v| s.driveline.rolling_radius = v,
            &[0.1, 1.0],
            &[down(0.1), up(1.0)],
        );
    }

    #[test]
    fn limited_slip_efficiency_above_0_up_to_1() {
        check(
            "driveline.differential.efficiency",
            |s, v| set_diff(s, Some(v), None),
            &[up(0.0), 1.0],
            &[0.0, up(1.0)],
        );
    }

    #[test]
    fn limited_slip_sharpness_positive() {
        check(
            "driveline.differential.sharpness",
            |s, v| set_diff(s, None, Some(v)),
            &[up(0.0), 1e6],
            &[0.0, up(1e6)],
        );
    }

    #[test]
    fn open_and_locked_differentials_have_nothing_to_check() {
        for differential in [Differential::Open, Differential::Locked] {
            let mut setup = base();
            setup.driveline.differential = differential;
            assert_eq!(validate(&setup), Ok(()));
        }
    }

    // ----- all at once ------------------------------------------------------------

    #[test]
    fn reports_all_fields() {
        let mut setup = base();
        setup.mass = 20.0;
        tyre(&mut setup.front).friction = 5.0;
        setup.rear.static_toe_deg = -6.0;
        setup.aero.drag_area = -1.0;
        set_diff(&mut setup, Some(0.0), None);
        assert_eq!(
            paths(&errors_of(&setup)),
            [
                "mass",
                "front.tire.friction",
                "rear.static_toe_deg",
                "aero.drag_area",
                "driveline.differential.efficiency",
            ]
        );
    }

    #[test]
    fn non_finite_values_are_rejected_everywhere() {
        let mut setup = base();
        setup.yaw_inertia = f64::NAN;
        setup.front.tyre_radial_stiffness = Some(f64::INFINITY);
        setup.front.camber_arm = Some(f64::NAN);
        tyre(&mut setup.rear).curvature_factor = f64::NEG_INFINITY;
        setup.steering.ackermann = f64::NAN;
        setup.aero.front_downforce_area = f64::INFINITY;
        set_diff(&mut setup, None, Some(f64::INFINITY));
        assert_eq!(
            paths(&errors_of(&setup)),
            [
                "yaw_inertia",
                "front.tire_radial_stiffness",
                "front.camber_arm",
                "rear.tire.curvature_factor",
                "steering.ackermann",
                "aero.front_downforce_area",
                "driveline.differential.sharpness",
            ]
        );
    }

    // ----- grid ----------------------------------------------------------------------

    fn grid() -> Grid {
        Grid {
            speeds: vec![20.0, 30.0, 40.0, 50.0],
            steer_deg: StepRange {
                from: 0.0,
                to: 12.0,
                step: 0.05,
            },
            steer_lines_deg: vec![1.0, 2.0],
            ay_levels: vec![5.0, 10.0],
        }
    }

    fn grid_errors(grid: &Grid) -> Vec<FieldError> {
        validate_grid(grid).err().unwrap_or_default()
    }

    /// Grid counterpart of [`check`].
    fn check_grid(path: &str, set: fn(&mut Grid, f64), accepted: &[f64], rejected: &[f64]) {
        for &value in accepted {
            let mut g = grid();
            set(&mut g, value);
            assert_eq!(
                validate_grid(&g),
                Ok(()),
                "{path} = {value} must be accepted"
            );
        }
        for &value in rejected.iter().chain(&[f64::NAN, f64::INFINITY]) {
            let mut g = grid();
            set(&mut g, value);
            let errors = grid_errors(&g);
            assert_eq!(paths(&errors), [path], "{path} = {value}: {errors:?}");
        }
    }

    #[test]
    fn base_grid_is_valid() {
        assert_eq!(validate_grid(&grid()), Ok(()));
    }

    #[test]
    fn speeds_must_not_be_empty() {
        let mut g = grid();
        g.speeds.clear();
        assert_eq!(paths(&grid_errors(&g)), ["speeds"]);
    }

    #[test]
    fn speeds_above_0_up_to_150() {
        check_grid(
            "speeds[0]",
            |g, v| g.speeds[0] = v,
            &[up(0.0)],
            &[0.0, -1.0],
        );
        check_grid("speeds[3]", |g, v| g.speeds[3] = v, &[150.0], &[up(150.0)]);
    }

    #[test]
    fn speeds_strictly_increasing() {
        let mut g = grid();
        g.speeds[3] = 40.0; // equal to speeds[2]
        let errors = grid_errors(&g);
        assert_eq!(paths(&errors), ["speeds[3]"]);
        assert!(errors[0].message.contains("increase strictly"));
        g.speeds[3] = 39.0;
        assert_eq!(paths(&grid_errors(&g)), ["speeds[3]"]);
        g.speeds[3] = up(40.0);
        assert_eq!(validate_grid(&g), Ok(()));
    }

    #[test]
    fn steer_from_non_negative() {
        check_grid(
            "steer_deg.from",
            |g, v| g.steer_deg.from = v,
            &[0.0, 11.0],
            &[down(0.0)],
        );
    }

    #[test]
    fn steer_to_above_from() {
        check_grid(
            "steer_deg.to",
            |g, v| {
                g.steer_deg.from = 2.0;
                g.steer_deg.to = v;
            },
            &[up(2.0)],
            &[2.0, 1.0],
        );
    }

    #[test]
    fn steer_to_at_most_45() {
        check_grid(
            "steer_deg.to",
            |g, v| g.steer_deg.to = v,
            &[45.0],
            &[up(45.0)],
        );
    }

    #[test]
    fn steer_step_positive_and_at_most_the_largest_span() {
        check_grid(
            "steer_deg.step",
            |g, v| g.steer_deg.step = v,
            &[12.0, 45.0],
            &[0.0, -0.05, up(45.0)],
        );
    }

    #[test]
    fn steer_step_at_least_a_ten_thousandth_of_the_largest_span() {
        // At most 10 001 steer values per line whatever the span.
        check_grid(
            "steer_deg.step",
            |g, v| g.steer_deg.step = v,
            &[0.0045],
            &[down(0.0045), 0.0012],
        );
        let full = StepRange {
            from: 0.0,
            to: 45.0,
            step: STEER_STEP.lo.value().0.expect("a minimum"),
        };
        assert_eq!(full.values().len(), 10_001);
    }

    #[test]
    fn steer_lines_within_0_to_45() {
        check_grid(
            "steer_lines_deg[1]",
            |g, v| g.steer_lines_deg[1] = v,
            &[0.0, 45.0],
            &[down(0.0), up(45.0)],
        );
    }

    #[test]
    fn ay_levels_above_0_up_to_100() {
        check_grid(
            "ay_levels[0]",
            |g, v| g.ay_levels[0] = v,
            &[up(0.0), 100.0],
            &[0.0, up(100.0)],
        );
    }

    #[test]
    fn grid_reports_all_fields() {
        let g = Grid {
            speeds: vec![10.0, 200.0, 5.0],
            steer_deg: StepRange {
                from: -1.0,
                to: 50.0,
                step: 0.0,
            },
            steer_lines_deg: vec![f64::NAN],
            ay_levels: vec![1.0, -2.0],
        };
        assert_eq!(
            paths(&grid_errors(&g)),
            [
                "speeds[1]",
                "speeds[2]",
                "steer_deg.from",
                "steer_deg.to",
                "steer_deg.step",
                "steer_lines_deg[0]",
                "ay_levels[1]",
            ]
        );
    }

    #[test]
    fn step_range_values_end_exactly_at_to() {
        let values = StepRange {
            from: 0.0,
            to: 12.0,
            step: 0.05,
        }
        .values();
        assert_eq!(values.len(), 241);
        assert_eq!(values[0], 0.0);
        assert_eq!(values[240], 12.0);
        assert!(values.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn step_range_values_stop_before_an_off_grid_end() {
        let values = StepRange {
            from: 1.0,
            to: 2.5,
            step: 1.0,
        }
        .values();
        assert_eq!(values, [1.0, 2.0]);
    }
}
