//! The answer of a mission study in a few lines, first on the terminal and in `report.md`:
//! what variable twist saves as flown (fuel with an `sfc`, else shaft energy), the mass of
//! mechanism that would cancel it, and the paper's lost-energy figure as a secondary line.

use super::rows::LossUnit;
use super::units::shown;
use crate::mission::payoff::{Measure, Payoff};
use crate::mission::study::Study;
use crate::report::table::short_number;
use crate::units::UnitSystem;

/// Four significant digits: the answer is read, not parsed (the JSON and CSV carry every digit).
fn format_number(v: f64) -> String {
    short_number(v, 4)
}

/// kWh in J.
const KWH: f64 = LossUnit::KilowattHour.scale();

/// A mass [kg] in the chosen units: `1.89 kg`, `4.17 lb` or both (`1.89 kg (4.17 lb)`).
pub fn mass(kg: f64, units: UnitSystem) -> String {
    let parts: Vec<String> = shown(units)
        .iter()
        .map(|u| format!("{} {}", format_number(kg / u.mass.per), u.mass.name))
        .collect();
    match parts.as_slice() {
        [a, b] => format!("{a} ({b})"),
        _ => parts.concat(),
    }
}

/// A mission total in its measure: fuel [kg] as a mass, shaft energy [J] in kWh.
fn amount(value: f64, measure: Measure, units: UnitSystem) -> String {
    match measure {
        Measure::Fuel => mass(value, units),
        Measure::ShaftEnergy => format!("{} kWh", format_number(value / KWH)),
    }
}

/// The cost of one unit of take-off mass, in the chosen units (the first set of both).
fn cost_of_mass(per_kg: f64, measure: Measure, units: UnitSystem) -> String {
    let m = &shown(units)[0].mass;
    match measure {
        // kg per kg or lb per lb: the same number.
        Measure::Fuel => format!(
            "each {0} of take-off mass costs {1} {0} of fuel",
            m.name,
            format_number(per_kg)
        ),
        Measure::ShaftEnergy => format!(
            "each {} of take-off mass costs {} kWh of shaft energy",
            m.name,
            format_number(per_kg * m.per / KWH)
        ),
    }
}

/// The headline of a payoff: what variable twist saves (or costs) as flown.
fn headline(p: &Payoff, units: UnitSystem) -> String {
    let what = match p.measure {
        Measure::Fuel => "of fuel",
        Measure::ShaftEnergy => "of shaft energy",
    };
    let of = match p.measure {
        Measure::Fuel => "mission fuel",
        Measure::ShaftEnergy => "shaft energy",
    };
    let fixed = amount(p.best_fixed, p.measure, units);
    if p.saving >= 0.0 {
        format!(
            "Variable twist saves {} {what} ({:.3}% of the best fixed blade's {fixed} of {of}).",
            amount(p.saving, p.measure, units),
            p.saving_percent
        )
    } else {
        format!(
            "Variable twist costs {} more {what} than the best fixed blade ({:.3}% of its {fixed} of {of}).",
            amount(-p.saving, p.measure, units),
            -p.saving_percent
        )
    }
}

/// The answer in lines: the saving as flown, the break-even mechanism mass, the net saving
/// with the file's mechanism mass, then the lost energy of the paper. Without a verdict,
/// why (which is the answer when only variable twist flies).
pub fn answer_lines(study: &Study, units: UnitSystem) -> Vec<String> {
    let v = match &study.verdict {
        Ok(v) => v,
        Err(e) => {
            let text = e.to_string();
            let mut first = text.chars();
            let capital: String = first
                .next()
                .map(|c| c.to_uppercase().chain(first).collect())
                .unwrap_or_default();
            return vec![
                match e {
                    crate::mission::NoVerdict::OnlyVariableTwistFlies { .. } => {
                        format!("{capital}.")
                    }
                    _ => format!("No verdict: {text}."),
                },
                model_line(study),
            ];
        }
    };
    let loss = LossUnit::of(study);
    // "2.806% (181.6 against 186.9 kWh)"
    let lost = format!(
        "{:.3}% ({} against {} {})",
        v.saving_percent,
        format_number(v.variable_twist_loss / loss.scale()),
        format_number(v.best_fixed_loss / loss.scale()),
        loss.prose()
    );
    let mut lines = Vec::new();
    match &study.payoff {
        Some(p) => {
            lines.push(headline(p, units));
            lines.push(match &p.break_even {
                Ok(b) => format!(
                    "A variable-twist mechanism heavier than {} cancels the saving ({} over the mission, as flown).",
                    mass(b.mass, units),
                    cost_of_mass(b.cost_per_kg, p.measure, units)
                ),
                Err(e) => format!("No break-even mechanism mass: {e}."),
            });
            if let Some(m) = &p.mechanism {
                let net = if m.net_saving >= 0.0 {
                    format!("net saving {}", amount(m.net_saving, p.measure, units))
                } else {
                    format!(
                        "net cost {}: the mechanism outweighs the saving",
                        amount(-m.net_saving, p.measure, units)
                    )
                };
                lines.push(format!(
                    "With the mission's {} mechanism ([variable_twist] mass): {net}.",
                    mass(m.mass, units)
                ));
            }
            if let (Some(why), Some(m)) = (&p.mechanism_failure, study.variable_twist_mass) {
                lines.push(format!(
                    "With the mission's {} mechanism ([variable_twist] mass), variable twist does not pay off: {why}.",
                    mass(m, units)
                ));
            }
            lines.push(format!(
                "Lost energy, the paper's measure (each segment at its design point's fixed weight): variable twist saves {}.",
                lost
            ));
        }
        None => {
            let why = if study.is_timed() {
                "every segment is flown at its power, so every blade takes the same shaft energy and fuel: they differ in the thrust they give for it"
            } else {
                "no segment has a duration, so there is no energy or fuel to count"
            };
            let what = if study.is_timed() { "energy" } else { "power" };
            lines.push(format!(
                "Lost {what}, the paper's measure: variable twist saves {lost}; {why}."
            ));
        }
    }
    if let Some(line) = takeoff_line(study, units) {
        lines.insert(1.min(lines.len()), line);
    }
    if let Some(why) = &v.fallback {
        lines.push(format!(
            "Best fixed blade: fell back to the {} blade because {why}.",
            study.designs[v.start_blade].segment.name
        ));
    }
    lines.push(model_line(study));
    lines
}

/// The take-off distances of variable twist and of the best fixed blade, when the mission
/// has a take-off: "Take-off to 50 ft: variable twist 812 m, the best fixed blade 840 m".
fn takeoff_line(study: &Study, units: UnitSystem) -> Option<String> {
    use crate::mission::fuel::FlownBlade;
    let of = |blade: FlownBlade| {
        study
            .takeoff
            .iter()
            .find(|t| t.blade == blade)
            .map(|t| t.run.as_ref())
    };
    let length = |m: f64| {
        let parts: Vec<String> = shown(units)
            .iter()
            .map(|u| format!("{:.0} {}", m / u.length.per, u.length.name))
            .collect();
        match parts.as_slice() {
            [a, b] => format!("{a} ({b})"),
            _ => parts.concat(),
        }
    };
    let said =
        |r: Result<&crate::mission::takeoff::TakeoffRun, &crate::mission::CrossFailure>| match r {
            Ok(r) => length(r.distance()),
            Err(e) => format!("none ({e})"),
        };
    let variable = of(FlownBlade::VariableTwist)?;
    let segment = study.takeoff.first()?.segment;
    let spec = study.designs[segment].segment.takeoff?;
    let fixed = of(FlownBlade::BestFixed);
    let outcome = study.verdict.as_ref().ok().and_then(|v| v.field_length);
    let Some(limit) = spec.max_distance else {
        let fixed = fixed.map_or(String::new(), |r| {
            format!(", the best fixed blade {}", said(r))
        });
        return Some(format!(
            "Take-off distance to {}: variable twist {}{fixed}.",
            length(spec.screen_height),
            said(variable)
        ));
    };
    use crate::mission::verdict::FieldLengthOutcome;
    let fixed = match (outcome, fixed) {
        (Some(FieldLengthOutcome::Binding { .. }), Some(r)) => format!(
            "the best fixed blade that meets it {} (the field length binds it: the verdict is against it)",
            said(r)
        ),
        (Some(FieldLengthOutcome::Inactive { .. }), Some(r)) => {
            format!("the best fixed blade {} (within it unbounded)", said(r))
        }
        (Some(FieldLengthOutcome::Unmet { distance }), _) => format!(
            "no fixed blade proptrade finds meets it (the nearest needs {}; the verdict is against the best fixed blade without it)",
            length(distance)
        ),
        (_, _) => "no best fixed blade".to_string(),
    };
    // The other candidates by name (the segments' blades, the file's), as the takeoff
    // table labels them.
    let (meet, miss): (Vec<_>, Vec<_>) = study
        .takeoff
        .iter()
        .filter(|t| !matches!(t.blade, FlownBlade::VariableTwist | FlownBlade::BestFixed))
        .partition(|t| t.meets_field == Some(true));
    let named = |rows: &[&crate::mission::takeoff::candidates::TakeoffRow]| {
        let names: Vec<String> = rows
            .iter()
            .map(|t| match t.blade {
                FlownBlade::Designed(b) => format!("the {} blade", study.designs[b].segment.name),
                FlownBlade::Given => "the file's blade".to_string(),
                other => super::rows::blade_names(study, other).1,
            })
            .collect();
        names.join(", ")
    };
    let (meets, misses) = (
        if meet.len() == 1 { "meets" } else { "meet" },
        if miss.len() == 1 {
            "does not"
        } else {
            "do not"
        },
    );
    let others = match (meet.is_empty(), miss.is_empty()) {
        (true, true) => String::new(),
        (false, true) => format!("; every other candidate meets it ({})", named(&meet)),
        (true, false) => format!("; no other candidate meets it ({})", named(&miss)),
        (false, false) => format!(
            "; of the other candidates {} {meets} it, {} {misses}",
            named(&meet),
            named(&miss)
        ),
    };
    let variable_meets = if variable.is_ok_and(|r| r.distance() <= limit) {
        ""
    } else {
        ", which does not meet it"
    };
    Some(format!(
        "Take-off distance to {} on a field of {}: variable twist {}{variable_meets}; {fixed}{others}.",
        length(spec.screen_height),
        length(limit),
        said(variable)
    ))
}

/// What the answer was computed with: the section model and the model options (the
/// section model can decide the verdict: the ISR patrol's saving halves with tables).
pub fn model_line(study: &Study) -> String {
    format!(
        "Computed with {}, {}.",
        study.propeller.section_model(),
        study.options.statement()
    )
}
