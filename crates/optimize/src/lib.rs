//! # proptrade-optimize
//!
//! The twist that the Euler-Lagrange equation makes optimal (Dorfling & Rokhsaz 2015, maximum
//! efficiency, maximum thrust at a power, minimum power at a thrust), and the multi-point fixed
//! and variable-twist blades over a set of conditions. Above `proptrade-aero`; builds and tests
//! without polars, plotters, clap or pyo3.

// The layers below, under the names the modules use (`crate::aero::...`).
use proptrade_aero::{aero, error_kind, named, numerics, propeller, units};

pub mod optimize;
