//! `mission` (one study) and `sweep` (a grid of studies).

use super::ModelRequest;
use super::request::{HasUnknown, Unknown};
use super::source::Source;
use crate::Result;
use crate::input::InputError;
use crate::mission::study::{self, Study, StudyStage};
use crate::report::{self, mission::Tables, table};
use crate::sweep::{self, PartManifest, SweepPoint, Template, Vary};
use crate::units::UnitSystem;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// `mission`: model options over the file's `[model]`, and the authorities [deg] at which
/// every mechanism of the file is also evaluated.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct MissionRequest {
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    /// Authorities [deg] at which to evaluate every mechanism of the file besides its own
    /// limit, e.g. 0.5,1,2,4,8: the saving each keeps against its authority
    /// (authority.svg and the authority table with --out).
    #[cfg_attr(
        feature = "cli",
        arg(long, value_delimiter = ',', allow_hyphen_values = true)
    )]
    pub authority: Vec<f64>,
    /// Whether the study maps its blades off-design (`mission::maps`; `--out` draws them
    /// either way): the maps then come with the study's tables (`blade_maps`).
    #[cfg_attr(feature = "cli", arg(skip))]
    pub maps: bool,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for MissionRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// A mission study with every table of it, and the units its file prints in.
pub struct MissionRun {
    pub study: Study,
    pub tables: Tables,
    /// The mission file's units (from its first segment's altitude).
    pub units: UnitSystem,
}

impl MissionRun {
    /// The study as `mission --format json` prints it.
    pub fn json(&self) -> report::mission::JsonSummary {
        report::mission::json_summary(&self.study, &self.tables.rows)
    }

    /// The readable summary: the answer first, then the tables, in `units`.
    pub fn text(&self, units: UnitSystem) -> Result<String> {
        Ok(report::mission::text_summary(
            &self.study,
            &self.tables,
            units,
        )?)
    }

    /// Writes the tables, plots and `report.md` into `out` (atomically), in `units`; the
    /// maps are the study's, computed here if the study was run without them.
    pub fn write(&self, out: &Path, units: UnitSystem) -> Result<PathBuf> {
        let mapped;
        let study = if self.study.maps.is_some() {
            &self.study
        } else {
            mapped = self.study.clone().with_maps();
            &mapped
        };
        Ok(report::mission::write(study, &self.tables, units, out)?)
    }
}

/// `mission`: the study and every table of it.
pub fn mission(source: &Source, request: &MissionRequest) -> Result<MissionRun> {
    mission_with_progress(source, request, false)
}

/// What a study's stage is doing, in a progress bar's words.
fn stage_words(stage: StudyStage) -> &'static str {
    match stage {
        StudyStage::Designs => "designing each segment's blade",
        StudyStage::CrossEvaluation => "flying every blade at every segment",
        StudyStage::Flights => "flying each blade through the mission",
        StudyStage::Verdict => "designing the best fixed blade",
        StudyStage::Scoring => "scoring the blades as flown",
        StudyStage::Mechanisms => "designing the mechanisms",
    }
}

/// [`mission`]; with `progress`, a progress bar of the study's stages on stderr while it
/// runs (hidden where stderr is not a terminal; nothing in JSON or files).
pub fn mission_with_progress(
    source: &Source,
    request: &MissionRequest,
    progress: bool,
) -> Result<MissionRun> {
    let mut mission = source.mission()?;
    request.model.apply(&mut mission.options)?;
    mission.authority = crate::mission::authority::authority_limits(&request.authority)?;
    if !mission.authority.is_empty() && mission.mechanisms.is_empty() {
        return Err(InputError::field(
            "--authority",
            "the mission has no [[mechanism]] to evaluate: add one (see the README's mechanisms section)".into(),
        )
        .into());
    }
    let stages = StudyStage::ALL.len() + usize::from(request.maps);
    let bar = progress_bar(if progress { stages } else { 0 });
    let study = study::run_with_progress(&mission, &|stage| {
        let done = StudyStage::ALL
            .iter()
            .position(|&s| s == stage)
            .unwrap_or(0);
        bar.set_position(done as u64);
        bar.set_message(stage_words(stage));
    });
    let study = study.inspect_err(|_| bar.finish_and_clear())?;
    bar.set_position(StudyStage::ALL.len() as u64);
    bar.set_message("drawing the maps");
    let study = if request.maps {
        study.with_maps()
    } else {
        study
    };
    bar.finish_and_clear();
    let tables = Tables::build(&study)?;
    Ok(MissionRun {
        study,
        tables,
        units: mission.units,
    })
}

/// `sweep`: the fields to vary (`SEGMENT.FIELD=START..END:COUNT`), the worker threads
/// (default: every core), the part of a sharded sweep (`I/N`, or `auto` in a Slurm job
/// array) and model options over the file's.
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
#[serde(default)]
pub struct SweepRequest {
    /// A field to vary: SEGMENT.FIELD=START..END:COUNT (or aircraft.FIELD=...), e.g.
    /// dash.speed=220kt..320kt:11, loiter.duration=1h..6h:6, dash.altitude=0ft..25000ft:6.
    /// Repeat for a grid over several fields.
    #[cfg_attr(feature = "cli", arg(long, required = true))]
    pub vary: Vec<String>,
    /// Worker threads (default: every core).
    #[cfg_attr(feature = "cli", arg(long))]
    pub threads: Option<usize>,
    /// Run only every N-th point, starting at point I-1: I/N with 1 <= I <= N, or `auto`
    /// for the part of a Slurm job array (SLURM_ARRAY_TASK_ID of its MIN..MAX or COUNT).
    /// With --out, the part also writes part.json, which `proptrade merge` reads.
    #[cfg_attr(feature = "cli", arg(long, value_name = "I/N|auto"))]
    pub shard: Option<String>,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", command(flatten))]
    pub model: ModelRequest,
    #[serde(flatten)]
    #[cfg_attr(feature = "cli", arg(skip))]
    pub unknown: Unknown,
}

impl HasUnknown for SweepRequest {
    fn unknown(&self) -> &Unknown {
        &self.unknown
    }
}

/// The most worker threads a sweep takes.
const MAX_THREADS: usize = 256;

/// The worker threads of `--threads` (default: every core).
pub fn threads(asked: Option<usize>) -> Result<usize> {
    match asked {
        Some(n) if (1..=MAX_THREADS).contains(&n) => Ok(n),
        Some(n) => Err(InputError::field(
            "--threads",
            format!("{n} must be from 1 to {MAX_THREADS}"),
        )
        .into()),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}

/// A sweep checked and ready to run.
pub struct SweepRun {
    template: Template,
    vary_text: Vec<String>,
    pub varies: Vec<Vary>,
    /// Points in the full grid.
    pub grid_size: usize,
    /// This part, `(I, N)`, of a sharded sweep.
    pub shard: Option<(usize, usize)>,
    /// Points this run computes.
    pub total: usize,
    threads: usize,
    /// A note on how the varied fields move the aircraft's drag, if any.
    pub note: Option<String>,
    /// The points, once run.
    pub points: Vec<SweepPoint>,
    /// Their table, built once when they are run.
    table: Option<table::Frame>,
}

impl SweepRun {
    /// Reads and checks the sweep: the mission, the fields varied, the shard, the threads.
    pub fn new(source: &Source, request: &SweepRequest) -> Result<Self> {
        let mut template = Template::new(source.mission()?);
        request.model.apply(template.options_mut())?;
        if request.vary.is_empty() {
            return Err(InputError::field(
                "--vary",
                "give at least one field to vary, e.g. dash.speed=220kt..320kt:11".into(),
            )
            .into());
        }
        let segments = template.segment_names();
        let mechanisms = template.mechanism_names();
        let varies = request
            .vary
            .iter()
            .map(|v| sweep::parse_vary(v, &segments, &mechanisms))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        let grid_size = sweep::check_grid(&varies)?;
        let shard = match request.shard.as_deref() {
            Some("auto") => Some(sweep::shard_from_slurm(&|name| std::env::var(name).ok())?),
            Some(text) => Some(sweep::parse_shard(text)?),
            None => None,
        };
        // Every value of every vary must make a valid mission with the others at their
        // first values: a value the reader refuses (a vary of a field the segment cannot
        // take, a mechanism's limit beyond its range) is an input error before any work,
        // not a failed point (issue 39, item 7).
        let first: Vec<f64> = varies.iter().map(|v| v.values[0]).collect();
        template.mission(&varies, &first)?;
        for (k, v) in varies.iter().enumerate() {
            for &x in &v.values[1..] {
                let mut values = first.clone();
                values[k] = x;
                template.mission(&varies, &values)?;
            }
        }
        Ok(Self {
            note: sweep::cd0_note(&template, &varies),
            total: grid_size.div_ceil(shard.map_or(1, |s| s.1)),
            threads: threads(request.threads)?,
            template,
            vary_text: request.vary.clone(),
            varies,
            grid_size,
            shard,
            points: Vec::new(),
            table: None,
        })
    }

    /// Runs every point of the sweep (or of its part) on the threads asked for, calling
    /// `tick` after each.
    pub fn run(&mut self, tick: &(dyn Fn() + Sync)) -> Result<()> {
        let pool = crate::parallel::pool(self.threads)
            .map_err(|e| report::ReportError::output("starting worker threads", e))?;
        self.points = pool.install(|| sweep::run(&self.template, &self.varies, self.shard, tick));
        let counts = report::sweep::Counts::of(self.template.base());
        self.table = Some(report::sweep::frame_of(
            &self.points,
            &self.varies,
            &self.template.segment_names(),
            counts,
        )?);
        Ok(())
    }

    /// The sweep's table, one row per point, as [`run`](Self::run) built it.
    pub fn frame(&self) -> Result<table::Frame> {
        match &self.table {
            Some(t) => Ok(t.clone()),
            None => Err(InputError::field("sweep", "the sweep has not been run".into()).into()),
        }
    }

    /// Each distinct warning of the points, once.
    pub fn warnings(&self) -> Vec<String> {
        let mut seen = std::collections::BTreeSet::new();
        for p in self.points.iter().filter_map(|p| p.result.as_ref().ok()) {
            seen.extend(p.warnings.iter().cloned());
        }
        seen.into_iter().collect()
    }

    /// The table as JSON records, with each point's warnings as an array of strings (as in
    /// the other commands' JSON).
    pub fn json(&self) -> Result<serde_json::Value> {
        let mut records = table::to_json_records(&self.frame()?);
        if let Some(rows) = records.as_array_mut() {
            for (row, p) in rows.iter_mut().zip(&self.points) {
                let list: Vec<String> = p
                    .result
                    .as_ref()
                    .map(|r| r.warnings.clone())
                    .unwrap_or_default();
                row["warnings"] = serde_json::json!(list);
            }
        }
        Ok(records)
    }

    /// Writes `sweep.csv`, `.parquet`, `.md` and `saving.svg` into `out` (atomically), and
    /// a part's `part.json`, which `merge` reads.
    pub fn write(&self, out: &Path) -> Result<PathBuf> {
        let part = self.shard.map(|s| PartManifest {
            mission_checksum: self.template.checksum(),
            varies: self.vary_text.clone(),
            axes: self.varies.iter().map(Vary::axis).collect(),
            grid_size: self.grid_size,
            shard: s,
            points: self.points.iter().map(|p| p.index).collect(),
        });
        let df = self.frame()?;
        Ok(report::sweep::write(
            &df,
            &self.points,
            &self.varies,
            part.as_ref(),
            out,
        )?)
    }

    /// The one-screen summary of a sweep written to a folder.
    pub fn summary(&self) -> String {
        report::sweep::summary(&self.points, &self.varies, self.grid_size)
    }

    /// Every point as a readable table.
    pub fn terminal_table(&self) -> String {
        report::sweep::terminal_table(&self.points, &self.varies)
    }
}

/// `sweep`: the sweep, run; with `progress`, a progress bar on stderr while it runs.
pub fn sweep(source: &Source, request: &SweepRequest, progress: bool) -> Result<SweepRun> {
    let mut run = SweepRun::new(source, request)?;
    let bar = progress_bar(if progress { run.total } else { 0 });
    run.run(&|| bar.inc(1))?;
    bar.finish_and_clear();
    Ok(run)
}

/// A progress bar of `total` points on stderr (hidden when `total` is 0, and when stderr is
/// not a terminal).
pub fn progress_bar(total: usize) -> indicatif::ProgressBar {
    if total == 0 {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_message("points");
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} {msg}  {elapsed} elapsed, {eta} left",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

/// A spinner with `what` and the time elapsed, on stderr when it is a terminal (hidden
/// otherwise, so nothing reaches a pipe, JSON or files): for a run whose parts are not
/// counted (a mission study, a map).
pub fn working(what: &str) -> indicatif::ProgressBar {
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {msg} ({elapsed})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    spinner.set_message(what.to_string());
    spinner.enable_steady_tick(std::time::Duration::from_millis(120));
    spinner
}

/// A sweep serializes as `sweep --format json` prints it: [`SweepRun::json`].
impl serde::Serialize for SweepRun {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::Error;
        self.json().map_err(S::Error::custom)?.serialize(s)
    }
}
