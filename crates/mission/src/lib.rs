//! # proptrade-mission
//!
//! The answers built on the strip analysis and the optimiser: results with units
//! ([`analysis`]), the paper's single-condition cases ([`paper`]), performance maps ([`map`]),
//! the mission study (segments, cross-evaluation, fuel, mechanisms, verdict: [`mission`]) and
//! grids of missions ([`sweep`]). Builds and tests without polars, plotters, clap or pyo3.

// The layers below, under the names the modules use (`crate::aero::...`).
use proptrade_aero::{
    aero, atmosphere, error_kind, input, named, names, numerics, propeller, units,
};
use proptrade_optimize::optimize;

pub mod analysis;
pub mod map;
pub mod mission;
pub mod paper;
pub mod sweep;
