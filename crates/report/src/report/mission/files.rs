//! The files of a mission study: tables (CSV, Parquet, Markdown), SVG plots and
//! `report.md`, written atomically into one folder.

use super::frames::{Tables, blade_labels, largest_twist_difference, values_grid};
use super::rows::LossUnit;
use super::text::describe_cd0;
use crate::mission::MissionObjective;
use crate::mission::study::Study;
use crate::report::heatmap::{self, HeatMap};
use crate::report::output::OutputDir;
use crate::report::plot::{self, Series};
use crate::report::table::{format_number, to_markdown};
use crate::report::{ReportResult, twist_points};
use crate::units::UnitSystem;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Writes tables, plots and `report.md` for `study` into `out` (atomically).
pub fn write(
    study: &Study,
    tables: &Tables,
    units: UnitSystem,
    out: &Path,
) -> ReportResult<PathBuf> {
    let dir = OutputDir::create(out)?;
    // The tables (CSV, Markdown, Parquet) and the plots, blades and maps are independent
    // files: written side by side on the worker threads.
    let (written, drawn) = rayon::join(
        || {
            tables
                .named()
                .par_iter()
                .try_for_each(|(stem, title, df)| dir.write_table(stem, title, df))
        },
        || plots_blades_and_maps(&dir, study, tables),
    );
    written?;
    drawn?;
    dir.write("report.md", &markdown(study, tables, units)?)?;
    dir.commit()
}

/// The SVG plots, the blades' propeller files and the off-design maps of `study`.
fn plots_blades_and_maps(dir: &OutputDir, study: &Study, tables: &Tables) -> ReportResult<()> {
    if let Some(svg) = super::mechanisms::authority_plot(study)? {
        dir.write("authority.svg", &svg)?;
    }
    if let Some(svg) = super::actuation::plot(study)? {
        dir.write("actuation.svg", &svg)?;
    }

    let hub = study.propeller.hub_ratio;
    let names: Vec<String> = study
        .designs
        .iter()
        .map(|d| d.segment.name.clone())
        .collect();
    let mut series: Vec<Series> = study
        .designs
        .iter()
        .map(|d| Series {
            name: format!("{} blade", d.segment.name),
            points: twist_points(&d.design.blade, hub),
        })
        .collect();
    if let Ok(fixed) = &study.verdict {
        series.push(Series {
            name: "best fixed blade".into(),
            points: twist_points(&fixed.fixed.blade, hub),
        });
    }
    dir.write(
        "twist.svg",
        &plot::line_chart(
            &format!("{}: optimum twist per segment, tips at zero", study.name),
            "x = r/R",
            "twist [deg]",
            &series,
        )?,
    )?;
    // What each design's sections work at along the span: the lift coefficient a blade
    // designer hands on with the twist.
    let lift: Vec<Series> = study
        .designs
        .iter()
        .map(|d| Series {
            name: format!("{} blade", d.segment.name),
            points: tables
                .rows
                .design_stations
                .iter()
                .filter(|r| r.segment == d.segment.name)
                .map(|r| (r.station.x, r.station.cl))
                .collect(),
        })
        .collect();
    dir.write(
        "lift.svg",
        &plot::line_chart(
            &format!(
                "{}: section lift coefficient of each segment's optimum blade",
                study.name
            ),
            "x = r/R",
            "section lift coefficient Cl",
            &lift,
        )?,
    )?;
    let blades = blade_labels(study);
    // Each row against its own reference, on one scale for the whole map: the efficiency
    // against the row's most efficient blade, the pitch against the segment's own blade
    // (the rows' own levels differ far more than the blades within a row).
    let efficiency = values_grid(study, |v| v.efficiency);
    let efficiency_drop: Vec<Vec<f64>> = efficiency
        .iter()
        .map(|row| {
            let best = row
                .iter()
                .copied()
                .filter(|v| v.is_finite())
                .fold(f64::NAN, f64::max);
            row.iter().map(|v| 100.0 * (v - best)).collect()
        })
        .collect();
    dir.write(
        "efficiency_matrix.svg",
        &heatmap::draw(&HeatMap {
            title: "Efficiency of each blade at each segment, against the row's best",
            row_axis: "operating segment",
            column_axis: "blade designed for",
            rows: &names,
            columns: &blades,
            values: &efficiency_drop,
            digits: 3,
            quantity: "efficiency minus the row's best [percentage points]",
            rows_rise: false,
            empty: "cannot fly",
        })?,
    )?;
    let pitch = values_grid(study, |v| v.beta_75.to_degrees());
    let pitch_change: Vec<Vec<f64>> = pitch
        .iter()
        .enumerate()
        .map(|(i, row)| row.iter().map(|v| v - row[i]).collect())
        .collect();
    dir.write(
        "beta75.svg",
        &heatmap::draw(&HeatMap {
            title: "Blade pitch beta_0.75 of each blade at each segment, against the segment's own blade",
            row_axis: "operating segment",
            column_axis: "blade designed for",
            rows: &names,
            columns: &blades,
            values: &pitch_change,
            digits: 3,
            quantity: "beta_0.75 minus the segment's own blade's [deg]",
            rows_rise: false,
            empty: "cannot fly",
        })?,
    )?;
    write_blades(dir, study)?;
    if let Some(maps) = &study.maps {
        let stems = Stems::default();
        super::maps::write_maps(dir, study, maps, &|name| stems.of(name))?;
    }
    Ok(())
}

/// A file name from a segment name (letters, digits, `-` and `_` kept).
fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect()
}

/// The longest file stem written [characters]: file systems refuse names over 255 bytes,
/// and a name this long is already past reading.
const MAX_STEM: usize = 80;

/// The file stems of one folder, each unique: a name's [`file_stem`], cut to
/// [`MAX_STEM`], and where two names come to the same stem (`a` + `b-dash` and `a-b` +
/// `dash`; `climb!` and `climb?`; two long names alike in their first 80 characters) the
/// later one numbered (`-2`, `-3`, ...). Compared without case, as macOS and Windows
/// file systems do.
#[derive(Default)]
pub(super) struct Stems(std::cell::RefCell<std::collections::HashSet<String>>);

impl Stems {
    /// The stem of `name` in this folder.
    pub(super) fn of(&self, name: &str) -> String {
        let base: String = file_stem(name).chars().take(MAX_STEM).collect();
        let mut taken = self.0.borrow_mut();
        let mut stem = base.clone();
        let mut n = 1;
        while !taken.insert(stem.to_lowercase()) {
            n += 1;
            stem = format!("{base}-{n}");
        }
        stem
    }
}

/// Every designed blade and the best fixed blade as propeller files `blades/NAME.toml`
/// that `analyze` reads back.
fn write_blades(dir: &OutputDir, study: &Study) -> ReportResult<()> {
    // The best fixed blade's name first: a segment or mechanism cannot take it.
    let stems = Stems::default();
    let best_fixed = stems.of("best-fixed");
    let write_with = |propeller: &crate::propeller::Propeller,
                      stem: &str,
                      blade: &crate::aero::strip::Blade,
                      name: String,
                      about: String| {
        // The file records the study's model, which `analyze` then uses by default.
        let file = crate::propeller::Propeller {
            designed_with: Some(study.options.record()),
            ..blade.as_propeller(propeller, name)
        }
        .to_toml();
        let header = format!(
            "# Written by proptrade mission ({}): {about}.\n",
            study.name
        );
        dir.write(&format!("blades/{stem}.toml"), &(header + &file))
    };
    let p = &study.propeller;
    let write = |stem: &str, blade: &crate::aero::strip::Blade, name: String, about: String| {
        write_with(p, stem, blade, name, about)
    };
    for d in &study.designs {
        let name = &d.segment.name;
        write(
            &stems.of(name),
            &d.design.blade,
            format!("{}, blade for segment {name}", p.name),
            format!(
                "the {} optimum of segment {name} at J = {:.4},\n# {} rpm; angles in degrees",
                d.objective.mode(),
                d.model.advance_ratio(),
                d.segment.rpm
            ),
        )?;
    }
    use crate::mission::mechanism_file::MechanismKind;
    for r in study.mechanisms.iter().flatten().flatten() {
        let crate::mission::mechanisms::RowKind::Mechanism(kind) = &r.kind else {
            continue;
        };
        for s in &r.segments {
            // A flap's blade carries its flap as set there (`[propeller.flap]`): the file's
            // angles are the unflapped blade's, and its drag is the flap's.
            let flapped = match kind {
                MechanismKind::CamberFlap(geometry) => Some(crate::propeller::Propeller {
                    flap: Some(crate::propeller::flap::BladeFlap {
                        geometry: *geometry,
                        deflection: s.settings.first().copied().unwrap_or(0.0),
                    }),
                    ..p.clone()
                }),
                _ => None,
            };
            write_with(
                flapped.as_ref().unwrap_or(p),
                &stems.of(&format!("{}-{}", r.name, s.segment)),
                &s.blade,
                format!("{}, mechanism {} at segment {}", p.name, r.name, s.segment),
                format!(
                    "mechanism {} ({}, limit {:.3} deg) as set and pitched\n# for segment {} (settings {}); angles in degrees",
                    r.name,
                    r.kind.name(),
                    r.limit.unwrap_or(0.0).to_degrees(),
                    s.segment,
                    s.settings
                        .iter()
                        .map(|u| format!("{:.4}", u.to_degrees()))
                        .collect::<Vec<_>>()
                        .join(" ")
                ),
            )?;
        }
    }
    if let Ok(v) = &study.verdict {
        write(
            &best_fixed,
            &v.fixed.blade,
            format!("{}, best fixed blade", p.name),
            "the best single fixed-twist blade for the whole\n# mission (re-pitched in every segment); angles in degrees at its start pitch".into(),
        )?;
    }
    Ok(())
}

fn markdown(study: &Study, t: &Tables, units: UnitSystem) -> ReportResult<String> {
    let (energy, verdict) = (t.energy.as_ref(), t.verdict.as_ref());
    let (o, p) = (study.options, &study.propeller);
    let mut s = format!("# Mission study: {}\n\n", study.name);
    s.push_str("## The answer\n\n");
    for line in super::answer::answer_lines(study, units) {
        s.push_str(&format!("- {line}\n"));
    }
    s.push('\n');
    if !study.warnings.is_empty() {
        s.push_str("Warnings (where the designs lie outside the model's comfort: results computed, to be read with care):\n\n");
        for w in &study.warnings {
            s.push_str(&format!("- {w}\n"));
        }
        s.push('\n');
    }
    s.push_str(&format!(
        "Propeller and model: {}. Generated by `proptrade mission`; every number below comes from the model.\n\n",
        crate::report::describe_setup(p, &o)
    ));
    if let Some((c, source)) = &study.cd0 {
        s.push_str(&format!(
            "Aircraft zero-lift drag: CD0 = {} ({}).\n\n",
            format_number(*c),
            describe_cd0(source)
        ));
    }
    // The plots after the answer, the tables behind them (issue 40, item 6).
    s.push_str("## At a glance\n\n");
    // Computed once: their plots are linked here, their text and table are further down.
    let actuation = study
        .verdict
        .as_ref()
        .ok()
        .and_then(|_| super::actuation::summary(study));
    let authority = super::mechanisms::authority_table(study);
    for (shown, caption, file) in [
        (
            true,
            "The optimum twist of each segment and the best fixed blade's, tips at zero",
            "twist.svg",
        ),
        (
            true,
            "The section lift coefficient of each segment's optimum along the span",
            "lift.svg",
        ),
        (
            true,
            "Each blade's efficiency at each segment, against the row's best",
            "efficiency_matrix.svg",
        ),
        (
            true,
            "Each blade's pitch at each segment, against the segment's own blade",
            "beta75.svg",
        ),
        (
            actuation.is_some(),
            "What the ideal variable twist asks of a mechanism",
            "actuation.svg",
        ),
        (
            authority.is_some(),
            "The saving each mechanism keeps against its authority",
            "authority.svg",
        ),
    ] {
        if shown {
            s.push_str(&format!("{caption}:\n\n![{caption}]({file})\n\n"));
        }
    }
    s.push_str("## Designs\n\nOne blade per segment, optimised for the segment's own constraint (`design`); other blades are flown there under `evaluate`.\n\n");
    s.push_str(&super::text::designs_table(&t.rows.designs, units).markdown());
    s.push_str("\nEvery column, in both unit sets and with the aircraft's state: `designs.csv`.\n");
    if let Some(a) = super::text::aircraft_table(study, &t.rows.designs, units) {
        s.push_str("\n### Aircraft at each segment\n\n");
        s.push_str(&a.markdown());
    }
    if let Some((f, notes)) = super::text::fuel_table(study, &t.rows.designs, units) {
        s.push_str("\n### Fuel of the variable-twist blade\n\nEach step at its midpoint weight; the blade re-optimised at every step.\n\n");
        s.push_str(&f.markdown());
        for note in notes {
            s.push_str(&format!("\n- {note}\n"));
        }
    }
    s.push('\n');
    if let Some((a, b, diff, x)) = largest_twist_difference(study) {
        s.push_str(&format!(
            "Largest twist difference between two designed blades: {:.2} deg, between the {a} and {b} blades at x = {:.3}.\n\n",
            diff, x
        ));
    }
    s.push_str("## Cross-evaluation\n\nEvery blade re-pitched (constant-speed propeller) to meet each segment's constraint. Rows: operating segment; columns: the segment the blade was designed for, then the best fixed blade. First the quantity the segment does not fix (as the paper's Figs. 7-8): thrust where the blades meet the segment's power, shaft power where they meet its thrust.\n\n");
    for (title, table) in super::text::matrices(study, units) {
        s.push_str(&format!("### {title}\n\n{}\n", table.markdown()));
    }
    s.push('\n');
    let n = study.designs.len();
    for k in 0..n {
        let row: Vec<(usize, f64)> = (0..n)
            .filter_map(|b| {
                study
                    .at(b, k)
                    .result
                    .as_ref()
                    .ok()
                    .map(|v| (b, v.efficiency))
            })
            .collect();
        if let Some(best) = row.iter().max_by(|x, y| x.1.total_cmp(&y.1)) {
            let worst = row
                .iter()
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .expect("non-empty");
            s.push_str(&format!(
                "- At {}: the best blade is the {} blade (efficiency {}); the spread to the {} blade is {:.2}%.\n",
                study.designs[k].segment.name,
                study.designs[best.0].segment.name,
                format_number(best.1),
                study.designs[worst.0].segment.name,
                100.0 * (best.1 / worst.1 - 1.0)
            ));
        }
    }
    if let Some(r) = &t.references {
        s.push_str("\n## Against the published values\n\nThe values the mission file quotes (`[[reference]]`, each with its source) beside proptrade's; `blade` is the blade flown at `segment` (its own when they are equal). Differences are proptrade minus published.\n\n");
        s.push_str(&to_markdown(r));
        s.push('\n');
    }
    if let Some(e) = energy {
        if study.fuel.is_some() {
            s.push_str("\n## Mission energy and fuel as flown\n\nEach blade's own flight through the mission from the take-off weight, burning fuel (`sfc P dt`, each step at its midpoint weight, steps of at most 10 minutes unless a segment gives `steps`): the variable-twist blade re-optimised, the fixed blades re-pitched, at every step; shaft energy `sum P dt` and lost energy `sum (P - T V) dt`. Empty cells: the blade cannot fly the mission (`cross` says where and why).\n\n");
        } else {
            s.push_str("\n## Mission energy\n\nShaft energy `sum t P` and lost energy `sum t (P - T V)` over the timed segments, for each fixed blade (re-pitched in every segment) and for a variable-twist blade that takes each segment's own optimum. Empty cells: the blade cannot fly some segment.\n\n");
        }
        s.push_str(&to_markdown(e));
    }
    if let Some(t) = &t.takeoff {
        s.push_str("\n## Take-off\n\nEvery candidate blade through the take-off run, from brake release to the screen height at the engine's power (the propeller re-pitched at each speed, the constant-speed hub): the ground roll integrated in speed, `m dV/dt = T - D - mu (W - L)`, to the lift-off speed, then Raymer's transition arc and climb (docs/model.md §8f). The run's time and fuel count in each blade's mission.\n\n");
        s.push_str(&to_markdown(t));
    }
    s.push_str("\n## Fixed or variable twist: the lost energy at the design points\n\n");
    match (&study.verdict, verdict) {
        (Ok(v), Some(_)) => {
            let loss = LossUnit::of(study);
            let (unit, per) = (loss.prose(), loss.scale());
            let designed_on = match study.objective {
                MissionObjective::LostEnergy => "the lost energy `sum w t (P - T V)`",
                MissionObjective::Fuel => {
                    "the fuel `sum sfc t P` of the segments flown at a thrust (where the blades meet a power they burn the same fuel)"
                }
            };
            s.push_str(&format!(
                "The best single fixed-twist blade for the whole mission (one twist shape, re-pitched in every segment to meet \
                 its constraint, within the engine's power wherever it is flown; {designed_on} minimised by {}, started from the {} blade, \
                 {} iterations) loses {} {unit} at the segments' design points (each at one weight); the variable-twist blade that takes each segment's own optimum loses {} {unit}: \
                 variable twist saves {:.3}% of the lost energy, the paper's measure. The answer above is the saving as flown.\n\n",
                v.fixed.method,
                study.designs[v.start_blade].segment.name,
                v.fixed.iterations,
                format_number(v.best_fixed_loss / per),
                format_number(v.variable_twist_loss / per),
                v.saving_percent
            ));
            s.push_str(&super::text::verdict_table(study, v).markdown());
            s.push_str("\nEvery single-segment blade's loss and efficiency, and with fuel each blade's fuel per segment: `verdict.csv`. The twist plot at the top includes the best fixed blade.\n");
            if let Some(line) = &actuation {
                s.push_str(&format!("\n### What the ideal asks for\n\n{line} That is the authority a twist that may change by a limited amount at every station, about the best fixed blade, would need to reach the ideal (the collective centres each change between its extremes; the constant-speed hub gives the collective anyway). Per station: `actuation.csv`; the plot is at the top.\n"));
            }
        }
        (Err(e), _) => s.push_str(&format!("No verdict: {e}\n")),
        _ => {}
    }
    if let Some(e) = super::mechanisms::failure(study) {
        s.push_str(&format!("\n## Mechanisms\n\nNot designed: {e}\n"));
    }
    if let Some(m) = super::mechanisms::table(study, units) {
        s.push_str("\n## Mechanisms a designer could build\n\nEach mechanism of the mission file (`[[mechanism]]`) designed as the best fixed blade is: one base twist shared by every segment, and in each segment its own settings within the mechanism's authority (modal amplitudes, or a limited change at every station) and its own collective, which meets the segment's constraint; the mission's objective minimised at the design points, within the engine's power. Beside them the two bounds: the best fixed blade (no authority) and the ideal variable twist (any twist in every segment). Every row is then flown through the mission as the headline's blades are (its settings held in each segment, re-pitched at every step, within the engine's power), so that the best fixed and ideal rows are the headline's own figures: `saving` is against the best fixed blade, in the headline's measure (fuel with an sfc, else shaft energy; lost energy at the design points where the mission has no payoff); `of ideal` is the fraction of the ideal's saving a mechanism keeps; `break-even` is the mass that cancels a row's saving, the root of its full flights made heavier; `lost at design pts` is the paper's lost energy at the design points.\n\n");
        s.push_str(&m.markdown());
        s.push_str(&format!(
            "\n{}.\n",
            super::mechanisms::settings_note(study).trim()
        ));
        let left_out = super::mechanisms::failures_text(study);
        if !left_out.is_empty() {
            s.push_str(&format!("\n```\n{left_out}```\n"));
        }
        s.push_str("\nEvery setting per segment, with its pitch, thrust and power there: `mechanism_segments.csv`.\n");
    }
    if let Some(a) = &authority {
        s.push_str("\n### The saving kept against the authority\n\nEvery mechanism at each limit of `--authority`, each design started from the one at the limit before (inside the larger box), so that the saving kept never falls as the authority grows.\n\n");
        s.push_str(&a.markdown());
        s.push_str("\nThe curves are plotted at the top (`authority.svg`).\n");
    }
    s.push_str("\n## Files\n\n`designs`, `cross` (long form), `efficiency_matrix`, `power_hp_matrix`, `thrust_n_matrix`, `beta75_matrix`, `twist`, `verdict`");
    if energy.is_some() {
        s.push_str(", `energy`");
    }
    if t.references.is_some() {
        s.push_str(", `references`");
    }
    if t.mechanisms.is_some() {
        s.push_str(", `mechanisms`, `mechanism_segments`");
    }
    if t.authority.is_some() {
        s.push_str(", `authority` (and `authority.svg`)");
    }
    if t.actuation.is_some() {
        s.push_str(", `actuation` (and `actuation.svg`)");
    }
    s.push_str(
        " as CSV, Parquet and Markdown; `design_stations` (each optimum blade along the span at its design condition: blade angle, angle of attack, Mach and Reynolds numbers, Cl, Cd, loading); `twist.svg`, `lift.svg` (each optimum's Cl along the span), `efficiency_matrix.svg`, `beta75.svg`; `blades/`: every designed blade and the best fixed blade as propeller files that `analyze` reads, and each mechanism's blade as set and pitched for each segment (`MECHANISM-SEGMENT.toml`; a name cut to 80 characters, and numbered where two names give one file name); `maps/`: the off-design map of each of those blades (efficiency, CT and CP against J, a line per pitch it takes in the mission, propulsive points only, each segment's operating point marked) as tables and SVG.\n",
    );
    if let Some(maps) = &study.maps {
        for f in super::maps::failures(maps) {
            s.push_str(&format!("\nNot drawn: {f}.\n"));
        }
    }
    Ok(s)
}
