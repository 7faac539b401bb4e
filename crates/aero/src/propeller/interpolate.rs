//! Linear interpolation in a propeller's spanwise tables.

/// Linear interpolation in a table `(xs, ys)` with increasing `xs`; clamps outside.
pub fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    Interval::of(xs, x).apply(ys)
}

/// Where `x` falls among the nodes `xs`: the node `k` before it and the weight `w` of the
/// next (0 at and beyond the ends), so that several tables on the same nodes are
/// interpolated with one search.
#[derive(Debug, Clone, Copy)]
pub(super) struct Interval {
    k: usize,
    w: f64,
}

impl Interval {
    pub(super) fn of(xs: &[f64], x: f64) -> Self {
        let n = xs.len();
        if n == 1 || x <= xs[0] {
            return Self { k: 0, w: 0.0 };
        }
        if x >= xs[n - 1] {
            return Self { k: n - 1, w: 0.0 };
        }
        let k = xs.partition_point(|&v| v <= x) - 1;
        Self {
            k,
            w: (x - xs[k]) / (xs[k + 1] - xs[k]),
        }
    }

    pub(super) fn apply(self, ys: &[f64]) -> f64 {
        let Self { k, w } = self;
        if w == 0.0 {
            return ys[k];
        }
        ys[k] + w * (ys[k + 1] - ys[k])
    }
}
