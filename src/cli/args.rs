//! The command-line grammar: each command's options are its request's (`api`, whose
//! `cli` feature derives their flags), beside the few that only a terminal has (the
//! input file, `--format`, `--out`, `--units`, `--write-blade`).

use clap::{Args, Parser, Subcommand, ValueEnum};
use proptrade::api;
use proptrade::units::UnitSystem;
use std::path::PathBuf;

/// Propeller blade-twist optimisation and mission trade studies
/// (Dorfling & Rokhsaz, J. Aircraft 2015).
///
/// Quantities take units: lengths m, cm, mm, km, ft, in; speeds m/s, km/h, kt, mph, ft/s;
/// power W, kW, hp; force N, kN, lbf; weight N, lbf, lb, kg; area m2, ft2; angles deg,
/// rad; durations s, min, h. Write them as "110 in" or 110in.
#[derive(Debug, Parser)]
#[command(name = "proptrade", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Analyse the blade of a propeller file at one condition (optionally re-pitched).
    Analyze(AnalyzeArgs),
    /// Optimise the twist at one condition by the Euler-Lagrange equation.
    Optimize(OptimizeArgs),
    /// Design the blade, chord and twist, at one condition from a design lift coefficient.
    Design(DesignArgs),
    /// Print Goldstein's tip-loss factor G0 = K/K_Betz over the span.
    Goldstein(GoldsteinArgs),
    /// Print and plot the section polar the engine uses at one station and condition.
    Polar(PolarArgs),
    /// Off-design map of a blade: efficiency, CT and CP against J at several pitches.
    Map(MapArgs),
    /// Reproduce the paper's single-condition results (Tables 1, 3; Figs. 3-6) as a report.
    Paper(PaperArgs),
    /// Run a mission study: one optimum blade per segment, every blade at every segment.
    Mission(MissionArgs),
    /// Sweep mission fields over a grid: each point a full study with its verdict.
    Sweep(SweepArgs),
    /// Join the parts of a sharded sweep (`sweep --shard ... --out PART`) into the full sweep.
    Merge(MergeArgs),
}

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum Format {
    /// A readable summary and station table.
    #[default]
    Table,
    /// One JSON object.
    Json,
    /// The station table as CSV.
    Csv,
}

/// `analyze`: the file's blade at a condition, optionally re-pitched.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Propeller file (TOML) with blade angles `beta` in [propeller.span].
    pub propeller: PathBuf,
    #[command(flatten)]
    pub request: api::AnalyzeRequest,
    /// Output: a readable table, JSON for other tools, or the station table as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `optimize`: the optimum twist at a condition.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Propeller file (TOML); blade angles in it are ignored.
    pub propeller: PathBuf,
    #[command(flatten)]
    pub request: api::OptimizeRequest,
    /// Output: a readable table, JSON for other tools, or the station table as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the optimised blade as a propeller file that `analyze` reads back.
    #[arg(long, value_name = "OUT.toml")]
    pub write_blade: Option<PathBuf>,
    /// Let --write-blade replace an existing file.
    #[arg(long, requires = "write_blade")]
    pub force: bool,
}

/// `design`: the blade's chord and twist at a condition from a design lift coefficient.
#[derive(Debug, Args)]
pub struct DesignArgs {
    /// Propeller file (TOML): its blade count, diameter, hub and sections; its chord and
    /// blade angles are ignored.
    pub propeller: PathBuf,
    #[command(flatten)]
    pub request: api::DesignRequest,
    /// Output: a readable table, JSON for other tools, or the station table as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the designed blade as a propeller file that `analyze` reads back.
    #[arg(long, value_name = "OUT.toml")]
    pub write_blade: Option<PathBuf>,
    /// Write the chord and blade angle along the span as an SVG plot.
    #[arg(long, value_name = "OUT.svg")]
    pub plot: Option<PathBuf>,
    /// Let --write-blade and --plot replace existing files.
    #[arg(long)]
    pub force: bool,
}

/// `polar`: the section a station uses.
#[derive(Debug, Args)]
pub struct PolarArgs {
    /// Propeller file (TOML).
    pub propeller: PathBuf,
    #[command(flatten)]
    pub request: api::PolarRequest,
    /// Output: a readable table, JSON for other tools, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Also write the table and the SVG plots into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `map`: a blade's off-design map.
#[derive(Debug, Args)]
pub struct MapArgs {
    /// Propeller file (TOML) with blade angles.
    pub propeller: PathBuf,
    #[command(flatten)]
    pub request: api::MapRequest,
    /// Output: a readable table, JSON for other tools, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Also write the table (CSV, Parquet, Markdown) and the SVG plots into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `goldstein`: the tip-loss factor over the span.
#[derive(Debug, Args)]
pub struct GoldsteinArgs {
    #[command(flatten)]
    pub request: api::GoldsteinRequest,
    /// Output: a readable table, JSON for other tools, or the station table as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `paper`: the paper's single-condition results as a report.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Propeller file (TOML), e.g. missions/props/beech1900d.toml.
    pub propeller: PathBuf,
    #[command(flatten)]
    pub request: api::PaperRequest,
}

/// Output format of a study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum StudyFormat {
    /// Readable tables.
    #[default]
    Table,
    /// JSON for other tools (mission: segments, cross, energy, verdict; sweep: one object per point).
    Json,
}

/// `mission`: one study.
#[derive(Debug, Args)]
pub struct MissionArgs {
    /// Mission file (TOML), e.g. missions/tbm850-loiter-dash.toml.
    pub mission: PathBuf,
    #[command(flatten)]
    pub request: api::MissionRequest,
    /// Write tables (CSV, Parquet, Markdown), SVG plots and report.md to this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output: readable tables, or JSON for other tools.
    #[arg(long, value_enum, default_value_t = StudyFormat::Table)]
    pub format: StudyFormat,
    /// Units of the printed tables: si (N, kW, m, kg), us (lbf, hp, ft, lb) or both
    /// (default: those of the mission file, from its first segment's altitude).
    #[arg(long, value_parser = api::named::<UnitSystem>())]
    pub units: Option<UnitSystem>,
}

/// `sweep`: a grid of studies.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Mission file (TOML).
    pub mission: PathBuf,
    #[command(flatten)]
    pub request: api::SweepRequest,
    /// Write sweep.csv, sweep.parquet, sweep.md and saving.svg to this folder (the
    /// terminal then shows a summary instead of every row).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output: a readable table, JSON for other tools, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `merge`: the parts of a sharded sweep joined.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Folder for the merged sweep.
    pub out: PathBuf,
    /// The parts' folders (each written by `sweep --shard I/N --out PART`).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_line_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
