//! One function per command: read the inputs, call the library, print.

use super::args::{
    AnalyzeArgs, ConditionArgs, Format, MissionArgs, ModelArgs, ModelOverrides, OptimizeArgs,
    PitchArgs, StudyFormat, SweepArgs,
};
use proptrade::Result;
use proptrade::analysis::BladePerformance;
use proptrade::api::{self, Quantity, Source};
use proptrade::report::{self, table};
use serde::Serialize;

pub(super) fn condition(args: &ConditionArgs) -> api::ConditionRequest {
    api::ConditionRequest {
        advance_ratio: args.advance_ratio,
        speed: args.speed.clone().map(Quantity::from),
        rpm: Some(args.rpm),
        altitude: Some(args.altitude.clone().into()),
    }
}

/// The output of a command whose result is one table: the titled text table, the CSV
/// (`table = (text, csv)`) or the JSON, and a note of the folder `written`, after the
/// table or on stderr (so that CSV and JSON stay clean).
pub(super) fn table_output(
    format: Format,
    title: &str,
    frame: &table::Frame,
    json: impl FnOnce() -> Result<String>,
    written: Option<std::path::PathBuf>,
) -> Result<String> {
    // Only the format asked for is rendered.
    let mut text = match format {
        Format::Table => format!("{title}\n{}", table::to_text(frame)),
        Format::Csv => table::to_csv(frame)?,
        Format::Json => json()?,
    };
    if let Some(dir) = written {
        let note = format!("wrote {}", dir.display());
        if format == Format::Table {
            text.push_str(&format!("\n{note}\n"));
        } else {
            eprintln!("{note}");
        }
    }
    Ok(text)
}

pub(super) fn model(args: &ModelArgs) -> api::ModelRequest {
    api::ModelRequest {
        tip_loss: Some(args.tip_loss),
        compressibility: Some(args.compressibility),
        stations: Some(args.stations),
        wake: args.wake,
    }
}

fn overrides(args: &ModelOverrides) -> api::ModelRequest {
    api::ModelRequest {
        tip_loss: args.tip_loss,
        compressibility: args.compressibility,
        stations: args.stations,
        wake: args.wake,
    }
}

fn print_point(
    title: &str,
    op: &BladePerformance,
    format: Format,
    json: &impl Serialize,
) -> Result<String> {
    if format != Format::Json {
        warn(&op.warnings);
    }
    Ok(match format {
        Format::Table => {
            format!(
                "{}\n{}",
                report::summary_text(title, op),
                report::station_text(op)
            )
        }
        Format::Json => to_json(json)?,
        Format::Csv => table::to_csv(&report::station_frame(op)?)?,
    })
}

/// Prints warnings on stderr (for the table and CSV formats; JSON carries them).
fn warn(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

pub(super) fn to_json(value: &impl Serialize) -> Result<String> {
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| proptrade::report::ReportError::output("JSON", e).into())
}

fn pitch(args: &PitchArgs) -> api::PitchRequest {
    api::PitchRequest {
        pitch: args.pitch.clone().map(Quantity::from),
        power_coefficient: args.power_coefficient,
        thrust_coefficient: args.thrust_coefficient,
        power: args.power.clone().map(Quantity::from),
        thrust: args.thrust.clone().map(Quantity::from),
    }
}

/// `proptrade analyze`.
pub fn analyze(args: &AnalyzeArgs) -> Result<String> {
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    let request = api::AnalyzeRequest {
        condition: condition(&args.condition),
        pitch: pitch(&args.pitch),
        model: model(&args.model),
        unknown: Default::default(),
    };
    let analysis = api::analyze(&propeller, &request)?;
    print_point(
        &format!("{} — analysis", propeller.name),
        &analysis.performance,
        args.format,
        &analysis,
    )
}

/// `proptrade optimize`.
pub fn optimize(args: &OptimizeArgs) -> Result<String> {
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    if let Some(path) = &args.write_blade {
        api::check_new_file(path, args.force, "--write-blade")?;
    }
    let o = &args.objective;
    let request = api::OptimizeRequest {
        condition: condition(&args.condition),
        objective: api::ObjectiveRequest {
            max_efficiency: o.max_efficiency,
            power_coefficient: o.power_coefficient,
            power: o.power.clone().map(Quantity::from),
            thrust_coefficient: o.thrust_coefficient,
            thrust: o.thrust.clone().map(Quantity::from),
            multiplier: o.multiplier,
            lock_multiplier: o.lock_multiplier,
        },
        model: model(&args.model),
        unknown: Default::default(),
    };
    let optimum = api::optimize(&propeller, &request)?;
    if let Some(path) = &args.write_blade {
        api::write_new_file(path, &optimum.blade.to_toml(), args.force, "--write-blade")?;
    }
    print_point(
        &format!(
            "{} — optimum twist ({}), lambda = {}",
            propeller.name,
            optimum.mode,
            table::format_number(optimum.multiplier)
        ),
        &optimum.performance,
        args.format,
        &optimum,
    )
}

/// `proptrade mission`.
pub fn mission(args: &MissionArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let request = api::MissionRequest {
        model: overrides(&args.model),
        authority: args.authority.clone(),
        // `--out` draws the maps (`MissionRun::write` computes them for it).
        maps: false,
        unknown: Default::default(),
    };
    let run = api::mission_with_progress(&Source::File(args.mission.clone()), &request, true)?;
    let units = args.units.unwrap_or(run.units);
    let spinner = match &args.out {
        Some(_) => api::working("writing the report (tables, plots, maps)"),
        None => indicatif::ProgressBar::hidden(),
    };
    let written = match &args.out {
        Some(out) => Some(
            run.write(out, units)
                .inspect_err(|_| spinner.finish_and_clear())?,
        ),
        None => None,
    };
    spinner.finish_and_clear();
    let mut text = match args.format {
        // The warnings come after the answer, in the text.
        StudyFormat::Table => run.text(units)?,
        StudyFormat::Json => to_json(&run.json())?,
    };
    if let Some(dir) = written {
        if args.format == StudyFormat::Table {
            text.push_str(&format!("\nwrote {}\n", dir.join("report.md").display()));
        } else {
            eprintln!("wrote {}", dir.join("report.md").display());
        }
    }
    Ok(text)
}

/// `proptrade sweep`.
pub fn sweep(args: &SweepArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let request = api::SweepRequest {
        vary: args.vary.clone(),
        threads: args.threads,
        shard: args.shard.clone(),
        model: overrides(&args.model),
        unknown: Default::default(),
    };
    let mut run = api::SweepRun::new(&Source::File(args.mission.clone()), &request)?;
    if let Some(note) = &run.note {
        eprintln!("{note}");
    }
    let bar = api::progress_bar(run.total);
    run.run(&|| bar.inc(1))?;
    bar.finish_and_clear();
    let mut text = match args.format {
        Format::Table => {
            // Each distinct warning once on stderr, as for the other commands.
            warn(&run.warnings());
            if args.out.is_some() {
                run.summary()
            } else {
                run.terminal_table()
            }
        }
        Format::Csv => table::to_csv(&run.frame()?)?,
        Format::Json => to_json(&run)?,
    };
    if let Some(out) = &args.out {
        let dir = run.write(out)?;
        let note = format!("wrote {}", dir.join("sweep.csv").display());
        if args.format == Format::Table {
            text.push_str(&format!("\n{note}\n"));
        } else {
            eprintln!("{note}");
        }
    }
    Ok(text)
}
