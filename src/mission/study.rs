//! The mission study: one optimum blade per segment, then every blade flown at every
//! segment, re-pitched to meet that segment's constraint (`docs/model.md` §§7-8).

use super::energy::energy_table;
pub use super::energy::{Energy, energy_of};
use super::flight::{CrossValues, SegmentDesign, fly};
use super::fuel::{Flights, FlownBlade, FuelFlight};
use super::payoff::{Payoff, Totals};
use super::point::design_segment;
use super::verdict::{self, AsFlown, Failure, Verdict};
use super::{
    CrossFailure, Mission, MissionError, MissionObjective, NoVerdict, Segment, SegmentKind,
};
use crate::aero::warning::{HIGH_AIRCRAFT_LIFT, Warning};
use rayon::prelude::*;

/// Where the aircraft's zero-lift drag coefficient came from.
#[derive(Debug, Clone, PartialEq)]
pub enum Cd0Source {
    Given,
    /// Derived from the thrust of the named dash segment.
    Dash(String),
}

/// The cross-evaluation of blade `blade` (designed at that segment index) at segment
/// `segment`; `Err` holds why no pitch meets the constraint.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossPoint {
    pub blade: usize,
    pub segment: usize,
    pub result: Result<CrossValues, CrossFailure>,
}

/// The mission flown in fuel: every blade's own flight (`mission::fuel`).
#[derive(Debug, Clone)]
pub struct FuelStudy {
    /// Specific fuel consumption [kg/J].
    pub sfc: f64,
    /// The variable-twist blade, re-optimised at every step.
    pub variable: FuelFlight,
    /// Each segment's fixed blade, re-pitched at every step.
    pub designed: Vec<FuelFlight>,
    /// The best fixed blade, when there is a verdict.
    pub best_fixed: Option<FuelFlight>,
    /// The propeller file's own blade, when it carries one.
    pub given: Option<FuelFlight>,
}

/// Everything a mission study computes.
#[derive(Debug, Clone)]
pub struct Study {
    pub name: String,
    pub propeller: crate::propeller::Propeller,
    pub options: crate::aero::strip::ModelOptions,
    pub designs: Vec<SegmentDesign>,
    pub cross: Vec<CrossPoint>,
    pub cd0: Option<(f64, Cd0Source)>,
    /// Present when at least one segment has a duration.
    pub energy: Vec<Energy>,
    /// Fixed against variable twist; `Err` says why there is none.
    pub verdict: Result<Verdict, NoVerdict>,
    /// Where the designs lie outside the model's comfort (see `aero::warning`).
    pub warnings: Vec<Warning>,
    /// The flights in fuel, when the engine has an `sfc`.
    pub fuel: Option<FuelStudy>,
    /// Variable twist against the best fixed blade as flown (fuel, or shaft energy without
    /// an `sfc`) and the break-even mechanism mass; `None` without a verdict or durations.
    pub payoff: Option<Payoff>,
    /// What the best fixed blade is designed for.
    pub objective: MissionObjective,
    /// Published values to set beside the study's.
    pub references: Vec<super::reference::Reference>,
    /// The mechanism table (`[[mechanism]]`): the best fixed blade, each mechanism and the
    /// ideal; `None` without mechanisms or without a verdict, an error where a mechanism
    /// cannot be designed.
    pub mechanisms: Option<Result<Vec<super::mechanisms::MechanismRow>, String>>,
    /// Every mechanism at each `--authority` limit, when asked for.
    pub authority: Option<Result<Vec<super::authority::AuthorityPoint>, String>>,
    /// The mechanisms left out of the mechanism table or of a limit of the authority
    /// curve: they could not be designed, or cannot fly the mission; each with why.
    pub mechanism_failures: Vec<super::mechanisms::MechanismFailure>,
    /// The file's mechanisms' names, in order.
    pub mechanism_names: Vec<String>,
    /// The variable-twist mechanism's mass the file gives (`[variable_twist] mass`) [kg].
    pub variable_twist_mass: Option<f64>,
    /// The blades' off-design maps, when asked for (`mission::maps`).
    pub maps: Option<Vec<super::maps::BladeMap>>,
}

impl Study {
    /// Whether the mission's energy is counted in time (some segment has a duration).
    pub fn is_timed(&self) -> bool {
        super::is_timed(self.designs.iter().map(|d| &d.segment))
    }

    /// The study with its maps (`mission::maps`: each designed blade and the best fixed
    /// blade), computed if it has none yet.
    pub fn with_maps(mut self) -> Self {
        if self.maps.is_some() {
            return self;
        }
        let mut blades: Vec<super::maps::ToMap<'_>> = self
            .designs
            .iter()
            .enumerate()
            .map(|(b, d)| super::maps::ToMap {
                name: d.segment.name.clone(),
                blade: FlownBlade::Designed(b),
                angles: &d.design.blade,
                pitches: self
                    .flown_at(FlownBlade::Designed(b))
                    .map(|v| v.map(|v| v.beta_75))
                    .collect(),
            })
            .collect();
        if let Ok(v) = &self.verdict {
            blades.push(super::maps::ToMap {
                name: "best-fixed".into(),
                blade: FlownBlade::BestFixed,
                angles: &v.fixed.blade,
                pitches: self
                    .flown_at(FlownBlade::BestFixed)
                    .map(|v| v.map(|v| v.beta_75))
                    .collect(),
            });
        }
        let maps = super::maps::of_blades(&self.propeller, &self.options, &self.designs, blades);
        self.maps = Some(maps);
        self
    }

    /// A designed blade or the best fixed blade flown at each segment, where it flies it
    /// (the cross-evaluation; `None` for other blades).
    pub fn flown_at(&self, blade: FlownBlade) -> impl Iterator<Item = Option<&CrossValues>> + '_ {
        (0..self.designs.len()).map(move |k| match blade {
            FlownBlade::Designed(b) => self.at(b, k).result.as_ref().ok(),
            FlownBlade::BestFixed => self
                .verdict
                .as_ref()
                .ok()
                .and_then(|v| v.fixed_at[k].as_ref().ok()),
            _ => None,
        })
    }

    /// The name of mechanism `i` of the file (`[[mechanism]]`).
    pub fn mechanism_name(&self, i: usize) -> String {
        self.mechanism_names
            .get(i)
            .cloned()
            .unwrap_or_else(|| format!("mechanism {}", i + 1))
    }

    /// The cross point of `blade` at `segment`.
    pub fn at(&self, blade: usize, segment: usize) -> &CrossPoint {
        &self.cross[blade * self.designs.len() + segment]
    }
}

/// The warnings of a segment's own design: its blade's sections and tip, and the
/// aircraft's lift coefficient.
fn segment_warnings(d: &SegmentDesign) -> Vec<Warning> {
    let name = &d.segment.name;
    let beta = &d.design.blade.beta;
    // At the wake the design sheds (the displaced wake; the model itself for the light).
    let mut out: Vec<Warning> = match d.model.settled_for(beta, 0.0) {
        Ok(m) => m.warnings(beta, 0.0),
        Err(_) => d.model.warnings(beta, 0.0),
    }
    .into_iter()
    .map(|w| Warning::InSegment {
        segment: name.clone(),
        warning: Box::new(w),
    })
    .collect();
    if let Some(f) = d.flight {
        if f.speed_limited
            && let Some(vs) = f.stall_speed
        {
            out.push(Warning::LoiterSpeedLimited {
                segment: name.clone(),
                speed_kt: f.airspeed / crate::units::KNOT,
                stall_kt: vs / crate::units::KNOT,
            });
        }
        if f.cl > HIGH_AIRCRAFT_LIFT {
            out.push(Warning::AircraftLift {
                segment: name.clone(),
                cl: f.cl,
            });
        }
    }
    out
}

/// Runs the study: designs (dash segments first, since they fix CD0), then the
/// cross-evaluation of every (blade, segment) pair in parallel. Results do not depend on
/// the number of threads: every pair is computed independently and collected in order.
pub fn run(mission: &Mission) -> Result<Study, MissionError> {
    let given = mission.aircraft.as_ref().and_then(|a| a.cd0);
    let is_dash = |s: &Segment| s.kind == SegmentKind::Dash;
    let dashes: Vec<SegmentDesign> = mission
        .segments
        .par_iter()
        .filter(|s| is_dash(s))
        .map(|s| {
            design_segment(mission, s, given, mission.aircraft.as_ref())
                .map_err(|e| e.in_segment(&s.name))
        })
        .collect::<Result<_, MissionError>>()?;
    let cd0 = match (given, dashes.first()) {
        (Some(c), _) => Some((c, Cd0Source::Given)),
        (None, Some(d)) => d
            .flight
            .map(|f| (f.cd0, Cd0Source::Dash(d.segment.name.clone()))),
        (None, None) => None,
    };
    // Every dash's thrust must exceed the induced drag (the first dash fixes CD0).
    for d in &dashes {
        if let Some(f) = d.flight
            && f.cd0 <= 0.0
        {
            return Err(MissionError::NonPositiveCd0 {
                segment: d.segment.name.clone(),
                cd0: f.cd0,
            });
        }
    }
    let others: Vec<SegmentDesign> = mission
        .segments
        .par_iter()
        .filter(|s| !is_dash(s))
        .map(|s| {
            design_segment(
                mission,
                s,
                cd0.as_ref().map(|c| c.0),
                mission.aircraft.as_ref(),
            )
            .map_err(|e| e.in_segment(&s.name))
        })
        .collect::<Result<_, MissionError>>()?;
    // Back into file order.
    let (mut dash_iter, mut other_iter) = (dashes.into_iter(), others.into_iter());
    let designs: Vec<SegmentDesign> = mission
        .segments
        .iter()
        .map(|s| {
            if is_dash(s) {
                dash_iter.next()
            } else {
                other_iter.next()
            }
            .expect("one design per segment")
        })
        .collect();

    let sfc = mission.sfc();
    let cd0_value = cd0.as_ref().map(|c| c.0);
    // With fuel, the variable-twist blade flies first; the weight-dependent segments are
    // then designed at the weight it has at their midpoint (or, where it cannot fly, at
    // the step where it fails).
    let (designs, variable) = match sfc {
        None => (designs, None),
        Some(sfc) => {
            let variable = Flights {
                mission,
                cd0: cd0_value,
                designs: &designs,
                sfc,
            }
            .fly(FlownBlade::VariableTwist, None);
            let designs = super::fuel::redesign_as_flown(mission, cd0_value, designs, &variable)?;
            (designs, Some(variable))
        }
    };

    // The blade the propeller file carries, flown as a candidate beside the designs.
    let given = mission
        .propeller
        .beta
        .as_ref()
        .and_then(|_| designs.first()?.model.table_blade().ok());
    let n = designs.len();
    let cross: Vec<CrossPoint> = (0..n * n)
        .into_par_iter()
        .map(|k| {
            let (blade, segment) = (k / n, k % n);
            CrossPoint {
                blade,
                segment,
                result: fly(&designs[segment], &designs[blade].design.blade),
            }
        })
        .collect();

    let results: Vec<Result<CrossValues, CrossFailure>> =
        cross.iter().map(|p| p.result.clone()).collect();
    let flights = sfc.map(|sfc| Flights {
        mission,
        cd0: cd0_value,
        designs: &designs,
        sfc,
    });
    // Each segment's blade flown through the mission (fuel), before the verdict: only a
    // blade that flies it as flown may be the best fixed blade's start.
    let designed: Vec<FuelFlight> = flights.as_ref().map_or_else(Vec::new, |f| {
        designs
            .par_iter()
            .enumerate()
            .map(|(b, d)| f.fly(FlownBlade::Designed(b), Some(&d.design.blade)))
            .collect()
    });
    let designed_failures: Vec<Option<Failure>> =
        designed.iter().map(FuelFlight::first_failure).collect();
    let as_flown = AsFlown {
        solver: &crate::optimize::multipoint::ProjectedNewton::default(),
        designed: &designed_failures,
        flights: flights.as_ref(),
        variable: variable.as_ref(),
    };
    let mut verdict = verdict::verdict(&designs, &results, mission.objective, &as_flown);
    // The variable-twist blade must fly the mission as flown too; where the engine stops
    // it, the answer says how far the engine's power goes.
    let own_failure = variable
        .as_ref()
        .and_then(FuelFlight::first_failure)
        .or_else(|| {
            (0..n).find_map(|k| {
                cross[k * n + k]
                    .result
                    .as_ref()
                    .err()
                    .map(|e| (k, e.clone()))
            })
        });
    if let Some((k, e)) = own_failure {
        verdict = Err(NoVerdict::OwnBladeCannotFly {
            segment: designs[k].segment.name.clone(),
            reason: super::limit::explain(mission, &designs[k].segment, cd0_value, &e),
        });
    }
    let fuel = match (&flights, variable) {
        (Some(flights), Some(variable)) => {
            let mut f = fuel_study(flights, variable, designed, &verdict);
            f.given = given
                .as_ref()
                .map(|b| flights.fly(FlownBlade::Given, Some(b)));
            Some(f)
        }
        _ => None,
    };
    let given_at: Option<Vec<Result<CrossValues, CrossFailure>>> = given
        .as_ref()
        .map(|b| designs.par_iter().map(|d| fly(d, b)).collect());
    let flown_in_fuel: Option<Vec<&FuelFlight>> = fuel.as_ref().map(|f| {
        std::iter::once(&f.variable)
            .chain(&f.designed)
            .chain(&f.best_fixed)
            .chain(&f.given)
            .collect()
    });
    let energy = energy_table(
        &designs,
        &results,
        &verdict,
        flown_in_fuel.as_deref(),
        given_at.as_deref(),
    );
    // The payoff from the energy table's totals: one definition of each figure.
    let totals = |blade: FlownBlade| {
        let e = energy.iter().find(|e| e.blade == blade)?;
        let total = if sfc.is_some() {
            e.fuel?
        } else {
            e.shaft_energy?
        };
        Some(Totals {
            total,
            shaft: e.shaft_energy?,
        })
    };
    let payoff = totals(FlownBlade::VariableTwist)
        .zip(totals(FlownBlade::BestFixed))
        .and_then(|(v, f)| super::payoff::of_mission(mission, cd0_value, &designs, v, f));
    let warnings = designs.iter().flat_map(segment_warnings).collect();
    // The mechanisms scored as the headline: flown through the mission like its
    // candidates, against its best fixed and variable-twist totals.
    let scoring = payoff.as_ref().and_then(|p| {
        Some(super::mechanisms::Scoring {
            flights: Flights {
                mission,
                cd0: cd0_value,
                designs: &designs,
                sfc: sfc.unwrap_or(0.0),
            },
            payoff: p,
            best_fixed: totals(FlownBlade::BestFixed)?,
            variable_twist: totals(FlownBlade::VariableTwist)?,
        })
    });
    let of = match &verdict {
        Ok(v) => super::authority::mechanisms_of_study(mission, &designs, v, scoring.as_ref()),
        Err(_) => super::authority::OfStudy {
            table: None,
            authority: None,
            failures: Vec::new(),
        },
    };
    Ok(Study {
        mechanisms: of.table,
        authority: of.authority,
        mechanism_failures: of.failures,
        mechanism_names: mission.mechanisms.iter().map(|m| m.name.clone()).collect(),
        variable_twist_mass: mission.variable_twist_mass,
        maps: None,
        warnings,
        name: mission.name.clone(),
        propeller: mission.propeller.clone(),
        options: mission.options,
        designs,
        cross,
        cd0,
        energy,
        verdict,
        fuel,
        payoff,
        objective: mission.objective,
        references: mission.references.clone(),
    })
}

/// The flights in fuel: the variable-twist blade's, each segment's blade's and the best
/// fixed blade's, which the verdict flew already (`Verdict::flight`) or, when it fell back
/// to its start blade, is that segment's blade's flight.
fn fuel_study(
    flights: &Flights<'_>,
    variable: FuelFlight,
    designed: Vec<FuelFlight>,
    verdict: &Result<Verdict, NoVerdict>,
) -> FuelStudy {
    let best_fixed = verdict.as_ref().ok().map(|v| {
        let beta = &v.fixed.blade.beta;
        v.flight
            .clone()
            .or_else(|| {
                let start = &designed[v.start_blade];
                (flights.designs[v.start_blade].design.blade.beta == *beta).then(|| FuelFlight {
                    blade: FlownBlade::BestFixed,
                    segments: start.segments.clone(),
                })
            })
            .unwrap_or_else(|| flights.fly(FlownBlade::BestFixed, Some(&v.fixed.blade)))
    });
    FuelStudy {
        sfc: flights.sfc,
        variable,
        designed,
        best_fixed,
        given: None,
    }
}
