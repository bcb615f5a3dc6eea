//! The set-up schema (model.md section 2), the MAP grid and the built-in presets:
//! types only. Turning JSON into a validated set-up is [`crate::request`]'s job.
//!
//! Entry points: [`SetUp`] and its parts, [`Grid`]; [`presets()`] / [`preset`] give
//! the built-in cars with their default [`Grid`]s.

pub mod grid;
pub mod presets;
pub mod schema;
pub mod tyre;

pub use grid::{Grid, StepRange};
pub use presets::{Preset, preset, presets};
pub use schema::*;
pub use tyre::*;
