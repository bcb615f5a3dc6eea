//! The fields that differ between two set-ups in canonical form, by JSON path, with
//! both values and the field's unit.

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use crate::request::rules::join;

/// One differing field.
#[derive(Clone, Debug, PartialEq, Serialize, utoipa::ToSchema)]
pub struct Change {
    /// JSON path in the set-up (`rear.roll_stiffness`, `speeds[2]`).
    pub path: String,
    /// The value in `a`; null when `a` does not have the field.
    pub a: Option<Value>,
    /// The value in `b`; null when `b` does not have the field.
    pub b: Option<Value>,
    /// The field's unit (from the set-up rules tables; `""` dimensionless), absent for
    /// fields without one (names, tags, file texts).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[schema(nullable = false)]
    pub unit: Option<&'static str>,
}

/// The leaves of `a` and `b` that differ, in path order; `units` maps paths to units.
pub fn diff(a: &Value, b: &Value, units: &BTreeMap<String, &'static str>) -> Vec<Change> {
    let mut changes = Vec::new();
    walk("", Some(a), Some(b), units, &mut changes);
    changes
}

fn walk(
    path: &str,
    a: Option<&Value>,
    b: Option<&Value>,
    units: &BTreeMap<String, &'static str>,
    out: &mut Vec<Change>,
) {
    match (a, b) {
        (Some(Value::Object(x)), Some(Value::Object(y))) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            for key in keys {
                walk(&join(path, key), x.get(key), y.get(key), units, out);
            }
        }
        (Some(Value::Array(x)), Some(Value::Array(y))) => {
            for k in 0..x.len().max(y.len()) {
                walk(&format!("{path}[{k}]"), x.get(k), y.get(k), units, out);
            }
        }
        (a, b) if a != b => out.push(Change {
            path: path.to_owned(),
            a: a.cloned(),
            b: b.cloned(),
            unit: units.get(path).copied(),
        }),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn leaves_that_differ_with_their_units() {
        let a = json!({"mass": 600.0, "rear": {"roll_stiffness": 1e5, "k": [1, 2]}, "name": "a"});
        let b =
            json!({"mass": 600.0, "rear": {"roll_stiffness": 1.2e5, "k": [1, 3, 4]}, "x": null});
        let units = BTreeMap::from([
            ("rear.roll_stiffness".to_owned(), "N m/rad"),
            ("mass".to_owned(), "kg"),
        ]);
        let changes = diff(&a, &b, &units);
        let paths: Vec<_> = changes.iter().map(|c| c.path.as_str()).collect();
        assert_eq!(
            paths,
            ["name", "rear.k[1]", "rear.k[2]", "rear.roll_stiffness", "x"]
        );
        assert_eq!(changes[3].unit, Some("N m/rad"));
        assert_eq!(
            (changes[3].a.clone(), changes[3].b.clone()),
            (Some(json!(1e5)), Some(json!(1.2e5)))
        );
        assert_eq!(changes[2].a, None);
        // `x` is null in b and absent in a: a change.
        assert_eq!(
            (changes[4].a.clone(), changes[4].b.clone()),
            (None, Some(Value::Null))
        );
        assert!(diff(&a, &a, &units).is_empty());
    }
}
