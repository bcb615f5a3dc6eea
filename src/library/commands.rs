//! `gripmap db …` and `gripmap token …`: each returns what it prints.

use std::path::PathBuf;

use super::error::LibraryError;
use super::store::Library;
use super::tokens::{Role, check_token_name};

/// `gripmap db …`.
#[derive(Debug, clap::Subcommand)]
pub enum DbCommand {
    /// Apply the schema migrations not yet applied (`serve` does it at start too).
    Migrate,
    /// Write every set-up, version and token hash as JSON lines (the portable backup).
    Export {
        /// Where to write; standard output when omitted.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Read an export into an empty library (all or nothing).
    Import {
        /// The export file.
        file: PathBuf,
    },
    /// SQLite: an online, consistent copy of the database file (`VACUUM INTO`).
    Backup {
        /// The copy to write (must not exist).
        file: PathBuf,
    },
}

/// `gripmap token …`.
#[derive(Debug, clap::Subcommand)]
pub enum TokenCommand {
    /// Create a token and print it (once: only its hash is kept).
    Add {
        /// Its name (the author of the versions it saves): 1–50 of `A-Za-z0-9-_.`.
        name: String,
        /// What it may do.
        #[arg(long, value_enum)]
        role: Role,
    },
    /// The tokens: name, role, created, revoked (never the tokens).
    List,
    /// Stop a token at once.
    Revoke {
        /// Its name.
        name: String,
    },
}

fn io_error(e: std::io::Error) -> LibraryError {
    LibraryError::Database(sqlx::Error::Io(e))
}

impl DbCommand {
    /// Runs the command.
    ///
    /// # Errors
    /// The library's.
    pub async fn run(self, library: Library) -> Result<String, LibraryError> {
        match self {
            Self::Migrate => {
                let applied = library.migrate().await?;
                Ok(if applied.is_empty() {
                    "the schema is up to date\n".to_owned()
                } else {
                    format!("applied migrations {applied:?}\n")
                })
            }
            Self::Export { out } => {
                library.migrate().await?;
                let lines = library.export().await?;
                match out {
                    None => Ok(lines),
                    Some(path) => {
                        std::fs::write(&path, &lines).map_err(io_error)?;
                        Ok(format!(
                            "wrote {} records to {}\n",
                            lines.lines().count(),
                            path.display()
                        ))
                    }
                }
            }
            Self::Import { file } => {
                library.migrate().await?;
                let text = std::fs::read_to_string(&file).map_err(io_error)?;
                let count = library.import(&text).await?;
                Ok(format!(
                    "imported {count} records from {}\n",
                    file.display()
                ))
            }
            Self::Backup { file } => {
                library.migrate().await?;
                library.backup(&file).await?;
                Ok(format!("backed up to {}\n", file.display()))
            }
        }
    }
}

impl TokenCommand {
    /// Runs the command.
    ///
    /// # Errors
    /// The library's; an invalid token name.
    pub async fn run(self, library: Library) -> Result<String, LibraryError> {
        library.migrate().await?;
        match self {
            Self::Add { name, role } => {
                check_token_name(&name).map_err(|e| LibraryError::Import {
                    line: 0,
                    message: e.0,
                })?;
                let token = library.add_token(&name, role).await?;
                Ok(format!("{token}\n"))
            }
            Self::List => {
                let mut out = String::new();
                for t in library.tokens().await? {
                    let revoked = t
                        .revoked_at_ms
                        .map_or_else(String::new, |ms| format!("  revoked {}", rfc3339(ms)));
                    out.push_str(&format!(
                        "{:<24} {:<6} created {}{revoked}\n",
                        t.name,
                        t.role,
                        rfc3339(t.created_at_ms)
                    ));
                }
                Ok(out)
            }
            Self::Revoke { name } => {
                library.revoke_token(&name).await?;
                Ok(format!("revoked {name}\n"))
            }
        }
    }
}

/// ms since the Unix epoch as RFC 3339 UTC.
pub fn rfc3339(ms: i64) -> String {
    let at =
        std::time::UNIX_EPOCH + std::time::Duration::from_millis(u64::try_from(ms).unwrap_or(0));
    humantime::format_rfc3339_millis(at).to_string()
}
