//! # proptrade-aero
//!
//! The bottom of proptrade (see `docs/architecture.md`): quantities with units, numerics,
//! the ISA atmosphere, reading TOML fields, the blade's geometry and its sections, and the
//! aerodynamics of Dorfling & Rokhsaz (J. Aircraft 52(4), 2015): blade-element strip theory
//! with Goldstein's vortex theory, Kaplan's compressibility correction, the quartic polar with
//! Korn drag rise, and the collective pitch. Builds and tests without polars, plotters, clap
//! or pyo3.
//!
//! Modules, each using only those before it:
//!
//! 1. [`units`], [`numerics`], [`names`], [`parallel`], [`error_kind`]: quantities with
//!    units, quadrature and roots, options written as words, the thread pool, what an error
//!    means;
//! 2. [`atmosphere`]: ISA 1976;
//! 3. [`input`]: reading TOML fields, [`InputError`];
//! 4. [`propeller`]: the blade's geometry tables;
//! 5. [`aero`]: section polars, tip loss, the strip analysis and collective pitch.

pub mod aero;
pub mod atmosphere;
pub mod error_kind;
pub mod input;
mod memo;
pub mod names;
pub mod numerics;
pub mod parallel;
pub mod propeller;
pub mod units;

pub use error_kind::ErrorKind;
pub use input::InputError;
