//! Access tokens: 32 random bytes (64 hex digits after a `gm_` prefix), stored only as
//! their SHA-256, each with a name and a role. A token is shown once, when created;
//! revoking keeps its row (names are never reused) and stops it at once, since every
//! request looks its hash up.

use serde::Serialize;
use sha2::{Digest, Sha256};
use sqlx::Row;

use super::error::LibraryError;
use super::name::InvalidIdentifier;
use super::store::{Library, now_ms};

/// Random bytes in a new token.
pub const TOKEN_BYTES: usize = 32;
/// Fewest characters of a `GRIPMAP_BOOTSTRAP_ADMIN_TOKEN`.
pub const MIN_BOOTSTRAP_CHARS: usize = 32;

/// What a token may do; each role may do what the ones before it may.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    PartialOrd,
    Ord,
    Hash,
    Serialize,
    utoipa::ToSchema,
    clap::ValueEnum,
)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// List, get, versions, diff, `saved` references.
    Read,
    /// Also save versions and change tags.
    Write,
    /// Also delete, restore and manage tokens.
    Admin,
}

impl Role {
    /// Its name in the database and in answers.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Read => "read",
            Self::Write => "write",
            Self::Admin => "admin",
        }
    }

    fn parse(s: &str) -> Result<Self, LibraryError> {
        match s {
            "read" => Ok(Self::Read),
            "write" => Ok(Self::Write),
            "admin" => Ok(Self::Admin),
            other => Err(LibraryError::Database(sqlx::Error::Decode(
                format!("unknown role {other:?} in the tokens table").into(),
            ))),
        }
    }
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A token as listed (never the token).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TokenInfo {
    /// Its name (the author of the versions it saves).
    pub name: String,
    /// Its role.
    pub role: Role,
    /// When it was created, ms since the Unix epoch.
    pub created_at_ms: i64,
    /// When it was revoked, ms since the Unix epoch.
    pub revoked_at_ms: Option<i64>,
}

/// Who a request's token belongs to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Caller {
    /// The token's name.
    pub name: String,
    /// Its role.
    pub role: Role,
}

/// SHA-256 of a token, hex: what the database keeps.
pub fn hash_token(token: &str) -> String {
    hex::encode(Sha256::digest(token.as_bytes()))
}

/// A new token: `gm_` and 32 random bytes from the operating system, hex.
///
/// # Errors
/// The operating system's random source failing.
pub fn new_token() -> Result<String, getrandom::Error> {
    let mut bytes = [0u8; TOKEN_BYTES];
    getrandom::fill(&mut bytes)?;
    Ok(format!("gm_{}", hex::encode(bytes)))
}

/// Checks a token name: 1–50 characters of ASCII letters, digits and `-_.`.
///
/// # Errors
/// The rule it breaks.
pub fn check_token_name(name: &str) -> Result<(), InvalidIdentifier> {
    let ok = (1..=50).contains(&name.chars().count())
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    if ok {
        Ok(())
    } else {
        Err(InvalidIdentifier(format!(
            "a token name has 1 to 50 characters of ASCII letters, digits and `-_.`, got {name:?}"
        )))
    }
}

impl Library {
    /// Creates token `name` with `role`; the token, to show once.
    ///
    /// # Errors
    /// [`LibraryError::TokenExists`] when the name was ever used.
    pub async fn add_token(&self, name: &str, role: Role) -> Result<String, LibraryError> {
        let token = new_token().map_err(|e| {
            LibraryError::Database(sqlx::Error::Io(std::io::Error::other(e.to_string())))
        })?;
        self.add_token_hash(name, role, &hash_token(&token)).await?;
        Ok(token)
    }

    async fn add_token_hash(
        &self,
        name: &str,
        role: Role,
        sha256: &str,
    ) -> Result<(), LibraryError> {
        let inserted = sqlx::query(
            "INSERT INTO tokens (name, role, sha256, created_at) VALUES ($1, $2, $3, $4)",
        )
        .bind(name)
        .bind(role.as_str())
        .bind(sha256)
        .bind(now_ms())
        .execute(self.pool())
        .await;
        match inserted {
            Ok(_) => Ok(()),
            Err(sqlx::Error::Database(d)) if d.is_unique_violation() => {
                Err(LibraryError::TokenExists(name.to_owned()))
            }
            Err(e) => Err(e.into()),
        }
    }

    /// Every token, live and revoked, by name.
    ///
    /// # Errors
    /// A database error.
    pub async fn tokens(&self) -> Result<Vec<TokenInfo>, LibraryError> {
        let rows =
            sqlx::query("SELECT name, role, created_at, revoked_at FROM tokens ORDER BY name")
                .fetch_all(self.pool())
                .await?;
        rows.iter()
            .map(|r| {
                Ok(TokenInfo {
                    name: r.try_get("name")?,
                    role: Role::parse(&r.try_get::<String, _>("role")?)?,
                    created_at_ms: r.try_get("created_at")?,
                    revoked_at_ms: r.try_get("revoked_at")?,
                })
            })
            .collect()
    }

    /// Revokes token `name`: it stops working at once.
    ///
    /// # Errors
    /// [`LibraryError::TokenNotFound`] when no live token has that name.
    pub async fn revoke_token(&self, name: &str) -> Result<(), LibraryError> {
        let done =
            sqlx::query("UPDATE tokens SET revoked_at = $1 WHERE name = $2 AND revoked_at IS NULL")
                .bind(now_ms())
                .bind(name)
                .execute(self.pool())
                .await?
                .rows_affected();
        if done == 0 {
            return Err(LibraryError::TokenNotFound(name.to_owned()));
        }
        Ok(())
    }

    /// Whom a live token belongs to, or `None`.
    ///
    /// # Errors
    /// A database error.
    pub async fn authenticate(&self, token: &str) -> Result<Option<Caller>, LibraryError> {
        let row =
            sqlx::query("SELECT name, role FROM tokens WHERE sha256 = $1 AND revoked_at IS NULL")
                .bind(hash_token(token))
                .fetch_optional(self.pool())
                .await?;
        row.map(|r| {
            Ok(Caller {
                name: r.try_get("name")?,
                role: Role::parse(&r.try_get::<String, _>("role")?)?,
            })
        })
        .transpose()
    }

    /// The number of live tokens (none: the library is open on loopback, locked
    /// elsewhere).
    ///
    /// # Errors
    /// A database error.
    pub async fn live_tokens(&self) -> Result<i64, LibraryError> {
        Ok(
            sqlx::query_scalar("SELECT count(*) FROM tokens WHERE revoked_at IS NULL")
                .fetch_one(self.pool())
                .await?,
        )
    }

    /// Hashes `token` into the database as an admin named `bootstrap-admin-<hash
    /// prefix>` when no live admin exists; whether it did.
    ///
    /// # Errors
    /// A database error (a concurrent replica bootstrapping the same token is fine).
    pub async fn bootstrap_admin(&self, token: &str) -> Result<bool, LibraryError> {
        let admins: i64 = sqlx::query_scalar(
            "SELECT count(*) FROM tokens WHERE role = 'admin' AND revoked_at IS NULL",
        )
        .fetch_one(self.pool())
        .await?;
        if admins > 0 {
            return Ok(false);
        }
        let sha256 = hash_token(token);
        let name = format!("bootstrap-admin-{}", &sha256[..8]);
        match self.add_token_hash(&name, Role::Admin, &sha256).await {
            Ok(()) => Ok(true),
            // Another replica did it first, or this token was revoked before: both
            // leave the decision as it is.
            Err(LibraryError::TokenExists(_)) => Ok(false),
            Err(LibraryError::Database(sqlx::Error::Database(d))) if d.is_unique_violation() => {
                Ok(false)
            }
            Err(e) => Err(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_are_long_random_and_hashed() {
        let a = new_token().unwrap();
        let b = new_token().unwrap();
        assert_ne!(a, b);
        assert_eq!(a.len(), 3 + 2 * TOKEN_BYTES);
        assert_eq!(hash_token(&a).len(), 64);
        assert_ne!(hash_token(&a), a);
        assert!(Role::Read < Role::Write && Role::Write < Role::Admin);
        assert!(check_token_name("ci-bot.1").is_ok());
        assert!(check_token_name("a b").is_err() && check_token_name("").is_err());
    }
}
