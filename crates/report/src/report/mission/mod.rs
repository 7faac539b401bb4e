//! A mission study's outputs, split by kind: [`answer`] (the first lines: the saving as
//! flown and the break-even mass), [`rows`] (every number, computed once),
//! [`frames`] (DataFrames), [`text`] (the terminal), [`json`] and [`files`] (tables, plots,
//! `report.md`) and `maps` (each blade's off-design map).

pub mod actuation;
pub mod answer;
pub mod files;
pub mod frames;
pub mod json;
mod maps;
pub mod mechanisms;
pub mod references;
pub mod rows;
pub mod text;
mod units;

pub use files::write;
pub use frames::{Tables, largest_twist_difference};
pub use json::{JsonSummary, json_summary};
pub use text::text_summary;
