//! The portable backup: the whole library as JSON lines (`gripmap db export` /
//! `db import`), the same on both databases. One line per record, in an order that
//! imports in one pass: each set-up, then its versions (oldest first), then the
//! tokens (their hashes only). Every stored field is written as stored (a version's
//! set-up as its exact text), so export → import → export gives the same bytes.

use serde::{Deserialize, Serialize};
use sqlx::Row;

use super::error::LibraryError;
use super::store::Library;

/// One line of an export.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Record {
    /// A set-up (its tombstone and tags included).
    Setup {
        /// The name as first saved.
        name: String,
        /// Its latest version.
        latest_version: i64,
        /// ms since the Unix epoch.
        created_at: i64,
        /// ms since the Unix epoch.
        updated_at: i64,
        /// ms since the Unix epoch, when deleted.
        deleted_at: Option<i64>,
        /// Who deleted it.
        deleted_by: Option<String>,
        /// Its tags, sorted.
        tags: Vec<String>,
    },
    /// A version of the set-up on the line before it.
    Version {
        /// The set-up's name.
        name: String,
        /// The version.
        version: i64,
        /// The set-up's exact stored text.
        setup: String,
        /// Its SHA-256 (checked on import).
        sha256: String,
        /// Who saved it.
        author: String,
        /// ms since the Unix epoch.
        saved_at: i64,
        /// Why.
        note: Option<String>,
    },
    /// A token (its hash, never the token).
    Token {
        /// Its name.
        name: String,
        /// `read`, `write` or `admin`.
        role: String,
        /// SHA-256 of the token, hex.
        sha256: String,
        /// ms since the Unix epoch.
        created_at: i64,
        /// ms since the Unix epoch, when revoked.
        revoked_at: Option<i64>,
    },
}

impl Library {
    /// Every record, as JSON lines.
    ///
    /// # Errors
    /// A database error.
    pub async fn export(&self) -> Result<String, LibraryError> {
        // One transaction: a consistent snapshot while writers go on.
        let mut tx = self.pool().begin().await?;
        let mut out = String::new();
        let mut push = |record: &Record| -> Result<(), LibraryError> {
            let line = serde_json::to_string(record)
                .map_err(|e| LibraryError::Database(sqlx::Error::Decode(e.into())))?;
            out.push_str(&line);
            out.push('\n');
            Ok(())
        };
        let setups = sqlx::query(
            "SELECT name_key, name, latest_version, created_at, updated_at, deleted_at, deleted_by \
             FROM setups ORDER BY name_key",
        )
        .fetch_all(&mut *tx)
        .await?;
        for s in &setups {
            let key: String = s.try_get("name_key")?;
            let name: String = s.try_get("name")?;
            let tags = sqlx::query("SELECT tag FROM setup_tags WHERE name_key = $1 ORDER BY tag")
                .bind(&key)
                .fetch_all(&mut *tx)
                .await?
                .iter()
                .map(|r| r.try_get::<String, _>("tag"))
                .collect::<Result<Vec<_>, _>>()?;
            push(&Record::Setup {
                name: name.clone(),
                latest_version: s.try_get("latest_version")?,
                created_at: s.try_get("created_at")?,
                updated_at: s.try_get("updated_at")?,
                deleted_at: s.try_get("deleted_at")?,
                deleted_by: s.try_get("deleted_by")?,
                tags,
            })?;
            let versions = sqlx::query(
                "SELECT version, setup, sha256, author, saved_at, note FROM setup_versions \
                 WHERE name_key = $1 ORDER BY version",
            )
            .bind(&key)
            .fetch_all(&mut *tx)
            .await?;
            for v in &versions {
                push(&Record::Version {
                    name: name.clone(),
                    version: v.try_get("version")?,
                    setup: v.try_get("setup")?,
                    sha256: v.try_get("sha256")?,
                    author: v.try_get("author")?,
                    saved_at: v.try_get("saved_at")?,
                    note: v.try_get("note")?,
                })?;
            }
        }
        let tokens = sqlx::query(
            "SELECT name, role, sha256, created_at, revoked_at FROM tokens ORDER BY name",
        )
        .fetch_all(&mut *tx)
        .await?;
        for t in &tokens {
            push(&Record::Token {
                name: t.try_get("name")?,
                role: t.try_get("role")?,
                sha256: t.try_get("sha256")?,
                created_at: t.try_get("created_at")?,
                revoked_at: t.try_get("revoked_at")?,
            })?;
        }
        tx.commit().await?;
        Ok(out)
    }

    /// Imports an export into an empty library, in one transaction (all or nothing);
    /// the number of records.
    ///
    /// # Errors
    /// [`LibraryError::Import`] naming the line: not a record, a version whose hash
    /// does not match its text, or a library that is not empty.
    pub async fn import(&self, lines: &str) -> Result<usize, LibraryError> {
        let bad = |line: usize, message: String| LibraryError::Import { line, message };
        let mut tx = self.pool().begin().await?;
        // A write first (SQLite takes its lock), then the emptiness check.
        sqlx::query("DELETE FROM setup_tags WHERE 1 = 0")
            .execute(&mut *tx)
            .await?;
        let existing: i64 = sqlx::query_scalar(
            "SELECT (SELECT count(*) FROM setups) + (SELECT count(*) FROM tokens)",
        )
        .fetch_one(&mut *tx)
        .await?;
        if existing > 0 {
            return Err(bad(
                0,
                format!(
                    "the library is not empty ({existing} set-ups and tokens); import into a new one"
                ),
            ));
        }
        let mut count = 0;
        for (k, text) in lines
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            let line = k + 1;
            let record: Record =
                serde_json::from_str(text).map_err(|e| bad(line, e.to_string()))?;
            match record {
                Record::Setup {
                    name,
                    latest_version,
                    created_at,
                    updated_at,
                    deleted_at,
                    deleted_by,
                    tags,
                } => {
                    let key = super::SetupName::new(&name)
                        .map_err(|e| bad(line, e.0))?
                        .key();
                    sqlx::query(
                        "INSERT INTO setups (name_key, name, latest_version, created_at, updated_at, deleted_at, deleted_by) \
                         VALUES ($1, $2, $3, $4, $5, $6, $7)",
                    )
                    .bind(&key)
                    .bind(&name)
                    .bind(latest_version)
                    .bind(created_at)
                    .bind(updated_at)
                    .bind(deleted_at)
                    .bind(deleted_by)
                    .execute(&mut *tx)
                    .await
                    .map_err(|e| bad(line, e.to_string()))?;
                    for tag in tags {
                        sqlx::query("INSERT INTO setup_tags (name_key, tag) VALUES ($1, $2)")
                            .bind(&key)
                            .bind(tag)
                            .execute(&mut *tx)
                            .await
                            .map_err(|e| bad(line, e.to_string()))?;
                    }
                }
                Record::Version {
                    name,
                    version,
                    setup,
                    sha256,
                    author,
                    saved_at,
                    note,
                } => {
                    if crate::request::tyre::sha256_hex(&setup) != sha256 {
                        return Err(bad(
                            line,
                            format!(
                                "version {version} of {name:?}: the set-up text does not have its sha256"
                            ),
                        ));
                    }
                    let key = super::SetupName::new(&name)
                        .map_err(|e| bad(line, e.0))?
                        .key();
                    sqlx::query(
                        "INSERT INTO setup_versions (name_key, version, setup, sha256, author, saved_at, note) \
                         VALUES ($1, $2, $3, $4, $5, $6, $7)",
                    )
                    .bind(key)
                    .bind(version)
                    .bind(setup)
                    .bind(sha256)
                    .bind(author)
                    .bind(saved_at)
                    .bind(note)
                    .execute(&mut *tx)
                    .await
                    .map_err(|e| bad(line, e.to_string()))?;
                }
                Record::Token {
                    name,
                    role,
                    sha256,
                    created_at,
                    revoked_at,
                } => {
                    sqlx::query(
                        "INSERT INTO tokens (name, role, sha256, created_at, revoked_at) VALUES ($1, $2, $3, $4, $5)",
                    )
                    .bind(name)
                    .bind(role)
                    .bind(sha256)
                    .bind(created_at)
                    .bind(revoked_at)
                    .execute(&mut *tx)
                    .await
                    .map_err(|e| bad(line, e.to_string()))?;
                }
            }
            count += 1;
        }
        // Every set-up's latest version must exist (a truncated file fails here).
        let broken: Option<String> = sqlx::query_scalar(
            "SELECT s.name FROM setups s WHERE NOT EXISTS (SELECT 1 FROM setup_versions v \
             WHERE v.name_key = s.name_key AND v.version = s.latest_version) LIMIT 1",
        )
        .fetch_optional(&mut *tx)
        .await?;
        if let Some(name) = broken {
            return Err(bad(
                0,
                format!("set-up {name:?} lacks its latest version: the file is incomplete"),
            ));
        }
        tx.commit().await?;
        Ok(count)
    }

    /// An online, consistent copy of an SQLite library into `file` (`VACUUM INTO`),
    /// which must not exist.
    ///
    /// # Errors
    /// [`LibraryError::NotSqlite`] on PostgreSQL; a database error.
    pub async fn backup(&self, file: &std::path::Path) -> Result<(), LibraryError> {
        if self.backend() != super::Backend::Sqlite {
            return Err(LibraryError::NotSqlite);
        }
        let path = file.to_str().ok_or_else(|| LibraryError::Import {
            line: 0,
            message: format!("the backup path {} is not UTF-8", file.display()),
        })?;
        sqlx::query("VACUUM INTO $1")
            .bind(path)
            .execute(self.pool())
            .await?;
        Ok(())
    }
}
