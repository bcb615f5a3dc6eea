//! Steady-state solves: damped Newton ([`newton`]) on the scaled unknowns of a
//! [`problem::Problem`], and pseudo-arclength continuation of constant-speed lines
//! ([`continuation`]) with fold detection and limit location; the modes of a steady
//! state ([`stability`], model.md section 13) and the gradients of its maps
//! ([`gradients`], section 14).

pub mod continuation;
pub mod gradients;
pub mod linear;
pub mod newton;
pub mod problem;
pub mod refine;
pub mod stability;
pub mod understeer;

pub use newton::{ACCEPT, Constraint, NewtonError, Solution};
pub use problem::Problem;
