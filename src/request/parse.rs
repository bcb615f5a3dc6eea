//! JSON → validated [`SetUp`], with errors that name the offending field.
//!
//! Three stages, each with its own error: the text must be JSON
//! ([`SetUpError::Syntax`]), the JSON must have the shape of a set-up
//! ([`SetUpError::Structure`], the first mismatch, with its path), and the set-up must
//! pass [`validate`] ([`SetUpError::Invalid`], every violation).

use serde::Deserialize as _;

use super::rules::FieldError;
use super::tyre::TyreObjectError;
use super::validate::validate;
use crate::setup::{Differential, SetUp};

/// Why a set-up was rejected.
#[derive(Debug, thiserror::Error)]
pub enum SetUpError {
    /// The text is not JSON. `line` and `column` are 1-based and point at the
    /// offending character (for truncated input, at the end of the text).
    #[error("malformed JSON at line {line}, column {column}: {message}")]
    Syntax {
        /// Line of the error, from 1.
        line: usize,
        /// Column of the error, from 1 (counted in bytes, as serde_json does); 0 when
        /// the input ends before its first line has a character (an empty input).
        column: usize,
        /// What the parser expected, without the position.
        message: String,
    },
    /// The JSON is not shaped like a set-up: a wrong type, an unknown or a missing
    /// field. Only the first such mismatch is known (deserialisation stops there).
    #[error("set-up does not match the schema: {0}")]
    Structure(FieldError),
    /// The set-up is well formed but breaks range or consistency rules; all of them.
    #[error("invalid set-up: {}", join(.0))]
    Invalid(Vec<FieldError>),
}

/// Parses and validates a set-up from JSON text. Missing optional fields get the
/// defaults of model.md section 2; paths in errors are relative to the set-up
/// (`front.tire.friction`).
pub fn parse_setup(json: &str) -> Result<SetUp, SetUpError> {
    // Going through `Value` keeps one deserialisation path for text and for a nested
    // object (`from_value`), and lets `check_differential_keys` see the raw keys.
    let value: serde_json::Value = serde_json::from_str(json).map_err(syntax_error)?;
    from_value(value)
}

/// Deserialises and validates a set-up from an already parsed JSON value (for
/// instance the `setup` member of a request). Paths in errors are relative to the
/// value; a caller that nests it prefixes its own path (`setup.`).
pub fn from_value(value: serde_json::Value) -> Result<SetUp, SetUpError> {
    precheck_shape(&value)?;
    // Kept to report a tyre object's problems at their own paths (below); a clone,
    // so each file is still read only once when the set-up is good.
    let tyres = [
        ("front", value.pointer("/front/tire").cloned()),
        ("rear", value.pointer("/rear/tire").cloned()),
    ];
    let setup: SetUp = match serde_path_to_error::deserialize(value) {
        Ok(setup) => setup,
        Err(err) => {
            let located = err.path().to_string();
            let at_a_tyre = tyres
                .iter()
                .any(|(axle, _)| located == format!("{axle}.tire"));
            return Err(at_a_tyre
                .then(|| tyre_problems(tyres))
                .flatten()
                .unwrap_or_else(|| structure_error(err)));
        }
    };
    validate(&setup).map_err(SetUpError::Invalid)?;
    Ok(setup)
}

/// What serde's derived types would let through in a set-up (an array anywhere, taken
/// by position, and keys of a differential without parameters), and the problems of
/// its tyre objects at their own paths (`front.tire.tir: line 206: …`), which serde
/// would report as one error at the tyre object: a tyre object's first shape error, or
/// every problem of both tyres' files and options. Paths are relative to the set-up.
///
/// The tyre objects are read here and again when the set-up is deserialised; the
/// second read finds the parsed file in [`super::tyre`]'s cache, so each file is
/// parsed once.
pub(crate) fn precheck_setup(value: &serde_json::Value) -> Result<(), Vec<FieldError>> {
    let structure = |e| match e {
        SetUpError::Structure(e) => vec![e],
        SetUpError::Invalid(errors) => errors,
        other => vec![FieldError::new("", other.to_string())],
    };
    precheck_shape(value).map_err(structure)?;
    let tyres =
        ["front", "rear"].map(|axle| (axle, value.get(axle).and_then(|a| a.get("tire")).cloned()));
    tyre_problems(tyres).map_or(Ok(()), |e| Err(structure(e)))
}

/// An array anywhere, or keys of a differential without parameters.
fn precheck_shape(value: &serde_json::Value) -> Result<(), SetUpError> {
    reject_arrays(value, "")?;
    check_differential_keys(value)
}

/// The problems of the tyre objects `(axle, object)` read on their own (model.md
/// section 12), at their paths: the first shape error as such, else every problem of
/// both; `None` when both read.
fn tyre_problems(tyres: [(&str, Option<serde_json::Value>); 2]) -> Option<SetUpError> {
    let mut invalid = Vec::new();
    for (axle, value) in tyres {
        let prefix = format!("{axle}.tire");
        match value.map(super::tyre::read) {
            Some(Err(TyreObjectError::Shape(e))) => {
                return Some(SetUpError::Structure(e.within(&prefix)));
            }
            Some(Err(TyreObjectError::Invalid(errors))) => {
                invalid.extend(errors.into_iter().map(|e| e.within(&prefix)));
            }
            _ => {}
        }
    }
    (!invalid.is_empty()).then_some(SetUpError::Invalid(invalid))
}

/// serde's derived structs also accept a JSON array, matched to the fields by
/// position, so `"front": [1.5, 0.03, …]` would be taken for an axle. A set-up has no
/// list-valued field, so any array is a mistake: report the first, with its path.
fn reject_arrays(value: &serde_json::Value, path: &str) -> Result<(), SetUpError> {
    match value {
        serde_json::Value::Array(_) => Err(SetUpError::Structure(FieldError::new(
            path,
            "invalid type: array, a set-up has no lists (objects are keyed by field name)",
        ))),
        serde_json::Value::Object(members) => members
            .iter()
            .try_for_each(|(key, member)| reject_arrays(member, &join_path(path, key))),
        _ => Ok(()),
    }
}

/// `parent.key`, or `key` at the root.
fn join_path(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_owned()
    } else {
        format!("{parent}.{key}")
    }
}

/// serde ignores extra keys of a unit variant of an internally tagged enum even with
/// `deny_unknown_fields` (`{"type": "open", "efficiency": 0.4}` is accepted), which
/// would silently drop a user's intended limited slip. Reject such keys here.
fn check_differential_keys(value: &serde_json::Value) -> Result<(), SetUpError> {
    let Some(differential) = value
        .get("driveline")
        .and_then(|driveline| driveline.get("differential"))
        .and_then(|differential| differential.as_object())
    else {
        return Ok(()); // Absent or mistyped: serde reports it with its path.
    };
    let Some(tag) = differential.get("type") else {
        return Ok(()); // serde reports the missing `type`.
    };
    // Deserialising the tag alone succeeds exactly for the variants without
    // parameters (a limited slip misses its `efficiency`), whatever they are named.
    let tag_only = serde_json::json!({ "type": tag });
    if Differential::deserialize(tag_only).is_err() {
        return Ok(()); // Has parameters, which serde checks, or a bad `type`.
    }
    match differential.keys().find(|key| key.as_str() != "type") {
        Some(key) => Err(SetUpError::Structure(FieldError::new(
            format!("driveline.differential.{key}"),
            format!("unknown field `{key}`: a differential of this type has no parameters"),
        ))),
        None => Ok(()),
    }
}

/// A failure of `serde_json::from_str` into `Value`. `Value` accepts any JSON, so
/// this is always a syntax or end-of-input error (`classify()` says so; numbers out of
/// range and too deep nesting count as syntax too), never a data error.
fn syntax_error(err: serde_json::Error) -> SetUpError {
    SetUpError::Syntax {
        line: err.line(),
        column: err.column(),
        message: message_without_position(&err),
    }
}

/// A type, unknown-field or missing-field mismatch, located by `serde_path_to_error`.
fn structure_error(err: serde_path_to_error::Error<serde_json::Error>) -> SetUpError {
    let message = message_without_position(err.inner());
    let path = field_path(&err.path().to_string(), &message);
    SetUpError::Structure(FieldError::new(path, message))
}

/// The error's own message, without serde_json's " at line L column C" suffix.
pub(crate) fn message_without_position(err: &serde_json::Error) -> String {
    let full = err.to_string();
    let suffix = format!(" at line {} column {}", err.line(), err.column());
    match full.strip_suffix(&suffix) {
        Some(message) if err.line() != 0 => message.to_owned(),
        _ => full,
    }
}

/// The path of the offending field. `serde_path_to_error` stops at the enclosing
/// object for a missing field (and for any error inside the internally tagged
/// differential, which serde buffers), so append the field that serde's message
/// names: "missing field `nominal_load`" at `front.tire` → `front.tire.nominal_load`.
pub(crate) fn field_path(located: &str, message: &str) -> String {
    // The crate writes the root as ".".
    let located = if located == "." { "" } else { located };
    let Some(field) = named_field(message) else {
        return located.to_owned();
    };
    let already_there = located == field || located.ends_with(&format!(".{field}"));
    match (located.is_empty(), already_there) {
        (_, true) => located.to_owned(),
        (true, false) => field.to_owned(),
        (false, false) => format!("{located}.{field}"),
    }
}

/// The field named by serde's "missing field `x`", "unknown field `x`, …" or
/// "duplicate field `x`" messages.
fn named_field(message: &str) -> Option<&str> {
    ["missing field `", "unknown field `", "duplicate field `"]
        .iter()
        .find_map(|prefix| message.strip_prefix(prefix))
        .and_then(|rest| rest.split_once('`'))
        .map(|(field, _)| field)
}

/// Display of [`SetUpError::Invalid`]: "path: message; path: message".
fn join(errors: &[FieldError]) -> String {
    let parts: Vec<String> = errors.iter().map(FieldError::to_string).collect();
    parts.join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::schema::{Aero, Steering};
    use serde_json::json;

    /// The smallest accepted set-up: only the fields without defaults.
    fn minimal() -> serde_json::Value {
        let axle = json!({
            "track": 1.5,
            "roll_center_height": 0.03,
            "roll_stiffness": 100000.0,
            "tire": {
                "nominal_load": 3000.0,
                "friction": 1.6,
                "slip_stiffness": 90000.0
            }
        });
        json!({
            "name": "minimal",
            "mass": 700.0,
            "yaw_inertia": 900.0,
            "cg_height": 0.3,
            "wheelbase": 3.0,
            "front_weight_fraction": 0.45,
            "front": axle,
            "rear": axle,
            "driveline": {
                "rolling_radius": 0.33,
                "differential": { "type": "open" }
            }
        })
    }

    /// `minimal()` with `edit` applied, as text.
    fn edited(edit: impl FnOnce(&mut serde_json::Value)) -> String {
        let mut value = minimal();
        edit(&mut value);
        value.to_string()
    }

    /// The path of the structure error that `json` must produce.
    fn structure_path(json: &str) -> String {
        match parse_setup(json) {
            Err(SetUpError::Structure(error)) => error.path,
            other => panic!("expected a structure error, got {other:?}"),
        }
    }

    #[test]
    fn minimal_set_up_gets_the_defaults() {
        let setup = parse_setup(&minimal().to_string()).expect("minimal set-up is valid");
        assert_eq!(
            setup.steering,
            Steering {
                ratio: 1.0,
                ackermann: 0.0
            }
        );
        assert_eq!(
            setup.aero,
            Aero {
                air_density: 1.225,
                front_downforce_area: 0.0,
                rear_downforce_area: 0.0,
                drag_area: 0.0
            }
        );
        for axle in [&setup.front, &setup.rear] {
            assert_eq!(axle.tyre_radial_stiffness, None);
            assert_eq!(axle.camber_arm, None);
            assert_eq!(axle.static_camber_deg, 0.0);
            assert_eq!(axle.static_toe_deg, 0.0);
            assert_eq!(axle.roll_steer, 0.0);
            let tyre = axle.tyre.theoretical_slip().expect("a section 4 tyre");
            assert_eq!(tyre.model, None);
            assert_eq!(tyre.friction_load_exponent, 0.0);
            assert_eq!(tyre.stiffness_peak_load_ratio, 3.0);
            assert_eq!(tyre.shape_factor, 1.5);
            assert_eq!(tyre.curvature_factor, 0.0);
            assert_eq!(tyre.camber_slip_ratio, 0.0);
            assert_eq!(tyre.camber_grip_loss, 0.0);
        }
    }

    #[test]
    fn limited_slip_sharpness_defaults_to_1000() {
        let json = edited(|v| {
            v["driveline"]["differential"] = json!({"type": "limited_slip", "efficiency": 0.5});
        });
        let setup = parse_setup(&json).expect("valid limited slip");
        assert_eq!(
            setup.driveline.differential,
            Differential::LimitedSlip {
                efficiency: 0.5,
                sharpness: 1000.0
            }
        );
    }

    #[test]
    fn partial_steering_and_aero_objects_get_defaults_for_the_rest() {
        let json = edited(|v| {
            v["steering"] = json!({"ackermann": 0.5});
            v["aero"] = json!({"drag_area": 1.0});
        });
        let setup = parse_setup(&json).expect("valid");
        assert_eq!(setup.steering.ratio, 1.0);
        assert_eq!(setup.aero.air_density, 1.225);
        assert_eq!(setup.aero.drag_area, 1.0);
    }

    #[test]
    fn null_stiffness_and_camber_arm_mean_none() {
        let json = edited(|v| {
            v["front"]["tire_radial_stiffness"] = json!(null);
            v["front"]["camber_arm"] = json!(null);
            v["rear"]["tire_radial_stiffness"] = json!(250000.0);
        });
        let setup = parse_setup(&json).expect("valid");
        assert_eq!(setup.front.tyre_radial_stiffness, None);
        assert_eq!(setup.front.camber_arm, None);
        assert_eq!(setup.rear.tyre_radial_stiffness, Some(250_000.0));
    }

    #[test]
    fn syntax_error_gives_line_and_column() {
        // Line 3 lacks the comma after 700: the parser stops at the `"` of line 4.
        let json = "{\n  \"name\": \"x\",\n  \"mass\": 700\n  \"cg_height\": 0.3\n}";
        match parse_setup(json) {
            Err(SetUpError::Syntax {
                line,
                column,
                message,
            }) => {
                assert_eq!((line, column), (4, 3));
                assert_eq!(message, "expected `,` or `}`");
            }
            other => panic!("expected a syntax error, got {other:?}"),
        }
    }

    #[test]
    fn truncated_json_is_a_syntax_error() {
        let json = minimal().to_string();
        let truncated = &json[..json.len() - 1];
        assert!(matches!(
            parse_setup(truncated),
            Err(SetUpError::Syntax { line: 1, .. })
        ));
    }

    #[test]
    fn trailing_characters_are_a_syntax_error() {
        let json = format!("{} x", minimal());
        assert!(matches!(parse_setup(&json), Err(SetUpError::Syntax { .. })));
    }

    #[test]
    fn unknown_field_gives_its_path() {
        let json = edited(|v| v["front"]["tire"]["grip"] = json!(1.0));
        assert_eq!(structure_path(&json), "front.tire.grip");
    }

    #[test]
    fn unknown_top_level_field_gives_its_name() {
        let json = edited(|v| v["colour"] = json!("red"));
        assert_eq!(structure_path(&json), "colour");
    }

    #[test]
    fn wrong_type_gives_the_field_path() {
        let json = edited(|v| v["mass"] = json!("heavy"));
        match parse_setup(&json) {
            Err(SetUpError::Structure(error)) => {
                assert_eq!(error.path, "mass");
                assert_eq!(
                    error.message,
                    "invalid type: string \"heavy\", expected f64"
                );
            }
            other => panic!("expected a structure error, got {other:?}"),
        }
    }

    #[test]
    fn wrong_type_deep_down_gives_the_full_path() {
        let json = edited(|v| v["rear"]["tire"]["friction"] = json!([1.6]));
        assert_eq!(structure_path(&json), "rear.tire.friction");
    }

    #[test]
    fn missing_field_gives_object_path_plus_field() {
        let json = edited(|v| {
            v["front"]["tire"]
                .as_object_mut()
                .expect("tire is an object")
                .remove("nominal_load");
        });
        assert_eq!(structure_path(&json), "front.tire.nominal_load");
    }

    #[test]
    fn missing_top_level_field_gives_its_name() {
        let json = edited(|v| {
            v.as_object_mut().expect("object").remove("mass");
        });
        assert_eq!(structure_path(&json), "mass");
    }

    #[test]
    fn unknown_differential_type_gives_the_differential_path() {
        let json = edited(|v| v["driveline"]["differential"] = json!({"type": "torsen"}));
        let path = structure_path(&json);
        assert!(
            path == "driveline.differential" || path == "driveline.differential.type",
            "{path}"
        );
    }

    #[test]
    fn missing_differential_type_gives_the_type_path() {
        let json = edited(|v| v["driveline"]["differential"] = json!({}));
        assert_eq!(structure_path(&json), "driveline.differential.type");
    }

    #[test]
    fn missing_limited_slip_efficiency_gives_its_path() {
        let json = edited(|v| v["driveline"]["differential"] = json!({"type": "limited_slip"}));
        assert_eq!(structure_path(&json), "driveline.differential.efficiency");
    }

    #[test]
    fn unknown_limited_slip_parameter_gives_its_path() {
        let json = edited(|v| {
            v["driveline"]["differential"] =
                json!({"type": "limited_slip", "efficiency": 0.5, "preload": 20.0});
        });
        assert_eq!(structure_path(&json), "driveline.differential.preload");
    }

    #[test]
    fn parameters_on_an_open_or_locked_differential_are_rejected() {
        for kind in ["open", "locked"] {
            let json = edited(|v| {
                v["driveline"]["differential"] = json!({"type": kind, "efficiency": 0.4});
            });
            assert_eq!(structure_path(&json), "driveline.differential.efficiency");
        }
    }

    #[test]
    fn invalid_values_are_all_reported() {
        let json = edited(|v| {
            v["mass"] = json!(20.0);
            v["rear"]["tire"]["friction"] = json!(9.0);
            v["aero"] = json!({"air_density": 3.0});
        });
        match parse_setup(&json) {
            Err(SetUpError::Invalid(errors)) => {
                let paths: Vec<_> = errors.iter().map(|e| e.path.as_str()).collect();
                assert_eq!(paths, ["mass", "rear.tire.friction", "aero.air_density"]);
            }
            other => panic!("expected invalid, got {other:?}"),
        }
    }

    #[test]
    fn from_value_gives_paths_relative_to_the_set_up() {
        let mut request = json!({ "setup": minimal() });
        request["setup"]["front"]["tire"]["grip"] = json!(1.0);
        let setup = request["setup"].take();
        match from_value(setup) {
            Err(SetUpError::Structure(error)) => assert_eq!(error.path, "front.tire.grip"),
            other => panic!("expected a structure error, got {other:?}"),
        }
    }

    #[test]
    fn arrays_are_not_taken_for_objects() {
        // serde alone would accept the axle as a positional array.
        let json = edited(|v| {
            v["front"] = json!([1.5, 0.03, 100000.0, null, null, 0.0, 0.0, 0.0,
                {"nominal_load": 3000.0, "friction": 1.6, "slip_stiffness": 90000.0}]);
        });
        assert_eq!(structure_path(&json), "front");
        assert_eq!(structure_path("[]"), "");
    }

    #[test]
    fn from_value_of_a_non_object_has_an_empty_path() {
        match from_value(json!("a car")) {
            Err(SetUpError::Structure(error)) => assert_eq!(error.path, ""),
            other => panic!("expected a structure error, got {other:?}"),
        }
    }

    #[test]
    fn error_messages_display() {
        let syntax = parse_setup("{").expect_err("truncated");
        assert!(
            syntax
                .to_string()
                .starts_with("malformed JSON at line 1, column 1: "),
            "{syntax}"
        );
        let structure = parse_setup(&edited(|v| v["mass"] = json!("heavy"))).expect_err("type");
        assert_eq!(
            structure.to_string(),
            "set-up does not match the schema: mass: invalid type: string \"heavy\", \
             expected f64"
        );
        let invalid = parse_setup(&edited(|v| {
            v["mass"] = json!(20.0);
            v["wheelbase"] = json!(9.0);
        }))
        .expect_err("out of range");
        assert_eq!(
            invalid.to_string(),
            "invalid set-up: mass: must be between 50 and 5000 kg (got 20); \
             wheelbase: must be between 0.5 and 6 m (got 9)"
        );
    }

    #[test]
    fn tyre_problems_are_reported_at_their_paths() {
        let text = include_str!("../../tyres/MagicFormula61_Parameters.tir")
            .replace("PKY1                     =    -28.3155", "PKY1 = fast");
        let json = edited(|v| {
            v["front"]["tire"] = json!({"model": "magic_formula", "tir": text});
            v["rear"]["tire"] =
                json!({"model": "magic_formula", "tir_id": "mf61_sample", "pressure": 1e6});
        });
        match parse_setup(&json) {
            Err(SetUpError::Invalid(errors)) => {
                let paths: Vec<_> = errors.iter().map(|e| e.path.as_str()).collect();
                assert_eq!(paths, ["front.tire.tir", "rear.tire.pressure"]);
                assert!(
                    errors[0].message.contains(": PKY1 is not a number"),
                    "{}",
                    errors[0]
                );
                assert!(errors[0].message.starts_with("line 206: "), "{}", errors[0]);
            }
            other => panic!("expected invalid, got {other:?}"),
        }
        // A shape error inside a tyre object stays a structure error with its path.
        let json = edited(|v| {
            v["rear"]["tire"] =
                json!({"model": "magic_formula", "tir_id": "mf61_sample", "grip": 1});
        });
        assert_eq!(structure_path(&json), "rear.tire.grip");
        let json = edited(|v| v["rear"]["tire"]["model"] = json!("brush"));
        assert_eq!(structure_path(&json), "rear.tire.model");
    }

    #[test]
    fn a_magic_formula_tyre_reads_on_either_axle() {
        let json = edited(|v| {
            v["rear"]["tire"] = json!({"model": "magic_formula", "tir_id": "mf62_sample"});
        });
        let setup = parse_setup(&json).expect("valid");
        assert!(setup.front.tyre.theoretical_slip().is_some());
        let rear = setup.rear.tyre.magic_formula().expect("an MF tyre");
        assert_eq!(rear.file().fittyp, 62);
        // It serialises to a set-up that reads back equal.
        let back = parse_setup(&serde_json::to_string(&setup).expect("serialises"));
        assert_eq!(back.expect("reads back"), setup);
    }

    #[test]
    fn field_path_appends_only_when_needed() {
        assert_eq!(field_path(".", "missing field `mass`"), "mass");
        assert_eq!(
            field_path("front.tire", "missing field `friction`"),
            "front.tire.friction"
        );
        assert_eq!(
            field_path(
                "front.tire.grip",
                "unknown field `grip`, expected one of `a`"
            ),
            "front.tire.grip"
        );
        assert_eq!(field_path("mass", "invalid type: string"), "mass");
    }
}
