//! The off-design performance map of a blade (`proptrade map`): CT, CP and efficiency
//! against the advance ratio at several collective settings, as XROTOR's ASEQ and QPROP's
//! sweeps give it. A constant-speed propeller flies at one rpm and altitude; each pitch
//! setting turns the whole blade by `beta_0.75 - beta_0.75(blade)` (`docs/model.md` §7).

use crate::aero::strip::{Blade, Condition, ModelOptions, Regime, StripError, StripModel};
use crate::propeller::Propeller;
use rayon::prelude::*;
use serde::Serialize;

/// One point of the map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapPoint {
    pub advance_ratio: f64,
    /// The collective setting: blade angle at x = 0.75 [deg].
    pub beta75_deg: f64,
    /// `None` where the condition cannot be analysed (a supersonic tip: regime
    /// `supersonic-tip`; a displaced wake that does not settle: `unsettled-wake`).
    pub ct: Option<f64>,
    pub cp: Option<f64>,
    /// `J CT/CP`; `None` unless propulsive.
    pub efficiency: Option<f64>,
    /// The static figure of merit `CT^1.5/(sqrt(pi/2) CP)` near static (`J <= 0.3`,
    /// `analysis::NEAR_STATIC`); `None` above, or unless CT and CP are positive.
    pub figure_of_merit: Option<f64>,
    /// The flown blade's regime, or why the point was not flown.
    pub regime: PointRegime,
    /// Helical tip Mach number.
    pub tip_mach: f64,
    /// The condition: rotational speed [rev/min], geometric altitude [m], airspeed [m/s].
    pub rpm: f64,
    pub altitude: f64,
    pub speed: f64,
    /// Thrust [N] and shaft power [W] at the condition.
    pub thrust: Option<f64>,
    pub power: Option<f64>,
}

/// Where the map is flown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapCondition {
    pub rpm: f64,
    /// Geometric altitude [m].
    pub altitude: f64,
}

/// What a map point is: the regime of the blade flown there, or why it was not flown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointRegime {
    /// Flown: `CT > 0`, `CP > 0`.
    Propulsive,
    /// Flown: `CT <= 0`, `CP > 0`.
    Braking,
    /// Flown: `CP <= 0`.
    Windmilling,
    /// Not analysed: the helical tip is supersonic.
    SupersonicTip,
    /// Not analysed, that row only: the displaced wake does not settle, or settles beyond
    /// the tip-loss model's pitches (`docs/model.md` §4d).
    UnsettledWake,
}

crate::named!(PointRegime {
    Propulsive => "propulsive",
    Braking => "braking",
    Windmilling => "windmilling",
    SupersonicTip => "supersonic-tip",
    UnsettledWake => "unsettled-wake",
});

impl From<Regime> for PointRegime {
    fn from(r: Regime) -> Self {
        match r {
            Regime::Propulsive => PointRegime::Propulsive,
            Regime::Braking => PointRegime::Braking,
            Regime::Windmilling => PointRegime::Windmilling,
        }
    }
}

/// Why a map cannot be computed: the condition at one advance ratio.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("at J = {advance_ratio:.4}: {source}")]
pub struct MapError {
    pub advance_ratio: f64,
    pub source: StripError,
}

/// The map of `blade` (its angles at the stations of `options`; `None`: the propeller
/// file's blade) over `advance_ratios` at each collective `pitches` [rad, beta_0.75], rows
/// ordered by pitch, then advance ratio. Advance ratios are computed in parallel, each with
/// its own strip model (the tip-loss factors depend on J).
/// `done` is called as each advance ratio's column is finished (a progress bar).
pub fn map(
    propeller: &Propeller,
    blade: Option<&Blade>,
    advance_ratios: &[f64],
    pitches: &[f64],
    at: MapCondition,
    options: &ModelOptions,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<MapPoint>, MapError> {
    // The lowest supersonic advance ratio, refused when no advance ratio can be analysed.
    let supersonic: std::sync::Mutex<Option<MapError>> = std::sync::Mutex::new(None);
    let columns: Vec<Vec<MapPoint>> = advance_ratios
        .par_iter()
        .map(|&j| {
            let fail = |source: StripError| MapError {
                advance_ratio: j,
                source,
            };
            let cond = Condition::new(j, at.rpm, at.altitude).map_err(fail)?;
            let d = propeller.diameter;
            let tip_mach = cond.tip_mach(d);
            // A row that cannot be flown: a section past Mach 1, or a wake that does not
            // settle.
            let unflown_as = |pitch: f64, regime: PointRegime| MapPoint {
                advance_ratio: j,
                beta75_deg: pitch.to_degrees(),
                ct: None,
                cp: None,
                efficiency: None,
                figure_of_merit: None,
                regime,
                tip_mach,
                rpm: at.rpm,
                altitude: at.altitude,
                speed: cond.airspeed(d),
                thrust: None,
                power: None,
            };
            let unflown = |pitch: f64| unflown_as(pitch, PointRegime::SupersonicTip);
            let model = match StripModel::new(propeller, &cond, options) {
                Ok(m) => m,
                // A supersonic tip at this J only: rows that say so, not the end of the map.
                Err(e @ StripError::Supersonic { .. }) => {
                    // The lowest such J, whatever order the threads take.
                    if let Ok(mut first) = supersonic.lock()
                        && first.as_ref().is_none_or(|f| j < f.advance_ratio)
                    {
                        *first = Some(MapError {
                            advance_ratio: j,
                            source: e,
                        });
                    }
                    return Ok(pitches.iter().map(|&p| unflown(p)).collect());
                }
                Err(e) => return Err(fail(e)),
            };
            let own;
            let blade = match blade {
                Some(b) => b,
                None => {
                    own = model.table_blade().map_err(fail)?;
                    &own
                }
            };
            let column = pitches
                .iter()
                .map(|&pitch| {
                    let shift = pitch - blade.beta_75;
                    let settled = match model.settled_for(&blade.beta, shift) {
                        Ok(m) => m,
                        // The displaced wake's local speed takes a section past Mach 1 at
                        // this setting only: a supersonic row, as for a supersonic tip.
                        Err(StripError::Supersonic { .. }) => {
                            return Ok(unflown(pitch));
                        }
                        // A wake that does not settle at this setting: that row's failure.
                        Err(e) if e.is_unsettled_wake() => {
                            return Ok(unflown_as(pitch, PointRegime::UnsettledWake));
                        }
                        Err(e) => return Err(fail(e)),
                    };
                    let c = settled.coefficients(&blade.beta, shift);
                    Ok(MapPoint {
                        advance_ratio: j,
                        beta75_deg: pitch.to_degrees(),
                        ct: Some(c.ct),
                        cp: Some(c.cp),
                        efficiency: c.propulsive_efficiency(j),
                        figure_of_merit: c
                            .figure_of_merit()
                            .filter(|_| j <= crate::analysis::NEAR_STATIC),
                        regime: c.regime().into(),
                        tip_mach,
                        rpm: at.rpm,
                        altitude: at.altitude,
                        speed: cond.airspeed(d),
                        thrust: Some(c.ct * cond.thrust_scale(d)),
                        power: Some(c.cp * cond.power_scale(d)),
                    })
                })
                .collect::<Result<Vec<MapPoint>, MapError>>();
            done();
            column
        })
        .collect::<Result<_, MapError>>()?;
    if columns
        .iter()
        .flatten()
        .all(|p| p.regime == PointRegime::SupersonicTip)
        && let Ok(Some(e)) = supersonic.into_inner()
    {
        return Err(e);
    }
    Ok((0..pitches.len())
        .flat_map(|p| columns.iter().map(move |c| c[p]))
        .collect())
}

/// Whether a point is drawn on the plots: only propulsive ones (braking points, with the
/// quartic polar's drag at large negative incidence, would swamp the scale; windmilling
/// ones have no efficiency). The table keeps every point.
pub fn is_drawn(p: &MapPoint) -> bool {
    p.regime == PointRegime::Propulsive
}
