//! A mechanism's saving against its authority (`--authority`: every mechanism at each
//! limit, each started from the design at the limit before), and what the ideal variable
//! twist asks a mechanism for at each segment (`docs/model.md` §8d).

use super::Mission;
use super::flight::SegmentDesign;
use super::mechanism_file::MechanismSpec;
use super::mechanisms::{MechanismFailure, RowKind, Scoring, rows};
use super::verdict::Verdict;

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
    scoring: Option<&Scoring<'_>>,
) -> Result<(Vec<AuthorityPoint>, Vec<MechanismFailure>), String> {
    let mut warm = vec![None; mission.mechanisms.len()];
    let mut out = Vec::new();
    let mut failures = Vec::new();
    for &limit in &mission.authority {
        let specs: Vec<(MechanismSpec, f64)> = mission
            .mechanisms
            .iter()
            .map(|s| (s.clone(), limit))
            .collect();
        let table = rows(mission, designs, verdict, &specs, &mut warm, scoring, false)?;
        for r in table.rows {
            if let RowKind::Mechanism(_) = r.kind {
                out.push(AuthorityPoint {
                    mechanism: r.name,
                    limit,
                    saving_percent: r.saving_percent,
                    fraction_of_ideal: r.fraction_of_ideal,
                });
            }
        }
        failures.extend(table.failures);
    }
    Ok((out, failures))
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

/// A study's mechanism table and authority curve, each when the mission asks for it.
pub struct OfStudy {
    /// The mechanism table (with `[[mechanism]]`), or why there is none.
    pub table: Option<Result<Vec<super::mechanisms::MechanismRow>, String>>,
    /// The authority curve (with `--authority` too), or why there is none.
    pub authority: Option<Result<Vec<AuthorityPoint>, String>>,
    /// The mechanisms left out of the table or of a limit of the curve, each with why.
    pub failures: Vec<MechanismFailure>,
}

/// The mechanism table (with `[[mechanism]]`) and the authority curve (with
/// `--authority` too) of a study with a verdict, scored as the headline is (`scoring`,
/// when the study has a payoff).
pub fn mechanisms_of_study(
    mission: &Mission,
    designs: &[SegmentDesign],
    verdict: &Verdict,
    scoring: Option<&super::mechanisms::Scoring<'_>>,
) -> OfStudy {
    let mut out = OfStudy {
        table: None,
        authority: None,
        failures: Vec::new(),
    };
    if mission.mechanisms.is_empty() {
        return out;
    }
    if !mission.authority.is_empty() {
        out.authority = Some(authority_curve(mission, designs, verdict, scoring).map(
            |(points, failed)| {
                out.failures.extend(failed);
                points
            },
        ));
    }
    out.table = Some(
        super::mechanisms::table(mission, designs, verdict, scoring).map(|t| {
            out.failures.splice(0..0, t.failures);
            t.rows
        }),
    );
    out
}
