//! The command-line grammar.

use clap::{Args, Parser, Subcommand, ValueEnum};
use proptrade::aero::section::Compressibility;
use proptrade::aero::strip::Wake;
use proptrade::aero::tiploss::TipLoss;
use proptrade::names::Named;
use std::path::PathBuf;

/// A clap parser for a library option written as a word: the valid names (listed by
/// `--help`) come from the option's own table of names.
fn named<T: Named + Clone + Send + Sync>() -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(T::names())
        .map(|s| T::from_name(&s).expect("clap accepted one of the names"))
}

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

/// The operating condition.
#[derive(Debug, Args)]
pub struct ConditionArgs {
    /// Advance ratio J = V/(n D).
    #[arg(long, short = 'J', conflicts_with = "speed")]
    pub advance_ratio: Option<f64>,
    /// Airspeed, instead of the advance ratio (e.g. "300 kt"); one of the two is needed.
    #[arg(long)]
    pub speed: Option<String>,
    /// Rotational speed [rev/min].
    #[arg(long)]
    pub rpm: f64,
    /// Geometric altitude, ISA 1976, -2 km to 20 km (e.g. "15000 ft", "-500 m").
    #[arg(long, default_value = "0 ft", allow_hyphen_values = true)]
    pub altitude: String,
}

/// Where `polar` takes the section: at an operating condition (its Re and Mach at the
/// station), or at a Reynolds and Mach number given directly; with neither, at the
/// section's own reference Reynolds number and Mach 0.
#[derive(Debug, Args)]
pub struct PolarFlowArgs {
    /// Advance ratio J = V/(n D) of an operating condition (needs --rpm).
    #[arg(long, short = 'J', conflicts_with = "speed", requires = "rpm")]
    pub advance_ratio: Option<f64>,
    /// Airspeed of an operating condition (e.g. "300 kt"; needs --rpm).
    #[arg(long, requires = "rpm")]
    pub speed: Option<String>,
    /// Rotational speed [rev/min] of an operating condition.
    #[arg(long)]
    pub rpm: Option<f64>,
    /// Geometric altitude of an operating condition (ISA 1976).
    #[arg(long, default_value = "0 ft", allow_hyphen_values = true)]
    pub altitude: String,
    /// Reynolds number, instead of a condition (default: the section's reference).
    #[arg(long, conflicts_with_all = ["rpm", "speed", "advance_ratio"])]
    pub reynolds: Option<f64>,
    /// Mach number, instead of a condition (default 0).
    #[arg(long, conflicts_with_all = ["rpm", "speed", "advance_ratio"])]
    pub mach: Option<f64>,
}

/// Model options (`docs/model.md`).
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Tip-loss model of the induced angle: goldstein (the paper's: Goldstein's factor for
    /// a rigid helical wake), prandtl (Prandtl's approximation), none.
    #[arg(long, value_parser = named::<TipLoss>(), default_value_t = TipLoss::Goldstein)]
    pub tip_loss: TipLoss,
    /// Compressibility correction of the lift slope: kaplan (the paper's), prandtl-glauert,
    /// none (which also drops Korn's drag rise).
    #[arg(long, value_parser = named::<Compressibility>(), default_value_t = Compressibility::Kaplan)]
    pub compressibility: Compressibility,
    /// Number of Gauss-Legendre stations on [x_hub, 1] over which the thrust and power
    /// integrals are taken (4 to 2000).
    #[arg(long, default_value_t = proptrade::aero::strip::DEFAULT_STATIONS)]
    pub stations: usize,
    /// Wake model: displaced (the default: the helix displaced by the induced velocity,
    /// l_w eta_i = J/pi, and the full velocity triangle; XROTOR's and QPROP's physics) or
    /// light (the paper's: a rigid helix of pitch J/pi, small induced angles; the default
    /// of `paper`).
    #[arg(long, value_parser = named::<Wake>())]
    pub wake: Option<Wake>,
}

#[derive(Debug, Args)]
#[group(id = "pitch_target", multiple = false)]
pub struct PitchArgs {
    /// Set the blade angle at x = 0.75 (e.g. "26 deg", "-5 deg").
    #[arg(long, allow_hyphen_values = true)]
    pub pitch: Option<String>,
    /// Re-pitch to this power coefficient CP.
    #[arg(long)]
    pub power_coefficient: Option<f64>,
    /// Re-pitch to this thrust coefficient CT.
    #[arg(long)]
    pub thrust_coefficient: Option<f64>,
    /// Re-pitch to this shaft power (e.g. "850 hp").
    #[arg(long)]
    pub power: Option<String>,
    /// Re-pitch to this thrust (e.g. "800 lbf").
    #[arg(long)]
    pub thrust: Option<String>,
}

#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Propeller file (TOML) with blade angles `beta` in [propeller.span].
    pub propeller: PathBuf,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[command(flatten)]
    pub pitch: PitchArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Output: a readable table, JSON for other tools, or the station table as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

#[derive(Debug, Args)]
#[group(id = "objective", multiple = false)]
pub struct ObjectiveArgs {
    /// Maximum efficiency, unconstrained (the default).
    #[arg(long)]
    pub max_efficiency: bool,
    /// Maximum thrust at this power coefficient CP.
    #[arg(long)]
    pub power_coefficient: Option<f64>,
    /// Maximum thrust at this shaft power (e.g. "850 hp").
    #[arg(long)]
    pub power: Option<String>,
    /// Minimum power at this thrust coefficient CT.
    #[arg(long)]
    pub thrust_coefficient: Option<f64>,
    /// Minimum power at this thrust (e.g. "800 lbf").
    #[arg(long)]
    pub thrust: Option<String>,
    /// The family member at this Lagrange multiplier lambda (> 0).
    #[arg(long)]
    pub multiplier: Option<f64>,
    /// The family member at Lock's multiplier lambda_L: lambda = 1/(J + 2 pi lambda_L).
    #[arg(long)]
    pub lock_multiplier: Option<f64>,
}

#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Propeller file (TOML); blade angles in it are ignored.
    pub propeller: PathBuf,
    #[command(flatten)]
    pub condition: ConditionArgs,
    #[command(flatten)]
    pub objective: ObjectiveArgs,
    #[command(flatten)]
    pub model: ModelArgs,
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

#[derive(Debug, Args)]
#[group(id = "wake", required = true, multiple = false)]
pub struct WakeArgs {
    /// Inverse wake pitch 1/l, as in Tibery & Wrench's tables.
    #[arg(long)]
    pub inv_pitch: Option<f64>,
    /// Wake pitch l = J/pi (pitch of the helical sheets over 2 pi R; not a blade angle).
    #[arg(long = "wake-pitch", alias = "pitch")]
    pub pitch: Option<f64>,
    /// Advance ratio J (l = J/pi).
    #[arg(long, short = 'J')]
    pub advance_ratio: Option<f64>,
}

#[derive(Debug, Args)]
pub struct PolarArgs {
    /// Propeller file (TOML).
    pub propeller: PathBuf,
    /// Station x = r/R (between the hub ratio and 1).
    #[arg(long, default_value_t = 0.75)]
    pub x: f64,
    #[command(flatten)]
    pub flow: PolarFlowArgs,
    /// Compressibility correction of the section's lift slope at the condition's Mach
    /// number (none also drops the drag rise). A section's polar depends on no other model
    /// option (tip loss and stations shape a blade's integrals, not a section).
    #[arg(long, value_parser = named::<Compressibility>(), default_value_t = Compressibility::Kaplan)]
    pub compressibility: Compressibility,
    /// Angles of attack: from, to and step [deg].
    #[arg(long, num_args = 3, value_names = ["FROM", "TO", "STEP"], default_values_t = [-10.0, 25.0, 0.5], allow_hyphen_values = true)]
    pub alpha: Vec<f64>,
    /// Output: a readable table, JSON for other tools, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Also write the table and the SVG plots into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// A trailing-edge camber flap of this chord fraction (0.05 to 0.5) on the section,
    /// deflected by --flap-deflection (docs/model.md §8e).
    #[arg(long, requires = "flap_deflection")]
    pub flap_chord: Option<f64>,
    /// The flap's deflection, trailing edge down positive (e.g. "5 deg").
    #[arg(long, requires = "flap_chord", allow_hyphen_values = true)]
    pub flap_deflection: Option<String>,
    /// The share of thin-airfoil theory's flap effectiveness (default 0.8, assumed).
    #[arg(long, default_value_t = proptrade::aero::flap::DEFAULT_EFFECTIVENESS)]
    pub flap_effectiveness: f64,
    /// The flap's drag factor k of Delta Cd = k c_f/c delta^2 (default 0.5, assumed).
    #[arg(long, default_value_t = proptrade::aero::flap::DEFAULT_DRAG_FACTOR)]
    pub flap_drag_factor: f64,
}

#[derive(Debug, Args)]
pub struct MapArgs {
    /// Propeller file (TOML) with blade angles.
    pub propeller: PathBuf,
    /// Advance ratios START..END:COUNT (e.g. 0.2..2.4:23).
    #[arg(
        long,
        short = 'J',
        value_name = "START..END:COUNT",
        conflicts_with = "speed"
    )]
    pub advance_ratio: Option<String>,
    /// Airspeeds START..END:COUNT (e.g. "60kt..320kt:27"), instead of advance ratios.
    #[arg(long, value_name = "START..END:COUNT")]
    pub speed: Option<String>,
    /// Rotational speed [rev/min] (constant-speed propeller).
    #[arg(long)]
    pub rpm: f64,
    /// Geometric altitude, ISA 1976 (e.g. "15000 ft").
    #[arg(long, default_value = "0 ft", allow_hyphen_values = true)]
    pub altitude: String,
    /// A collective setting: the blade angle at x = 0.75 (e.g. "25 deg"); repeat for
    /// several. Default: the file's own pitch.
    #[arg(long, allow_hyphen_values = true)]
    pub pitch: Vec<String>,
    /// Collective settings START..END:COUNT (e.g. "15deg..45deg:7"), instead of --pitch.
    #[arg(
        long,
        value_name = "START..END:COUNT",
        conflicts_with = "pitch",
        allow_hyphen_values = true
    )]
    pub pitch_range: Option<String>,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Output: a readable table, JSON for other tools, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Also write the table (CSV, Parquet, Markdown) and the SVG plots into this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct GoldsteinArgs {
    /// Number of blades B (>= 2).
    #[arg(long)]
    pub blades: u32,
    #[command(flatten)]
    pub wake: WakeArgs,
    /// Stations x to print; default 0.1, 0.2, ..., 0.9, 0.95, 0.975, 1.
    #[arg(long, value_delimiter = ',')]
    pub x: Option<Vec<f64>>,
    /// Output: a readable table, JSON for other tools, or the station table as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Propeller file (TOML), e.g. missions/props/beech1900d.toml.
    pub propeller: PathBuf,
    /// Folder with the paper's tables (table1/2/3 CSV files, as in the repository's
    /// data/paper/); default: the copies compiled into proptrade.
    #[arg(long)]
    pub data: Option<PathBuf>,
    /// Output folder for the report (replaced atomically).
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    #[command(flatten)]
    pub model: ModelArgs,
}

/// Model options that override a mission file's [model] table.
#[derive(Debug, Args)]
pub struct ModelOverrides {
    /// Tip-loss model (default: the mission's [model], else goldstein).
    #[arg(long, value_parser = named::<TipLoss>())]
    pub tip_loss: Option<TipLoss>,
    /// Compressibility correction (default: the mission's [model], else kaplan).
    #[arg(long, value_parser = named::<Compressibility>())]
    pub compressibility: Option<Compressibility>,
    /// Gauss-Legendre stations (default: the mission's [model], else 40).
    #[arg(long)]
    pub stations: Option<usize>,
    /// Wake model: displaced or light (default: the mission's [model], else displaced).
    #[arg(long, value_parser = named::<Wake>())]
    pub wake: Option<Wake>,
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

#[derive(Debug, Args)]
pub struct MissionArgs {
    /// Mission file (TOML), e.g. missions/tbm850-loiter-dash.toml.
    pub mission: PathBuf,
    /// Write tables (CSV, Parquet, Markdown), SVG plots and report.md to this folder.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output: readable tables, or JSON for other tools.
    #[arg(long, value_enum, default_value_t = StudyFormat::Table)]
    pub format: StudyFormat,
    /// Units of the printed tables: si (N, kW, m, kg), us (lbf, hp, ft, lb) or both
    /// (default: those of the mission file, from its first segment's altitude).
    #[arg(long, value_parser = named::<proptrade::units::UnitSystem>())]
    pub units: Option<proptrade::units::UnitSystem>,
    /// Authorities [deg] at which to evaluate every mechanism of the file besides its own
    /// limit, e.g. 0.5,1,2,4,8: the saving each keeps against its authority
    /// (authority.svg and the authority table with --out).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub authority: Vec<f64>,
    #[command(flatten)]
    pub model: ModelOverrides,
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Mission file (TOML).
    pub mission: PathBuf,
    /// A field to vary: SEGMENT.FIELD=START..END:COUNT (or aircraft.FIELD=...), e.g.
    /// dash.speed=220kt..320kt:11, loiter.duration=1h..6h:6, dash.altitude=0ft..25000ft:6.
    /// Repeat for a grid over several fields.
    #[arg(long, required = true)]
    pub vary: Vec<String>,
    /// Worker threads (default: every core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only every N-th point, starting at point I-1: I/N with 1 <= I <= N, or `auto`
    /// for the part of a Slurm job array (SLURM_ARRAY_TASK_ID of its MIN..MAX or COUNT).
    /// With --out, the part also writes part.json, which `proptrade merge` reads.
    #[arg(long, value_name = "I/N|auto")]
    pub shard: Option<String>,
    /// Write sweep.csv, sweep.parquet, sweep.md and saving.svg to this folder (the
    /// terminal then shows a summary instead of every row).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output: a readable table, JSON for other tools, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub model: ModelOverrides,
}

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
