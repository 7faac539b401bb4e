//! The attached branch of a blended table (`TablePolar::new`): the angles of its least and
//! greatest lift and of its least drag, found over the two blended files' own angles and
//! refined between them, without allocating (once per station and Reynolds number, so once
//! per station and wake iteration in the displaced wake).

use super::TablePolar;
use crate::numerics::{self, Bracket};

/// The extremes of the blended table's lift: the angles [rad] and their lift.
#[derive(Debug, Clone, Copy)]
pub(super) struct Extremes {
    pub lowest: f64,
    pub highest: f64,
}

/// The sorted union of two sorted lists within `[lo, hi]`, each value once.
#[derive(Clone)]
struct Merged<'a> {
    a: &'a [f64],
    b: &'a [f64],
    lo: f64,
    hi: f64,
    last: Option<f64>,
}

impl Iterator for Merged<'_> {
    type Item = f64;

    fn next(&mut self) -> Option<f64> {
        loop {
            let next = match (self.a.first(), self.b.first()) {
                (Some(&x), Some(&y)) if x <= y => {
                    self.a = &self.a[1..];
                    x
                }
                (_, Some(&y)) => {
                    self.b = &self.b[1..];
                    y
                }
                (Some(&x), None) => {
                    self.a = &self.a[1..];
                    x
                }
                (None, None) => return None,
            };
            if next > self.hi {
                return None;
            }
            if next < self.lo || self.last == Some(next) {
                continue;
            }
            self.last = Some(next);
            return Some(next);
        }
    }
}

/// Of `angles`, the one whose `value` is the least (the first of equal ones) or, with
/// `last_greatest`, the greatest (the last of equal ones), with its neighbours in the list
/// (itself at an end).
fn extreme_with_neighbours(
    angles: impl Iterator<Item = f64>,
    value: impl Fn(f64) -> f64,
    last_greatest: bool,
) -> Option<(f64, f64, f64)> {
    let mut best: Option<(f64, f64, f64, Option<f64>)> = None; // (angle, value, before, after)
    let mut previous: Option<f64> = None;
    for x in angles {
        if let Some(b) = &mut best
            && b.3.is_none()
        {
            b.3 = Some(x);
        }
        let v = value(x);
        let better = best
            .as_ref()
            .is_none_or(|b| if last_greatest { v >= b.1 } else { v < b.1 });
        if better {
            best = Some((x, v, previous.unwrap_or(x), None));
        }
        previous = Some(x);
    }
    best.map(|(x, _, before, after)| (x, before, after.unwrap_or(x)))
}

impl TablePolar {
    /// The blended table's incompressible lift and its first two derivatives in the angle
    /// at `alpha` (within its angles).
    fn table_lift(&self, alpha: f64) -> (f64, f64, f64) {
        let of = |k: usize| {
            let c = &self.data.curves[k];
            numerics::hermite(&c.alpha, &c.cl, &c.dcl, alpha)
        };
        let a = of(self.lo);
        if self.lo == self.hi || self.weight == 0.0 {
            return a;
        }
        let (b, w) = (of(self.hi), self.weight);
        (
            (1.0 - w) * a.0 + w * b.0,
            (1.0 - w) * a.1 + w * b.1,
            (1.0 - w) * a.2 + w * b.2,
        )
    }

    /// The blended table's incompressible lift at `alpha` (within its angles).
    pub(super) fn table_lift_value(&self, alpha: f64) -> f64 {
        self.table_lift(alpha).0
    }

    /// The blended table's drag coefficient at `alpha` (within its angles).
    fn table_drag(&self, alpha: f64) -> f64 {
        let of = |k: usize| {
            let c = &self.data.curves[k];
            numerics::hermite(&c.alpha, &c.cd, &c.dcd, alpha).0
        };
        let a = of(self.lo);
        if self.lo == self.hi || self.weight == 0.0 {
            return a;
        }
        (1.0 - self.weight) * a + self.weight * of(self.hi)
    }

    /// The blended files' own angles within the table's common range, in order.
    fn own_angles(&self) -> Merged<'_> {
        Merged {
            a: &self.data.curves[self.lo].alpha,
            b: &self.data.curves[self.hi].alpha,
            lo: self.alpha_min,
            hi: self.alpha_max,
            last: None,
        }
    }

    /// The angle of the blended lift's extreme (`sign` 1: its maximum, -1: its minimum)
    /// near the table angle `at`, between its neighbours `before` and `after`: where the
    /// slope `sign dCl/dalpha` changes sign on either side of `at`, its root by Newton's
    /// method safeguarded in that bracket (`numerics::safeguarded_newton`; a cubic Hermite
    /// blend's extremes lie between the files' angles); where the slope has the same sign
    /// at both ends of the side it points to, golden-section search between the
    /// neighbours; at a vanishing slope, `at`. The refined angle is kept only where its
    /// lift beats `at`'s.
    fn refined(&self, at: f64, (before, after): (f64, f64), sign: f64) -> f64 {
        let slope = |x: f64| {
            let (_, d1, d2) = self.table_lift(x);
            (sign * d1, sign * d2)
        };
        let s_at = slope(at).0;
        let (a, b) = if s_at > 0.0 {
            (at, after)
        } else {
            (before, at)
        };
        if b <= a {
            return at;
        }
        let (fa, fb) = (slope(a).0, slope(b).0);
        let x = if fa > 0.0 && fb < 0.0 {
            numerics::safeguarded_newton(slope, Bracket { a, fa, b, fb }, None, 1e-12)
        } else if s_at == 0.0 || before >= after {
            return at;
        } else {
            // No sign change at the ends (the segment's cubic rises and falls and rises
            // again): golden-section search over both neighbours' interval (40 steps: it
            // shrinks to 4e-9 of itself).
            numerics::golden_maximum(|x| sign * self.table_lift(x).0, before, after, 40).0
        };
        if sign * self.table_lift(x).0 > sign * self.table_lift(at).0 {
            x
        } else {
            at
        }
    }

    /// The attached branch's ends: from the angle of the blended lift's minimum to that of
    /// its maximum (the maximum taken above the minimum), over the files' angles and
    /// refined between them ([`refined`](Self::refined)).
    pub(super) fn lift_extremes(&self) -> Extremes {
        let lift = |x: f64| self.table_lift(x).0;
        let Some((lowest, before, after)) = extreme_with_neighbours(self.own_angles(), lift, false)
        else {
            return Extremes {
                lowest: self.alpha_min,
                highest: self.alpha_max,
            };
        };
        let above = self.own_angles().filter(move |&x| x > lowest);
        let highest = match extreme_with_neighbours(above, lift, true) {
            // The neighbours in the whole list: the one before the maximum may be the
            // minimum itself or below it.
            Some((highest, _, after_high)) => {
                let before_high = self
                    .own_angles()
                    .take_while(|&x| x < highest)
                    .last()
                    .unwrap_or(highest);
                self.refined(highest, (before_high, after_high), 1.0)
            }
            None => self.alpha_max,
        };
        Extremes {
            lowest: self.refined(lowest, (before, after), -1.0),
            highest,
        }
    }

    /// The table's lift at the attached branch's least drag (XROTOR's `CLDMIN`): over the
    /// files' angles from `lowest` to `highest` (at `lowest` where there are none).
    pub(super) fn lift_at_least_drag(&self, lowest: f64, highest: f64) -> f64 {
        let least = self
            .own_angles()
            .filter(|&x| x >= lowest && x <= highest)
            .map(|x| (x, self.table_drag(x)))
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .map_or(lowest, |p| p.0);
        self.table_lift(least).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merges_two_sorted_lists_once_each_within_the_range() {
        let m = Merged {
            a: &[-1.0, 0.0, 1.0, 2.0, 5.0],
            b: &[0.0, 0.5, 2.0, 3.0],
            lo: -0.5,
            hi: 3.0,
            last: None,
        };
        assert_eq!(m.collect::<Vec<_>>(), vec![0.0, 0.5, 1.0, 2.0, 3.0]);
    }

    #[test]
    fn finds_the_first_least_and_the_last_greatest_with_neighbours() {
        let xs = [0.0, 1.0, 2.0, 3.0, 4.0];
        let v = |x: f64| [3.0, 1.0, 1.0, 5.0, 5.0][x as usize];
        assert_eq!(
            extreme_with_neighbours(xs.iter().copied(), v, false),
            Some((1.0, 0.0, 2.0))
        );
        assert_eq!(
            extreme_with_neighbours(xs.iter().copied(), v, true),
            Some((4.0, 3.0, 4.0))
        );
    }
}
