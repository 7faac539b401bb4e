//! The mission layer (`docs/model.md` §§7-8): an aircraft and its flight segments become thrust
//! or power constraints; one blade is optimised per segment and every blade is flown at
//! every segment.
//!
//! - [`aircraft`]: the aircraft's drag polar and the maximum-endurance condition.
//! - [`file`]: the mission file (TOML) and its validation.
//! - [`flight`]: a segment with its optimum blade; any blade flown there.
//! - [`fuel`]: every blade flown through the mission in steps, burning fuel.
//! - [`limit`]: the highest speed or climb rate the engine's power allows.
//! - [`payoff`]: the saving as flown, in fuel or shaft energy, and the break-even
//!   mechanism mass.
//! - `point`: a segment's operating point at one weight, and its optimum there.
//! - [`study`]: designs, cross-evaluation and mission energy.
//! - [`takeoff`]: the take-off run, brake release to the screen height, and every
//!   candidate through it.
//! - [`verdict`]: the best fixed blade against variable twist.

pub mod aircraft;
pub mod authority;
pub mod designs;
pub mod energy;
mod error;
pub mod fields;
pub mod file;
pub mod flight;
pub mod fuel;
pub mod limit;
pub mod maps;
pub mod mechanism_file;
pub mod mechanisms;
pub mod payoff;
mod point;
pub mod reference;
mod segment_file;
pub mod study;
pub mod takeoff;
pub mod verdict;

pub use aircraft::{Aircraft, FlightState};
pub use error::{CrossFailure, MissionError, NoVerdict};

use crate::aero::strip::ModelOptions;
use crate::propeller::Propeller;

/// What a segment is, and so which optimum its blade is designed for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SegmentKind {
    /// Speed and power given: maximum thrust at that power; the thrust is the drag and
    /// fixes the aircraft's `CD0`.
    Dash,
    /// Maximum endurance: `CL^2/(pi e AR) = 3 CD0` gives the airspeed and the drag;
    /// minimum power at that thrust.
    Loiter,
    /// Power (or `CP`) given: maximum thrust at that power (the paper's Table 2).
    Power,
    /// Thrust (or `CT`, or the aircraft's level-flight drag) given: minimum power.
    Thrust,
    /// Unconstrained maximum efficiency.
    MaxEfficiency,
    /// Climb at an airspeed: thrust = drag + W sin(gamma), minimum power.
    Climb,
    /// Level flight at an airspeed (thrust = drag), minimum power; a `distance` may give
    /// the duration.
    Cruise,
    /// The take-off run from brake release to the screen height (`takeoff`): maximum
    /// thrust at the engine's power at the ground roll's mean-acceleration speed, and every
    /// blade flown through the run.
    Takeoff,
}

crate::named!(SegmentKind {
    Dash => "dash",
    Loiter => "loiter",
    Power => "power",
    Thrust => "thrust",
    MaxEfficiency => "max-efficiency",
    Climb => "climb",
    Cruise => "cruise",
    Takeoff => "takeoff",
});

/// The constraint under which other blades are flown at a segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CrossConstraint {
    /// Re-pitch to the segment's thrust; compare power.
    Thrust,
    /// Re-pitch to the segment's power; compare thrust.
    Power,
}

crate::named!(CrossConstraint {
    Thrust => "thrust",
    Power => "power",
});

/// How a segment's airspeed is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Airspeed {
    /// Airspeed [m/s].
    Speed(f64),
    AdvanceRatio(f64),
    /// The maximum-endurance airspeed (loiter).
    Endurance,
    /// The take-off's design speed, `V_LOF/sqrt(2)` of the aircraft at its weight
    /// (`takeoff::Field::design_speed`).
    Takeoff,
}

/// A power requirement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PowerSpec {
    /// Shaft power [W].
    Power(f64),
    Coefficient(f64),
    /// The engine's power available at the segment's altitude (a take-off).
    Available,
}

/// A thrust requirement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThrustSpec {
    /// Thrust [N].
    Thrust(f64),
    Coefficient(f64),
    /// The aircraft's drag in level flight at the segment's airspeed.
    LevelFlight,
    /// The aircraft's drag at maximum endurance (loiter).
    Endurance,
    /// The drag in level flight plus `W sin(gamma)` (climb), `sin_gamma` given.
    Climb {
        sin_gamma: f64,
    },
}

/// One flight segment, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    pub name: String,
    pub kind: SegmentKind,
    pub airspeed: Airspeed,
    pub rpm: f64,
    /// Geometric altitude [m].
    pub altitude: f64,
    pub power: Option<PowerSpec>,
    pub thrust: Option<ThrustSpec>,
    /// Time spent in the segment [s], for mission energy.
    pub duration: Option<f64>,
    /// The constraint other blades meet here.
    pub evaluate: CrossConstraint,
    /// The segment's factor in the mission's lost energy (default 1; not the aircraft's
    /// weight).
    pub weighting: f64,
    /// Integration steps when fuel is burned (`None`: steps of at most 10 minutes).
    pub steps: Option<usize>,
    /// A take-off's run (`kind = "takeoff"`), with `cl_max` resolved.
    pub takeoff: Option<takeoff::TakeoffSpec>,
}

/// Words that segments and mechanisms may not be named, in any case: names become table
/// columns, rows, sweep prefixes and blade files beside these (the candidate blades' and
/// the mechanism table's own rows among them; issue 39, item 6).
pub const RESERVED_NAMES: [&str; 9] = [
    "segment",
    "aircraft",
    "mission",
    "best fixed",
    "best-fixed",
    "best fixed blade",
    "variable twist",
    "ideal variable twist",
    "given",
];

/// Whether `name` is one of [`RESERVED_NAMES`] (without case or surrounding blanks).
pub fn is_reserved_name(name: &str) -> bool {
    RESERVED_NAMES.contains(&name.trim().to_lowercase().as_str())
}

/// The longest default integration step of a timed segment [s] when fuel is burned.
pub const DEFAULT_STEP: f64 = 600.0;

/// The most fuel-integration steps a segment may have. The midpoint rule's error falls as
/// `1/steps^2`: on the ISR patrol's 3-hour loiter, 1000 steps give the mission fuel within
/// 1e-8 of 10000 steps' (and the saving within 1e-9 kg), while each step costs an optimum
/// and a re-pitch of every blade in every flight (10000 steps took 4 s).
pub const MAX_STEPS: usize = 1000;

impl Segment {
    /// The number of integration steps of this segment when fuel is burned: as given, or
    /// steps of at most [`DEFAULT_STEP`], and never more than [`MAX_STEPS`] (a segment
    /// longer than 1000 default steps, about 167 h, takes longer steps: the work and the
    /// memory of a flight stay bounded whatever its length); 0 for an untimed segment.
    pub fn step_count(&self) -> usize {
        match self.duration {
            None => 0,
            Some(t) if t <= 0.0 => 0,
            Some(t) => self.steps.unwrap_or_else(|| {
                ((t / DEFAULT_STEP).ceil().min(MAX_STEPS as f64) as usize).max(1)
            }),
        }
    }

    /// Whether the segment's thrust or airspeed follows from the aircraft's weight
    /// (level flight, maximum endurance, climb).
    pub fn depends_on_weight(&self) -> bool {
        matches!(
            self.thrust,
            Some(ThrustSpec::LevelFlight | ThrustSpec::Endurance | ThrustSpec::Climb { .. })
        ) || self.airspeed == Airspeed::Endurance
    }

    /// The take-off's field for `aircraft` (at the weight it has there) with zero-lift
    /// drag `cd0` (`None`: not a take-off segment).
    pub fn takeoff_field(&self, aircraft: &Aircraft, cd0: f64) -> Option<takeoff::Field> {
        let spec = self.takeoff?;
        let density = crate::atmosphere::Atmosphere::at(self.altitude)
            .ok()?
            .density;
        Some(takeoff::Field::new(aircraft, cd0, density, spec))
    }
}

/// The engine: its rated shaft power at sea level and how it lapses with altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Engine {
    /// Rated power at sea level [W].
    pub max_power: f64,
    /// Available power `max_power (rho/rho0)^lapse_exponent` (0: flat rated).
    pub lapse_exponent: f64,
    /// Brake specific fuel consumption [kg/J], when fuel is counted.
    pub sfc: Option<f64>,
}

impl Engine {
    /// The power available [W] at density `density` (ISA sea level 1.225 kg/m3).
    pub fn available_power(&self, density: f64) -> f64 {
        self.max_power * (density / crate::atmosphere::SEA_LEVEL_DENSITY).powf(self.lapse_exponent)
    }
}

/// Whether a mission's energy is counted in time: true when some segment has a
/// duration (otherwise every segment counts one second).
pub fn is_timed<'a>(segments: impl IntoIterator<Item = &'a Segment>) -> bool {
    segments.into_iter().any(|s| s.duration.is_some())
}

/// What the best fixed blade is designed for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MissionObjective {
    /// The least lost energy `sum w t (P - T V)` (the paper's).
    #[default]
    LostEnergy,
    /// The least fuel (needs the engine's `sfc`).
    Fuel,
}

crate::named!(MissionObjective {
    LostEnergy => "lost-energy",
    Fuel => "fuel",
});

/// A mission: the propeller, the aircraft (optional), the segments and the model options.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    pub name: String,
    pub propeller: Propeller,
    pub aircraft: Option<Aircraft>,
    /// The engine's power limit, when the file gives one.
    pub engine: Option<Engine>,
    pub segments: Vec<Segment>,
    pub options: ModelOptions,
    /// What the best fixed blade is designed for.
    pub objective: MissionObjective,
    /// The units the file is written in (from the first segment's altitude: ft is US
    /// customary, m or km SI), in which the terminal shows results by default.
    pub units: crate::units::UnitSystem,
    /// Published values to set beside the study's (`[[reference]]`).
    pub references: Vec<reference::Reference>,
    /// The extra mass [kg] of a variable-twist mechanism (`[variable_twist] mass`), flown
    /// with the variable-twist blade for the net saving.
    pub variable_twist_mass: Option<f64>,
    /// Variable-geometry mechanisms to set against the bounds (`[[mechanism]]`).
    pub mechanisms: Vec<mechanism_file::MechanismSpec>,
    /// The limits [rad] at which every mechanism is evaluated besides its own (an
    /// authority curve, `mission --authority`); rising, empty by default.
    pub authority: Vec<f64>,
}

impl Mission {
    /// The engine's specific fuel consumption [kg/J], when the mission burns fuel.
    pub fn sfc(&self) -> Option<f64> {
        self.engine.and_then(|e| e.sfc)
    }
}
