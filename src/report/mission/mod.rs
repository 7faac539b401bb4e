//! A mission study's outputs, split by kind: [`rows`] (every number, computed once),
//! [`frames`] (DataFrames), [`text`] (the terminal), [`json`] and [`files`] (tables, plots,
//! `report.md`).

pub mod files;
pub mod frames;
pub mod json;
pub mod rows;
pub mod text;

pub use files::write;
pub use frames::{Tables, largest_twist_difference};
pub use json::json_summary;
pub use text::text_summary;
