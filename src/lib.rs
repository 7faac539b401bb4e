//! # proptrade
//!
//! Propeller blade-twist optimisation and aircraft mission trade studies, after
//! Dorfling & Rokhsaz, "Constrained and Unconstrained Propeller Blade Optimization",
//! J. Aircraft 52(4), 2015. The model is written out in `docs/model.md`; the crates are
//! described in `docs/architecture.md`.
//!
//! This package is the command line (`src/main.rs`, `src/cli`: clap). Its library is the
//! engine under one name, as `proptrade-api` gathers it (the layers `units` ... `aero`,
//! `optimize`, `analysis` ... `sweep`, `report`, `api`, `error`), for the command line and the
//! integration tests.

pub use proptrade_api::*;
