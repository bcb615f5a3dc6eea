//! gripmap: Maps of Achievable Performance and handling surfaces of race cars.
//!
//! The data flows one way: JSON → validated [`setup::SetUp`] → [`model::Vehicle`]
//! (constants precomputed) → steady-state solves ([`solve`]) → MAP products ([`map`]).
//!
//! - [`setup`]: the set-up schema of `model.md` section 2, grids, presets (types only).
//! - [`request`]: the transport-neutral request layer: rules (one table per set-up
//!   type, also written into the OpenAPI schema), validation, JSON Merge Patch.
//! - [`model`]: tyre, suspension and load transfer, differential, vehicle residual.
//! - [`ymd`]: the yaw moment diagram (section 16) at one speed.
//! - [`analysis`]: closed-form set-up analysis (section 9) and telemetry channels (section 10).
//! - [`library`]: the set-up library: saved, versioned set-ups in SQLite or PostgreSQL.
//! - [`simulate`]: transient manoeuvres of the full model and the frequency response
//!   (section 17).
//! - [`cli`]: the command line's option parsing into request bodies.
//! - [`api`]: the HTTP service (axum router, JSON errors, compute pool, streaming).

pub mod analysis;
pub mod api;
pub mod cli;
pub mod library;
pub mod map;
pub mod model;
pub mod request;
pub mod setup;
pub mod simulate;
pub mod solve;
pub mod ymd;
