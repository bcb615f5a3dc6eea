//! The transport-neutral request layer: what a request body may hold, and the rules
//! it must pass, with errors that name every failing field. Used by the HTTP service
//! (`api`) and the command line alike; it knows nothing of HTTP.
//!
//! Each body is one serde type, read by [`body::parse_body`] (the first structural
//! error, with its path) and checked by its own `validate` (every range and
//! consistency error); its OpenAPI schema comes from the same type, and its rules
//! table ([`setup_rules::Ruled`]) gives both `validate` and the schema's bounds.
//!
//! - [`rules`]: [`Range`] and [`FieldError`], the vocabulary of every rule.
//! - [`setup_rules`]: the rules tables, one per type (set-up types here, body types
//!   beside their bodies), and how they are written into the OpenAPI document.
//! - [`validate`](mod@validate): set-up and grid validation, every violation reported.
//! - [`body`]: what every body shares (reading, the car, the grid ranges).
//! - [`map`], [`compare`], [`solve`], [`analyze`], [`kinematics`], [`sweep`],
//!   [`ymd`](mod@ymd), [`simulate`](mod@simulate) (two bodies): one body each.
//! - [`parse`]: JSON → validated [`crate::setup::SetUp`], with paths for structural
//!   errors; [`patch`]: JSON Merge Patch; [`error`]: why a request is refused.

pub mod analyze;
pub mod body;
pub mod compare;
pub mod error;
pub mod kinematics;
pub mod library;
pub mod map;
pub mod parse;
pub mod patch;
pub mod rules;
pub mod saved;
pub mod sensitivity;
pub mod setup_rules;
pub mod simulate;
pub mod solve;
pub mod sweep;
pub mod tyre;
pub mod tyres;
pub mod validate;
pub mod ymd;

pub use body::{ResolvedSetUp, parse_body};
pub use error::RequestError;
pub use parse::{SetUpError, from_value, parse_setup};
pub use rules::{Bound, FieldError, Range};
pub use validate::{validate, validate_grid};

/// Writes every request rule into the OpenAPI document: the set-up types' bounds, the
/// Magic Formula tyre's choice of file and its options, the bodies' numbers and lists, the grid ranges, the entries of a comparison and the
/// length of a label.
pub fn apply_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use setup_rules::apply;
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::Schema;
    setup_rules::apply_bounds(doc);
    tyre::apply_bounds(doc);
    tyres::apply_bounds(doc);
    body::apply_bounds(doc);
    apply::<map::MapBody>(doc);
    apply::<compare::CompareBody>(doc);
    apply::<compare::CompareEntry>(doc);
    apply::<solve::SolveBody>(doc);
    apply::<analyze::AnalyzeBody>(doc);
    apply::<kinematics::KinematicsBody>(doc);
    sweep::apply_bounds(doc);
    ymd::apply_bounds(doc);
    apply::<sensitivity::SensitivityBody>(doc);
    apply::<sensitivity::SensitivityPoint>(doc);
    sensitivity::apply_bounds(doc);
    apply::<simulate::SimulateBody>(doc);
    apply::<simulate::InitialState>(doc);
    apply::<simulate::FrequencyResponseBody>(doc);
    apply::<simulate::FrequencyRange>(doc);
    apply::<crate::simulate::Manoeuvre>(doc);
    simulate::close_manoeuvre_variants(doc);
    // Before the car choices, which move MapBody's members into its allOf.
    point_choices(doc);
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut("CompareBody")
        && let Some(RefOr::T(Schema::Array(entries))) = body.properties.get_mut("entries")
    {
        entries.min_items = Some(*compare::ENTRIES.start());
        entries.max_items = Some(*compare::ENTRIES.end());
    }
    if let Some(RefOr::T(Schema::Object(entry))) = components.schemas.get_mut("CompareEntry")
        && let Some(RefOr::T(Schema::Object(label))) = entry.properties.get_mut("label")
    {
        label.min_length = Some(1);
        label.max_length = Some(compare::MAX_LABEL);
    }
    let presets: Vec<serde_json::Value> = crate::setup::presets()
        .iter()
        .map(|p| serde_json::Value::from(p.id))
        .collect();
    for component in [
        "MapBody",
        "SolveBody",
        "AnalyzeBody",
        "CompareEntry",
        "SweepBody",
        "YmdBody",
        "SensitivityBody",
        "SimulateBody",
        "FrequencyResponseBody",
        "PutSetupBody",
    ] {
        if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut(component)
            && let Some(RefOr::T(Schema::Object(preset))) = body.properties.get_mut("preset")
        {
            let mut ids = presets.clone();
            ids.push(serde_json::Value::Null);
            preset.enum_values = Some(ids);
        }
        car_choice(&mut components.schemas, component, &presets);
    }
    one_of_members(
        &mut components.schemas,
        "SolveBody",
        ("delta_deg", "ay"),
        true,
    );
    one_of_members(
        &mut components.schemas,
        "AnalyzeBody",
        ("lateral_acceleration", "lateral_force"),
        false,
    );
    preset_path_ids(doc, &presets);
    query_bounds(doc);
    // After the car choices: it writes into PutSetupBody's allOf.
    library::apply_bounds(doc);
}

/// The bounds of `/v1/kinematics`' query parameters, from [`kinematics::KinematicsQuery`]'s
/// rules (the same the request layer checks).
fn query_bounds(doc: &mut utoipa::openapi::OpenApi) {
    use setup_rules::Ruled;
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::Schema;
    let Some(post) = doc
        .paths
        .paths
        .get_mut("/v1/kinematics")
        .and_then(|item| item.post.as_mut())
    else {
        return;
    };
    for parameter in post.parameters.iter_mut().flatten() {
        if let RefOr::T(parameter) = parameter
            && let Some(rule) = kinematics::KinematicsQuery::RULES
                .iter()
                .find(|rule| rule.name == parameter.name)
            && let Some(RefOr::T(Schema::Object(number))) = parameter.schema.as_mut()
        {
            setup_rules::set_bounds(number, &rule.range);
        }
    }
}

/// The `{id}` of `/v1/presets/{id}` is one of the presets.
fn preset_path_ids(doc: &mut utoipa::openapi::OpenApi, presets: &[serde_json::Value]) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::Schema;
    let Some(item) = doc.paths.paths.get_mut("/v1/presets/{id}") else {
        return;
    };
    let Some(get) = item.get.as_mut() else {
        return;
    };
    for parameter in get.parameters.iter_mut().flatten() {
        if let RefOr::T(parameter) = parameter
            && parameter.name == "id"
            && let Some(RefOr::T(Schema::Object(id))) = parameter.schema.as_mut()
        {
            id.enum_values = Some(presets.to_vec());
        }
    }
}

/// What a MAP's `points` choice means in the schema: the body's names are point
/// quantities (serde takes any string; the rules check it), `?points=` of
/// `GET /v1/presets/{id}/map` is a comma-separated list of them (a pattern), and a
/// line's columns are each present unless `points` leaves it out (no column of
/// `PointColumns` is required).
fn point_choices(doc: &mut utoipa::openapi::OpenApi) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::Schema;
    let name = format!("(?:{})", crate::map::QUANTITIES.join("|"));
    if let Some(get) = doc
        .paths
        .paths
        .get_mut("/v1/presets/{id}/map")
        .and_then(|item| item.get.as_mut())
    {
        for parameter in get.parameters.iter_mut().flatten() {
            if let RefOr::T(parameter) = parameter
                && parameter.name == "points"
                && let Some(RefOr::T(Schema::Object(points))) = parameter.schema.as_mut()
            {
                points.pattern = Some(format!("^{name}(?:,{name})*$"));
            }
        }
    }
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(Schema::Object(body))) = components.schemas.get_mut("MapBody")
        && let Some(RefOr::T(Schema::Array(points))) = body.properties.get_mut("points")
        && let utoipa::openapi::schema::ArrayItems::RefOrSchema(items) = &mut points.items
        && let RefOr::T(Schema::Object(item)) = items.as_mut()
    {
        item.enum_values = Some(
            crate::map::QUANTITIES
                .iter()
                .map(|q| serde_json::Value::from(*q))
                .collect(),
        );
    }
    if let Some(RefOr::T(Schema::Object(columns))) = components.schemas.get_mut("PointColumns") {
        columns.required.clear();
        columns.description = Some(
            "Points of a line, one equal-length array per quantity of a point: every one, \
             or those the request's `points` names."
                .to_owned(),
        );
    }
}

/// States "exactly one of `a` and `b`" (or, with `required` false, "at most one") in
/// `component`'s schema, beside the choice of car: the other is absent or null. For
/// `/v1/solve`'s `ay`, 0 is refused (straight running is `delta_deg` 0).
fn one_of_members(
    schemas: &mut std::collections::BTreeMap<
        String,
        utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
    >,
    component: &str,
    (a, b): (&str, &str),
    required: bool,
) {
    use utoipa::openapi::RefOr;
    use utoipa::openapi::schema::{AnyOfBuilder, ObjectBuilder, OneOfBuilder, Schema, Type};
    let Some(RefOr::T(Schema::AllOf(all))) = schemas.get_mut(component) else {
        return;
    };
    let null = || ObjectBuilder::new().schema_type(Type::Null);
    let number = |name: &str| {
        let n = || ObjectBuilder::new().schema_type(Type::Number);
        if name == "ay" {
            // ay ≠ 0: a negative or a positive number.
            RefOr::T(Schema::from(
                OneOfBuilder::new()
                    .item(n().exclusive_maximum(Some(0.0)))
                    .item(n().exclusive_minimum(Some(0.0))),
            ))
        } else {
            RefOr::T(Schema::from(n()))
        }
    };
    let only = |given: &str, other: &str| {
        let object = ObjectBuilder::new()
            .property(other, null())
            .title(Some(format!("`{given}`")));
        if required {
            object.required(given).property(given, number(given))
        } else {
            object
        }
    };
    let choice: Schema = if required {
        OneOfBuilder::new().item(only(a, b)).item(only(b, a)).into()
    } else {
        AnyOfBuilder::new().item(only(a, b)).item(only(b, a)).into()
    };
    all.items.push(RefOr::T(choice));
}

/// States "exactly one of `setup` and `preset`, `patch` with `preset` only" in
/// `component`'s schema: the object becomes `allOf: [the object, oneOf: [a set-up,
/// a preset]]`. Optional members may be `null` (absent), so each branch says which
/// members must then be null rather than absent.
fn car_choice(
    schemas: &mut std::collections::BTreeMap<
        String,
        utoipa::openapi::RefOr<utoipa::openapi::schema::Schema>,
    >,
    component: &str,
    presets: &[serde_json::Value],
) {
    use utoipa::openapi::schema::{ObjectBuilder, OneOfBuilder, Schema, Type};
    use utoipa::openapi::{Ref, RefOr};
    let Some(RefOr::T(Schema::Object(object))) = schemas.get(component) else {
        return;
    };
    let null = || ObjectBuilder::new().schema_type(Type::Null);
    let with_setup = ObjectBuilder::new()
        .title(Some("a set-up"))
        .required("setup")
        .property("setup", Ref::from_schema_name("SetUp"))
        .property("preset", null())
        .property("saved", null())
        .property("patch", null());
    let with_preset = ObjectBuilder::new()
        .title(Some("a preset"))
        .required("preset")
        .property(
            "preset",
            ObjectBuilder::new()
                .schema_type(Type::String)
                .enum_values(Some(presets.to_vec())),
        )
        .property("setup", null())
        .property("saved", null());
    let with_saved = ObjectBuilder::new()
        .title(Some("a saved set-up"))
        .required("saved")
        .property("saved", saved_address(false))
        .property("setup", null())
        .property("preset", null());
    let mut object = object.clone();
    if object.properties.contains_key("saved") {
        object
            .properties
            .insert("saved".to_owned(), saved_address(true).into());
    }
    let schema = setup_rules::with_choice(
        object,
        OneOfBuilder::new()
            .item(with_setup)
            .item(with_preset)
            .item(with_saved),
    );
    schemas.insert(component.to_owned(), RefOr::T(schema));
}

/// The schema of a `saved` member: a version's address, `name@3` or `name` (the
/// library's rule, [`library::address_pattern`]), or `null` when `nullable`.
fn saved_address(nullable: bool) -> utoipa::openapi::schema::Object {
    use utoipa::openapi::schema::{ObjectBuilder, SchemaType, Type};
    let kind = if nullable {
        SchemaType::from_iter([Type::String, Type::Null])
    } else {
        SchemaType::new(Type::String)
    };
    ObjectBuilder::new()
        .schema_type(kind)
        .pattern(Some(library::address_pattern()))
        .description(Some(
            "A saved version of the set-up library: `name@3`, or `name` for its latest \
             (with tokens in the library, the request needs a bearer token of role `read`).",
        ))
        .build()
}
