//! # proptrade-api
//!
//! One request per command, and [`Error`], which wraps every layer's error with its kind:
//! what the command line (`proptrade`) and the Python package call. It gathers the layers
//! below under one name, in their order (each crate uses only those before it; the compiler
//! keeps it so):
//!
//! 1. `proptrade-aero`: [`units`], [`numerics`], [`names`], [`parallel`], [`error_kind`],
//!    [`atmosphere`], [`input`], [`propeller`], [`aero`];
//! 2. `proptrade-optimize`: [`optimize`];
//! 3. `proptrade-mission`: [`analysis`], [`paper`], [`map`], [`mission`], [`sweep`];
//! 4. `proptrade-report`: [`report`] (the only one with polars and plotters);
//! 5. this crate: [`api`] and [`error`].

pub use proptrade_aero::{
    InputError, aero, atmosphere, error_kind, input, names, numerics, parallel, propeller, units,
};
pub use proptrade_mission::{analysis, map, mission, paper, sweep};
pub use proptrade_optimize::optimize;
pub use proptrade_report::report;

pub mod api;
pub mod error;

pub use error::{Error, ErrorKind, Result};
