//! The set-up schema (model.md section 2), its validation, the MAP grid and the
//! built-in presets.
//!
//! Entry points: [`parse_setup`] / [`from_value`] turn JSON into a validated
//! [`SetUp`]; [`validate()`] and [`validate_grid`] check values built in Rust;
//! [`presets()`] / [`preset`] give the built-in cars with their default [`Grid`]s.

pub mod grid;
pub mod parse;
pub mod presets;
pub mod schema;
pub mod validate;

pub use crate::request::FieldError;
pub use grid::{Grid, StepRange};
pub use parse::{SetUpError, from_value, parse_setup};
pub use presets::{Preset, preset, presets};
pub use schema::*;
pub use validate::{validate, validate_grid};
