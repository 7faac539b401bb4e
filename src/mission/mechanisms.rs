//! Mechanisms against the two bounds (`docs/model.md` §8d): each `[[mechanism]]` of the
//! mission designed on the verdict's points and objective (one shared base twist,
//! per-segment settings within its authority, every segment's constraint met), scored
//! beside the best fixed blade (no authority) and the ideal variable twist (any twist in
//! every segment), with the fraction of the ideal saving it keeps.
//!
//! The figures are the verdict's, at the design points: lost energy `sum_k w_k t_k (P_k -
//! T_k V_k)`, shaft energy `sum_k t_k P_k` (one second per segment when none is timed) and,
//! with an sfc, the fuel `sfc sum_k t_k P_k`. The saving is the mission objective's: lost
//! energy, or (objective "fuel") shaft energy, which the fuel follows at a fixed sfc.

use super::flight::{CrossValues, SegmentDesign, fly_near, lost_power};
use super::mechanism_file::{MechanismKind, MechanismSpec};
use super::verdict::{Verdict, design_points};
use super::{Mission, MissionObjective};
use crate::aero::strip::Blade;
use crate::optimize::multipoint::{
    AT_LIMIT, Actuation, Mechanism, MechanismDesign, best_mechanism_settled,
};
use rayon::prelude::*;

/// What a row of the mechanism table is.
#[derive(Debug, Clone, PartialEq)]
pub enum RowKind {
    /// The best fixed blade: no authority.
    BestFixed,
    /// A mechanism of the file.
    Mechanism(MechanismKind),
    /// Any twist in every segment: each segment's own optimum.
    Ideal,
}

impl RowKind {
    /// Its name in the outputs.
    pub fn name(&self) -> &'static str {
        match self {
            Self::BestFixed => "best-fixed",
            Self::Mechanism(k) => k.name(),
            Self::Ideal => "ideal",
        }
    }
}

/// One segment of a row: how the blade is set there and what it gives.
#[derive(Debug, Clone, PartialEq)]
pub struct RowSegment {
    pub segment: String,
    /// Blade angle at 0.75 R after re-pitching [rad] (the collective setting).
    pub beta_75: f64,
    /// The mechanism's settings there [rad]: modal amplitudes, or a limited twist's change
    /// at each station (empty for the bounds).
    pub settings: Vec<f64>,
    /// Whether some setting is at its limit.
    pub at_limit: bool,
    pub thrust: f64,
    /// Shaft power [W].
    pub power: f64,
    /// The blade flown there, re-pitched.
    pub blade: Blade,
}

/// A row of the mechanism table.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismRow {
    pub name: String,
    pub kind: RowKind,
    /// Authority [rad]: 0 for the best fixed blade, none (unlimited) for the ideal.
    pub limit: Option<f64>,
    /// The mechanism's extra mass [kg], if the file gives it.
    pub mass: Option<f64>,
    pub lost_energy: f64,
    pub shaft_energy: f64,
    /// Fuel [kg], with an sfc.
    pub fuel: Option<f64>,
    /// `100 (best fixed - row) / best fixed` of the objective's figure.
    pub saving_percent: f64,
    /// `(best fixed - row) / (best fixed - ideal)`; `None` when the ideal saves nothing.
    pub fraction_of_ideal: Option<f64>,
    pub segments: Vec<RowSegment>,
    /// Projected Newton iterations (mechanisms).
    pub iterations: u64,
    /// The mechanism mass [kg] that cancels its saving at the design points (fuel with an
    /// sfc, else shaft energy), at the cost of mass of the variable-twist blade's flights
    /// (`super::payoff`); `None` without that cost or without a saving.
    pub break_even_mass: Option<f64>,
    /// The saving [kg of fuel, or J] less what the file's `mass` costs, when given.
    pub net_saving: Option<f64>,
}

/// The mechanism as the optimiser takes it, on `designs`' stations.
pub fn actuation(spec: &MechanismSpec, designs: &[SegmentDesign]) -> Actuation {
    match &spec.kind {
        MechanismKind::TwistLimited => Actuation::Stations,
        MechanismKind::CamberFlap {
            chord_fraction,
            x_start,
            x_end,
            effectiveness,
            drag_factor,
        } => {
            let flap = crate::aero::flap::Flap {
                chord_fraction: *chord_fraction,
                effectiveness: *effectiveness,
                drag_factor: *drag_factor,
            };
            let on = |x: f64, v: f64| {
                if (*x_start..=*x_end).contains(&x) {
                    v
                } else {
                    0.0
                }
            };
            let stations = &designs[0].model.stations;
            Actuation::Flap {
                shape: stations
                    .iter()
                    .map(|s| on(s.x, flap.angle_per_deflection()))
                    .collect(),
                drag: stations
                    .iter()
                    .map(|s| on(s.x, flap.drag_per_deflection_squared()))
                    .collect(),
            }
        }
        MechanismKind::TwistModes(shapes) => {
            let model = &designs[0].model;
            let hub = model.propeller.hub_ratio;
            Actuation::Modes(
                shapes
                    .iter()
                    .map(|m| model.stations.iter().map(|s| m.at(s.x, hub)).collect())
                    .collect(),
            )
        }
    }
}

/// The table: the best fixed blade, each mechanism of `mission` at its own limit and the
/// ideal, each with its break-even mass at `cost_per_kg` (the cost of take-off mass as
/// flown, [kg/kg] with an sfc or [J/kg]) and its net saving with its own mass.
pub fn table(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
    cost_per_kg: Option<f64>,
) -> Result<Vec<MechanismRow>, String> {
    let specs: Vec<(MechanismSpec, f64)> = mission
        .mechanisms
        .iter()
        .map(|s| (s.clone(), s.limit))
        .collect();
    let mut out = rows(
        mission,
        designs,
        verdict,
        &specs,
        &mut vec![None; specs.len()],
    )?;
    let total = |r: &MechanismRow| r.fuel.unwrap_or(r.shaft_energy);
    let fixed = total(&out[0]);
    for r in &mut out {
        let saving = fixed - total(r);
        if let Some(cost) = cost_per_kg.filter(|c| *c > 0.0) {
            r.break_even_mass = (saving > 0.0).then(|| saving / cost);
            r.net_saving = r.mass.map(|m| saving - m * cost);
        }
    }
    Ok(out)
}

/// The rows for `specs` (each at the limit beside it), started from `warm[i]` where given
/// (a design at a smaller limit) and updated with the designs found.
pub fn rows(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
    specs: &[(MechanismSpec, f64)],
    warm: &mut [Option<MechanismDesign>],
) -> Result<Vec<MechanismRow>, String> {
    let factors = &verdict.factors;
    let design_factors = super::verdict::design_factors(designs, factors, mission.objective);
    let points = design_points(designs, &design_factors);
    let n = designs.len();
    let fixed = &verdict.fixed;
    let fixed_flown: Vec<Option<CrossValues>> = verdict
        .fixed_at
        .iter()
        .map(|r| r.as_ref().ok().cloned())
        .collect();
    let ideal_flown: Vec<Option<CrossValues>> = designs
        .iter()
        .map(|d| fly_near(d, &d.design.blade, Some(0.0)).ok())
        .collect();
    let sfc = mission.sfc();
    let timed = super::is_timed(designs.iter().map(|d| &d.segment));
    let time = |d: &SegmentDesign| {
        if timed {
            d.segment.duration.unwrap_or(0.0)
        } else {
            1.0
        }
    };
    let score = |flown: &[Option<CrossValues>]| -> Option<(f64, f64)> {
        let mut lost = 0.0;
        let mut shaft = 0.0;
        for ((d, f), v) in designs.iter().zip(factors).zip(flown) {
            let v = v.as_ref()?;
            lost += f * lost_power(d, v);
            shaft += time(d) * v.power;
        }
        Some((lost, shaft))
    };
    let (fixed_lost, fixed_shaft) =
        score(&fixed_flown).ok_or("the best fixed blade does not fly every segment")?;
    let (ideal_lost, ideal_shaft) =
        score(&ideal_flown).ok_or("a segment's own blade does not fly it")?;
    let figure = |lost: f64, shaft: f64| match mission.objective {
        MissionObjective::LostEnergy => lost,
        MissionObjective::Fuel => shaft,
    };
    let (fixed_figure, ideal_figure) = (
        figure(fixed_lost, fixed_shaft),
        figure(ideal_lost, ideal_shaft),
    );
    let row = |name: String,
               kind: RowKind,
               limit: Option<f64>,
               mass: Option<f64>,
               flown: &[Option<CrossValues>],
               blades: &[Blade],
               settings: &[Vec<f64>],
               iterations: u64|
     -> Result<MechanismRow, String> {
        let (lost, shaft) =
            score(flown).ok_or_else(|| format!("mechanism '{name}' does not fly every segment"))?;
        let saved = fixed_figure - figure(lost, shaft);
        let segments = designs
            .iter()
            .zip(flown)
            .enumerate()
            .map(|(k, (d, v))| {
                let v = v.as_ref().expect("scored above");
                let u = settings.get(k).cloned().unwrap_or_default();
                RowSegment {
                    segment: d.segment.name.clone(),
                    beta_75: v.beta_75,
                    at_limit: limit
                        .is_some_and(|l| l > 0.0 && u.iter().any(|s| s.abs() >= l - AT_LIMIT)),
                    settings: u,
                    thrust: v.thrust,
                    power: v.power,
                    blade: blades[k].shifted(v.shift),
                }
            })
            .collect();
        Ok(MechanismRow {
            name,
            kind,
            limit,
            mass,
            lost_energy: lost,
            shaft_energy: shaft,
            fuel: sfc.map(|s| s * shaft),
            saving_percent: if fixed_figure != 0.0 {
                100.0 * saved / fixed_figure
            } else {
                0.0
            },
            fraction_of_ideal: (fixed_figure - ideal_figure > 0.0)
                .then(|| kept_of_ideal(saved, fixed_figure, ideal_figure)),
            segments,
            iterations,
            break_even_mass: None,
            net_saving: None,
        })
    };
    let fixed_blades = vec![fixed.blade.clone(); n];
    let mut out = vec![row(
        "best fixed blade".into(),
        RowKind::BestFixed,
        Some(0.0),
        None,
        &fixed_flown,
        &fixed_blades,
        &[],
        fixed.iterations,
    )?];
    let found: Vec<Result<MechanismDesign, String>> = specs
        .par_iter()
        .zip(warm.par_iter())
        .map(|((spec, limit), warm)| {
            let mechanism = Mechanism {
                actuation: actuation(spec, designs),
                limit: *limit,
            };
            best_mechanism_settled(&points, fixed, &mechanism, warm.as_ref())
                .map_err(|e| format!("mechanism '{}': {e}", spec.name))
        })
        .collect();
    for (((spec, limit), design), slot) in specs.iter().zip(found).zip(warm.iter_mut()) {
        let design = design?;
        let flown: Vec<Option<CrossValues>> = designs
            .iter()
            .enumerate()
            .zip(&design.blades)
            .zip(&design.shifts)
            .map(|(((k, d), b), &s)| match design.extra_drag.get(k) {
                // A flap: flown with its drag at that segment.
                Some(extra) => super::flight::fly_at_near(
                    &d.model.with_extra_drag(extra),
                    d.target,
                    d.flight,
                    d.available_power,
                    b,
                    Some(s),
                )
                .ok(),
                None => fly_near(d, b, Some(s)).ok(),
            })
            .collect();
        out.push(row(
            spec.name.clone(),
            RowKind::Mechanism(spec.kind.clone()),
            Some(*limit),
            spec.mass,
            &flown,
            &design.blades,
            &design.settings,
            design.iterations,
        )?);
        *slot = Some(design);
    }
    let own: Vec<Blade> = designs.iter().map(|d| d.design.blade.clone()).collect();
    out.push(row(
        "ideal variable twist".into(),
        RowKind::Ideal,
        None,
        mission.variable_twist_mass,
        &ideal_flown,
        &own,
        &[],
        0,
    )?);
    Ok(out)
}

/// A study's mechanism table and authority curve, each when the mission asks for it.
pub type OfStudy = (
    Option<Result<Vec<MechanismRow>, String>>,
    Option<Result<Vec<AuthorityPoint>, String>>,
);

/// The mechanism table (with `[[mechanism]]`) and the authority curve (with
/// `--authority` too) of a study with a verdict.
pub fn of_study(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
    payoff: Option<&super::payoff::Payoff>,
) -> OfStudy {
    if mission.mechanisms.is_empty() {
        return (None, None);
    }
    let curve = (!mission.authority.is_empty()).then(|| authority_curve(mission, designs, verdict));
    let cost = payoff
        .and_then(|p| p.break_even.as_ref().ok())
        .map(|b| b.cost_per_kg);
    (Some(table(mission, designs, verdict, cost)), curve)
}

/// One point of an authority curve: a mechanism at one limit.
#[derive(Debug, Clone, PartialEq)]
pub struct AuthorityPoint {
    pub mechanism: String,
    /// [rad]
    pub limit: f64,
    pub saving_percent: f64,
    pub fraction_of_ideal: Option<f64>,
}

/// Each mechanism of `mission` at each of `mission.authority`'s limits (rising), each
/// design started from the one at the limit before (which lies inside the larger box), so
/// that the saving kept never falls as the authority grows.
pub fn authority_curve(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
) -> Result<Vec<AuthorityPoint>, String> {
    let mut warm = vec![None; mission.mechanisms.len()];
    let mut out = Vec::new();
    for &limit in &mission.authority {
        let specs: Vec<(MechanismSpec, f64)> = mission
            .mechanisms
            .iter()
            .map(|s| (s.clone(), limit))
            .collect();
        for r in rows(mission, designs, verdict, &specs, &mut warm)? {
            if let RowKind::Mechanism(_) = r.kind {
                out.push(AuthorityPoint {
                    mechanism: r.name,
                    limit,
                    saving_percent: r.saving_percent,
                    fraction_of_ideal: r.fraction_of_ideal,
                });
            }
        }
    }
    Ok(out)
}

/// Checks `--authority`'s limits [deg]: each from 0 to the file's largest; returned in
/// radians, rising, without repeats.
pub fn authority_limits(degrees: &[f64]) -> Result<Vec<f64>, crate::input::InputError> {
    use super::mechanism_file::MAX_LIMIT_DEG;
    if let Some(d) = degrees.iter().find(|d| !(0.0..=MAX_LIMIT_DEG).contains(*d)) {
        return Err(crate::input::InputError::field(
            "--authority",
            format!("{d} deg must be from 0 to {MAX_LIMIT_DEG} deg"),
        ));
    }
    let mut limits: Vec<f64> = degrees.iter().map(|d| d.to_radians()).collect();
    limits.sort_by(f64::total_cmp);
    limits.dedup();
    Ok(limits)
}

/// What the ideal variable twist asks a mechanism for at one segment: its optimum's twist
/// minus the best fixed blade's at the stations, less the collective that centres the
/// difference (`(max + min)/2`), so that `largest` is the authority a limited twist about
/// the best fixed blade would need there.
#[derive(Debug, Clone, PartialEq)]
pub struct IdealActuation {
    pub segment: String,
    /// Stations `x`.
    pub x: Vec<f64>,
    /// The change at each station [rad].
    pub change: Vec<f64>,
    /// `max |change|` [rad].
    pub largest: f64,
}

/// The actuation of every segment (see [`IdealActuation`]).
pub fn ideal_actuation(designs: &[SegmentDesign], verdict: &Verdict) -> Vec<IdealActuation> {
    let fixed = &verdict.fixed.blade;
    designs
        .iter()
        .map(|d| {
            let own = &d.design.blade;
            let raw: Vec<f64> = own
                .beta
                .iter()
                .zip(&fixed.beta)
                .map(|(a, b)| a - b)
                .collect();
            let (lo, hi) = raw
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(*v), h.max(*v))
                });
            let centre = 0.5 * (lo + hi);
            let change: Vec<f64> = raw.iter().map(|v| v - centre).collect();
            IdealActuation {
                segment: d.segment.name.clone(),
                x: own.x.clone(),
                largest: 0.5 * (hi - lo),
                change,
            }
        })
        .collect()
}

/// The share of the ideal saving `fixed - ideal` that a saving `saved` keeps. The ideal is
/// the unlimited optimum and the best fixed blade a mechanism without authority, so the
/// share lies in `[0, 1]`; a mechanism that reaches either bound does so to the flights'
/// round-off (a few ulp of the figure: their pitch is solved again), which is not a share
/// above 1 or below 0 and is shown as the bound. A larger excess is kept as it is, for the
/// tests to catch.
fn kept_of_ideal(saved: f64, fixed: f64, ideal: f64) -> f64 {
    let round_off = ROUND_OFF * fixed.abs();
    let ideal_saving = fixed - ideal;
    if saved > ideal_saving && saved - ideal_saving <= round_off {
        1.0
    } else if saved < 0.0 && -saved <= round_off {
        0.0
    } else {
        saved / ideal_saving
    }
}

/// Relative round-off of a mission figure flown again (see [`kept_of_ideal`]).
const ROUND_OFF: f64 = 1e-12;
