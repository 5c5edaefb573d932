//! The 2D dam break (survey §3.1.5; Martin & Moyce 1952, Koshizuka & Oka 1996; PySPH's
//! `dam_break_2d.py`, TrixiParticles' `dam_break_2d.jl`): a water column of width a and
//! height 2a at rest against the left wall of a tank 4a wide collapses under gravity; the
//! surge front runs along the floor. Compared with the experiments' front position
//! Z = z/a against T = t √(2g/a), up to the far wall (Z = 4, T ≈ 3).
//!
//! Here a = 1, g = 1, ρ0 = 1, c0 = 10 √(2g·2a) (ten times the largest speed of the fall,
//! Mach 0.1), h = 1.3 Δx (PySPH's), inviscid by default, Monaghan's artificial viscosity
//! α = 0.1 in wcsph (PySPH's) and δ-SPH's α in delta-plus (`--alpha 0.02` is Marrone et al.'s
//! value), Adami's walls with the wall pressure clipped at zero where the water leaves the
//! wall (inviscid, the no-slip condition acts only through the artificial viscosity against
//! the wall particles; the experiments' Reynolds number √(g a) a/ν is about 4·10⁴). Gravity acts from t = 0; the
//! column starts in hydrostatic balance, p = ρ0 g (2a − y), with the density of the Tait law
//! (as TrixiParticles does); delta-plus's linear law reads that density as a pressure 1 %
//! lower at the bottom, a weak acoustic wave beside the fall. The front is the rightmost fluid
//! particle's position plus Δx/2 (the surface of its volume: Z = 1 at t = 0).
//!
//! The experiments' front starts late (the gate takes time to lift) and runs slower than any
//! inviscid computation; Koshizuka & Oka's is the closer to it. The summary gives the rms
//! difference from all the data over T ≤ 3 (`front_rms_error`, in units of a, and
//! `front_rms_relative_error`, of Z), and from each data set.

use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::{fluid_set, lattice, solid_set, wall_layers};
use super::reference::dam_break_front;
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 5] = [
    Parameter::new(
        "nx",
        "Particles across the column's width a (twice as many over its height)",
        "30",
        Rule::AtLeast { min: 4, what: "the column needs at least 4 particles across" },
    ),
    Parameter::optional("re", "Reynolds number √(g a) a / ν (default: inviscid, ν = 0)", Rule::Positive),
    Parameter::smoothing_ratio("1.3"),
    Parameter::optional("c0", "Sound speed c0 (default 10 √(2g·2a))", Rule::Positive),
    super::artificial_viscosity("0.1"),
];

/// Gravity.
const G: f64 = 1.0;

/// The column's width a.
const WIDTH: f64 = 1.0;

/// The column's height, 2a (Martin & Moyce's n² = 2).
const HEIGHT: f64 = 2.0 * WIDTH;

/// The tank's width, 4a, and the side walls' height.
const TANK: f64 = 4.0 * WIDTH;

/// The comparison runs up to this T = t √(2g/a), the front's arrival at the far wall.
const COMPARED_UNTIL: f64 = 3.0;

/// Tait's exponent: the initial density is the Tait law's for the hydrostatic pressure.
const GAMMA: f64 = 7.0;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct DamBreak {
    /// Particles across the column's width.
    pub nx: usize,
    /// Reynolds number √(g a) a / ν; infinite (ν = 0) unless set.
    pub re: Option<f64>,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
    /// Artificial viscosity α.
    pub alpha: f64,
}

impl DamBreak {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(DamBreak {
            nx: values.integer("nx") as usize,
            re: values.optional_real("re"),
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0 * Self::fall_speed()),
            alpha: values.real("alpha"),
        })
    }

    /// The largest speed of the fall, √(2g·2a).
    fn fall_speed() -> f64 {
        (2.0 * G * HEIGHT).sqrt()
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        WIDTH / self.nx as f64
    }

    /// Smoothing length.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    /// The kinematic viscosity.
    fn nu(&self) -> f64 {
        self.re.map_or(0.0, |re| (G * WIDTH).sqrt() * WIDTH / re)
    }

    /// The dimensionless time T = t √(2g/a) of the experiments.
    pub fn dimensionless_time(t: f64) -> f64 {
        t * (2.0 * G / WIDTH).sqrt()
    }

    /// The surge front Z = z/a: the rightmost fluid particle's x plus Δx/2.
    fn front(&self, system: &System<2>) -> Result<f64> {
        let x = system.particles().get("fluid")?.vector("x")?;
        let rightmost = x.iter().map(|x| x.x).fold(f64::NEG_INFINITY, f64::max);
        Ok((rightmost + 0.5 * self.dx()) / WIDTH)
    }
}

/// The value at `t` of the piecewise-linear curve through `points` (sorted in t), or `None`
/// outside them.
fn interpolate(points: &[(f64, f64)], t: f64) -> Option<f64> {
    let k = points.windows(2).position(|w| w[0].0 <= t && t <= w[1].0)?;
    let ((t0, z0), (t1, z1)) = (points[k], points[k + 1]);
    Some(if t1 > t0 { z0 + (z1 - z0) * (t - t0) / (t1 - t0) } else { z0 })
}

/// The rms of `computed` − `data` and of `computed`/`data` − 1 at the data's times up to
/// [`COMPARED_UNTIL`] that the computation covers, and how many points that is.
fn rms_difference(computed: &[(f64, f64)], data: &[(f64, f64)]) -> (f64, f64, usize) {
    let pairs: Vec<(f64, f64)> = data
        .iter()
        .filter(|(t, _)| *t <= COMPARED_UNTIL)
        .filter_map(|&(t, z)| interpolate(computed, t).map(|c| (c, z)))
        .collect();
    let n = pairs.len();
    let rms =
        |f: &dyn Fn(&(f64, f64)) -> f64| (pairs.iter().map(|p| f(p).powi(2)).sum::<f64>() / n.max(1) as f64).sqrt();
    (rms(&|(c, z)| c - z), rms(&|(c, z)| c / z - 1.0), n)
}

impl Case<2> for DamBreak {
    fn name(&self) -> &str {
        "dam-break"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", self.re.map_or(Value::Text("inviscid".into()), Value::Real)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
            ("alpha", Value::Real(self.alpha)),
        ])
    }

    fn fluid(&self) -> Fluid {
        let mut fluid = Fluid::new(1.0, self.c0, self.nu(), Self::fall_speed(), self.dx(), self.h());
        fluid.body_force = vec![0.0, -G];
        fluid.solids = vec!["wall".into()];
        fluid.free_surface = true;
        fluid.artificial_viscosity = self.alpha;
        fluid
    }

    fn domain(&self) -> Result<Domain<2>> {
        // Twice the walls' height above the floor: the splash up the far wall stays inside.
        let t = wall_layers(self.h(), self.dx()) as f64 * self.dx();
        Domain::new(Vector::<2>::new(-t, -t), Vector::<2>::new(TANK + t, 2.0 * TANK), [false, false])
    }

    fn particles(&self) -> Result<Particles<2>> {
        let (dx, h) = (self.dx(), self.h());
        let x = lattice(Vector::zeros(), [self.nx, 2 * self.nx], dx);
        let n = x.len();
        // Hydrostatic balance, ρ by the Tait law p = B((ρ/ρ0)^γ − 1), B = ρ0 c0²/γ.
        let b = self.c0 * self.c0 / GAMMA;
        let p: Vec<f64> = x.iter().map(|x| G * (HEIGHT - x.y)).collect();
        let rho: Vec<f64> = p.iter().map(|p| (p / b + 1.0).powf(1.0 / GAMMA)).collect();
        let fluid = fluid_set(x, vec![Vector::zeros(); n], dx * dx, h, rho, p)?;
        let layers = wall_layers(h, dx);
        let t = layers as f64 * dx;
        let (across, up) = ((TANK / dx).round() as usize, (TANK / dx).round() as usize);
        let mut walls = lattice(Vector::<2>::new(-t, -t), [across + 2 * layers, layers], dx);
        walls.extend(lattice(Vector::<2>::new(-t, 0.0), [layers, up], dx));
        walls.extend(lattice(Vector::<2>::new(TANK, 0.0), [layers, up], dx));
        let wall = solid_set("wall", walls.clone(), vec![Vector::zeros(); walls.len()], 1.0, dx, h)?;
        let mut particles = Particles::new();
        particles.add(fluid)?;
        particles.add(wall)?;
        Ok(particles)
    }

    fn time_step(&self) -> f64 {
        // PySPH's: 0.25 h/(c0 + U), the viscous 0.125 h²/ν and the body force's 0.25 √(h/g).
        let (h, nu) = (self.h(), self.nu());
        let viscous = if nu > 0.0 { 0.125 * h * h / nu } else { f64::INFINITY };
        (0.25 * h / (self.c0 + Self::fall_speed())).min(viscous).min(0.25 * (h / G).sqrt())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["front"]
    }

    fn diagnostics(&self, system: &System<2>, _: f64) -> Result<Vec<f64>> {
        Ok(vec![self.front(system)?])
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let times = run.history.times();
        let computed: Vec<(f64, f64)> =
            times.iter().map(|&t| Self::dimensionless_time(t)).zip(run.history.column("front")).collect();
        let data = dam_break_front();
        if let Some(dir) = run.dir {
            let mut series = vec![Series::new(run.scheme, computed.clone(), Mark::Line)];
            // The data as far as the tank reaches (the experiments' channels were longer).
            let until = computed.last().map_or(0.0, |c| c.0).max(COMPARED_UNTIL) + 0.25;
            series.extend(data.iter().map(|(label, rows)| {
                Series::new(*label, rows.iter().copied().filter(|r| r.0 <= until).collect(), Mark::Circles)
            }));
            plot::charts(
                &dir.join("dam-break.png"),
                &[Chart {
                    title: format!("dam break, {}, nx = {}: surge front", run.scheme, self.nx),
                    x_label: "T = t √(2g/a)".into(),
                    y_label: "Z = z / a".into(),
                    series,
                }],
            )?;
            let fluid = run.system.particles().get("fluid").map_err(|e| e.to_string())?;
            let (x, p) = (fluid.vector("x").map_err(|e| e.to_string())?, fluid.scalar("p").map_err(|e| e.to_string())?);
            let points: Vec<(f64, f64, f64)> = x.iter().zip(p).map(|(x, p)| (x.x, x.y, p / (G * HEIGHT))).collect();
            let top = points.iter().map(|p| p.1).fold(HEIGHT, f64::max) + 0.1;
            plot::scalar_field(
                &dir.join("dam-break-pressure.png"),
                &points,
                (0.0, TANK),
                (0.0, top),
                &format!("p / (ρ0 g 2a) at T = {:.2}", Self::dimensionless_time(run.t)),
            )?;
        }
        // All the data together, then each data set, over what the run reaches; none from
        // fewer than two points (a short run may stop before the data start, or reach only
        // the trivial Z = 1 at T = 0).
        let all: Vec<(f64, f64)> = data.iter().flat_map(|(_, rows)| rows.iter().copied()).collect();
        let mut fields = Vec::new();
        if let (rms, relative, 2..) = rms_difference(&computed, &all) {
            fields.push(("front_rms_error".to_string(), rms));
            fields.push(("front_rms_relative_error".to_string(), relative));
        }
        for ((_, rows), key) in data.iter().zip(["martin_moyce_small", "martin_moyce_large", "koshizuka_oka"]) {
            if let (rms, _, 2..) = rms_difference(&computed, rows) {
                fields.push((format!("front_rms_error_{key}"), rms));
            }
        }
        Ok(fields)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_curve_is_interpolated_and_compared_where_both_exist() {
        let curve = [(0.0, 1.0), (1.0, 2.0), (2.0, 4.0)];
        assert_eq!(interpolate(&curve, 0.5), Some(1.5));
        assert_eq!(interpolate(&curve, 1.5), Some(3.0));
        assert_eq!(interpolate(&curve, 2.5), None);
        // Data at T = 1 (1 too low), 2 (exact), 2.5 (not covered) and 3.5 (not compared).
        let (rms, relative, n) = rms_difference(&curve, &[(1.0, 1.0), (2.0, 4.0), (2.5, 0.0), (3.5, 0.0)]);
        assert_eq!(n, 2);
        assert!((rms - (0.5f64).sqrt()).abs() < 1e-15);
        assert!((relative - (0.5f64).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn the_column_starts_hydrostatic_with_its_front_at_a() {
        let case = DamBreak { nx: 10, re: None, hdx: 1.3, c0: 20.0, alpha: 0.1 };
        let particles = case.particles().unwrap();
        let fluid = particles.get("fluid").unwrap();
        let (x, p, rho) = (fluid.vector("x").unwrap(), fluid.scalar("p").unwrap(), fluid.scalar("rho").unwrap());
        assert_eq!(x.len(), 200);
        let rightmost = x.iter().map(|x| x.x).fold(0.0, f64::max);
        assert!((rightmost + 0.05 - 1.0).abs() < 1e-12);
        let bottom = (0..x.len()).min_by(|&i, &j| x[i].y.total_cmp(&x[j].y)).unwrap();
        assert!((p[bottom] - (2.0 - 0.05)).abs() < 1e-12);
        // The Tait law gives back the pressure.
        let b = 400.0 / 7.0;
        assert!((b * (rho[bottom].powi(7) - 1.0) - p[bottom]).abs() < 1e-10);
        assert!(case.time_step() > 0.0 && case.time_step().is_finite());
    }
}
