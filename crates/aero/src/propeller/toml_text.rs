//! A propeller as the text of a propeller file (`[propeller]` and its tables), which
//! `Propeller::load` reads back.

use super::Propeller;
use toml::Value;

impl Propeller {
    /// The propeller as a TOML document in the input format (angles in degrees, full
    /// precision so that a round trip reproduces the analysis).
    pub fn to_toml(&self) -> String {
        let fmt_array = |v: &[f64]| {
            let items: Vec<String> = v.iter().map(|a| format!("{a:?}")).collect();
            format!("[{}]", items.join(", "))
        };
        let mut out = String::new();
        out.push_str("[propeller]\n");
        out.push_str(&format!("name = {}\n", Value::String(self.name.clone())));
        if let Some(n) = &self.notes {
            out.push_str(&format!("notes = {}\n", Value::String(n.clone())));
        }
        out.push_str(&format!("blades = {}\n", self.blades));
        match &self.diameter_text {
            Some(t) => out.push_str(&format!("diameter = {}\n", Value::String(t.clone()))),
            None => out.push_str(&format!("diameter = \"{:?} m\"\n", self.diameter)),
        }
        out.push_str(&format!("hub_ratio = {:?}\n", self.hub_ratio));
        out.push_str(&format!("lift_slope = {:?}\n", self.lift_slope));
        out.push_str(&format!(
            "zero_lift_angle = \"{:?} deg\"\n",
            self.zero_lift_angle.to_degrees()
        ));
        out.push_str(&format!("korn_factor = {:?}\n", self.korn_factor));
        out.push_str("\n[propeller.span]\n");
        out.push_str(&format!("x = {}\n", fmt_array(&self.x)));
        out.push_str(&format!(
            "chord_over_radius = {}\n",
            fmt_array(&self.chord_over_radius)
        ));
        out.push_str(&format!(
            "thickness_ratio = {}\n",
            fmt_array(&self.thickness_ratio)
        ));
        out.push_str(&format!("cd_min = {}\n", fmt_array(&self.cd_min)));
        out.push_str(&format!(
            "cl_at_min_drag = {}\n",
            fmt_array(&self.cl_min_drag)
        ));
        if let Some(beta) = &self.beta {
            let items: Vec<String> = beta
                .iter()
                .map(|b| format!("\"{:?} deg\"", b.to_degrees()))
                .collect();
            out.push_str(&format!("beta = [{}]\n", items.join(", ")));
        }
        if let Some(p) = &self.parametric {
            out.push_str(&p.to_toml());
        }
        if let Some(t) = &self.table {
            out.push_str(&format!("\n[propeller.polar]\n{}", t.toml_keys()));
        }
        for s in &self.sections {
            out.push_str(&format!(
                "\n[[propeller.section]]\nx = {:?}\n{}",
                s.x,
                s.polar.toml_keys()
            ));
        }
        if let Some(f) = &self.flap {
            out.push_str(&f.to_toml());
        }
        if let Some(m) = &self.designed_with {
            out.push_str(&m.to_toml());
        }
        out
    }
}
