//! # proptrade
//!
//! Propeller blade-twist optimisation and aircraft mission trade studies, after
//! Dorfling & Rokhsaz, "Constrained and Unconstrained Propeller Blade Optimization",
//! J. Aircraft 52(4), 2015: blade-element strip theory with Goldstein's vortex theory,
//! Kaplan's compressibility correction, a quartic drag polar with Korn drag rise, and the
//! twist that the Euler-Lagrange equation makes optimal.
//!
//! Layers, each depending only on those above it: [`units`] and [`atmosphere`];
//! [`propeller`] (geometry tables); [`aero`] (section, tip loss, strip analysis);
//! [`optimize`] (the Euler-Lagrange solver); [`analysis`] (results with units, for output).

pub mod aero;
pub mod analysis;
pub mod atmosphere;
pub mod error;
pub mod input;
pub mod mission;
pub mod names;
pub mod numerics;
pub mod optimize;
pub mod paper;
pub mod propeller;
pub mod report;
pub mod sweep;
pub mod units;

pub use error::{Error, Result};
pub use input::InputError;
