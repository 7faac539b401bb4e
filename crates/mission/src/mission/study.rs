//! The mission study: one optimum blade per segment, then every blade flown at every
//! segment, re-pitched to meet that segment's constraint (`docs/model.md` §§7-8), the
//! verdict, every candidate scored as flown, and the mechanisms: a pipeline of stages
//! ([`run`]; the first two in `super::designs`).

pub use super::designs::{Cd0Source, CrossPoint, Designed, cross_evaluation, designs};
use super::energy::energy_table;
pub use super::energy::{Energy, energy_of};
use super::flight::{CrossValues, SegmentDesign, fly};
use super::fuel::{Flights, FlownBlade, FuelFlight};
use super::payoff::{Payoff, Totals};
use super::verdict::{self, AsFlown, Failure, Verdict};
use super::{CrossFailure, Mission, MissionError, MissionObjective, NoVerdict};
use crate::aero::warning::{HIGH_AIRCRAFT_LIFT, Warning};
use rayon::prelude::*;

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

impl FuelStudy {
    /// Every candidate's flight: variable twist, each segment's blade, the best fixed blade
    /// and the file's own, in that order.
    pub fn flights(&self) -> Vec<&FuelFlight> {
        std::iter::once(&self.variable)
            .chain(&self.designed)
            .chain(&self.best_fixed)
            .chain(&self.given)
            .collect()
    }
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
    /// Every candidate through each take-off segment (`mission::takeoff`): variable twist
    /// (the segment's own blade), each segment's blade, the best fixed blade and the file's
    /// own; empty without a take-off.
    pub takeoff: Vec<super::takeoff::candidates::TakeoffRow>,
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

/// Runs the study as a pipeline of stages, each with a typed output and no call-backs:
/// designs ([`designs`]: dashes first, since they fix CD0; with fuel, the variable-twist
/// blade's flight and the weight-dependent segments redesigned at its weights) -> the
/// cross-evaluation ([`cross_evaluation`]) -> every designed blade's flight -> the verdict
/// ([`verdict_of`]) -> the scoring as flown ([`scored`]: fuel, energy table, payoff) -> the
/// mechanisms (`authority::mechanisms_of_study`). Maps are the last stage, on demand
/// (`Study::with_maps`). Results do not depend on the number of threads: every pair and
/// flight is computed independently and collected in order.
pub fn run(mission: &Mission) -> Result<Study, MissionError> {
    run_with_progress(mission, &|_| {})
}

/// The stages of a study ([`run`]), in order, as it reports them to a progress bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyStage {
    /// Each segment's optimum blade (and with fuel, the variable-twist blade's flight).
    Designs,
    /// Every designed blade flown at every segment.
    CrossEvaluation,
    /// Each designed blade flown through the mission.
    Flights,
    /// The best fixed blade and the verdict.
    Verdict,
    /// The candidates scored as flown (fuel, energy, the break-even mass).
    Scoring,
    /// The mechanisms, and their authority curves where asked.
    Mechanisms,
}

impl StudyStage {
    /// Every stage, in the order a study runs them.
    pub const ALL: [StudyStage; 6] = [
        StudyStage::Designs,
        StudyStage::CrossEvaluation,
        StudyStage::Flights,
        StudyStage::Verdict,
        StudyStage::Scoring,
        StudyStage::Mechanisms,
    ];
}

/// [`run`], calling `starting(stage)` as each stage begins.
pub fn run_with_progress(
    mission: &Mission,
    starting: &(dyn Fn(StudyStage) + Sync),
) -> Result<Study, MissionError> {
    starting(StudyStage::Designs);
    let Designed {
        designs,
        cd0,
        variable,
    } = designs(mission)?;
    let cd0_value = cd0.as_ref().map(|c| c.0);
    starting(StudyStage::CrossEvaluation);
    let cross = cross_evaluation(&designs);
    let results: Vec<Result<CrossValues, CrossFailure>> =
        cross.iter().map(|p| p.result.clone()).collect();
    let stage = Stage {
        mission,
        designs: &designs,
        cd0: cd0_value,
        flights: mission.sfc().map(|sfc| Flights {
            mission,
            cd0: cd0_value,
            designs: &designs,
            sfc,
        }),
    };
    // Each segment's blade flown through the mission (fuel), before the verdict: only a
    // blade that flies it as flown may be the best fixed blade's start.
    starting(StudyStage::Flights);
    let designed: Vec<FuelFlight> = stage.flights.as_ref().map_or_else(Vec::new, |f| {
        designs
            .par_iter()
            .enumerate()
            .map(|(b, d)| f.fly(FlownBlade::Designed(b), Some(&d.design.blade)))
            .collect()
    });
    starting(StudyStage::Verdict);
    let verdict = verdict_of(&stage, &results, variable.as_ref(), &designed);
    starting(StudyStage::Scoring);
    let Scored {
        fuel,
        energy,
        payoff,
    } = scored(&stage, &results, &verdict, variable, designed);
    let takeoff = takeoff_table(mission, &designs, cd0_value, &verdict, fuel.as_ref());
    // The mechanisms scored as the headline: flown through the mission like its
    // candidates, against its best fixed and variable-twist totals.
    let totals = |blade| totals_of(&energy, blade, mission.sfc().is_some());
    let scoring = payoff.as_ref().and_then(|p| {
        Some(super::mechanisms::Scoring {
            flights: Flights {
                mission,
                cd0: cd0_value,
                designs: &designs,
                sfc: mission.sfc().unwrap_or(0.0),
            },
            payoff: p,
            best_fixed: totals(FlownBlade::BestFixed)?,
            variable_twist: totals(FlownBlade::VariableTwist)?,
        })
    });
    starting(StudyStage::Mechanisms);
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
        takeoff,
        warnings: designs.iter().flat_map(segment_warnings).collect(),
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

/// Every candidate through the take-off segments (`takeoff::candidates::table`): the variable-twist
/// blade (each take-off's own optimum), each segment's blade, the best fixed blade and the
/// propeller file's own blade, at the aircraft's take-off weight.
fn takeoff_table(
    mission: &Mission,
    designs: &[SegmentDesign],
    cd0: Option<f64>,
    verdict: &Result<Verdict, NoVerdict>,
    fuel: Option<&FuelStudy>,
) -> Vec<super::takeoff::candidates::TakeoffRow> {
    let Some(own) = designs.iter().find(|d| d.takeoff.is_some()) else {
        return Vec::new();
    };
    let given = mission
        .propeller
        .beta
        .as_ref()
        .and_then(|_| own.model.table_blade().ok());
    let mut candidates: Vec<(FlownBlade, &crate::aero::strip::Blade)> =
        vec![(FlownBlade::VariableTwist, &own.design.blade)];
    candidates.extend(
        designs
            .iter()
            .enumerate()
            .map(|(b, d)| (FlownBlade::Designed(b), &d.design.blade)),
    );
    if let Ok(v) = verdict {
        candidates.push((FlownBlade::BestFixed, &v.fixed.blade));
    }
    if let Some(g) = &given {
        candidates.push((FlownBlade::Given, g));
    }
    // With fuel every candidate flew its run in its own flight, from the take-off weight.
    let flights: Vec<&FuelFlight> = fuel.map_or_else(Vec::new, FuelStudy::flights);
    super::takeoff::candidates::table(mission, designs, cd0, &candidates, &flights)
}

/// The verdict (`verdict::verdict`) from the designs, their cross-evaluation and, with
/// fuel, the flights; none where the variable-twist blade cannot fly the mission as flown
/// (the answer then says how far the engine's power goes).
fn verdict_of(
    stage: &Stage<'_>,
    results: &[Result<CrossValues, CrossFailure>],
    variable: Option<&FuelFlight>,
    designed: &[FuelFlight],
) -> Result<Verdict, NoVerdict> {
    let (mission, designs) = (stage.mission, stage.designs);
    let n = designs.len();
    let designed_failures: Vec<Option<Failure>> =
        designed.iter().map(FuelFlight::first_failure).collect();
    let as_flown = AsFlown {
        solver: &crate::optimize::multipoint::ProjectedNewton::default(),
        designed: &designed_failures,
        flights: stage.flights.as_ref(),
        variable,
        field_length: field_length(mission, designs, stage.cd0),
    };
    let verdict = verdict::verdict(designs, results, mission.objective, &as_flown);
    let own_failure = variable
        .and_then(FuelFlight::first_failure)
        .or_else(|| (0..n).find_map(|k| results[k * n + k].as_ref().err().map(|e| (k, e.clone()))));
    match own_failure {
        Some((k, e)) => Err(NoVerdict::OwnBladeCannotFly {
            segment: designs[k].segment.name.clone(),
            reason: super::limit::explain(mission, &designs[k].segment, stage.cd0, &e),
        }),
        None => verdict,
    }
}

/// The field length a take-off sets (`max_takeoff_distance`), with the aircraft on its
/// field at the take-off weight.
fn field_length(
    mission: &Mission,
    designs: &[SegmentDesign],
    cd0: Option<f64>,
) -> Option<verdict::FieldLength> {
    let (aircraft, cd0) = (mission.aircraft.as_ref()?, cd0?);
    designs.iter().enumerate().find_map(|(k, d)| {
        Some(verdict::FieldLength {
            segment: k,
            limit: d.segment.takeoff?.max_distance?,
            field: d.segment.takeoff_field(aircraft, cd0)?,
        })
    })
}

/// What the stages after the designs share: the mission, its designs, the aircraft's CD0
/// and, with fuel, the mission's flights.
struct Stage<'a> {
    mission: &'a Mission,
    designs: &'a [SegmentDesign],
    cd0: Option<f64>,
    flights: Option<Flights<'a>>,
}

/// The scoring stage's output: the flights in fuel, the energy table and the payoff.
struct Scored {
    fuel: Option<FuelStudy>,
    energy: Vec<Energy>,
    payoff: Option<Payoff>,
}

/// A candidate's total in the headline's measure (fuel with an `sfc`, else shaft energy)
/// and its shaft energy, from the energy table.
fn totals_of(energy: &[Energy], blade: FlownBlade, in_fuel: bool) -> Option<Totals> {
    let e = energy.iter().find(|e| e.blade == blade)?;
    Some(Totals {
        total: if in_fuel { e.fuel? } else { e.shaft_energy? },
        shaft: e.shaft_energy?,
    })
}

/// Every candidate scored as flown: the flights in fuel (with the propeller file's own
/// blade, `given`, when it carries one), the energy table, and the payoff from the energy
/// table's totals (one definition of each figure).
fn scored(
    stage: &Stage<'_>,
    results: &[Result<CrossValues, CrossFailure>],
    verdict: &Result<Verdict, NoVerdict>,
    variable: Option<FuelFlight>,
    designed: Vec<FuelFlight>,
) -> Scored {
    let (mission, designs) = (stage.mission, stage.designs);
    let given = mission
        .propeller
        .beta
        .as_ref()
        .and_then(|_| designs.first()?.model.table_blade().ok());
    let fuel = stage
        .flights
        .as_ref()
        .zip(variable)
        .map(|(flights, variable)| {
            let mut f = fuel_study(flights, variable, designed, verdict);
            f.given = given
                .as_ref()
                .map(|b| flights.fly(FlownBlade::Given, Some(b)));
            f
        });
    let given_at: Option<Vec<Result<CrossValues, CrossFailure>>> = given
        .as_ref()
        .map(|b| designs.par_iter().map(|d| fly(d, b)).collect());
    let flown_in_fuel: Option<Vec<&FuelFlight>> = fuel.as_ref().map(FuelStudy::flights);
    let energy = energy_table(
        designs,
        results,
        verdict,
        flown_in_fuel.as_deref(),
        given_at.as_deref(),
    );
    let in_fuel = mission.sfc().is_some();
    let payoff = totals_of(&energy, FlownBlade::VariableTwist, in_fuel)
        .zip(totals_of(&energy, FlownBlade::BestFixed, in_fuel))
        .and_then(|(v, f)| super::payoff::of_mission(mission, stage.cd0, designs, v, f));
    Scored {
        fuel,
        energy,
        payoff,
    }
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
