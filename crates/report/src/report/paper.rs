//! The paper-reproduction report: Markdown, tables and SVG plots in one directory.

use super::output::OutputDir;
use super::plot::{self, Series};
use super::table::{float_column, format_number, frame, opt_column, text_column, to_markdown};
use super::{ReportResult, twist_points};
use crate::paper::{self, ConditionResult, Reference};
use crate::propeller::Propeller;
use polars::prelude::DataFrame;
use std::path::{Path, PathBuf};

mod summary;
pub use summary::summary;

fn pct(ours: f64, theirs: f64) -> f64 {
    100.0 * (ours / theirs - 1.0)
}

/// Writes the report for `results` into `out` (atomically) and returns its path.
pub fn write(
    propeller: &Propeller,
    results: &[ConditionResult],
    reference: &Reference,
    out: &Path,
) -> ReportResult<PathBuf> {
    let dir = OutputDir::create(out)?;
    let (table3, worst3) = table3_frame(results, reference)?;
    dir.write_table(
        "table3_unconstrained",
        "Table 3: unconstrained optima",
        &table3,
    )?;
    let constrained = constrained_frame(results)?;
    dir.write_table(
        "constrained",
        "Maximum thrust at the Table 2 power coefficients",
        &constrained,
    )?;
    dir.write_table(
        "pitch_vs_multiplier",
        "Blade pitch against the Lagrange multiplier (Fig. 5)",
        &pitch_frame(results)?,
    )?;
    let lock = lock_frame(reference)?;
    dir.write_table(
        "lock_multiplier",
        "Table 1: Lock's multiplier converted by Eq. (36)",
        &lock,
    )?;
    write_plots(&dir, propeller, results)?;
    let report = markdown(
        propeller,
        results,
        reference,
        &table3,
        &constrained,
        &lock,
        worst3,
    );
    dir.write("paper.md", &report)?;
    dir.commit()
}

/// Table 3 beside the paper's, and the largest deviation from it [%].
pub(super) fn table3_frame(
    results: &[ConditionResult],
    reference: &Reference,
) -> ReportResult<(DataFrame, Option<f64>)> {
    let j = |r: &ConditionResult| r.condition.advance_ratio;
    let names: Vec<&str> = results.iter().map(|r| r.condition.name.as_str()).collect();
    // Table 3, side by side.
    let paper3 = |name: &str| reference.table3.iter().find(|t| t.0 == name);
    let table3 = frame(vec![
        text_column("condition", &names),
        float_column(
            "ct",
            results.iter().map(|r| r.unconstrained.coefficients.ct),
        ),
        opt_column(
            "ct_paper",
            results
                .iter()
                .map(|r| paper3(&r.condition.name).map(|t| t.1)),
        ),
        float_column(
            "cp",
            results.iter().map(|r| r.unconstrained.coefficients.cp),
        ),
        opt_column(
            "cp_paper",
            results
                .iter()
                .map(|r| paper3(&r.condition.name).map(|t| t.2)),
        ),
        float_column(
            "efficiency",
            results
                .iter()
                .map(|r| r.unconstrained.coefficients.efficiency(j(r))),
        ),
        opt_column(
            "efficiency_paper",
            results
                .iter()
                .map(|r| paper3(&r.condition.name).map(|t| t.3)),
        ),
        float_column(
            "multiplier",
            results.iter().map(|r| r.unconstrained.multiplier),
        ),
        float_column(
            "beta75_deg",
            results
                .iter()
                .map(|r| r.unconstrained.blade.beta_75.to_degrees()),
        ),
        float_column(
            "total_twist_deg",
            results.iter().map(|r| total_twist(&r.unconstrained)),
        ),
    ])?;
    let worst3 = results
        .iter()
        .filter_map(|r| {
            paper3(&r.condition.name).map(|t| {
                let c = r.unconstrained.coefficients;
                [pct(c.ct, t.1), pct(c.cp, t.2), pct(c.efficiency(j(r)), t.3)]
                    .into_iter()
                    .fold(0.0f64, |m, v| m.max(v.abs()))
            })
        })
        .reduce(f64::max);
    Ok((table3, worst3))
}

/// Maximum thrust at the Table 2 power coefficients.
fn constrained_frame(results: &[ConditionResult]) -> ReportResult<DataFrame> {
    let j = |r: &ConditionResult| r.condition.advance_ratio;
    let names: Vec<&str> = results.iter().map(|r| r.condition.name.as_str()).collect();
    frame(vec![
        text_column("condition", &names),
        float_column(
            "cp_target",
            results.iter().map(|r| r.condition.power_coefficient),
        ),
        float_column("ct", results.iter().map(|r| r.constrained.coefficients.ct)),
        float_column("cp", results.iter().map(|r| r.constrained.coefficients.cp)),
        float_column(
            "efficiency",
            results
                .iter()
                .map(|r| r.constrained.coefficients.efficiency(j(r))),
        ),
        float_column(
            "multiplier",
            results.iter().map(|r| r.constrained.multiplier),
        ),
        float_column(
            "beta75_deg",
            results
                .iter()
                .map(|r| r.constrained.blade.beta_75.to_degrees()),
        ),
        float_column(
            "total_twist_deg",
            results.iter().map(|r| total_twist(&r.constrained)),
        ),
        float_column(
            "twist_inboard_of_0.4_deg",
            results.iter().map(|r| inboard_twist(r, &r.constrained)),
        ),
    ])
}

/// The pitch against the multiplier (Fig. 5), one row per (condition, lambda).
fn pitch_frame(results: &[ConditionResult]) -> ReportResult<DataFrame> {
    let curve_rows: Vec<(&str, f64, f64)> = results
        .iter()
        .flat_map(|r| {
            r.pitch_curve
                .iter()
                .map(move |&(l, b)| (r.condition.name.as_str(), l, b.to_degrees()))
        })
        .collect();
    frame(vec![
        text_column("condition", curve_rows.iter().map(|r| r.0)),
        float_column("multiplier", curve_rows.iter().map(|r| r.1)),
        float_column("beta75_deg", curve_rows.iter().map(|r| r.2)),
    ])
}

/// Table 1's multipliers converted by Eq. (36).
fn lock_frame(reference: &Reference) -> ReportResult<DataFrame> {
    let lock = paper::lock_conversion(reference);
    frame(vec![
        float_column("v_mph", lock.iter().map(|r| r.0)),
        float_column("advance_ratio", lock.iter().map(|r| r.1)),
        float_column("lambda_lock", lock.iter().map(|r| r.2)),
        float_column("multiplier", lock.iter().map(|r| r.3)),
    ])
}

/// Figs. 3-6 as SVG.
fn write_plots(
    dir: &OutputDir,
    propeller: &Propeller,
    results: &[ConditionResult],
) -> ReportResult<()> {
    let hub = propeller.hub_ratio;
    let twist_series = |pick: fn(&ConditionResult) -> &crate::optimize::Design| -> Vec<Series> {
        results
            .iter()
            .map(|r| Series {
                name: r.condition.name.clone(),
                points: twist_points(&pick(r).blade, hub),
            })
            .collect()
    };
    dir.write(
        "fig3_twist_unconstrained.svg",
        &plot::line_chart(
            "Unconstrained optimum twist (Fig. 3), tips at zero",
            "x = r/R",
            "twist [deg]",
            &twist_series(|r| &r.unconstrained),
        )?,
    )?;
    dir.write(
        "fig6_twist_constrained.svg",
        &plot::line_chart(
            "Max thrust at the Table 2 power (Fig. 6), tips at zero",
            "x = r/R",
            "twist [deg]",
            &twist_series(|r| &r.constrained),
        )?,
    )?;
    let pitch_series: Vec<Series> = results
        .iter()
        .map(|r| Series {
            name: r.condition.name.clone(),
            points: r
                .pitch_curve
                .iter()
                .map(|&(l, b)| (l, b.to_degrees()))
                .collect(),
        })
        .collect();
    dir.write(
        "fig5_pitch_vs_multiplier.svg",
        &plot::line_chart(
            "Blade pitch against the Lagrange multiplier (Fig. 5)",
            "lambda",
            "beta_0.75 [deg]",
            &pitch_series,
        )?,
    )?;
    if let Some(first) = results.first() {
        let family: Vec<Series> = first
            .family
            .iter()
            .map(|d| Series {
                name: format!("lambda = {}", super::table::short_number(d.multiplier, 4)),
                points: twist_points(&d.blade, hub),
            })
            .collect();
        dir.write(
            "fig4_twist_family.svg",
            &plot::line_chart(
                &format!("Twist along the family, {} (Fig. 4)", first.condition.name),
                "x = r/R",
                "twist [deg]",
                &family,
            )?,
        )?;
    }

    Ok(())
}

fn total_twist(d: &crate::optimize::Design) -> f64 {
    d.blade.total_twist().to_degrees()
}

/// Twist between the hub and x = 0.4 (the paper's "inboard of 0.4R").
fn inboard_twist(r: &ConditionResult, d: &crate::optimize::Design) -> f64 {
    let points = twist_points(&d.blade, r.model.propeller.hub_ratio);
    let at = |x: f64| {
        let xs: Vec<f64> = points.iter().map(|p| p.0).collect();
        let ys: Vec<f64> = points.iter().map(|p| p.1).collect();
        crate::propeller::interpolate(&xs, &ys, x)
    };
    at(r.model.propeller.hub_ratio) - at(0.4)
}

fn markdown(
    propeller: &Propeller,
    results: &[ConditionResult],
    reference: &Reference,
    table3: &DataFrame,
    constrained: &DataFrame,
    lock: &DataFrame,
    worst3: Option<f64>,
) -> String {
    let options = results.first().map(|r| r.model.options).unwrap_or_default();
    let mut s = String::new();
    s.push_str("# Reproduction of Dorfling & Rokhsaz (2015), single-condition results\n\n");
    s.push_str(&format!(
        "Generated by `proptrade paper` for {}. Paper values are read from the project's reference data; every \
         other number is computed by proptrade.\n\n",
        super::describe_setup(propeller, &options)
    ));
    s.push_str(&blade_section(propeller));
    s.push_str(&table3_section(results, reference, table3, worst3));
    s.push_str("## Twist (Figs. 3 and 6)\n\n");
    s.push_str(
        "![Fig. 3](fig3_twist_unconstrained.svg)\n\n![Fig. 6](fig6_twist_constrained.svg)\n\n",
    );
    s.push_str(
        "The text: all blades have 40 to 45 deg of twist, large blade angles at the root; inboard of 0.4R the \
         constrained climb blade has about 17 deg of twist and cruise about 13 deg. proptrade's totals and \
         inboard twists are in the tables (columns `total_twist_deg`, `twist_inboard_of_0.4_deg`).\n\n",
    );
    s.push_str("## Constrained optima: maximum thrust at the Table 2 power coefficients\n\n");
    s.push_str(&to_markdown(constrained));
    s.push_str(
        "\nEach constrained optimum is less efficient than the unconstrained one at the same condition, as the \
         paper finds.\n\n",
    );
    s.push_str(&pitch_section(results));
    s.push_str("## Table 1 (Lock et al.): the multiplier conversion only\n\n");
    s.push_str(
        "Table 1 compares with Lock's blade, whose geometry we do not have, so its CQ and efficiency cannot be \
         reproduced. What carries over is Eq. (36), the conversion of Lock's multiplier to the paper's, \
         lambda = 1/(J + 2 pi lambda_L):\n\n",
    );
    s.push_str(&to_markdown(lock));
    s.push_str(
        "\n## Files\n\n`table3_unconstrained`, `constrained`, `pitch_vs_multiplier`, `lock_multiplier` as CSV, \
         Parquet and Markdown; the SVG figures above.\n",
    );
    s
}

/// Whether `propeller` carries the calibrated values of the bundled paper blade
/// (`missions/props/beech1900d.toml`: hub ratio 0.2, Cd_min 0.012 to 0.0065), for which
/// the report can say how they were chosen.
fn is_bundled_calibration(propeller: &Propeller) -> bool {
    let cd = &propeller.cd_min;
    propeller.hub_ratio == 0.2 && cd.first() == Some(&0.012) && cd.last() == Some(&0.0065)
}

/// What the paper leaves open about the blade, and what this propeller has.
fn blade_section(propeller: &Propeller) -> String {
    let mut s = String::new();
    s.push_str("## The blade: what the paper leaves open\n\n");
    let (first, last) = (propeller.x[0], propeller.x[propeller.x.len() - 1]);
    s.push_str(&format!(
        "The paper gives 4 blades, 110 in diameter, a constant 9 in chord, t/c falling linearly from 0.40 at \
         the root to 0.05 at the tip, symmetric sections with Cl_alpha = 6.3/rad (Table 2, Fig. 2). It does not \
         state the hub radius, and Fig. 2's Cd_min curve is not tabulated (its axis runs 0 to 0.027). This blade \
         has **hub_ratio = {}** and **Cd_min from {} at x = {} to {} at x = {}** (linear in x), as its \
         propeller file gives them.",
        propeller.hub_ratio,
        format_number(propeller.cd_min[0]),
        first,
        format_number(propeller.cd_min[propeller.cd_min.len() - 1]),
        last
    ));
    if is_bundled_calibration(propeller) {
        s.push_str(
            " These are the values of the bundled blade, which were *fitted*: Cd_min sets the level of the \
             efficiency and of CT and CP at the optimum. A grid over the hub and tip values of Cd_min \
             (0.012-0.018 and 0.004-0.007) and hub ratios 0.15 and 0.2 was searched for the smallest worst-case \
             deviation from Table 3 of this blade and from the dash CD0 of Table 5 (the same blade scaled to \
             91 in, `missions/tbm850-loiter-dash.toml`). Table 3 is therefore a calibration, not an independent \
             check; the independent checks of the optimiser are the brute-force, KKT and Betz tests of the test \
             suite.",
        );
    }
    s.push_str("\n\n");
    s
}

/// Table 3 beside the paper's, with the deviations.
fn table3_section(
    results: &[ConditionResult],
    reference: &Reference,
    table3: &DataFrame,
    worst3: Option<f64>,
) -> String {
    let mut s = String::new();
    s.push_str("## Table 3: unconstrained optima at the Table 2 conditions\n\n");
    s.push_str(&to_markdown(table3));
    match worst3 {
        Some(w) => s.push_str(&format!(
            "\nLargest deviation from Table 3 over CT, CP and efficiency: **{w:.2}%** (aim: within 2%).\n\n"
        )),
        None => s.push_str(
            "\nNone of these conditions is in Table 3, so there is nothing to compare with.\n\n",
        ),
    }
    for r in results {
        if let Some(t) = reference.table3.iter().find(|t| t.0 == r.condition.name) {
            let c = r.unconstrained.coefficients;
            s.push_str(&format!(
                "- {}: CT {:+.2}%, CP {:+.2}%, efficiency {:+.2}%; lambda = CT/CP = {}\n",
                r.condition.name,
                pct(c.ct, t.1),
                pct(c.cp, t.2),
                pct(c.efficiency(r.condition.advance_ratio), t.3),
                format_number(r.unconstrained.multiplier)
            ));
        }
    }
    if results
        .iter()
        .all(|r| r.unconstrained.coefficients.cp < r.condition.power_coefficient)
    {
        s.push_str(
            "\nAs the paper notes, the unconstrained optima absorb less power than the Table 2 conditions \
             require (compare CP with `cp_target` below).\n\n",
        );
    } else {
        s.push('\n');
    }
    s
}

/// The pitch against the multiplier (Figs. 4 and 5).
fn pitch_section(results: &[ConditionResult]) -> String {
    let mut s = String::new();
    s.push_str("## The multiplier sets the pitch (Figs. 4 and 5)\n\n");
    s.push_str("![Fig. 5](fig5_pitch_vs_multiplier.svg)\n\n![Fig. 4](fig4_twist_family.svg)\n\n");
    for r in results {
        if let (Some(first), Some(last)) = (r.pitch_curve.first(), r.pitch_curve.last()) {
            s.push_str(&format!(
                "- {}: beta_0.75 = {:.1} deg at lambda = {} down to {:.1} deg at lambda = {}\n",
                r.condition.name,
                first.1.to_degrees(),
                format_number(first.0),
                last.1.to_degrees(),
                format_number(last.0)
            ));
        }
    }
    let monotonic = results
        .iter()
        .all(|r| r.pitch_curve.windows(2).all(|w| w[1].1 <= w[0].1));
    s.push_str(&format!(
        "\nThe paper's text puts beta_0.75 at about 45 deg near lambda = 0 and about 5 deg at lambda = 2, \
         falling monotonically, and says the multiplier changes the twist itself only slightly. Here the pitch \
         falls {} with lambda over the members that every station can be optimised for (listed above, and in \
         the table `pitch_vs_multiplier`); Fig. 4 shows the twist shapes.\n\n",
        if monotonic { "monotonically" } else { "but not monotonically" }
    ));
    s
}
