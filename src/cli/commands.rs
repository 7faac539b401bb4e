//! One function per command: read the inputs, call the library, print.

use super::args::{
    AnalyzeArgs, DesignArgs, Format, MissionArgs, OptimizeArgs, StudyFormat, SweepArgs,
};
use proptrade::Result;
use proptrade::analysis::BladePerformance;
use proptrade::api::{self, Source};
use proptrade::report::{self, table};
use serde::Serialize;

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

/// `proptrade analyze`.
pub fn analyze(args: &AnalyzeArgs) -> Result<String> {
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    let analysis = api::analyze(&propeller, &args.request)?;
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
    let optimum = api::optimize(&propeller, &args.request)?;
    if let Some(path) = &args.write_blade {
        api::write_new_file(path, &optimum.blade.to_toml(), args.force, "--write-blade")?;
    }
    print_point(
        &format!(
            "{} — optimum twist ({}), {}",
            propeller.name,
            optimum.mode,
            optimum
                .multiplier
                .map_or("the file's own blade".to_string(), |l| format!(
                    "lambda = {}",
                    table::format_number(l)
                ))
        ),
        &optimum.performance,
        args.format,
        &optimum,
    )
}

/// `proptrade design`.
pub fn design(args: &DesignArgs) -> Result<String> {
    let propeller = Source::File(args.propeller.clone()).propeller()?;
    for (path, flag) in [(&args.write_blade, "--write-blade"), (&args.plot, "--plot")] {
        if let Some(path) = path {
            api::check_new_file(path, args.force, flag)?;
        }
    }
    let designed = api::design(&propeller, &args.request)?;
    if let Some(path) = &args.write_blade {
        api::write_new_file(path, &designed.blade.to_toml(), args.force, "--write-blade")?;
    }
    if let Some(path) = &args.plot {
        let svg = report::design_plot(&designed.blade.name, &designed.stations)?;
        api::write_new_file(path, &svg, args.force, "--plot")?;
    }
    if args.format != Format::Json {
        warn(&designed.warnings);
    }
    Ok(match args.format {
        Format::Json => to_json(&designed)?,
        Format::Csv => report::design_csv(&designed.stations)?,
        Format::Table => format!(
            "{}  design      {}, {} chord updates\n\n{}",
            report::summary_text(
                &format!(
                    "{} — designed blade ({}, {})",
                    propeller.name, designed.mode, designed.design_cl
                ),
                &designed.performance
            ),
            designed.design_cl,
            designed.iterations,
            report::design_text(&designed.stations)
        ),
    })
}

/// `proptrade mission`.
pub fn mission(args: &MissionArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    // `--out` draws the maps (`MissionRun::write` computes them for it): the request's
    // `maps` stays false.
    let run = api::mission_with_progress(&Source::File(args.mission.clone()), &args.request, true)?;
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
    let mut run = api::SweepRun::new(&Source::File(args.mission.clone()), &args.request)?;
    if let Some(note) = &run.note {
        eprintln!("{note}");
    }
    let bar = api::progress_bar(run.total);
    run.run(&|| bar.inc(1))?;
    bar.finish_and_clear();
    let mut text = match args.format {
        Format::Table => {
            // The warnings after the summary or the table, each kind once with the number
            // of points that have it (the table counts them per point).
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
