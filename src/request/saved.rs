//! `saved`: a version of the set-up library named in place of a set-up
//! (`{"saved": "name@3"}`, `"name"` for its latest), in every body that takes a car.
//!
//! Reading a version is a database call, so it cannot happen while a body is
//! validated (on the compute pool, synchronously). The service finds the addresses a
//! body names first ([`saved_members`]), fetches those versions, and validates the
//! body with them at hand ([`SavedSetUps`]); the car then resolves a `saved` member
//! from that table as it resolves a `preset` from the built-ins. Without a library
//! (the command line) the table is empty and a `saved` member is refused by name.

use serde::Serialize;
use serde_json::Value;
use utoipa::ToSchema;

use crate::library::Address;

/// The saved version a result was computed from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, ToSchema)]
pub struct SavedRef {
    /// The set-up's name as first saved.
    pub name: String,
    /// The version, from 1.
    pub version: i64,
    /// The version's strong ETag (as `GET /v1/setups/{name}/versions/{version}`
    /// answers it).
    pub etag: String,
}

/// One fetched version: which it is and its stored set-up (canonical JSON).
#[derive(Clone, Debug, PartialEq)]
pub struct SavedVersion {
    /// Which version.
    pub id: SavedRef,
    /// The stored set-up, as JSON.
    pub setup: Value,
}

/// The saved versions a request names, fetched before it is validated, by the
/// address the request wrote (one fetch per distinct address).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SavedSetUps {
    versions: Vec<(Address, SavedVersion)>,
}

/// Whether two addresses name the same version (names regardless of case; `name`
/// and `name@3` are different addresses even when 3 is the latest).
pub fn same_address(a: &Address, b: &Address) -> bool {
    a.name.key() == b.name.key() && a.version == b.version
}

impl SavedSetUps {
    /// Records the version fetched for `asked`.
    pub fn insert(&mut self, asked: Address, version: SavedVersion) {
        if self.get(&asked).is_none() {
            self.versions.push((asked, version));
        }
    }

    /// The version fetched for `asked`, if it was.
    pub fn get(&self, asked: &Address) -> Option<&SavedVersion> {
        self.versions
            .iter()
            .find(|(a, _)| same_address(a, asked))
            .map(|(_, v)| v)
    }

    /// Whether no version was fetched.
    pub fn is_empty(&self) -> bool {
        self.versions.is_empty()
    }
}

/// The `saved` members of a body that are valid addresses, with their paths: the
/// body's own and each `entries[k]`'s (a comparison). A `saved` that is not a string
/// or not an address, or beside a `setup` or `preset` (refused whatever the version),
/// is left to the body's validation, which names it; nothing is read for it.
pub fn saved_members(body: &Value) -> Vec<(String, Address)> {
    let mut members = Vec::new();
    let mut look = |object: &Value, path: String| {
        if let Some(address) = member_address(object) {
            members.push((path, address));
        }
    };
    look(body, "saved".to_owned());
    if let Some(Value::Array(entries)) = body.get("entries") {
        for (k, entry) in entries.iter().enumerate() {
            look(entry, format!("entries[{k}].saved"));
        }
    }
    members
}

/// The address of `object`'s `saved` member if [`saved_members`] counts it: a string
/// that is an address, with no `setup` or `preset` beside it.
fn member_address(object: &Value) -> Option<Address> {
    let given = |member: &str| object.get(member).is_some_and(|v| !v.is_null());
    match object.get("saved") {
        Some(Value::String(text)) if !given("setup") && !given("preset") => text.parse().ok(),
        _ => None,
    }
}

/// The body without the `saved` members [`saved_members`] finds (and with every other
/// member, a `saved` that is not one included): with the versions those name, all
/// that the body's answer depends on. Two bodies with the same rest and members that
/// resolve to the same versions validate alike and have one answer, whatever the
/// addresses' spelling (`car`, `CAR@2`); a `saved` left in the rest is one the body's
/// validation refuses.
pub fn without_members(body: &Value) -> Value {
    let mut rest = body.clone();
    let strip = |object: &mut Value| {
        if member_address(object).is_some()
            && let Some(object) = object.as_object_mut()
        {
            object.remove("saved");
        }
    };
    strip(&mut rest);
    if let Some(Value::Array(entries)) = rest.get_mut("entries") {
        entries.iter_mut().for_each(strip);
    }
    rest
}

/// Whether a body's bytes may name a saved version: they hold `saved`, or a `\u`
/// escape (which could spell it). A body without either cannot, so it is read and
/// computed at once, as before the library existed.
pub fn may_name_saved(bytes: &[u8]) -> bool {
    let holds = |needle: &[u8]| bytes.windows(needle.len()).any(|w| w == needle);
    holds(b"saved") || holds(b"\\u")
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn members_are_found_at_the_top_and_in_entries() {
        let body = json!({"saved": "a@2", "entries": [
            {"saved": "b", "setup": null}, {"preset": "formula"}, {"saved": "bad@0"},
            {"saved": 3}, {"saved": "c", "preset": "gp2"}]});
        let found: Vec<(String, String)> = saved_members(&body)
            .into_iter()
            .map(|(p, a)| (p, a.to_string()))
            .collect();
        assert_eq!(
            found,
            [
                ("saved".to_owned(), "a@2".to_owned()),
                ("entries[0].saved".to_owned(), "b".to_owned())
            ]
        );
    }

    #[test]
    fn the_rest_lacks_exactly_the_members() {
        let body = json!({"saved": "a@2", "speeds": [20], "entries": [
            {"saved": "b", "label": "x"}, {"saved": "bad@0"}, {"saved": 3},
            {"saved": "c", "preset": "gp2"}, {"saved": "d", "setup": null}]});
        assert_eq!(
            without_members(&body),
            json!({"speeds": [20], "entries": [
                {"label": "x"}, {"saved": "bad@0"}, {"saved": 3},
                {"saved": "c", "preset": "gp2"}, {"setup": null}]})
        );
        // Nothing to strip: the body itself.
        let plain = json!({"preset": "formula", "entries": 3});
        assert_eq!(without_members(&plain), plain);
    }

    #[test]
    fn the_byte_check_sees_escapes() {
        assert!(may_name_saved(br#"{"saved": "x"}"#));
        assert!(may_name_saved(br#"{"\u0073aved": "x"}"#));
        assert!(!may_name_saved(br#"{"preset": "formula"}"#));
        assert!(may_name_saved(br"\u"));
    }

    #[test]
    fn addresses_match_regardless_of_case() {
        let a: Address = "Monza@2".parse().unwrap();
        let b: Address = "monza@2".parse().unwrap();
        let latest: Address = "monza".parse().unwrap();
        assert!(same_address(&a, &b));
        assert!(!same_address(&a, &latest));
    }
}
