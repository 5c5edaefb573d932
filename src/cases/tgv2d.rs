//! The 2D Taylor-Green vortex (survey §3.1, eqs. 3.3-3.4 with the errata): on the periodic
//! unit square,
//!
//! u = −U e^{bt} cos 2πx sin 2πy, v = U e^{bt} sin 2πx cos 2πy,
//! p = −U² e^{2bt} (cos 4πx + cos 4πy)/4, b = −8π²/Re, ν = U/Re (L = 1).
//!
//! Defaults as PySPH's example (`pysph/examples/taylor_green.py`): U = 1, ρ0 = 1, c0 = 10U,
//! quintic spline, h = Δx, and the fixed step min(0.25 h/(c0 + U), 0.125 h²/ν).

use std::f64::consts::PI;

use rand::{RngExt, SeedableRng};
use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::{ParticleSet, Particles, Result, Vector};

use super::dissipation::enstrophy_and_model_dissipation;
use crate::case::{Case, Finished, Fluid, History, Parameter, Rule, Value, Values};
use crate::plot;

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 6] = [
    Parameter::new(
        "nx",
        "Particles per side",
        "50",
        Rule::AtLeast { min: 2, what: "the resolution must be at least 2 particles per side" },
    ),
    Parameter::new("re", "Reynolds number U L / ν", "100", Rule::Positive),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
    Parameter::new(
        "perturb",
        "Random initial displacement as a fraction of Δx",
        "0",
        Rule::Within { lo: 0.0, hi: 1.0, what: "the displacement is a fraction of Δx" },
    ),
    Parameter::new("seed", "Seed of the displacement", "1", Rule::Natural),
];

/// The case's parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct TaylorGreen2d {
    /// Particles per side.
    pub nx: usize,
    /// Reynolds number U L / ν.
    pub re: f64,
    /// Velocity scale U.
    pub u: f64,
    /// Reference density.
    pub rho0: f64,
    /// Sound speed c0.
    pub c0: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Random initial displacement, as a fraction of Δx (uniform in ±perturb/2 · Δx).
    pub perturb: f64,
    /// Seed of the displacement.
    pub seed: u64,
}

impl TaylorGreen2d {
    /// PySPH's defaults at resolution `nx` and Reynolds number `re`.
    pub fn new(nx: usize, re: f64) -> Self {
        TaylorGreen2d { nx, re, u: 1.0, rho0: 1.0, c0: 10.0, hdx: 1.0, perturb: 0.0, seed: 1 }
    }

    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        let mut case = TaylorGreen2d::new(values.integer("nx") as usize, values.real("re"));
        case.hdx = values.real("hdx");
        case.c0 = values.optional_real("c0").unwrap_or(10.0 * case.u);
        case.perturb = values.real("perturb");
        case.seed = values.integer("seed") as u64;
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

    /// Kinematic viscosity.
    pub fn nu(&self) -> f64 {
        self.u / self.re
    }

    /// The exact decay rate b = −8π²ν of the velocity.
    pub fn decay_rate(&self) -> f64 {
        -8.0 * PI * PI * self.nu()
    }

    /// The exact enstrophy ½ ∫ ω² = 2π² U² e^{2bt} (ω = 4πU e^{bt} cos 2πx cos 2πy).
    pub fn enstrophy(&self, t: f64) -> f64 {
        2.0 * PI * PI * self.u * self.u * (2.0 * self.decay_rate() * t).exp()
    }

    /// The exact velocity.
    pub fn velocity(&self, x: &Vector<2>, t: f64) -> Vector<2> {
        let a = self.u * (self.decay_rate() * t).exp();
        let (k_x, k_y) = (2.0 * PI * x.x, 2.0 * PI * x.y);
        Vector::<2>::new(-a * k_x.cos() * k_y.sin(), a * k_x.sin() * k_y.cos())
    }

    /// The exact pressure.
    pub fn pressure(&self, x: &Vector<2>, t: f64) -> f64 {
        let a = self.u * (self.decay_rate() * t).exp();
        -0.25 * self.rho0 * a * a * ((4.0 * PI * x.x).cos() + (4.0 * PI * x.y).cos())
    }

    /// Where the lattice sits inside its cells, as a fraction of Δx: the cell centres (½, as
    /// PySPH's example), except when a row and a column of particles would lie on the
    /// separatrices x, y = ¼, ¾ (nx ≡ 2 mod 4), where the lattice moves to the cell corners
    /// (0), which puts the separatrices halfway between two rows.
    ///
    /// The separatrices (ψ = cos 2πx cos 2πy / 2π = 0) meet at the hyperbolic stagnation
    /// points (¼, ¼), (¼, ¾), .... The lattice is mirror-symmetric about every row, and so is
    /// the flow about a separatrix, so particles that start on one stay on it to round-off and
    /// run into the stagnation point from both sides: at nx = 50 their spacing there is 0.25 Δx
    /// by t = 0.3 and the summation density 2.07 ρ0 (the same in PySPH, whose example uses the
    /// cell centres). Off the separatrices they are carried past it.
    pub fn lattice_offset(&self) -> f64 {
        if self.nx % 4 == 2 { 0.0 } else { 0.5 }
    }

    /// The fluid at t = 0: a lattice at [`lattice_offset`](Self::lattice_offset) in each
    /// cell, displaced by `perturb` if asked, with the exact velocity and pressure and ρ = ρ0 + p/c0² (the linearised equation of state),
    /// and `id`, each particle's index at t = 0.
    pub fn fluid_set(&self) -> Result<ParticleSet<2>> {
        let dx = self.dx();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(self.seed);
        let offset = self.lattice_offset();
        let mut x = Vec::with_capacity(self.nx * self.nx);
        for j in 0..self.nx {
            for i in 0..self.nx {
                let mut p = Vector::<2>::new((i as f64 + offset) * dx, (j as f64 + offset) * dx);
                if self.perturb > 0.0 {
                    p.x += self.perturb * dx * (rng.random::<f64>() - 0.5);
                    p.y += self.perturb * dx * (rng.random::<f64>() - 0.5);
                }
                x.push(p);
            }
        }
        let n = x.len();
        let v = x.iter().map(|p| self.velocity(p, 0.0)).collect();
        let p: Vec<f64> = x.iter().map(|p| self.pressure(p, 0.0)).collect();
        let rho = p.iter().map(|p| self.rho0 + p / (self.c0 * self.c0)).collect();
        let mut fluid = ParticleSet::new("fluid", n);
        fluid
            .set_vector("x", x)?
            .set_vector("v", v)?
            .set_scalar("m", vec![self.rho0 * dx * dx; n])?
            .set_scalar("h", vec![self.h(); n])?
            .set_scalar("rho", rho)?
            .set_scalar("p", p)?
            // A lasting identity: the neighbour search reorders particles, and FTLE follows them.
            .set_scalar("id", (0..n).map(|i| i as f64).collect())?;
        Ok(fluid)
    }

    /// The case's diagnostics of the fluid at time t: the exact max |v|, the L1 error of
    /// |v| (mean | |v| − |v_exact| | / mean |v_exact|) and the L1 error of the pressure after
    /// removing the means, over max |p_exact|.
    pub fn errors(&self, fluid: &ParticleSet<2>, t: f64) -> Result<[f64; 3]> {
        let [l1, l1_p] = super::exact::l1_errors(fluid, |x| self.velocity(x, t), |x| self.pressure(x, t))?;
        Ok([self.u * (self.decay_rate() * t).exp(), l1, l1_p])
    }
}

impl Case<2> for TaylorGreen2d {
    fn name(&self) -> &str {
        "tgv2d"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", Value::Real(self.re)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
            ("perturb", Value::Real(self.perturb)),
            ("seed", Value::Natural(self.seed)),
        ])
    }

    fn fluid(&self) -> Fluid {
        Fluid::new(self.rho0, self.c0, self.nu(), self.u, self.dx(), self.h())
    }

    fn domain(&self) -> Result<Domain<2>> {
        Domain::periodic(Vector::zeros(), Vector::repeat(1.0))
    }

    fn particles(&self) -> Result<Particles<2>> {
        let mut particles = Particles::new();
        particles.add(self.fluid_set()?)?;
        Ok(particles)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + self.u)).min(0.125 * h * h / self.nu())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["max_velocity_exact", "l1_velocity", "l1_pressure", "enstrophy", "enstrophy_exact"]
    }

    fn diagnostics(&self, system: &System<2>, t: f64) -> Result<Vec<f64>> {
        let mut values = self.errors(system.particles().get("fluid")?, t)?.to_vec();
        let [enstrophy, ..] = enstrophy_and_model_dissipation(system.domain(), system.particles())?;
        values.extend([enstrophy, self.enstrophy(t)]);
        Ok(values)
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let decay_rate = fitted_decay_rate(run.history);
        let ratio = |(v, exact): (f64, f64)| (v / exact - 1.0).abs();
        let max_velocity = run.history.column("max_velocity");
        let exact = run.history.column("max_velocity_exact");
        let linf = max_velocity.iter().copied().zip(exact.iter().copied()).map(ratio).fold(0.0, f64::max);
        let last = |name: &str| run.history.last(name).unwrap_or(f64::NAN);
        if let Some(dir) = run.dir {
            plot::tgv2d(&dir.join("tgv2d.png"), run.history, self, run.scheme)?;
        }
        Ok(vec![
            ("decay_rate".into(), decay_rate),
            ("decay_rate_exact".into(), self.decay_rate()),
            ("decay_rate_error".into(), (decay_rate / self.decay_rate() - 1.0).abs()),
            ("l1_velocity_error".into(), last("l1_velocity")),
            ("l1_pressure_error".into(), last("l1_pressure")),
            ("linf_decay_error".into(), linf),
            ("enstrophy".into(), last("enstrophy")),
            ("enstrophy_exact".into(), last("enstrophy_exact")),
        ])
    }
}

/// The least-squares slope of ln(max|v|) against t: the fitted decay rate.
pub fn fitted_decay_rate(history: &History) -> f64 {
    super::exact::log_slope(history, "max_velocity")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exact_solution_satisfies_the_equations() {
        // Divergence-free, and the momentum equation holds for the pressure given: check
        // ∂u/∂t + u·∇u = −∇p/ρ + ν∇²u by central differences at a point.
        let case = TaylorGreen2d::new(10, 100.0);
        let (x, t, e) = (Vector::<2>::new(0.3, 0.7), 0.4, 1e-5);
        let ex = Vector::<2>::new(e, 0.0);
        let ey = Vector::<2>::new(0.0, e);
        let u = |x: Vector<2>, t: f64| case.velocity(&x, t);
        let dudx = (u(x + ex, t) - u(x - ex, t)) / (2.0 * e);
        let dudy = (u(x + ey, t) - u(x - ey, t)) / (2.0 * e);
        assert!((dudx.x + dudy.y).abs() < 1e-8, "divergence");
        let dudt = (u(x, t + e) - u(x, t - e)) / (2.0 * e);
        let lap = (u(x + ex, t) + u(x - ex, t) + u(x + ey, t) + u(x - ey, t) - u(x, t) * 4.0) / (e * e);
        let grad_p = Vector::<2>::new(
            (case.pressure(&(x + ex), t) - case.pressure(&(x - ex), t)) / (2.0 * e),
            (case.pressure(&(x + ey), t) - case.pressure(&(x - ey), t)) / (2.0 * e),
        );
        let v = u(x, t);
        let residual = dudt + dudx * v.x + dudy * v.y + grad_p - lap * case.nu();
        assert!(residual.norm() < 1e-4, "momentum residual {residual}");
    }

    #[test]
    fn diagnostics_of_the_exact_field_have_no_error() {
        let case = TaylorGreen2d::new(20, 100.0);
        let fluid = case.fluid_set().unwrap();
        let [_, l1_velocity, l1_pressure] = case.errors(&fluid, 0.0).unwrap();
        assert!(l1_velocity < 1e-15 && l1_pressure < 1e-15);
        // ½ ⟨|u|²⟩ = U²/4 over the unit square, sampled exactly by the midpoint lattice.
        let (v, m) = (fluid.vector("v").unwrap(), fluid.scalar("m").unwrap());
        let kinetic_energy: f64 = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum();
        assert!((kinetic_energy - 0.25).abs() < 1e-12, "{kinetic_energy}");
    }

    #[test]
    fn the_enstrophy_converges_to_the_exact_one_at_second_order() {
        // The SPH gradient of a mode is short by O((k h)²): 9 % at 20 cells, a quarter of
        // that at 40.
        let error = |nx: usize| {
            let case = TaylorGreen2d::new(nx, 100.0);
            let mut particles = Particles::new();
            particles.add(case.fluid_set().unwrap()).unwrap();
            let [enstrophy, ..] = enstrophy_and_model_dissipation(&case.domain().unwrap(), &particles).unwrap();
            (enstrophy / case.enstrophy(0.0) - 1.0).abs()
        };
        let (coarse, fine) = (error(20), error(40));
        assert!(coarse < 0.1 && coarse / fine > 3.5, "errors {coarse} and {fine}");
    }

    #[test]
    fn no_particle_starts_on_a_separatrix() {
        // The separatrices x, y = ¼, ¾: the nearest row is Δx/2 away when nx is even, at
        // least Δx/4 when it is odd.
        for nx in 4..=104 {
            let case = TaylorGreen2d::new(nx, 100.0);
            let dx = case.dx();
            let nearest = case
                .fluid_set()
                .unwrap()
                .vector("x")
                .unwrap()
                .iter()
                .flat_map(|p| [p.x, p.y])
                .flat_map(|c| [(c - 0.25).abs(), (c - 0.75).abs()])
                .fold(f64::INFINITY, f64::min);
            let expected = if nx % 2 == 0 { 0.5 } else { 0.25 };
            assert!((nearest / dx - expected).abs() < 1e-9, "nx = {nx}: nearest row {} Δx away", nearest / dx);
        }
    }

    #[test]
    fn the_decay_rate_fit_recovers_an_exponential() {
        let mut history = History::new(["max_velocity"]);
        for k in 0..10 {
            let t = 0.1 * k as f64;
            history.push(t, &[2.0 * (-0.79 * t).exp()]);
        }
        assert!((fitted_decay_rate(&history) + 0.79).abs() < 1e-12);
    }

    #[test]
    fn the_parameters_round_trip() {
        let values = Values::parse(&PARAMETERS, [("nx", "24"), ("c0", "20"), ("perturb", "0.1")]).unwrap();
        let case = TaylorGreen2d::from_values(&values).unwrap();
        assert_eq!((case.nx, case.c0, case.perturb), (24, 20.0, 0.1));
        assert_eq!(TaylorGreen2d::from_values(&case.parameters()).unwrap(), case);
    }
}
