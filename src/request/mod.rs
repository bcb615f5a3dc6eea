//! The transport-neutral request layer: what a request body may hold, and the rules
//! it must pass, with errors that name every failing field. Used by the HTTP service
//! (`api`) and the command line alike; it knows nothing of HTTP.
//!
//! - [`rules`]: [`Range`] and [`FieldError`], the vocabulary of every rule.
//! - [`setup_rules`]: the range of every numeric set-up field, one table per type,
//!   walked by [`validate()`] and written into the OpenAPI schema.
//! - [`validate`](mod@validate): set-up and grid validation, every violation reported.
//! - [`fields`]: a JSON body taken apart member by member, every failure recorded;
//!   [`error`] says why a request is refused.
//! - [`parse`]: JSON → validated [`crate::setup::SetUp`], with paths for structural
//!   errors.

pub mod analyze;
pub mod compare;
pub mod error;
pub mod fields;
pub mod map;
pub mod parse;
pub mod patch;
pub mod rules;
pub mod setup_rules;
pub mod solve;
pub mod tyre;
pub mod validate;

pub use error::RequestError;
pub use fields::{Fields, ResolvedSetUp};
pub use parse::{SetUpError, from_value, parse_setup};
pub use rules::{Bound, FieldError, Range};
pub use validate::{validate, validate_grid};
