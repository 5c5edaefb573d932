//! A water column at rest in an open tank under gravity (Adami, Hu & Adams 2012,
//! doi:10.1016/j.jcp.2012.05.005, §6; PySPH's `hydrostatic_tank.py`): after settling, the
//! pressure is hydrostatic, p = ρ0 g (H − y), and the bottom carries the weight of the water,
//! ρ0 g H. The check of a wall condition: the walls must hold the column without a particle
//! entering them, and the free surface must stay at rest.
//!
//! Here H = 1, the tank 2H wide, g = 1, ρ0 = 1, c0 = 10 √(gH), ν = √(gH) H/Re with Re = 100,
//! h = 1.2 Δx and Monaghan's artificial viscosity α = 0.24 (PySPH's settings; delta-plus
//! takes the same α in δ-SPH's artificial viscosity). The column
//! starts at rest at the reference density ρ0 on a lattice of spacing Δx (every particle of
//! mass ρ0 Δx², so the bottom pressure at equilibrium is exactly ρ0 g H whatever the
//! compression), and gravity is switched on smoothly over t √(g/H) = 1, as PySPH does: so
//! the density the scheme carries is the particles' own from the start, whatever its state
//! equation. (Starting from the hydrostatic pressure with ρ = ρ0 + p/c0² leaves the Tait
//! law's pressure 3 % too high at the bottom for good: continuity keeps that offset.)

use sph_runtime::analysis::probe::shepard;
use sph_runtime::dsl::System;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::{fluid_set, lattice, solid_set, wall_layers};
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 5] = [
    Parameter::new(
        "nx",
        "Particles over the water depth H",
        "20",
        Rule::AtLeast { min: 4, what: "the column needs at least 4 particles over its depth" },
    ),
    Parameter::new("re", "Reynolds number √(gH) H / ν", "100", Rule::Positive),
    Parameter::smoothing_ratio("1.2"),
    Parameter::optional("c0", "Sound speed c0 (default 10 √(gH))", Rule::Positive),
    super::artificial_viscosity("0.24"),
];

/// Gravity.
const G: f64 = 1.0;

/// The time over which gravity is switched on, in units of √(H/g).
const RAMP: f64 = 1.0;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct HydrostaticTank {
    /// Particles over the depth.
    pub nx: usize,
    /// Reynolds number.
    pub re: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
    /// Artificial viscosity α.
    pub alpha: f64,
}

impl HydrostaticTank {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(HydrostaticTank {
            nx: values.integer("nx") as usize,
            re: values.real("re"),
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0 * G.sqrt()),
            alpha: values.real("alpha"),
        })
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        1.0 / self.nx as f64
    }

    /// Smoothing length.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    /// The tank's width.
    pub fn width(&self) -> f64 {
        2.0
    }

    /// The wall's thickness.
    fn thickness(&self) -> f64 {
        wall_layers(self.h(), self.dx()) as f64 * self.dx()
    }

    /// The pressure at the bottom, y = 0, over the middle half of the tank: Shepard's
    /// interpolation from the fluid and the walls (whose pressure is the extrapolated one), at
    /// 21 points, averaged; and the pressure on the centre line at `heights`.
    fn pressures(&self, system: &System<2>, heights: &[f64]) -> Result<(f64, Vec<Option<f64>>)> {
        let particles = system.particles();
        let sets = [particles.get("fluid")?, particles.get("wall")?];
        let pressure = |s: &sph_runtime::ParticleSet<2>, i: usize| s.scalar("p").map_or(f64::NAN, |p| p[i]);
        let w = self.width();
        let bottom: Vec<Vector<2>> =
            (0..=20).map(|k| Vector::<2>::new(0.25 * w + 0.5 * w * k as f64 / 20.0, 0.0)).collect();
        let values = shepard(&QuinticSpline, system.domain(), &sets, &bottom, pressure)?;
        let mean = values.iter().flatten().sum::<f64>() / values.iter().flatten().count().max(1) as f64;
        let centre: Vec<Vector<2>> = heights.iter().map(|&y| Vector::<2>::new(0.5 * w, y)).collect();
        Ok((mean, shepard(&QuinticSpline, system.domain(), &sets, &centre, pressure)?))
    }

    /// How far the fluid is from rest and from the walls: max |v|, and the smallest distance
    /// of a fluid particle into the tank's inside (negative when one is inside a wall).
    fn settled(&self, system: &System<2>) -> Result<(f64, f64)> {
        let fluid = system.particles().get("fluid")?;
        let (x, v) = (fluid.vector("x")?, fluid.vector("v")?);
        let max_velocity = v.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let clearance = x.iter().map(|x| x.y.min(x.x).min(self.width() - x.x)).fold(f64::INFINITY, f64::min);
        Ok((max_velocity, clearance))
    }
}

impl Case<2> for HydrostaticTank {
    fn name(&self) -> &str {
        "hydrostatic-tank"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", Value::Real(self.re)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
            ("alpha", Value::Real(self.alpha)),
        ])
    }

    fn fluid(&self) -> Fluid {
        let speed = G.sqrt();
        let mut fluid = Fluid::new(1.0, self.c0, speed / self.re, speed, self.dx(), self.h());
        fluid.body_force = vec![0.0, -G];
        fluid.body_force_ramp = RAMP;
        fluid.solids = vec!["wall".into()];
        fluid.free_surface = true;
        fluid.artificial_viscosity = self.alpha;
        fluid
    }

    fn domain(&self) -> Result<Domain<2>> {
        let t = self.thickness();
        Domain::new(Vector::<2>::new(-t, -t), Vector::<2>::new(self.width() + t, 2.0), [false, false])
    }

    fn particles(&self) -> Result<Particles<2>> {
        let (dx, h) = (self.dx(), self.h());
        let across = (self.width() / dx).round() as usize;
        let x = lattice(Vector::zeros(), [across, self.nx], dx);
        let n = x.len();
        let fluid = fluid_set(x, vec![Vector::zeros(); n], dx * dx, h, vec![1.0; n], vec![0.0; n])?;
        let layers = wall_layers(h, dx);
        let t = layers as f64 * dx;
        // The floor under the whole width and both walls, up to 1.2 H.
        let rows = (1.2 / dx).round() as usize;
        let mut walls = lattice(Vector::<2>::new(-t, -t), [across + 2 * layers, layers], dx);
        walls.extend(lattice(Vector::<2>::new(-t, 0.0), [layers, rows], dx));
        walls.extend(lattice(Vector::<2>::new(self.width(), 0.0), [layers, rows], dx));
        let wall = solid_set("wall", walls.clone(), vec![Vector::zeros(); walls.len()], 1.0, dx, h)?;
        let mut particles = Particles::new();
        particles.add(fluid)?;
        particles.add(wall)?;
        Ok(particles)
    }

    fn time_step(&self) -> f64 {
        // PySPH's: 0.75 min(0.25 h/(c0 + √(gH)), 0.125 h²/ν, 0.25 √(h/g)).
        let (h, nu) = (self.h(), G.sqrt() / self.re);
        0.75 * (0.25 * h / (self.c0 + G.sqrt())).min(0.125 * h * h / nu).min(0.25 * (h / G).sqrt())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["bottom_pressure", "clearance"]
    }

    fn diagnostics(&self, system: &System<2>, _: f64) -> Result<Vec<f64>> {
        let (bottom, _) = self.pressures(system, &[])?;
        Ok(vec![bottom, self.settled(system)?.1])
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let err = |e: sph_runtime::SphError| e.to_string();
        let heights: Vec<f64> = (0..=20).map(|k| k as f64 / 20.0).collect();
        let (bottom, profile) = self.pressures(run.system, &heights).map_err(err)?;
        let (max_velocity, clearance) = self.settled(run.system).map_err(err)?;
        // ρ0 g H, with g as switched on by t.
        let exact = G * equations::basic::ramp_factor(run.t, RAMP);
        if let Some(dir) = run.dir {
            let times = run.history.times();
            let computed: Vec<(f64, f64)> =
                heights.iter().zip(&profile).filter_map(|(y, p)| p.map(|p| (p / G, *y))).collect();
            plot::charts(
                &dir.join("hydrostatic-tank.png"),
                &[
                    Chart {
                        title: format!(
                            "hydrostatic tank, {}, nx = {}: p on x = W/2 at t = {:.2}",
                            run.scheme, self.nx, run.t
                        ),
                        x_label: "p / (ρ0 g H)".into(),
                        y_label: "y / H".into(),
                        series: vec![
                            Series::new("exact ρ0 g (H − y)", vec![(exact / G, 0.0), (0.0, 1.0)], Mark::Line),
                            Series::new(run.scheme, computed, Mark::Dots),
                        ],
                    },
                    Chart {
                        title: "pressure on the bottom".into(),
                        x_label: "t √(g/H)".into(),
                        y_label: "p(y = 0) / (ρ0 g H)".into(),
                        series: vec![
                            Series::new(
                                "exact ρ0 g(t) H",
                                times.iter().map(|&t| (t, equations::basic::ramp_factor(t, RAMP))).collect(),
                                Mark::Line,
                            ),
                            Series::new(
                                run.scheme,
                                times
                                    .iter()
                                    .copied()
                                    .zip(run.history.column("bottom_pressure").iter().map(|p| p / G))
                                    .collect(),
                                Mark::Line,
                            ),
                        ],
                    },
                ],
            )?;
        }
        Ok(vec![
            ("bottom_pressure_error".into(), bottom / exact - 1.0),
            ("max_fluid_velocity".into(), max_velocity),
            ("min_clearance".into(), clearance),
        ])
    }
}
