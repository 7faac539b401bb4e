//! A trailing-edge camber flap on a blade section (`docs/model.md` §8e).

/// Thin-airfoil theory's flap effectiveness `tau = -d alpha_0 / d delta` of a plain flap
/// of chord fraction `e` (`0 < e < 1`): with the hinge at `x/c = 1 - e`, i.e. at Glauert's
/// angle `theta_f = acos(2 e - 1)`, `tau = 1 - (theta_f - sin theta_f)/pi` (Glauert 1927,
/// "Theoretical relationships for an aerofoil with hinged flap", ARC R&M 1095; Abbott & von
/// Doenhoff, Theory of Wing Sections, §8.2).
pub fn effectiveness(e: f64) -> f64 {
    let theta = (2.0 * e - 1.0).acos();
    1.0 - (theta - theta.sin()) / std::f64::consts::PI
}

/// A plain trailing-edge flap on a section: its chord fraction `E`, the share `eta` of
/// thin-airfoil theory's effectiveness it has and its drag factor `k`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flap {
    pub chord_fraction: f64,
    pub effectiveness: f64,
    pub drag_factor: f64,
}

impl Flap {
    /// `tau(E) eta`: the angle of attack [rad] a deflection of 1 rad adds (the zero-lift
    /// angle moves by minus that).
    pub fn angle_per_deflection(&self) -> f64 {
        effectiveness(self.chord_fraction) * self.effectiveness
    }

    /// `k E`: the drag coefficient a deflection adds per rad squared.
    pub fn drag_per_deflection_squared(&self) -> f64 {
        self.drag_factor * self.chord_fraction
    }
}

pub use crate::propeller::flap::{DEFAULT_DRAG_FACTOR, DEFAULT_EFFECTIVENESS};

impl Flap {
    /// The section flap of a blade's flap geometry.
    pub fn of(g: &crate::propeller::flap::FlapGeometry) -> Self {
        Self {
            chord_fraction: g.chord_fraction,
            effectiveness: g.effectiveness,
            drag_factor: g.drag_factor,
        }
    }
}

/// What a blade's flap, as set, does at the station at `x`: the blade angle it adds
/// `tau eta delta` [rad] and the drag coefficient `k E delta^2` (both 0 off the flap).
pub fn at_station(flap: &crate::propeller::flap::BladeFlap, x: f64) -> (f64, f64) {
    if !flap.geometry.covers(x) {
        return (0.0, 0.0);
    }
    let f = Flap::of(&flap.geometry);
    let d = flap.deflection;
    (
        f.angle_per_deflection() * d,
        f.drag_per_deflection_squared() * d * d,
    )
}

#[cfg(test)]
mod tests {
    /// Against thin-airfoil theory integrated numerically: the zero-lift angle of a camber
    /// line `alpha_0 = -(1/pi) int_0^pi (dz/dx)(cos theta - 1) d theta` (Abbott & von
    /// Doenhoff Eq. 4.23), with `dz/dx = -delta` on the flap (`x/c > 1 - e`) and 0 ahead of
    /// it, by the midpoint rule over 200,000 panels (error ~1e-10, the slope's jump at the
    /// hinge included), at chord fractions 0.1 to 0.4; `tau = -alpha_0/delta`.
    #[test]
    fn effectiveness_is_thin_airfoil_theory() {
        use std::f64::consts::PI;
        for e in [0.1, 0.15, 0.2, 0.25, 0.3, 0.4] {
            let delta = 0.1;
            let n = 200_000;
            let h = PI / n as f64;
            let integral: f64 = (0..n)
                .map(|k| {
                    let theta = (k as f64 + 0.5) * h;
                    let x = 0.5 * (1.0 - theta.cos());
                    let slope = if x > 1.0 - e { -delta } else { 0.0 };
                    slope * (theta.cos() - 1.0) * h
                })
                .sum();
            let alpha0 = -integral / PI;
            let tau = -alpha0 / delta;
            assert!(
                (tau - super::effectiveness(e)).abs() < 1e-5,
                "E = {e}: {tau} against {}",
                super::effectiveness(e)
            );
        }
        // By hand for a quarter-chord flap: theta_f = 2 pi/3, tau = 1/3 + sqrt(3)/(2 pi).
        let quarter = 1.0 / 3.0 + 3f64.sqrt() / (2.0 * std::f64::consts::PI);
        assert!((super::effectiveness(0.25) - quarter).abs() < 1e-12);
    }
}
