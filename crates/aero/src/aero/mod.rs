//! Propeller aerodynamics: section polars, tip loss, and the strip analysis that combines
//! them into thrust and power (`docs/model.md` §§2-5, 7).

pub mod flap;
pub mod goldstein;
pub mod goldstein_table;
pub mod parametric;
pub mod section;
pub mod strip;
pub mod table;
pub mod tiploss;
pub mod warning;
