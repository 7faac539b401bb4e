//! The rows of a mission study's tables, computed once from the study: the CSV, Parquet
//! and Markdown tables, the JSON and the terminal text all read these, so that they cannot
//! disagree about a number.

use crate::mission::CrossFailure;
use crate::mission::flight::{CrossValues, SegmentDesign};
use crate::mission::fuel::{FlownBlade, FuelFlight, SegmentFuel};
use crate::mission::study::Study;
use crate::report::twist_points;
use crate::units::{HORSEPOWER, KNOT, POUND_FORCE};
use serde::Serialize;

/// A blade's flight through a segment in fuel: the fuel it burns and the aircraft's mass
/// at the segment's start and end [kg] (the masses `None` without an aircraft).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FuelColumns {
    pub fuel_kg: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start_mass_kg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub end_mass_kg: Option<f64>,
}

impl FuelColumns {
    pub fn of(f: &SegmentFuel) -> Self {
        Self {
            fuel_kg: f.fuel,
            start_mass_kg: f.start_mass,
            end_mass_kg: f.end_mass,
        }
    }
}

/// One segment's optimum blade (the `designs` table, the JSON `segments`).
#[derive(Debug, Clone, Serialize)]
pub struct DesignRow {
    #[serde(rename = "name")]
    pub segment: String,
    pub kind: &'static str,
    pub design: &'static str,
    pub evaluate: &'static str,
    pub advance_ratio: f64,
    pub rpm: f64,
    pub altitude_m: f64,
    pub speed_kt: f64,
    /// Helical tip Mach number.
    pub tip_mach: f64,
    /// The wake model the segment is computed in (`light` or `displaced`).
    pub wake: crate::aero::strip::Wake,
    pub ct: f64,
    pub cp: f64,
    pub efficiency: f64,
    pub multiplier: f64,
    pub beta75_deg: f64,
    pub total_twist_deg: f64,
    /// The blade's activity factor per blade and the disc's solidity (the file's chord:
    /// the same for every design of a study).
    pub activity_factor: f64,
    pub solidity: f64,
    pub thrust_n: f64,
    #[serde(skip)]
    pub thrust_lbf: f64,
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
    /// Stall speed [kt] and airspeed over it, when the aircraft has a `cl_max`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stall_speed_kt: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stall_margin: Option<f64>,
    /// A loiter flown faster than its maximum-endurance speed, at the stall limit.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub speed_limited: bool,
    pub duration_s: Option<f64>,
    /// The variable-twist blade's flight through the segment, when fuel is burned.
    #[serde(flatten)]
    pub fuel: Option<FuelColumns>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub steps: Option<usize>,
    /// Why the variable-twist blade's flight fails here, when it does.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_note: Option<String>,
    /// Whether the study burns fuel (the fuel columns exist even where a flight failed).
    #[serde(skip)]
    pub burns_fuel: bool,
    /// `(x, beta(x) - beta(1))` [deg] from the hub to the tip.
    pub twist_deg: Vec<(f64, f64)>,
}

impl DesignRow {
    fn of(
        d: &SegmentDesign,
        hub_ratio: f64,
        flown: Option<Result<&SegmentFuel, &CrossFailure>>,
    ) -> Self {
        let burns_fuel = flown.is_some();
        let fuel_note = flown.and_then(|f| f.err()).map(ToString::to_string);
        let flown = flown.and_then(Result::ok);
        let j = d.model.advance_ratio();
        let c = d.design.coefficients;
        let (thrust, power) = d.dimensional(c);
        Self {
            segment: d.segment.name.clone(),
            kind: d.segment.kind.name(),
            design: d.objective.mode(),
            evaluate: d.segment.evaluate.name(),
            advance_ratio: j,
            rpm: d.segment.rpm,
            altitude_m: d.segment.altitude,
            speed_kt: d.airspeed() / KNOT,
            tip_mach: d.model.condition.tip_mach(d.model.propeller.diameter),
            wake: d.model.options.wake,
            ct: c.ct,
            cp: c.cp,
            efficiency: c.efficiency(j),
            multiplier: d.design.multiplier,
            beta75_deg: d.design.blade.beta_75.to_degrees(),
            total_twist_deg: d.design.blade.total_twist().to_degrees(),
            activity_factor: crate::optimize::chord::activity_factor(&d.model),
            solidity: crate::optimize::chord::solidity(&d.model),
            thrust_n: thrust,
            thrust_lbf: thrust / POUND_FORCE,
            power_hp: power / HORSEPOWER,
            power_kw: power / 1000.0,
            cl: d.flight.map(|f| f.cl),
            cd0: d.flight.map(|f| f.cd0),
            cdi: d.flight.map(|f| f.cdi),
            cd: d.flight.map(|f| f.cd),
            stall_speed_kt: d.flight.and_then(|f| f.stall_speed).map(|v| v / KNOT),
            stall_margin: d
                .flight
                .and_then(|f| f.stall_speed.map(|vs| f.airspeed / vs)),
            speed_limited: d.flight.is_some_and(|f| f.speed_limited),
            duration_s: d.segment.duration,
            fuel: flown.map(FuelColumns::of),
            steps: flown.map(|f| f.steps),
            burns_fuel,
            fuel_note,
            twist_deg: twist_points(&d.design.blade, hub_ratio),
        }
    }
}

/// One blade flown at one segment (the `cross` table, the JSON `cross`).
#[derive(Debug, Clone, Serialize)]
pub struct CrossRow {
    pub blade: String,
    pub segment: String,
    /// The constraint the blade meets there (`thrust` or `power`).
    #[serde(skip)]
    pub constraint: &'static str,
    pub feasible: bool,
    pub ct: Option<f64>,
    pub cp: Option<f64>,
    pub efficiency: Option<f64>,
    pub thrust_n: Option<f64>,
    #[serde(skip)]
    pub power_kw: Option<f64>,
    pub power_hp: Option<f64>,
    pub beta75_deg: Option<f64>,
    #[serde(skip)]
    pub shift_deg: Option<f64>,
    /// Differences from the segment's own blade there.
    #[serde(skip)]
    pub d_efficiency: Option<f64>,
    #[serde(skip)]
    pub d_power_hp: Option<f64>,
    #[serde(skip)]
    pub d_thrust_n: Option<f64>,
    /// The blade's own flight through the segment, when fuel is burned.
    #[serde(flatten)]
    pub fuel: Option<FuelColumns>,
    /// Why the blade cannot fly the segment.
    pub note: Option<String>,
}

/// The name of the best fixed blade in the tables.
pub const BEST_FIXED: &str = "best fixed";

impl CrossRow {
    /// Blade `blade` (named so) flown at segment `segment` with `result`; `fuel` is its fuel
    /// there in its own flight through the mission.
    fn of(
        study: &Study,
        blade: String,
        segment: usize,
        result: Result<&CrossValues, &CrossFailure>,
        fuel: Option<&SegmentFuel>,
    ) -> Self {
        let v = result.ok();
        let own = study.at(segment, segment).result.as_ref().ok();
        // A difference within the pitch solver's tolerance (1e-10 of the value) is the
        // segment's constraint, met: it is reported as 0, not as noise.
        let diff = |g: &dyn Fn(&CrossValues) -> f64| match (v, own) {
            (Some(v), Some(o)) => {
                let d = g(v) - g(o);
                Some(if d.abs() <= 1e-10 * g(o).abs() {
                    0.0
                } else {
                    d
                })
            }
            _ => None,
        };
        let design = &study.designs[segment].segment;
        Self {
            blade,
            segment: design.name.clone(),
            constraint: design.evaluate.name(),
            feasible: v.is_some(),
            ct: v.map(|v| v.coefficients.ct),
            cp: v.map(|v| v.coefficients.cp),
            efficiency: v.map(|v| v.efficiency),
            thrust_n: v.map(|v| v.thrust),
            power_kw: v.map(|v| v.power / 1000.0),
            power_hp: v.map(|v| v.power / HORSEPOWER),
            beta75_deg: v.map(|v| v.beta_75.to_degrees()),
            shift_deg: v.map(|v| v.shift.to_degrees()),
            d_efficiency: diff(&|v| v.efficiency),
            d_power_hp: diff(&|v| v.power / HORSEPOWER),
            d_thrust_n: diff(&|v| v.thrust),
            fuel: fuel.map(FuelColumns::of),
            note: result.err().map(ToString::to_string),
        }
    }

    /// Every cross-evaluation row: each segment's blade, then the best fixed blade.
    fn all(study: &Study) -> Vec<Self> {
        let fuel = study.fuel.as_ref();
        // With fuel, a blade flies a segment when it does at the design point and in its
        // own flight through the mission (a segment never reached keeps the former).
        let row = |blade: String,
                   k: usize,
                   result: Result<&CrossValues, &CrossFailure>,
                   flight: Option<&FuelFlight>| {
            let flown = flight.map(|f| f.segments[k].as_ref());
            let result = match (result, flown) {
                (Ok(_), Some(Err(e))) if !e.is_not_reached() => Err(e),
                (r, _) => r,
            };
            Self::of(study, blade, k, result, flown.and_then(Result::ok))
        };
        let mut rows: Vec<Self> = study
            .cross
            .iter()
            .map(|p| {
                row(
                    study.designs[p.blade].segment.name.clone(),
                    p.segment,
                    p.result.as_ref(),
                    fuel.map(|f| &f.designed[p.blade]),
                )
            })
            .collect();
        if let Ok(v) = &study.verdict {
            let flight = fuel.and_then(|f| f.best_fixed.as_ref());
            rows.extend(
                v.fixed_at
                    .iter()
                    .enumerate()
                    .map(|(k, r)| row(BEST_FIXED.into(), k, r.as_ref(), flight)),
            );
        }
        rows
    }
}

/// Mission energy of one blade (the `energy` table, the JSON `energy`).
#[derive(Debug, Clone, Serialize)]
pub struct EnergyRow {
    /// The blade's design segment, or `variable twist`.
    pub blade: String,
    /// The same, as the energy table labels it (`fixed: dash`).
    #[serde(skip)]
    pub label: String,
    pub feasible: bool,
    /// Mission shaft and lost energy [J]; null where the blade cannot fly the mission.
    pub shaft_energy_j: Option<f64>,
    pub lost_energy_j: Option<f64>,
    /// Mission fuel [kg], when fuel is burned (null where the blade cannot fly it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fuel_kg: Option<Option<f64>>,
}

/// One station of one segment's optimum blade, at its design condition (the blade a
/// designer hands on: its spanwise lift coefficient, angle of attack, Mach and Reynolds
/// numbers): the rows of the `design_stations` table and of JSON `design_stations`.
#[derive(Debug, Clone, Serialize)]
pub struct DesignStationRow {
    pub segment: String,
    #[serde(flatten)]
    pub station: crate::analysis::StationRow,
}

impl DesignStationRow {
    /// Every station of every segment's design, in segment order, each design at the wake
    /// it sheds (a design whose wake cannot be rebuilt, which the study's own flights have
    /// already rebuilt, has no rows).
    fn all(study: &Study) -> Vec<Self> {
        study
            .designs
            .iter()
            .flat_map(|d| {
                let stations = d.design_model().map_or(Vec::new(), |model| {
                    crate::analysis::BladePerformance::evaluate(&model, &d.design.blade).stations
                });
                stations.into_iter().map(|station| Self {
                    segment: d.segment.name.clone(),
                    station,
                })
            })
            .collect()
    }
}

/// A candidate blade's name in the tables and JSON (`variable twist`, a segment's name,
/// `best fixed`, `given`, a mechanism's name) and its label in the energy table
/// (`fixed: dash`).
pub fn blade_names(study: &Study, blade: FlownBlade) -> (String, String) {
    match blade {
        FlownBlade::VariableTwist => ("variable twist".to_string(), "variable twist".to_string()),
        FlownBlade::BestFixed => (BEST_FIXED.to_string(), BEST_FIXED.to_string()),
        FlownBlade::Designed(b) => {
            let name = &study.designs[b].segment.name;
            (name.clone(), format!("fixed: {name}"))
        }
        FlownBlade::Given => ("given".to_string(), "given (the file's blade)".to_string()),
        FlownBlade::Mechanism(i) => {
            let name = study.mechanism_name(i);
            (name.clone(), format!("mechanism: {name}"))
        }
    }
}

/// One candidate blade through one take-off segment (the `takeoff` table, JSON `takeoff`),
/// brake release to the screen height; every figure null where the blade cannot take the
/// aircraft off (`note` says why).
#[derive(Debug, Clone, Serialize)]
pub struct TakeoffRow {
    /// Named as in `energy`.
    pub blade: String,
    /// As the energy table labels it.
    #[serde(skip)]
    pub label: String,
    pub segment: String,
    /// Thrust at brake release [N].
    pub static_thrust_n: Option<f64>,
    pub ground_roll_m: Option<f64>,
    /// Lift-off to the screen height.
    pub air_distance_m: Option<f64>,
    /// Ground roll plus air distance.
    pub takeoff_distance_m: Option<f64>,
    pub liftoff_speed_kt: Option<f64>,
    /// Brake release to lift-off [s].
    pub ground_time_s: Option<f64>,
    /// Brake release to the screen height [s].
    pub time_s: Option<f64>,
    /// `sfc P t` [kg], when fuel is burned.
    pub fuel_kg: Option<f64>,
    /// No longer than the segment's `max_takeoff_distance` (null: none given, or no run).
    pub meets_max_distance: Option<bool>,
    pub note: Option<String>,
}

impl TakeoffRow {
    fn all(study: &Study) -> Vec<Self> {
        let sfc = study.fuel.as_ref().map(|f| f.sfc);
        study
            .takeoff
            .iter()
            .map(|t| {
                let (blade, label) = blade_names(study, t.blade);
                let design = &study.designs[t.segment];
                let run = t.run.as_ref().ok();
                let of = |f: &dyn Fn(&crate::mission::takeoff::TakeoffRun) -> f64| run.map(f);
                Self {
                    blade,
                    label,
                    segment: design.segment.name.clone(),
                    static_thrust_n: of(&|r| r.static_thrust),
                    ground_roll_m: of(&|r| r.ground_roll),
                    air_distance_m: of(&|r| r.air_distance),
                    takeoff_distance_m: of(&|r| r.distance()),
                    liftoff_speed_kt: of(&|r| r.liftoff_speed / crate::units::KNOT),
                    ground_time_s: of(&|r| r.ground_time),
                    time_s: of(&|r| r.time),
                    fuel_kg: sfc
                        .zip(design.available_power)
                        .and_then(|(sfc, p)| of(&|r| sfc * p * r.time)),
                    meets_max_distance: t.meets_field,
                    note: t.run.as_ref().err().map(|e| e.to_string()),
                }
            })
            .collect()
    }
}

/// Every row of a study.
#[derive(Debug, Clone)]
pub struct Rows {
    pub designs: Vec<DesignRow>,
    /// Each design's stations (`DesignStationRow`).
    pub design_stations: Vec<DesignStationRow>,
    pub cross: Vec<CrossRow>,
    pub energy: Vec<EnergyRow>,
    /// Published values beside the study's (`[[reference]]`).
    pub references: Vec<super::references::ReferenceRow>,
    /// Every candidate through each take-off.
    pub takeoff: Vec<TakeoffRow>,
}

impl Rows {
    pub fn of(study: &Study) -> Self {
        let hub = study.propeller.hub_ratio;
        Self {
            designs: study
                .designs
                .iter()
                .enumerate()
                .map(|(k, d)| {
                    let flown = study.fuel.as_ref().map(|f| f.variable.segments[k].as_ref());
                    DesignRow::of(d, hub, flown)
                })
                .collect(),
            cross: CrossRow::all(study),
            design_stations: DesignStationRow::all(study),
            references: super::references::rows(study),
            takeoff: TakeoffRow::all(study),
            energy: study
                .energy
                .iter()
                .map(|e| {
                    let (blade, label) = blade_names(study, e.blade);
                    EnergyRow {
                        blade,
                        label,
                        feasible: e.feasible,
                        shaft_energy_j: e.shaft_energy,
                        lost_energy_j: e.lost_energy,
                        fuel_kg: study.fuel.is_some().then_some(e.fuel),
                    }
                })
                .collect(),
        }
    }
}

/// The unit of a mission's losses: energy when the mission is timed, else power (every
/// segment counts one second); "weighted" when some segment's weighting is not 1, since the
/// losses are then durations times weightings, not plain energies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LossUnit {
    KilowattHour,
    Kilowatt,
    WeightedKilowattHour,
    WeightedKilowatt,
}

impl LossUnit {
    pub fn of(study: &Study) -> Self {
        let weighted = study.designs.iter().any(|d| d.segment.weighting != 1.0);
        match (study.is_timed(), weighted) {
            (true, false) => LossUnit::KilowattHour,
            (false, false) => LossUnit::Kilowatt,
            (true, true) => LossUnit::WeightedKilowattHour,
            (false, true) => LossUnit::WeightedKilowatt,
        }
    }

    /// SI units (J or W) per unit.
    pub const fn scale(self) -> f64 {
        match self {
            LossUnit::KilowattHour | LossUnit::WeightedKilowattHour => 3.6e6,
            LossUnit::Kilowatt | LossUnit::WeightedKilowatt => 1000.0,
        }
    }

    /// The suffix of column names (`_kwh`, `_kw`, `_weighted_kwh`, `_weighted_kw`).
    pub fn column_suffix(self) -> &'static str {
        match self {
            LossUnit::KilowattHour => "kwh",
            LossUnit::Kilowatt => "kw",
            LossUnit::WeightedKilowattHour => "weighted_kwh",
            LossUnit::WeightedKilowatt => "weighted_kw",
        }
    }

    /// The unit as prose.
    pub fn prose(self) -> &'static str {
        match self {
            LossUnit::KilowattHour => "kWh",
            LossUnit::Kilowatt => "kW (one second per segment)",
            LossUnit::WeightedKilowattHour => "weighted kWh (duration times weighting)",
            LossUnit::WeightedKilowatt => "weighted kW (one second per segment, times weighting)",
        }
    }
}
