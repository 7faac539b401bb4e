//! Warnings: results that the model computes but that a reader should look at twice,
//! because they lie where the model is least trustworthy. They never stop a run; every
//! command's output carries them (`warnings` in JSON, stderr for tables, `report.md`).

use super::strip::StripModel;

/// Largest `|Cl|` before a station is flagged: beyond it real sections approach stall,
/// which the quartic polar does not model.
pub const HIGH_LIFT: f64 = 1.5;
/// Helical tip Mach number above which the tip is flagged (strong drag rise, shocks).
pub const HIGH_TIP_MACH: f64 = 0.9;
/// Loading `CT/J^2 = T/(rho V^2 D^2)` above which a result of the light-loading wake is
/// flagged: there its CT is low by up to 3% and more against a free wake (`docs/model.md` §4d).
pub const HEAVY_LOADING: f64 = 0.1;
/// Aircraft lift coefficient above which a loiter or level-flight segment is flagged
/// (near stall for an unflapped wing).
pub const HIGH_AIRCRAFT_LIFT: f64 = 1.5;

/// One warning.
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// A section above Korn's drag-divergence Mach number.
    DragDivergence { x: f64, mach: f64, mdd: f64 },
    /// A section lift coefficient beyond [`HIGH_LIFT`].
    HighLift { x: f64, cl: f64 },
    /// A section beyond its stall bounds (parametric sections).
    Stalled { x: f64, cl: f64 },
    /// A section at a stall bound (the optimiser's limit; parametric sections).
    AtLiftBound { x: f64, cl: f64 },
    /// A station's Reynolds number outside the range of its polar files (clamped).
    ReynoldsOutsideTable {
        x: f64,
        reynolds: f64,
        lo: f64,
        hi: f64,
    },
    /// A station beyond its table's angles (Viterna-Corrigan extrapolation).
    BeyondTable { x: f64, alpha_deg: f64 },
    /// The light-loading wake at a loading `CT/J^2` above [`HEAVY_LOADING`].
    LightWakeLoaded { loading: f64 },
    /// A helical tip Mach number beyond [`HIGH_TIP_MACH`].
    TipMach { mach: f64 },
    /// A polar file that held some angles twice or more (two sweeps of one XFOIL run
    /// meeting at their start): their rows were averaged.
    AveragedAngles { file: String, angles: Vec<f64> },
    /// An aircraft lift coefficient beyond [`HIGH_AIRCRAFT_LIFT`] in a segment.
    AircraftLift { segment: String, cl: f64 },
    /// A loiter flown at the least airspeed the aircraft's limits allow, faster than its
    /// maximum-endurance speed.
    LoiterSpeedLimited {
        segment: String,
        speed_kt: f64,
        stall_kt: f64,
    },
    /// A station warning that holds at `count` of the blade's `stations` stations, from the
    /// first one's `x` (whose figures `first` gives) out to `last_x`.
    Stations {
        first: Box<Warning>,
        count: usize,
        stations: usize,
        first_x: f64,
        last_x: f64,
    },
    /// A warning of one segment of a mission.
    InSegment {
        segment: String,
        warning: Box<Warning>,
    },
}

impl Warning {
    /// A short code of the warning's kind, `SEGMENT:` before it for a segment's, for the
    /// columns of a sweep (whose summary gives each code's text once): `drag-divergence`,
    /// `high-lift`, `stalled`, `at-lift-bound`, `reynolds-outside-polars`,
    /// `beyond-polar-table`, `tip-mach`, `light-wake-loaded`, `aircraft-cl`, `loiter-speed-limited`.
    pub fn code(&self) -> String {
        match self {
            Warning::DragDivergence { .. } => "drag-divergence".into(),
            Warning::HighLift { .. } => "high-lift".into(),
            Warning::Stalled { .. } => "stalled".into(),
            Warning::AtLiftBound { .. } => "at-lift-bound".into(),
            Warning::ReynoldsOutsideTable { .. } => "reynolds-outside-polars".into(),
            Warning::BeyondTable { .. } => "beyond-polar-table".into(),
            Warning::TipMach { .. } => "tip-mach".into(),
            Warning::LightWakeLoaded { .. } => "light-wake-loaded".into(),
            Warning::AveragedAngles { .. } => "polar-angles-averaged".into(),
            Warning::AircraftLift { segment, .. } => format!("{segment}:aircraft-cl"),
            Warning::LoiterSpeedLimited { segment, .. } => {
                format!("{segment}:loiter-speed-limited")
            }
            Warning::Stations { first, .. } => first.code(),
            Warning::InSegment { segment, warning } => format!("{segment}:{}", warning.code()),
        }
    }
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::DragDivergence { x, mach, mdd } => {
                // As many decimals (3 to 6) as it takes for the two Mach numbers to differ.
                let d = (3..=6)
                    .find(|&d| format!("{mach:.d$}") != format!("{mdd:.d$}"))
                    .unwrap_or(6);
                write!(
                    f,
                    "section at x = {x:.3} is at Mach {mach:.d$}, above its drag-divergence Mach {mdd:.d$}: Korn's drag rise applies there"
                )
            }
            Warning::HighLift { x, cl } => write!(
                f,
                "section at x = {x:.3} works at Cl = {cl:.2}, beyond {HIGH_LIFT}: real sections stall there, the quartic polar does not"
            ),
            Warning::Stalled { x, cl } => write!(
                f,
                "section at x = {x:.3} is stalled (Cl = {cl:.3}, beyond its Mach-reduced stall bounds)"
            ),
            Warning::AtLiftBound { x, cl } => write!(
                f,
                "section at x = {x:.3} works at its stall bound (Cl = {cl:.3}): the optimum would lift more if the section could"
            ),
            Warning::ReynoldsOutsideTable {
                x,
                reynolds,
                lo,
                hi,
            } => write!(
                f,
                "section at x = {x:.3} is at Re {reynolds:.3e}, outside its polar files ({lo:.3e} to {hi:.3e}): the nearest file is used"
            ),
            Warning::BeyondTable { x, alpha_deg } => write!(
                f,
                "section at x = {x:.3} works at {alpha_deg:.2} deg, beyond its polar table: Viterna-Corrigan extrapolation"
            ),
            Warning::AveragedAngles { file, angles } => {
                let list: Vec<String> = angles.iter().map(|a| format!("{a}")).collect();
                write!(
                    f,
                    "{file}: {} angle(s) appear more than once ({} deg: sweeps of one XFOIL run that meet); their rows are averaged",
                    angles.len(),
                    list.join(", ")
                )
            }
            Warning::LightWakeLoaded { loading } => {
                // Measured against XROTOR's free wake (docs/model.md §4d): the worst CT
                // error of the light wake per band of CT/J^2.
                let (band, worst) = match loading {
                    l if *l < 0.2 => ("0.1-0.2", 3),
                    l if *l < 0.5 => ("0.2-0.5", 5),
                    l if *l < 1.0 => ("0.5-1", 8),
                    _ => ("above 1", 17),
                };
                write!(
                    f,
                    "the light-loading wake at CT/J^2 = {loading:.3} (above {HEAVY_LOADING}): at CT/J^2 {band} its CT is low by up to {worst}% against XROTOR's free wake; the displaced wake (wake = \"displaced\", --wake displaced) holds within 0.5%"
                )
            }
            Warning::TipMach { mach } => write!(
                f,
                "helical tip Mach {mach:.3} is above {HIGH_TIP_MACH}: expect shocks and noise the model does not capture"
            ),
            Warning::AircraftLift { segment, cl } => write!(
                f,
                "segment {segment}: the aircraft flies at CL = {cl:.2}, above {HIGH_AIRCRAFT_LIFT}, near stall"
            ),
            Warning::LoiterSpeedLimited {
                segment,
                speed_kt,
                stall_kt,
            } => write!(
                f,
                "segment {segment}: the maximum-endurance speed is too close to the stall speed ({stall_kt:.1} kt); the loiter is flown at {speed_kt:.1} kt instead"
            ),
            Warning::Stations {
                first,
                count,
                stations,
                first_x,
                last_x,
            } => write!(
                f,
                "{first} ({count} of {stations} stations, x = {first_x:.3} to {last_x:.3})"
            ),
            Warning::InSegment { segment, warning } => write!(f, "segment {segment}: {warning}"),
        }
    }
}

/// The stations that show one kind of warning: the first one's warning, how many, and the
/// outermost one's `x`.
#[derive(Default)]
struct Tally {
    first: Option<(Warning, f64)>,
    count: usize,
    last_x: f64,
}

impl Tally {
    /// Counts station `x`; `warning` (built only for the first) gives its figures.
    fn add(&mut self, x: f64, warning: impl FnOnce() -> Warning) {
        if self.first.is_none() {
            self.first = Some((warning(), x));
        }
        self.count += 1;
        self.last_x = x;
    }

    /// One line for the kind: the first station's warning, with the count and span when
    /// more than one station shows it.
    fn warning(self, stations: usize) -> Option<Warning> {
        let (first, first_x) = self.first?;
        Some(if self.count > 1 {
            Warning::Stations {
                first: Box::new(first),
                count: self.count,
                stations,
                first_x,
                last_x: self.last_x,
            }
        } else {
            first
        })
    }
}

impl StripModel {
    /// The warnings of blade angles `beta` (at the stations) turned by `shift`: the tip
    /// Mach number, and one line per kind of station warning (Reynolds number outside the
    /// polar files, beyond the table, stalled or at a stall bound, drag divergence, high
    /// lift) with the first station's figures, the number of stations and their span.
    pub fn warnings(&self, beta: &[f64], shift: f64) -> Vec<Warning> {
        let mut out = Vec::new();
        let tip = self.condition.tip_mach(self.propeller.diameter);
        if tip > HIGH_TIP_MACH {
            out.push(Warning::TipMach { mach: tip });
        }
        if self.options.wake == super::strip::Wake::Light {
            let j = self.condition.advance_ratio;
            let loading = self.coefficients(beta, shift).ct / (j * j);
            if loading > HEAVY_LOADING {
                out.push(Warning::LightWakeLoaded { loading });
            }
        }
        let (mut divergence, mut lift, mut stalled) =
            (Tally::default(), Tally::default(), Tally::default());
        let (mut clamped, mut beyond) = (Tally::default(), Tally::default());
        for (s, b) in self.stations.iter().zip(beta) {
            let (cl, _, alpha) = s.lift_and_drag_at_blade_angle(b + shift);
            let mut station_stalled = false;
            if let Some(t) = &s.table {
                if t.reynolds_clamped {
                    let (lo, hi) = t.reynolds_range();
                    clamped.add(s.x, || Warning::ReynoldsOutsideTable {
                        x: s.x,
                        reynolds: s.reynolds,
                        lo,
                        hi,
                    });
                }
                if t.is_extrapolated(alpha) {
                    beyond.add(s.x, || Warning::BeyondTable {
                        x: s.x,
                        alpha_deg: alpha.to_degrees(),
                    });
                }
                if t.is_stalled_at(alpha) {
                    stalled.add(s.x, || Warning::Stalled { x: s.x, cl });
                    station_stalled = true;
                }
            }
            let mdd = s.polar.drag_divergence_mach(cl);
            if s.parametric.is_none() && s.polar.drag_rise && s.polar.mach > mdd {
                divergence.add(s.x, || Warning::DragDivergence {
                    x: s.x,
                    mach: s.polar.mach,
                    mdd,
                });
            }
            if !station_stalled {
                if s.is_stalled(cl) {
                    stalled.add(s.x, || Warning::Stalled { x: s.x, cl });
                } else if s.is_at_lift_bound(cl) {
                    stalled.add(s.x, || Warning::AtLiftBound { x: s.x, cl });
                }
            }
            let quartic = s.parametric.is_none() && s.table.is_none();
            if quartic && cl.abs() > HIGH_LIFT {
                lift.add(s.x, || Warning::HighLift { x: s.x, cl });
            }
        }
        let n = self.stations.len();
        for tally in [clamped, beyond, stalled, divergence, lift] {
            out.extend(tally.warning(n));
        }
        out.extend(
            self.propeller
                .averaged_angles()
                .into_iter()
                .map(|(file, angles)| Warning::AveragedAngles { file, angles }),
        );
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::strip::beech_takeoff_model;

    /// "Mach 0.604, above its drag-divergence Mach 0.604" read as a contradiction: the
    /// figures get the decimals that tell them apart.
    #[test]
    fn the_compared_mach_numbers_read_differently() {
        for (mach, mdd, reads) in [
            (
                0.60412,
                0.60364,
                "Mach 0.6041, above its drag-divergence Mach 0.6036",
            ),
            (
                0.487,
                0.446,
                "Mach 0.487, above its drag-divergence Mach 0.446",
            ),
        ] {
            let w = Warning::DragDivergence { x: 0.5, mach, mdd }.to_string();
            assert!(w.contains(reads), "{w}");
        }
    }

    #[test]
    fn a_blade_pitched_far_up_warns_of_high_lift() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        // At take-off the loading is high: the light wake says so, and nothing else.
        let own = model.warnings(&blade.beta, 0.0);
        assert!(
            matches!(own[..], [Warning::LightWakeLoaded { .. }]),
            "{own:?}"
        );
        let w = model.warnings(&blade.beta, 0.4);
        let high = w.iter().find(|w| match w {
            Warning::Stations { first, .. } => matches!(**first, Warning::HighLift { .. }),
            w => matches!(w, Warning::HighLift { .. }),
        });
        assert!(
            high.is_some_and(|h| h.to_string().contains("Cl =")),
            "{w:?}"
        );
        // One line per kind: the stations beyond the lift limit are counted, not repeated.
        let lines = w
            .iter()
            .filter(|w| w.to_string().contains("works at Cl"))
            .count();
        assert_eq!(lines, 1, "{w:?}");
    }

    /// The light wake's results above CT/J^2 = 0.1 carry the warning; the displaced wake's
    /// do not, and a lightly loaded blade's do not.
    #[test]
    fn the_light_wake_warns_at_high_loading_only() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        let j = model.advance_ratio();
        let loading = |shift: f64| model.coefficients(&blade.beta, shift).ct / (j * j);
        assert!(loading(0.0) > HEAVY_LOADING);
        let has = |w: &[Warning]| {
            w.iter()
                .any(|w| matches!(w, Warning::LightWakeLoaded { .. }))
        };
        assert!(has(&model.warnings(&blade.beta, 0.0)));
        let light_shift = -0.3;
        assert!(
            loading(light_shift) < HEAVY_LOADING,
            "{}",
            loading(light_shift)
        );
        assert!(!has(&model.warnings(&blade.beta, light_shift)));
        let mut displaced = model.clone();
        displaced.options.wake = crate::aero::strip::Wake::Displaced;
        let settled = displaced.settled_for(&blade.beta, 0.0).unwrap();
        assert!(!has(&settled.warnings(&blade.beta, 0.0)));
    }
}
