//! An analytic sectional distribution and a test beam.

use springing::beam::DryModes;
use springing::ship::Ship;
use springing::strip::SectionalCoefficients;
use std::path::Path;

/// a(x) = Σ a_i x^i, b(x) = Σ b_i x^i, B(x) = Σ c_i x^i on [x0, x1], the
/// same at every frequency (cubic polynomials: integrated exactly).
pub struct Polynomial {
    pub a: [f64; 4],
    pub b: [f64; 4],
    pub breadth: [f64; 4],
    pub x0: f64,
    pub x1: f64,
}

fn eval(c: &[f64; 4], x: f64) -> f64 {
    c[0] + x * (c[1] + x * (c[2] + x * c[3]))
}

impl SectionalCoefficients for Polynomial {
    fn added_mass(&self, x: f64, _omega: f64) -> f64 {
        eval(&self.a, x)
    }
    fn damping(&self, x: f64, _omega: f64) -> f64 {
        eval(&self.b, x)
    }
    fn breadth(&self, x: f64) -> f64 {
        eval(&self.breadth, x)
    }
    fn extent(&self) -> (f64, f64) {
        (self.x0, self.x1)
    }
}

/// ∫_{x0}^{x1} x^n · poly(x) dx in closed form.
pub fn moment(c: &[f64; 4], n: i32, x0: f64, x1: f64) -> f64 {
    (0..4)
        .map(|i| {
            let p = n + i as i32 + 1;
            c[i] * (x1.powi(p) - x0.powi(p)) / p as f64
        })
        .sum()
}

/// A fore–aft asymmetric sectional distribution on [0, 100].
pub fn asymmetric() -> Polynomial {
    Polynomial {
        a: [4.0e4, 900.0, -4.0, -0.04],
        b: [1.5e4, -120.0, 3.0, -0.01],
        breadth: [8.0, 0.1, -1.0e-3, 0.0],
        x0: 0.0,
        x1: 100.0,
    }
}

/// Dry modes of a non-uniform 100 m beam with `flexible` flexible modes.
pub fn beam(flexible: usize) -> DryModes {
    let text = format!(
        "[ship]\nname = \"strip test\"\nlength_pp = 100.0\nwater_density = 1000.0\n\n\
         [structure]\nx = [0.0, 40.0, 100.0]\nmass_per_length = [15000.0, 30000.0, 20000.0]\n\
         rotary_inertia_per_length = [5e4, 1e5, 6e4]\nbending_stiffness = [1e11, 2e11, 1.5e11]\n\
         shear_stiffness = [2e10, 4e10, 3e10]\n\n[analysis]\nelements = 60\nflexible_modes = {flexible}\n"
    );
    let ship = Ship::from_toml(&text, Path::new("strip.toml")).expect("valid");
    DryModes::new(&ship.structure, &ship.analysis).expect("modes")
}
