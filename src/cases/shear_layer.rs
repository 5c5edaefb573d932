//! The thin double shear layer (Brown & Minion 1995, J. Comput. Phys. 122, 165; survey ch. 3,
//! `walls-and-cases.md` §4a): on the periodic unit square,
//!
//! u = U tanh(ρ (¼ − |½ − y|)), v = U δ sin 2πx,
//!
//! two layers of vorticity of thickness 1/ρ at y = ¼ and ¾, perturbed so that each rolls up
//! into one vortex; ρ = 80 (thin; 30 is the thick one), δ = 0.05, ν = 10⁻⁴ (Re = U L/ν =
//! 10⁴). The standard picture is the vorticity at t = 1: a scheme that is under-resolved or
//! noisy grows spurious vortices on the braids between the cores.
//!
//! The exact initial energy and enstrophy per unit area (the layers' tails beyond the box
//! are e^{−ρ/2}, nothing): E_k = ½(1 − 4/ρ + δ²/2) and Z = ½⟨ω²⟩ = 4ρ/3 + π²δ² (0.475625 and
//! 106.691 for ρ = 80). While the layers roll up the flow is nearly inviscid, so the energy
//! must fall only as dE_k/dt = −2νZ: the summary's `dissipation_balance_error` is the energy
//! the run lost over 0 ≤ t ≤ 0.3 against 2ν∫Z dt, less 1 (0 for a scheme with no numerical
//! dissipation; 1 when it dissipates as much again as the viscosity). With a model on, the
//! model's dissipation ⟨2ν_t S:S⟩ is a column too, and `dissipation_balance_error_with_model`
//! counts it beside the viscous one.
//!
//! Settings as tgv2d's: U = 1, ρ0 = 1, c0 = 10 U, h = Δx, the lattice of cell centres with
//! the exact velocity, p = 0 and ρ = ρ0 (the initial field is not in pressure equilibrium: its
//! pressure, of order δ U², comes in as a weak sound wave), the fixed step
//! min(0.25 h/(c0 + U), 0.125 h²/ν). Z is the volume-weighted ½⟨ω²⟩ of the corrected SPH
//! gradient.

use std::f64::consts::PI;

use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::exact_fluid;
use super::dissipation::{cumulative_integral, enstrophy_and_model_dissipation, vorticity_points};
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 6] = [
    Parameter::new(
        "nx",
        "Particles per side of the unit square",
        "128",
        Rule::AtLeast { min: 8, what: "the square needs at least 8 particles per side" },
    ),
    Parameter::new("re", "Reynolds number U L / ν (Brown & Minion: 10⁴)", "1e4", Rule::Positive),
    Parameter::new(
        "sharpness",
        "ρ of Brown & Minion: the layers' inverse thickness (80 thin, 30 thick)",
        "80",
        Rule::Positive,
    ),
    Parameter::new(
        "perturbation",
        "δ: the amplitude of the perturbation v = δ sin 2πx",
        "0.05",
        Rule::Within { lo: 0.0, hi: 1.0, what: "the perturbation δ is a fraction of U" },
    ),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
];

/// The velocity scale U.
const U: f64 = 1.0;

/// The end of the early phase over which the dissipation balance is checked.
pub const BALANCE_UNTIL: f64 = 0.3;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct ShearLayer {
    /// Particles per side.
    pub nx: usize,
    /// Reynolds number.
    pub re: f64,
    /// Brown & Minion's ρ, the inverse thickness of the layers.
    pub sharpness: f64,
    /// The perturbation's amplitude δ.
    pub perturbation: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
}

impl ShearLayer {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(ShearLayer {
            nx: values.integer("nx") as usize,
            re: values.real("re"),
            sharpness: values.real("sharpness"),
            perturbation: values.real("perturbation"),
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0 * U),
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

    /// Kinematic viscosity.
    pub fn nu(&self) -> f64 {
        U / self.re
    }

    /// The velocity at t = 0.
    pub fn velocity(&self, x: &Vector<2>) -> Vector<2> {
        let u = (self.sharpness * (0.25 - (0.5 - x.y).abs())).tanh();
        Vector::<2>::new(U * u, U * self.perturbation * (2.0 * PI * x.x).sin())
    }

    /// The vorticity ∂v/∂x − ∂u/∂y at t = 0.
    pub fn vorticity(&self, x: &Vector<2>) -> f64 {
        let s = self.sharpness * (0.25 - (0.5 - x.y).abs());
        // d|½ − y|/dy = −sign(½ − y), so ∂u/∂y = ρ sech²(s) sign(½ − y).
        let du_dy = U * self.sharpness / s.cosh().powi(2) * (0.5 - x.y).signum();
        2.0 * PI * U * self.perturbation * (2.0 * PI * x.x).cos() - du_dy
    }

    /// E_k = ½(1 − 4/ρ + δ²/2) U² at t = 0, per unit mass.
    pub fn initial_energy(&self) -> f64 {
        0.5 * U * U * (1.0 - 4.0 / self.sharpness + 0.5 * self.perturbation * self.perturbation)
    }

    /// Z = ½⟨ω²⟩ = (4ρ/3 + π²δ²) U² at t = 0.
    pub fn initial_enstrophy(&self) -> f64 {
        U * U * (4.0 * self.sharpness / 3.0 + PI * PI * self.perturbation * self.perturbation)
    }
}

/// The energy lost over the rows with t ≤ `until`, against ∫(2νZ + ε) dt over them
/// (trapezoids), less 1, with ε a dissipation besides the viscous one (a model's; zeros for
/// none); `None` with fewer than two such rows.
pub fn dissipation_balance(
    times: &[f64],
    energy: &[f64],
    enstrophy: &[f64],
    other: &[f64],
    nu: f64,
    until: f64,
) -> Option<f64> {
    let n = times.iter().take_while(|&&t| t <= until + 1e-12).count();
    if n < 2 {
        return None;
    }
    let rate: Vec<f64> = (0..n).map(|k| 2.0 * nu * enstrophy[k] + other[k]).collect();
    let lost = energy[0] - energy[n - 1];
    let dissipated = cumulative_integral(&times[..n], &rate)[n - 1];
    Some(lost / dissipated - 1.0)
}

impl Case<2> for ShearLayer {
    fn name(&self) -> &str {
        "shear-layer"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", Value::Real(self.re)),
            ("sharpness", Value::Real(self.sharpness)),
            ("perturbation", Value::Real(self.perturbation)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
        ])
    }

    fn fluid(&self) -> Fluid {
        Fluid::new(1.0, self.c0, self.nu(), U, self.dx(), self.h())
    }

    fn domain(&self) -> Result<Domain<2>> {
        Domain::periodic(Vector::zeros(), Vector::repeat(1.0))
    }

    fn particles(&self) -> Result<Particles<2>> {
        exact_fluid(self.nx, self.dx(), self.h(), self.c0, |x| self.velocity(x), |_| 0.0)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + U)).min(0.125 * h * h / self.nu())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["enstrophy", "max_vorticity", "model_dissipation"]
    }

    fn diagnostics(&self, system: &System<2>, _: f64) -> Result<Vec<f64>> {
        Ok(enstrophy_and_model_dissipation(system.domain(), system.particles())?.to_vec())
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let times = run.history.times();
        let (energy, enstrophy) = (run.history.column("kinetic_energy"), run.history.column("enstrophy"));
        let nu = self.nu();
        if let Some(dir) = run.dir {
            let err = |e: sph_runtime::SphError| e.to_string();
            let along = |values: &[f64]| times.iter().copied().zip(values.iter().copied()).collect::<Vec<_>>();
            let lost: Vec<f64> = energy.iter().map(|e| energy[0] - e).collect();
            let model = run.history.column("model_dissipation");
            let viscous_rate: Vec<f64> = enstrophy.iter().map(|z| 2.0 * nu * z).collect();
            let with_model_rate: Vec<f64> = viscous_rate.iter().zip(&model).map(|(v, m)| v + m).collect();
            let viscous = cumulative_integral(&times, &viscous_rate);
            let with_model = cumulative_integral(&times, &with_model_rate);
            plot::charts(
                &dir.join("shear-layer.png"),
                &[
                    Chart {
                        title: format!(
                            "shear layer, {}, nx = {}, ρ = {}, Re = {}: energy lost",
                            run.scheme, self.nx, self.sharpness, self.re
                        ),
                        x_label: "t".into(),
                        y_label: "E_k(0) − E_k(t)".into(),
                        series: vec![
                            Series::new(format!("{} E_k(0) − E_k", run.scheme), along(&lost), Mark::Line),
                            Series::new("viscous: 2ν ∫ Z dt", along(&viscous), Mark::Line),
                            Series::new("viscous and model: ∫ (2νZ + ⟨2ν_t S:S⟩) dt", along(&with_model), Mark::Line),
                        ],
                    },
                    Chart {
                        title: "enstrophy".into(),
                        x_label: "t".into(),
                        y_label: "Z = ½ Σ (m/ρ) ω²".into(),
                        series: vec![Series::new(run.scheme, along(&enstrophy), Mark::Line)],
                    },
                ],
            )?;
            let points = vorticity_points(run.system.domain(), run.system.particles()).map_err(err)?;
            plot::scalar_field(
                &dir.join("shear-layer-vorticity.png"),
                &points,
                (0.0, 1.0),
                (0.0, 1.0),
                &format!("ω, {}, nx {}, t = {:.2}", run.scheme, self.nx, run.t),
            )?;
        }
        let mut fields = vec![
            ("initial_kinetic_energy_exact".to_string(), self.initial_energy()),
            ("initial_kinetic_energy".to_string(), energy.first().copied().unwrap_or(f64::NAN)),
            ("initial_enstrophy_exact".to_string(), self.initial_enstrophy()),
            ("initial_enstrophy".to_string(), enstrophy.first().copied().unwrap_or(f64::NAN)),
            ("enstrophy".to_string(), enstrophy.last().copied().unwrap_or(f64::NAN)),
        ];
        let none = vec![0.0; times.len()];
        if let Some(balance) = dissipation_balance(&times, &energy, &enstrophy, &none, nu, BALANCE_UNTIL) {
            fields.push(("dissipation_balance_error".into(), balance));
        }
        let model = run.history.column("model_dissipation");
        if model.iter().any(|&e| e != 0.0)
            && let Some(balance) = dissipation_balance(&times, &energy, &enstrophy, &model, nu, BALANCE_UNTIL)
        {
            fields.push(("dissipation_balance_error_with_model".into(), balance));
        }
        Ok(fields)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case(nx: usize) -> ShearLayer {
        ShearLayer { nx, re: 1e4, sharpness: 80.0, perturbation: 0.05, hdx: 1.0, c0: 10.0 }
    }

    /// The lattice samples the exact initial energy at nx 64 (to 6·10⁻⁴), but the enstrophy,
    /// whose layer sech⁴ is 0.8 Δx thick there, only to 8.6 % (the midpoint rule's error
    /// falls to 2·10⁻⁴ at nx 128): the field's own ω at the particles, against the exact Z.
    #[test]
    fn the_lattice_carries_the_exact_initial_energy_and_enstrophy() {
        assert!((case(64).initial_energy() - 0.475625).abs() < 1e-15);
        assert!((case(64).initial_enstrophy() - 106.6913).abs() < 1e-4);
        let sampled = |nx: usize| {
            let case = case(nx);
            let particles = case.particles().unwrap();
            let fluid = particles.get("fluid").unwrap();
            let (x, v, m) = (fluid.vector("x").unwrap(), fluid.vector("v").unwrap(), fluid.scalar("m").unwrap());
            let energy: f64 = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum();
            let enstrophy: f64 = x.iter().zip(m).map(|(x, m)| 0.5 * m * case.vorticity(x).powi(2)).sum();
            (energy / case.initial_energy() - 1.0, enstrophy / case.initial_enstrophy() - 1.0)
        };
        let (energy, enstrophy) = sampled(64);
        assert!(energy.abs() < 1e-3, "E_k off by {energy}");
        assert!((enstrophy + 0.086).abs() < 0.002, "Z off by {enstrophy}");
        let (energy, enstrophy) = sampled(128);
        assert!(energy.abs() < 1e-5 && enstrophy.abs() < 1e-3, "E_k off by {energy}, Z by {enstrophy}");
        let case = case(64);
        // The vorticity is the velocity's: central differences at a point in a layer.
        let (p, e) = (Vector::<2>::new(0.3, 0.26), 1e-6);
        let dv_dx = (case.velocity(&(p + Vector::x() * e)).y - case.velocity(&(p - Vector::x() * e)).y) / (2.0 * e);
        let du_dy = (case.velocity(&(p + Vector::y() * e)).x - case.velocity(&(p - Vector::y() * e)).x) / (2.0 * e);
        assert!((case.vorticity(&p) - (dv_dx - du_dy)).abs() < 1e-5 * case.sharpness);
    }

    /// The SPH gradient spreads the layer over its support, so the measured initial Z is
    /// below the exact 106.7 and converges as nx grows. Measured: 0.687, 0.879 and 0.965 of
    /// it at nx 64, 128 and 256.
    #[test]
    fn the_sph_enstrophy_converges_to_the_exact_one() {
        let ratios = [64, 128, 256].map(|nx| {
            let case = case(nx);
            let z = enstrophy_and_model_dissipation(&case.domain().unwrap(), &case.particles().unwrap()).unwrap()[0];
            z / case.initial_enstrophy()
        });
        assert!(ratios[0] > 0.68 && ratios[0] < ratios[1] && ratios[1] < ratios[2], "{ratios:?}");
        assert!(ratios[2] > 0.96 && ratios[2] < 1.0, "{ratios:?}");
    }

    #[test]
    fn the_balance_of_a_purely_viscous_decay_is_zero() {
        // E = 1 − 2ν Z t with Z = 3 constant: the energy lost is the viscous dissipation.
        let times: Vec<f64> = (0..7).map(|k| 0.05 * k as f64).collect();
        let energy: Vec<f64> = times.iter().map(|t| 1.0 - 2.0 * 0.01 * 3.0 * t).collect();
        let none = [0.0; 7];
        let balance = dissipation_balance(&times, &energy, &[3.0; 7], &none, 0.01, BALANCE_UNTIL).unwrap();
        assert!(balance.abs() < 1e-12, "{balance}");
        let doubled: Vec<f64> = times.iter().map(|t| 1.0 - 4.0 * 0.01 * 3.0 * t).collect();
        let balance = dissipation_balance(&times, &doubled, &[3.0; 7], &none, 0.01, BALANCE_UNTIL).unwrap();
        assert!((balance - 1.0).abs() < 1e-12);
        // A model dissipating as much as the viscosity closes the doubled loss.
        let model = [0.06; 7];
        let balance = dissipation_balance(&times, &doubled, &[3.0; 7], &model, 0.01, BALANCE_UNTIL).unwrap();
        assert!(balance.abs() < 1e-12, "{balance}");
        assert_eq!(dissipation_balance(&[0.0], &[1.0], &[1.0], &[0.0], 0.01, BALANCE_UNTIL), None);
    }
}
