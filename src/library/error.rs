//! What the library can refuse or fail with; `api` gives each a status.

use super::store::VersionMeta;

/// A library operation's failure.
#[derive(Debug, thiserror::Error)]
pub enum LibraryError {
    /// No set-up has this name.
    #[error("no set-up is named {0:?}")]
    NotFound(String),
    /// The set-up exists but not this version.
    #[error("set-up {name:?} has no version {version} (its latest is {latest})")]
    VersionNotFound {
        /// The set-up.
        name: String,
        /// The version asked for.
        version: i64,
        /// Its latest version.
        latest: i64,
    },
    /// The set-up is a tombstone (reading it).
    #[error("set-up {0:?} was deleted (an admin can restore it)")]
    Gone(String),
    /// The set-up is a tombstone (writing it).
    #[error("set-up {0:?} was deleted: restore it before saving a version")]
    Deleted(String),
    /// Creating a name that exists (regardless of case).
    #[error(
        "set-up {0:?} exists: save a new version with If-Match set to its latest version's ETag"
    )]
    Exists(String),
    /// The writer's `If-Match` is not the latest version's ETag.
    #[error("set-up {:?} is at version {}: the If-Match given is not its latest version's ETag", current.name, current.version)]
    Stale {
        /// The latest version.
        current: Box<VersionMeta>,
    },
    /// Restoring a set-up that is not deleted.
    #[error("set-up {0:?} is not deleted")]
    NotDeleted(String),
    /// More tags than [`super::name::MAX_TAGS`].
    #[error("a set-up has at most {max} tags, this change leaves {0}", max = super::name::MAX_TAGS)]
    TooManyTags(usize),
    /// A token name already used (tokens are never reused, even revoked).
    #[error("a token named {0:?} exists")]
    TokenExists(String),
    /// No live token has this name.
    #[error("no token is named {0:?} (or it was revoked)")]
    TokenNotFound(String),
    /// An import refused (line 0: the file as a whole).
    #[error("import, line {line}: {message}")]
    Import {
        /// The line, from 1.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// `db backup` on PostgreSQL.
    #[error("`db backup` copies an SQLite file; on PostgreSQL use `db export` (or pg_dump)")]
    NotSqlite,
    /// The platform names no data directory for the default SQLite file.
    #[error("no data directory is known for this user: give --db PATH (or GRIPMAP_DB)")]
    NoDataDir,
    /// The database could not be opened.
    #[error("cannot open the library at {location}: {source}")]
    Open {
        /// Where (a PostgreSQL URL without its password).
        location: String,
        /// Why.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A migration failed.
    #[error("migrating the library: {0}")]
    Migrate(#[from] sqlx::migrate::MigrateError),
    /// Any other database error.
    #[error("library database: {0}")]
    Database(#[from] sqlx::Error),
}
