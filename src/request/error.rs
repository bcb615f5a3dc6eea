//! Why a request was refused, independent of the transport; `api` gives each a
//! status code, the CLI prints it.

use super::rules::FieldError;

/// The ids of the built-in presets, comma-separated.
fn known_presets() -> String {
    let ids: Vec<&str> = crate::setup::presets().iter().map(|p| p.id).collect();
    ids.join(", ")
}

/// A refused request.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RequestError {
    /// Wrong types, unknown or missing members, values out of range: every one.
    #[error("invalid input: {} field(s) wrong", .0.len())]
    Invalid(Vec<FieldError>),
    /// No preset has this id.
    #[error("unknown preset `{0}`; known presets: {known}", known = known_presets())]
    UnknownPreset(String),
    /// The grid asks for more steady-state solves (count) than allowed.
    #[error("the grid asks for {asked} solves; the limit is {limit}")]
    TooManySolves {
        /// Solves asked for (count).
        asked: u64,
        /// The limit (count).
        limit: u64,
    },
    /// A bug: something that validation should have made impossible.
    #[error("internal error: {0}")]
    Internal(String),
}
