//! The triperiodic Beltrami flow (Antuono 2020, J. Fluid Mech. 890, A23; the formula of
//! `../shared/formulas/models.md` §12): on the periodic unit cube, k = 2π, A = √(32/27),
//!
//! u = A U [sin(kx − 5π/6) cos(ky − π/6) sin kz − cos(kz − 5π/6) sin(kx − π/6) sin ky] e^{−3νk²t},
//!
//! v and w by the cyclic permutation x → y → z → x of the arguments, p = −ρ0 |u|²/2. An exact
//! solution of the Navier–Stokes equations: ∇·u = 0, ∇×u = √3 k u, so (u·∇)u = ∇(|u|²/2) and
//! the pressure balances it, and ∇²u = −3k²u, so the velocity decays as e^{−3νk²t} with the
//! shape kept; ⟨|u|²⟩ = U² and max |u| = √(8/3) U. Unlike the Taylor–Green vortices it is
//! three-dimensional at t = 0 and has no stagnation-point lattice.
//!
//! Settings as tgv2d's: U = 1, ρ0 = 1, quintic spline, h = Δx, ν = U/Re (L = 1), the lattice
//! of cell centres with the exact velocity and pressure and ρ = ρ0 + p/c0², c0 = 10 max |u|,
//! the fixed step min(0.25 h/(c0 + max |u|), 0.125 h²/ν). The decay rate is measured on the
//! kinetic energy, E_k ∝ e^{−6νk²t}: half the least-squares slope of ln E_k.

use std::f64::consts::PI;

use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::exact_fluid;
use super::exact::{l1_errors, log_slope};
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 4] = [
    Parameter::new(
        "nx",
        "Particles per side",
        "32",
        Rule::AtLeast { min: 4, what: "the resolution must be at least 4 particles per side" },
    ),
    Parameter::new("re", "Reynolds number U L / ν", "100", Rule::Positive),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 √(8/3) U, ten times the largest speed)", Rule::Positive),
];

/// The velocity scale U: ⟨|u|²⟩ = U².
const U: f64 = 1.0;

/// The wavenumber k = 2π/L of the unit cube.
const K: f64 = 2.0 * PI;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct Beltrami {
    /// Particles per side.
    pub nx: usize,
    /// Reynolds number U L / ν.
    pub re: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
}

impl Beltrami {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(Beltrami {
            nx: values.integer("nx") as usize,
            re: values.real("re"),
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0 * Self::largest_speed()),
        })
    }

    /// max |u| = √(8/3) U at t = 0.
    pub fn largest_speed() -> f64 {
        (8.0f64 / 3.0).sqrt() * U
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        1.0 / self.nx as f64
    }

    /// Smoothing length.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    /// Kinematic viscosity.
    pub fn nu(&self) -> f64 {
        U / self.re
    }

    /// The exact decay rate −3νk² of the velocity.
    pub fn decay_rate(&self) -> f64 {
        -3.0 * self.nu() * K * K
    }

    /// The exact velocity.
    pub fn velocity(&self, x: &Vector<3>, t: f64) -> Vector<3> {
        let amplitude = (32.0f64 / 27.0).sqrt() * U * (self.decay_rate() * t).exp();
        // One component from the arguments (a, b, c); the others by the cyclic permutation.
        let component = |a: f64, b: f64, c: f64| {
            (K * a - 5.0 * PI / 6.0).sin() * (K * b - PI / 6.0).cos() * (K * c).sin()
                - (K * c - 5.0 * PI / 6.0).cos() * (K * a - PI / 6.0).sin() * (K * b).sin()
        };
        Vector::<3>::new(component(x.x, x.y, x.z), component(x.y, x.z, x.x), component(x.z, x.x, x.y)) * amplitude
    }

    /// The exact pressure, −ρ0 |u|²/2 (ρ0 = 1).
    pub fn pressure(&self, x: &Vector<3>, t: f64) -> f64 {
        -0.5 * self.velocity(x, t).norm_squared()
    }
}

impl Case<3> for Beltrami {
    fn name(&self) -> &str {
        "beltrami"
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
        Fluid::new(1.0, self.c0, self.nu(), Self::largest_speed(), self.dx(), self.h())
    }

    fn domain(&self) -> Result<Domain<3>> {
        Domain::periodic(Vector::zeros(), Vector::repeat(1.0))
    }

    fn particles(&self) -> Result<Particles<3>> {
        exact_fluid(self.nx, self.dx(), self.h(), self.c0, |x| self.velocity(x, 0.0), |x| self.pressure(x, 0.0))
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + Self::largest_speed())).min(0.125 * h * h / self.nu())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["max_velocity_exact", "l1_velocity", "l1_pressure"]
    }

    fn diagnostics(&self, system: &System<3>, t: f64) -> Result<Vec<f64>> {
        let fluid = system.particles().get("fluid")?;
        let [l1, l1_p] = l1_errors(fluid, |x| self.velocity(x, t), |x| self.pressure(x, t))?;
        Ok(vec![Self::largest_speed() * (self.decay_rate() * t).exp(), l1, l1_p])
    }

    fn report(&self, run: &Finished<3>) -> std::result::Result<Vec<(String, f64)>, String> {
        // Half the slope of ln E_k: max |v| is a sample of a 3D maximum that the particles
        // move past (its slope at 16³ to t = 0.2 was 39 % off where E_k's was 4 %).
        let decay_rate = 0.5 * log_slope(run.history, "kinetic_energy");
        let last = |name: &str| run.history.last(name).unwrap_or(f64::NAN);
        if let Some(dir) = run.dir {
            let times = run.history.times();
            let along = |name: &str| times.iter().copied().zip(run.history.column(name)).collect::<Vec<_>>();
            plot::charts(
                &dir.join("beltrami.png"),
                &[
                    Chart {
                        title: format!("beltrami, {}, {}³, Re = {}: max |v|", run.scheme, self.nx, self.re),
                        x_label: "t".into(),
                        y_label: "max |v| / U".into(),
                        series: vec![
                            Series::new("exact √(8/3) U e^(−3νk²t)", along("max_velocity_exact"), Mark::Line),
                            Series::new(run.scheme, along("max_velocity"), Mark::Line),
                        ],
                    },
                    Chart {
                        title: "L1 error of |v|".into(),
                        x_label: "t".into(),
                        y_label: "mean | |v| − |v_exact| | / mean |v_exact|".into(),
                        series: vec![Series::new(run.scheme, along("l1_velocity"), Mark::Line)],
                    },
                ],
            )?;
        }
        Ok(vec![
            ("decay_rate".into(), decay_rate),
            ("decay_rate_exact".into(), self.decay_rate()),
            ("decay_rate_error".into(), (decay_rate / self.decay_rate() - 1.0).abs()),
            ("l1_velocity_error".into(), last("l1_velocity")),
            ("l1_pressure_error".into(), last("l1_pressure")),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The velocity and its central differences at a point.
    fn gradient(case: &Beltrami, x: Vector<3>, t: f64) -> [Vector<3>; 3] {
        let e = 1e-5;
        [0, 1, 2].map(|axis| {
            let mut step = Vector::<3>::zeros();
            step[axis] = e;
            (case.velocity(&(x + step), t) - case.velocity(&(x - step), t)) / (2.0 * e)
        })
    }

    #[test]
    fn the_exact_solution_is_a_beltrami_flow_that_satisfies_the_equations() {
        let case = Beltrami { nx: 8, re: 100.0, hdx: 1.0, c0: 16.0 };
        let (x, t, e) = (Vector::<3>::new(0.3, 0.7, 0.15), 0.2, 1e-5);
        let [dx, dy, dz] = gradient(&case, x, t);
        let u = case.velocity(&x, t);
        assert!((dx.x + dy.y + dz.z).abs() < 1e-8, "divergence");
        // ∇×u = √3 k u.
        let curl = Vector::<3>::new(dy.z - dz.y, dz.x - dx.z, dx.y - dy.x);
        assert!((curl - u * (3f64.sqrt() * K)).norm() < 1e-6 * u.norm(), "curl {curl} against {u}");
        // ∂u/∂t + (u·∇)u = −∇p + ν∇²u.
        let dudt = (case.velocity(&x, t + e) - case.velocity(&x, t - e)) / (2.0 * e);
        let advection = dx * u.x + dy * u.y + dz * u.z;
        let grad_p = Vector::<3>::from_fn(|axis, _| {
            let mut step = Vector::<3>::zeros();
            step[axis] = e;
            (case.pressure(&(x + step), t) - case.pressure(&(x - step), t)) / (2.0 * e)
        });
        let laplacian = -3.0 * K * K * u;
        let residual = dudt + advection + grad_p - laplacian * case.nu();
        assert!(residual.norm() < 1e-4, "momentum residual {residual}");
    }

    #[test]
    fn the_lattice_samples_the_mean_energy_and_the_particles_start_exact() {
        let case = Beltrami { nx: 12, re: 100.0, hdx: 1.0, c0: 16.0 };
        let particles = case.particles().unwrap();
        let fluid = particles.get("fluid").unwrap();
        let (v, m) = (fluid.vector("v").unwrap(), fluid.scalar("m").unwrap());
        // ½ ⟨|u|²⟩ = U²/2 in the unit cube, sampled exactly by the lattice of cell centres.
        let energy: f64 = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum();
        assert!((energy - 0.5).abs() < 1e-12, "{energy}");
        let [l1, l1_p] = l1_errors(fluid, |x| case.velocity(x, 0.0), |x| case.pressure(x, 0.0)).unwrap();
        assert!(l1 < 1e-15 && l1_p < 1e-15);
        let largest = v.iter().map(|v| v.norm()).fold(0.0, f64::max);
        assert!(largest <= Beltrami::largest_speed() * (1.0 + 1e-12), "{largest}");
    }
}
