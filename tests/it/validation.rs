//! docs/validation.md: proptrade against XROTOR 7.55's free wake and against wind-tunnel
//! measurements of two APC propellers, both wake models side by side, with plots. The test
//! regenerates the page and fails when the committed one is stale; `scripts/validation.sh`
//! (`VALIDATION_WRITE=1`) writes it and its plots.

use crate::common::{curve_at, least_drag, read_csv, root};
use crate::displaced::{BANDS, apc_propeller, band_of, free_wake_points};
use proptrade::aero::strip::{Condition, ModelOptions, StripModel, Wake};
use proptrade::propeller::{ParametricSection, Propeller, TableCurve, TableData};
use proptrade::report::plot::{Legend, Mark, Series, line_chart_marked};

/// The measured sets: propeller, diameter [in], rpm, performance file.
const SETS: [(&str, f64, f64, &str); 3] = [
    // Measured at 5000 rpm: the file's name says 5400 (the data's README: its rows are
    // UIUC's apce_10x5_kt0821_5000.txt; the name followed a tutorial that ran at 5400).
    (
        "apce_10x5",
        10.0,
        5000.0,
        "apce_10x5_rpm5400_performance.csv",
    ),
    ("apce_9x6", 9.0, 4003.0, "apce_9x6_rpm4003_performance.csv"),
    ("apce_9x6", 9.0, 6038.0, "apce_9x6_rpm6038_performance.csv"),
];
/// Lower ends of the advance-ratio bands of the measured comparison.
const J_BANDS: [f64; 3] = [0.0, 0.3, 0.5];

/// One measured point and the predictions `(CT, CP, efficiency)` of both wakes, with the
/// NACA 4412 tables and with the parametric section fitted to them (`fitted_*`).
struct Measured {
    set: usize,
    j: f64,
    measured: (f64, f64, f64),
    light: (f64, f64, f64),
    displaced: (f64, f64, f64),
    fitted_light: (f64, f64, f64),
    fitted_displaced: (f64, f64, f64),
}

/// XROTOR's parametric section (`docs/model.md` §4b) fitted to the NACA 4412 polars, as
/// the data's XROTOR comparison used one fitted at Re 5e4: from the Re 5e4 file, the lift
/// slope and zero-lift angle by least squares over -2 to 6 deg, `CLMAX` and `CLMIN` its
/// extremes, `CDMIN` and `CLDMIN` its least-drag row, `DCDCL2` by least squares of
/// `Cd - CDMIN = DCDCL2 (Cl - CLDMIN)^2` over its rows; the Reynolds exponent of the drag
/// by least squares of `ln CDMIN` against `ln Re` over the four files; the stall slope and
/// width and `MCRIT` XROTOR's defaults (those of `ParametricSection::default`).
fn naca4412_fit(table: &TableData) -> ParametricSection {
    let least = |c: &TableCurve| {
        let i = least_drag(c, 0..=c.cd.len() - 1);
        (c.cd[i], c.cl[i])
    };
    let c = curve_at(table, 5e4);
    let linear: Vec<(f64, f64)> = c
        .alpha
        .iter()
        .zip(&c.cl)
        .filter(|(a, _)| (-2f64.to_radians()..=6f64.to_radians()).contains(*a))
        .map(|(&a, &l)| (a, l))
        .collect();
    let n = linear.len() as f64;
    let (sa, sl) = linear
        .iter()
        .fold((0.0, 0.0), |(x, y), (a, l)| (x + a, y + l));
    let (ma, ml) = (sa / n, sl / n);
    let slope = linear.iter().map(|(a, l)| (a - ma) * (l - ml)).sum::<f64>()
        / linear.iter().map(|(a, _)| (a - ma) * (a - ma)).sum::<f64>();
    let (cd_min, cl_at_min_drag) = least(c);
    let (num, den) = c.cl.iter().zip(&c.cd).fold((0.0, 0.0), |(p, q), (l, d)| {
        let x = (l - cl_at_min_drag) * (l - cl_at_min_drag);
        (p + (d - cd_min) * x, q + x * x)
    });
    let logs: Vec<(f64, f64)> = (0..table.reynolds.len())
        .map(|i| (table.reynolds[i].ln(), least(&table.curves[i]).0.ln()))
        .collect();
    let m = logs.len() as f64;
    let (mx, my) = (
        logs.iter().map(|p| p.0).sum::<f64>() / m,
        logs.iter().map(|p| p.1).sum::<f64>() / m,
    );
    let exponent = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / logs.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum::<f64>();
    ParametricSection {
        zero_lift_angle: ma - ml / slope,
        lift_slope: slope,
        cl_max: c.cl.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        cl_min: c.cl.iter().copied().fold(f64::INFINITY, f64::min),
        cd_min,
        cl_at_min_drag,
        drag_curvature: num / den,
        reynolds_ref: 5e4,
        reynolds_exponent: exponent,
        ..ParametricSection::default()
    }
}

fn measured_points() -> Vec<Measured> {
    let dir = root().join("data/experiments");
    let mut out = Vec::new();
    for (k, (name, d, rpm, file)) in SETS.iter().enumerate() {
        let p = apc_propeller(name, *d);
        let fitted = Propeller {
            table: None,
            parametric: Some(naca4412_fit(p.table.as_ref().unwrap())),
            ..p.clone()
        };
        let (_, rows) = read_csv(&dir.join(file));
        for r in &rows {
            let v: Vec<f64> = r.iter().map(|x| x.parse().unwrap()).collect();
            let (j, ct, cp) = (v[0], v[1], v[2]);
            let cond = Condition::new(j, *rpm, 0.0).unwrap();
            let predict = |p: &Propeller, wake: Wake| {
                let o = ModelOptions {
                    wake,
                    ..ModelOptions::default()
                };
                let m = StripModel::new(p, &cond, &o).unwrap();
                let b = m.table_blade().unwrap();
                let s = m.settled_for(&b.beta, 0.0).unwrap();
                let c = s.coefficients(&b.beta, 0.0);
                (c.ct, c.cp, c.efficiency(j))
            };
            out.push(Measured {
                set: k,
                j,
                measured: (ct, cp, j * ct / cp),
                light: predict(&p, Wake::Light),
                displaced: predict(&p, Wake::Displaced),
                fitted_light: predict(&fitted, Wake::Light),
                fitted_displaced: predict(&fitted, Wake::Displaced),
            });
        }
    }
    out
}

/// Mean and worst of `values` (absolute), as "mean / worst" with `digits` decimals.
fn mean_worst(values: &[f64], digits: usize) -> String {
    if values.is_empty() {
        return "-".into();
    }
    let mean = values.iter().map(|v| v.abs()).sum::<f64>() / values.len() as f64;
    let worst = values.iter().map(|v| v.abs()).fold(0.0, f64::max);
    format!("{mean:.digits$} / {worst:.digits$}")
}

/// The page and its plots `(file name, SVG)`.
fn generate() -> (String, Vec<(String, String)>, Vec<Measured>) {
    let mut md = String::from(
        "# Validation\n\nGenerated by `scripts/validation.sh` (the test `validation::validation_page_is_fresh` fails when this page is stale); every number below is computed by proptrade from the data in `data/`. The model is described in `docs/model.md` (the wake: §4d).\n\n",
    );
    // XROTOR free wake.
    let (points, beyond) = free_wake_points();
    md.push_str(&format!(
        "## Against XROTOR 7.55's free wake\n\nXROTOR's OPER in its ordinary free (self-deforming) wake on its own minimum-induced-loss blades (B 2 and 4, parametric sections of aero sets 1 and 2, 1730 and 2520 rpm, J 0.2-1.6, pitch -4 to +4 deg; `data/xrotor/freewake_runs.csv`): {} propulsive points with CT > 0.01, stall included ({beyond} more at +8 deg are left out: their root blade angle is past 90 deg). Relative errors of proptrade against XROTOR, mean of the absolute values / worst, by loading band `CT/J^2 = T/(rho V^2 D^2)`:\n\n| CT/J^2 | points | CT, light | CT, displaced | CP, light | CP, displaced |\n|---|---|---|---|---|---|\n",
        points.len()
    ));
    for (k, lo) in BANDS.iter().enumerate() {
        let here: Vec<_> = points.iter().filter(|p| band_of(p.loading) == k).collect();
        if here.is_empty() {
            continue;
        }
        let band = match BANDS.get(k + 1) {
            Some(hi) => format!("{lo}-{hi}"),
            None => format!("> {lo}"),
        };
        let pct = |f: &dyn Fn(&crate::displaced::FreeWakePoint) -> f64| {
            let v: Vec<f64> = here.iter().map(|p| 100.0 * f(p)).collect();
            format!("{}%", mean_worst(&v, 2).replace(" / ", "% / "))
        };
        md.push_str(&format!(
            "| {band} | {} | {} | {} | {} | {} |\n",
            here.len(),
            pct(&|p| p.light.0),
            pct(&|p| p.displaced.0),
            pct(&|p| p.light.1),
            pct(&|p| p.displaced.1),
        ));
    }
    let lw: Vec<f64> = points.iter().map(|p| 100.0 * p.wake_advance).collect();
    md.push_str(&format!(
        "\nThe displaced wake's advance ratio against XROTOR's converged one: {}% (mean / worst). XROTOR's free-wake designs: `tests/it/displaced.rs` (within 0.15% in CP).\n\n",
        mean_worst(&lw, 2).replace(" / ", "% / ")
    ));
    // Measured propellers.
    let measured = measured_points();
    md.push_str("## Against wind-tunnel measurements\n\nTwo-bladed APC thin-electric propellers measured by Brandt and Selig (UIUC Propeller Data Site; `data/experiments/`), each analysed at its own pitch with NACA 4412 sections from XFOIL polars (Ncrit 5, Re 3e4 to 2e5, the files in `data/experiments/`; Kaplan's compressibility, Goldstein's tip loss, 40 stations). Absolute errors, mean / worst, by advance-ratio band:\n\n| J | points | CT, light | CT, displaced | CP, light | CP, displaced | efficiency, light | efficiency, displaced |\n|---|---|---|---|---|---|---|---|\n");
    type Pick = fn(&Measured) -> ((f64, f64, f64), (f64, f64, f64));
    let rows = |md: &mut String, pick: Pick| {
        for (k, lo) in J_BANDS.iter().enumerate() {
            let hi = J_BANDS.get(k + 1).copied().unwrap_or(f64::INFINITY);
            let here: Vec<&Measured> = measured.iter().filter(|m| m.j >= *lo && m.j < hi).collect();
            let band = if hi.is_finite() {
                format!("{lo}-{hi}")
            } else {
                format!(">= {lo}")
            };
            let col = |f: &dyn Fn(&Measured) -> f64| {
                mean_worst(&here.iter().map(|m| f(m)).collect::<Vec<_>>(), 4)
            };
            // Efficiency only where the propeller is measured propulsive.
            let eta = |f: &dyn Fn(&Measured) -> f64| {
                let v: Vec<f64> = here
                    .iter()
                    .filter(|m| m.measured.0 > 0.0)
                    .map(|m| f(m))
                    .collect();
                mean_worst(&v, 3)
            };
            md.push_str(&format!(
                "| {band} | {} | {} | {} | {} | {} | {} | {} |\n",
                here.len(),
                col(&|m| pick(m).0.0 - m.measured.0),
                col(&|m| pick(m).1.0 - m.measured.0),
                col(&|m| pick(m).0.1 - m.measured.1),
                col(&|m| pick(m).1.1 - m.measured.1),
                eta(&|m| pick(m).0.2 - m.measured.2),
                eta(&|m| pick(m).1.2 - m.measured.2),
            ));
        }
    };
    rows(&mut md, |m| (m.light, m.displaced));
    let fit = naca4412_fit(apc_propeller("apce_9x6", 9.0).table.as_ref().unwrap());
    md.push_str(&format!(
        "\nWith XROTOR's parametric section (`docs/model.md` §4b) fitted to the Re 5e4 polar instead of the tables (least squares; `tests/it/validation.rs`): lift slope {:.3} per rad, zero-lift angle {:.2} deg, CLMAX {:.3}, CLMIN {:.3}, CDMIN {:.4} at CL {:.3}, DCDCL2 {:.4}, drag Reynolds exponent {:.3} about Re 5e4 (from the four files' least drag), stall slope, width and MCRIT XROTOR's defaults:\n\n| J | points | CT, light | CT, displaced | CP, light | CP, displaced | efficiency, light | efficiency, displaced |\n|---|---|---|---|---|---|---|---|\n",
        fit.lift_slope,
        fit.zero_lift_angle.to_degrees(),
        fit.cl_max,
        fit.cl_min,
        fit.cd_min,
        fit.cl_at_min_drag,
        fit.drag_curvature,
        fit.reynolds_exponent,
    ));
    rows(&mut md, |m| (m.fitted_light, m.fitted_displaced));
    let fitted_ct = |low: bool| {
        let v: Vec<f64> = measured
            .iter()
            .filter(|m| !low || m.j < 0.3)
            .map(|m| (m.fitted_displaced.0 - m.measured.0).abs())
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    md.push_str(&format!(
        "\nFor scale (from the data's README): XROTOR 7.55 in its free wake, with a parametric section fitted to the NACA 4412 polar at Re 5e4, predicts these and three more such propellers with a mean absolute CT error of about 0.0065 at J < 0.3, 0.0071 overall; proptrade's displaced wake with the fit above: {:.4} at J < 0.3, {:.4} overall (on these three sets only).\n\n",
        fitted_ct(true),
        fitted_ct(false)
    ));
    md.push_str(&near_static_section());
    md.push_str("Where they depart: below J = 0.3 (`CT/J^2` above 1) the light wake's undisplaced helix under-predicts thrust several times more than the displaced wake does; from J = 0.3 up both over-predict CT, the displaced wake a little more. That part is not explained here: the sections work at Re 3e4 to 6e4, below most of the polar files' range near the hub, where laminar separation makes a polar uncertain, and the blade angles are the site's nominal ones.\n\n");
    // Plots.
    let mut plots = Vec::new();
    for (k, (name, _, rpm, _)) in SETS.iter().enumerate() {
        let here: Vec<&Measured> = measured.iter().filter(|m| m.set == k).collect();
        for (q, label, pick) in [
            (
                "ct",
                "CT",
                (|v: (f64, f64, f64)| v.0) as fn((f64, f64, f64)) -> f64,
            ),
            ("cp", "CP", |v: (f64, f64, f64)| v.1),
            ("efficiency", "efficiency", |v: (f64, f64, f64)| v.2),
        ] {
            let keep = |m: &&&Measured| q != "efficiency" || m.measured.0 > 0.0;
            let series = vec![
                Series {
                    name: "light wake".into(),
                    points: here
                        .iter()
                        .filter(keep)
                        .map(|m| (m.j, pick(m.light)))
                        .collect(),
                },
                Series {
                    name: "displaced wake".into(),
                    points: here
                        .iter()
                        .filter(keep)
                        .map(|m| (m.j, pick(m.displaced)))
                        .collect(),
                },
            ];
            let marks: Vec<Mark> = here
                .iter()
                .filter(keep)
                .map(|m| Mark {
                    label: String::new(),
                    x: m.j,
                    y: pick(m.measured),
                })
                .collect();
            let title = format!("{name} at {rpm} rpm: {label} (dots: measured, UIUC)");
            let svg =
                line_chart_marked(&title, "J = V/(n D)", label, &series, &marks, Legend::Above)
                    .unwrap();
            let file = format!("{name}_{rpm}_{q}.svg");
            md.push_str(&format!("![{title}](validation/{file})\n"));
            plots.push((file, svg));
        }
        md.push('\n');
    }
    md.push_str(&takeoff_section());
    md.push_str(&chord_design_section(&mut plots));
    (md, plots, measured)
}

/// The near-static and static sections of the page (issue 36): XROTOR's free wake at J
/// 0.02-0.3 and proptrade at J = 0 against its J = 0.02, and the UIUC static tests.
fn near_static_section() -> String {
    let runs = crate::static_thrust::low_j_comparison();
    let mut md = String::from(
        "## Near static and static

XROTOR 7.55's free wake at J 0.02-0.3 on the same blades (`data/xrotor/lowj_runs.csv`: B 2 and 4, aero sets 1 and 2, pitch offsets -16 to +4 deg, up to 10 of 30 stations stalled; XROTOR needs V > 0), proptrade's displaced wake at 80 stations; relative errors, mean of the absolute values / worst (the light wake is refused below J = 0.0628):

| J | runs | CT | CP |
|---|---|---|---|
"
    );
    let mut js: Vec<f64> = runs.iter().map(|r| r.0).collect();
    js.sort_by(f64::total_cmp);
    js.dedup();
    for j in js {
        let here: Vec<_> = runs.iter().filter(|r| r.0 == j).collect();
        let pct = |f: &dyn Fn(&(f64, f64, f64)) -> f64| {
            let v: Vec<f64> = here.iter().map(|r| 100.0 * f(r)).collect();
            format!("{}%", mean_worst(&v, 2).replace(" / ", "% / "))
        };
        md.push_str(&format!(
            "| {j} | {} | {} | {} |\n",
            here.len(),
            pct(&|r| r.1),
            pct(&|r| r.2)
        ));
    }
    let statics = crate::static_thrust::static_against_j_0_02();
    let pct = |f: &dyn Fn(&(f64, f64)) -> f64| {
        let v: Vec<f64> = statics.iter().map(|r| 100.0 * f(r)).collect();
        format!("{}%", mean_worst(&v, 2).replace(" / ", "% / "))
    };
    md.push_str(&format!(
        "\nAt zero speed (J = 0), against XROTOR at J = 0.02, its lowest converged advance ratio (its CT and CP change by under 3% from J 0.05 to 0.02): CT {}, CP {} over the {} blades, section sets and pitches.\n\n",
        pct(&|r| r.0),
        pct(&|r| r.1),
        statics.len()
    ));
    let points = crate::static_thrust::static_points();
    md.push_str("Measured static tests (UIUC, zero forward speed, 16 rpm each; `data/experiments/apce_*_static.csv`), the displaced wake with the NACA 4412 tables; absolute errors, mean / worst, and the figure of merit `FM = CT^1.5/(sqrt(pi/2) CP)`:\n\n| propeller | points | CT | CP | FM measured | FM proptrade |\n|---|---|---|---|---|---|\n");
    fn fm(ct: f64, cp: f64) -> f64 {
        proptrade::aero::strip::Coefficients { ct, cp }
            .figure_of_merit()
            .unwrap_or(f64::NAN)
    }
    for name in ["apce_9x6", "apce_10x5"] {
        let here: Vec<_> = points.iter().filter(|p| p.name == name).collect();
        type Of = dyn Fn(&crate::static_thrust::StaticPoint) -> f64;
        let col = |f: &Of| mean_worst(&here.iter().map(|p| f(p)).collect::<Vec<_>>(), 4);
        let mean_fm = |f: &Of| here.iter().map(|p| f(p)).sum::<f64>() / here.len() as f64;
        md.push_str(&format!(
            "| {name} | {} | {} | {} | {:.3} | {:.3} |\n",
            here.len(),
            col(&|p| p.predicted.0 - p.measured.0),
            col(&|p| p.predicted.1 - p.measured.1),
            mean_fm(&|p| fm(p.measured.0, p.measured.1)),
            mean_fm(&|p| fm(p.predicted.0, p.predicted.1)),
        ));
    }
    let nine: Vec<_> = points.iter().filter(|p| p.name == "apce_9x6").collect();
    let error_at = |p: &crate::static_thrust::StaticPoint| {
        format!("{:+.4} at {} rpm", p.predicted.0 - p.measured.0, p.rpm)
    };
    md.push_str(&format!(
        "\nFor scale (the data's README): XROTOR at J = 0.01 over-predicts these two propellers' static CT by 0.0090 on average and CP by 0.0018. proptrade's CT error grows with rpm on the 9x6 ({}, {}), where the measured CT levels off: the sections work at Reynolds numbers of a few 1e4 to 1e5, where the XFOIL polars (free transition, Ncrit 5) are least certain.\n\n",
        error_at(nine[0]),
        error_at(nine[nine.len() - 1])
    ));
    md
}

/// The chord design's section (issue 43): `design` against XROTOR 7.55's DESI designs, by
/// section, wake and blade count, and the chord and blade angle of two of them plotted.
fn chord_design_section(plots: &mut Vec<(String, String)>) -> String {
    use crate::chord_design::{design_like, differences, xrotor_designs};
    let designs = xrotor_designs();
    let mut md = String::from(
        "\n## Chord design against XROTOR 7.55\n\n`proptrade design` (docs/model.md §6c) at the inputs of XROTOR's DESI designs at a prescribed lift coefficient (`data/xrotor/chord_designs.json`: the TBM 850 and Beech 1900D propellers, hub 0.2, at climb, cruise, dash and take-off, for a power or a thrust, CL 0.5, 0.7 or 0.8 to 0.4), proptrade's light wake against XROTOR's rigid wake and its displaced wake against XROTOR's free wake. Worst differences from x = 0.4 to 0.95 (chord relative; efficiency against XROTOR's blade-element efficiency, in points), and the designs proptrade refuses (a transonic tip its optimum unloads):\n\n| section | loading | wake | B | designs | chord | blade angle [deg] | efficiency [points] | refused |\n|---|---|---|---|---|---|---|---|---|\n",
    );
    use crate::chord_design::design_with;
    use proptrade::optimize::chord::Loading;
    for (polar, loading) in [
        ("inviscid", Loading::Viscous),
        ("aero1", Loading::Viscous),
        ("aero1", Loading::Inviscid),
    ] {
        for (wake, formulation) in [("light", "pot_rigid"), ("displaced", "pot_free")] {
            for b in [2, 4] {
                let (mut n, mut refused) = (0, 0);
                let (mut chord, mut beta, mut eta) = (0.0f64, 0.0f64, 0.0f64);
                for e in designs.iter().filter(|e| {
                    e["polar"] == polar && e["formulation"] == formulation && e["B"] == b
                }) {
                    match design_with(e, loading) {
                        Ok(d) => {
                            let (c, a, h) = differences(e, &d, 0.95);
                            chord = chord.max(c);
                            beta = beta.max(a);
                            eta = if h.abs() > eta.abs() { h } else { eta };
                            n += 1;
                        }
                        Err(_) => refused += 1,
                    }
                }
                md.push_str(&format!(
                    "| {} | {} | {wake} | {b} | {n} | {:.1}% | {beta:.2} | {eta:+.2} | {refused} |\n",
                    if polar == "aero1" {
                        "aero set 1"
                    } else {
                        "inviscid"
                    },
                    if loading == Loading::Inviscid {
                        "inviscid (XROTOR's)"
                    } else {
                        "viscous"
                    },
                    100.0 * chord
                ));
            }
        }
    }
    md.push_str("\nThe inviscid designs are the same minimum-induced-loss blade; B = 2 departs more because XROTOR carries the circulation to a finite hub (its B = 2 blades read 2-3% lower in CP inboard of x = 0.4 when proptrade analyses them): at the same power it loads the blade less inboard and more outboard. With aero set 1 proptrade's optimum (viscous loading, the default) weighs each station's drag, XROTOR's keeps the inviscid loading: proptrade's blade is wider at mid-span and narrower at the tip; with XROTOR's formulation (`--loading inviscid`) the two agree as the inviscid designs do. Beyond x = 0.95 (not in the table) the tips part as the chord goes to zero.\n\n");
    for id in [
        "tbm850_climb_B4_cl0.5_pot_free_inviscid",
        "tbm850_climb_B4_cl0.5_pot_free_aero1",
    ] {
        let e = designs.iter().find(|e| e["id"] == id).unwrap();
        let d = design_like(e).unwrap();
        let st = &e["stations"];
        let xs: Vec<f64> = st["r_R"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let last = d.model.stations.last().unwrap().x;
        for (quantity, key, label) in [
            ("chord", "c_R", "chord over tip radius c/R"),
            ("beta", "beta_deg", "blade angle [deg]"),
        ] {
            let ours: Vec<(f64, f64)> = d
                .model
                .stations
                .iter()
                .map(|s| {
                    let v = if quantity == "chord" {
                        d.chord_at(s.x)
                    } else {
                        d.propeller.blade_angle(s.x).unwrap().to_degrees()
                    };
                    (s.x, v)
                })
                .collect();
            let theirs: Vec<(f64, f64)> = xs
                .iter()
                .enumerate()
                .filter(|(_, x)| **x <= last)
                .map(|(i, &x)| (x, st[key][i].as_f64().unwrap()))
                .collect();
            let series = [
                Series {
                    name: "proptrade (displaced wake)".into(),
                    points: ours,
                },
                Series {
                    name: "XROTOR 7.55 (free wake)".into(),
                    points: theirs,
                },
            ];
            let title = format!("{id}: {quantity}");
            let svg =
                line_chart_marked(&title, "x = r/R", label, &series, &[], Legend::Above).unwrap();
            let file = format!("design_{id}_{quantity}.svg");
            md.push_str(&format!("![{title}](validation/{file})\n"));
            plots.push((file, svg));
        }
        md.push('\n');
    }
    md
}

/// The take-off run's section (issue 41): the integration against Raymer's closed form at a
/// constant thrust and against Simpson's rule over the public analysis, and the bundled
/// patrol's candidates.
fn takeoff_section() -> String {
    use proptrade::mission::takeoff::run;
    // The bundled patrol's aircraft on its field.
    let patrol =
        proptrade::mission::file::load(&root().join("missions/tbm850-isr-patrol.toml")).unwrap();
    let aircraft = patrol.aircraft.unwrap();
    let field = patrol.segments[0]
        .takeoff_field(&aircraft, aircraft.cd0.unwrap())
        .expect("the patrol takes off");
    let mut md = String::from(
        "\n## The take-off run\n\nNo measured take-off is on the shelf: these check the integration (docs/model.md §8f), not the static thrust it is fed. The ground roll `S_G = m int V/F dV` against Raymer's closed form for a constant thrust (Aircraft Design, §17.8, Eqs. 17.102-17.104), on the ISR patrol's aircraft and field:\n\n| thrust [N] | proptrade [m] | Raymer [m] | difference | thrust evaluations |\n|---|---|---|---|---|\n",
    );
    for t in [6000.0, 9000.0, 14000.0] {
        let r = run(&field, |_| Ok::<f64, ()>(t)).unwrap().unwrap();
        let exact = field.constant_thrust_roll(t);
        md.push_str(&format!(
            "| {t:.0} | {:.3} | {exact:.3} | {:.1e} | {} |\n",
            r.ground_roll,
            r.ground_roll / exact - 1.0,
            r.evaluations
        ));
    }
    let (given, roll, time) = crate::takeoff::simpson_roll_of_the_given_blade();
    let num = |k: &str| given[k].as_f64().unwrap();
    md.push_str(&format!(
        "\nThe bundled patrol's own propeller file blade, re-pitched to 850 hp at every speed: proptrade's ground roll {:.3} m against {roll:.3} m by Simpson's rule over `proptrade analyze` at 41 speeds ({:+.1e}), its time on the ground {:.3} s against {time:.3} s ({:+.1e}). Every candidate of the bundled patrol (`reports/tbm850-isr-patrol/takeoff.md`):\n\n| blade | static thrust [N] | ground roll [m] | air [m] | take-off distance [m] | time [s] |\n|---|---|---|---|---|---|\n",
        num("ground_roll_m"),
        num("ground_roll_m") / roll - 1.0,
        num("ground_time_s"),
        num("ground_time_s") / time - 1.0,
    ));
    for r in crate::takeoff::patrol_takeoff() {
        let n = |k: &str| r[k].as_f64().unwrap();
        md.push_str(&format!(
            "| {} | {:.0} | {:.1} | {:.1} | {:.1} | {:.2} |\n",
            r["blade"].as_str().unwrap(),
            n("static_thrust_n"),
            n("ground_roll_m"),
            n("air_distance_m"),
            n("takeoff_distance_m"),
            n("time_s")
        ));
    }
    md.push_str("\nThe paper's quartic polar is far outside its range on the ground (Cl about 1 over most of the blade at the take-off's design point, where its drag grows as `(Cl - Cl_md)^4`): the run's static thrust, and so its distance, is the model's, not a real section's; with tabulated polars or the parametric section (docs/model.md §§4b-4c) the static thrust is that of §4d's static checks above.\n");
    md
}

/// The page is the one the data and the model give now; with `VALIDATION_WRITE=1` it is
/// written (with its plots). And the checks on the measured propellers: at J < 0.3
/// the displaced wake's mean CT error is at most 0.0065 (XROTOR's), and over all points it
/// is no worse than the light wake's.
#[test]
fn validation_page_is_fresh() {
    let (md, plots, measured) = generate();
    let low: Vec<&Measured> = measured.iter().filter(|m| m.j < 0.3).collect();
    let mean = |v: &[&Measured], f: &dyn Fn(&Measured) -> f64| {
        v.iter().map(|m| f(m).abs()).sum::<f64>() / v.len() as f64
    };
    let d_low = mean(&low, &|m| m.displaced.0 - m.measured.0);
    assert!(d_low <= 0.0065, "J < 0.3: mean CT error {d_low}");
    let all: Vec<&Measured> = measured.iter().collect();
    let (d, l) = (
        mean(&all, &|m| m.displaced.0 - m.measured.0),
        mean(&all, &|m| m.light.0 - m.measured.0),
    );
    assert!(
        d <= l,
        "overall mean CT error: displaced {d} against light {l}"
    );
    // With the parametric fit, as XROTOR's figures in the data's README were made (its own
    // fit of the same section at Re 5e4, over these and three more such propellers): the
    // displaced wake's mean CT error no worse than XROTOR's free wake, 0.0065 at J < 0.3
    // and 0.0071 overall.
    let (f_low, f_all) = (
        mean(&low, &|m| m.fitted_displaced.0 - m.measured.0),
        mean(&all, &|m| m.fitted_displaced.0 - m.measured.0),
    );
    assert!(f_low <= 0.0065, "fit, J < 0.3: mean CT error {f_low}");
    assert!(f_all <= 0.0071, "fit, overall: mean CT error {f_all}");
    let page = root().join("docs/validation.md");
    if std::env::var("VALIDATION_WRITE").is_ok() {
        let dir = root().join("docs/validation");
        std::fs::create_dir_all(&dir).unwrap();
        for (file, svg) in &plots {
            std::fs::write(dir.join(file), svg).unwrap();
        }
        std::fs::write(&page, &md).unwrap();
        return;
    }
    let committed = std::fs::read_to_string(&page).unwrap_or_default();
    assert!(
        committed == md,
        "docs/validation.md is stale: run scripts/validation.sh and commit"
    );
}
