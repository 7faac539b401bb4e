//! The sweep table (one row per grid point) and its plot.

use super::output::OutputDir;
use super::plot::{self, Series};
use super::table::{float_column, frame};
use crate::sweep::{Axis, PartManifest, SweepPoint, Vary};
use polars::prelude::*;
use std::path::{Path, PathBuf};

/// What the swept mission counts, which sets the sweep table's columns whatever its
/// points found (so that every part of a sharded sweep, an empty one too, has the same).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    /// Some segment has a duration: losses are energies, and the shaft-energy saving and
    /// break-even mass exist.
    pub timed: bool,
    /// The engine has an sfc: the fuel saving exists.
    pub fuel: bool,
    /// The mission takes off: the take-off distances exist.
    pub takeoff: bool,
}

impl Counts {
    /// What `mission` counts.
    pub fn of(mission: &crate::mission::Mission) -> Self {
        Self {
            timed: crate::mission::is_timed(&mission.segments),
            fuel: mission.sfc().is_some(),
            takeoff: mission.segments.iter().any(|s| s.takeoff.is_some()),
        }
    }
}

/// Each mechanism that a vary names (the points design those alone), in vary order.
fn varied_mechanisms(varies: &[Vary]) -> Vec<&str> {
    let mut names: Vec<&str> = Vec::new();
    for v in varies.iter().filter(|v| v.mechanism) {
        if !names.contains(&v.table.as_str()) {
            names.push(&v.table);
        }
    }
    names
}

/// One row per point: the point number, the varied values, then the verdict columns
/// (empty where the point failed, with the reason in `status`).
pub fn frame_of(
    points: &[SweepPoint],
    varies: &[Vary],
    segments: &[String],
    counts: Counts,
) -> crate::report::ReportResult<DataFrame> {
    let timed = counts.timed;
    let loss = if timed {
        super::mission::rows::LossUnit::KilowattHour
    } else {
        super::mission::rows::LossUnit::Kilowatt
    };
    let (unit, per) = (loss.column_suffix(), loss.scale());
    let mut columns = vec![Column::new(
        "point".into(),
        points.iter().map(|p| p.index as u64).collect::<Vec<u64>>(),
    )];
    for (k, v) in varies.iter().enumerate() {
        columns.push(float_column(&v.label, points.iter().map(|p| p.shown[k])));
    }
    let opt = |name: String, f: &dyn Fn(&crate::sweep::PointResult) -> Option<f64>| {
        Column::new(
            name.into(),
            points
                .iter()
                .map(|p| p.result.as_ref().ok().and_then(f))
                .collect::<Vec<Option<f64>>>(),
        )
    };
    columns.push(opt(format!("variable_twist_loss_{unit}"), &|r| {
        Some(r.variable_twist_loss / per)
    }));
    columns.push(opt(format!("best_fixed_loss_{unit}"), &|r| {
        Some(r.best_fixed_loss / per)
    }));
    columns.push(opt("lost_energy_saving_percent".into(), &|r| {
        Some(r.lost_energy_saving_percent)
    }));
    for (b, name) in segments.iter().enumerate() {
        columns.push(opt(format!("blade_{name}_loss_{unit}"), &|r| {
            r.blade_losses.get(b).copied().flatten().map(|l| l / per)
        }));
    }
    columns.push(opt("cd0".into(), &|r| r.cd0));
    // The headline's measure (fuel, else shaft energy): each candidate's total, the saving
    // and the break-even mass; the lost energy above is the paper's extra.
    use crate::mission::payoff::Measure;
    let headline = if counts.fuel {
        Some((Measure::Fuel, "fuel_kg", 1.0))
    } else if timed {
        Some((Measure::ShaftEnergy, "shaft_energy_kwh", per))
    } else {
        None
    };
    type Total = fn(&crate::sweep::PointResult) -> Option<f64>;
    let candidates: [(&str, Total); 2] = [
        ("best_fixed", |r| r.best_fixed_total),
        ("variable_twist", |r| r.variable_twist_total),
    ];
    if let Some((measure, unit, scale)) = headline {
        for (who, total) in candidates {
            columns.push(opt(format!("{who}_{unit}"), &|r| {
                r.headline
                    .filter(|&m| m == measure)
                    .and(total(r))
                    .map(|v| v / scale)
            }));
        }
    }
    if counts.fuel {
        columns.push(opt("fuel_saving_kg".into(), &|r| r.fuel_saving_kg));
        columns.push(opt("fuel_saving_percent".into(), &|r| {
            r.fuel_saving_percent
        }));
    }
    if timed {
        columns.push(opt("shaft_energy_saving_kwh".into(), &|r| {
            r.shaft_energy_saving_j.map(|e| e / per)
        }));
        columns.push(opt("shaft_energy_saving_percent".into(), &|r| {
            r.shaft_energy_saving_percent
        }));
        columns.push(opt("break_even_mass_kg".into(), &|r| r.break_even_mass_kg));
    }
    if counts.takeoff {
        columns.push(opt("variable_twist_takeoff_distance_m".into(), &|r| {
            r.variable_twist_takeoff_distance_m
        }));
        columns.push(opt("best_fixed_takeoff_distance_m".into(), &|r| {
            r.best_fixed_takeoff_distance_m
        }));
    }
    for name in varied_mechanisms(varies) {
        columns.push(opt(format!("mechanism_{name}_saving_percent"), &|r| {
            r.mechanism(name).map(|m| m.saving_percent)
        }));
        columns.push(opt(format!("mechanism_{name}_fraction_of_ideal"), &|r| {
            r.mechanism(name).and_then(|m| m.fraction_of_ideal)
        }));
        if timed {
            columns.push(opt(format!("mechanism_{name}_break_even_mass_kg"), &|r| {
                r.mechanism(name).and_then(|m| m.break_even_mass_kg)
            }));
        }
    }
    // How many warnings each point has, then their codes, not texts: the summary gives
    // each code's text once, and JSON each point's texts.
    columns.push(Column::new(
        "warning_count".into(),
        points
            .iter()
            .map(|p| p.result.as_ref().ok().map(|r| r.warnings.len() as u64))
            .collect::<Vec<Option<u64>>>(),
    ));
    columns.push(super::table::text_column(
        "warnings",
        points.iter().map(|p| {
            p.result
                .as_ref()
                .map(|r| r.warning_codes.join("; "))
                .unwrap_or_default()
        }),
    ));
    columns.push(super::table::text_column(
        "status",
        points.iter().map(|p| match &p.result {
            Ok(_) => "ok".to_string(),
            Err(e) => e.to_string(),
        }),
    ));
    frame(columns)
}

/// What a sweep's plot shows: the headline's saving as flown (fuel, else shaft energy), or
/// the paper's lost energy saved at the design points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SavingPlot {
    Fuel,
    ShaftEnergy,
    LostEnergy,
}

impl SavingPlot {
    /// The axis or colour-bar text, and the decimals of a heat-map cell.
    fn quantity(self) -> (&'static str, &'static str, usize) {
        match self {
            SavingPlot::Fuel => (
                "fuel saved as flown [kg]",
                "fuel saved as flown [kg] (higher: variable twist pays more)",
                3,
            ),
            SavingPlot::ShaftEnergy => (
                "shaft energy saved as flown [%]",
                "shaft energy saved as flown [%] (higher: variable twist pays more)",
                3,
            ),
            SavingPlot::LostEnergy => (
                "saving of lost energy [%]",
                "saving of lost energy [%] (higher: variable twist pays more)",
                3,
            ),
        }
    }
}

/// The saving against the first varied field (one curve per value of a second), or a heat
/// map over the first two varied fields; `coords[k]` are point `k`'s grid values as shown,
/// `saving[k]` its saving (NaN where the point has none: an empty cell).
pub fn saving_plot(
    axes: &[Axis],
    coords: &[Vec<f64>],
    saving: &[f64],
    what: SavingPlot,
) -> crate::report::ReportResult<String> {
    let (axis_text, bar_text, digits) = what.quantity();
    match axes {
        [] => plot::line_chart("Variable-twist saving", "point", axis_text, &[]),
        [one] => plot::line_chart(
            "Variable-twist saving over the best fixed blade",
            &one.words,
            axis_text,
            &[Series {
                name: "saving".into(),
                points: coords
                    .iter()
                    .zip(saving)
                    .map(|(c, &s)| (c[0], s))
                    .filter(|q| q.1.is_finite())
                    .collect(),
            }],
        ),
        [a, b, ..] => {
            let rows = axis_labels(&a.shown);
            let cols = axis_labels(&b.shown);
            let mut grid = vec![vec![f64::NAN; cols.len()]; rows.len()];
            for (c, &s) in coords.iter().zip(saving) {
                let i = a.shown.iter().position(|v| *v == c[0]);
                let j = b.shown.iter().position(|v| *v == c[1]);
                if let (Some(i), Some(j)) = (i, j) {
                    grid[i][j] = s;
                }
            }
            super::heatmap::draw(&super::heatmap::HeatMap {
                title: "Variable-twist saving over the best fixed blade",
                row_axis: &a.words,
                column_axis: &b.words,
                rows: &rows,
                columns: &cols,
                values: &grid,
                digits,
                quantity: bar_text,
                rows_rise: true,
                empty: "no verdict at the point",
            })
        }
    }
}

/// Tick labels of one axis: a common number of decimals, the fewest (at most 6) that
/// keep the labels distinct and each within 0.5% of the grid's spacing of its value (a
/// grid 1, 2.25, 3.5 h reads so, not 1, 2, 4).
pub fn axis_labels(values: &[f64]) -> Vec<String> {
    let format = |d: usize| -> Vec<String> { values.iter().map(|v| format!("{v:.d$}")).collect() };
    let mut sorted: Vec<f64> = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let spacing = sorted
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| *d > 0.0)
        .fold(f64::INFINITY, f64::min);
    let faithful = |texts: &[String]| {
        let mut unique = texts.to_vec();
        unique.sort();
        unique.dedup();
        unique.len() == texts.len()
            && (!spacing.is_finite()
                || texts.iter().zip(values).all(|(t, v)| {
                    t.parse::<f64>()
                        .is_ok_and(|shown| (shown - v).abs() <= 0.005 * spacing)
                }))
    };
    let decimals = (0..=6).find(|&d| faithful(&format(d))).unwrap_or(6);
    format(decimals)
}

/// The sweep for the terminal: the point, the varied values, the saving (and the fuel
/// saving) and the status; every other column is in `--format csv`, JSON and `--out`.
pub fn terminal_table(points: &[SweepPoint], varies: &[Vary]) -> String {
    let mut t = super::table::TextTable::default()
        .text("point", points.iter().map(|p| p.index.to_string()));
    for (k, v) in varies.iter().enumerate() {
        // The fewest decimals that tell the grid's values apart, as on the plot's axes.
        let labels = axis_labels(&v.shown);
        let label = |x: f64| {
            v.shown
                .iter()
                .position(|g| *g == x)
                .map_or_else(|| super::table::short_number(x, 6), |i| labels[i].clone())
        };
        t = t.text(&v.axis().words, points.iter().map(|p| label(p.shown[k])));
    }
    fn ok(p: &SweepPoint) -> Option<&crate::sweep::PointResult> {
        p.result.as_ref().ok()
    }
    // The answer's columns: the fuel saving (fuel missions) or the shaft energy saving
    // (timed missions), then the break-even mass.
    type Column = (
        &'static str,
        &'static str,
        fn(&crate::sweep::PointResult) -> Option<f64>,
    );
    let fuel: [Column; 2] = [
        ("fuel saving", "kg", |r| r.fuel_saving_kg),
        ("fuel saving", "%", |r| r.fuel_saving_percent),
    ];
    let energy: [Column; 1] = [("shaft energy saving", "%", |r| {
        r.shaft_energy_saving_percent
    })];
    let has = |g: fn(&crate::sweep::PointResult) -> Option<f64>| {
        points.iter().any(|p| ok(p).and_then(g).is_some())
    };
    let answer: &[Column] = if has(fuel[0].2) {
        &fuel
    } else if has(energy[0].2) {
        &energy
    } else {
        &[]
    };
    let break_even: Column = ("break-even", "kg", |r| r.break_even_mass_kg);
    for &(name, unit, g) in answer.iter().chain(std::iter::once(&break_even)) {
        if has(g) || !answer.is_empty() {
            t = t.number(name, unit, points.iter().map(|p| ok(p).and_then(g)), 4);
        }
    }
    t = t.number(
        "lost energy saving",
        "%",
        points
            .iter()
            .map(|p| ok(p).map(|r| r.lost_energy_saving_percent)),
        4,
    );
    // Each varied mechanism: the share of the ideal saving it keeps.
    for name in varied_mechanisms(varies) {
        let kept = points.iter().map(|p| {
            ok(p)
                .and_then(|r| r.mechanism(name))
                .and_then(|m| m.fraction_of_ideal)
                .map(|f| 100.0 * f)
        });
        t = t.number(&format!("{name} keeps"), "% of ideal", kept, 4);
    }
    // How many warnings each point has; their texts once each, after the table.
    t = t.text(
        "warnings",
        points.iter().map(|p| {
            p.result
                .as_ref()
                .map_or(String::new(), |r| r.warnings.len().to_string())
        }),
    );
    t = t.text(
        "status",
        points.iter().map(|p| match &p.result {
            Ok(_) => "ok".to_string(),
            Err(e) => e.to_string(),
        }),
    );
    t.render()
        + "(every column: --format csv, --format json or --out DIR)\n"
        + &warning_legend(points)
}

/// The terminal's summary of a sweep written to files: the grid, how many points have a
/// verdict, the range of the saving, and the best and worst points.
pub fn summary(points: &[SweepPoint], varies: &[Vary], grid_size: usize) -> String {
    let sizes: Vec<String> = varies
        .iter()
        .map(|v| format!("{} ({} values)", v.label, v.values.len()))
        .collect();
    let mut s = format!("Sweep of {grid_size} points: {}\n", sizes.join(" x "));
    if points.len() != grid_size {
        s.push_str(&format!("This part: {} of them\n", points.len()));
    }
    // The headline's measure: fuel, else shaft energy (timed missions), else the paper's
    // lost energy (a mission without durations).
    let any = |g: fn(&crate::sweep::PointResult) -> Option<f64>| {
        points
            .iter()
            .any(|p| p.result.as_ref().ok().and_then(g).is_some())
    };
    type Saving = fn(&crate::sweep::PointResult) -> Option<f64>;
    let (measure, unit, saving): (&str, &str, Saving) = if any(|r| r.fuel_saving_kg) {
        ("Fuel saved as flown by variable twist", " kg", |r| {
            r.fuel_saving_kg
        })
    } else if any(|r| r.shaft_energy_saving_percent) {
        ("Shaft energy saved as flown by variable twist", "%", |r| {
            r.shaft_energy_saving_percent
        })
    } else {
        ("Saving of lost energy by variable twist", "%", |r| {
            Some(r.lost_energy_saving_percent)
        })
    };
    let ok: Vec<(&SweepPoint, f64)> = points
        .iter()
        .filter_map(|p| Some((p, saving(p.result.as_ref().ok()?)?)))
        .collect();
    s.push_str(&format!(
        "Points with a verdict: {}; without: {} (the reason is in the status column)\n",
        ok.len(),
        points.len() - ok.len()
    ));
    let at = |p: &SweepPoint| -> String {
        varies
            .iter()
            .zip(&p.shown)
            .map(|(v, x)| format!("{} = {}", v.label, super::table::short_number(*x, 6)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let best = ok.iter().max_by(|a, b| a.1.total_cmp(&b.1));
    let worst = ok.iter().min_by(|a, b| a.1.total_cmp(&b.1));
    if let (Some(b), Some(w)) = (best, worst) {
        s.push_str(&format!(
            "{measure}: {:.3}{unit} to {:.3}{unit}\n",
            w.1, b.1
        ));
        s.push_str(&format!(
            "Largest saving: point {} ({}): {:.3}{unit}\n",
            b.0.index,
            at(b.0),
            b.1
        ));
        s.push_str(&format!(
            "Smallest saving: point {} ({}): {:.3}{unit}\n",
            w.0.index,
            at(w.0),
            w.1
        ));
    }
    s.push_str(&warning_legend(points));
    s
}

/// Each warning code of the sweep's `warnings` column once: at how many points, and its
/// text at the first of them.
fn warning_legend(points: &[SweepPoint]) -> String {
    let mut seen: Vec<(&str, &str, usize)> = Vec::new();
    for r in points.iter().filter_map(|p| p.result.as_ref().ok()) {
        for (code, text) in r.warning_codes.iter().zip(&r.warnings) {
            match seen.iter_mut().find(|(c, _, _)| c == code) {
                Some(entry) => entry.2 += 1,
                None => seen.push((code, text, 1)),
            }
        }
    }
    if seen.is_empty() {
        return String::new();
    }
    let mut s =
        String::from("Warnings (the codes of the CSV's warnings column; each point's in JSON):\n");
    for (code, text, n) in seen {
        let points = if n == 1 { "point" } else { "points" };
        s.push_str(&format!("  {code} at {n} {points}, e.g. {text}\n"));
    }
    s
}

/// Writes `sweep.csv`, `sweep.parquet`, `sweep.md` and `saving.svg` into `out` (atomically);
/// a part of a sharded sweep also writes its `part.json`.
pub fn write(
    df: &DataFrame,
    points: &[SweepPoint],
    varies: &[Vary],
    part: Option<&PartManifest>,
    out: &Path,
) -> crate::report::ReportResult<PathBuf> {
    let axes: Vec<Axis> = varies.iter().map(Vary::axis).collect();
    let coords: Vec<Vec<f64>> = points.iter().map(|p| p.shown.clone()).collect();
    let of = |g: &dyn Fn(&crate::sweep::PointResult) -> Option<f64>| -> Vec<f64> {
        points
            .iter()
            .map(|p| p.result.as_ref().ok().and_then(g).unwrap_or(f64::NAN))
            .collect()
    };
    let lost = of(&|r| Some(r.lost_energy_saving_percent));
    // The headline's map where the table has its column (as the merge decides it).
    let headline = match headline_of(df) {
        Some(SavingPlot::Fuel) => Some((SavingPlot::Fuel, of(&|r| r.fuel_saving_kg))),
        Some(SavingPlot::ShaftEnergy) => Some((
            SavingPlot::ShaftEnergy,
            of(&|r| r.shaft_energy_saving_percent),
        )),
        _ => None,
    };
    let dir = OutputDir::create(out)?;
    write_tables(&dir, df, &axes, &coords, &lost, headline)?;
    if let Some(m) = part {
        let json = serde_json::to_string_pretty(m)
            .map_err(|e| crate::report::ReportError::output("writing part.json", e))?;
        dir.write("part.json", &(json + "\n"))?;
    }
    dir.commit()
}

/// The headline's measure of a sweep table, from its columns: fuel where it has the fuel
/// saving, else shaft energy where it has that saving, else none (an untimed mission).
pub(super) fn headline_of(df: &DataFrame) -> Option<SavingPlot> {
    if df.column("fuel_saving_kg").is_ok() {
        Some(SavingPlot::Fuel)
    } else if df.column("shaft_energy_saving_percent").is_ok() {
        Some(SavingPlot::ShaftEnergy)
    } else {
        None
    }
}

/// The files of a sweep: the table (CSV, Parquet, Markdown) and `saving.svg`, the
/// headline's saving as flown (`headline`: fuel, else shaft energy) with the lost energy
/// saved also as `lost_energy_saving.svg`; an untimed mission's `saving.svg` is the lost
/// energy saved.
pub(super) fn write_tables(
    dir: &OutputDir,
    df: &DataFrame,
    axes: &[Axis],
    coords: &[Vec<f64>],
    lost: &[f64],
    headline: Option<(SavingPlot, Vec<f64>)>,
) -> crate::report::ReportResult<()> {
    // The table's three files and the plots, side by side on the worker threads.
    let (table, plots) = rayon::join(
        || dir.write_table("sweep", "Sweep", df),
        || -> crate::report::ReportResult<()> {
            let lost_plot = saving_plot(axes, coords, lost, SavingPlot::LostEnergy)?;
            match headline {
                Some((what, saving)) => {
                    dir.write("saving.svg", &saving_plot(axes, coords, &saving, what)?)?;
                    dir.write("lost_energy_saving.svg", &lost_plot)
                }
                None => dir.write("saving.svg", &lost_plot),
            }
        },
    );
    table?;
    plots
}
