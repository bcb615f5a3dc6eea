//! The range of every numeric field of a set-up (model.md sections 2 and 4), in one
//! table per schema type. [`super::validate()`] walks these tables, and
//! [`apply_bounds`] writes them into the OpenAPI document as `minimum`/`maximum`
//! (or their exclusive forms), so the server and the contract cannot disagree.
//!
//! A number that may be anything but 0 (`camber_arm`) has a [`NonZeroRule`]: the
//! schema says it as `oneOf` a negative and a positive number (or null).
//!
//! Rules no schema keyword states are written in the fields' descriptions and checked
//! in `validate`: `roll_center_height` ≤ `cg_height` and `camber_grip_loss` keeping
//! the peak force factor above zero within ±10° of camber.

use utoipa::openapi::schema::{Object, Schema};
use utoipa::openapi::{OpenApi, RefOr};

use super::rules::{Bound, Range};
use crate::setup::{Aero, Axle, Differential, Driveline, SetUp, Steering, TyreParams};

/// The range of one numeric member of a schema type.
pub struct FieldRule<T> {
    /// The member's JSON name.
    pub name: &'static str,
    /// Its allowed values and unit.
    pub range: Range,
    /// Its value in a set-up; `None` when absent (an optional member, another
    /// variant of a tagged object).
    pub get: fn(&T) -> Option<f64>,
}

/// The length and item range of one list-of-numbers member of a schema type.
pub struct ListRule<T> {
    /// The member's JSON name.
    pub name: &'static str,
    /// Fewest items (the schema's `minItems`; 0: none asked).
    pub min_items: usize,
    /// Most items (the schema's `maxItems`); a longer list is one error, reported
    /// before any item is looked at.
    pub max_items: usize,
    /// Each item's allowed values and unit.
    pub item: Range,
    /// Its items; `None` when absent.
    pub get: fn(&T) -> Option<&[f64]>,
}

/// A numeric member that may be any finite number but 0 (model.md's "≠ 0"), or null.
pub struct NonZeroRule<T> {
    /// The member's JSON name.
    pub name: &'static str,
    /// What it must be, for the message: "a non-zero length in m, or null for …".
    pub allowed: &'static str,
    /// Its value in a set-up; `None` when absent or null.
    pub get: fn(&T) -> Option<f64>,
}

/// A schema type with a rules table.
pub trait Ruled: Sized + 'static {
    /// Name of its OpenAPI component schema.
    const COMPONENT: &'static str;
    /// Its numeric members' rules.
    const RULES: &'static [FieldRule<Self>];
    /// Its list-of-numbers members' rules.
    const LISTS: &'static [ListRule<Self>] = &[];
    /// Its members that may be any number but 0.
    const NON_ZERO: &'static [NonZeroRule<Self>] = &[];
}

/// Largest sharpness χ of a limited-slip differential, s. model.md states no upper
/// bound; 1e6 s is a thousand times the default (1000 s), generous for any real
/// differential, and finite so that a schema can state it.
pub const MAX_SHARPNESS: f64 = 1e6;

/// `roll_center_height`'s range: from −0.3 m up to the largest `cg_height` (2 m); the
/// tighter rule, at most this set-up's `cg_height`, is a consistency check.
pub const ROLL_CENTER_HEIGHT: Range = Range::between(-0.3, 2.0, "m");

impl Ruled for SetUp {
    const COMPONENT: &'static str = "SetUp";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "mass",
            range: Range::between(50.0, 5000.0, "kg"),
            get: |s| Some(s.mass),
        },
        FieldRule {
            name: "yaw_inertia",
            range: Range::above_to(0.0, 1e5, "kg m²"),
            get: |s| Some(s.yaw_inertia),
        },
        FieldRule {
            name: "cg_height",
            range: Range::between(0.05, 2.0, "m"),
            get: |s| Some(s.cg_height),
        },
        FieldRule {
            name: "wheelbase",
            range: Range::between(0.5, 6.0, "m"),
            get: |s| Some(s.wheelbase),
        },
        FieldRule {
            name: "front_weight_fraction",
            range: Range::between(0.2, 0.8, ""),
            get: |s| Some(s.front_weight_fraction),
        },
    ];
}

impl Ruled for Axle {
    const COMPONENT: &'static str = "Axle";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "track",
            range: Range::between(0.5, 3.0, "m"),
            get: |a| Some(a.track),
        },
        FieldRule {
            name: "roll_center_height",
            range: ROLL_CENTER_HEIGHT,
            get: |a| Some(a.roll_center_height),
        },
        FieldRule {
            name: "roll_stiffness",
            range: Range::above_to(0.0, 1e8, "N m/rad"),
            get: |a| Some(a.roll_stiffness),
        },
        FieldRule {
            name: "tire_radial_stiffness",
            range: Range::above_to(0.0, 1e9, "N/m"),
            get: |a| a.tyre_radial_stiffness,
        },
        FieldRule {
            name: "static_camber_deg",
            range: Range::between(-10.0, 10.0, "deg"),
            get: |a| Some(a.static_camber_deg),
        },
        FieldRule {
            name: "static_toe_deg",
            range: Range::between(-5.0, 5.0, "deg"),
            get: |a| Some(a.static_toe_deg),
        },
        FieldRule {
            name: "roll_steer",
            range: Range::between(-1.0, 1.0, "rad/rad"),
            get: |a| Some(a.roll_steer),
        },
    ];
    // `null` is the way to say "infinite camber arm"; 0 would divide by zero in (7.15).
    const NON_ZERO: &'static [NonZeroRule<Self>] = &[NonZeroRule {
        name: "camber_arm",
        allowed: "a non-zero length in m, or null for an infinite camber arm",
        get: |a| a.camber_arm,
    }];
}

impl Ruled for TyreParams {
    const COMPONENT: &'static str = "TireParams";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "nominal_load",
            range: Range::above_to(0.0, 1e5, "N"),
            get: |t| Some(t.nominal_load),
        },
        FieldRule {
            name: "friction",
            range: Range::between(0.1, 3.0, ""),
            get: |t| Some(t.friction),
        },
        FieldRule {
            name: "friction_load_exponent",
            range: Range::between(-1.0, 0.5, ""),
            get: |t| Some(t.friction_load_exponent),
        },
        FieldRule {
            name: "slip_stiffness",
            range: Range::above_to(0.0, 1e7, "N"),
            get: |t| Some(t.slip_stiffness),
        },
        FieldRule {
            name: "stiffness_peak_load_ratio",
            range: Range::between(0.5, 20.0, ""),
            get: |t| Some(t.stiffness_peak_load_ratio),
        },
        FieldRule {
            name: "shape_factor",
            range: Range::between(1.0, 2.0, ""),
            get: |t| Some(t.shape_factor),
        },
        // E < 1 keeps the Magic Formula's argument increasing in the slip.
        FieldRule {
            name: "curvature_factor",
            range: Range {
                lo: Bound::Inclusive(-10.0),
                hi: Bound::Exclusive(1.0),
                unit: "",
            },
            get: |t| Some(t.curvature_factor),
        },
        FieldRule {
            name: "camber_slip_ratio",
            range: Range::between(0.0, 1.0, "1/rad"),
            get: |t| Some(t.camber_slip_ratio),
        },
        FieldRule {
            name: "camber_grip_loss",
            range: Range::between(0.0, 30.0, "1/rad²"),
            get: |t| Some(t.camber_grip_loss),
        },
    ];
}

impl Ruled for Steering {
    const COMPONENT: &'static str = "Steering";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "ratio",
            range: Range::between(0.02, 1.0, ""),
            get: |s| Some(s.ratio),
        },
        FieldRule {
            name: "ackermann",
            range: Range::between(-2.0, 2.0, ""),
            get: |s| Some(s.ackermann),
        },
    ];
}

/// Downforce and drag areas, m².
const AREA: Range = Range::between(0.0, 10.0, "m²");

impl Ruled for Aero {
    const COMPONENT: &'static str = "Aero";
    const RULES: &'static [FieldRule<Self>] = &[
        FieldRule {
            name: "air_density",
            range: Range::between(0.5, 1.5, "kg/m³"),
            get: |a| Some(a.air_density),
        },
        FieldRule {
            name: "front_downforce_area",
            range: AREA,
            get: |a| Some(a.front_downforce_area),
        },
        FieldRule {
            name: "rear_downforce_area",
            range: AREA,
            get: |a| Some(a.rear_downforce_area),
        },
        FieldRule {
            name: "drag_area",
            range: AREA,
            get: |a| Some(a.drag_area),
        },
    ];
}

impl Ruled for Driveline {
    const COMPONENT: &'static str = "Driveline";
    const RULES: &'static [FieldRule<Self>] = &[FieldRule {
        name: "rolling_radius",
        range: Range::between(0.1, 1.0, "m"),
        get: |d| Some(d.rolling_radius),
    }];
}

impl Ruled for Differential {
    const COMPONENT: &'static str = "Differential";
    const RULES: &'static [FieldRule<Self>] = &[
        // η_h = 0 would make the torque bias ratio 1/η_h infinite.
        FieldRule {
            name: "efficiency",
            range: Range::above_to(0.0, 1.0, ""),
            get: |d| match d {
                Differential::LimitedSlip { efficiency, .. } => Some(*efficiency),
                _ => None,
            },
        },
        FieldRule {
            name: "sharpness",
            range: Range::above_to(0.0, MAX_SHARPNESS, "s"),
            get: |d| match d {
                Differential::LimitedSlip { sharpness, .. } => Some(*sharpness),
                _ => None,
            },
        },
    ];
}

/// Writes every set-up rule into the document's component schemas.
pub fn apply_bounds(doc: &mut OpenApi) {
    close_differential_variants(doc);
    apply::<SetUp>(doc);
    apply::<Axle>(doc);
    apply::<TyreParams>(doc);
    apply::<Steering>(doc);
    apply::<Aero>(doc);
    apply::<Driveline>(doc);
    apply::<Differential>(doc);
}

/// Writes `T`'s rules into its component schema: each number's bounds, each list's
/// `maxItems` and its items' bounds, each non-zero number as `oneOf` a negative and a
/// positive one.
pub fn apply<T: Ruled>(doc: &mut OpenApi) {
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    let Some(RefOr::T(schema)) = components.schemas.get_mut(T::COMPONENT) else {
        return;
    };
    for object in objects_mut(schema) {
        for rule in T::RULES {
            if let Some(RefOr::T(Schema::Object(property))) = object.properties.get_mut(rule.name) {
                set_bounds(property, &rule.range);
            }
        }
        for rule in T::LISTS {
            if let Some(RefOr::T(Schema::Array(array))) = object.properties.get_mut(rule.name) {
                set_list_bounds(array, rule.max_items, &rule.item);
                if rule.min_items > 0 {
                    array.min_items = Some(rule.min_items);
                }
            }
        }
        for rule in T::NON_ZERO {
            if let Some(RefOr::T(Schema::Object(property))) = object.properties.get(rule.name) {
                let non_zero = non_zero(property);
                object
                    .properties
                    .insert(rule.name.to_owned(), RefOr::T(non_zero));
            }
        }
    }
}

/// A number that is not 0: `oneOf` a negative and a positive number, and `null` when
/// `property` allows it, with `property`'s description. (JSON Schema's `not: {const:
/// 0}` says the same, but utoipa's schema model has no `not`.)
fn non_zero(property: &Object) -> Schema {
    use utoipa::openapi::schema::{ObjectBuilder, OneOfBuilder, SchemaType, Type};
    let number = || {
        ObjectBuilder::new()
            .schema_type(Type::Number)
            .format(property.format.clone())
    };
    let mut one_of = OneOfBuilder::new()
        .item(
            number()
                .exclusive_maximum(Some(0.0))
                .title(Some("negative")),
        )
        .item(
            number()
                .exclusive_minimum(Some(0.0))
                .title(Some("positive")),
        )
        .description(property.description.clone());
    let nullable = match &property.schema_type {
        SchemaType::Array(types) => types.contains(&Type::Null),
        SchemaType::Type(t) => *t == Type::Null,
        SchemaType::AnyValue => false,
    };
    if nullable {
        one_of = one_of.item(ObjectBuilder::new().schema_type(Type::Null));
    }
    one_of.into()
}

/// `maxItems` of a list and the bounds of its (number) items.
pub fn set_list_bounds(array: &mut utoipa::openapi::schema::Array, max_items: usize, item: &Range) {
    use utoipa::openapi::schema::ArrayItems;
    array.max_items = Some(max_items);
    if let ArrayItems::RefOrSchema(schema) = &mut array.items
        && let RefOr::T(Schema::Object(number)) = schema.as_mut()
    {
        set_bounds(number, item);
    }
}

/// Every variant of the differential takes only its own members (the server refuses
/// others, `efficiency` on an open differential included): `additionalProperties:
/// false` on each.
fn close_differential_variants(doc: &mut OpenApi) {
    use utoipa::openapi::schema::AdditionalProperties;
    let Some(components) = doc.components.as_mut() else {
        return;
    };
    if let Some(RefOr::T(schema)) = components.schemas.get_mut(Differential::COMPONENT) {
        for variant in objects_mut(schema) {
            variant.additional_properties = Some(Box::new(AdditionalProperties::FreeForm(false)));
        }
    }
}

/// The object schemas of a component: itself, or the variants of a tagged enum.
fn objects_mut(schema: &mut Schema) -> Vec<&mut Object> {
    match schema {
        Schema::Object(object) => vec![object],
        Schema::OneOf(one_of) => one_of
            .items
            .iter_mut()
            .filter_map(|item| match item {
                RefOr::T(Schema::Object(object)) => Some(object),
                _ => None,
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// A component's object schema with a choice among its members: `allOf` the object
/// and `choice` (a `oneOf`), the object's description moved onto the whole.
pub fn with_choice(
    mut object: Object,
    choice: impl Into<utoipa::openapi::RefOr<Schema>>,
) -> Schema {
    let description = object.description.take();
    Schema::AllOf(
        utoipa::openapi::schema::AllOfBuilder::new()
            .item(object)
            .item(choice)
            .description(description)
            .build(),
    )
}

/// `minimum`/`exclusiveMinimum` and `maximum`/`exclusiveMaximum` of `range`.
pub fn set_bounds(property: &mut Object, range: &Range) {
    match range.lo {
        Bound::Inclusive(x) => property.minimum = Some(x.into()),
        Bound::Exclusive(x) => property.exclusive_minimum = Some(x.into()),
        Bound::Unbounded => {}
    }
    match range.hi {
        Bound::Inclusive(x) => property.maximum = Some(x.into()),
        Bound::Exclusive(x) => property.exclusive_maximum = Some(x.into()),
        Bound::Unbounded => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every rule names a member its component has, and the document carries it: a
    /// renamed field would otherwise lose its bounds silently.
    #[test]
    fn every_rule_reaches_the_document() {
        let doc = serde_json::to_value(crate::api::openapi::document()).expect("JSON");
        fn members<T: Ruled>(doc: &serde_json::Value) {
            let schema = &doc["components"]["schemas"][T::COMPONENT];
            for rule in T::RULES {
                let found = std::iter::once(schema)
                    .chain(schema["oneOf"].as_array().into_iter().flatten())
                    .map(|s| &s["properties"][rule.name])
                    .find(|p| !p.is_null())
                    .unwrap_or_else(|| panic!("{}.{} is documented", T::COMPONENT, rule.name));
                let (lo, lo_exclusive) = rule.range.lo.value();
                let key = if lo_exclusive {
                    "exclusiveMinimum"
                } else {
                    "minimum"
                };
                assert_eq!(found[key].as_f64(), lo, "{}.{}", T::COMPONENT, rule.name);
            }
        }
        members::<SetUp>(&doc);
        members::<Axle>(&doc);
        members::<TyreParams>(&doc);
        members::<Steering>(&doc);
        members::<Aero>(&doc);
        members::<Driveline>(&doc);
        members::<Differential>(&doc);
    }
}
