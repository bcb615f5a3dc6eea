//! The HTTP black-box tests, in one test binary (ripgrep's `tests/` layout: one link
//! instead of nine): each module drives the real router on a loopback socket (or, for
//! `robustness`, in process), sharing the helpers of `util`.

#[path = "../support/postgres.rs"]
mod support_postgres;
mod util;

mod analysis;
mod api;
mod assets;
mod cache;
mod errors;
mod hardening;
mod library;
mod patch;
mod preset_map;
mod robustness;
mod saved;
mod schema_bounds;
mod sensitivity;
mod service;
mod simulate;
mod sweep;
mod tyres;
mod ymd;
