//! The maximum-efficiency member of the optimum family (Eq. 27).

use super::{Member, Optimizer};
use crate::numerics;
use crate::optimize::OptimizeError;

impl Optimizer<'_> {
    /// The multiplier of the most efficient propulsive member (Eq. 27). Along the family
    /// `d eta/d lambda = J CP' (lambda CP - CT)/CP^2` with `CP' < 0`, so every maximum of
    /// the efficiency is a rising root of `g = lambda CP - CT`; and `g' = CP` (since
    /// `CT' = lambda CP'`), so where the family is continuous and `CP > 0`, `g` rises and
    /// has at most one root. Several maxima (strong drag rise near the tip, very low J)
    /// come only from jumps of the family, where a station's optimum changes branch. The
    /// scan therefore starts coarse (8 intervals over `[0, hi]`) and halves an interval
    /// (down to 1/256 of the range) wherever its end members are not those of one smooth
    /// family: a jump, or a curve the coarse step does not resolve. The test is `CT`'s
    /// change against `CP` by parts, `CT_b - CT_a = [lambda CP]_a^b - int CP dlambda`, with
    /// the integral by the trapezoid rule corrected by the end slopes
    /// (`h/2 (CP_a + CP_b) + h^2/12 (CP'_a - CP'_b)`, fourth order: it is exact for the
    /// cubic that the two members' `CP` and `CP'` define), within 5% of the change; and,
    /// against gross jumps of `CP` alone, `CP`'s change against the trapezoid rule on its
    /// slope within 25%. (The trapezoid rule on both, within 5%, had halved two to five
    /// intervals of ordinary curvature on the Beech blade; the by-parts test is off by 1e-5
    /// to 4e-3 there.) Each smooth
    /// interval with a rising sign change of `g` is solved by safeguarded Newton (`g' =
    /// CP`), and the most efficient root with `CT > 0` and `CP > 0` is taken (the family's
    /// first member counts too when the efficiency falls from it).
    pub(super) fn max_efficiency_multiplier(
        &mut self,
        zero: &Member,
        m_hi: &Member,
    ) -> Result<f64, OptimizeError> {
        let hi = m_hi.lambda;
        const COARSE: usize = 8;
        let finest = (hi - zero.lambda) / 256.0;
        let j = self.model.advance_ratio();
        let g = |m: &Member, lambda: f64| (lambda * m.cp - m.ct, m.cp);
        let mut last = (zero.ct, zero.cp);
        // Where the family starts above lambda = 0 and its efficiency already falls there,
        // the maximum lies among members the model cannot optimise: the first member is a
        // candidate only to be refused if nothing inside the family beats it.
        let boundary = (g(zero, zero.lambda).0 >= 0.0 && zero.ct > 0.0 && zero.cp > 0.0)
            .then(|| (j * zero.ct / zero.cp, zero.lambda));
        let mut best: Option<(f64, f64)> = boundary;
        // Whether the members at both ends of an interval are those of one smooth family:
        // `CT` against `CP` by parts (`dCT = lambda dCP`), and `CP` against its derivative.
        let smooth = |a: &Member, b: &Member| {
            let h = b.lambda - a.lambda;
            let dcp = b.cp - a.cp;
            let dct = b.ct - a.ct;
            let cp_rule = 0.5 * (a.dcp + b.dcp) * h;
            let integral_cp = 0.5 * h * (a.cp + b.cp) + h * h / 12.0 * (a.dcp - b.dcp);
            let by_parts = b.lambda * b.cp - a.lambda * a.cp - integral_cp;
            (dct - by_parts).abs() <= 0.05 * dct.abs() + 1e-12
                && (dcp - cp_rule).abs() <= 0.25 * dcp.abs() + 1e-12
        };
        // The coarse members (those without an optimum at every station are not part of
        // the family the scan compares).
        let mut members: Vec<Member> = vec![*zero];
        for k in 1..COARSE {
            let lambda = zero.lambda + (hi - zero.lambda) * k as f64 / COARSE as f64;
            if let Ok(m) = self.member(lambda) {
                members.push(m);
            }
        }
        members.push(*m_hi);
        // Every member evaluated: where the family jumps, the most efficient of them may lie
        // at the edge of a jump, not at a root of g.
        let mut seen = members.clone();
        // Intervals in rising lambda, each halved until smooth or the finest.
        let mut pending: Vec<(Member, Member)> =
            members.windows(2).rev().map(|w| (w[0], w[1])).collect();
        while let Some((a, b)) = pending.pop() {
            if !smooth(&a, &b)
                && b.lambda - a.lambda > finest
                && let Ok(mid) = self.member(0.5 * (a.lambda + b.lambda))
            {
                seen.push(mid);
                pending.push((mid, b));
                pending.push((a, mid));
                continue;
            }
            if g(&a, a.lambda).0 < 0.0
                && g(&b, b.lambda).0 >= 0.0
                && let Ok(root) = self.solve_lambda((a.lambda, &a), (b.lambda, &b), None, g)
                && let Ok(r) = self.member(root)
            {
                last = (r.ct, r.cp);
                if r.ct > 0.0 && r.cp > 0.0 {
                    let eta = j * r.ct / r.cp;
                    if best.is_none_or(|(e, _)| eta > e) {
                        best = Some((eta, root));
                    }
                }
            }
        }
        if let Some(edge) = self.jump_edge_maximum(&mut seen, best.map(|b| b.0), zero.lambda) {
            best = Some(edge);
        }
        match best {
            Some(b) if Some(b) == boundary => Err(OptimizeError::EfficiencyBeyondFamily {
                lambda_min: zero.lambda,
            }),
            Some((_, lambda)) => Ok(lambda),
            None => Err(OptimizeError::NoEfficiencyOptimum {
                ct: last.0,
                cp: last.1,
            }),
        }
    }

    /// The most efficient member near a jump of the family, `(efficiency, lambda)`, when
    /// a member of `seen` (every member the scan evaluated) beats `best` (the most
    /// efficient root of `g`): between that member's neighbours in `seen` the efficiency is
    /// maximised by golden-section search (40 members: the interval shrinks to 1e-8 of
    /// itself), keeping the best member met on the way. `None` when no member beats
    /// `best`, or the one that does is the family's first (`lowest`: the maximum lies
    /// beyond the family there).
    fn jump_edge_maximum(
        &mut self,
        seen: &mut [Member],
        best: Option<f64>,
        lowest: f64,
    ) -> Option<(f64, f64)> {
        let j = self.model.advance_ratio();
        let eta = |m: &Member| (m.ct > 0.0 && m.cp > 0.0).then(|| j * m.ct / m.cp);
        seen.sort_by(|a, b| a.lambda.total_cmp(&b.lambda));
        let (k, top) = seen
            .iter()
            .enumerate()
            .filter_map(|(k, m)| eta(m).map(|e| (k, e)))
            .max_by(|a, b| a.1.total_cmp(&b.1))?;
        if best.is_some_and(|b| top <= b) || seen[k].lambda == lowest {
            return None;
        }
        let (a, b) = (
            seen[k.saturating_sub(1)].lambda,
            seen[(k + 1).min(seen.len() - 1)].lambda,
        );
        let (lambda, e) = numerics::golden_maximum(
            |lambda| {
                self.member(lambda)
                    .ok()
                    .and_then(|m| eta(&m))
                    .unwrap_or(f64::NEG_INFINITY)
            },
            a,
            b,
            40,
        );
        let found = if e > top {
            (e, lambda)
        } else {
            (top, seen[k].lambda)
        };
        Some(found)
    }
}
