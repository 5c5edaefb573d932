//! Confined turbulence driven by a moving cylinder (survey §3.1.4, after Monaghan 2017,
//! doi:10.1016/j.euromechflu.2017.03.011): fluid in the unit box with no-slip walls, stirred
//! by a cylinder of radius R whose centre follows the Lissajous path (survey eqs. 3.11-3.12)
//!
//! x = 0.5 + A sin(2π t/P), y = 0.5 + A sin(4π t/P), A = 0.25, P = 5,
//!
//! started smoothly over `ramp` (the path runs on the time τ(t) of
//! [`smooth_start`](sph_runtime::solver::smooth_start)). The survey's r = 0.7 cannot be: the
//! path alone spans [0.25, 0.75] (ERRATA: the true value is not in the survey, and Monaghan's
//! paper was not reachable); R = 0.1 leaves 0.15 between the cylinder and a wall at the path's
//! ends, 7 particles at nx = 50. Re = U (2R)/ν with U = A (2π/P) √5, the cylinder's largest
//! speed; c0 = 10 U; artificial viscosity α = 0.02 (Marrone et al.'s δ-SPH value: wcsph
//! without one gains energy until a particle leaves the box, at t ≈ 5 at nx = 50; edac and
//! tvf have none). The cylinder and the walls are particle sets with Adami's condition; the
//! cylinder is rings of particles inside its radius ([`disc`]), the fluid the lattice outside.
//!
//! Diagnostics: the kinetic energy and the enstrophy Z = ½ Σ (m/ρ) ω² of the fluid (ω from the
//! corrected SPH velocity gradient, the walls and the cylinder as sources with their own
//! velocity); the figure shows both histories and the vorticity at the end.

use std::f64::consts::PI;

use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::solver::{Motion, RigidMotion, WalledBox};
use sph_runtime::{Particles, Result, Vector};

use super::build::{disc, fluid_set, lattice, solid_set, wall_layers};
use super::dissipation::{enstrophy_and_model_dissipation, vorticity_points};
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 9] = [
    Parameter::new(
        "nx",
        "Particles across the box",
        "50",
        Rule::AtLeast { min: 10, what: "the box needs at least 10 particles across" },
    ),
    Parameter::new("re", "Reynolds number U (2R)/ν of the cylinder at its largest speed U", "1000", Rule::Positive),
    Parameter::new(
        "radius",
        "Cylinder radius R",
        "0.1",
        Rule::Within { lo: 0.0, hi: 0.25, what: "the radius must keep the cylinder off the walls: it is" },
    ),
    Parameter::new(
        "amplitude",
        "Amplitude A of the Lissajous path",
        "0.25",
        Rule::Within { lo: 0.0, hi: 0.5, what: "the path must stay in the box: A is" },
    ),
    Parameter::new("period", "Period P of the path's x (y goes twice as fast)", "5", Rule::Positive),
    Parameter::new("ramp", "Time over which the cylinder starts", "0.5", Rule::Positive),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
    super::artificial_viscosity("0.02"),
];

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct DrivenBox {
    /// Particles across.
    pub nx: usize,
    /// Reynolds number of the cylinder.
    pub re: f64,
    /// Cylinder radius.
    pub radius: f64,
    /// Path amplitude.
    pub amplitude: f64,
    /// Path period.
    pub period: f64,
    /// Start ramp.
    pub ramp: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
    /// Artificial viscosity α.
    pub alpha: f64,
}

impl DrivenBox {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        let mut case = DrivenBox {
            nx: values.integer("nx") as usize,
            re: values.real("re"),
            radius: values.real("radius"),
            amplitude: values.real("amplitude"),
            period: values.real("period"),
            ramp: values.real("ramp"),
            hdx: values.real("hdx"),
            c0: 0.0,
            alpha: values.real("alpha"),
        };
        case.c0 = values.optional_real("c0").unwrap_or(10.0 * case.speed());
        if case.amplitude + case.radius > 0.5 - 2.0 * case.dx() {
            return Err(format!(
                "--radius {} with --amplitude {}: the cylinder would come within 2Δx of a wall (A + R must stay below {})",
                case.radius,
                case.amplitude,
                0.5 - 2.0 * case.dx()
            ));
        }
        Ok(case)
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        1.0 / self.nx as f64
    }

    /// Smoothing length.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    /// The cylinder's largest speed A (2π/P) √5, where both of its path's sines peak together.
    pub fn speed(&self) -> f64 {
        self.amplitude * 2.0 * PI / self.period * 5f64.sqrt()
    }

    /// ν = U (2R)/Re.
    pub fn nu(&self) -> f64 {
        self.speed() * 2.0 * self.radius / self.re
    }

    fn centre(&self) -> Vector<2> {
        Vector::<2>::new(0.5, 0.5)
    }
}

impl Case<2> for DrivenBox {
    fn name(&self) -> &str {
        "driven-box"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", Value::Real(self.re)),
            ("radius", Value::Real(self.radius)),
            ("amplitude", Value::Real(self.amplitude)),
            ("period", Value::Real(self.period)),
            ("ramp", Value::Real(self.ramp)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
            ("alpha", Value::Real(self.alpha)),
        ])
    }

    fn fluid(&self) -> Fluid {
        let mut fluid = Fluid::new(1.0, self.c0, self.nu(), self.speed(), self.dx(), self.h());
        fluid.solids = vec!["wall".into(), "cylinder".into()];
        fluid.artificial_viscosity = self.alpha;
        fluid
    }

    fn walled_box(&self) -> Option<WalledBox<2>> {
        Some(WalledBox { lo: Vector::zeros(), hi: Vector::repeat(1.0) })
    }

    fn domain(&self) -> Result<Domain<2>> {
        let t = wall_layers(self.h(), self.dx()) as f64 * self.dx();
        Domain::new(Vector::repeat(-t), Vector::repeat(1.0 + t), [false, false])
    }

    fn particles(&self) -> Result<Particles<2>> {
        let (dx, h, n) = (self.dx(), self.h(), self.nx);
        let outside: Vec<_> = lattice(Vector::zeros(), [n, n], dx)
            .into_iter()
            .filter(|x| (x - self.centre()).norm() > self.radius)
            .collect();
        let count = outside.len();
        let fluid = fluid_set(outside, vec![Vector::zeros(); count], dx * dx, h, vec![1.0; count], vec![0.0; count])?;
        let layers = wall_layers(h, dx);
        let inside = disc(self.centre(), self.radius, dx, layers);
        let t = layers as f64 * dx;
        let mut walls = lattice(Vector::<2>::new(-t, -t), [n + 2 * layers, layers], dx);
        walls.extend(lattice(Vector::<2>::new(-t, 1.0), [n + 2 * layers, layers], dx));
        walls.extend(lattice(Vector::<2>::new(-t, 0.0), [layers, n], dx));
        walls.extend(lattice(Vector::<2>::new(1.0, 0.0), [layers, n], dx));
        let (wall_count, body_count) = (walls.len(), inside.len());
        let mut particles = Particles::new();
        particles.add(fluid)?;
        particles.add(solid_set("wall", walls, vec![Vector::zeros(); wall_count], 1.0, dx, h)?)?;
        particles.add(solid_set("cylinder", inside, vec![Vector::zeros(); body_count], 1.0, dx, h)?)?;
        Ok(particles)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + self.speed())).min(0.125 * h * h / self.nu())
    }

    fn motions(&self) -> Vec<(String, Box<dyn Motion<2>>)> {
        let (a, w) = (self.amplitude, 2.0 * PI / self.period);
        let path = move |tau: f64| {
            let (s1, c1) = (w * tau).sin_cos();
            let (s2, c2) = (2.0 * w * tau).sin_cos();
            [
                Vector::<2>::new(a * s1, a * s2),
                Vector::<2>::new(a * w * c1, 2.0 * a * w * c2),
                Vector::<2>::new(-a * w * w * s1, -4.0 * a * w * w * s2),
            ]
        };
        vec![("cylinder".into(), Box::new(RigidMotion::translation(self.centre(), self.ramp, path)))]
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["enstrophy", "max_vorticity"]
    }

    fn diagnostics(&self, system: &System<2>, _: f64) -> Result<Vec<f64>> {
        // The enstrophy ½ Σ (m/ρ) ω² and the largest |ω| (the kinetic energy is the driver's).
        let [z, max_vorticity, _] = enstrophy_and_model_dissipation(system.domain(), system.particles())?;
        Ok(vec![z, max_vorticity])
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let last = |name: &str| run.history.last(name).unwrap_or(f64::NAN);
        let err = |e: sph_runtime::SphError| e.to_string();
        if let Some(dir) = run.dir {
            let times = run.history.times();
            let series = |name: &str| times.iter().copied().zip(run.history.column(name)).collect::<Vec<_>>();
            plot::charts(
                &dir.join("driven-box.png"),
                &[
                    Chart {
                        title: format!(
                            "driven box, {}, nx = {}, Re = {}: kinetic energy",
                            run.scheme, self.nx, self.re
                        ),
                        x_label: "t".into(),
                        y_label: "E_k = Σ ½ m |v|²".into(),
                        series: vec![Series::new(run.scheme, series("kinetic_energy"), Mark::Line)],
                    },
                    Chart {
                        title: "enstrophy".into(),
                        x_label: "t".into(),
                        y_label: "Z = ½ Σ (m/ρ) ω²".into(),
                        series: vec![Series::new(run.scheme, series("enstrophy"), Mark::Line)],
                    },
                ],
            )?;
            let points = vorticity_points(run.system.domain(), run.system.particles()).map_err(err)?;
            plot::scalar_field(
                &dir.join("driven-box-vorticity.png"),
                &points,
                (0.0, 1.0),
                (0.0, 1.0),
                &format!("vorticity at t = {:.2}", run.t),
            )?;
        }
        Ok(vec![("enstrophy".into(), last("enstrophy")), ("max_vorticity".into(), last("max_vorticity"))])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case() -> DrivenBox {
        let values = Values::parse(&PARAMETERS, [("nx", "40")]).unwrap();
        DrivenBox::from_values(&values).unwrap()
    }

    #[test]
    fn the_cylinder_follows_the_lissajous_path() {
        let case = case();
        let motion = &case.motions()[0].1;
        let centre = case.centre();
        // After the ramp the path is the survey's, shifted by the ramp's half: τ = t − T/2.
        let t = 3.0;
        let tau = t - 0.5 * case.ramp;
        let [x, v, _] = motion.state(&centre, t);
        let w = 2.0 * PI / case.period;
        assert!((x.x - (0.5 + 0.25 * (w * tau).sin())).abs() < 1e-12);
        assert!((x.y - (0.5 + 0.25 * (2.0 * w * tau).sin())).abs() < 1e-12);
        assert!(v.norm() <= case.speed() * (1.0 + 1e-12));
        // At rest at the start.
        assert_eq!(motion.state(&centre, 0.0)[1], Vector::<2>::zeros());
    }

    #[test]
    fn the_fluid_fills_the_box_around_the_cylinder() {
        let case = case();
        let particles = case.particles().unwrap();
        let (fluid, body) = (particles.get("fluid").unwrap(), particles.get("cylinder").unwrap());
        assert!(fluid.vector("x").unwrap().iter().all(|x| (x - case.centre()).norm() > case.radius));
        assert!(body.vector("x").unwrap().iter().all(|x| (x - case.centre()).norm() < case.radius));
        assert!(fluid.len() < 40 * 40 && fluid.len() > 40 * 40 - 60, "{}", fluid.len());
        let e = Values::parse(&PARAMETERS, [("radius", "0.24")]).unwrap();
        assert!(DrivenBox::from_values(&e).unwrap_err().contains("within 2Δx of a wall"));
    }
}
