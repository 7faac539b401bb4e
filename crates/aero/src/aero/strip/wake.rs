//! The wake model: the paper's light-loading helix, or the helix displaced by the induced
//! velocity with the full velocity triangle (`docs/model.md` §4d).
//!
//! Displaced (Betz's displaced rigid helicoid; XROTOR's wake advance ratio after
//! Theodorsen; Larrabee and Adkins-Liebeck in design form): the wake is a rigid helix of
//! advance ratio `l_w` with `l_w eta_i = J/pi`, `eta_i = J CT_i/CP_i` the blade's inviscid
//! efficiency. At a station, with `phi_w = atan(l_w/x)` and `eps = phi_w - phi0`, the
//! induced velocity is normal to the wake helix, so
//! - `sin(alpha_i) = b_w Cl`, `b_w = sigma cos(eps)/(8 x G_w sin(phi_w))` (`G_w`: Goldstein's
//!   factor at pitch `l_w`),
//! - `W = V0 cos(eps)/cos(alpha_i - eps)` (the speed component along the wake helix is
//!   `V0`'s), which scales the integrands by `(W/V0)^2` and sets the section's Mach and
//!   Reynolds numbers.
//!
//! At `l_w = J/pi` and small `Cl` it is the light model: `alpha_i = b Cl`, `W = V0`.

/// Which wake the strip theory uses (`[model] wake`, `--wake`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Wake {
    /// The paper's light-loading model: a rigid helix of pitch `J/pi`, `alpha_i = b Cl`,
    /// the local speed `V0`.
    #[default]
    Light,
    /// The helix displaced by the induced velocity (`l_w eta_i = J/pi`) and the full
    /// velocity triangle.
    Displaced,
}

crate::named!(Wake {
    Light => "light",
    Displaced => "displaced",
});

/// The displaced velocity triangle of one station at a frozen wake pitch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    /// `eps = phi_w - phi0` [rad].
    pub eps: f64,
    /// `b_w = sigma cos(eps)/(8 x G_w sin(phi_w))`: `sin(alpha_i)` per unit `Cl`.
    pub b: f64,
    /// `cos(eps)`, kept.
    cos_eps: f64,
}

/// The induced angle and the speed ratio at one lift coefficient, with their derivatives in
/// `Cl`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Induced {
    /// `alpha_i`, `d alpha_i/dCl`, `d^2 alpha_i/dCl^2`.
    pub angle: f64,
    pub slope: f64,
    pub curvature: f64,
    /// `g = (W/V0)^2`, `dg/dCl`, `d^2 g/dCl^2`.
    pub g: f64,
    pub dg: f64,
    pub ddg: f64,
}

/// Largest `|sin(alpha_i)|` taken from `asin`: beyond it the angle continues along the
/// tangent, so that a root search outside the triangle's reach (`|b_w Cl| > 1`, no
/// physical solution) still sees a rising, finite function.
const SIN_REACH: f64 = 0.999;

impl Triangle {
    /// The triangle of displacement `eps` [rad] and `b_w = b`.
    pub fn new(eps: f64, b: f64) -> Self {
        Self {
            eps,
            b,
            cos_eps: eps.cos(),
        }
    }

    /// `alpha_i(Cl)` with `sin(alpha_i) = b Cl`, and `g = (W/V0)^2`, with their first two
    /// derivatives: `alpha_i' = b/cos(alpha_i)`, `alpha_i'' = tan(alpha_i) alpha_i'^2`;
    /// with `t = tan(alpha_i - eps)`, `g' = 2 g t alpha_i'` and
    /// `g'' = 2 g [(1 + 3 t^2) alpha_i'^2 + t alpha_i'']`.
    #[inline]
    pub fn at(&self, cl: f64) -> Induced {
        let s = self.b * cl;
        let (angle, slope, curvature) = if s.abs() <= SIN_REACH {
            let angle = s.asin();
            let cos = (1.0 - s * s).sqrt();
            let slope = self.b / cos;
            (angle, slope, s / cos * slope * slope)
        } else {
            let edge = SIN_REACH.copysign(s);
            let cos = (1.0 - edge * edge).sqrt();
            let slope = self.b / cos;
            (edge.asin() + (cl - edge / self.b) * slope, slope, 0.0)
        };
        let (sd, cd) = (angle - self.eps).sin_cos();
        let ratio = self.cos_eps / cd;
        let g = ratio * ratio;
        let t = sd / cd;
        let dg = 2.0 * g * t * slope;
        let ddg = 2.0 * g * ((1.0 + 3.0 * t * t) * slope * slope + t * curvature);
        Induced {
            angle,
            slope,
            curvature,
            g,
            dg,
            ddg,
        }
    }

    /// The lift coefficient at induced angle `angle` (`|angle| <= pi/2`): `sin(angle)/b`.
    #[inline]
    pub fn lift_at_induced_angle(&self, angle: f64) -> f64 {
        angle.clamp(-SIN_REACH.asin(), SIN_REACH.asin()).sin() / self.b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The derivatives against central differences (h = 1e-6: truncation ~h^2 = 1e-12,
    /// round-off ~1e-16/h = 1e-10, relative to values of order 1-10; 1e-6 is a wide bar),
    /// inside the asin's reach and on its tangent extension.
    #[test]
    fn derivatives_agree_with_finite_differences() {
        let tri = Triangle::new(0.08, 0.7);
        let h = 1e-6;
        for cl in [-1.3, -0.4, 0.0, 0.3, 0.9, 1.3, 1.6] {
            let (m, z, p) = (tri.at(cl - h), tri.at(cl), tri.at(cl + h));
            let fd = |a: f64, b: f64| (b - a) / (2.0 * h);
            assert!((z.slope - fd(m.angle, p.angle)).abs() < 1e-6, "{cl}");
            assert!((z.curvature - fd(m.slope, p.slope)).abs() < 1e-6, "{cl}");
            // g grows as 1/cos^2(alpha_i - eps): relative to its own size.
            let scale = z.g.max(z.dg.abs()).max(z.ddg.abs());
            assert!((z.dg - fd(m.g, p.g)).abs() < 1e-6 * scale, "{cl}");
            assert!((z.ddg - fd(m.dg, p.dg)).abs() < 1e-6 * scale, "{cl}: {z:?}");
        }
    }

    /// At zero lift the induced angle is zero and `W/V0 = 1`; at small lift it is the light
    /// model's `alpha_i = b Cl` to first order (`asin(s) = s + s^3/6`).
    #[test]
    fn small_lift_is_the_light_model() {
        let tri = Triangle::new(0.0, 0.5);
        let z = tri.at(0.0);
        assert_eq!((z.angle, z.g), (0.0, 1.0));
        let cl = 1e-3;
        let w = tri.at(cl);
        assert!((w.angle - 0.5 * cl).abs() < 0.2 * (0.5 * cl).powi(3));
        assert!((w.g - 1.0).abs() < 1e-6);
        assert!((tri.lift_at_induced_angle(w.angle) - cl).abs() < 1e-15);
    }
}
