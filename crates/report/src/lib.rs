//! # proptrade-report
//!
//! Tables (polars: CSV, Parquet, Markdown, text), plots (SVG, plotters) and the files of a
//! report. The only crate of proptrade with polars and plotters.

// The layers below, under the names the modules use (`crate::aero::...`).
use proptrade_aero::{aero, input, propeller, units};
use proptrade_mission::{analysis, map, mission, paper, sweep};
use proptrade_optimize::optimize;

pub mod report;
