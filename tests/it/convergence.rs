//! The optimum converges as the stations grow, and no station's solution wraps: every
//! bundled blade at every bundled segment, from 40 to 2000 Gauss-Legendre stations.

use crate::common::root;
use proptrade::aero::strip::{ModelOptions, StripModel};
use proptrade::mission::{file, study};
use proptrade::optimize;

const STATIONS: [usize; 6] = [40, 100, 200, 300, 1000, 2000];

#[test]
fn optimum_converges_with_stations_and_never_wraps() {
    for mission in [
        "tbm850-loiter-dash.toml",
        "beech1900d-takeoff-climb-cruise.toml",
    ] {
        let m = file::load(&root().join("missions").join(mission)).unwrap();
        let s = study::run(&m).unwrap();
        for d in &s.designs {
            let mut ct = Vec::new();
            for n in STATIONS {
                let options = ModelOptions {
                    stations: n,
                    ..m.options
                };
                let model = StripModel::new(&m.propeller, &d.model.condition, &options).unwrap();
                let design = optimize::optimize(&model, d.objective).unwrap();
                for (st, beta) in model.stations.iter().zip(&design.blade.beta) {
                    // beta - phi0 = alpha_i + alpha: a physical solution stays far from
                    // the 90 deg at which the small-angle model wraps.
                    let angle = (beta - st.advance_angle).to_degrees();
                    assert!(
                        angle.abs() <= 45.0,
                        "{mission} {}: {n} stations, x = {}: beta - phi0 = {angle} deg",
                        d.segment.name,
                        st.x
                    );
                }
                ct.push(design.coefficients.ct);
            }
            let finest = *ct.last().unwrap();
            for (k, &n) in STATIONS.iter().enumerate().skip(2) {
                // Beyond 200 stations the quadrature error of the sqrt(1 - x) tip is far
                // below 1e-4 relative.
                let change = (ct[k] - finest).abs() / finest;
                assert!(
                    change < 1e-4,
                    "{mission} {}: CT {} at {n} stations against {finest}",
                    d.segment.name,
                    ct[k]
                );
            }
            // Monotonic approach, up to the 1e-7 relative noise of the multiplier solve
            // (its tolerance) once the quadrature error falls below it.
            let steps: Vec<f64> = ct.windows(2).map(|w| w[1] - w[0]).collect();
            let noise = 1e-7 * finest;
            let rising = steps.iter().all(|d| *d >= -noise);
            let falling = steps.iter().all(|d| *d <= noise);
            assert!(
                rising || falling,
                "{mission} {}: CT over stations {ct:?} is not monotonic",
                d.segment.name
            );
        }
    }
}
