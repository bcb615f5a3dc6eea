//! The set-up library (issue 13): saved, versioned set-ups in SQLite or PostgreSQL.
//!
//! - [`name`]: set-up names, `name@3` addresses, tags and the per-version ETag;
//! - [`store`]: the [`Library`] (one pool, the same queries on both databases, the
//!   embedded migrations) and its records;
//! - [`canonical`]: the canonical form a version stores (built-in tyres as text);
//! - [`diff`]: the fields that differ between two set-ups, with units;
//! - [`tokens`]: access tokens (stored as SHA-256) and their roles;
//! - [`portable`]: export / import as JSON lines, the SQLite backup;
//! - [`commands`]: `gripmap db …` and `gripmap token …`;
//! - [`error`]: [`LibraryError`], which `api` maps to statuses.
//!
//! Knows SQL and JSON text, not HTTP.

pub mod canonical;
pub mod commands;
pub mod diff;
pub mod error;
pub mod name;
pub mod portable;
pub mod store;
pub mod tokens;

pub use error::LibraryError;
pub use name::{Address, ETag, InvalidIdentifier, SetupName};
pub use store::{
    Backend, Library, ListQuery, Location, NewVersion, Page, StoredVersion, Summary, VersionMeta,
};
pub use tokens::{Caller, Role};
