//! JSON Merge Patch (RFC 7396) of a set-up, with one rule of our own for tagged
//! objects: an object patch that changes the tag (`type` of
//! `driveline.differential`) replaces the target object whole instead of merging into
//! it, since the other variant's members do not apply to the new one.

use serde_json::{Map, Value};

/// Members that tag an object's variant, with the variant an object without the
/// member has (a tyre without `model` is a `theoretical_slip` one).
const TAGS: &[(&str, Option<&str>)] = &[("type", None), ("model", Some("theoretical_slip"))];

/// Members of a Magic Formula tyre object that say which file it reads: a patch that
/// gives one replaces all of them (a new `tir_id` drops the old `tir` and hash).
const TYRE_FILE: &[&str] = &["tir", "tir_id", "tir_sha256"];

/// `target` with `patch` merged into it (RFC 7396): an object patch merges member by
/// member, `null` removes a member, anything else replaces the target.
pub fn merge_patch(target: &mut Value, patch: Value) {
    let Value::Object(patch) = patch else {
        *target = patch;
        return;
    };
    let retagged = TAGS.iter().any(|&(tag, implied)| {
        patch.get(tag).is_some_and(|new| {
            let old = target.get(tag).and_then(Value::as_str).or(implied);
            old.is_some_and(|old| new.as_str() != Some(old))
        })
    });
    if retagged || !target.is_object() {
        *target = Value::Object(Map::new());
    }
    if TYRE_FILE.iter().any(|key| patch.contains_key(*key))
        && let Value::Object(members) = target
    {
        members.retain(|key, _| !TYRE_FILE.contains(&key.as_str()));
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
    #[test]
    fn a_new_tyre_model_replaces_the_tyre_object() {
        let theoretical = json!({"nominal_load": 3000.0, "friction": 1.6});
        let mf = json!({"model": "magic_formula", "tir_id": "race_slick"});
        // No `model` means theoretical_slip: a magic_formula patch replaces it whole.
        assert_eq!(merged(theoretical.clone(), mf.clone()), mf);
        // The same model merges.
        assert_eq!(
            merged(
                theoretical.clone(),
                json!({"model": "theoretical_slip", "friction": 1.2})
            ),
            json!({"model": "theoretical_slip", "nominal_load": 3000.0, "friction": 1.2})
        );
        // And back.
        assert_eq!(
            merged(mf, json!({"model": "theoretical_slip", "friction": 1.2})),
            json!({"model": "theoretical_slip", "friction": 1.2})
        );
    }

    #[test]
    fn a_new_file_replaces_the_old_file_and_its_hash() {
        let mf = json!({"model": "magic_formula", "tir_id": "race_slick", "tir_sha256": "ab",
                        "pressure": 1.5e5});
        assert_eq!(
            merged(mf.clone(), json!({"tir": "[MODEL]"})),
            json!({"model": "magic_formula", "tir": "[MODEL]", "pressure": 1.5e5})
        );
        assert_eq!(
            merged(mf, json!({"tir_id": "fsae_slick"})),
            json!({"model": "magic_formula", "tir_id": "fsae_slick", "pressure": 1.5e5})
        );
    }
}
