//! The transport-neutral request layer: what a request body may hold, and the rules
//! it must pass, with errors that name every failing field. Used by the HTTP service
//! (`api`) and the command line alike; it knows nothing of HTTP.
//!
//! - [`rules`]: [`Range`] and [`FieldError`], the vocabulary of every rule.
//! - [`setup_rules`]: the range of every numeric set-up field, one table per type,
//!   walked by [`validate()`] and written into the OpenAPI schema.
//! - [`validate`](mod@validate): set-up and grid validation, every violation reported.
//! - [`parse`]: JSON → validated [`crate::setup::SetUp`], with paths for structural
//!   errors.

pub mod parse;
pub mod rules;
pub mod setup_rules;
pub mod validate;

pub use parse::{SetUpError, from_value, parse_setup};
pub use rules::{Bound, FieldError, Range};
pub use validate::{validate, validate_grid};
