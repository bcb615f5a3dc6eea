//! The set-up store: one [`Library`] over SQLite or PostgreSQL through sqlx's `Any`
//! driver, so both run the same queries (positional `$n` parameters, which SQLite reads
//! too; only types both know). Every value from a request is a bound parameter; no SQL
//! text is ever built from input.
//!
//! Lost updates are impossible by construction: a new version is written in a
//! transaction whose first statement moves `setups.latest_version` from the version
//! the writer read (its `If-Match`) to the next one, so of two writers that read the
//! same version exactly one moves it; the other finds it moved and gets
//! [`LibraryError::Stale`]. The first statement of every write transaction is a write,
//! so SQLite takes its lock (waiting on its busy timeout) before reading, and
//! PostgreSQL re-checks the row after a concurrent commit.

use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use sqlx::any::{AnyPoolOptions, AnyRow};
use sqlx::migrate::{Migration, MigrationSource, MigrationType, Migrator};
use sqlx::{AnyPool, Row};

use super::error::LibraryError;
use super::name::{ETag, SetupName};

/// Where the library lives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// An SQLite file (created with its directory on first start; WAL mode).
    Sqlite(PathBuf),
    /// A PostgreSQL URL, `postgres://user:password@host:port/database`.
    Postgres(String),
}

impl Location {
    /// The library from the command line: `--database-url` if given, else `--db`, else
    /// `library.sqlite3` in gripmap's folder of the user's data directory.
    ///
    /// # Errors
    /// [`LibraryError::NoDataDir`] when neither is given and the platform names no
    /// data directory.
    pub fn from_args(
        db: Option<PathBuf>,
        database_url: Option<String>,
    ) -> Result<Self, LibraryError> {
        if let Some(url) = database_url {
            return Ok(Self::Postgres(url));
        }
        match db {
            Some(path) => Ok(Self::Sqlite(path)),
            None => Ok(Self::Sqlite(default_sqlite_path()?)),
        }
    }
}

/// `library.sqlite3` in the `gripmap` folder of the user's data directory
/// (`$XDG_DATA_HOME` or `~/.local/share` on Linux).
///
/// # Errors
/// [`LibraryError::NoDataDir`] when the platform names none.
pub fn default_sqlite_path() -> Result<PathBuf, LibraryError> {
    let dir = dirs::data_dir().ok_or(LibraryError::NoDataDir)?;
    Ok(dir.join("gripmap").join("library.sqlite3"))
}

/// Shown in logs and errors: a PostgreSQL URL without its user and password.
impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Sqlite(path) => write!(f, "SQLite {}", path.display()),
            Self::Postgres(url) => {
                let redacted = match (url.split_once("://"), url.rsplit_once('@')) {
                    (Some((scheme, _)), Some((_, host))) => format!("{scheme}://…@{host}"),
                    _ => url.clone(),
                };
                write!(f, "PostgreSQL {redacted}")
            }
        }
    }
}

/// The schema's migrations, embedded in the binary, applied in order at start and by
/// `gripmap db migrate`.
const MIGRATIONS: &[(i64, &str, &str)] = &[(
    1,
    "library",
    include_str!("../../migrations/0001_library.sql"),
)];

/// [`MIGRATIONS`] as sqlx's migrator reads them.
#[derive(Debug)]
struct Embedded;

impl<'s> MigrationSource<'s> for Embedded {
    fn resolve(
        self,
    ) -> std::pin::Pin<
        Box<dyn Future<Output = Result<Vec<Migration>, sqlx::error::BoxDynError>> + Send + 's>,
    > {
        Box::pin(async {
            Ok(MIGRATIONS
                .iter()
                .map(|(version, description, sql)| {
                    Migration::new(
                        *version,
                        Cow::Borrowed(description),
                        MigrationType::Simple,
                        Cow::Borrowed(sql),
                        false,
                    )
                })
                .collect())
        })
    }
}

/// Milliseconds since the Unix epoch, now.
pub(crate) fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| i64::try_from(d.as_millis()).unwrap_or(i64::MAX))
}

/// A saved version without its set-up.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VersionMeta {
    /// The set-up's name as first saved.
    pub name: String,
    /// The version, from 1.
    pub version: i64,
    /// SHA-256 of the stored set-up text (hex).
    pub sha256: String,
    /// Who saved it (a token's name, or `local` on an open library).
    pub author: String,
    /// When, ms since the Unix epoch.
    pub saved_at_ms: i64,
    /// Why, as given.
    pub note: Option<String>,
}

impl VersionMeta {
    /// The version's strong ETag.
    pub fn etag(&self) -> ETag {
        ETag::of(self.version, &self.sha256)
    }
}

/// A saved version with its set-up.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StoredVersion {
    /// Who, when, why.
    pub meta: VersionMeta,
    /// The set-up in canonical form, JSON text exactly as stored.
    pub setup: String,
}

/// A set-up in a listing.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Summary {
    /// The name as first saved.
    pub name: String,
    /// Its latest version.
    pub latest_version: i64,
    /// Its tags, sorted.
    pub tags: Vec<String>,
    /// When it was created, ms since the Unix epoch.
    pub created_at_ms: i64,
    /// When a version or its tags last changed, ms since the Unix epoch.
    pub updated_at_ms: i64,
    /// Who saved the latest version (a token's name, `local` on an open library).
    pub latest_author: String,
    /// The latest version's note, if it has one.
    pub latest_note: Option<String>,
}

/// A version to save.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NewVersion {
    /// The canonical set-up, JSON text.
    pub setup: String,
    /// Who saves it.
    pub author: String,
    /// Why.
    pub note: Option<String>,
    /// The set-up's tags from now on (checked); `None` keeps them.
    pub tags: Option<Vec<String>>,
}

/// A listing's filter and page.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ListQuery {
    /// Only set-ups with this tag.
    pub tag: Option<String>,
    /// Only names starting with this (regardless of case).
    pub prefix: Option<String>,
    /// The page after this cursor ([`Page::next`] of the previous page).
    pub after: Option<String>,
    /// Most set-ups on the page.
    pub limit: u32,
}

/// One page of a listing.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Page {
    /// The set-ups, by name regardless of case.
    pub items: Vec<Summary>,
    /// The cursor of the next page, if there may be one.
    pub next: Option<String>,
}

/// Which database a [`Library`] runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// SQLite.
    Sqlite,
    /// PostgreSQL.
    Postgres,
}

/// The set-up library: a connection pool and the queries.
#[derive(Clone, Debug)]
pub struct Library {
    pool: AnyPool,
    backend: Backend,
}

/// The state of a set-up row, read to explain why a conditional write changed nothing.
enum RowState {
    Missing,
    Deleted,
    Live,
}

impl Library {
    /// Opens (creating an SQLite file and its directory if needed) and migrates.
    ///
    /// # Errors
    /// [`LibraryError::Open`] naming the location, or a migration's error.
    pub async fn open(location: &Location) -> Result<Self, LibraryError> {
        let library = Self::connect(location).await?;
        library.migrate().await?;
        Ok(library)
    }

    /// Connects without migrating (`gripmap db migrate` migrates itself).
    ///
    /// # Errors
    /// [`LibraryError::Open`] naming the location.
    pub async fn connect(location: &Location) -> Result<Self, LibraryError> {
        sqlx::any::install_default_drivers();
        let open_error = |source: Box<dyn std::error::Error + Send + Sync>| LibraryError::Open {
            location: location.to_string(),
            source,
        };
        let (url, backend, max) = match location {
            Location::Sqlite(path) => {
                create_parent(path).map_err(|e| open_error(Box::new(e)))?;
                (sqlite_url(path), Backend::Sqlite, 4)
            }
            Location::Postgres(url) => (url.clone(), Backend::Postgres, 8),
        };
        let pool = AnyPoolOptions::new()
            .max_connections(max)
            .acquire_timeout(Duration::from_secs(10))
            .connect(&url)
            .await
            .map_err(|e| open_error(Box::new(e)))?;
        if backend == Backend::Sqlite {
            // Persistent in the file: every later connection opens it in WAL mode, so
            // readers never wait for the writer.
            let mode: String = sqlx::query_scalar("PRAGMA journal_mode = WAL")
                .fetch_one(&pool)
                .await
                .map_err(|e| open_error(Box::new(e)))?;
            if !mode.eq_ignore_ascii_case("wal") {
                return Err(open_error(
                    format!("SQLite refused WAL mode (journal mode {mode})").into(),
                ));
            }
        }
        Ok(Self { pool, backend })
    }

    /// Applies the migrations not yet applied; the versions applied now.
    ///
    /// # Errors
    /// [`LibraryError::Migrate`].
    pub async fn migrate(&self) -> Result<Vec<i64>, LibraryError> {
        let before = self.applied_migrations().await.unwrap_or_default();
        let migrator = Migrator::new(Embedded).await?;
        migrator.run(&self.pool).await?;
        let after = self.applied_migrations().await?;
        Ok(after.into_iter().filter(|v| !before.contains(v)).collect())
    }

    /// The migration versions recorded in the database.
    async fn applied_migrations(&self) -> Result<Vec<i64>, LibraryError> {
        let rows =
            sqlx::query("SELECT version FROM _sqlx_migrations WHERE success ORDER BY version")
                .fetch_all(&self.pool)
                .await?;
        rows.iter()
            .map(|r| r.try_get::<i64, _>("version").map_err(LibraryError::from))
            .collect()
    }

    /// Which database this is.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The pool, for the token queries and the tests' checks.
    pub(crate) fn pool(&self) -> &AnyPool {
        &self.pool
    }

    /// Closes the pool (an SQLite file is complete on disk after this).
    pub async fn close(&self) {
        self.pool.close().await;
    }

    /// Creates set-up `name` with its version 1.
    ///
    /// # Errors
    /// [`LibraryError::Exists`] when the name is taken (regardless of case),
    /// [`LibraryError::Deleted`] when it is a tombstone.
    pub async fn create(
        &self,
        name: &SetupName,
        new: &NewVersion,
    ) -> Result<VersionMeta, LibraryError> {
        let key = name.key();
        let now = now_ms();
        let mut tx = self.pool.begin().await?;
        let inserted = sqlx::query(
            "INSERT INTO setups (name_key, name, latest_version, created_at, updated_at) \
             VALUES ($1, $2, 1, $3, $3)",
        )
        .bind(&key)
        .bind(name.as_str())
        .bind(now)
        .execute(&mut *tx)
        .await;
        match inserted {
            Ok(_) => {}
            Err(e) if is_unique_violation(&e) => {
                tx.rollback().await?;
                return Err(match self.row_state(&key).await? {
                    RowState::Deleted => LibraryError::Deleted(name.to_string()),
                    _ => LibraryError::Exists(name.to_string()),
                });
            }
            Err(e) => return Err(e.into()),
        }
        let meta = insert_version(&mut tx, &key, name.as_str(), 1, new, now).await?;
        if let Some(tags) = &new.tags {
            replace_tags(&mut tx, &key, tags).await?;
        }
        tx.commit().await?;
        Ok(meta)
    }

    /// Saves a new version of `name`, which the writer read as `read` (its
    /// `If-Match`).
    ///
    /// # Errors
    /// [`LibraryError::Stale`] with the current version when `read` is not the latest
    /// version's ETag; [`LibraryError::NotFound`], [`LibraryError::Deleted`].
    pub async fn append(
        &self,
        name: &SetupName,
        read: &ETag,
        new: &NewVersion,
    ) -> Result<VersionMeta, LibraryError> {
        let key = name.key();
        let now = now_ms();
        let next = read.version + 1;
        let mut tx = self.pool.begin().await?;
        let moved = sqlx::query(
            "UPDATE setups SET latest_version = $1, updated_at = $2 \
             WHERE name_key = $3 AND latest_version = $4 AND deleted_at IS NULL",
        )
        .bind(next)
        .bind(now)
        .bind(&key)
        .bind(read.version)
        .execute(&mut *tx)
        .await?
        .rows_affected();
        if moved == 0 {
            tx.rollback().await?;
            return Err(match self.row_state(&key).await? {
                RowState::Missing => LibraryError::NotFound(name.to_string()),
                RowState::Deleted => LibraryError::Deleted(name.to_string()),
                RowState::Live => self.stale(name).await?,
            });
        }
        let (stored_name, sha256): (String, String) = {
            let row = sqlx::query(
                "SELECT s.name, v.sha256 FROM setups s JOIN setup_versions v \
                 ON v.name_key = s.name_key WHERE s.name_key = $1 AND v.version = $2",
            )
            .bind(&key)
            .bind(read.version)
            .fetch_one(&mut *tx)
            .await?;
            (row.try_get("name")?, row.try_get("sha256")?)
        };
        if !read.matches(read.version, &sha256) {
            // The right number but another content's hash: not what the writer read.
            tx.rollback().await?;
            return Err(self.stale(name).await?);
        }
        let meta = insert_version(&mut tx, &key, &stored_name, next, new, now).await?;
        if let Some(tags) = &new.tags {
            replace_tags(&mut tx, &key, tags).await?;
        }
        tx.commit().await?;
        Ok(meta)
    }

    /// [`LibraryError::Stale`] with the latest version of `name`.
    async fn stale(&self, name: &SetupName) -> Result<LibraryError, LibraryError> {
        let current = self.get(name, None).await?.meta;
        Ok(LibraryError::Stale {
            current: Box::new(current),
        })
    }

    async fn row_state(&self, key: &str) -> Result<RowState, LibraryError> {
        let row = sqlx::query("SELECT deleted_at FROM setups WHERE name_key = $1")
            .bind(key)
            .fetch_optional(&self.pool)
            .await?;
        Ok(match row {
            None => RowState::Missing,
            Some(row) => match row.try_get::<Option<i64>, _>("deleted_at")? {
                Some(_) => RowState::Deleted,
                None => RowState::Live,
            },
        })
    }

    /// Version `version` of `name` (`None`: the latest), with its set-up.
    ///
    /// # Errors
    /// [`LibraryError::NotFound`], [`LibraryError::Gone`] (a tombstone),
    /// [`LibraryError::VersionNotFound`].
    pub async fn get(
        &self,
        name: &SetupName,
        version: Option<i64>,
    ) -> Result<StoredVersion, LibraryError> {
        let key = name.key();
        let latest = self.live_latest(name).await?;
        let n = version.unwrap_or(latest);
        let row = sqlx::query(
            "SELECT s.name, v.version, v.sha256, v.author, v.saved_at, v.note, v.setup \
             FROM setups s JOIN setup_versions v ON v.name_key = s.name_key \
             WHERE s.name_key = $1 AND v.version = $2",
        )
        .bind(&key)
        .bind(n)
        .fetch_optional(&self.pool)
        .await?
        .ok_or_else(|| LibraryError::VersionNotFound {
            name: name.to_string(),
            version: n,
            latest,
        })?;
        Ok(StoredVersion {
            meta: version_meta(&row)?,
            setup: row.try_get("setup")?,
        })
    }

    /// The latest version of a set-up that is not a tombstone.
    async fn live_latest(&self, name: &SetupName) -> Result<i64, LibraryError> {
        let row = sqlx::query("SELECT latest_version, deleted_at FROM setups WHERE name_key = $1")
            .bind(name.key())
            .fetch_optional(&self.pool)
            .await?
            .ok_or_else(|| LibraryError::NotFound(name.to_string()))?;
        if row.try_get::<Option<i64>, _>("deleted_at")?.is_some() {
            return Err(LibraryError::Gone(name.to_string()));
        }
        Ok(row.try_get("latest_version")?)
    }

    /// Every version of `name`, oldest first, without the set-ups.
    ///
    /// # Errors
    /// [`LibraryError::NotFound`], [`LibraryError::Gone`].
    pub async fn versions(&self, name: &SetupName) -> Result<Vec<VersionMeta>, LibraryError> {
        self.live_latest(name).await?;
        let rows = sqlx::query(
            "SELECT s.name, v.version, v.sha256, v.author, v.saved_at, v.note \
             FROM setups s JOIN setup_versions v ON v.name_key = s.name_key \
             WHERE s.name_key = $1 ORDER BY v.version",
        )
        .bind(name.key())
        .fetch_all(&self.pool)
        .await?;
        rows.iter().map(version_meta).collect()
    }

    /// The set-ups that are not tombstones, filtered, one page, by name regardless of
    /// case.
    ///
    /// # Errors
    /// A database error.
    pub async fn list(&self, query: &ListQuery) -> Result<Page, LibraryError> {
        // '' means "no filter": NULL parameters would need a type PostgreSQL cannot
        // infer in `$n IS NULL`.
        let after = query.after.clone().unwrap_or_default();
        let prefix = query
            .prefix
            .as_deref()
            .unwrap_or_default()
            .to_ascii_lowercase();
        let tag = query.tag.clone().unwrap_or_default();
        let limit = i64::from(query.limit.max(1));
        let rows = sqlx::query(
            "SELECT p.name_key, p.name, p.latest_version, p.created_at, p.updated_at, \
                    p.author, p.note, t.tag \
             FROM (SELECT s.name_key, s.name, s.latest_version, s.created_at, s.updated_at, \
                          v.author, v.note \
                   FROM setups s \
                   JOIN setup_versions v \
                     ON v.name_key = s.name_key AND v.version = s.latest_version \
                   WHERE s.deleted_at IS NULL AND s.name_key > $1 \
                     AND substr(s.name_key, 1, length($2)) = $2 \
                     AND ($3 = '' OR EXISTS (SELECT 1 FROM setup_tags f \
                                             WHERE f.name_key = s.name_key AND f.tag = $3)) \
                   ORDER BY s.name_key LIMIT $4) p \
             LEFT JOIN setup_tags t ON t.name_key = p.name_key \
             ORDER BY p.name_key, t.tag",
        )
        .bind(after)
        .bind(prefix)
        .bind(tag)
        .bind(limit)
        .fetch_all(&self.pool)
        .await?;
        let mut items: Vec<Summary> = Vec::new();
        let mut last_key = None::<String>;
        for row in &rows {
            let key: String = row.try_get("name_key")?;
            if last_key.as_deref() != Some(key.as_str()) {
                items.push(Summary {
                    name: row.try_get("name")?,
                    latest_version: row.try_get("latest_version")?,
                    tags: Vec::new(),
                    created_at_ms: row.try_get("created_at")?,
                    updated_at_ms: row.try_get("updated_at")?,
                    latest_author: row.try_get("author")?,
                    latest_note: row.try_get("note")?,
                });
                last_key = Some(key);
            }
            if let (Some(item), Some(tag)) =
                (items.last_mut(), row.try_get::<Option<String>, _>("tag")?)
            {
                item.tags.push(tag);
            }
        }
        let full = i64::try_from(items.len()).unwrap_or(i64::MAX) >= limit;
        Ok(Page {
            next: if full { last_key } else { None },
            items,
        })
    }

    /// Adds and removes tags of `name` (a tag both added and removed is removed); its
    /// tags after.
    ///
    /// # Errors
    /// [`LibraryError::NotFound`], [`LibraryError::Gone`], [`LibraryError::TooManyTags`].
    pub async fn tag(
        &self,
        name: &SetupName,
        add: &[String],
        remove: &[String],
    ) -> Result<Vec<String>, LibraryError> {
        let key = name.key();
        let mut tx = self.pool.begin().await?;
        let touched = sqlx::query(
            "UPDATE setups SET updated_at = $1 WHERE name_key = $2 AND deleted_at IS NULL",
        )
        .bind(now_ms())
        .bind(&key)
        .execute(&mut *tx)
        .await?
        .rows_affected();
        if touched == 0 {
            tx.rollback().await?;
            return Err(match self.row_state(&key).await? {
                RowState::Deleted => LibraryError::Gone(name.to_string()),
                _ => LibraryError::NotFound(name.to_string()),
            });
        }
        for tag in add {
            sqlx::query(
                "INSERT INTO setup_tags (name_key, tag) VALUES ($1, $2) \
                 ON CONFLICT (name_key, tag) DO NOTHING",
            )
            .bind(&key)
            .bind(tag)
            .execute(&mut *tx)
            .await?;
        }
        for tag in remove {
            sqlx::query("DELETE FROM setup_tags WHERE name_key = $1 AND tag = $2")
                .bind(&key)
                .bind(tag)
                .execute(&mut *tx)
                .await?;
        }
        let tags = tags_of(&mut tx, &key).await?;
        if tags.len() > super::name::MAX_TAGS {
            tx.rollback().await?;
            return Err(LibraryError::TooManyTags(tags.len()));
        }
        tx.commit().await?;
        Ok(tags)
    }

    /// The tags of `name`, sorted.
    ///
    /// # Errors
    /// A database error (an unknown name has none).
    pub async fn tags(&self, name: &SetupName) -> Result<Vec<String>, LibraryError> {
        let mut conn = self.pool.acquire().await?;
        tags_of(&mut conn, &name.key()).await
    }

    /// Makes `name` a tombstone: it answers 410 until restored; its versions stay.
    ///
    /// # Errors
    /// [`LibraryError::NotFound`], [`LibraryError::Gone`] when it already is one.
    pub async fn delete(&self, name: &SetupName, by: &str) -> Result<(), LibraryError> {
        let key = name.key();
        let done = sqlx::query(
            "UPDATE setups SET deleted_at = $1, deleted_by = $2 \
             WHERE name_key = $3 AND deleted_at IS NULL",
        )
        .bind(now_ms())
        .bind(by)
        .bind(&key)
        .execute(&self.pool)
        .await?
        .rows_affected();
        if done == 0 {
            return Err(match self.row_state(&key).await? {
                RowState::Deleted => LibraryError::Gone(name.to_string()),
                _ => LibraryError::NotFound(name.to_string()),
            });
        }
        Ok(())
    }

    /// Undoes [`Library::delete`]; the latest version after.
    ///
    /// # Errors
    /// [`LibraryError::NotFound`], [`LibraryError::NotDeleted`].
    pub async fn restore(&self, name: &SetupName) -> Result<VersionMeta, LibraryError> {
        let key = name.key();
        let done = sqlx::query(
            "UPDATE setups SET deleted_at = NULL, deleted_by = NULL \
             WHERE name_key = $1 AND deleted_at IS NOT NULL",
        )
        .bind(&key)
        .execute(&self.pool)
        .await?
        .rows_affected();
        if done == 0 {
            return Err(match self.row_state(&key).await? {
                RowState::Live => LibraryError::NotDeleted(name.to_string()),
                _ => LibraryError::NotFound(name.to_string()),
            });
        }
        Ok(self.get(name, None).await?.meta)
    }
}

/// Inserts version `version` of the set-up keyed `key`.
async fn insert_version(
    conn: &mut sqlx::AnyConnection,
    key: &str,
    name: &str,
    version: i64,
    new: &NewVersion,
    now: i64,
) -> Result<VersionMeta, LibraryError> {
    let sha256 = crate::request::tyre::sha256_hex(&new.setup);
    sqlx::query(
        "INSERT INTO setup_versions (name_key, version, setup, sha256, author, saved_at, note) \
         VALUES ($1, $2, $3, $4, $5, $6, $7)",
    )
    .bind(key)
    .bind(version)
    .bind(&new.setup)
    .bind(&sha256)
    .bind(&new.author)
    .bind(now)
    .bind(new.note.clone())
    .execute(&mut *conn)
    .await?;
    Ok(VersionMeta {
        name: name.to_owned(),
        version,
        sha256,
        author: new.author.clone(),
        saved_at_ms: now,
        note: new.note.clone(),
    })
}

async fn replace_tags(
    conn: &mut sqlx::AnyConnection,
    key: &str,
    tags: &[String],
) -> Result<(), LibraryError> {
    sqlx::query("DELETE FROM setup_tags WHERE name_key = $1")
        .bind(key)
        .execute(&mut *conn)
        .await?;
    for tag in tags {
        sqlx::query(
            "INSERT INTO setup_tags (name_key, tag) VALUES ($1, $2) \
             ON CONFLICT (name_key, tag) DO NOTHING",
        )
        .bind(key)
        .bind(tag)
        .execute(&mut *conn)
        .await?;
    }
    Ok(())
}

async fn tags_of(conn: &mut sqlx::AnyConnection, key: &str) -> Result<Vec<String>, LibraryError> {
    let rows = sqlx::query("SELECT tag FROM setup_tags WHERE name_key = $1 ORDER BY tag")
        .bind(key)
        .fetch_all(&mut *conn)
        .await?;
    rows.iter()
        .map(|r| r.try_get::<String, _>("tag").map_err(LibraryError::from))
        .collect()
}

fn version_meta(row: &AnyRow) -> Result<VersionMeta, LibraryError> {
    Ok(VersionMeta {
        name: row.try_get("name")?,
        version: row.try_get("version")?,
        sha256: row.try_get("sha256")?,
        author: row.try_get("author")?,
        saved_at_ms: row.try_get("saved_at")?,
        note: row.try_get("note")?,
    })
}

fn is_unique_violation(e: &sqlx::Error) -> bool {
    matches!(e, sqlx::Error::Database(d) if d.is_unique_violation())
}

fn create_parent(path: &Path) -> std::io::Result<()> {
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => std::fs::create_dir_all(dir),
        _ => Ok(()),
    }
}

/// The sqlx URL of an SQLite file, created if missing (the path percent-encoded by
/// sqlx itself).
fn sqlite_url(path: &Path) -> String {
    use sqlx::ConnectOptions;
    sqlx::sqlite::SqliteConnectOptions::new()
        .filename(path)
        .create_if_missing(true)
        .to_url_lossy()
        .to_string()
}
