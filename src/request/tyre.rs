//! Reading an axle's tyre object (model.md section 12): the tag, the file (posted
//! text or built-in id), its options. Every problem is a [`FieldError`] whose path is
//! relative to the tyre object (`tir`, `pressure`, `scaling.LMUY`); the set-up reader
//! prefixes it (`front.tire.tir: line 212: PKY1 is not a number`).

use std::sync::{Arc, Mutex};

use serde_json::Value;
use sha2::{Digest, Sha256};

use super::parse::{field_path, message_without_position};
use super::rules::{Bound, FieldError, Range, num};
use crate::model::tyre::tir::TirFile;
use crate::model::tyre::{MagicFormula6, MfOptions, SCALING_NAMES, library};
use crate::setup::{MagicFormulaFields, MagicFormulaTyre, TyreModel, TyreParams};

/// A λ override (dimensionless).
pub const SCALING: Range = Range::above_to(0.0, 10.0, "");

/// Pressure range of a file without PRESMIN/PRESMAX, as multiples of NOMPRES.
const NOMPRES_MULTIPLES: (f64, f64) = (0.3, 3.0);

/// Why a tyre object was not read. Paths are relative to the tyre object.
#[derive(Clone, Debug, PartialEq)]
pub enum TyreObjectError {
    /// Not shaped like a tyre object: a wrong type, an unknown or a missing member, an
    /// unknown `model` (the first such mismatch).
    Shape(FieldError),
    /// Well formed, but the file or the options are wrong: every problem.
    Invalid(Vec<FieldError>),
}

impl TyreObjectError {
    /// Every error, paths relative to the tyre object.
    pub fn errors(&self) -> &[FieldError] {
        match self {
            Self::Shape(e) => std::slice::from_ref(e),
            Self::Invalid(errors) => errors,
        }
    }
}

/// Reads a tyre object: `model` absent or `theoretical_slip` gives the section 4 tyre,
/// `magic_formula` a read and checked [`MagicFormulaTyre`].
///
/// # Errors
/// A shape error, or every problem of the file and options.
pub fn read(value: Value) -> Result<TyreModel, TyreObjectError> {
    // `null` for an optional member means absent, as everywhere in a body.
    match value
        .get("model")
        .filter(|m| !m.is_null())
        .map(Value::as_str)
    {
        None | Some(Some("theoretical_slip")) => {
            deserialize::<TyreParams>(value).map(TyreModel::TheoreticalSlip)
        }
        Some(Some("magic_formula")) => {
            let fields = deserialize::<MagicFormulaFields>(value)?;
            read_magic_formula(fields)
                .map(|mf| TyreModel::MagicFormula(Box::new(mf)))
                .map_err(TyreObjectError::Invalid)
        }
        Some(other) => Err(TyreObjectError::Shape(FieldError::new(
            "model",
            format!(
                "unknown tyre model {}: expected `theoretical_slip` (the default) or \
                 `magic_formula`",
                other.map_or_else(|| "(not a string)".to_owned(), |s| format!("`{s}`"))
            ),
        ))),
    }
}

/// `T` from the tyre object, its shape error located inside the object.
fn deserialize<T: serde::de::DeserializeOwned>(value: Value) -> Result<T, TyreObjectError> {
    serde_path_to_error::deserialize(value).map_err(|err| {
        let message = message_without_position(err.inner());
        TyreObjectError::Shape(FieldError::new(
            field_path(&err.path().to_string(), &message),
            message,
        ))
    })
}

/// Reads and checks a Magic Formula tyre object: exactly one of `tir` / `tir_id`, a
/// known id, a readable file, a matching `tir_sha256`, the pressure within the file's
/// range ([`pressure_range`]), λ names among [`SCALING_NAMES`] (case-insensitive, each
/// once) with values in [`SCALING`].
///
/// # Errors
/// Every problem found, with paths relative to the tyre object.
pub fn read_magic_formula(
    mut fields: MagicFormulaFields,
) -> Result<MagicFormulaTyre, Vec<FieldError>> {
    let mut errors = Vec::new();
    let text = match (&fields.tir, &fields.tir_id) {
        (Some(_), Some(_)) => {
            errors.push(FieldError::new(
                "tir_id",
                "give either `tir` (the text of a .tir file) or `tir_id` (a built-in tyre), \
                 not both",
            ));
            None
        }
        (None, None) => {
            errors.push(FieldError::new(
                "tir",
                format!(
                    "missing: give `tir` (the text of a .tir file) or `tir_id` (one of {})",
                    known_ids()
                ),
            ));
            None
        }
        (Some(text), None) => Some((text.as_str(), "tir")),
        (None, Some(id)) => match library::get(id) {
            Some(builtin) => Some((builtin.tir, "tir_id")),
            None => {
                errors.push(FieldError::new(
                    "tir_id",
                    format!(
                        "unknown tyre `{id}`: the built-in tyres are {}",
                        known_ids()
                    ),
                ));
                None
            }
        },
    };
    let scaling = check_scaling(&fields, &mut errors);
    let Some((text, at)) = text else {
        return Err(errors);
    };
    let sha256 = sha256_hex(text);
    let file = match parse_cached(text, &sha256) {
        Ok(file) => file,
        Err(e) => {
            errors.push(FieldError::new(at, e.to_string()));
            return Err(errors);
        }
    };
    if let Some(given) = &fields.tir_sha256
        && !given.eq_ignore_ascii_case(&sha256)
    {
        errors.push(FieldError::new(
            "tir_sha256",
            format!("does not match the file, whose SHA-256 is {sha256} (got {given})"),
        ));
    }
    if let Some(p) = fields.pressure {
        match pressure_range(&file) {
            Some(range) => {
                if let Err(e) = range.check("pressure", p) {
                    errors.push(e);
                }
            }
            None => errors.push(FieldError::new(
                "pressure",
                format!(
                    "this file has no NOMPRES, so a pressure has no effect: leave it out \
                     (got {})",
                    num(p)
                ),
            )),
        }
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let options = MfOptions {
        pressure: fields.pressure,
        alpha_star: fields.alpha_star,
        scaling,
    };
    // The checks above are MagicFormula6::new's and stricter, so this does not fail;
    // were it to, the error is reported, not hidden.
    let tyre = MagicFormula6::new(&file, &options)
        .map_err(|e| vec![FieldError::new("", e.to_string())])?;
    fields.tir_sha256 = Some(sha256);
    Ok(MagicFormulaTyre::checked(fields, file, tyre))
}

/// Files parsed lately, at most [`CACHED_FILES`], by the SHA-256 of their text: a
/// request reads its tyre objects twice (the set-up's precheck, which reports every
/// problem at its path, then deserialisation), and a client often posts the same file
/// again; each text is parsed once.
static PARSED: Mutex<Vec<(String, Arc<TirFile>)>> = Mutex::new(Vec::new());

/// How many parsed files [`PARSED`] keeps (each bounded by the body size limit).
const CACHED_FILES: usize = 8;

/// The parsed file of `text`, whose SHA-256 is `sha256`: from the cache, or parsed
/// and cached. A poisoned cache is bypassed, never a panic.
fn parse_cached(
    text: &str,
    sha256: &str,
) -> Result<Arc<TirFile>, crate::model::tyre::tir::TirError> {
    if let Ok(cache) = PARSED.lock()
        && let Some((_, file)) = cache.iter().find(|(hash, _)| hash == sha256)
    {
        return Ok(Arc::clone(file));
    }
    let file = Arc::new(TirFile::parse(text)?);
    if let Ok(mut cache) = PARSED.lock() {
        if cache.len() >= CACHED_FILES {
            cache.remove(0);
        }
        cache.push((sha256.to_owned(), Arc::clone(&file)));
    }
    Ok(file)
}

/// The λ overrides, upper case; their problems recorded in `errors`.
fn check_scaling(fields: &MagicFormulaFields, errors: &mut Vec<FieldError>) -> Vec<(String, f64)> {
    let mut scaling: Vec<(String, f64)> = Vec::with_capacity(fields.scaling.len());
    for (name, &value) in &fields.scaling {
        let path = format!("scaling.{name}");
        let upper = name.to_ascii_uppercase();
        if !SCALING_NAMES.contains(&upper.as_str()) {
            errors.push(FieldError::new(
                path,
                format!(
                    "`{name}` is not a scaling coefficient: expected one of {}",
                    SCALING_NAMES.join(", ")
                ),
            ));
        } else if scaling.iter().any(|(n, _)| *n == upper) {
            errors.push(FieldError::new(
                path,
                format!("{upper} is given twice (names are case-insensitive)"),
            ));
        } else if let Err(e) = SCALING.check(&path, value) {
            errors.push(e);
        } else {
            scaling.push((upper, value));
        }
    }
    scaling
}

/// The allowed inflation pressures of a file, Pa: PRESMIN–PRESMAX, each bound falling
/// back to 0.3 × / 3 × NOMPRES; `None` for a file without NOMPRES (pressure has no
/// effect there).
pub fn pressure_range(file: &TirFile) -> Option<Range> {
    let nominal = file.nompres?;
    let lo = file.get("PRESMIN").unwrap_or(NOMPRES_MULTIPLES.0 * nominal);
    let hi = file.get("PRESMAX").unwrap_or(NOMPRES_MULTIPLES.1 * nominal);
    Some(Range {
        lo: Bound::Inclusive(lo),
        hi: Bound::Inclusive(hi),
        unit: "Pa",
    })
}

/// Writes the Magic Formula tyre object's rules into its component schema
/// (`MagicFormulaTire`), from the same tables and files the reader checks against:
/// - exactly one of `tir` and `tir_id` (`allOf` the object and `oneOf` a posted text
///   or one branch per built-in tyre);
/// - a built-in tyre's branch: its id, its pressure range ([`pressure_range`]) and its
///   `tir_sha256` (any case), so that every rule of a built-in is in the document; a
///   posted file's pressure range and hash depend on its text, which no schema states;
/// - each λ override's name (case-insensitive, among [`SCALING_NAMES`]) and range
///   ([`SCALING`]).
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::{
        AdditionalProperties, ObjectBuilder, OneOfBuilder, Schema, Type,
    };
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    let Some(RefOr::T(Schema::Object(object))) = components.schemas.get("MagicFormulaTire") else {
        return;
    };
    let mut object = object.clone();
    if let Some(RefOr::T(Schema::Object(scaling))) = object.properties.get_mut("scaling") {
        let mut value = ObjectBuilder::new()
            .schema_type(Type::Number)
            .format(Some(utoipa::openapi::schema::SchemaFormat::KnownFormat(
                utoipa::openapi::schema::KnownFormat::Double,
            )))
            .build();
        super::setup_rules::set_bounds(&mut value, &SCALING);
        scaling.additional_properties = Some(Box::new(AdditionalProperties::RefOr(RefOr::T(
            Schema::Object(value),
        ))));
        let names: Vec<String> = SCALING_NAMES.iter().map(|n| any_case(n)).collect();
        scaling.property_names = Some(Box::new(Schema::Object(
            ObjectBuilder::new()
                .schema_type(Type::String)
                .pattern(Some(format!("^(?:{})$", names.join("|"))))
                .build(),
        )));
    }
    let null = || ObjectBuilder::new().schema_type(Type::Null);
    let string = || ObjectBuilder::new().schema_type(Type::String);
    let mut choice = OneOfBuilder::new().item(
        ObjectBuilder::new()
            .title(Some("a posted file"))
            .required("tir")
            .property("tir", string())
            .property("tir_id", null()),
    );
    for builtin in library::BUILTIN {
        let mut branch = ObjectBuilder::new()
            .title(Some(format!("built-in `{}`", builtin.id)))
            .required("tir_id")
            .property("tir_id", string().enum_values(Some([builtin.id])))
            .property("tir", null())
            .property(
                "tir_sha256",
                ObjectBuilder::new()
                    .schema_type(utoipa::openapi::schema::SchemaType::from_iter([
                        Type::String,
                        Type::Null,
                    ]))
                    .pattern(Some(format!("^{}$", any_case(&sha256_hex(builtin.tir))))),
            );
        // Every built-in reads (the library's `every_builtin_reads` test); a file that
        // did not would leave its pressure unstated rather than fail the document.
        if let Ok(file) = builtin.file() {
            let mut pressure = ObjectBuilder::new()
                .schema_type(Type::Number)
                .format(Some(utoipa::openapi::schema::SchemaFormat::KnownFormat(
                    utoipa::openapi::schema::KnownFormat::Double,
                )))
                .build();
            match pressure_range(&file) {
                Some(range) => {
                    super::setup_rules::set_bounds(&mut pressure, &range);
                    branch = branch
                        .property("pressure", OneOfBuilder::new().item(pressure).item(null()));
                }
                None => branch = branch.property("pressure", null()),
            }
        }
        choice = choice.item(branch);
    }
    components.schemas.insert(
        "MagicFormulaTire".to_owned(),
        RefOr::T(super::setup_rules::with_choice(object, choice)),
    );
}

/// A regular expression matching `text` in any case (`LMUY` → `[Ll][Mm][Uu][Yy]`):
/// JSON Schema's patterns have no case-insensitive flag.
fn any_case(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_ascii_alphabetic() {
                format!("[{}{}]", c.to_ascii_uppercase(), c.to_ascii_lowercase())
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// SHA-256 of a text, lower-case hex.
pub fn sha256_hex(text: &str) -> String {
    format!("{:x}", Sha256::digest(text.as_bytes()))
}

fn known_ids() -> String {
    library::ids().collect::<Vec<_>>().join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::tyre::{Tyre, WheelSide};
    use serde_json::json;

    const MF61: &str = include_str!("../../tyres/MagicFormula61_Parameters.tir");

    fn mf(extra: Value) -> Value {
        let mut object = json!({"model": "magic_formula", "tir_id": "mf61_sample"});
        for (k, v) in extra.as_object().expect("object") {
            object[k] = v.clone();
        }
        object
    }

    /// The problems of an invalid object: (path, message).
    fn invalid(value: Value) -> Vec<(String, String)> {
        match read(value) {
            Err(TyreObjectError::Invalid(errors)) => {
                errors.into_iter().map(|e| (e.path, e.message)).collect()
            }
            other => panic!("expected invalid, got {other:?}"),
        }
    }

    fn paths(value: Value) -> Vec<String> {
        invalid(value).into_iter().map(|(p, _)| p).collect()
    }

    #[test]
    fn without_model_it_is_the_section_4_tyre() {
        let members = json!({"nominal_load": 3000.0, "friction": 1.6, "slip_stiffness": 9e4});
        let plain = read(members.clone()).expect("reads");
        let params = plain.theoretical_slip().expect("theoretical slip");
        assert_eq!((params.model, params.friction), (None, 1.6));
        let mut tagged = members;
        tagged["model"] = json!("theoretical_slip");
        let tagged = read(tagged).expect("reads");
        assert_eq!(
            tagged.theoretical_slip().map(|p| p.model),
            Some(Some(crate::setup::TheoreticalSlipTag::TheoreticalSlip))
        );
        // The members of one model are not the other's.
        let Err(TyreObjectError::Shape(e)) =
            read(json!({"model": "theoretical_slip", "tir_id": "mf61_sample"}))
        else {
            panic!("a shape error")
        };
        assert_eq!(e.path, "tir_id");
    }

    #[test]
    fn a_null_model_is_absent() {
        // The schema says `model` is nullable (schemathesis posted `"model": null`).
        let members = json!({"nominal_load": 3000.0, "friction": 1.6, "slip_stiffness": 9e4});
        let mut null = members.clone();
        null["model"] = Value::Null;
        assert_eq!(read(null).expect("reads"), read(members).expect("reads"));
    }

    #[test]
    fn an_unknown_model_is_a_shape_error_at_model() {
        for model in [json!("pacejka"), json!(61)] {
            let Err(TyreObjectError::Shape(e)) = read(json!({"model": model})) else {
                panic!("a shape error")
            };
            assert_eq!(e.path, "model");
            assert!(e.message.contains("magic_formula"), "{}", e.message);
        }
    }

    #[test]
    fn a_built_in_id_is_resolved_with_its_hash() {
        let tyre = read(mf(json!({}))).expect("reads");
        let mf = tyre.magic_formula().expect("MF");
        assert_eq!(
            mf.fields().tir_sha256.as_deref(),
            Some(sha256_hex(MF61).as_str())
        );
        assert_eq!(mf.file().fnomin, 6752.0);
        // The tyre is the file's, at INFLPRES, α* off, no λ overrides.
        let direct =
            MagicFormula6::new(&TirFile::parse(MF61).expect("reads"), &MfOptions::default())
                .expect("builds");
        for side in [WheelSide::Left, WheelSide::Right] {
            assert_eq!(
                tyre.build().forces(side, 5000.0, 0.02, -0.05, 0.08),
                direct.forces(side, 5000.0, 0.02, -0.05, 0.08)
            );
        }
        // A posted text reads the same tyre.
        let posted = read(json!({"model": "magic_formula", "tir": MF61})).expect("reads");
        assert_eq!(
            posted
                .build()
                .forces(WheelSide::Left, 5000.0, 0.02, -0.05, 0.08),
            direct.forces(WheelSide::Left, 5000.0, 0.02, -0.05, 0.08)
        );
    }

    #[test]
    fn a_file_is_parsed_once_for_reads_of_the_same_text() {
        // A text of its own, so that other tests' reads do not evict it in between.
        let text = MF61.replace("$---", "$--- parsed once\n$---");
        let object = json!({"model": "magic_formula", "tir": text});
        let first = read(object.clone()).expect("reads");
        let second = read(object).expect("reads");
        let file = |t: &TyreModel| std::ptr::from_ref(t.magic_formula().expect("MF").file());
        assert_eq!(
            file(&first),
            file(&second),
            "the second read reuses the parsed file"
        );
        // Another text is another file.
        let other =
            read(json!({"model": "magic_formula", "tir": format!("{text}\n")})).expect("reads");
        assert_ne!(file(&first), file(&other));
        assert_eq!(
            first
                .build()
                .forces(WheelSide::Left, 4000.0, 0.01, 0.05, 0.0),
            other
                .build()
                .forces(WheelSide::Left, 4000.0, 0.01, 0.05, 0.0)
        );
    }

    #[test]
    fn exactly_one_of_tir_and_tir_id() {
        assert_eq!(paths(mf(json!({"tir": MF61}))), ["tir_id"]);
        let neither = invalid(json!({"model": "magic_formula"}));
        assert_eq!(neither[0].0, "tir");
        assert!(neither[0].1.contains("mf61_sample"), "{neither:?}");
    }

    #[test]
    fn an_unknown_id_lists_the_known_ones() {
        let errors = invalid(mf(json!({"tir_id": "slick"})));
        assert_eq!(errors[0].0, "tir_id");
        for id in library::ids() {
            assert!(errors[0].1.contains(id), "{errors:?}");
        }
    }

    #[test]
    fn a_bad_file_is_reported_at_tir_with_its_line() {
        let line = MF61
            .lines()
            .position(|l| l.starts_with("PKY1"))
            .expect("PKY1")
            + 1;
        let text: String = MF61
            .lines()
            .map(|l| {
                if l.starts_with("PKY1") {
                    "PKY1 = fast"
                } else {
                    l
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        let errors = invalid(json!({"model": "magic_formula", "tir": text}));
        assert_eq!(errors.len(), 1);
        assert_eq!(errors[0].0, "tir");
        assert!(
            errors[0]
                .1
                .starts_with(&format!("line {line}: PKY1 is not a number")),
            "{errors:?}"
        );
    }

    #[test]
    fn the_pressure_must_lie_in_the_files_range() {
        let at = |p: f64| read(mf(json!({ "pressure": p })));
        assert!(at(200_000.0).is_ok() && at(400_000.0).is_ok());
        for p in [199_999.0, 400_001.0, 0.0, -1.0] {
            let Err(TyreObjectError::Invalid(errors)) = at(p) else {
                panic!("{p} refused")
            };
            let e = &errors[0];
            assert_eq!(
                (e.path.as_str(), e.min, e.max, e.got, e.unit),
                (
                    "pressure",
                    Some(200_000.0),
                    Some(400_000.0),
                    Some(p),
                    Some("Pa")
                )
            );
        }
        // Without PRESMIN/PRESMAX, 0.3–3 × NOMPRES.
        let text: String = MF61
            .lines()
            .filter(|l| !l.starts_with("PRESMIN") && !l.starts_with("PRESMAX"))
            .collect::<Vec<_>>()
            .join("\n");
        let range = pressure_range(&TirFile::parse(&text).expect("reads")).expect("has NOMPRES");
        assert_eq!(range.lo, Bound::Inclusive(0.3 * 260_000.0));
        assert_eq!(range.hi, Bound::Inclusive(3.0 * 260_000.0));
    }

    #[test]
    fn the_pressure_changes_the_tyre() {
        let force = |p: Value| {
            let tyre = read(mf(json!({ "pressure": p }))).expect("reads").build();
            tyre.forces(WheelSide::Right, 5000.0_f64, 0.0, 0.0, 0.1).1
        };
        let default = read(mf(json!({}))).expect("reads").build();
        let inflpres = default
            .forces(WheelSide::Right, 5000.0_f64, 0.0, 0.0, 0.1)
            .1;
        assert_eq!(force(json!(260_000.0)), inflpres, "INFLPRES is the default");
        assert!((force(json!(350_000.0)) - inflpres).abs() > 1.0);
    }

    #[test]
    fn scaling_names_and_values_are_checked() {
        assert!(read(mf(json!({"scaling": {"LMUY": 10.0, "lkx": 0.5}}))).is_ok());
        let errors = invalid(mf(json!({
            "scaling": {"PKY1": 2.0, "LMUX": 0.0, "LMUY": 10.5, "LKY": 1.0, "lky": 2.0}
        })));
        let got: Vec<&str> = errors.iter().map(|(p, _)| p.as_str()).collect();
        // BTreeMap order: upper case before lower case.
        assert_eq!(
            got,
            [
                "scaling.LMUX",
                "scaling.LMUY",
                "scaling.PKY1",
                "scaling.lky"
            ]
        );
        assert!(errors[2].1.contains("LMUY"), "the names are listed");
        // The override reaches the tyre: μ_y scales the peak.
        let peak = |lmuy: f64| {
            let tyre = read(mf(json!({"scaling": {"LMUY": lmuy}})))
                .expect("reads")
                .build();
            tyre.forces(WheelSide::Right, 5000.0_f64, 0.0, 0.0, 0.25)
                .1
                .abs()
        };
        assert!(peak(0.5) < 0.7 * peak(1.0));
    }

    #[test]
    fn a_given_hash_must_match() {
        let sha = sha256_hex(MF61);
        assert!(read(mf(json!({ "tir_sha256": sha.to_uppercase() }))).is_ok());
        let errors = invalid(mf(json!({"tir_sha256": "00"})));
        assert_eq!(errors[0].0, "tir_sha256");
        assert!(errors[0].1.contains(&sha));
    }

    #[test]
    fn several_problems_are_all_reported() {
        let got = paths(mf(
            json!({"pressure": 1.0, "scaling": {"LMUX": -1.0}, "tir_sha256": "x"}),
        ));
        assert_eq!(got, ["scaling.LMUX", "tir_sha256", "pressure"]);
    }

    #[test]
    fn it_serialises_as_posted_with_the_hash() {
        let tyre =
            read(mf(json!({"pressure": 250_000.0, "scaling": {"LMUY": 0.9}}))).expect("reads");
        let json = serde_json::to_value(&tyre).expect("serialises");
        assert_eq!(
            json,
            json!({"model": "magic_formula", "tir_id": "mf61_sample", "pressure": 250_000.0,
                   "alpha_star": false, "scaling": {"LMUY": 0.9}, "tir_sha256": sha256_hex(MF61)})
        );
        assert_eq!(read(json).expect("reads back"), tyre);
    }
}
