//! The 3D Taylor–Green vortex (survey §3.1.1): on the periodic box (2π)³,
//!
//! u = U sin x cos y cos z, v = −U cos x sin y cos z, w = 0,
//! p = p0 + ρ0 U²/16 (cos 2x + cos 2y)(cos 2z + 2),
//!
//! at Re = U L/ν = 1600 with L = 1 (the box is 2πL): the vortex stretches, breaks down into
//! turbulence and decays, the dissipation −dE_k/dt peaking near t = 9. Compared with
//! Incompact3d's 512³ DNS (Dairay et al. 2017, `assets/reference/tgv3d_re1600_dns.txt`).
//!
//! Settings as tgv2d's: U = 1, ρ0 = 1, c0 = 10 U, h = Δx, quintic spline, the lattice of cell
//! centres with the exact velocity and pressure, ρ = ρ0 + p/c0², the fixed step
//! min(0.25 h/(c0 + U), 0.125 h²/ν). Diagnostics at every row: the kinetic energy per unit
//! mass E_k = ⟨|v|²⟩/2 (mass-weighted), and the dissipation from the enstrophy, ν⟨|ω|²⟩, and
//! from the velocity gradient, ν⟨∇v:∇v⟩ (volume-weighted, the corrected SPH gradient), and
//! with a model on, the model's ⟨2ν_t S:S⟩ (`dissipation_model`; 0 without one). The
//! summary's −dE_k/dt is the centred difference of the E_k rows: take `--rows-per-output`
//! (10 by default, 200 rows to t = 20) so that it resolves the peak.

use std::f64::consts::PI;

use sph_runtime::analysis::gradient::{velocity_gradient, vorticity_squared};
use sph_runtime::dsl::System;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::exact_fluid;
use super::dissipation::model_dissipation;
use super::reference::tgv3d_dns;
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 4] = [
    Parameter::new(
        "nx",
        "Particles per side of the (2π)³ box",
        "64",
        Rule::AtLeast { min: 8, what: "the box needs at least 8 particles per side" },
    ),
    Parameter::new("re", "Reynolds number U L / ν (the DNS is at 1600)", "1600", Rule::Positive),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
];

/// The velocity scale U.
const U: f64 = 1.0;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct TaylorGreen3d {
    /// Particles per side.
    pub nx: usize,
    /// Reynolds number.
    pub re: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
}

impl TaylorGreen3d {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(TaylorGreen3d {
            nx: values.integer("nx") as usize,
            re: values.real("re"),
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0 * U),
        })
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        2.0 * PI / self.nx as f64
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
    pub fn velocity(&self, x: &Vector<3>) -> Vector<3> {
        let (sx, cx) = x.x.sin_cos();
        let (sy, cy) = x.y.sin_cos();
        let cz = x.z.cos();
        Vector::<3>::new(U * sx * cy * cz, -U * cx * sy * cz, 0.0)
    }

    /// The pressure at t = 0 (p0 = 0, ρ0 = 1).
    pub fn pressure(&self, x: &Vector<3>) -> f64 {
        U * U / 16.0 * ((2.0 * x.x).cos() + (2.0 * x.y).cos()) * ((2.0 * x.z).cos() + 2.0)
    }

    /// E_k = Σ ½ m |v|² / Σ m, ν⟨|ω|²⟩, ν⟨∇v:∇v⟩ and the model's ⟨2ν_t S:S⟩ of the fluid.
    fn energy_and_dissipation(&self, system: &System<3>) -> Result<[f64; 4]> {
        let fluid = system.particles().get("fluid")?;
        let (v, m, rho) = (fluid.vector("v")?, fluid.scalar("m")?, fluid.scalar("rho")?);
        let mass: f64 = m.iter().sum();
        let energy = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum::<f64>() / mass;
        let gradients = velocity_gradient(&QuinticSpline, system.domain(), system.particles(), "fluid")?;
        let volumes: Vec<f64> = m.iter().zip(rho).map(|(m, rho)| m / rho).collect();
        let volume: f64 = volumes.iter().sum();
        let mean = |f: &dyn Fn(&sph_runtime::Tensor<3>) -> f64| {
            gradients.iter().zip(&volumes).map(|(g, v)| f(g) * v).sum::<f64>() / volume
        };
        let nu = self.nu();
        let model = model_dissipation(fluid, &gradients)?;
        Ok([energy, nu * mean(&vorticity_squared), nu * mean(&|g| g.norm_squared()), model])
    }
}

/// −dE_k/dt at the interior rows of (t, E_k), by centred differences.
pub fn dissipation_rate(energy: &[(f64, f64)]) -> Vec<(f64, f64)> {
    energy.windows(3).map(|w| (w[1].0, -(w[2].1 - w[0].1) / (w[2].0 - w[0].0))).collect()
}

/// The DNS's value of column `column` at `t`, linearly interpolated.
fn dns_at(dns: &[[f64; 4]], column: usize, t: f64) -> Option<f64> {
    let k = dns.windows(2).position(|w| w[0][0] <= t && t <= w[1][0])?;
    let (a, b) = (dns[k], dns[k + 1]);
    Some(a[column] + (b[column] - a[column]) * (t - a[0]) / (b[0] - a[0]))
}

impl Case<3> for TaylorGreen3d {
    fn name(&self) -> &str {
        "tgv3d"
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
        Fluid::new(1.0, self.c0, self.nu(), U, self.dx(), self.h())
    }

    fn domain(&self) -> Result<Domain<3>> {
        Domain::periodic(Vector::zeros(), Vector::repeat(2.0 * PI))
    }

    fn particles(&self) -> Result<Particles<3>> {
        exact_fluid(self.nx, self.dx(), self.h(), self.c0, |x| self.velocity(x), |x| self.pressure(x))
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + U)).min(0.125 * h * h / self.nu())
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["energy", "dissipation_enstrophy", "dissipation_strain", "dissipation_model"]
    }

    fn diagnostics(&self, system: &System<3>, _: f64) -> Result<Vec<f64>> {
        Ok(self.energy_and_dissipation(system)?.to_vec())
    }

    fn report(&self, run: &Finished<3>) -> std::result::Result<Vec<(String, f64)>, String> {
        let times = run.history.times();
        let along = |name: &str| times.iter().copied().zip(run.history.column(name)).collect::<Vec<(f64, f64)>>();
        let energy = along("energy");
        let rate = dissipation_rate(&energy);
        let dns = tgv3d_dns();
        let dns_peak = dns.iter().copied().fold([0.0; 4], |best, row| if row[2] > best[2] { row } else { best });
        if let Some(dir) = run.dir {
            let dns_until = times.last().copied().unwrap_or(0.0).max(1.0);
            let dns_column = |c: usize| dns.iter().filter(|r| r[0] <= dns_until).map(|r| (r[0], r[c])).collect();
            let title = format!("tgv3d, {}, {}³, Re = {}", run.scheme, self.nx, self.re);
            plot::charts(
                &dir.join("tgv3d.png"),
                &[
                    Chart {
                        title: format!("{title}: kinetic energy"),
                        x_label: "t".into(),
                        y_label: "E_k = ⟨|v|²⟩ / 2".into(),
                        series: vec![
                            Series::new("exact: DNS 512³ (Dairay et al. 2017)", dns_column(1), Mark::Line),
                            Series::new(run.scheme, energy.clone(), Mark::Line),
                        ],
                    },
                    Chart {
                        title: "dissipation".into(),
                        x_label: "t".into(),
                        y_label: "−dE_k/dt".into(),
                        series: vec![
                            Series::new("exact: DNS −dE_k/dt", dns_column(2), Mark::Line),
                            Series::new(format!("{} −dE_k/dt", run.scheme), rate.clone(), Mark::Line),
                            Series::new("ν⟨|ω|²⟩", along("dissipation_enstrophy"), Mark::Line),
                            Series::new("ν⟨∇v:∇v⟩", along("dissipation_strain"), Mark::Line),
                        ]
                        .into_iter()
                        .chain(
                            run.history
                                .column("dissipation_model")
                                .iter()
                                .any(|&e| e != 0.0)
                                .then(|| Series::new("model ⟨2ν_t S:S⟩", along("dissipation_model"), Mark::Line)),
                        )
                        .collect(),
                    },
                ],
            )?;
        }
        let mut fields = vec![
            ("dns_peak_dissipation".to_string(), dns_peak[2]),
            ("dns_peak_dissipation_time".to_string(), dns_peak[0]),
        ];
        if let Some(&(time, peak)) = rate.iter().max_by(|a, b| a.1.total_cmp(&b.1)) {
            fields.push(("peak_dissipation".into(), peak));
            fields.push(("peak_dissipation_time".into(), time));
            let differences: Vec<f64> =
                rate.iter().filter_map(|&(t, r)| dns_at(&dns, 2, t).map(|d| (r - d) / dns_peak[2])).collect();
            let n = differences.len().max(1) as f64;
            fields.push(("dissipation_rms_error".into(), (differences.iter().map(|d| d * d).sum::<f64>() / n).sqrt()));
        }
        let energy_differences: Vec<f64> =
            energy.iter().filter_map(|&(t, e)| dns_at(&dns, 1, t).map(|d| e - d)).collect();
        let n = energy_differences.len().max(1) as f64;
        let energy_rms = (energy_differences.iter().map(|d| d * d).sum::<f64>() / n).sqrt();
        fields.push(("energy_rms_error".into(), energy_rms / dns[0][1]));
        Ok(fields)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_initial_field_is_the_taylor_green_vortex_with_its_pressure() {
        let case = TaylorGreen3d { nx: 16, re: 1600.0, hdx: 1.0, c0: 10.0 };
        let particles = case.particles().unwrap();
        let fluid = particles.get("fluid").unwrap();
        let (v, m) = (fluid.vector("v").unwrap(), fluid.scalar("m").unwrap());
        // E_k = ⟨|u|²⟩/2 = 1/8, sampled exactly by the lattice of cell centres.
        let energy = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum::<f64>() / m.iter().sum::<f64>();
        assert!((energy - 0.125).abs() < 1e-14, "{energy}");
        // The pressure solves the Poisson equation of the Euler equations at t = 0,
        // ∇²p = −∂ᵢuⱼ ∂ⱼuᵢ (∇p is not −(u·∇)u itself: w grows from 0, so ∂u/∂t ≠ 0 in 3D),
        // by central differences at a point.
        let x = Vector::<3>::new(0.3, 1.1, 2.0);
        let step = |axis: usize, e: f64| Vector::<3>::from_fn(|k, _| if k == axis { e } else { 0.0 });
        let e = 1e-5;
        // du[a][b] = ∂u_b/∂x_a.
        let du = [0, 1, 2].map(|a| (case.velocity(&(x + step(a, e))) - case.velocity(&(x - step(a, e)))) / (2.0 * e));
        let source: f64 =
            -(0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| du[i][j] * du[j][i]).sum::<f64>();
        let e = 1e-4;
        let laplacian: f64 = (0..3)
            .map(|a| {
                (case.pressure(&(x + step(a, e))) - 2.0 * case.pressure(&x) + case.pressure(&(x - step(a, e))))
                    / (e * e)
            })
            .sum();
        assert!((laplacian - source).abs() < 1e-6, "∇²p = {laplacian} against {source}");
        assert!((du[0].x + du[1].y + du[2].z).abs() < 1e-9);
    }

    #[test]
    fn centred_differences_of_a_parabola_are_exact() {
        let energy: Vec<(f64, f64)> = (0..5).map(|k| (k as f64 * 0.5, 1.0 - (k as f64 * 0.5).powi(2))).collect();
        for (t, rate) in dissipation_rate(&energy) {
            assert!((rate - 2.0 * t).abs() < 1e-12);
        }
        let dns = tgv3d_dns();
        assert_eq!(dns_at(&dns, 1, 0.01), Some(0.5 * (0.125 + 0.124990625221)));
    }
}
