//! The body of `/v1/sweep`: a car, one or two set-up fields each with the values to
//! try, speeds and a steer range; validated into one set-up per combination of values
//! (issue 11, item 4). A combination whose set-up breaks a rule (a roll centre above
//! the centre of mass, say) keeps its own errors; the others are still computed.

use serde::Deserialize;
use serde_json::Value;
use utoipa::ToSchema;

use super::body::{CarMembers, SetUpPatch, Speeds, SteerRange, parse_body};
use super::map::{LONGITUDINAL_ACCELERATION, MAX_SPEEDS, default_grid};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, ListRule, Ruled};
use super::validate::Report;
use super::{FieldError, Range, RequestError, SetUpError, from_value, validate_grid};
use crate::model::tyre::SCALING_NAMES;
use crate::setup::{Grid, SetUp, StepRange};

/// Fields a sweep may vary at once.
pub const FIELDS: std::ops::RangeInclusive<usize> = 1..=2;
/// Most combinations of values (the product of the fields' value counts).
pub const MAX_COMBINATIONS: usize = 2_000;
/// Most limit lines (combinations × speeds) one sweep may ask for.
pub const MAX_LINES: usize = 20_000;
/// A swept value: any finite number (the set-up's own rules judge each combination).
const VALUE: Range = Range::between(-1e12, 1e12, "");

/// Body of `POST /v1/sweep`. Give exactly one of `setup` and `preset` (the preset
/// optionally with a `patch`); `speeds` and `steer_deg` default to the preset's grid
/// (the `formula` grid for a custom set-up).
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// The fields varied, one or two: every combination of their values is computed
    /// (at most 2000 combinations, and at most 20000 lines of combinations × speeds).
    pub fields: Vec<SweepField>,
    /// Speeds of the limit lines, m/s.
    pub speeds: Option<Speeds>,
    /// Road-wheel steer range of every line, deg (only its end matters: the limit
    /// is looked for up to it).
    pub steer_deg: Option<SteerRange>,
    /// Pseudo longitudinal acceleration a_x^p, m/s²; default 0.
    #[serde(rename = "longitudinal_acceleration")]
    #[schema(rename = "longitudinal_acceleration")]
    pub ax_pseudo: Option<f64>,
}

/// One swept field.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct SweepField {
    /// The field's path in the set-up, dot-separated JSON names
    /// (`rear.roll_stiffness`, `aero.front_downforce_area`, `front.tire.friction`): a
    /// number of the set-up (or a member left null, such as `front.camber_arm`).
    pub path: String,
    /// The values to try, in the field's unit (1 to 2000).
    pub values: Vec<f64>,
}

impl Ruled for SweepBody {
    const COMPONENT: &'static str = "SweepBody";
    const RULES: &'static [FieldRule<Self>] = &[FieldRule {
        name: "longitudinal_acceleration",
        range: LONGITUDINAL_ACCELERATION,
        get: |b| b.ax_pseudo,
    }];
}

impl Ruled for SweepField {
    const COMPONENT: &'static str = "SweepField";
    const RULES: &'static [FieldRule<Self>] = &[];
    const LISTS: &'static [ListRule<Self>] = &[ListRule {
        name: "values",
        min_items: 1,
        max_items: MAX_COMBINATIONS,
        item: VALUE,
        get: |f| Some(&f.values),
    }];
}

/// One combination of values and its set-up.
#[derive(Clone, Debug, PartialEq)]
pub struct Combination {
    /// One value per field, in the fields' order.
    pub values: Vec<f64>,
    /// The set-up with those values, or every rule it breaks (paths in the set-up,
    /// `setup.rear.roll_center_height`).
    pub setup: Result<SetUp, Vec<FieldError>>,
}

/// A validated sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedSweep {
    /// The fields' paths, as given.
    pub paths: Vec<String>,
    /// Each field's values, as given.
    pub values: Vec<Vec<f64>>,
    /// Every combination, the first field's values outermost.
    pub combinations: Vec<Combination>,
    /// Speeds, m/s.
    pub speeds: Vec<f64>,
    /// Steer grid, deg (its last value is where each line's search ends).
    pub steer_deg: StepRange,
    /// a_x^p, m/s².
    pub ax_pseudo: f64,
    /// The saved version the set-up is (or was patched from).
    pub saved: Option<SavedRef>,
}

impl ValidatedSweep {
    /// Limit lines asked for: combinations with a valid set-up × speeds.
    pub fn line_count(&self) -> usize {
        self.combinations.iter().filter(|c| c.setup.is_ok()).count() * self.speeds.len()
    }
}

/// A `/v1/sweep` body read and validated.
pub fn parse_sweep(body: Value, saved: &SavedSetUps) -> Result<ValidatedSweep, RequestError> {
    parse_body::<SweepBody>(body)?.validate(saved)
}

impl SweepBody {
    /// Every range and consistency error of the body; then one set-up per combination.
    pub fn validate(self, saved: &SavedSetUps) -> Result<ValidatedSweep, RequestError> {
        let mut report = Report::default();
        report.rules("", &self);
        let count = self.fields.len();
        if !FIELDS.contains(&count) {
            report.push(
                "fields",
                format!(
                    "give {} or {} fields to sweep (got {count})",
                    FIELDS.start(),
                    FIELDS.end()
                ),
            );
        }
        for (k, field) in self.fields.iter().enumerate() {
            report.rules(&format!("fields[{k}]"), field);
        }
        if count == 2 && self.fields[0].path == self.fields[1].path {
            report.push("fields[1].path", "sweep two different fields");
        }
        let combinations: usize = self.fields.iter().map(|f| f.values.len()).product();
        if combinations > MAX_COMBINATIONS {
            report.push(
                "fields",
                format!("at most {MAX_COMBINATIONS} combinations of values (got {combinations})"),
            );
        }
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        let defaults = default_grid(car.as_ref());
        let speeds = match self.speeds {
            Some(speeds) => speeds.values("speeds", MAX_SPEEDS, &mut report),
            None => Some(defaults.speeds.clone()),
        };
        let steer_deg: StepRange = self.steer_deg.map_or(defaults.steer_deg, Into::into);
        let grid = Grid {
            speeds: speeds.clone().unwrap_or_default(),
            steer_deg: steer_deg.clone(),
            steer_lines_deg: vec![],
            ay_levels: vec![],
        };
        if speeds.is_some()
            && let Err(errors) = validate_grid(&grid)
        {
            report.absorb_new(errors);
        }
        if let Some(speeds) = &speeds
            && combinations.saturating_mul(speeds.len()) > MAX_LINES
        {
            report.push(
                "speeds",
                format!(
                    "at most {MAX_LINES} lines of combinations × speeds (got {combinations} × {})",
                    speeds.len()
                ),
            );
        }
        let base = match &car {
            Some(car) => Some(
                serde_json::to_value(&car.setup)
                    .map_err(|e| RequestError::Internal(format!("serialising the set-up: {e}")))?,
            ),
            None => None,
        };
        let sweepable = sweepable_paths();
        for (k, field) in self.fields.iter().enumerate() {
            let path = format!("fields[{k}].path");
            if !sweepable.contains(&field.path) {
                report.push(
                    path,
                    format!(
                        "`{}` is not a number of any set-up (dot-separated JSON names, like `rear.roll_stiffness`; the document lists them)",
                        field.path
                    ),
                );
            } else if let Some(base) = &base
                && let Err(message) = slot(base, &field.path)
            {
                report.push(path, message);
            }
        }
        report.finish().map_err(RequestError::Invalid)?;
        let Some(base) = base else {
            return Err(RequestError::Internal("a sweep without a car".to_owned()));
        };
        let paths: Vec<String> = self.fields.iter().map(|f| f.path.clone()).collect();
        let combinations = value_combinations(&self.fields)
            .into_iter()
            .map(|values| {
                let setup = with_values(&base, &paths, &values);
                Combination { values, setup }
            })
            .collect();
        Ok(ValidatedSweep {
            paths,
            values: self.fields.into_iter().map(|f| f.values).collect(),
            combinations,
            speeds: speeds.unwrap_or_default(),
            steer_deg,
            ax_pseudo: self.ax_pseudo.unwrap_or(0.0),
            saved: car.and_then(|car| car.saved),
        })
    }
}

/// Every combination of the fields' values, the first field outermost.
fn value_combinations(fields: &[SweepField]) -> Vec<Vec<f64>> {
    fields.iter().fold(vec![vec![]], |acc, field| {
        acc.iter()
            .flat_map(|prefix| {
                field.values.iter().map(move |&v| {
                    let mut c = prefix.clone();
                    c.push(v);
                    c
                })
            })
            .collect()
    })
}

/// Checks that `path` names a number (or a null member) of the set-up `base`, or an
/// option its Magic Formula tyre leaves out (`front.tire.pressure`,
/// `rear.tire.scaling.LMUY`).
fn slot(base: &Value, path: &str) -> Result<(), String> {
    match base.pointer(&pointer(path)) {
        Some(Value::Number(_) | Value::Null) => Ok(()),
        Some(_) => Err(format!("`{path}` is not a number of the set-up")),
        None if magic_formula_option(base, path) => Ok(()),
        None => Err(format!(
            "the set-up has no field `{path}` (its tyre model or differential has other members)"
        )),
    }
}

/// `path` is `<axle>.tire.pressure` or `<axle>.tire.scaling.<name>` of an axle whose
/// tyre is a Magic Formula one.
fn magic_formula_option(base: &Value, path: &str) -> bool {
    let segments: Vec<&str> = path.split('.').collect();
    let option = matches!(
        segments.as_slice(),
        [_, "tire", "pressure"] | [_, "tire", "scaling", _]
    );
    option
        && base
            .pointer(&format!("/{}/tire/model", segments[0]))
            .and_then(Value::as_str)
            == Some("magic_formula")
}

/// Puts `value` at `path` in `target`, making the objects on the way (a tyre's
/// `scaling` that the set-up left out).
fn put(target: &mut Value, path: &str, value: f64) {
    let mut node = target;
    let mut segments = path.split('.').peekable();
    while let Some(segment) = segments.next() {
        let Value::Object(members) = node else {
            return;
        };
        if segments.peek().is_none() {
            members.insert(segment.to_owned(), Value::from(value));
            return;
        }
        node = members
            .entry(segment.to_owned())
            .or_insert_with(|| Value::Object(serde_json::Map::new()));
    }
}

/// `rear.roll_stiffness` → `/rear/roll_stiffness`.
fn pointer(path: &str) -> String {
    path.split('.').fold(String::new(), |mut p, segment| {
        p.push('/');
        p.push_str(&segment.replace('~', "~0").replace('/', "~1"));
        p
    })
}

/// The set-up `base` with `values` at `paths` (each checked by [`slot`]), validated;
/// its errors say which values made them.
fn with_values(base: &Value, paths: &[String], values: &[f64]) -> Result<SetUp, Vec<FieldError>> {
    let mut merged = base.clone();
    for (path, &value) in paths.iter().zip(values) {
        put(&mut merged, path, value);
    }
    let note = paths
        .iter()
        .zip(values)
        .map(|(p, v)| format!("{p} = {v}"))
        .collect::<Vec<_>>()
        .join(", ");
    let annotated = |e: FieldError| {
        let e = e.within("setup");
        FieldError {
            message: format!("{} (with {note})", e.message),
            ..e
        }
    };
    match from_value(merged) {
        Ok(setup) => Ok(setup),
        Err(SetUpError::Structure(e)) => Err(vec![annotated(e)]),
        Err(SetUpError::Invalid(errors)) => Err(errors.into_iter().map(annotated).collect()),
        Err(other) => Err(vec![annotated(FieldError::new("", other.to_string()))]),
    }
}

/// Every path a sweep may name in some set-up, computed once: the numbers (and null
/// members) of the presets' set-ups, which between them hold every tyre model and
/// differential. Which of them a given set-up has depends on its tyre model and
/// differential.
pub fn sweepable_paths() -> &'static [String] {
    static PATHS: std::sync::LazyLock<Vec<String>> = std::sync::LazyLock::new(presets_paths);
    &PATHS
}

/// [`sweepable_paths`], computed: the presets serialised and walked.
fn presets_paths() -> Vec<String> {
    fn walk(value: &Value, prefix: &str, out: &mut std::collections::BTreeSet<String>) {
        match value {
            Value::Object(members) => {
                for (name, member) in members {
                    walk(member, &super::rules::join(prefix, name), out);
                }
            }
            Value::Number(_) | Value::Null => {
                out.insert(prefix.to_owned());
            }
            _ => {}
        }
    }
    let mut paths = std::collections::BTreeSet::new();
    for preset in crate::setup::presets() {
        if let Ok(value) = serde_json::to_value(&preset.setup) {
            walk(&value, "", &mut paths);
        }
    }
    // A Magic Formula tyre's options that a set-up may leave out (its file's pressure,
    // the file's λ).
    for axle in ["front", "rear"] {
        paths.insert(format!("{axle}.tire.pressure"));
        for name in SCALING_NAMES {
            paths.insert(format!("{axle}.tire.scaling.{name}"));
        }
    }
    paths.into_iter().collect()
}

/// `fields` as `minItems`/`maxItems` and each path as one of [`sweepable_paths`] in
/// the document.
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::Schema;
    super::setup_rules::apply::<SweepBody>(doc);
    super::setup_rules::apply::<SweepField>(doc);
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut("SweepBody")
        && let Some(RefOr::T(Schema::Array(fields))) = body.properties.get_mut("fields")
    {
        fields.min_items = Some(*FIELDS.start());
        fields.max_items = Some(*FIELDS.end());
    }
    if let Some(RefOr::T(Schema::Object(field))) = components.schemas.get_mut("SweepField")
        && let Some(RefOr::T(Schema::Object(path))) = field.properties.get_mut("path")
    {
        path.enum_values = Some(
            sweepable_paths()
                .iter()
                .map(|p| Value::from(p.as_str()))
                .collect(),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn combinations_take_the_first_field_outermost() {
        let fields = [
            SweepField {
                path: "a".into(),
                values: vec![1.0, 2.0],
            },
            SweepField {
                path: "b".into(),
                values: vec![10.0, 20.0, 30.0],
            },
        ];
        let c = value_combinations(&fields);
        assert_eq!(c.len(), 6);
        assert_eq!(c[0], vec![1.0, 10.0]);
        assert_eq!(c[2], vec![1.0, 30.0]);
        assert_eq!(c[3], vec![2.0, 10.0]);
    }

    #[test]
    fn a_combination_breaking_a_rule_keeps_its_errors() {
        let s = parse_sweep(
            json!({
                "preset": "gp2",
                "fields": [{"path": "rear.roll_center_height", "values": [0.05, 5.0]}],
                "speeds": [30, 50]
            }),
            &SavedSetUps::default(),
        )
        .expect("valid");
        assert!(s.combinations[0].setup.is_ok());
        let errors = s.combinations[1].setup.as_ref().expect_err("above the cg");
        assert!(
            errors
                .iter()
                .any(|e| e.path == "setup.rear.roll_center_height"
                    && e.message.contains("rear.roll_center_height = 5")),
            "{errors:?}"
        );
        assert_eq!(s.line_count(), 2);
    }

    /// A Magic Formula tyre's pressure and λ may be swept though the preset leaves
    /// them out; on a section 4 tyre they are refused.
    #[test]
    fn magic_formula_options_left_out_can_be_swept() {
        let s = parse_sweep(
            json!({
                "preset": "gp2-mf",
                "fields": [{"path": "rear.tire.pressure", "values": [150000, 180000]},
                           {"path": "front.tire.scaling.LMUY", "values": [0.9]}],
                "speeds": [40]
            }),
            &SavedSetUps::default(),
        )
        .expect("valid");
        let setup = s.combinations[1].setup.as_ref().expect("a valid set-up");
        let rear = serde_json::to_value(&setup.rear).expect("JSON");
        assert_eq!(rear["tire"]["pressure"], 180000.0);
        let front = serde_json::to_value(&setup.front).expect("JSON");
        assert_eq!(front["tire"]["scaling"]["LMUY"], 0.9);
        let e = parse_sweep(
            json!({
                "preset": "gp2",
                "fields": [{"path": "rear.tire.pressure", "values": [150000]}]
            }),
            &SavedSetUps::default(),
        )
        .expect_err("a section 4 tyre has no pressure");
        assert!(
            matches!(&e, RequestError::Invalid(f) if f[0].path == "fields[0].path"),
            "{e:?}"
        );
    }

    #[test]
    fn unknown_and_non_numeric_paths_are_refused() {
        let e = parse_sweep(
            json!({
                "preset": "gp2",
                "fields": [{"path": "rear.no_such", "values": [1]}, {"path": "rear", "values": [1]}]
            }),
            &SavedSetUps::default(),
        )
        .expect_err("bad paths");
        let RequestError::Invalid(fields) = e else {
            panic!("{e:?}")
        };
        let paths: Vec<&str> = fields.iter().map(|f| f.path.as_str()).collect();
        assert_eq!(paths, ["fields[0].path", "fields[1].path"]);
    }

    #[test]
    fn too_many_combinations_or_lines_are_refused() {
        let values: Vec<f64> = (0..50).map(f64::from).collect();
        let e = parse_sweep(
            json!({
                "preset": "gp2",
                "fields": [{"path": "mass", "values": values}, {"path": "cg_height", "values": values}]
            }),
            &SavedSetUps::default(),
        )
        .expect_err("2500 combinations");
        assert!(
            matches!(&e, RequestError::Invalid(f) if f[0].path == "fields"),
            "{e:?}"
        );
        let e = parse_sweep(
            json!({
                "preset": "gp2",
                "fields": [{"path": "mass", "values": values}],
                "speeds": {"from": 10, "to": 100, "step": 0.2}
            }),
            &SavedSetUps::default(),
        )
        .expect_err("50 × 451 lines");
        assert!(
            matches!(&e, RequestError::Invalid(f) if f[0].path == "speeds"),
            "{e:?}"
        );
    }
}
