//! # proptrade
//!
//! Propeller blade-twist optimisation and aircraft mission trade studies, after
//! Dorfling & Rokhsaz, "Constrained and Unconstrained Propeller Blade Optimization",
//! J. Aircraft 52(4), 2015: blade-element strip theory with Goldstein's vortex theory,
//! Kaplan's compressibility correction, a quartic drag polar with Korn drag rise, and the
//! twist that the Euler-Lagrange equation makes optimal. The model is written out in
//! `docs/model.md`; the layers are described in `docs/architecture.md`.
//!
//! Layers, each using only those before it (checked by `scripts/check-layers.py`):
//!
//! 1. [`units`], [`numerics`], [`names`]: quantities with units, quadrature and roots,
//!    options written as words;
//! 2. [`atmosphere`]: ISA 1976;
//! 3. [`input`]: reading TOML fields, [`InputError`];
//! 4. [`propeller`]: the blade's geometry tables;
//! 5. [`aero`]: section polars, tip loss, the strip analysis and collective pitch;
//! 6. [`optimize`]: the Euler-Lagrange optimum and the multi-point fixed twist;
//! 7. [`analysis`] (results with units), [`paper`] (the paper's single-condition cases),
//!    [`mission`] (segments, cross-evaluation, verdict);
//! 8. [`sweep`]: grids of missions;
//! 9. [`report`]: tables (polars), plots (SVG), files;
//! 10. [`error`]: the crate-level [`Error`] that wraps every layer's error, for the command
//!     line.

pub mod aero;
pub mod analysis;
pub mod api;
pub mod atmosphere;
pub mod error;
pub mod error_kind;
pub mod input;
pub mod map;
mod memo;
pub mod mission;
pub mod names;
pub mod numerics;
pub mod optimize;
pub mod paper;
pub mod parallel;
pub mod propeller;
pub mod report;
pub mod sweep;
pub mod units;

pub use error::{Error, ErrorKind, Result};
pub use input::InputError;
