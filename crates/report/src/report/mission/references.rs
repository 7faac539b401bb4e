//! The study beside published values (`[[reference]]` in the mission file): per value, the
//! published number, proptrade's, and the difference.

use crate::mission::flight::CrossValues;
use crate::mission::reference::Quantity;
use crate::mission::study::Study;
use crate::units::{HORSEPOWER, KNOT, POUND_FORCE};
use serde::Serialize;

/// One published value beside the study's.
#[derive(Debug, Clone, Serialize)]
pub struct ReferenceRow {
    pub source: String,
    pub segment: String,
    /// The blade flown (its design segment), or the segment itself for its own blade.
    pub blade: String,
    pub quantity: &'static str,
    pub published: f64,
    /// `None` where the blade cannot fly the segment.
    pub proptrade: Option<f64>,
    /// `proptrade - published`.
    pub difference: Option<f64>,
    /// `100 (proptrade/published - 1)`; `None` for the relative quantities and a published 0.
    pub difference_percent: Option<f64>,
}

/// proptrade's value of `q` for blade `b` flown at segment `k` (`flown`: its values there).
fn value(study: &Study, k: usize, b: usize, flown: &CrossValues, q: Quantity) -> Option<f64> {
    let d = &study.designs[k];
    let own = study.at(k, k).result.as_ref().ok();
    let blade = &study.designs[b].design.blade;
    Some(match q {
        Quantity::AdvanceRatio => d.model.advance_ratio(),
        Quantity::ThrustCoefficient => flown.coefficients.ct,
        Quantity::PowerCoefficient => flown.coefficients.cp,
        Quantity::Efficiency => flown.efficiency,
        Quantity::Beta75Deg => flown.beta_75.to_degrees(),
        Quantity::TotalTwistDeg => blade.total_twist().to_degrees(),
        Quantity::SpeedKt => d.airspeed() / KNOT,
        Quantity::ThrustLbf => flown.thrust / POUND_FORCE,
        Quantity::PowerHp => flown.power / HORSEPOWER,
        Quantity::Cl => d.flight?.cl,
        Quantity::Cd0 => d.flight?.cd0,
        Quantity::Cdi => d.flight?.cdi,
        Quantity::Cd => d.flight?.cd,
        Quantity::PowerVsOwnHp => (flown.power - own?.power) / HORSEPOWER,
        Quantity::EfficiencyVsOwnPercent => 100.0 * (flown.efficiency / own?.efficiency - 1.0),
    })
}

/// Every published value of the study's mission, in the file's order.
pub fn rows(study: &Study) -> Vec<ReferenceRow> {
    let index = |name: &str| study.designs.iter().position(|d| d.segment.name == name);
    let mut out = Vec::new();
    for r in &study.references {
        let Some(k) = index(&r.segment) else {
            continue;
        };
        let b = r.blade.as_deref().and_then(index).unwrap_or(k);
        let flown = study.at(b, k).result.as_ref().ok();
        for &(q, published) in &r.values {
            let ours = flown.and_then(|v| value(study, k, b, v, q));
            let percent = match (ours, q.is_relative()) {
                (Some(o), false) if published != 0.0 => Some(100.0 * (o / published - 1.0)),
                _ => None,
            };
            out.push(ReferenceRow {
                source: r.source.clone(),
                segment: r.segment.clone(),
                blade: study.designs[b].segment.name.clone(),
                quantity: q.name(),
                published,
                proptrade: ours,
                difference: ours.map(|o| o - published),
                difference_percent: percent,
            });
        }
    }
    out
}
