//! Parameter sweeps: a full grid over mission fields, each point a complete mission study
//! (designs, cross-evaluation, best fixed blade, verdict), run in parallel with rayon.
//!
//! A field is varied as `SEGMENT.FIELD=START..END:COUNT` (or `aircraft.FIELD=...`), for
//! example `dash.speed=220kt..320kt:11`. Points are numbered in grid order (the last
//! `--vary` changes fastest); a shard `I/N` runs the points whose number is `I-1` modulo
//! `N`, so that the parts of a large sweep can run on different machines and their tables
//! be concatenated. Results never depend on the number of threads: every point is
//! independent and results are collected in point order.

use crate::input::InputError;
use crate::mission::mechanisms::RowKind;
use crate::mission::{MissionError, NoVerdict, study};
use rayon::prelude::*;

mod template;
mod vary;

pub use template::Template;
pub use vary::{Vary, parse_vary};

/// Why a sweep cannot start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    #[error(transparent)]
    Input(#[from] InputError),
}

/// Why one point of a sweep has no result (the sweep goes on with the others).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PointFailure {
    #[error(transparent)]
    Mission(#[from] MissionError),
    #[error(transparent)]
    NoVerdict(#[from] NoVerdict),
    /// The mechanisms that the sweep varies could not be designed at the point.
    #[error("the mechanisms: {0}")]
    Mechanisms(String),
    /// The engine failed at the point (a fault of the program, caught so that the sweep's
    /// other points go on).
    #[error("proptrade failed at this point (an internal fault; please report it): {0}")]
    Internal(String),
}

/// `work`, a panic in it caught and returned as its message (a fault of the program at
/// one point of a sweep is that point's failure, not the whole sweep's).
pub fn guarded<T>(work: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(work)).map_err(|payload| {
        payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".into())
    })
}

/// A shard `I/N` (1-based `I`).
pub fn parse_shard(text: &str) -> Result<(usize, usize), InputError> {
    let bad = || {
        InputError::field(
            "--shard",
            format!("'{text}' is not I/N with 1 <= I <= N (e.g. 2/4)"),
        )
    };
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if n == 0 || i == 0 || i > n {
        return Err(bad());
    }
    Ok((i, n))
}

/// The shard of a Slurm job array: `I = SLURM_ARRAY_TASK_ID - MIN + 1` of
/// `N = SLURM_ARRAY_TASK_COUNT` (or `MAX - MIN + 1`), from the variables `get` returns.
/// Task ids must be consecutive (`--array=0-7`, not `--array=0-14:2`).
pub fn shard_from_slurm(
    get: &dyn Fn(&str) -> Option<String>,
) -> Result<(usize, usize), InputError> {
    let number = |name: &str| -> Result<Option<usize>, InputError> {
        match get(name) {
            None => Ok(None),
            Some(v) => v.trim().parse().map(Some).map_err(|_| {
                InputError::field(
                    "--shard auto",
                    format!("{name} = '{v}' is not a whole number"),
                )
            }),
        }
    };
    let id = number("SLURM_ARRAY_TASK_ID")?.ok_or_else(|| {
        InputError::field(
            "--shard auto",
            "is for a Slurm job array (sbatch --array=...), and SLURM_ARRAY_TASK_ID is not set; give --shard I/N instead".into(),
        )
    })?;
    let min = number("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
    // Checked from what every task of the array sees alike (not from its own id), so that
    // an array the shards cannot map onto is refused by all of its tasks, before any work.
    let unmappable = |why: String| {
        Err(InputError::field(
            "--shard auto",
            format!("{why}; give a consecutive array (sbatch --array=MIN-MAX), or --shard I/N"),
        ))
    };
    if let Some(step) = number("SLURM_ARRAY_TASK_STEP")?
        && step != 1
    {
        return unmappable(format!(
            "the job array steps by {step} (SLURM_ARRAY_TASK_STEP), so its tasks are not the shards 1..N"
        ));
    }
    let count = match (
        number("SLURM_ARRAY_TASK_COUNT")?,
        number("SLURM_ARRAY_TASK_MAX")?,
    ) {
        (Some(c), Some(max)) if max < min || c != max - min + 1 => {
            return unmappable(format!(
                "SLURM_ARRAY_TASK_COUNT = {c} disagrees with SLURM_ARRAY_TASK_MIN..MAX = {min}..{max} (the array is not consecutive)"
            ));
        }
        (Some(c), _) => c,
        (None, Some(max)) if max >= min => max - min + 1,
        _ => {
            return Err(InputError::field(
                "--shard auto",
                "needs SLURM_ARRAY_TASK_COUNT or SLURM_ARRAY_TASK_MAX besides SLURM_ARRAY_TASK_ID"
                    .into(),
            ));
        }
    };
    if id < min || id - min >= count {
        return Err(InputError::field(
            "--shard auto",
            format!(
                "task {id} is outside the array ({count} tasks from {min}); use consecutive task ids"
            ),
        ));
    }
    Ok((id - min + 1, count))
}

/// Most points a sweep may have: at the TBM study's 1.3 ms per point on two cores this
/// is about 11 minutes; larger studies are split into shards across machines.
pub const MAX_POINTS: usize = 1_000_000;

/// Checks a set of varied fields: no field varied twice, and at most [`MAX_POINTS`] grid
/// points. Returns the number of points.
pub fn check_grid(varies: &[Vary]) -> Result<usize, InputError> {
    for (i, v) in varies.iter().enumerate() {
        if let Some(w) = varies[..i]
            .iter()
            .find(|w| w.table == v.table && w.field == v.field)
        {
            return Err(InputError::field(
                &format!("--vary {}.{}", v.table, v.field),
                format!(
                    "is varied twice ({} and {}); vary each field once",
                    w.label, v.label
                ),
            ));
        }
    }
    varies
        .iter()
        .try_fold(1usize, |n, v| n.checked_mul(v.values.len()))
        .filter(|&n| n <= MAX_POINTS)
        .ok_or_else(|| {
            InputError::field(
                "--vary",
                format!(
                    "the grid has more than {MAX_POINTS} points; use fewer values or run it in parts with --shard"
                ),
            )
        })
}

/// The grid coordinates of point `index` (the last vary fastest).
pub fn point_at(varies: &[Vary], mut index: usize) -> Vec<usize> {
    let mut at = vec![0; varies.len()];
    for (k, v) in varies.iter().enumerate().rev() {
        let n = v.values.len();
        at[k] = index % n;
        index /= n;
    }
    at
}

/// The number of grid points (checked by [`check_grid`]).
pub fn grid_size(varies: &[Vary]) -> usize {
    varies.iter().map(|v| v.values.len()).product()
}

/// When the sweep varies a field of the dash segment that derives the aircraft's CD0 (its
/// speed, power, rpm or altitude), every point has its own CD0, so each point is another
/// airframe; this says so (`None` when the airframe stays one).
pub fn cd0_note(template: &Template, varies: &[Vary]) -> Option<String> {
    let m = template.base();
    let given = m.aircraft.as_ref().is_some_and(|a| a.cd0.is_some());
    let dash = m
        .segments
        .iter()
        .find(|s| s.kind == crate::mission::SegmentKind::Dash)?;
    let moved: Vec<&str> = varies
        .iter()
        .filter(|v| v.table == dash.name && v.field != "duration" && v.field != "weighting")
        .map(|v| v.label.as_str())
        .collect();
    (!given && !moved.is_empty()).then(|| {
        format!(
            "note: {} changes the dash that derives CD0, so every point is a different airframe (its own CD0, in the cd0 column); to sweep one airframe, give aircraft.cd0 and fly the dash as a level-flight thrust segment (kind = \"thrust\", level_flight = true)",
            moved.join(", ")
        )
    })
}

/// What a part of a sharded sweep records, so that `merge` can check that parts belong
/// together and cover the grid once.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PartManifest {
    /// [`Template::checksum`] of the mission.
    pub mission_checksum: String,
    /// The `--vary` arguments, in order.
    pub varies: Vec<String>,
    /// Grid values of each varied field as shown (unit of `START`), and its axis words.
    pub axes: Vec<Axis>,
    /// Points in the full grid.
    pub grid_size: usize,
    /// This part: `I/N`.
    pub shard: (usize, usize),
    /// The grid points it holds.
    pub points: Vec<usize>,
}

/// One axis of a sweep's grid, as a merged sweep needs it for its plot.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Axis {
    /// Column label (`dash.speed_kt`).
    pub label: String,
    /// Words with the unit (`dash speed [kt]`).
    pub words: String,
    /// Grid values in the unit of `START`.
    pub shown: Vec<f64>,
}

impl Vary {
    /// The axis of this varied field.
    pub fn axis(&self) -> Axis {
        let words = format!("{} {}", self.table, self.field.replace('_', " "));
        Axis {
            label: self.label.clone(),
            words: if self.unit.is_empty() {
                words
            } else {
                format!("{words} [{}]", self.unit)
            },
            shown: self.shown.clone(),
        }
    }
}

/// What a point of the sweep found.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResult {
    pub variable_twist_loss: f64,
    pub best_fixed_loss: f64,
    /// Lost energy saved at the design points (the paper's measure) [%].
    pub lost_energy_saving_percent: f64,
    /// Mission loss of each single-segment blade, in segment order.
    pub blade_losses: Vec<Option<f64>>,
    pub cd0: Option<f64>,
    /// Whether losses are energies (timed mission) or powers (one second per segment).
    pub timed: bool,
    /// The study's warnings, and their codes (`Warning::code`).
    pub warnings: Vec<String>,
    pub warning_codes: Vec<String>,
    /// Fuel saved by variable twist as flown [kg] and in percent, when the mission burns
    /// fuel.
    pub fuel_saving_kg: Option<f64>,
    pub fuel_saving_percent: Option<f64>,
    /// Shaft energy saved as flown [J] and in percent, when the mission is timed.
    pub shaft_energy_saving_j: Option<f64>,
    pub shaft_energy_saving_percent: Option<f64>,
    /// Each candidate's mission total in the headline's measure (`headline`): the best
    /// fixed blade's and the variable-twist blade's fuel [kg], or shaft energy [J].
    pub headline: Option<crate::mission::payoff::Measure>,
    pub best_fixed_total: Option<f64>,
    pub variable_twist_total: Option<f64>,
    /// The break-even mechanism mass [kg], when there is one.
    pub break_even_mass_kg: Option<f64>,
    /// The take-off distances [m] of variable twist and of the best fixed blade, when the
    /// mission takes off (and they take off).
    pub variable_twist_takeoff_distance_m: Option<f64>,
    pub best_fixed_takeoff_distance_m: Option<f64>,
    /// Each mechanism that a vary names, as designed at the point (in the file's order).
    pub mechanisms: Vec<MechanismPoint>,
}

impl PointResult {
    /// The mechanism `name` as designed at the point, when a vary names it.
    pub fn mechanism(&self, name: &str) -> Option<&MechanismPoint> {
        self.mechanisms.iter().find(|m| m.name == name)
    }
}

/// A mechanism at one point of a sweep (a row of the study's mechanism table).
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismPoint {
    pub name: String,
    /// The saving of the mission's objective against the best fixed blade [%].
    pub saving_percent: f64,
    /// The share of the ideal variable twist's saving it keeps.
    pub fraction_of_ideal: Option<f64>,
    /// The mass that cancels its saving [kg].
    pub break_even_mass_kg: Option<f64>,
}

/// One grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// Number of the point in the full grid.
    pub index: usize,
    /// Grid values of the varied fields (shown units).
    pub shown: Vec<f64>,
    pub result: Result<PointResult, PointFailure>,
}

/// Runs one point.
pub fn run_point(template: &Template, varies: &[Vary], index: usize, at: &[usize]) -> SweepPoint {
    let values: Vec<f64> = varies.iter().zip(at).map(|(v, &k)| v.values[k]).collect();
    let shown = varies.iter().zip(at).map(|(v, &k)| v.shown[k]).collect();
    let result = guarded(|| point_result(template, varies, &values))
        .unwrap_or_else(|message| Err(PointFailure::Internal(message)));
    SweepPoint {
        index,
        shown,
        result,
    }
}

/// The study of one point with the varied fields at `values`.
fn point_result(
    template: &Template,
    varies: &[Vary],
    values: &[f64],
) -> Result<PointResult, PointFailure> {
    template
        .mission(varies, values)
        .map_err(MissionError::from)
        .and_then(|m| study::run(&m))
        .map_err(PointFailure::from)
        .and_then(|s| {
            let timed = s.is_timed();
            let distances = (
                takeoff_distance(&s, crate::mission::fuel::FlownBlade::VariableTwist),
                takeoff_distance(&s, crate::mission::fuel::FlownBlade::BestFixed),
            );
            let warnings = s.warnings.iter().map(ToString::to_string).collect();
            let warning_codes = s.warnings.iter().map(|w| w.code()).collect();
            let payoff = s.payoff;
            let mechanisms = match s.mechanisms {
                None => Vec::new(),
                Some(Ok(rows)) => rows
                    .into_iter()
                    .filter(|r| matches!(r.kind, RowKind::Mechanism(_)))
                    .map(|r| MechanismPoint {
                        name: r.name,
                        saving_percent: r.saving_percent,
                        fraction_of_ideal: r.fraction_of_ideal,
                        break_even_mass_kg: r.break_even_mass,
                    })
                    .collect(),
                Some(Err(reason)) => return Err(PointFailure::Mechanisms(reason)),
            };
            let v = s.verdict?;
            let fuel = payoff
                .as_ref()
                .filter(|p| p.measure == crate::mission::payoff::Measure::Fuel);
            Ok(PointResult {
                variable_twist_loss: v.variable_twist_loss,
                best_fixed_loss: v.best_fixed_loss,
                lost_energy_saving_percent: v.saving_percent,
                blade_losses: v.blade_losses,
                cd0: s.cd0.map(|c| c.0),
                timed,
                warnings,
                warning_codes,
                fuel_saving_kg: fuel.map(|f| f.saving),
                fuel_saving_percent: fuel.map(|f| f.saving_percent),
                shaft_energy_saving_j: payoff.as_ref().map(|p| p.shaft_energy_saving),
                shaft_energy_saving_percent: payoff.as_ref().map(|p| p.shaft_energy_saving_percent),
                headline: payoff.as_ref().map(|p| p.measure),
                best_fixed_total: payoff.as_ref().map(|p| p.best_fixed),
                variable_twist_total: payoff.as_ref().map(|p| p.variable_twist),
                break_even_mass_kg: payoff
                    .as_ref()
                    .and_then(|p| p.break_even.as_ref().ok().map(|b| b.mass)),
                variable_twist_takeoff_distance_m: distances.0,
                best_fixed_takeoff_distance_m: distances.1,
                mechanisms,
            })
        })
}

/// The take-off distance [m] of `blade` in study `s`, when it takes off.
fn takeoff_distance(
    s: &crate::mission::study::Study,
    blade: crate::mission::fuel::FlownBlade,
) -> Option<f64> {
    s.takeoff
        .iter()
        .find(|t| t.blade == blade)
        .and_then(|t| t.run.as_ref().ok())
        .map(|r| r.distance())
}

/// Runs the points of `shard` (all points without one) in parallel on the current rayon
/// pool; `tick` is called once per finished point (for a progress bar).
pub fn run(
    template: &Template,
    varies: &[Vary],
    shard: Option<(usize, usize)>,
    tick: &(dyn Fn() + Sync),
) -> Vec<SweepPoint> {
    let points: Vec<usize> = (0..grid_size(varies))
        .filter(|i| shard.is_none_or(|(k, n)| i % n == k - 1))
        .collect();
    // One job per point: a point is costly enough (about 0.3 ms) that rayon's job
    // overhead does not count, and a thread that runs out of work can then take any
    // single point left, where leaves of several points would leave it idle while the
    // other finishes a whole leaf.
    points
        .par_iter()
        .with_max_len(1)
        .map(|&i| {
            let p = run_point(template, varies, i, &point_at(varies, i));
            tick();
            p
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::guarded;

    /// A panic inside the guarded work comes back as its message, with either payload
    /// type `panic!` makes (a literal, a formatted string); work that returns is returned.
    #[test]
    fn a_panic_becomes_its_message() {
        let quiet = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let literal = guarded(|| -> u8 { panic!("a literal") });
        let formatted = guarded(|| -> u8 { panic!("point {}", 7) });
        std::panic::set_hook(quiet);
        assert_eq!(literal, Err("a literal".to_string()));
        assert_eq!(formatted, Err("point 7".to_string()));
        assert_eq!(guarded(|| 3), Ok(3));
    }
}
