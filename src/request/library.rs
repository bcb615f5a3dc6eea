//! The bodies of the set-up library's endpoints (issue 13): `PUT /v1/setups/{name}`
//! (`PutSetupBody`), `POST /v1/setups/{name}/tags` (`TagsBody`) and
//! `POST /v1/setups/diff` (`DiffBody`), and the listing's query (`ListParams`). Each
//! `validate` reports every field error by path; the set-up of a PUT is validated
//! exactly as `/v1/map` validates it and stored in canonical form.

use serde::Deserialize;
use serde_json::Value;
use utoipa::{IntoParams, ToSchema};

use super::body::{CarMembers, SetUpPatch, kind};
use super::rules::FieldError;
use super::saved::SavedSetUps;
use super::validate::Report;
use super::{RequestError, SetUpError, from_value};
use crate::library::Address;
use crate::library::canonical::{CanonicalError, canonical_json};
use crate::library::name::{MAX_TAGS, check_tag};
use crate::setup::SetUp;

/// Longest note of a version, characters.
pub const MAX_NOTE_CHARS: usize = 2000;
/// Most set-ups a listing page holds (and its default).
pub const MAX_PAGE: u32 = 100;

/// Body of `PUT /v1/setups/{name}`: the set-up (exactly one of `setup` and `preset`,
/// the preset optionally with a `patch`, as for `/v1/map`), an optional note and,
/// optionally, the set-up's tags from this version on.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PutSetupBody {
    /// A complete set-up.
    pub setup: Option<SetUp>,
    /// A preset id: its set-up (with `patch` merged) is what is saved.
    pub preset: Option<String>,
    /// A saved version of the set-up library: `name@3`, or `name` for its latest.
    pub saved: Option<String>,
    /// With `preset` or `saved` only: a JSON Merge Patch of that set-up.
    pub patch: Option<SetUpPatch>,
    /// Why this version (at most 2000 characters), e.g. "+2 clicks rear wing after FP2".
    pub note: Option<String>,
    /// The set-up's tags from now on (each 1–50 characters of ASCII letters, digits
    /// and `-_.:`; at most 32); absent keeps them.
    pub tags: Option<Vec<String>>,
}

/// A PUT body validated: the canonical set-up text and the rest.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidatedPut {
    /// The set-up in canonical form (JSON text, at most 1 MiB).
    pub canonical: String,
    /// The note.
    pub note: Option<String>,
    /// The tags, deduplicated, in the order given.
    pub tags: Option<Vec<String>>,
}

impl PutSetupBody {
    /// Every field error, or the version to save.
    ///
    /// # Errors
    /// [`RequestError::Invalid`] naming each field; an unknown preset.
    pub fn validate(self, saved: &SavedSetUps) -> Result<ValidatedPut, RequestError> {
        let mut report = Report::default();
        let car = CarMembers {
            setup: self.setup,
            preset: self.preset,
            saved: self.saved,
            patch: self.patch,
            versions: saved,
        }
        .resolve("", &mut report)?;
        if let Some(note) = &self.note {
            let chars = note.chars().count();
            if chars > MAX_NOTE_CHARS {
                report.push(
                    "note",
                    format!("at most {MAX_NOTE_CHARS} characters, got {chars}"),
                );
            }
        }
        let tags = self
            .tags
            .map(|tags| checked_tags("tags", tags, &mut report));
        let canonical = match car.map(|car| canonical_json(&car.setup)) {
            Some(Ok(text)) => Some(text),
            Some(Err(e @ CanonicalError::TooLarge { .. })) => {
                report.push("setup", e.to_string());
                None
            }
            Some(Err(e)) => return Err(RequestError::Internal(e.to_string())),
            None => None,
        };
        report.finish().map_err(RequestError::Invalid)?;
        let canonical = canonical
            .ok_or_else(|| RequestError::Internal("a valid body has a set-up".to_owned()))?;
        Ok(ValidatedPut {
            canonical,
            note: self.note,
            tags,
        })
    }
}

/// Checks tags (each, and their count), recording errors under `path[k]`; the tags
/// without repeats.
fn checked_tags(path: &str, tags: Vec<String>, report: &mut Report) -> Vec<String> {
    if tags.len() > MAX_TAGS {
        report.push(path, format!("at most {MAX_TAGS} tags, got {}", tags.len()));
    }
    let mut unique: Vec<String> = Vec::new();
    for (k, tag) in tags.into_iter().enumerate() {
        if let Err(e) = check_tag(&tag) {
            report.push(format!("{path}[{k}]"), e.0);
        } else if !unique.contains(&tag) {
            unique.push(tag);
        }
    }
    unique
}

/// Body of `POST /v1/setups/{name}/tags`: tags to add and to remove (a tag in both is
/// removed).
#[derive(Clone, Debug, Default, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct TagsBody {
    /// Tags to add (each 1–50 characters of ASCII letters, digits and `-_.:`).
    #[serde(default)]
    pub add: Vec<String>,
    /// Tags to remove (absent ones are ignored).
    #[serde(default)]
    pub remove: Vec<String>,
}

impl TagsBody {
    /// The checked `(add, remove)` lists.
    ///
    /// # Errors
    /// [`RequestError::Invalid`] naming each bad tag.
    pub fn validate(self) -> Result<(Vec<String>, Vec<String>), RequestError> {
        let mut report = Report::default();
        let add = checked_tags("add", self.add, &mut report);
        let remove = checked_tags("remove", self.remove, &mut report);
        report.finish().map_err(RequestError::Invalid)?;
        Ok((add, remove))
    }
}

/// The query of `GET /v1/setups`.
#[derive(Clone, Debug, Default, PartialEq, Deserialize, IntoParams)]
#[serde(deny_unknown_fields)]
#[into_params(parameter_in = Query)]
pub struct ListParams {
    /// Only set-ups with this tag.
    pub tag: Option<String>,
    /// Only names starting with this, regardless of case.
    pub prefix: Option<String>,
    /// Set-ups per page, 1–100; default 100.
    pub limit: Option<u32>,
    /// The `next_cursor` of the previous page.
    pub cursor: Option<String>,
}

impl ListParams {
    /// The store's query.
    ///
    /// # Errors
    /// [`RequestError::Invalid`] naming the parameter.
    pub fn validate(self) -> Result<crate::library::ListQuery, RequestError> {
        let mut report = Report::default();
        let limit = self.limit.unwrap_or(MAX_PAGE);
        if !(1..=MAX_PAGE).contains(&limit) {
            report.push("limit", format!("from 1 to {MAX_PAGE}, got {limit}"));
        }
        if let Some(tag) = &self.tag
            && let Err(e) = check_tag(tag)
        {
            report.push("tag", e.0);
        }
        report.finish().map_err(RequestError::Invalid)?;
        Ok(crate::library::ListQuery {
            tag: self.tag,
            prefix: self.prefix,
            after: self.cursor,
            limit,
        })
    }
}

/// Body of `POST /v1/setups/diff`: two set-ups, each a saved version's address
/// (`"name@3"`, or `"name"` for its latest) or a set-up object.
#[derive(Clone, Debug, PartialEq, Deserialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct DiffBody {
    /// The first set-up: `"name@3"`, `"name"` or a set-up object.
    #[schema(schema_with = diff_side_schema)]
    pub a: Value,
    /// The second set-up, the same way.
    #[schema(schema_with = diff_side_schema)]
    pub b: Value,
}

/// A side of a diff: a saved version or a posted set-up.
#[derive(Clone, Debug, PartialEq)]
pub enum DiffSide {
    /// `name@3` or `name`.
    Saved(Address),
    /// A posted set-up, validated, in canonical form.
    Posted(Value),
}

impl DiffBody {
    /// Both sides read: addresses parsed, posted set-ups validated and made canonical.
    ///
    /// # Errors
    /// [`RequestError::Invalid`] naming `a`, `b` or the failing field within them.
    pub fn validate(self) -> Result<(DiffSide, DiffSide), RequestError> {
        let mut report = Report::default();
        let a = diff_side("a", self.a, &mut report);
        let b = diff_side("b", self.b, &mut report);
        report.finish().map_err(RequestError::Invalid)?;
        match (a, b) {
            (Some(a), Some(b)) => Ok((a, b)),
            _ => Err(RequestError::Internal(
                "a valid diff body has both sides".to_owned(),
            )),
        }
    }
}

fn diff_side(path: &str, value: Value, report: &mut Report) -> Option<DiffSide> {
    match value {
        Value::String(s) => match s.parse::<Address>() {
            Ok(address) => Some(DiffSide::Saved(address)),
            Err(e) => {
                report.push(path, e.0);
                None
            }
        },
        Value::Object(_) => match from_value(value) {
            Ok(setup) => match canonical_json(&setup).map(|t| serde_json::from_str(&t)) {
                Ok(Ok(canonical)) => Some(DiffSide::Posted(canonical)),
                Ok(Err(e)) => {
                    report.push(path, e.to_string());
                    None
                }
                Err(e) => {
                    report.push(path, e.to_string());
                    None
                }
            },
            Err(SetUpError::Invalid(errors)) => {
                report.absorb(path, errors);
                None
            }
            Err(SetUpError::Structure(e)) => {
                report.absorb(path, vec![e]);
                None
            }
            Err(e) => {
                report.absorb(path, vec![FieldError::new("", e.to_string())]);
                None
            }
        },
        other => {
            report.push(
                path,
                format!(
                    "a saved set-up's address (\"name@3\") or a set-up object, got {}",
                    kind(&other)
                ),
            );
            None
        }
    }
}

fn diff_side_schema() -> utoipa::openapi::schema::Schema {
    use utoipa::openapi::schema::{ObjectBuilder, OneOfBuilder, Type};
    use utoipa::openapi::{Ref, RefOr};
    OneOfBuilder::new()
        .item(
            ObjectBuilder::new()
                .schema_type(Type::String)
                .description(Some("A saved version: `name@3`, or `name` for the latest")),
        )
        .item(RefOr::Ref(Ref::from_schema_name("SetUp")))
        .build()
        .into()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::request::parse_body;
    use serde_json::json;

    fn paths(e: RequestError) -> Vec<String> {
        match e {
            RequestError::Invalid(errors) => errors.into_iter().map(|e| e.path).collect(),
            other => panic!("expected invalid input, got {other:?}"),
        }
    }

    #[test]
    fn a_put_names_every_bad_field() {
        let body: PutSetupBody = parse_body(json!({
            "preset": "formula",
            "patch": {"rear": {"roll_stiffness": -1}},
            "note": "x".repeat(2001),
            "tags": ["ok", "not ok"],
        }))
        .unwrap();
        assert_eq!(
            paths(body.validate(&SavedSetUps::default()).unwrap_err()),
            ["setup.rear.roll_stiffness", "note", "tags[1]"]
        );
    }

    #[test]
    fn a_put_stores_the_preset_resolved() {
        let body: PutSetupBody =
            parse_body(json!({"preset": "formula", "tags": ["a", "a"]})).unwrap();
        let put = body.validate(&SavedSetUps::default()).unwrap();
        let formula = crate::setup::preset("formula").unwrap();
        assert_eq!(put.canonical, canonical_json(&formula.setup).unwrap());
        assert_eq!(put.tags, Some(vec!["a".to_owned()]));
    }

    #[test]
    fn diff_sides() {
        let body: DiffBody = parse_body(json!({"a": "x@2", "b": 3})).unwrap();
        assert_eq!(paths(body.validate().unwrap_err()), ["b"]);
        let body: DiffBody = parse_body(json!({"a": "x@0", "b": {"mass": 1}})).unwrap();
        let p = paths(body.validate().unwrap_err());
        assert_eq!(p[0], "a");
        assert!(p[1].starts_with("b"), "{p:?}");
    }

    #[test]
    fn list_limits() {
        let bad = ListParams {
            limit: Some(0),
            tag: Some("a b".into()),
            ..ListParams::default()
        };
        assert_eq!(paths(bad.validate().unwrap_err()), ["limit", "tag"]);
        assert_eq!(ListParams::default().validate().unwrap().limit, 100);
    }
}

/// The rule of a saved version's address as a regular expression: a name, then
/// optionally `@` and a version from 1.
pub fn address_pattern() -> String {
    let max_name = crate::library::name::MAX_NAME_CHARS;
    format!("^[A-Za-z0-9._ -]{{1,{max_name}}}(@[1-9][0-9]{{0,17}})?$")
}

/// What no derive states of the library's operations, written into the document: the
/// rules of `name`, `version`, `limit`, `tag` and `If-Match` parameters, of the tags
/// in a tags body and of a diff side's address, as patterns and bounds (the server's
/// refusals of them are then ones a schema-driven client never provokes). The test
/// `the_library_rules_are_in_the_document` checks that they are there.
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use serde_json::json;
    use utoipa::openapi::path::ParameterIn;
    use utoipa::openapi::schema::Schema;
    use utoipa::openapi::{RefOr, path::Operation};
    let schema = |v: Value| serde_json::from_value::<RefOr<Schema>>(v).ok();
    let max_name = crate::library::name::MAX_NAME_CHARS;
    let name = format!("^[A-Za-z0-9._ -]{{1,{max_name}}}$");
    let tag = format!(
        "^[A-Za-z0-9._:-]{{1,{}}}$",
        crate::library::name::MAX_TAG_CHARS
    );
    let address = address_pattern();
    for (path, item) in doc.paths.paths.iter_mut() {
        if !path.starts_with("/v1/setups") {
            continue;
        }
        let operations: [&mut Option<Operation>; 4] = [
            &mut item.get,
            &mut item.put,
            &mut item.post,
            &mut item.delete,
        ];
        for op in operations.into_iter().flatten() {
            for param in op.parameters.iter_mut().flatten() {
                let RefOr::T(param) = param else {
                    continue;
                };
                let rule = match (param.name.as_str(), &param.parameter_in) {
                    ("name", ParameterIn::Path) => json!({"type": "string", "pattern": name}),
                    ("version", ParameterIn::Path) => {
                        json!({"type": "integer", "format": "int64", "minimum": 1})
                    }
                    ("limit", ParameterIn::Query) => json!({"type": ["integer", "null"],
                        "format": "int32", "minimum": 1, "maximum": MAX_PAGE}),
                    ("tag", ParameterIn::Query) => {
                        json!({"type": ["string", "null"], "pattern": tag})
                    }
                    ("If-Match", ParameterIn::Header) => json!({"type": "string",
                        "pattern": "^\"[1-9][0-9]{0,17}-[0-9a-f]{16}\"$"}),
                    _ => continue,
                };
                if let Some(rule) = schema(rule) {
                    param.schema = Some(rule);
                }
            }
        }
    }
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut("TagsBody") {
        for (list, words) in [("add", "Tags to add"), ("remove", "Tags to remove")] {
            let rule = json!({"type": "array", "items": {"type": "string", "pattern": tag},
                "description": format!("{words} (each 1–50 characters of ASCII letters, digits and `-_.:`).")});
            if let (Some(rule), true) = (schema(rule), body.properties.contains_key(list)) {
                body.properties.insert(list.to_owned(), rule);
            }
        }
    }
    // The tags of a PUT: the same rule (the body is a car choice, an allOf whose
    // first member holds the properties).
    if let Some(RefOr::T(Schema::AllOf(all))) = components.schemas.get_mut("PutSetupBody")
        && let Some(RefOr::T(Schema::Object(body))) = all.items.first_mut()
        && body.properties.contains_key("tags")
        && let Some(rule) = schema(json!({"type": ["array", "null"],
            "items": {"type": "string", "pattern": tag}, "maxItems": MAX_TAGS,
            "description": "The set-up's tags from now on (each 1–50 characters of ASCII \
                letters, digits and `-_.:`; at most 32); absent keeps them."}))
    {
        body.properties.insert("tags".to_owned(), rule);
    }
    if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut("DiffBody") {
        for side in ["a", "b"] {
            let rule = json!({"oneOf": [
                {"type": "string", "pattern": address,
                 "description": "A saved version: `name@3`, or `name` for the latest"},
                {"$ref": "#/components/schemas/SetUp"}]});
            if let Some(rule) = schema(rule) {
                body.properties.insert(side.to_owned(), rule);
            }
        }
    }
}

#[cfg(test)]
mod document_tests {
    #[test]
    fn the_library_rules_are_in_the_document() {
        let doc = serde_json::to_value(crate::api::openapi::document()).expect("JSON");
        let param = |path: &str, method: &str, name: &str| {
            doc["paths"][path][method]["parameters"]
                .as_array()
                .and_then(|ps| ps.iter().find(|p| p["name"] == name))
                .map(|p| p["schema"].clone())
                .unwrap_or_default()
        };
        assert!(param("/v1/setups/{name}", "get", "name")["pattern"].is_string());
        assert!(param("/v1/setups/{name}", "put", "If-Match")["pattern"].is_string());
        assert_eq!(param("/v1/setups", "get", "limit")["minimum"], 1);
        assert!(param("/v1/setups", "get", "tag")["pattern"].is_string());
        assert_eq!(
            param("/v1/setups/{name}/versions/{version}", "get", "version")["minimum"],
            1
        );
        let schemas = &doc["components"]["schemas"];
        assert!(schemas["TagsBody"]["properties"]["add"]["items"]["pattern"].is_string());
        assert!(
            schemas["PutSetupBody"]["allOf"][0]["properties"]["tags"]["items"]["pattern"]
                .is_string()
        );
        assert!(schemas["DiffBody"]["properties"]["a"]["oneOf"][0]["pattern"].is_string());
    }
}
