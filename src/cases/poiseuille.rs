//! Plane Poiseuille flow started from rest (Morris, Fox & Zhu 1997,
//! doi:10.1006/jcph.1997.5776, §4.1): fluid between no-slip walls at y = 0 and y = L,
//! periodic in x, driven by a uniform body force F along x. The velocity is the series
//!
//! u(y, t) = F/(2ν) y (L − y) − Σ_{n ≥ 0} 4 F L²/(ν π³ (2n+1)³) sin((2n+1) π y/L) e^{−(2n+1)² π² ν t/L²},
//!
//! which tends to the parabola of centre-line velocity U = F L²/(8ν). Here L = 1, U = 1,
//! Re = U L/ν, so F = 8ν U/L²; c0 = 10 U, h = Δx, and the fixed step of tgv2d.

use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::solver::WalledBox;
use sph_runtime::{Particles, Result, Vector};

use super::build::{PlaneChannel, fluid_set};
use super::exact::poiseuille_start_up;
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 4] = [
    Parameter::new(
        "nx",
        "Particles across the channel",
        "20",
        Rule::AtLeast { min: 4, what: "the channel needs at least 4 particles across" },
    ),
    Parameter::new("re", "Reynolds number U L / ν of the steady flow", "10", Rule::Positive),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
];

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct Poiseuille {
    /// Particles across the channel.
    pub nx: usize,
    /// Reynolds number U L / ν.
    pub re: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
}

impl Poiseuille {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(Poiseuille {
            nx: values.integer("nx") as usize,
            re: values.real("re"),
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0),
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

    /// Kinematic viscosity ν = U L / Re.
    pub fn nu(&self) -> f64 {
        1.0 / self.re
    }

    /// The driving force per unit mass F = 8 ν U / L².
    pub fn force(&self) -> f64 {
        8.0 * self.nu()
    }

    /// The periodic length of the channel: 12 particles, or half the width if more.
    pub fn length(&self) -> f64 {
        (self.nx / 2).max(12) as f64 * self.dx()
    }

    /// The channel's lattice and walls.
    fn channel(&self) -> PlaneChannel {
        PlaneChannel { along: (self.length() / self.dx()).round() as usize, width: 1.0, dx: self.dx(), h: self.h() }
    }

    /// The exact velocity u(y, t) (Morris et al. 1997, eq. 21).
    pub fn velocity(&self, y: f64, t: f64) -> f64 {
        poiseuille_start_up(self.force(), self.nu(), 1.0, y, t)
    }

    /// The fluid's u against the exact one: (mean |u − u_exact| / U, the computed and the
    /// exact mean u of the two rows nearest the centre line).
    fn errors(&self, system: &System<2>, t: f64) -> Result<[f64; 3]> {
        let fluid = system.particles().get("fluid")?;
        let (x, v) = (fluid.vector("x")?, fluid.vector("v")?);
        let l1 = x.iter().zip(v).map(|(x, v)| (v.x - self.velocity(x.y, t)).abs()).sum::<f64>() / x.len() as f64;
        let central: Vec<usize> = (0..x.len()).filter(|&k| (x[k].y - 0.5).abs() < self.dx()).collect();
        let mean = |f: &dyn Fn(usize) -> f64| central.iter().map(|&k| f(k)).sum::<f64>() / central.len().max(1) as f64;
        Ok([mean(&|k| v[k].x), mean(&|k| self.velocity(x[k].y, t)), l1])
    }
}

impl Case<2> for Poiseuille {
    fn name(&self) -> &str {
        "poiseuille"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", Value::Real(self.re)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
        ])
    }

    fn fluid(&self) -> Fluid {
        let mut fluid = Fluid::new(1.0, self.c0, self.nu(), 1.0, self.dx(), self.h());
        fluid.body_force = vec![self.force(), 0.0];
        fluid.solids = vec!["wall".into()];
        fluid
    }

    fn domain(&self) -> Result<Domain<2>> {
        self.channel().domain()
    }

    fn walled_box(&self) -> Option<WalledBox<2>> {
        Some(self.channel().walled_box())
    }

    fn particles(&self) -> Result<Particles<2>> {
        let channel = self.channel();
        let x = channel.fluid_points();
        let n = x.len();
        let fluid =
            fluid_set(x, vec![Vector::zeros(); n], self.dx() * self.dx(), self.h(), vec![1.0; n], vec![0.0; n])?;
        channel.particles(fluid)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + 1.0)).min(0.125 * h * h / self.nu())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["centreline_velocity", "centreline_velocity_exact", "l1_velocity"]
    }

    fn diagnostics(&self, system: &System<2>, t: f64) -> Result<Vec<f64>> {
        Ok(self.errors(system, t)?.to_vec())
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let last = |name: &str| run.history.last(name).unwrap_or(f64::NAN);
        if let Some(dir) = run.dir {
            self.plot(&dir.join("poiseuille.png"), run).map_err(|e| e.to_string())?;
        }
        Ok(vec![
            ("l1_velocity_error".into(), last("l1_velocity")),
            ("centreline_velocity_error".into(), last("centreline_velocity") - last("centreline_velocity_exact")),
        ])
    }
}

impl Poiseuille {
    /// The velocity profile at the end against the series, and the centre-line velocity
    /// against time.
    fn plot(&self, path: &std::path::Path, run: &Finished<2>) -> std::result::Result<(), String> {
        let err = |e: sph_runtime::SphError| e.to_string();
        let fluid = run.system.particles().get("fluid").map_err(err)?;
        let (x, v) = (fluid.vector("x").map_err(err)?, fluid.vector("v").map_err(err)?);
        let profile: Vec<(f64, f64)> = x.iter().zip(v).map(|(x, v)| (v.x, x.y)).collect();
        let exact: Vec<(f64, f64)> =
            (0..=100).map(|k| k as f64 / 100.0).map(|y| (self.velocity(y, run.t), y)).collect();
        let times = run.history.times();
        let series = |name: &str| times.iter().copied().zip(run.history.column(name)).collect::<Vec<_>>();
        plot::charts(
            path,
            &[
                Chart {
                    title: format!(
                        "poiseuille, {}, nx = {}, Re = {}: u(y) at t = {:.3}",
                        run.scheme, self.nx, self.re, run.t
                    ),
                    x_label: "u / U".into(),
                    y_label: "y / L".into(),
                    series: vec![
                        Series::new("exact (Morris et al. 1997)", exact, Mark::Line),
                        Series::new(run.scheme, profile, Mark::Dots),
                    ],
                },
                Chart {
                    title: "centre-line velocity".into(),
                    x_label: "t".into(),
                    y_label: "u(L/2) / U".into(),
                    series: vec![
                        Series::new("exact", series("centreline_velocity_exact"), Mark::Line),
                        Series::new(run.scheme, series("centreline_velocity"), Mark::Line),
                    ],
                },
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn the_series_starts_at_rest_and_ends_on_the_parabola() {
        let case = Poiseuille { nx: 20, re: 10.0, hdx: 1.0, c0: 10.0 };
        for y in [0.05, 0.3, 0.5, 0.85] {
            assert!(case.velocity(y, 0.0).abs() < 1e-6, "{y}: {}", case.velocity(y, 0.0));
            let steady = 4.0 * y * (1.0 - y);
            assert!((case.velocity(y, 100.0) - steady).abs() < 1e-12);
        }
        // The centre line reaches 1 − e^{−π²νt} · 32/π³ to the leading term.
        let t = 1.0;
        let leading = 1.0 - 32.0 / PI.powi(3) * (-PI * PI * case.nu() * t).exp();
        assert!((case.velocity(0.5, t) - leading).abs() < 1e-4);
    }

    #[test]
    fn the_walls_fill_the_support_and_the_fluid_the_channel() {
        let case = Poiseuille { nx: 20, re: 10.0, hdx: 1.0, c0: 10.0 };
        let particles = case.particles().unwrap();
        let (fluid, wall) = (particles.get("fluid").unwrap(), particles.get("wall").unwrap());
        assert_eq!(fluid.len(), 12 * 20);
        assert_eq!(wall.len(), 2 * 3 * 12);
        let domain = case.domain().unwrap();
        let inside = |x: &Vector<2>| x.y > domain.lo().y && x.y < domain.hi().y;
        assert!(wall.vector("x").unwrap().iter().all(inside));
    }
}
