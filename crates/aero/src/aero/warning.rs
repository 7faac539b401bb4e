//! Warnings: results that the model computes but that a reader should look at twice,
//! because they lie where the model is least trustworthy. They never stop a run; every
//! command's output carries them (`warnings` in JSON, stderr for tables, `report.md`).

use super::strip::StripModel;

/// The quartic polar's range, `Cl_md +- QUARTIC_RANGE`, outside which a station is flagged.
/// The paper's polar (Eq. 10) has no stated range; at this edge its quartic term alone is
/// `0.1 x 0.6^4 = 0.013`, twice the NACA 4412's whole drag at `Cl = 0.8` (0.0067, XFOIL at
/// Re 1e6, `missions/props/polars/naca4412_re1e6.pol`), and beyond it grows as the fourth
/// power (0.29 at `Cl = 1.3` where the NACA 4412 has 0.012); nor does it stall.
pub const QUARTIC_RANGE: f64 = 0.6;
/// Korn's drag rise at a station below this, in `Cd`, is not worth a line: 5% of a
/// typical section's minimum drag (0.01). The rise is `1.1 u^3`, `u = (M - M_DD)/(1 -
/// M_DD)` (`docs/model.md` §3): at `M_DD = 0.6` it reaches this 0.031 above `M_DD`, while
/// 0.0003 above (as the ISR patrol's cruise sections were flagged) it adds `5e-10`.
pub const DRAG_RISE_WORTH: f64 = 5e-4;
/// Helical tip Mach number above which the tip is flagged (strong drag rise, shocks).
pub const HIGH_TIP_MACH: f64 = 0.9;
/// Loading `CT/J^2 = T/(rho V^2 D^2)` above which a result of the light-loading wake is
/// flagged: there its CT is low by up to 3% and more against a free wake (`docs/model.md` §4d).
pub const HEAVY_LOADING: f64 = 0.1;
/// Aircraft lift coefficient above which a loiter or level-flight segment is flagged
/// (near stall for an unflapped wing).
pub const HIGH_AIRCRAFT_LIFT: f64 = 1.5;
/// A kink of the blade this large [deg] is flagged (`twist_kink`: one station's angle
/// off by this much, or a step of the outer blade of twice it). A smooth twist, even the
/// hub's `atan(J/(pi x))` at 8 stations, measures under 0.1 deg; a station whose optimum
/// sits on another branch of its polar (a stalled table section) measures its step.
pub const TWIST_KINK_DEG: f64 = 1.0;
/// The fewest stations on which kinks are looked for (each kink is measured against two
/// stations on either side).
pub const KINK_MIN_STATIONS: usize = 8;

/// One warning.
#[derive(Debug, Clone, PartialEq)]
pub enum Warning {
    /// A section above Korn's drag-divergence Mach number, whose drag rise `rise` (in
    /// `Cd`) is at least [`DRAG_RISE_WORTH`].
    DragDivergence {
        x: f64,
        mach: f64,
        mdd: f64,
        rise: f64,
        /// XROTOR's parametric section (its effective critical Mach number and `10 u^3`),
        /// else Korn's drag divergence of the paper's polar.
        parametric: bool,
    },
    /// A station of the quartic polar at a lift coefficient outside its range
    /// (`cl_md +- QUARTIC_RANGE`), where its drag is `cd`.
    QuarticRange {
        x: f64,
        cl: f64,
        cl_md: f64,
        cd: f64,
    },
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
    /// A station of XROTOR's parametric section more than a decade (in Reynolds number)
    /// from the section's reference `reference`: its profile-drag scaling
    /// `(Re/Re_ref)^f` is extrapolated there.
    SectionReynolds {
        x: f64,
        reynolds: f64,
        reference: f64,
    },
    /// A station beyond its table's angles (Viterna-Corrigan extrapolation).
    BeyondTable { x: f64, alpha_deg: f64 },
    /// The light-loading wake at a loading `CT/J^2` above [`HEAVY_LOADING`].
    LightWakeLoaded { loading: f64 },
    /// A helical tip Mach number beyond [`HIGH_TIP_MACH`].
    TipMach { mach: f64 },
    /// A kink of the blade at the station `x`, of about `size_deg` (beyond
    /// [`TWIST_KINK_DEG`]).
    TwistKink { x: f64, size_deg: f64 },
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
    /// A station warning that holds at `count` of the blade's `stations` stations, from
    /// `first_x` out to `last_x`; `first` gives the worst station's figures (the first
    /// station's where the kind has no measure of how bad).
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
    /// `quartic-range`, `stalled`, `at-lift-bound`, `reynolds-outside-polars`, `reynolds-far-from-section`,
    /// `beyond-polar-table`, `tip-mach`, `twist-kink`, `light-wake-loaded`, `aircraft-cl`,
    /// `loiter-speed-limited`.
    pub fn code(&self) -> String {
        match self {
            Warning::DragDivergence { .. } => "drag-divergence".into(),
            Warning::QuarticRange { .. } => "quartic-range".into(),
            Warning::Stalled { .. } => "stalled".into(),
            Warning::AtLiftBound { .. } => "at-lift-bound".into(),
            Warning::ReynoldsOutsideTable { .. } => "reynolds-outside-polars".into(),
            Warning::SectionReynolds { .. } => "reynolds-far-from-section".into(),
            Warning::BeyondTable { .. } => "beyond-polar-table".into(),
            Warning::TipMach { .. } => "tip-mach".into(),
            Warning::TwistKink { .. } => "twist-kink".into(),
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
            Warning::DragDivergence {
                x,
                mach,
                mdd,
                rise,
                parametric,
            } => {
                // As many decimals (3 to 6) as it takes for the two Mach numbers to differ.
                let d = (3..=6)
                    .find(|&d| format!("{mach:.d$}") != format!("{mdd:.d$}"))
                    .unwrap_or(6);
                write!(
                    f,
                    "section at x = {x:.3} is at Mach {mach:.d$}, above its {} Mach {mdd:.d$}: {} adds {rise:.4} to its Cd",
                    if *parametric {
                        "critical"
                    } else {
                        "drag-divergence"
                    },
                    if *parametric {
                        "XROTOR's compressibility drag"
                    } else {
                        "Korn's drag rise"
                    }
                )
            }
            Warning::QuarticRange { x, cl, cl_md, cd } => write!(
                f,
                "section at x = {x:.3} works at Cl = {cl:.2}, outside the quartic polar's range ({:.1} to {:.1}): its drag there, Cd = {cd:.4}, grows as (Cl - Cl_md)^4, far above a real section's, and it does not stall; tabulated polars or XROTOR's parametric section model that lift",
                cl_md - QUARTIC_RANGE,
                cl_md + QUARTIC_RANGE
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
            Warning::SectionReynolds {
                x,
                reynolds,
                reference,
            } => write!(
                f,
                "section at x = {x:.3} is at Re {reynolds:.3e}, more than a decade from its reference Re {reference:.3e}: XROTOR's profile-drag scaling (Re/Re_ref)^f is extrapolated there"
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
            Warning::TwistKink { x, size_deg } => write!(
                f,
                "the blade angle has a kink of about {size_deg:.1} deg at x = {x:.3} (a station's optimum on another branch of its polar, as a stalled table section gives); a blade to be built wants it smoothed"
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

/// The largest kink of blade angles `beta` at stations `xs`, where it exceeds
/// [`TWIST_KINK_DEG`]. Each interior station's angle departs from the straight line
/// through its two neighbours' by `d_i` (a smooth blade's curvature gives a `d` that varies
/// slowly along the span); a kink is a `d` unlike its neighbours':
/// `k_i = d_i - (d_{i-1} + d_{i+1})/2`. One station raised by `s` gives `d_i = s`,
/// `d_{i±1} = -s/2`, so `k_i = 1.5 s`: the kink's size is `2 k_i / 3` (the whole step
/// for one station off, half of it where the outer blade steps). A collective shift moves
/// every angle alike and leaves it unchanged.
fn twist_kink(xs: &[f64], beta: &[f64]) -> Option<Warning> {
    if xs.len() < KINK_MIN_STATIONS {
        return None;
    }
    let d: Vec<f64> = (1..xs.len() - 1)
        .map(|i| {
            let t = (xs[i] - xs[i - 1]) / (xs[i + 1] - xs[i - 1]);
            beta[i] - (beta[i - 1] + t * (beta[i + 1] - beta[i - 1]))
        })
        .collect();
    let worst = (1..d.len().saturating_sub(1))
        .map(|k| {
            (
                xs[k + 1],
                (2.0 / 3.0 * (d[k] - 0.5 * (d[k - 1] + d[k + 1])))
                    .abs()
                    .to_degrees(),
            )
        })
        .filter(|(_, size)| size.is_finite())
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    (worst.1 > TWIST_KINK_DEG).then_some(Warning::TwistKink {
        x: worst.0,
        size_deg: worst.1,
    })
}

/// The stations that show one kind of warning: the worst one's warning (the first where
/// the kind has no measure of how bad), how many, and the span from the first to the
/// outermost one's `x`.
#[derive(Default)]
struct Tally {
    worst: Option<(Warning, f64)>,
    first_x: f64,
    count: usize,
    last_x: f64,
}

impl Tally {
    /// Counts station `x`, of badness `severity` (0 where the kind has none); `warning`
    /// (built only when it is the worst so far) gives its figures.
    fn add(&mut self, x: f64, severity: f64, warning: impl FnOnce() -> Warning) {
        match &self.worst {
            None => {
                self.worst = Some((warning(), severity));
                self.first_x = x;
            }
            Some((_, worst)) if severity > *worst => self.worst = Some((warning(), severity)),
            Some(_) => {}
        }
        self.count += 1;
        self.last_x = x;
    }

    /// One line for the kind: the worst station's warning, with the count and span when
    /// more than one station shows it.
    fn warning(self, stations: usize) -> Option<Warning> {
        let (worst, _) = self.worst?;
        Some(if self.count > 1 {
            Warning::Stations {
                first: Box::new(worst),
                count: self.count,
                stations,
                first_x: self.first_x,
                last_x: self.last_x,
            }
        } else {
            worst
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
        let mut section_reynolds = Tally::default();
        for (s, b) in self.stations.iter().zip(beta) {
            let (cl, _, alpha) = s.lift_and_drag_at_blade_angle(b + shift);
            let mut station_stalled = false;
            if let Some(t) = &s.table {
                if t.reynolds_clamped {
                    let (lo, hi) = t.reynolds_range();
                    // The worst: the furthest outside, as a factor.
                    let off = (lo / s.reynolds).max(s.reynolds / hi).ln();
                    clamped.add(s.x, off, || Warning::ReynoldsOutsideTable {
                        x: s.x,
                        reynolds: s.reynolds,
                        lo,
                        hi,
                    });
                }
                // The worst: the largest angle of attack (the furthest beyond the table).
                if t.is_extrapolated(alpha) {
                    beyond.add(s.x, alpha.abs(), || Warning::BeyondTable {
                        x: s.x,
                        alpha_deg: alpha.to_degrees(),
                    });
                }
                if t.is_stalled_at(alpha) {
                    stalled.add(s.x, alpha.abs(), || Warning::Stalled { x: s.x, cl });
                    station_stalled = true;
                }
            }
            let mdd = s.polar.drag_divergence_mach(cl);
            let rise = s.polar.drag_rise(cl).cd;
            if s.parametric.is_none() && s.polar.mach > mdd && rise >= DRAG_RISE_WORTH {
                divergence.add(s.x, rise, || Warning::DragDivergence {
                    x: s.x,
                    mach: s.polar.mach,
                    mdd,
                    rise,
                    parametric: false,
                });
            }
            // XROTOR's parametric section a decade or more from its reference Reynolds
            // number (its stated point): the worst, the furthest.
            if let Some(p) = &s.parametric {
                let reference = p.section.reynolds_ref;
                let decades = (s.reynolds / reference).log10().abs();
                if s.reynolds > 0.0 && decades > 1.0 {
                    section_reynolds.add(s.x, decades, || Warning::SectionReynolds {
                        x: s.x,
                        reynolds: s.reynolds,
                        reference,
                    });
                }
            }
            // XROTOR's parametric section: its compressibility drag above its effective
            // critical Mach number, by the same measure.
            if let Some((crit, rise)) = s
                .parametric
                .as_ref()
                .and_then(|p| p.compressibility_drag(cl))
                && rise >= DRAG_RISE_WORTH
            {
                divergence.add(s.x, rise, || Warning::DragDivergence {
                    x: s.x,
                    mach: s.polar.mach,
                    mdd: crit,
                    rise,
                    parametric: true,
                });
            }
            if !station_stalled {
                // The worst: the largest angle of attack; a station at its bound only
                // where none is past it.
                if s.is_stalled(cl) {
                    stalled.add(s.x, 1.0 + alpha.abs(), || Warning::Stalled { x: s.x, cl });
                } else if s.is_at_lift_bound(cl) {
                    stalled.add(s.x, alpha.abs().min(1.0), || Warning::AtLiftBound {
                        x: s.x,
                        cl,
                    });
                }
            }
            let quartic = s.parametric.is_none() && s.table.is_none();
            let cl_md = s.polar.cl_min_drag;
            if quartic && (cl - cl_md).abs() > QUARTIC_RANGE {
                lift.add(s.x, (cl - cl_md).abs(), || Warning::QuarticRange {
                    x: s.x,
                    cl,
                    cl_md,
                    cd: s.polar.eval(cl).cd,
                });
            }
        }
        let n = self.stations.len();
        for tally in [clamped, section_reynolds, beyond, stalled, divergence, lift] {
            out.extend(tally.warning(n));
        }
        let xs: Vec<f64> = self.stations.iter().map(|s| s.x).collect();
        out.extend(twist_kink(&xs, beta));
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

    /// Issue 39, item 9: a 5 deg step of one station's angle (a stalled station's optimum
    /// on another branch) is said, naming the station, and so is a 4 deg step of the outer
    /// blade (measured as half of it); the smooth twist `atan(J/(pi x))` plus a constant
    /// angle of attack at J from 0.3 to 3, on 8 to 200 stations, is not.
    #[test]
    fn a_kinked_blade_is_flagged_at_its_station_and_a_smooth_one_is_not() {
        for stations in [8, 16, 40, 200] {
            for j in [0.3, 0.7173, 1.5, 3.0] {
                let model = crate::aero::strip::StripModel::new(
                    &beech_takeoff_model().propeller,
                    &crate::aero::strip::Condition::new(j, 600.0, 0.0).unwrap(),
                    &crate::aero::strip::ModelOptions {
                        stations,
                        ..Default::default()
                    },
                )
                .unwrap();
                let xs: Vec<f64> = model.stations.iter().map(|s| s.x).collect();
                let smooth: Vec<f64> = xs
                    .iter()
                    .map(|&x| (j / (std::f64::consts::PI * x)).atan() + 4f64.to_radians())
                    .collect();
                assert_eq!(
                    twist_kink(&xs, &smooth),
                    None,
                    "{stations} stations, J = {j}"
                );
            }
        }
        let model = beech_takeoff_model();
        let xs: Vec<f64> = model.stations.iter().map(|s| s.x).collect();
        let j = model.condition.advance_ratio;
        let smooth: Vec<f64> = xs
            .iter()
            .map(|&x| (j / (std::f64::consts::PI * x)).atan() + 4f64.to_radians())
            .collect();
        let at = xs.iter().position(|&x| x > 0.35).unwrap();
        let mut spike = smooth.clone();
        spike[at] += 5f64.to_radians();
        match twist_kink(&xs, &spike) {
            Some(Warning::TwistKink { x, size_deg }) => {
                assert_eq!(x, xs[at]);
                // 0.05 deg: the smooth curve's share, O(h^4).
                assert!((size_deg - 5.0).abs() < 0.05, "{size_deg}");
            }
            other => panic!("expected a kink at x = {}, got {other:?}", xs[at]),
        }
        let mut step = smooth.clone();
        step[at..].iter_mut().for_each(|b| *b += 4f64.to_radians());
        match twist_kink(&xs, &step) {
            Some(Warning::TwistKink { size_deg, .. }) => {
                assert!((size_deg - 2.0).abs() < 0.05, "{size_deg}");
            }
            other => panic!("expected a kink, got {other:?}"),
        }
        let text = model
            .warnings(&spike, 0.0)
            .iter()
            .map(|w| w.to_string())
            .collect::<Vec<_>>()
            .join("; ");
        assert!(
            text.contains(&format!("kink of about 5.0 deg at x = {:.3}", xs[at])),
            "{text}"
        );
    }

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
            let w = Warning::DragDivergence {
                x: 0.5,
                mach,
                mdd,
                rise: 1e-3,
                parametric: false,
            }
            .to_string();
            assert!(w.contains(reads), "{w}");
        }
    }

    #[test]
    fn a_blade_pitched_far_up_warns_of_high_lift() {
        let model = beech_takeoff_model();
        let blade = model.table_blade().unwrap();
        // At take-off the loading is high: the light wake says so; and the paper's own
        // take-off works its stations beyond the quartic polar's range (Cl up to 1.3 at
        // Cl_md = 0), which is said too. Nothing else.
        let own = model.warnings(&blade.beta, 0.0);
        assert!(
            matches!(
                &own[..],
                [Warning::LightWakeLoaded { .. }, Warning::Stations { first, .. }]
                    if matches!(**first, Warning::QuarticRange { .. })
            ),
            "{own:?}"
        );
        let w = model.warnings(&blade.beta, 0.4);
        let high = w.iter().find(|w| match w {
            Warning::Stations { first, .. } => matches!(**first, Warning::QuarticRange { .. }),
            w => matches!(w, Warning::QuarticRange { .. }),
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
