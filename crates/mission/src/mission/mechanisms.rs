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
use super::fuel::{Flights, Flown, FlownBlade, FuelFlight};
use super::mechanism_file::{MechanismKind, MechanismSpec};
use super::payoff::{Candidate, Payback, Payoff, Totals};
use super::verdict::{FieldLengthOutcome, Verdict, design_points, meet_field_length};
use super::{Mission, MissionObjective};
use crate::aero::strip::Blade;
use crate::optimize::multipoint::{
    AT_LIMIT, Mechanism, MechanismDesign, ProjectedNewton, best_mechanism_settled,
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
    /// Why the row cannot fly the mission with the file's `mass`, when it cannot.
    pub net_saving_failure: Option<String>,
    /// How a mechanism meets the take-off's field length, when the mission sets one (the
    /// best fixed blade's is the verdict's; the ideal variable twist's own run is the
    /// `takeoff` table's).
    pub field_length: Option<FieldLengthOutcome>,
}

/// The mechanism table's rows (the best fixed blade, each mechanism that could be designed
/// and flown, the ideal) and the mechanisms that could not, each with why.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub rows: Vec<MechanismRow>,
    pub failures: Vec<MechanismFailure>,
}

/// A mechanism left out of its table: it could not be designed, or its design cannot fly
/// the mission.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismFailure {
    pub name: String,
    /// Its authority there [rad].
    pub limit: f64,
    pub reason: String,
}

/// How the table scores its rows. With a payoff (some segment timed and flown at a
/// thrust), as the headline does: every row flown through the mission's steps
/// (`fuel::Flights`, with the engine's limits), in the payoff's measure (fuel with an sfc,
/// else shaft energy), the best fixed and ideal rows being the headline's own flights, and
/// each row's break-even mass the root of its full flights made heavier. Without one, in
/// the verdict's lost energy at the design points, which is then the headline's measure.
pub struct Scoring<'a> {
    pub flights: Flights<'a>,
    pub payoff: &'a Payoff,
    /// The energy table's totals of the best fixed and the variable-twist blade (the
    /// headline's).
    pub best_fixed: Totals,
    pub variable_twist: Totals,
}

/// The table: the best fixed blade, each mechanism of `mission` at its own limit and the
/// ideal, scored by `scoring` (see [`Scoring`]), each with its break-even mass and its net
/// saving with its own mass.
pub fn table(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
    scoring: Option<&Scoring<'_>>,
) -> Result<Table, String> {
    let specs: Vec<(MechanismSpec, f64)> = mission
        .mechanisms
        .iter()
        .map(|s| (s.clone(), s.limit))
        .collect();
    rows(
        mission,
        designs,
        verdict,
        &specs,
        &mut vec![None; specs.len()],
        scoring,
        true,
    )
}

/// A row's figures: lost energy at the design points [J] (the paper's measure), and, as
/// scored, its shaft energy [J], fuel [kg] and total in the scoring's measure.
#[derive(Debug, Clone, Copy)]
struct Figures {
    lost: f64,
    shaft: f64,
    fuel: Option<f64>,
    total: f64,
}

/// The rows for `specs` (each at the limit beside it), started from `warm[i]` where given
/// (a design at a smaller limit) and updated with the designs found; with `break_even`,
/// each row's break-even mass and net saving (full flights; the authority curve does
/// without them).
pub fn rows(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
    specs: &[(MechanismSpec, f64)],
    warm: &mut [Option<MechanismDesign>],
    scoring: Option<&Scoring<'_>>,
    break_even: bool,
) -> Result<Table, String> {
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
    // At the design points: the lost energy (always reported) and, without a scoring,
    // every figure.
    let at_design_points = |flown: &[Option<CrossValues>]| -> Option<Figures> {
        let mut lost = 0.0;
        let mut shaft = 0.0;
        for ((d, f), v) in designs.iter().zip(factors).zip(flown) {
            let v = v.as_ref()?;
            lost += f * lost_power(d, v);
            shaft += time(d) * v.power;
        }
        let total = match mission.objective {
            MissionObjective::LostEnergy => lost,
            MissionObjective::Fuel => shaft,
        };
        Some(Figures {
            lost,
            shaft,
            fuel: sfc.map(|s| s * shaft),
            total,
        })
    };
    // As flown (with a scoring `s`): the flight's totals.
    let as_flown = |s: &Scoring<'_>, flight: &FuelFlight, lost: f64| -> Result<Figures, String> {
        let p = s.payoff;
        let shaft = flight.total(|s| s.shaft_energy);
        let fuel = flight.fuel();
        match (
            super::payoff::total(flight, p.measure),
            shaft,
            flight.first_failure(),
        ) {
            (Some(total), Some(shaft), _) => Ok(Figures {
                lost,
                shaft,
                fuel: sfc.and(fuel),
                total,
            }),
            (_, _, Some((k, e))) => Err(format!(
                "cannot fly the mission: at segment '{}', {e}",
                designs[k].segment.name
            )),
            _ => Err("cannot fly the mission".into()),
        }
    };
    let fixed_points =
        at_design_points(&fixed_flown).ok_or("the best fixed blade does not fly every segment")?;
    let ideal_points =
        at_design_points(&ideal_flown).ok_or("a segment's own blade does not fly it")?;
    // The bounds: with a scoring, the headline's own totals.
    let (fixed_figures, ideal_figures) = match scoring {
        Some(s) => {
            let headline = |t: Totals, lost: f64| Figures {
                lost,
                shaft: t.shaft,
                fuel: sfc.map(|_| t.total),
                total: t.total,
            };
            (
                headline(s.best_fixed, fixed_points.lost),
                headline(s.variable_twist, ideal_points.lost),
            )
        }
        None => (fixed_points, ideal_points),
    };
    let (fixed_total, ideal_total) = (fixed_figures.total, ideal_figures.total);
    let row = |name: String,
               kind: RowKind,
               limit: Option<f64>,
               mass: Option<f64>,
               figures: Figures,
               flown: &[Option<CrossValues>],
               blades: &[Blade],
               settings: &[Vec<f64>],
               iterations: u64|
     -> MechanismRow {
        // A row flown as the best fixed blade (no authority) differs from it by the pitch
        // solves' round-off only, which is no saving.
        let saved = match fixed_total - figures.total {
            d if d.abs() <= ROUND_OFF * fixed_total.abs() => 0.0,
            d => d,
        };
        let segments = designs
            .iter()
            .zip(flown)
            .enumerate()
            .filter_map(|(k, (d, v))| {
                let v = v.as_ref()?;
                let u = settings.get(k).cloned().unwrap_or_default();
                Some(RowSegment {
                    segment: d.segment.name.clone(),
                    beta_75: v.beta_75,
                    at_limit: limit
                        .is_some_and(|l| l > 0.0 && u.iter().any(|s| s.abs() >= l - AT_LIMIT)),
                    settings: u,
                    thrust: v.thrust,
                    power: v.power,
                    blade: blades[k].shifted(v.shift),
                })
            })
            .collect();
        MechanismRow {
            name,
            kind,
            limit,
            mass,
            lost_energy: figures.lost,
            shaft_energy: figures.shaft,
            fuel: figures.fuel,
            saving_percent: if fixed_total != 0.0 {
                100.0 * saved / fixed_total
            } else {
                0.0
            },
            fraction_of_ideal: (fixed_total - ideal_total > 0.0)
                .then(|| kept_of_ideal(saved, fixed_total, ideal_total)),
            segments,
            iterations,
            break_even_mass: None,
            net_saving: None,
            net_saving_failure: None,
            field_length: None,
        }
    };
    let fixed_blades = vec![fixed.blade.clone(); n];
    let mut out = vec![row(
        "best fixed blade".into(),
        RowKind::BestFixed,
        Some(0.0),
        None,
        fixed_figures,
        &fixed_flown,
        &fixed_blades,
        &[],
        fixed.iterations,
    )];
    // Each mechanism designed at the design points, then (with a scoring) flown through
    // the mission as the headline's candidates are, with its break-even mass.
    type Found = Result<
        (
            MechanismDesign,
            Vec<Option<CrossValues>>,
            Figures,
            Payback,
            Option<FieldLengthOutcome>,
        ),
        String,
    >;
    let found: Vec<Found> = specs
        .par_iter()
        .enumerate()
        .zip(warm.par_iter())
        .map(|((i, (spec, limit)), warm)| {
            let mechanism = Mechanism {
                actuation: super::mechanism_file::actuation(spec, designs),
                limit: *limit,
            };
            let design = best_mechanism_settled(
                &points,
                fixed,
                &mechanism,
                warm.as_ref(),
                &ProjectedNewton::default(),
            )
            .map_err(|e| format!("mechanism '{}': {e}", spec.name))?;
            // A field length holds the mechanism as it holds the best fixed blade.
            let (design, field_length) = match verdict.field {
                Some(fl) => {
                    let k = fl.segment;
                    let (outcome, met) = meet_field_length(
                        &fl,
                        &design_factors,
                        design,
                        |f| {
                            best_mechanism_settled(
                                &design_points(designs, f),
                                fixed,
                                &mechanism,
                                warm.as_ref(),
                                &ProjectedNewton::default(),
                            )
                            .map_err(|e| e.to_string())
                        },
                        |d: &MechanismDesign| {
                            let drag = d.extra_drag.get(k).map(Vec::as_slice);
                            fl.distance(designs, &d.blades[k], drag)
                        },
                    );
                    (met, Some(outcome))
                }
                None => (design, None),
            };
            let flown = at_design_points_of(designs, &design)
                .map_err(|e| format!("mechanism '{}' cannot fly {e}", spec.name))?;
            let at_points = at_design_points(&flown)
                .ok_or_else(|| format!("mechanism '{}' does not fly every segment", spec.name))?;
            let lost = at_points.lost;
            let (figures, payback) = match scoring {
                None => (at_points, Payback::default()),
                Some(s) => {
                    let which = FlownBlade::Mechanism(i);
                    let flown_settings = Flown::Settings {
                        blades: &design.blades,
                        extra_drag: &design.extra_drag,
                    };
                    let flight = s.flights.fly_flown(which, &flown_settings, 0.0);
                    let figures = as_flown(s, &flight, lost)
                        .map_err(|e| format!("mechanism '{}' {e}", spec.name))?;
                    let payback = if break_even {
                        Payback::of(
                            &s.flights,
                            s.payoff.measure,
                            s.payoff.best_fixed,
                            Candidate {
                                which,
                                flown: flown_settings,
                                total: figures.total,
                            },
                            spec.mass,
                            s.payoff.break_even.as_ref().ok().map(|b| b.cost_per_kg),
                        )
                    } else {
                        Payback::default()
                    };
                    (figures, payback)
                }
            };
            Ok((design, flown, figures, payback, field_length))
        })
        .collect();
    let mut failures = Vec::new();
    for (((spec, limit), found), slot) in specs.iter().zip(found).zip(warm.iter_mut()) {
        // A mechanism that cannot be designed or flown is its own row's failure.
        let (design, flown, figures, payback, field_length) = match found {
            Ok(f) => f,
            Err(reason) => {
                failures.push(MechanismFailure {
                    name: spec.name.clone(),
                    limit: *limit,
                    reason,
                });
                continue;
            }
        };
        let mut r = row(
            spec.name.clone(),
            RowKind::Mechanism(spec.kind.clone()),
            Some(*limit),
            spec.mass,
            figures,
            &flown,
            &design.blades,
            &design.settings,
            design.iterations,
        );
        (r.break_even_mass, r.net_saving) = (payback.break_even, payback.net_saving);
        r.net_saving_failure = payback.net_saving_failure;
        r.field_length = field_length;
        out.push(r);
        *slot = Some(design);
    }
    let own: Vec<Blade> = designs.iter().map(|d| d.design.blade.clone()).collect();
    let mut ideal = row(
        "ideal variable twist".into(),
        RowKind::Ideal,
        None,
        mission.variable_twist_mass,
        ideal_figures,
        &ideal_flown,
        &own,
        &[],
        0,
    );
    // The headline's own break-even mass and net saving.
    if let Some(s) = scoring.filter(|_| break_even) {
        ideal.break_even_mass = s.payoff.break_even.as_ref().ok().map(|b| b.mass);
        ideal.net_saving = s.payoff.mechanism.map(|m| m.net_saving);
        ideal.net_saving_failure = s.payoff.mechanism_failure.clone();
    }
    out.push(ideal);
    Ok(Table {
        rows: out,
        failures,
    })
}

/// A mechanism's design flown at each design point, its flap's drag included; `Err` at the
/// first segment it cannot fly, naming it and why.
fn at_design_points_of(
    designs: &[SegmentDesign],
    design: &MechanismDesign,
) -> Result<Vec<Option<CrossValues>>, String> {
    designs
        .iter()
        .enumerate()
        .zip(&design.blades)
        .zip(&design.shifts)
        .map(|(((k, d), b), &s)| {
            match design.extra_drag.get(k) {
                // A flap: flown with its drag at that segment.
                Some(extra) => super::flight::fly_at_near(
                    &d.model.with_extra_drag(extra),
                    d.target,
                    d.flight,
                    d.available_power,
                    b,
                    Some(s),
                    d.wake.as_ref(),
                ),
                None => fly_near(d, b, Some(s)),
            }
            .map(Some)
            .map_err(|e| format!("at segment '{}' (its design point): {e}", d.segment.name))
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
