//! The library's identifiers: set-up names, version addresses (`name@3`), tags and the
//! per-version ETag, each checked where it is built so the store only sees valid ones.

use std::fmt;
use std::str::FromStr;

/// Longest set-up name, characters.
pub const MAX_NAME_CHARS: usize = 100;
/// Longest tag, characters.
pub const MAX_TAG_CHARS: usize = 50;
/// Most tags on one set-up.
pub const MAX_TAGS: usize = 32;

/// A set-up name: 1–100 characters of ASCII letters, digits and `-_. `, not `diff`
/// (a route). Names are
/// unique regardless of case: [`SetupName::key`] is the lower-cased name the store
/// keys on, [`SetupName::as_str`] the name as given.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct SetupName(String);

/// Why a name, address, tag or ETag was refused (the message names the rule).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct InvalidIdentifier(pub String);

impl SetupName {
    /// Checks `name`.
    ///
    /// # Errors
    /// The rule it breaks, quoting it.
    pub fn new(name: &str) -> Result<Self, InvalidIdentifier> {
        let chars = name.chars().count();
        if chars == 0 || chars > MAX_NAME_CHARS {
            return Err(InvalidIdentifier(format!(
                "a set-up name has 1 to {MAX_NAME_CHARS} characters, got {chars}"
            )));
        }
        if let Some(bad) = name.chars().find(|c| !is_name_char(*c)) {
            return Err(InvalidIdentifier(format!(
                "a set-up name has only ASCII letters, digits and `-_. `, got {bad:?} in {name:?}"
            )));
        }
        // `/v1/setups/diff` is a route of its own.
        if name.eq_ignore_ascii_case("diff") {
            return Err(InvalidIdentifier(
                "`diff` is not a set-up name (it is the route /v1/setups/diff)".to_owned(),
            ));
        }
        Ok(Self(name.to_owned()))
    }

    /// The name as given.
    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// The lower-cased name: the store's key, so `Monza` and `monza` are one set-up.
    pub fn key(&self) -> String {
        self.0.to_ascii_lowercase()
    }
}

impl fmt::Display for SetupName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

fn is_name_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.' | ' ')
}

/// A saved set-up's address: `name` (the latest version) or `name@3` (version 3).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Address {
    /// The set-up.
    pub name: SetupName,
    /// The version, from 1; `None` is the latest.
    pub version: Option<i64>,
}

impl FromStr for Address {
    type Err = InvalidIdentifier;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        // A name has no `@`, so the last one separates the version.
        let Some((name, version)) = s.rsplit_once('@') else {
            return Ok(Self {
                name: SetupName::new(s)?,
                version: None,
            });
        };
        let version = version
            .parse::<i64>()
            .ok()
            .filter(|v| *v >= 1 && version.bytes().all(|b| b.is_ascii_digit()))
            .ok_or_else(|| {
                InvalidIdentifier(format!(
                    "a version is a whole number from 1 (`name@3`), got {version:?} in {s:?}"
                ))
            })?;
        Ok(Self {
            name: SetupName::new(name)?,
            version: Some(version),
        })
    }
}

impl fmt::Display for Address {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.version {
            Some(v) => write!(f, "{}@{v}", self.name),
            None => write!(f, "{}", self.name),
        }
    }
}

/// Checks a tag: 1–50 characters of ASCII letters, digits and `-_.:`.
///
/// # Errors
/// The rule it breaks, quoting it.
pub fn check_tag(tag: &str) -> Result<(), InvalidIdentifier> {
    let chars = tag.chars().count();
    if chars == 0 || chars > MAX_TAG_CHARS {
        return Err(InvalidIdentifier(format!(
            "a tag has 1 to {MAX_TAG_CHARS} characters, got {chars}"
        )));
    }
    if let Some(bad) = tag
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.' | ':')))
    {
        return Err(InvalidIdentifier(format!(
            "a tag has only ASCII letters, digits and `-_.:`, got {bad:?} in {tag:?}"
        )));
    }
    Ok(())
}

/// The strong ETag of one version: `"3-<first 16 hex digits of the set-up's SHA-256>"`.
/// The version number makes it unique per set-up, the hash ties it to the content.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ETag {
    /// The version, from 1.
    pub version: i64,
    /// The first 16 hex digits of the stored set-up's SHA-256.
    pub hash: String,
}

/// Hex digits of the SHA-256 an ETag carries.
const ETAG_HASH_CHARS: usize = 16;

impl ETag {
    /// The ETag of version `version` whose set-up has SHA-256 `sha256` (hex).
    pub fn of(version: i64, sha256: &str) -> Self {
        Self {
            version,
            hash: sha256.chars().take(ETAG_HASH_CHARS).collect(),
        }
    }

    /// Reads an `If-Match` value: exactly one strong ETag as [`ETag`]'s `Display`
    /// writes it (`*`, lists and weak tags cannot say which version the writer read).
    ///
    /// # Errors
    /// What is wrong with it.
    pub fn parse_if_match(value: &str) -> Result<Self, InvalidIdentifier> {
        let bad = || {
            InvalidIdentifier(format!(
                "If-Match must be one ETag of this set-up's latest version as GET answers it \
                 (\"3-0123456789abcdef\"), got {value:?}"
            ))
        };
        let inner = value
            .trim()
            .strip_prefix('"')
            .and_then(|v| v.strip_suffix('"'))
            .ok_or_else(bad)?;
        let (version, hash) = inner.split_once('-').ok_or_else(bad)?;
        let version = version
            .parse::<i64>()
            .ok()
            .filter(|v| *v >= 1 && version.bytes().all(|b| b.is_ascii_digit()))
            .ok_or_else(bad)?;
        if hash.len() != ETAG_HASH_CHARS
            || !hash
                .bytes()
                .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
        {
            return Err(bad());
        }
        Ok(Self {
            version,
            hash: hash.to_owned(),
        })
    }

    /// Whether this ETag is that of the version with SHA-256 `sha256`.
    pub fn matches(&self, version: i64, sha256: &str) -> bool {
        self.version == version && sha256.starts_with(&self.hash)
    }
}

impl fmt::Display for ETag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\"{}-{}\"", self.version, self.hash)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        for ok in ["a", "Monza 2026 FP2", "q-1_b.c", &"x".repeat(100)] {
            assert_eq!(SetupName::new(ok).unwrap().as_str(), ok);
        }
        for bad in ["", "a/b", "a@1", "é", "a\tb", "Diff", &"x".repeat(101)] {
            assert!(SetupName::new(bad).is_err(), "{bad:?}");
        }
        assert_eq!(SetupName::new("Monza").unwrap().key(), "monza");
    }

    #[test]
    fn addresses() {
        let a: Address = "Monza FP2@12".parse().unwrap();
        assert_eq!((a.name.as_str(), a.version), ("Monza FP2", Some(12)));
        assert_eq!(a.to_string(), "Monza FP2@12");
        let latest: Address = "Monza".parse().unwrap();
        assert_eq!(latest.version, None);
        for bad in ["a@0", "a@", "a@-1", "a@+2", "a@1.5", "@1", "a@b@1"] {
            assert!(bad.parse::<Address>().is_err(), "{bad:?}");
        }
    }

    #[test]
    fn tags() {
        assert!(check_tag("track:monza").is_ok());
        for bad in ["", "two words", &"t".repeat(51)] {
            assert!(check_tag(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn etags_round_trip_and_refuse_what_cannot_name_a_version() {
        let sha = "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef";
        let tag = ETag::of(3, sha);
        assert_eq!(tag.to_string(), "\"3-0123456789abcdef\"");
        assert_eq!(ETag::parse_if_match(&tag.to_string()).unwrap(), tag);
        assert!(tag.matches(3, sha));
        assert!(!tag.matches(4, sha));
        assert!(!tag.matches(3, &sha.replace('0', "f")));
        for bad in [
            "*",
            "3-0123456789abcdef",
            "W/\"3-0123456789abcdef\"",
            "\"3-0123456789ABCDEF\"",
            "\"0-0123456789abcdef\"",
            "\"3-0123\"",
            "\"3-0123456789abcdef\", \"4-0123456789abcdef\"",
        ] {
            assert!(ETag::parse_if_match(bad).is_err(), "{bad:?}");
        }
    }
}
