//! One function per command: read the inputs, call the library, print.

use super::args::{
    AnalyzeArgs, ConditionArgs, Format, MissionArgs, ModelArgs, ModelOverrides, OptimizeArgs,
    StudyFormat, SweepArgs,
};
use proptrade::aero::strip::{Condition, ModelOptions, PitchTarget, StripModel, Wake};
use proptrade::analysis::BladePerformance;
use proptrade::optimize::{self, Objective, Requirement};
use proptrade::propeller::Propeller;
use proptrade::report::{self, table};
use proptrade::units::{self, Kind};
use proptrade::{InputError, Result};
use serde::Serialize;

pub(super) fn quantity(flag: &str, text: &str, kind: Kind) -> Result<f64> {
    Ok(units::parse(flag, text, kind).map_err(InputError::from)?)
}

pub(super) fn condition(args: &ConditionArgs, propeller: &Propeller) -> Result<Condition> {
    let altitude = quantity("--altitude", &args.altitude, Kind::Length)?;
    match (&args.speed, args.advance_ratio) {
        (Some(speed), _) => {
            let v = quantity("--speed", speed, Kind::Speed)?;
            if v <= 0.0 {
                return Err(
                    InputError::field("--speed", format!("{speed} must be positive")).into(),
                );
            }
            Ok(Condition::from_speed(
                v,
                args.rpm,
                altitude,
                propeller.diameter,
            )?)
        }
        (None, Some(j)) => Ok(Condition::new(j, args.rpm, altitude)?),
        (None, None) => Err(InputError::field(
            "--advance-ratio",
            "give --advance-ratio or --speed".into(),
        )
        .into()),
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

pub(super) fn options(args: &ModelArgs) -> ModelOptions {
    ModelOptions {
        tip_loss: args.tip_loss,
        compressibility: args.compressibility,
        stations: args.stations,
        wake: args.wake.unwrap_or(Wake::Displaced),
    }
}

fn print_point(
    title: &str,
    op: &BladePerformance,
    format: Format,
    extra: impl Serialize,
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
        Format::Json => {
            #[derive(Serialize)]
            struct Out<'a, E: Serialize> {
                #[serde(flatten)]
                extra: E,
                #[serde(flatten)]
                point: &'a BladePerformance,
            }
            let out = Out { extra, point: op };
            to_json(&out)?
        }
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

/// The power or thrust of the flags `--power`, `--power-coefficient`, `--thrust`,
/// `--thrust-coefficient` (clap lets at most one through).
fn requirement(
    power: Option<&str>,
    power_coefficient: Option<f64>,
    thrust: Option<&str>,
    thrust_coefficient: Option<f64>,
) -> Result<Option<Requirement>> {
    Ok(
        match (power, power_coefficient, thrust, thrust_coefficient) {
            (Some(p), ..) => Some(Requirement::Power(quantity("--power", p, Kind::Power)?)),
            (_, Some(cp), ..) => Some(Requirement::PowerCoefficient(cp)),
            (_, _, Some(t), _) => Some(Requirement::Thrust(quantity("--thrust", t, Kind::Force)?)),
            (.., Some(ct)) => Some(Requirement::ThrustCoefficient(ct)),
            _ => None,
        },
    )
}

/// `proptrade analyze`.
pub fn analyze(args: &AnalyzeArgs) -> Result<String> {
    let propeller = Propeller::load(&args.propeller)?;
    let cond = condition(&args.condition, &propeller)?;
    let model = StripModel::new(&propeller, &cond, &options(&args.model))?;
    let blade = model.table_blade()?;
    let p = &args.pitch;
    let target = match &p.pitch {
        Some(pitch) => {
            let beta = quantity("--pitch", pitch, Kind::Angle)?;
            let limit = proptrade::propeller::MAX_BLADE_ANGLE_DEG;
            if !proptrade::propeller::holds_blade_angle(beta) {
                return Err(InputError::field(
                    "--pitch",
                    format!("{pitch} must be within +-{limit} deg (the blade angle at x = 0.75)"),
                )
                .into());
            }
            Some(PitchTarget::BladeAngle75(beta))
        }
        None => requirement(
            p.power.as_deref(),
            p.power_coefficient,
            p.thrust.as_deref(),
            p.thrust_coefficient,
        )?
        .map(|r| r.pitch_target(&model)),
    };
    let (model, blade) = match target {
        Some(t) => {
            let (model, shift) = model.settled_shift(&blade, t, None)?;
            (model, blade.shifted(shift))
        }
        None => (model.settled_for(&blade.beta, 0.0)?, blade),
    };
    let op = BladePerformance::evaluate(&model, &blade);
    #[derive(Serialize)]
    struct Extra<'a> {
        propeller: &'a str,
    }
    print_point(
        &format!("{} — analysis", propeller.name),
        &op,
        args.format,
        Extra {
            propeller: &propeller.name,
        },
    )
}

/// `proptrade optimize`.
pub fn optimize(args: &OptimizeArgs) -> Result<String> {
    let propeller = Propeller::load(&args.propeller)?;
    let cond = condition(&args.condition, &propeller)?;
    if let Some(path) = &args.write_blade {
        if path.is_dir() {
            return Err(InputError::field(
                "--write-blade",
                format!(
                    "{} is a folder; give a file name such as blade.toml",
                    path.display()
                ),
            )
            .into());
        }
        if path.exists() && !args.force {
            return Err(InputError::field(
                "--write-blade",
                format!("{} exists; add --force to replace it", path.display()),
            )
            .into());
        }
    }
    let model = StripModel::new(&propeller, &cond, &options(&args.model))?;
    let o = &args.objective;
    let required = requirement(
        o.power.as_deref(),
        o.power_coefficient,
        o.thrust.as_deref(),
        o.thrust_coefficient,
    )?;
    let objective = if let Some(r) = required {
        r.objective(&model)
    } else if let Some(lambda) = o.multiplier {
        Objective::Multiplier { lambda }
    } else if let Some(lambda_lock) = o.lock_multiplier {
        Objective::LockMultiplier { lambda_lock }
    } else {
        Objective::MaxEfficiency
    };
    let (model, design) =
        optimize::optimize_settled(&model, objective).map_err(|e| match required {
            Some(r) => r.explain(&model, e),
            None => e,
        })?;
    let mut op = BladePerformance::evaluate(&model, &design.blade);
    op.warnings
        .extend(optimize::own_blade_note(&model, &design));
    if let Some(path) = &args.write_blade {
        let written = design.blade.as_propeller(
            &propeller,
            format!(
                "{} (optimised: {}, J = {:.4})",
                propeller.name,
                objective.mode(),
                cond.advance_ratio
            ),
        );
        report::write_atomic(path, &written.to_toml())?;
    }
    #[derive(Serialize)]
    struct Extra<'a> {
        propeller: &'a str,
        mode: &'static str,
        multiplier: f64,
        beta_hub_deg: f64,
        beta_tip_deg: f64,
        total_twist_deg: f64,
    }
    let blade = &design.blade;
    print_point(
        &format!(
            "{} — optimum twist ({}), lambda = {}",
            propeller.name,
            objective.mode(),
            table::format_number(design.multiplier)
        ),
        &op,
        args.format,
        Extra {
            propeller: &propeller.name,
            mode: objective.mode(),
            multiplier: design.multiplier,
            beta_hub_deg: blade.beta_hub.to_degrees(),
            beta_tip_deg: blade.beta_tip.to_degrees(),
            total_twist_deg: blade.total_twist().to_degrees(),
        },
    )
}

/// `--stations` within the accepted range (checked here, so that no segment is blamed).
fn check_stations(n: usize) -> Result<()> {
    let range = proptrade::aero::strip::STATION_RANGE;
    if !range.contains(&n) {
        return Err(InputError::field(
            "--stations",
            format!("{n} must be from {} to {}", range.start(), range.end()),
        )
        .into());
    }
    Ok(())
}

/// A mission with the command line's model overrides applied.
fn load_mission(
    path: &std::path::Path,
    overrides: &ModelOverrides,
) -> Result<proptrade::mission::Mission> {
    let mut mission = proptrade::mission::file::load(path)?;
    if let Some(t) = overrides.tip_loss {
        mission.options.tip_loss = t;
    }
    if let Some(c) = overrides.compressibility {
        mission.options.compressibility = c;
    }
    if let Some(n) = overrides.stations {
        check_stations(n)?;
        mission.options.stations = n;
    }
    if let Some(w) = overrides.wake {
        mission.options.wake = w;
    }
    Ok(mission)
}

/// `proptrade mission`.
pub fn mission(args: &MissionArgs) -> Result<String> {
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    let mut mission = load_mission(&args.mission, &args.model)?;
    mission.authority = proptrade::mission::mechanisms::authority_limits(&args.authority)?;
    if !mission.authority.is_empty() && mission.mechanisms.is_empty() {
        return Err(InputError::field(
            "--authority",
            "the mission has no [[mechanism]] to evaluate: add one (see the README's mechanisms section)".into(),
        )
        .into());
    }
    let study = proptrade::mission::study::run(&mission)?;
    let tables = report::mission::Tables::build(&study)?;
    let units = args.units.unwrap_or(mission.units);
    let written = match &args.out {
        Some(out) => Some(report::mission::write(&study, &tables, units, out)?),
        None => None,
    };
    let mut text = match args.format {
        // The warnings come after the answer, in the text.
        StudyFormat::Table => report::mission::text_summary(&study, &tables, units)?,
        StudyFormat::Json => to_json(&report::mission::json_summary(&study, &tables.rows))?,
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
    use proptrade::sweep;
    if let Some(out) = &args.out {
        report::output::check(out)?;
    }
    if let Some(n) = args.model.stations {
        check_stations(n)?;
    }
    let mut template = sweep::Template::load(&args.mission)?;
    if args.model.tip_loss.is_some()
        || args.model.compressibility.is_some()
        || args.model.stations.is_some()
        || args.model.wake.is_some()
    {
        template.override_model(
            args.model.tip_loss,
            args.model.compressibility,
            args.model.stations,
            args.model.wake,
        );
    }
    let segments = template.segment_names();
    let mechanisms = template.mechanism_names();
    let varies = args
        .vary
        .iter()
        .map(|v| sweep::parse_vary(v, &segments, &mechanisms))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    let size = sweep::check_grid(&varies)?;
    let shard = match args.shard.as_deref() {
        Some("auto") => Some(sweep::shard_from_slurm(&|name| std::env::var(name).ok())?),
        Some(text) => Some(sweep::parse_shard(text)?),
        None => None,
    };
    // The first point must make a valid mission: a vary of a field the segment cannot
    // take is an input error, not a failed point.
    let first: Vec<f64> = varies.iter().map(|v| v.values[0]).collect();
    template.mission(&varies, &first)?;
    if let Some(note) = sweep::cd0_note(&template, &varies) {
        eprintln!("{note}");
    }
    let total = size.div_ceil(shard.map_or(1, |s| s.1));
    const MAX_THREADS: usize = 256;
    let threads = match args.threads {
        Some(n) if (1..=MAX_THREADS).contains(&n) => n,
        Some(n) => {
            return Err(InputError::field(
                "--threads",
                format!("{n} must be from 1 to {MAX_THREADS}"),
            )
            .into());
        }
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| proptrade::report::ReportError::output("starting worker threads", e))?;
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} points  {elapsed} elapsed, {eta} left",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let points = pool.install(|| sweep::run(&template, &varies, shard, &|| bar.inc(1)));
    bar.finish_and_clear();
    let counts = report::sweep::Counts::of(template.base());
    let df = report::sweep::frame_of(&points, &varies, &segments, counts)?;
    let mut text = match args.format {
        Format::Table => {
            // Each distinct warning once on stderr, as for the other commands.
            let mut seen = std::collections::BTreeSet::new();
            for p in points.iter().filter_map(|p| p.result.as_ref().ok()) {
                seen.extend(p.warnings.iter().cloned());
            }
            warn(&seen.into_iter().collect::<Vec<_>>());
            if args.out.is_some() {
                report::sweep::summary(&points, &varies, size)
            } else {
                report::sweep::terminal_table(&points, &varies)
            }
        }
        Format::Csv => table::to_csv(&df)?,
        Format::Json => {
            // Warnings as an array of strings per point, as in the other commands' JSON.
            let mut records = table::to_json_records(&df);
            if let Some(rows) = records.as_array_mut() {
                for (row, p) in rows.iter_mut().zip(&points) {
                    let list: Vec<String> = p
                        .result
                        .as_ref()
                        .map(|r| r.warnings.clone())
                        .unwrap_or_default();
                    row["warnings"] = serde_json::json!(list);
                }
            }
            to_json(&records)?
        }
    };
    if let Some(out) = &args.out {
        let part = shard.map(|s| sweep::PartManifest {
            mission_checksum: template.checksum(),
            varies: args.vary.clone(),
            axes: varies.iter().map(sweep::Vary::axis).collect(),
            grid_size: size,
            shard: s,
            points: points.iter().map(|p| p.index).collect(),
        });
        let dir = report::sweep::write(&df, &points, &varies, part.as_ref(), out)?;
        let note = format!("wrote {}", dir.join("sweep.csv").display());
        if args.format == Format::Table {
            text.push_str(&format!("\n{note}\n"));
        } else {
            eprintln!("{note}");
        }
    }
    Ok(text)
}
