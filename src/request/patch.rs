//! JSON Merge Patch (RFC 7396) of a set-up, with one rule of our own for tagged
//! objects: an object patch that changes the tag (`type` of
//! `driveline.differential`) replaces the target object whole instead of merging into
//! it, since the other variant's members do not apply to the new one.

use serde_json::{Map, Value};

/// Members that tag an object's variant.
const TAGS: &[&str] = &["type"];

/// `target` with `patch` merged into it (RFC 7396): an object patch merges member by
/// member, `null` removes a member, anything else replaces the target.
pub fn merge_patch(target: &mut Value, patch: Value) {
    let Value::Object(patch) = patch else {
        *target = patch;
        return;
    };
    let retagged = TAGS.iter().any(|tag| {
        patch
            .get(*tag)
            .is_some_and(|new| target.get(*tag).is_some_and(|old| old != new))
    });
    if retagged || !target.is_object() {
        *target = Value::Object(Map::new());
    }
    if let Value::Object(members) = target {
        for (key, value) in patch {
            if value.is_null() {
                members.remove(&key);
            } else {
                merge_patch(members.entry(key).or_insert(Value::Null), value);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn merged(target: Value, patch: Value) -> Value {
        let mut target = target;
        merge_patch(&mut target, patch);
        target
    }

    /// The examples of RFC 7396, appendix A.
    #[test]
    fn rfc_7396_examples() {
        let cases = [
            (json!({"a": "b"}), json!({"a": "c"}), json!({"a": "c"})),
            (
                json!({"a": "b"}),
                json!({"b": "c"}),
                json!({"a": "b", "b": "c"}),
            ),
            (json!({"a": "b"}), json!({"a": null}), json!({})),
            (
                json!({"a": "b", "b": "c"}),
                json!({"a": null}),
                json!({"b": "c"}),
            ),
            (json!({"a": ["b"]}), json!({"a": "c"}), json!({"a": "c"})),
            (json!({"a": "c"}), json!({"a": ["b"]}), json!({"a": ["b"]})),
            (
                json!({"a": {"b": "c"}}),
                json!({"a": {"b": "d", "c": null}}),
                json!({"a": {"b": "d"}}),
            ),
            (
                json!({"a": [{"b": "c"}]}),
                json!({"a": [1]}),
                json!({"a": [1]}),
            ),
            (json!(["a", "b"]), json!(["c", "d"]), json!(["c", "d"])),
            (json!({"a": "b"}), json!(["c"]), json!(["c"])),
            (json!({"a": "foo"}), json!(null), json!(null)),
            (json!({"a": "foo"}), json!("bar"), json!("bar")),
            (
                json!({"e": null}),
                json!({"a": 1}),
                json!({"e": null, "a": 1}),
            ),
            (
                json!([1, 2]),
                json!({"a": "b", "c": null}),
                json!({"a": "b"}),
            ),
            (
                json!({}),
                json!({"a": {"bb": {"ccc": null}}}),
                json!({"a": {"bb": {}}}),
            ),
        ];
        for (target, patch, expected) in cases {
            assert_eq!(
                merged(target.clone(), patch.clone()),
                expected,
                "{target} + {patch}"
            );
        }
    }

    #[test]
    fn a_new_tag_replaces_the_object_whole() {
        let limited = json!({"differential": {"type": "limited_slip", "efficiency": 0.4}});
        assert_eq!(
            merged(limited.clone(), json!({"differential": {"type": "open"}})),
            json!({"differential": {"type": "open"}})
        );
        // The same tag merges as usual.
        assert_eq!(
            merged(
                limited,
                json!({"differential": {"type": "limited_slip", "sharpness": 50}})
            ),
            json!({"differential": {"type": "limited_slip", "efficiency": 0.4, "sharpness": 50}})
        );
    }
}
