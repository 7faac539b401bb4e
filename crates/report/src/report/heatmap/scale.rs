//! A heat map's one colour scale: a robust range that an outlier does not stretch, and
//! labelled ticks along it.

/// The colour scale of a set of values: `lo..hi`, where the values outside it (outliers)
/// take the end colours and are marked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    pub lo: f64,
    pub hi: f64,
}

/// How far from the median (in scaled median absolute deviations, `1.4826 MAD`, the
/// normal distribution's standard deviation) a value may lie before it is an outlier.
const OUTLIER_SPREAD: f64 = 5.0;

impl Scale {
    /// The range of the finite `values`: from the least to the largest, but where at least
    /// eight values spread by a median absolute deviation `MAD > 0`, no further from the
    /// median than [`OUTLIER_SPREAD`] times `1.4826 MAD` (a robust range: one blade that
    /// cannot nearly fly a segment would otherwise wash every other cell to one colour).
    /// `None` without finite values.
    pub fn robust(values: impl Iterator<Item = f64>) -> Option<Self> {
        let mut v: Vec<f64> = values.filter(|v| v.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        let (&least, &most) = (v.first()?, v.last()?);
        let median = |s: &[f64]| {
            let n = s.len();
            if n % 2 == 1 {
                s[n / 2]
            } else {
                0.5 * (s[n / 2 - 1] + s[n / 2])
            }
        };
        let m = median(&v);
        let mut deviations: Vec<f64> = v.iter().map(|x| (x - m).abs()).collect();
        deviations.sort_by(f64::total_cmp);
        let spread = OUTLIER_SPREAD * 1.4826 * median(&deviations);
        let (lo, hi) = if v.len() >= 8 && spread > 0.0 {
            // The least and largest values that are no outliers.
            let inside = v.iter().copied().filter(|x| (x - m).abs() <= spread);
            inside.fold((most, least), |(lo, hi), x| (lo.min(x), hi.max(x)))
        } else {
            (least, most)
        };
        Some(Self { lo, hi })
    }

    /// Where `v` lies on the scale, 0 to 1 (clamped; 0.5 for a scale of one value).
    pub fn position(&self, v: f64) -> f64 {
        if self.hi > self.lo {
            ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }

    /// `1` above the scale, `-1` below it, `0` on it.
    pub fn beyond(&self, v: f64) -> i8 {
        if v > self.hi {
            1
        } else if v < self.lo {
            -1
        } else {
            0
        }
    }

    /// Tick values: multiples of a round step (1, 2 or 5 times a power of ten) giving
    /// three to six ticks inside the scale; its two ends alone when it has no width.
    pub fn ticks(&self) -> Vec<f64> {
        let span = self.hi - self.lo;
        if span.is_nan() || span <= 0.0 {
            return vec![self.lo];
        }
        let raw = span / 4.0;
        let power = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * power)
            .find(|s| span / s <= 5.0 + 1e-9)
            .unwrap_or(10.0 * power);
        let first = (self.lo / step).ceil();
        let last = (self.hi / step).floor();
        let mut ticks: Vec<f64> = (first as i64..=last as i64)
            .map(|k| k as f64 * step)
            .collect();
        if ticks.len() < 2 {
            ticks = vec![self.lo, self.hi];
        }
        ticks
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_outlier_does_not_stretch_the_scale() {
        let mut values: Vec<f64> = (0..20).map(|k| 43.7 + 0.01 * f64::from(k)).collect();
        values.push(80.0);
        let s = Scale::robust(values.iter().copied()).unwrap();
        assert!(s.hi < 43.9 && s.lo == 43.7, "{s:?}");
        assert_eq!(s.beyond(80.0), 1);
        assert_eq!(s.beyond(43.8), 0);
        // Few values: the plain range.
        let s = Scale::robust([1.0, 2.0, 100.0].into_iter()).unwrap();
        assert_eq!((s.lo, s.hi), (1.0, 100.0));
    }

    #[test]
    fn ticks_are_round_and_inside() {
        let s = Scale {
            lo: 43.74,
            hi: 43.84,
        };
        let t = s.ticks();
        assert!(t.len() >= 3 && t.len() <= 6, "{t:?}");
        assert!(
            t.iter().all(|&v| v >= s.lo - 1e-12 && v <= s.hi + 1e-12),
            "{t:?}"
        );
        assert!(
            t.windows(2).all(|w| ((w[1] - w[0]) - 0.02).abs() < 1e-9),
            "{t:?}"
        );
    }
}
