//! Tables, plots, JSON and the Markdown report of a mission study.

use super::output::OutputDir;
use super::plot::{self, Series};
use super::table::{float_column, format_number, frame, text_column, to_markdown, to_text};
use super::twist_points;
use crate::mission::flight::{CrossValues, SegmentDesign, lost_power};
use crate::mission::study::{Cd0Source, Study};
use crate::units::{HORSEPOWER, KNOT, POUND_FORCE};
use polars::frame::PivotColumnNaming;
use polars::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};

const KWH: f64 = 3.6e6;

/// Per-segment design summary: one row per segment.
pub fn designs_frame(study: &Study) -> crate::report::ReportResult<DataFrame> {
    let d = &study.designs;
    let f = |name: &str, g: &dyn Fn(&SegmentDesign) -> f64| float_column(name, d.iter().map(g));
    let opt = |name: &str, g: &dyn Fn(&crate::mission::FlightState) -> f64| {
        Column::new(
            name.into(),
            d.iter()
                .map(|s| s.flight.as_ref().map(g))
                .collect::<Vec<Option<f64>>>(),
        )
    };
    let j = |s: &SegmentDesign| s.model.advance_ratio();
    frame(vec![
        text_column("segment", d.iter().map(|s| s.segment.name.as_str())),
        text_column("kind", d.iter().map(|s| s.segment.kind.name())),
        text_column("design", d.iter().map(|s| s.objective.mode())),
        text_column("evaluate", d.iter().map(|s| s.segment.evaluate.name())),
        f("advance_ratio", &j),
        f("rpm", &|s| s.segment.rpm),
        f("altitude_m", &|s| s.segment.altitude),
        f("speed_kt", &|s| s.airspeed() / KNOT),
        f("multiplier", &|s| s.design.multiplier),
        f("ct", &|s| s.design.coefficients.ct),
        f("cp", &|s| s.design.coefficients.cp),
        f("efficiency", &|s| s.design.coefficients.efficiency(j(s))),
        f("beta75_deg", &|s| s.design.blade.beta_75.to_degrees()),
        f("total_twist_deg", &|s| {
            (s.design.blade.beta_hub - s.design.blade.beta_tip).to_degrees()
        }),
        f("thrust_n", &|s| s.dimensional(s.design.coefficients).0),
        f("thrust_lbf", &|s| {
            s.dimensional(s.design.coefficients).0 / POUND_FORCE
        }),
        f("power_kw", &|s| {
            s.dimensional(s.design.coefficients).1 / 1000.0
        }),
        f("power_hp", &|s| {
            s.dimensional(s.design.coefficients).1 / HORSEPOWER
        }),
        opt("cl", &|f| f.cl),
        opt("cd0", &|f| f.cd0),
        opt("cdi", &|f| f.cdi),
        opt("cd", &|f| f.cd),
    ])
}

/// The long cross-evaluation table: one row per (blade, segment).
pub fn cross_frame(study: &Study) -> crate::report::ReportResult<DataFrame> {
    let names: Vec<&str> = study
        .designs
        .iter()
        .map(|d| d.segment.name.as_str())
        .collect();
    let c = &study.cross;
    let own =
        |p: &crate::mission::study::CrossPoint| study.at(p.segment, p.segment).result.as_ref().ok();
    let val = |name: &str, g: &dyn Fn(&CrossValues) -> f64| {
        Column::new(
            name.into(),
            c.iter()
                .map(|p| p.result.as_ref().ok().map(g))
                .collect::<Vec<Option<f64>>>(),
        )
    };
    let diff = |name: &str, g: &dyn Fn(&CrossValues) -> f64| {
        Column::new(
            name.into(),
            c.iter()
                .map(|p| match (p.result.as_ref().ok(), own(p)) {
                    // A difference within the pitch solver's tolerance (1e-10 of the
                    // value) is the segment's constraint, met: print it as 0, not as noise.
                    (Some(v), Some(o)) => {
                        let d = g(v) - g(o);
                        Some(if d.abs() <= 1e-10 * g(o).abs() {
                            0.0
                        } else {
                            d
                        })
                    }
                    _ => None,
                })
                .collect::<Vec<Option<f64>>>(),
        )
    };
    frame(vec![
        text_column("blade", c.iter().map(|p| names[p.blade])),
        text_column("segment", c.iter().map(|p| names[p.segment])),
        text_column(
            "constraint",
            c.iter()
                .map(|p| study.designs[p.segment].segment.evaluate.name()),
        ),
        val("ct", &|v| v.coefficients.ct),
        val("cp", &|v| v.coefficients.cp),
        val("efficiency", &|v| v.efficiency),
        val("thrust_n", &|v| v.thrust),
        val("power_kw", &|v| v.power / 1000.0),
        val("power_hp", &|v| v.power / HORSEPOWER),
        val("beta75_deg", &|v| v.beta_75.to_degrees()),
        val("shift_deg", &|v| v.shift.to_degrees()),
        diff("d_efficiency", &|v| v.efficiency),
        diff("d_power_hp", &|v| v.power / HORSEPOWER),
        diff("d_thrust_n", &|v| v.thrust),
        text_column(
            "note",
            c.iter().map(|p| {
                p.result
                    .as_ref()
                    .err()
                    .map(ToString::to_string)
                    .unwrap_or_default()
            }),
        ),
    ])
}

/// The Fig. 7/8 matrix of `value`: rows = operating segment, columns = design blade,
/// pivoted from the long table with polars.
pub fn matrix(
    study: &Study,
    cross: &DataFrame,
    value: &str,
) -> crate::report::ReportResult<DataFrame> {
    let blades = frame(vec![text_column(
        "blade",
        study.designs.iter().map(|d| d.segment.name.as_str()),
    )])?;
    cross
        .clone()
        .lazy()
        .select([col("segment"), col("blade"), col(value)])
        .pivot(
            cols(["blade"]),
            std::sync::Arc::new(blades),
            cols(["segment"]),
            cols([value]),
            element().first(),
            true,
            "_".into(),
            PivotColumnNaming::Auto,
        )
        .collect()
        .map_err(|e| crate::report::ReportError::output("pivoting the cross-evaluation", e))
}

/// Mission energy per blade, with the variable-twist blade first.
pub fn energy_frame(study: &Study) -> crate::report::ReportResult<Option<DataFrame>> {
    if study.energy.is_empty() {
        return Ok(None);
    }
    let names: Vec<String> = study
        .energy
        .iter()
        .map(|e| match e.blade {
            None => "variable twist".to_string(),
            Some(b) => format!("fixed: {}", study.designs[b].segment.name),
        })
        .collect();
    let variable = &study.energy[0];
    let opt = |e: &crate::mission::study::Energy, v: f64| e.feasible.then_some(v);
    // Percent against the variable-twist blade; round-off below 1e-9 % shows as 0.
    let percent = |v: f64, reference: f64| {
        let p = 100.0 * (v / reference - 1.0);
        if p.abs() < 1e-9 { 0.0 } else { p }
    };
    Ok(Some(frame(vec![
        text_column("blade", &names),
        Column::new(
            "shaft_energy_kwh".into(),
            study
                .energy
                .iter()
                .map(|e| opt(e, e.shaft_energy / KWH))
                .collect::<Vec<_>>(),
        ),
        Column::new(
            "lost_energy_kwh".into(),
            study
                .energy
                .iter()
                .map(|e| opt(e, e.lost_energy / KWH))
                .collect::<Vec<_>>(),
        ),
        Column::new(
            "shaft_energy_vs_variable_percent".into(),
            study
                .energy
                .iter()
                .map(|e| opt(e, percent(e.shaft_energy, variable.shaft_energy)))
                .collect::<Vec<_>>(),
        ),
        Column::new(
            "lost_energy_vs_variable_percent".into(),
            study
                .energy
                .iter()
                .map(|e| opt(e, percent(e.lost_energy, variable.lost_energy)))
                .collect::<Vec<_>>(),
        ),
    ])?))
}

/// Whether the mission is timed (losses in kWh) or not (lost power in kW, one second
/// per segment).
fn loss_unit(study: &Study) -> (&'static str, f64) {
    if study.designs.iter().any(|d| d.segment.duration.is_some()) {
        ("kwh", KWH)
    } else {
        ("kw", 1000.0)
    }
}

/// The verdict table: per segment and for the mission, the loss and efficiency of the
/// variable-twist blade, the best fixed blade and every single-segment blade.
pub fn verdict_frame(study: &Study) -> crate::report::ReportResult<Option<DataFrame>> {
    let Ok(v) = &study.verdict else {
        return Ok(None);
    };
    let n = study.designs.len();
    let (unit, per) = loss_unit(study);
    let mut labels: Vec<String> = study
        .designs
        .iter()
        .map(|d| d.segment.name.clone())
        .collect();
    labels.push("mission".into());
    // (loss, useful) of a blade flown at each segment, and the mission totals.
    let rows = |flown: Vec<Option<&CrossValues>>| -> (Vec<Option<f64>>, Vec<Option<f64>>) {
        let mut loss = Vec::new();
        let mut eff = Vec::new();
        let (mut total_loss, mut total_power, mut ok) = (0.0, 0.0, true);
        for (k, f) in flown.into_iter().enumerate() {
            let d = &study.designs[k];
            match f {
                Some(c) => {
                    let l = v.factors[k] * lost_power(d, c);
                    loss.push(Some(l / per));
                    eff.push(Some(c.efficiency));
                    total_loss += l;
                    total_power += v.factors[k] * c.power;
                }
                None => {
                    loss.push(None);
                    eff.push(None);
                    ok = false;
                }
            }
        }
        loss.push(ok.then_some(total_loss / per));
        // Mission propulsive efficiency: useful energy over shaft energy.
        eff.push((ok && total_power != 0.0).then(|| 1.0 - total_loss / total_power));
        (loss, eff)
    };
    let mut columns = vec![text_column("scope", &labels)];
    let mut add = |name: &str, (loss, eff): (Vec<Option<f64>>, Vec<Option<f64>>)| {
        columns.push(Column::new(format!("{name}_loss_{unit}").into(), loss));
        columns.push(Column::new(format!("{name}_efficiency").into(), eff));
    };
    add(
        "variable_twist",
        rows(
            (0..n)
                .map(|k| study.at(k, k).result.as_ref().ok())
                .collect(),
        ),
    );
    add(
        "best_fixed",
        rows(v.fixed_at.iter().map(|r| r.as_ref().ok()).collect()),
    );
    for b in 0..n {
        let name = format!("blade_{}", study.designs[b].segment.name);
        add(
            &name,
            rows(
                (0..n)
                    .map(|k| study.at(b, k).result.as_ref().ok())
                    .collect(),
            ),
        );
    }
    Ok(Some(frame(columns)?))
}

/// Twist of every designed blade (station rows, one column per blade), for CSV.
fn twist_frame(study: &Study) -> crate::report::ReportResult<DataFrame> {
    let hub = study.designs[0].model.propeller.hub_ratio;
    let first = twist_points(&study.designs[0].design.blade, hub);
    let mut columns = vec![float_column("x", first.iter().map(|p| p.0))];
    for d in &study.designs {
        columns.push(float_column(
            &format!("twist_deg_{}", d.segment.name),
            twist_points(&d.design.blade, hub).into_iter().map(|p| p.1),
        ));
    }
    frame(columns)
}

/// Largest twist difference between two designed blades, and where: (blade a, blade b, deg, x).
pub fn largest_twist_difference(study: &Study) -> Option<(String, String, f64, f64)> {
    let hub = study.designs.first()?.model.propeller.hub_ratio;
    let mut best: Option<(String, String, f64, f64)> = None;
    for (i, a) in study.designs.iter().enumerate() {
        for b in &study.designs[i + 1..] {
            let (pa, pb) = (
                twist_points(&a.design.blade, hub),
                twist_points(&b.design.blade, hub),
            );
            for (p, q) in pa.iter().zip(&pb) {
                let diff = (p.1 - q.1).abs();
                if best.as_ref().is_none_or(|x| diff > x.2) {
                    best = Some((a.segment.name.clone(), b.segment.name.clone(), diff, p.0));
                }
            }
        }
    }
    best
}

fn values_grid(study: &Study, g: impl Fn(&CrossValues) -> f64) -> Vec<Vec<f64>> {
    let n = study.designs.len();
    (0..n)
        .map(|s| {
            (0..n)
                .map(|b| study.at(b, s).result.as_ref().map_or(f64::NAN, &g))
                .collect()
        })
        .collect()
}

/// Every table of a study, built once and shared by the printed summary, the files and
/// the report.
pub struct Tables {
    pub designs: DataFrame,
    pub cross: DataFrame,
    pub efficiency: DataFrame,
    pub power_hp: DataFrame,
    pub thrust_n: DataFrame,
    pub twist: DataFrame,
    pub energy: Option<DataFrame>,
    pub verdict: Option<DataFrame>,
}

impl Tables {
    pub fn build(study: &Study) -> crate::report::ReportResult<Self> {
        let cross = cross_frame(study)?;
        Ok(Self {
            designs: designs_frame(study)?,
            efficiency: matrix(study, &cross, "efficiency")?,
            power_hp: matrix(study, &cross, "power_hp")?,
            thrust_n: matrix(study, &cross, "thrust_n")?,
            twist: twist_frame(study)?,
            energy: energy_frame(study)?,
            verdict: verdict_frame(study)?,
            cross,
        })
    }
}

/// The text printed by `proptrade mission` (format table).
pub fn text_summary(study: &Study, tables: &Tables) -> crate::report::ReportResult<String> {
    let designs = &tables.designs;
    let mut s = format!("{}\n\n", study.name);
    if let Some((c, source)) = &study.cd0 {
        s.push_str(&format!(
            "CD0 = {} ({})\n\n",
            format_number(*c),
            describe_cd0(source)
        ));
    }
    s.push_str("Designs (one optimum blade per segment)\n");
    let pick = |names: &[&str]| -> crate::report::ReportResult<String> {
        let part = designs
            .select(names.iter().copied())
            .map_err(|e| crate::report::ReportError::output("table", e))?;
        Ok(to_text(&part))
    };
    s.push_str(&pick(&[
        "segment",
        "design",
        "evaluate",
        "advance_ratio",
        "rpm",
        "altitude_m",
        "multiplier",
        "ct",
        "cp",
        "efficiency",
        "beta75_deg",
        "thrust_n",
        "power_hp",
        "power_kw",
    ])?);
    if study.designs.iter().any(|d| d.flight.is_some()) {
        s.push_str("\nAircraft at each segment\n");
        s.push_str(&pick(&["segment", "speed_kt", "cl", "cd0", "cdi", "cd"])?);
    }
    s.push_str("\nEfficiency: rows = operating segment, columns = blade designed for\n");
    s.push_str(&to_text(&tables.efficiency));
    s.push_str("\nShaft power [hp]\n");
    s.push_str(&to_text(&tables.power_hp));
    if let Some(e) = &tables.energy {
        s.push_str("\nMission energy\n");
        s.push_str(&to_text(e));
    }
    s.push_str(&verdict_text(study, tables.verdict.as_ref()));
    let infeasible: Vec<String> = study
        .cross
        .iter()
        .filter_map(|p| {
            p.result.as_ref().err().map(|e| {
                format!(
                    "  blade {} at {}: {e}",
                    study.designs[p.blade].segment.name, study.designs[p.segment].segment.name
                )
            })
        })
        .collect();
    if !infeasible.is_empty() {
        s.push_str("\nPairs that no pitch can fly:\n");
        s.push_str(&infeasible.join("\n"));
        s.push('\n');
    }
    Ok(s)
}

/// The verdict in a few lines.
pub fn verdict_text(study: &Study, table: Option<&DataFrame>) -> String {
    let mut s = String::new();
    match &study.verdict {
        Ok(v) => {
            let (unit, per) = loss_unit(study);
            let unit = if unit == "kwh" {
                "kWh"
            } else {
                "kW (one second per segment)"
            };
            s.push_str(&format!(
                "\nVerdict: variable twist loses {} {unit}, the best fixed blade {} {unit}: variable twist saves {:.3}% of the lost energy\n",
                format_number(v.variable_twist_loss / per),
                format_number(v.best_fixed_loss / per),
                v.saving_percent
            ));
            if let Some(df) = table {
                s.push_str(&to_text(df));
            }
        }
        Err(e) => s.push_str(&format!("\nVerdict: none ({e})\n")),
    }
    s
}

fn describe_cd0(source: &Cd0Source) -> String {
    match source {
        Cd0Source::Given => "given in the mission file".into(),
        Cd0Source::Dash(name) => format!("derived from the thrust of segment '{name}'"),
    }
}

/// The JSON summary of `proptrade mission --format json`.
#[derive(Serialize)]
pub struct JsonSummary {
    pub name: String,
    pub cd0: Option<f64>,
    pub segments: Vec<JsonSegment>,
    pub cross: Vec<JsonCross>,
    pub energy: Vec<JsonEnergy>,
    pub verdict: Option<JsonVerdict>,
}

#[derive(Serialize)]
pub struct JsonVerdict {
    pub variable_twist_loss_j: f64,
    pub best_fixed_loss_j: f64,
    pub saving_percent: f64,
    pub start_blade: String,
    pub best_fixed_beta75_deg: f64,
    pub best_fixed_twist_deg: Vec<(f64, f64)>,
    pub blades: Vec<JsonBladeLoss>,
    pub segments: Vec<JsonVerdictSegment>,
}

#[derive(Serialize)]
pub struct JsonBladeLoss {
    pub blade: String,
    pub loss_j: Option<f64>,
}

#[derive(Serialize)]
pub struct JsonVerdictSegment {
    pub segment: String,
    pub variable_twist_efficiency: f64,
    pub best_fixed_efficiency: Option<f64>,
    pub best_fixed_power_hp: Option<f64>,
    pub best_fixed_beta75_deg: Option<f64>,
}

#[derive(Serialize)]
pub struct JsonSegment {
    pub name: String,
    pub kind: &'static str,
    pub design: &'static str,
    pub evaluate: &'static str,
    pub advance_ratio: f64,
    pub rpm: f64,
    pub altitude_m: f64,
    pub speed_kt: f64,
    pub ct: f64,
    pub cp: f64,
    pub efficiency: f64,
    pub multiplier: f64,
    pub beta75_deg: f64,
    pub total_twist_deg: f64,
    pub thrust_n: f64,
    pub power_hp: f64,
    pub power_kw: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cl: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cd0: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cdi: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cd: Option<f64>,
    pub duration_s: Option<f64>,
    /// `(x, beta(x) - beta(1))` [deg] from the hub to the tip.
    pub twist_deg: Vec<(f64, f64)>,
}

#[derive(Serialize)]
pub struct JsonCross {
    pub blade: String,
    pub segment: String,
    pub feasible: bool,
    pub ct: Option<f64>,
    pub cp: Option<f64>,
    pub efficiency: Option<f64>,
    pub thrust_n: Option<f64>,
    pub power_hp: Option<f64>,
    pub beta75_deg: Option<f64>,
    pub note: Option<String>,
}

#[derive(Serialize)]
pub struct JsonEnergy {
    pub blade: String,
    pub feasible: bool,
    pub shaft_energy_j: f64,
    pub lost_energy_j: f64,
}

/// Builds the JSON summary.
pub fn json_summary(study: &Study) -> JsonSummary {
    let names: Vec<String> = study
        .designs
        .iter()
        .map(|d| d.segment.name.clone())
        .collect();
    JsonSummary {
        name: study.name.clone(),
        cd0: study.cd0.as_ref().map(|c| c.0),
        segments: study
            .designs
            .iter()
            .map(|d| {
                let j = d.model.advance_ratio();
                let (thrust, power) = d.dimensional(d.design.coefficients);
                JsonSegment {
                    name: d.segment.name.clone(),
                    kind: d.segment.kind.name(),
                    design: d.objective.mode(),
                    evaluate: d.segment.evaluate.name(),
                    advance_ratio: j,
                    rpm: d.segment.rpm,
                    altitude_m: d.segment.altitude,
                    speed_kt: d.airspeed() / KNOT,
                    ct: d.design.coefficients.ct,
                    cp: d.design.coefficients.cp,
                    efficiency: d.design.coefficients.efficiency(j),
                    multiplier: d.design.multiplier,
                    beta75_deg: d.design.blade.beta_75.to_degrees(),
                    total_twist_deg: (d.design.blade.beta_hub - d.design.blade.beta_tip)
                        .to_degrees(),
                    thrust_n: thrust,
                    power_hp: power / HORSEPOWER,
                    power_kw: power / 1000.0,
                    cl: d.flight.map(|f| f.cl),
                    cd0: d.flight.map(|f| f.cd0),
                    cdi: d.flight.map(|f| f.cdi),
                    cd: d.flight.map(|f| f.cd),
                    duration_s: d.segment.duration,
                    twist_deg: twist_points(&d.design.blade, d.model.propeller.hub_ratio),
                }
            })
            .collect(),
        cross: study
            .cross
            .iter()
            .map(|p| {
                let v = p.result.as_ref().ok();
                JsonCross {
                    blade: names[p.blade].clone(),
                    segment: names[p.segment].clone(),
                    feasible: v.is_some(),
                    ct: v.map(|v| v.coefficients.ct),
                    cp: v.map(|v| v.coefficients.cp),
                    efficiency: v.map(|v| v.efficiency),
                    thrust_n: v.map(|v| v.thrust),
                    power_hp: v.map(|v| v.power / HORSEPOWER),
                    beta75_deg: v.map(|v| v.beta_75.to_degrees()),
                    note: p.result.as_ref().err().map(ToString::to_string),
                }
            })
            .collect(),
        energy: study
            .energy
            .iter()
            .map(|e| JsonEnergy {
                blade: e
                    .blade
                    .map_or("variable twist".to_string(), |b| names[b].clone()),
                feasible: e.feasible,
                shaft_energy_j: e.shaft_energy,
                lost_energy_j: e.lost_energy,
            })
            .collect(),
        verdict: study.verdict.as_ref().ok().map(|v| JsonVerdict {
            variable_twist_loss_j: v.variable_twist_loss,
            best_fixed_loss_j: v.best_fixed_loss,
            saving_percent: v.saving_percent,
            start_blade: names[v.start_blade].clone(),
            best_fixed_beta75_deg: v.fixed.blade.beta_75.to_degrees(),
            best_fixed_twist_deg: twist_points(
                &v.fixed.blade,
                study.designs[0].model.propeller.hub_ratio,
            ),
            blades: v
                .blade_losses
                .iter()
                .enumerate()
                .map(|(b, l)| JsonBladeLoss {
                    blade: names[b].clone(),
                    loss_j: *l,
                })
                .collect(),
            segments: study
                .designs
                .iter()
                .enumerate()
                .map(|(k, d)| {
                    let f = v.fixed_at[k].as_ref().ok();
                    JsonVerdictSegment {
                        segment: d.segment.name.clone(),
                        variable_twist_efficiency: d
                            .design
                            .coefficients
                            .efficiency(d.model.advance_ratio()),
                        best_fixed_efficiency: f.map(|f| f.efficiency),
                        best_fixed_power_hp: f.map(|f| f.power / HORSEPOWER),
                        best_fixed_beta75_deg: f.map(|f| f.beta_75.to_degrees()),
                    }
                })
                .collect(),
        }),
    }
}

/// Writes tables, plots and `report.md` for `study` into `out` (atomically).
pub fn write(study: &Study, tables: &Tables, out: &Path) -> crate::report::ReportResult<PathBuf> {
    let dir = OutputDir::create(out)?;
    let t = tables;
    for (stem, title, df) in [
        (
            "designs",
            "Designs: one optimum blade per segment",
            &t.designs,
        ),
        (
            "cross",
            "Cross-evaluation: every blade at every segment",
            &t.cross,
        ),
        (
            "efficiency_matrix",
            "Efficiency (rows: operating segment, columns: blade)",
            &t.efficiency,
        ),
        (
            "power_hp_matrix",
            "Shaft power [hp] (rows: operating segment, columns: blade)",
            &t.power_hp,
        ),
        (
            "thrust_n_matrix",
            "Thrust [N] (rows: operating segment, columns: blade)",
            &t.thrust_n,
        ),
        ("twist", "Twist distributions, tips at zero", &t.twist),
    ] {
        dir.write_table(stem, title, df)?;
    }
    if let Some(e) = &t.energy {
        dir.write_table("energy", "Mission energy", e)?;
    }

    let hub = study.designs[0].model.propeller.hub_ratio;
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
    if let (Some(v), Ok(fixed)) = (&t.verdict, &study.verdict) {
        dir.write_table("verdict", "Fixed against variable twist", v)?;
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
    dir.write(
        "efficiency_matrix.svg",
        &plot::heat_map(
            "Efficiency of each blade at each segment",
            "operating segment",
            "blade designed for",
            &names,
            &names,
            &values_grid(study, |v| v.efficiency),
            4,
        )?,
    )?;
    dir.write(
        "beta75.svg",
        &plot::heat_map(
            "Blade pitch beta_0.75 [deg] of each blade at each segment",
            "operating segment",
            "blade designed for",
            &names,
            &names,
            &values_grid(study, |v| v.beta_75.to_degrees()),
            2,
        )?,
    )?;
    dir.write("report.md", &markdown(study, t)?)?;
    dir.commit()
}

fn markdown(study: &Study, t: &Tables) -> crate::report::ReportResult<String> {
    let (designs, eff, power) = (&t.designs, &t.efficiency, &t.power_hp);
    let (energy, verdict) = (t.energy.as_ref(), t.verdict.as_ref());
    let o = study.designs[0].model.options;
    let p = &study.designs[0].model.propeller;
    let mut s = format!("# Mission study: {}\n\n", study.name);
    s.push_str(&format!(
        "Propeller and model: {}. Generated by `proptrade mission`; every number below comes from the model.\n\n",
        super::describe_setup(p, &o)
    ));
    if let Some((c, source)) = &study.cd0 {
        s.push_str(&format!(
            "Aircraft zero-lift drag: CD0 = {} ({}).\n\n",
            format_number(*c),
            describe_cd0(source)
        ));
    }
    s.push_str("## Designs\n\nOne blade per segment, optimised for the segment's own constraint (`design`); other blades are flown there under `evaluate`.\n\n");
    s.push_str(&to_markdown(designs));
    s.push_str("\n![twist](twist.svg)\n\n");
    if let Some((a, b, diff, x)) = largest_twist_difference(study) {
        s.push_str(&format!(
            "Largest twist difference between two designed blades: {:.2} deg, between the {a} and {b} blades at x = {:.3}.\n\n",
            diff, x
        ));
    }
    s.push_str("## Cross-evaluation\n\nEvery blade re-pitched (constant-speed propeller) to meet each segment's constraint. Rows: operating segment; columns: the segment the blade was designed for.\n\n### Efficiency\n\n");
    s.push_str(&to_markdown(eff));
    s.push_str("\n![efficiency](efficiency_matrix.svg)\n\n### Shaft power [hp]\n\n");
    s.push_str(&to_markdown(power));
    s.push_str("\n![pitch](beta75.svg)\n\n");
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
    if let Some(e) = energy {
        s.push_str("\n## Mission energy\n\nShaft energy `sum t P` and lost energy `sum t (P - T V)` over the timed segments, for each fixed blade (re-pitched in every segment) and for a variable-twist blade that takes each segment's own optimum.\n\n");
        s.push_str(&to_markdown(e));
    }
    s.push_str("\n## Fixed or variable twist?\n\n");
    match (&study.verdict, verdict) {
        (Ok(v), Some(table)) => {
            let (unit, per) = loss_unit(study);
            let unit = if unit == "kwh" {
                "kWh"
            } else {
                "kW, one second per segment"
            };
            s.push_str(&format!(
                "The best single fixed-twist blade for the whole mission (one twist shape, re-pitched in every segment to meet \
                 its constraint; L-BFGS on the lost energy `sum w t (P - T V)` with analytic gradients, started from the {} blade, \
                 {} iterations) loses {} {unit}; the variable-twist blade that takes each segment's own optimum loses {} {unit}. \
                 **Variable twist saves {:.3}% of the lost energy** against the best fixed blade.\n\n",
                study.designs[v.start_blade].segment.name,
                v.fixed.iterations,
                format_number(v.best_fixed_loss / per),
                format_number(v.variable_twist_loss / per),
                v.saving_percent
            ));
            s.push_str(&to_markdown(table));
            s.push_str("\nThe twist plot above includes the best fixed blade.\n");
        }
        (Err(e), _) => s.push_str(&format!("No verdict: {e}\n")),
        _ => {}
    }
    s.push_str("\n## Files\n\n`designs`, `cross` (long form), `efficiency_matrix`, `power_hp_matrix`, `thrust_n_matrix`, `twist`, `verdict`");
    if energy.is_some() {
        s.push_str(", `energy`");
    }
    s.push_str(
        " as CSV, Parquet and Markdown; `twist.svg`, `efficiency_matrix.svg`, `beta75.svg`.\n",
    );
    Ok(s)
}
