//! The transport-neutral request layer: what a request body may hold, and the rules
//! it must pass, with errors that name every failing field. Used by the HTTP service
//! (`api`) and the command line alike; it knows nothing of HTTP.

pub mod rules;

pub use rules::{Bound, FieldError, Range};
