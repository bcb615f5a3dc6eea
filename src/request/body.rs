//! What every request body shares: reading a JSON value into a body type (the first
//! structural error, with its path), the car of a request (a set-up, or a preset with
//! an optional merge patch) and the grid ranges.
//!
//! Each body is one serde type (`MapBody`, `CompareBody`, `SolveBody`, `AnalyzeBody`,
//! `KinematicsBody`): deserialised by [`parse_body`], then checked by its own
//! `validate`, which reports every range and consistency error. Their OpenAPI schemas
//! come from the same types; their rules tables ([`Ruled`]) give both `validate` and the
//! schemas' bounds.

use std::fmt;

use serde::de::{self, DeserializeOwned, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use serde_json::{Map, Value};
use utoipa::ToSchema;

use super::error::RequestError;
use super::parse::{field_path, message_without_position, precheck_setup};
use super::rules::{FieldError, Range};
use super::saved::{SavedRef, SavedSetUps};
use super::setup_rules::{FieldRule, Ruled};
use super::validate::{Report, SPEED, STEER_FROM, STEER_STEP, STEER_TO, validate};
use super::{SetUpError, from_value};
use crate::setup::{Grid, SetUp, StepRange, preset};

/// Reads `value` as body type `T`: it must be a JSON object; the first structural
/// mismatch (a wrong type, an unknown or a missing member) is a 422 naming its path.
/// `null` for an optional member means absent.
pub fn parse_body<T: DeserializeOwned>(value: Value) -> Result<T, RequestError> {
    reject_positional(&value)?;
    serde_path_to_error::deserialize(value).map_err(|err| {
        let message = message_without_position(err.inner());
        let path = field_path(&err.path().to_string(), &message);
        RequestError::Invalid(vec![FieldError::new(path, message)])
    })
}

/// serde's derived structs also accept a JSON array, matched to the members by
/// position, and ignore extra keys of a differential without parameters. Refused here,
/// before deserialising: a body that is not an object, an array where a set-up, an
/// entry of a comparison or a steer range is expected, and such differential keys.
fn reject_positional(body: &Value) -> Result<(), RequestError> {
    let invalid = |e: FieldError| RequestError::Invalid(vec![e]);
    let Value::Object(members) = body else {
        return Err(invalid(FieldError::new(
            "",
            format!("the request body must be a JSON object, got {}", kind(body)),
        )));
    };
    check_object_members(members, "").map_err(RequestError::Invalid)?;
    if let Some(Value::Array(entries)) = members.get("entries") {
        for (k, entry) in entries.iter().enumerate() {
            let path = format!("entries[{k}]");
            match entry {
                Value::Object(entry) => {
                    check_object_members(entry, &path).map_err(RequestError::Invalid)?;
                }
                // serde reports other kinds itself ("expected struct CompareEntry").
                Value::Array(_) => {
                    return Err(invalid(FieldError::new(
                        path,
                        "invalid type: array, expected an entry object",
                    )));
                }
                _ => {}
            }
        }
    }
    Ok(())
}

/// The `setup` member of one object, if given (a steer range refuses an array in its
/// own `Deserialize`).
fn check_object_members(members: &Map<String, Value>, prefix: &str) -> Result<(), Vec<FieldError>> {
    if let Some(setup) = members.get("setup") {
        let at = super::rules::join(prefix, "setup");
        precheck_setup(setup).map_err(|errors| {
            errors
                .into_iter()
                .map(|e| e.within(&at))
                .collect::<Vec<_>>()
        })?;
    }
    Ok(())
}

/// The JSON kind of a value, for messages.
pub(crate) fn kind(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

// ---------------------------------------------------------------------------------
// The car of a request.

/// A JSON Merge Patch (RFC 7396) of a preset's set-up, given with `preset` only, e.g.
/// `{"rear": {"roll_stiffness": 120000}}`: its members replace the preset's, `null`
/// removes a member (its default applies), and an object that changes
/// `driveline.differential.type` replaces the differential whole.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(transparent)]
#[schema(value_type = Object)]
pub struct SetUpPatch(pub Map<String, Value>);

/// The set-up of a request: a validated set-up and the grid that fills what the request
/// leaves out.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedSetUp {
    /// The validated set-up (defaults filled).
    pub setup: SetUp,
    /// Default grid: the preset's, or the `formula` preset's for a custom or saved
    /// set-up.
    pub default_grid: Grid,
    /// The saved version it is (or was patched from), for the result's provenance.
    pub saved: Option<SavedRef>,
}

/// The car members of a body: exactly one of `setup`, `preset` and `saved`, a preset
/// or a saved version optionally with a `patch`; `versions` holds the saved versions
/// the request names, fetched before it is validated.
pub struct CarMembers<'a> {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id.
    pub preset: Option<String>,
    /// A saved version's address, `name@3` or `name`.
    pub saved: Option<String>,
    /// A merge patch of the preset's or saved version's set-up.
    pub patch: Option<SetUpPatch>,
    /// The saved versions fetched for the request (empty without a library).
    pub versions: &'a SavedSetUps,
}

impl CarMembers<'_> {
    /// The validated car; its errors are recorded in `report` under `prefix` (`""`, or
    /// `entries[k]`), then `None`. An unknown preset id is a 404 at once.
    pub fn resolve(
        self,
        prefix: &str,
        report: &mut Report,
    ) -> Result<Option<ResolvedSetUp>, RequestError> {
        let at = |member: &str| super::rules::join(prefix, member);
        if self.patch.is_some() && self.preset.is_none() && self.saved.is_none() {
            report.push(
                at("patch"),
                "a patch goes with `preset` or `saved` only (it patches that set-up)",
            );
        }
        if let Some(address) = self.saved {
            if self.setup.is_some() || self.preset.is_some() {
                let other = if self.setup.is_some() {
                    "setup"
                } else {
                    "preset"
                };
                report.push(
                    at("saved"),
                    format!("give one of `setup`, `preset` and `saved`, not `{other}` and `saved`"),
                );
                return Ok(None);
            }
            return Self::saved(&address, self.patch, self.versions, prefix, report);
        }
        match (self.setup, self.preset) {
            (Some(_), Some(_)) => {
                report.push(at("preset"), "give either `setup` or `preset`, not both");
                Ok(None)
            }
            (None, None) => {
                report.push(
                    at("setup"),
                    "missing: give `setup` (a set-up object), `preset` (a preset id) or \
                     `saved` (a saved set-up, `name@3`)",
                );
                Ok(None)
            }
            (None, Some(id)) => {
                let preset = preset(&id).ok_or_else(|| RequestError::UnknownPreset(id.clone()))?;
                let setup = match self.patch {
                    None => Some(preset.setup.clone()),
                    Some(patch) => {
                        let merged = serde_json::to_value(&preset.setup).map_err(|e| {
                            RequestError::Internal(format!("serialising preset {id}: {e}"))
                        })?;
                        let note = format!(" (in preset `{id}` with the patch applied)");
                        patched(merged, patch, &note, &at("setup"), report)?
                    }
                };
                Ok(setup.map(|setup| ResolvedSetUp {
                    setup,
                    default_grid: preset.grid.clone(),
                    saved: None,
                }))
            }
            (Some(setup), None) => {
                if let Err(errors) = validate(&setup) {
                    report.absorb(&at("setup"), errors);
                    return Ok(None);
                }
                Ok(Some(ResolvedSetUp {
                    setup,
                    default_grid: formula_grid()?,
                    saved: None,
                }))
            }
        }
    }

    /// The saved version at `address` (fetched into `versions`), patched when a patch
    /// is given; errors under `prefix`'s `saved` member, or the merged set-up's paths
    /// with a note as for a preset.
    fn saved(
        address: &str,
        patch: Option<SetUpPatch>,
        versions: &SavedSetUps,
        prefix: &str,
        report: &mut Report,
    ) -> Result<Option<ResolvedSetUp>, RequestError> {
        let path = &super::rules::join(prefix, "saved");
        let address = match address.parse::<crate::library::Address>() {
            Ok(address) => address,
            Err(e) => {
                report.push(path, e.0);
                return Ok(None);
            }
        };
        let Some(version) = versions.get(&address) else {
            report.push(
                path,
                format!(
                    "{address}: a saved set-up is read from the service's set-up library, and \
                     there is none here"
                ),
            );
            return Ok(None);
        };
        let label = format!("{}@{}", version.id.name, version.id.version);
        let setup = match patch {
            Some(patch) => {
                let note = format!(" (in saved set-up `{label}` with the patch applied)");
                patched(
                    version.setup.clone(),
                    patch,
                    &note,
                    &super::rules::join(prefix, "setup"),
                    report,
                )?
            }
            // Stored canonical, so it reads back; a rule tightened since it was saved
            // is reported at `saved`.
            None => match from_value(version.setup.clone()) {
                Ok(setup) => Some(setup),
                Err(e) => {
                    report.push(
                        path,
                        format!("saved set-up {label} no longer passes validation: {e}"),
                    );
                    None
                }
            },
        };
        let Some(setup) = setup else {
            return Ok(None);
        };
        Ok(Some(ResolvedSetUp {
            setup,
            default_grid: formula_grid()?,
            saved: Some(version.id.clone()),
        }))
    }
}

/// The `formula` preset's grid: the defaults of a custom or saved set-up.
fn formula_grid() -> Result<Grid, RequestError> {
    preset("formula")
        .map(|p| p.grid.clone())
        .ok_or_else(|| RequestError::Internal("the formula preset is missing".to_owned()))
}

/// `base` (a preset's or a saved version's set-up as JSON) with `patch` merged into
/// it, validated; its errors name the merged set-up's paths
/// (`setup.rear.roll_stiffness`) and end with `note`, which says so.
fn patched(
    mut merged: Value,
    patch: SetUpPatch,
    note: &str,
    path: &str,
    report: &mut Report,
) -> Result<Option<SetUp>, RequestError> {
    super::patch::merge_patch(&mut merged, Value::Object(patch.0));
    let annotated = |e: FieldError| {
        let e = e.within(path);
        FieldError {
            message: format!("{}{note}", e.message),
            ..e
        }
    };
    match from_value(merged) {
        Ok(setup) => Ok(Some(setup)),
        Err(SetUpError::Structure(e)) => {
            report.absorb("", vec![annotated(e)]);
            Ok(None)
        }
        Err(SetUpError::Invalid(errors)) => {
            report.absorb("", errors.into_iter().map(annotated).collect());
            Ok(None)
        }
        Err(other @ SetUpError::Syntax { .. }) => Err(RequestError::Internal(format!(
            "a merged set-up cannot have a syntax error: {other}"
        ))),
    }
}

// ---------------------------------------------------------------------------------
// Grid ranges.

/// The members of a `{"from", "to", "step"}` object.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RangeMembers {
    pub(crate) from: f64,
    pub(crate) to: f64,
    pub(crate) step: f64,
}

/// Deserialises a `{"from", "to", "step"}` object, refusing an array (which serde's
/// derived structs would match by position).
pub(crate) fn range_object<'de, D: Deserializer<'de>>(
    deserializer: D,
    expecting: &'static str,
) -> Result<RangeMembers, D::Error> {
    struct ObjectOnly(&'static str);
    impl<'de> Visitor<'de> for ObjectOnly {
        type Value = RangeMembers;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str(self.0)
        }
        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<RangeMembers, A::Error> {
            RangeMembers::deserialize(de::value::MapAccessDeserializer::new(map))
        }
    }
    deserializer.deserialize_map(ObjectOnly(expecting))
}

/// Road-wheel steer grid of the constant-speed lines, deg: `from`, `from + step`, …
/// up to `to`, with 0 ≤ `from` < `to` ≤ 45 and at most 10 000 steps.
#[derive(Clone, Copy, Debug, PartialEq, ToSchema)]
pub struct SteerRange {
    /// First steer, deg.
    pub from: f64,
    /// Last steer, deg (greater than `from`).
    pub to: f64,
    /// Steer step, deg; at least (`to` − `from`)/10000.
    pub step: f64,
}

impl<'de> Deserialize<'de> for SteerRange {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let r = range_object(deserializer, "an object {\"from\", \"to\", \"step\"} (deg)")?;
        Ok(SteerRange {
            from: r.from,
            to: r.to,
            step: r.step,
        })
    }
}

impl From<SteerRange> for StepRange {
    fn from(r: SteerRange) -> Self {
        StepRange {
            from: r.from,
            to: r.to,
            step: r.step,
        }
    }
}

impl Ruled for SteerRange {
    const COMPONENT: &'static str = "SteerRange";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "from",
            range: STEER_FROM,
            get: |r| Some(r.from),
        },
        FieldRule {
            name: "to",
            range: STEER_TO,
            get: |r| Some(r.to),
        },
        FieldRule {
            name: "step",
            range: STEER_STEP,
            get: |r| Some(r.step),
        },
    ];
}

/// The step of a speed range, m/s: at least 150/9999, so that a range within (0, 150]
/// never expands to more than 10 000 speeds ([`StepRange::count`] takes `to` within
/// 1e-9 of a step as on the grid, so 150/10000 over (5e-324, 150] gives 10 001).
pub const SPEED_STEP: Range = Range::between(150.0 / 9_999.0, 150.0, "m/s");

/// Evenly spaced speeds, m/s: `from`, `from + step`, … up to `to`.
#[derive(Clone, Copy, Debug, PartialEq, ToSchema)]
pub struct SpeedRange {
    /// First speed, m/s.
    pub from: f64,
    /// Last speed, m/s (at least `from`).
    pub to: f64,
    /// Speed step, m/s.
    pub step: f64,
}

impl<'de> Deserialize<'de> for SpeedRange {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let r = range_object(deserializer, "an object {\"from\", \"to\", \"step\"} (m/s)")?;
        Ok(SpeedRange {
            from: r.from,
            to: r.to,
            step: r.step,
        })
    }
}

impl From<SpeedRange> for StepRange {
    fn from(r: SpeedRange) -> Self {
        StepRange {
            from: r.from,
            to: r.to,
            step: r.step,
        }
    }
}

impl Ruled for SpeedRange {
    const COMPONENT: &'static str = "SpeedRange";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "from",
            range: SPEED,
            get: |r| Some(r.from),
        },
        FieldRule {
            name: "to",
            range: SPEED,
            get: |r| Some(r.to),
        },
        FieldRule {
            name: "step",
            range: SPEED_STEP,
            get: |r| Some(r.step),
        },
    ];
}

/// Forward speeds, m/s: a list, or evenly spaced values.
#[derive(Clone, Debug, PartialEq)]
pub enum Speeds {
    /// Speeds in m/s, strictly increasing, each in (0, 150].
    List(Vec<f64>),
    /// `from`, `from + step`, … up to `to`, m/s.
    Range(SpeedRange),
}

impl<'de> Deserialize<'de> for Speeds {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ListOrRange;
        impl<'de> Visitor<'de> for ListOrRange {
            type Value = Speeds;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of speeds (m/s) or an object {\"from\", \"to\", \"step\"}")
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, seq: A) -> Result<Speeds, A::Error> {
                Vec::deserialize(de::value::SeqAccessDeserializer::new(seq)).map(Speeds::List)
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Speeds, A::Error> {
                SpeedRange::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(Speeds::Range)
            }
        }
        deserializer.deserialize_any(ListOrRange)
    }
}

/// The schema says what [`Speeds`]' own `Deserialize` takes: a list or a range.
impl utoipa::PartialSchema for Speeds {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, OneOfBuilder, Type};
        use utoipa::openapi::{Ref, RefOr};
        let list = ArrayBuilder::new()
            .items(ObjectBuilder::new().schema_type(Type::Number).format(Some(
                utoipa::openapi::SchemaFormat::KnownFormat(utoipa::openapi::KnownFormat::Double),
            )))
            .description(Some(
                "Speeds in m/s, strictly increasing, each in (0, 150].",
            ));
        RefOr::T(
            OneOfBuilder::new()
                .item(list)
                .item(Ref::from_schema_name("SpeedRange"))
                .description(Some(
                    "Forward speeds, m/s: a list, or evenly spaced values.",
                ))
                .into(),
        )
    }
}

impl ToSchema for Speeds {
    fn schemas(
        schemas: &mut Vec<(
            String,
            utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
        )>,
    ) {
        schemas.push((
            SpeedRange::name().into_owned(),
            <SpeedRange as utoipa::PartialSchema>::schema(),
        ));
    }
}

impl Speeds {
    /// The speeds, m/s, with errors recorded under `path` (then `None`): a list of at
    /// most `max_values`, or a range whose bounds and step are in range and which
    /// expands to at most `max_values` speeds.
    pub fn values(self, path: &str, max_values: usize, report: &mut Report) -> Option<Vec<f64>> {
        match self {
            Speeds::List(list) if list.len() > max_values => {
                report.push(
                    path,
                    super::validate::too_many_items(max_values, list.len()),
                );
                None
            }
            Speeds::List(list) => Some(list),
            Speeds::Range(range) => {
                let before = report.len();
                report.rules(path, &range);
                if report.len() > before {
                    return None;
                }
                if range.to < range.from {
                    report.push(
                        format!("{path}.to"),
                        format!(
                            "must be ≥ from = {} (got {}): a range is from:to:step",
                            range.from, range.to
                        ),
                    );
                    None
                } else if StepRange::from(range).count() > max_values {
                    report.push(
                        format!("{path}.step"),
                        format!(
                            "gives more than {max_values} values (got step {})",
                            range.step
                        ),
                    );
                    None
                } else {
                    Some(StepRange::from(range).values())
                }
            }
        }
    }
}

/// Writes the shared body types' rules into the document.
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::AdditionalProperties;
    use utoipa::openapi::schema::Schema;
    super::setup_rules::apply::<SteerRange>(doc);
    super::setup_rules::apply::<SpeedRange>(doc);
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    // `range_object` refuses any member but `from`, `to` and `step`.
    for name in ["SteerRange", "SpeedRange"] {
        if let Some(RefOr::T(Schema::Object(range))) = components.schemas.get_mut(name) {
            range.additional_properties = Some(Box::new(AdditionalProperties::FreeForm(false)));
        }
    }
    if let Some(RefOr::T(Schema::OneOf(speeds))) = components.schemas.get_mut("Speeds") {
        for variant in &mut speeds.items {
            if let RefOr::T(Schema::Array(array)) = variant {
                super::setup_rules::set_list_bounds(array, super::map::MAX_SPEEDS, &SPEED);
                array.min_items = Some(1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::request::map::MAX_SPEEDS;

    /// The speeds of a range, at most `max`, or the paths of its errors.
    fn expand(from: f64, to: f64, step: f64, max: usize) -> Result<Vec<f64>, Vec<String>> {
        let mut report = Report::default();
        let values =
            Speeds::Range(SpeedRange { from, to, step }).values("speeds", max, &mut report);
        match report.finish() {
            Ok(()) => Ok(values.expect("values without errors")),
            Err(errors) => Err(errors.into_iter().map(|e| e.path).collect()),
        }
    }

    #[test]
    fn the_smallest_step_over_the_widest_span_fits_the_speed_limit() {
        // schemathesis found 150/10000 over (5e-324, 150] refused as 10 001 speeds.
        let min = SPEED_STEP.lo.value().0.expect("a minimum");
        let values = expand(5e-324, 150.0, min, MAX_SPEEDS).expect("the smallest step");
        assert_eq!((values.len(), values.last()), (MAX_SPEEDS, Some(&150.0)));
    }

    #[test]
    fn the_limit_counts_the_speeds_the_range_gives() {
        assert_eq!(expand(1.0, 10.0, 1.0, 10).map(|v| v.len()), Ok(10));
        assert_eq!(
            expand(1.0, 11.0, 1.0, 10),
            Err(vec!["speeds.step".to_owned()])
        );
        // `to` within 1e-9 of a step is on the grid: 11 speeds, refused as such.
        let near = 11.0 - 1e-12;
        assert_eq!(
            StepRange::from(SpeedRange {
                from: 1.0,
                to: near,
                step: 1.0
            })
            .values()
            .len(),
            11
        );
        assert_eq!(
            expand(1.0, near, 1.0, 10),
            Err(vec!["speeds.step".to_owned()])
        );
    }
}
