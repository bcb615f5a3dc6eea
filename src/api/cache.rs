//! The cache of MAP answers that name saved versions (issue 13 item 7).
//!
//! A saved version never changes (a new one gets the next number), so a `/v1/map` or
//! `/v1/compare` body naming saved versions has one answer for as long as those
//! versions exist. The encoded JSON of that answer is kept here, so a hit costs no
//! solve and no encoding, keyed by [`CacheKey`]: the route, each `saved` member's
//! *resolved* version (name regardless of case, number and the SHA-256 of its set-up,
//! so `name`, the latest, is looked up only once it has been resolved, and a new
//! version is never answered from its predecessor's entry), and the canonical JSON of
//! the rest of the body (grid and options: everything but the addresses).
//!
//! What is not skipped on a hit: the body is still read on the pool (the key needs
//! it), the caller's access is checked and every version is fetched (so a deleted
//! set-up answers 410, a missing token 401, a missing version 404, as on a miss).
//! Only the validation and the computation are skipped: the key holds everything but
//! the addresses' spelling, so a body that fails validation never shares a key with
//! one whose answer is kept ([`crate::request::saved::without_members`]).
//!
//! Bounded by a byte budget (`--map-cache-mib`, [`super::Config::map_cache_bytes`]):
//! each entry weighs its answer, its key and [`ENTRY_OVERHEAD_BYTES`]; an answer
//! heavier than the budget is computed and not kept. Eviction is quick_cache's
//! CLOCK-Pro (recency and frequency, LRU-like). Two identical requests that miss at
//! once both compute (and the second answer replaces the first, equal, one): the
//! crate could make the second wait for the first, but then it would wait on another
//! request's deadline and cancellation, and identical requests whose answer cannot be
//! kept (too heavy, or refused) would run one after the other. Streams
//! (`/v1/map/stream`, `/v1/compare/stream`) are not cached: their progress lines are
//! the point of asking for one.

use std::fmt;

use axum::body::Bytes;
use axum::http::{HeaderName, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use quick_cache::sync::Cache;
use quick_cache::{OptionsBuilder, Weighter};
use serde_json::Value;

use super::{AppError, AppState, JobContext, Solves, compute};
use crate::library::{Address, StoredVersion};
use crate::request::saved::{same_address, without_members};

/// The response header that says whether an answer came from the cache
/// ([`CacheStatus`]).
pub const CACHE_STATUS: HeaderName = HeaderName::from_static("x-gripmap-cache");

/// Whether a `/v1/map` or `/v1/compare` answer came from the cache of answers that
/// name saved versions (the `X-Gripmap-Cache` header): `hit`, kept from an earlier
/// request naming the same versions with the same rest of the body (access and the
/// versions' existence are checked all the same; no solve, no encoding); `miss`,
/// computed for this request (as is every answer to a body naming no saved version,
/// and every answer while the cache is off).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, utoipa::ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum CacheStatus {
    /// Kept from an earlier request naming the same versions with the same rest of
    /// the body: no solve, no encoding.
    Hit,
    /// Computed for this request (and then kept if it names saved versions and the
    /// cache is on), as every answer to a body naming no saved version.
    Miss,
}

impl CacheStatus {
    /// The header's value.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Hit => "hit",
            Self::Miss => "miss",
        }
    }
}

/// Bytes counted per entry besides its answer and key: the cache's own bookkeeping
/// and the key's allocations, roughly.
pub const ENTRY_OVERHEAD_BYTES: u64 = 256;

/// The answers the cache is sized for on average (a small grid's MAP), bytes: only
/// quick_cache's estimate of how many entries it will hold (its table of recently
/// evicted keys), not a limit.
const TYPICAL_ANSWER_BYTES: u64 = 64 * 1024;

/// Which saved version a member of a body resolved to.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
struct ResolvedMember {
    /// Where in the body: `saved`, `entries[1].saved`.
    path: String,
    /// The set-up's name, lower-cased (the library's key).
    name_key: String,
    /// The version, from 1.
    version: i64,
    /// The SHA-256 of the stored set-up (hex): the version's content.
    sha256: String,
}

/// What an answer kept in the cache depends on: the route, the version each `saved`
/// member resolved to, and the rest of the body as canonical JSON (members sorted by
/// name, no white space).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct CacheKey {
    route: &'static str,
    members: Vec<ResolvedMember>,
    rest: Vec<u8>,
}

impl CacheKey {
    /// The key of `route`'s answer to a body whose rest (its canonical JSON without
    /// the members, [`rest_bytes`]) is `rest`, whose `saved` members are `members`
    /// (path and address, as [`crate::request::saved::saved_members`] finds them) and
    /// whose versions were fetched as `fetched`. `None` when a member's version is
    /// not among them (never, for what `super::saved::input` fetched) or there are no
    /// members.
    pub fn new(
        route: &'static str,
        rest: Vec<u8>,
        members: &[(String, Address)],
        fetched: &[(Address, StoredVersion)],
    ) -> Option<Self> {
        if members.is_empty() {
            return None;
        }
        let members = members
            .iter()
            .map(|(path, address)| {
                let (_, stored) = fetched.iter().find(|(a, _)| same_address(a, address))?;
                Some(ResolvedMember {
                    path: path.clone(),
                    name_key: stored.meta.name.to_ascii_lowercase(),
                    version: stored.meta.version,
                    sha256: stored.meta.sha256.clone(),
                })
            })
            .collect::<Option<Vec<_>>>()?;
        Some(Self {
            route,
            members,
            rest,
        })
    }

    /// Bytes the key holds.
    fn bytes(&self) -> u64 {
        let members: usize = self
            .members
            .iter()
            .map(|m| m.path.len() + m.name_key.len() + m.sha256.len() + 8)
            .sum();
        (self.route.len() + members + self.rest.len()) as u64
    }
}

/// The canonical JSON of `body` without its `saved` members: object members sorted by
/// name (serde_json's map without `preserve_order`), numbers as read, no white space.
///
/// # Errors
/// 500 if the value cannot be written (it was just read from JSON, so it can).
pub fn rest_bytes(body: &Value) -> Result<Vec<u8>, AppError> {
    serde_json::to_vec(&without_members(body))
        .map_err(|e| AppError::internal(format!("writing a cache key: {e}")))
}

/// An entry's weight: its answer, its key and the overhead, bytes.
#[derive(Clone, Copy, Debug)]
struct Bytesize;

impl Weighter<CacheKey, Bytes> for Bytesize {
    fn weight(&self, key: &CacheKey, answer: &Bytes) -> u64 {
        key.bytes() + answer.len() as u64 + ENTRY_OVERHEAD_BYTES
    }
}

/// Encoded answers by [`CacheKey`], within a byte budget.
pub struct MapCache {
    entries: Cache<CacheKey, Bytes, Bytesize>,
    budget_bytes: u64,
}

impl fmt::Debug for MapCache {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MapCache")
            .field("budget_bytes", &self.budget_bytes)
            .field("entries", &self.entries.len())
            .field("held_bytes", &self.entries.weight())
            .finish()
    }
}

impl MapCache {
    /// A cache of at most `budget_bytes` (answers, keys and [`ENTRY_OVERHEAD_BYTES`]
    /// per entry); `None` for a budget of 0, which disables caching.
    pub fn new(budget_bytes: u64) -> Option<Self> {
        if budget_bytes == 0 {
            return None;
        }
        // One shard: answers are large and few, and a shard's budget is its share of
        // the whole (an answer heavier than a share would never be kept); a lookup
        // holds the lock for a hash and a reference count.
        let options = OptionsBuilder::new()
            .shards(1)
            .estimated_items_capacity(
                (budget_bytes / TYPICAL_ANSWER_BYTES).clamp(16, 1 << 16) as usize
            )
            .weight_capacity(budget_bytes)
            .build()
            .ok()?;
        Some(Self {
            entries: Cache::with_options(options, Bytesize, Default::default(), Default::default()),
            budget_bytes,
        })
    }

    /// The answer kept for `key`, if any.
    pub fn get(&self, key: &CacheKey) -> Option<Bytes> {
        self.entries.get(key)
    }

    /// Keeps `answer` for `key`, evicting others to stay within the budget; an answer
    /// heavier than the budget is not kept.
    pub fn insert(&self, key: CacheKey, answer: Bytes) {
        self.entries.insert(key, answer);
    }

    /// Entries held (count).
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether nothing is held.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Bytes held, as weighed against the budget.
    pub fn held_bytes(&self) -> u64 {
        self.entries.weight()
    }
}

/// The answer to a body keyed `key`: from the cache when kept there, else computed by
/// `work` on the pool (as [`super::compute_json`]) and kept. Either way with
/// [`CACHE_STATUS`]; a body without a key (no saved version named, or no cache) is
/// always a `miss`.
pub(crate) async fn compute_cached(
    state: &AppState,
    key: Option<CacheKey>,
    work: impl FnOnce(&JobContext) -> Result<(Solves, Vec<u8>), AppError> + Send + 'static,
) -> Result<Response, AppError> {
    let cache = state.map_cache.as_deref();
    if let (Some(cache), Some(key)) = (cache, key.as_ref())
        && let Some(answer) = cache.get(key)
    {
        return Ok(json_answer(Solves(0), answer, CacheStatus::Hit));
    }
    let (solves, answer) = compute(state, work).await?;
    let answer = Bytes::from(answer);
    if let (Some(cache), Some(key)) = (cache, key) {
        cache.insert(key, answer.clone());
    }
    Ok(json_answer(solves, answer, CacheStatus::Miss))
}

/// A JSON answer with its solves (for the request log) and cache status.
fn json_answer(solves: Solves, answer: Bytes, status: CacheStatus) -> Response {
    (
        [
            (
                header::CONTENT_TYPE,
                HeaderValue::from_static("application/json"),
            ),
            (CACHE_STATUS, HeaderValue::from_static(status.as_str())),
        ],
        axum::Extension(solves),
        answer,
    )
        .into_response()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::library::VersionMeta;
    use serde_json::json;

    fn stored(name: &str, version: i64, sha256: &str) -> StoredVersion {
        StoredVersion {
            meta: VersionMeta {
                name: name.to_owned(),
                version,
                sha256: sha256.to_owned(),
                author: "local".to_owned(),
                saved_at_ms: 0,
                note: None,
            },
            setup: "{}".to_owned(),
        }
    }

    fn key(body: Value, fetched: &[(Address, StoredVersion)]) -> Option<CacheKey> {
        let members = crate::request::saved::saved_members(&body);
        CacheKey::new("/v1/map", rest_bytes(&body).unwrap(), &members, fetched)
    }

    #[test]
    fn the_key_is_the_resolved_version_and_the_canonical_rest() {
        let latest: Address = "Car".parse().unwrap();
        let two: Address = "car@2".parse().unwrap();
        let v2 = stored("car", 2, "ab");
        let fetched = [(latest, v2.clone()), (two, v2)];
        let a = key(
            json!({"saved": "Car", "speeds": [20, 40], "ay_levels": [5]}),
            &fetched,
        );
        // Another spelling of the address that resolved alike, members in another
        // order: the same key.
        let b = key(
            serde_json::from_str(r#"{"ay_levels":[5], "speeds":[20,40], "saved":"car@2"}"#)
                .unwrap(),
            &fetched,
        );
        assert!(a.is_some());
        assert_eq!(a, b);
        // Another grid, another version or another content: another key.
        let c = key(
            json!({"saved": "Car", "speeds": [20, 41], "ay_levels": [5]}),
            &fetched,
        );
        assert_ne!(a, c);
        let v3 = [("car".parse().unwrap(), stored("car", 3, "cd"))];
        let d = key(
            json!({"saved": "car", "speeds": [20, 40], "ay_levels": [5]}),
            &v3,
        );
        assert_ne!(a, d);
        let same_number = [("car".parse().unwrap(), stored("car", 2, "ef"))];
        let e = key(
            json!({"saved": "car", "speeds": [20, 40], "ay_levels": [5]}),
            &same_number,
        );
        assert_ne!(a, e);
        // No member, or a member whose version was not fetched: no key.
        assert_eq!(key(json!({"preset": "formula"}), &fetched), None);
        assert_eq!(key(json!({"saved": "other"}), &fetched), None);
    }

    #[test]
    fn a_version_moved_to_another_member_is_another_key() {
        let fetched = [
            ("a@1".parse().unwrap(), stored("a", 1, "aa")),
            ("b@1".parse().unwrap(), stored("b", 1, "bb")),
        ];
        let ab = key(
            json!({"entries": [{"saved": "a@1"}, {"saved": "b@1"}]}),
            &fetched,
        );
        let ba = key(
            json!({"entries": [{"saved": "b@1"}, {"saved": "a@1"}]}),
            &fetched,
        );
        assert_ne!(ab, ba);
    }

    fn some_key(n: u8) -> CacheKey {
        let fetched = [("car@1".parse().unwrap(), stored("car", 1, "aa"))];
        key(json!({"saved": "car@1", "speeds": [n]}), &fetched).unwrap()
    }

    #[test]
    fn the_budget_bounds_what_is_held() {
        assert!(MapCache::new(0).is_none());
        let answer = Bytes::from(vec![b' '; 10_000]);
        let cache = MapCache::new(35_000).unwrap();
        for n in 0..10 {
            cache.insert(some_key(n), answer.clone());
            assert!(cache.held_bytes() <= 35_000, "{cache:?}");
        }
        assert_eq!(cache.len(), 3, "{cache:?}");
        // The latest is kept.
        assert_eq!(cache.get(&some_key(9)), Some(answer));
        // An answer heavier than the budget is not.
        cache.insert(some_key(20), Bytes::from(vec![b' '; 40_000]));
        assert_eq!(cache.get(&some_key(20)), None);
        assert!(cache.held_bytes() <= 35_000);
    }
}
