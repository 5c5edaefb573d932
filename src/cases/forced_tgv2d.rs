//! The externally forced 2D Taylor–Green flow of Antuono, Marrone, Di Mascio & Colagrossi
//! (Phys. Fluids 33, 015102, 2021; survey Fig. 2.17; `../shared/formulas/models.md` §11): on
//! the periodic unit square (L = 1, U = 1) the fluid starts at rest and is stirred by the
//! cellular force
//!
//! F = r(t) A (sin 8πx cos 8πy, −cos 8πx sin 8πy), A = 1.3 U²/L,
//!
//! ramped in linearly over 0 ≤ t < 0.1, held until 0.9, ramped out by t = 1 and off after
//! ([`CellularForcing`]); Re = U L/ν is 10⁴, 10⁵ or 10⁶ in the paper (1200² particles, RK4,
//! Wendland C2; its spectra are at t = 3). The cells are unstable: the flow breaks into 2D
//! turbulence, whose enstrophy cascades to the small scales (E(k) ∝ k⁻³ beyond the forcing
//! wavenumber), and decays once the force is off.
//!
//! At every output: the kinetic energy, the enstrophy Z = ½Σ(m/ρ)ω², the force's power
//! P = Σ m F·v, the model's dissipation ⟨2ν_t S:S⟩ (0 without a model), and the energy
//! spectrum of the velocity MLS-interpolated onto the nx² grid. The summary's
//! `kinetic_energy_peak` and `kinetic_energy_peak_time`, and the run's energy budget:
//! `forcing_work` ∫P dt, `viscous_dissipation` ∫2νZ dt, `model_dissipation` ∫⟨2ν_t S:S⟩ dt
//! (trapezoids over the rows) and what is left, `numerical_dissipation` = work − viscous −
//! model − ΔE_k: the energy the scheme removed by itself (artificial terms, shifting, the
//! time integration), with `numerical_dissipation_fraction` its share of the work.
//!
//! Settings as the other periodic 2D cases: ρ0 = 1, c0 = 10 U, h = Δx, the lattice of cell
//! centres at rest with p = 0 and ρ = ρ0, the fixed step min(0.25 h/(c0 + U), 0.125 h²/ν).
//! The stirred flow reaches about U (max|v| is in the history), so c0 = 10 U keeps the Mach
//! number near 0.1.

use std::f64::consts::PI;
use std::sync::Mutex;

use equations::basic::CellularForcing;
use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::exact_fluid;
use super::dissipation::{cumulative_integral, enstrophy_and_model_dissipation, vorticity_points};
use super::spectra::lattice_spectrum;
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 4] = [
    Parameter::new(
        "nx",
        "Particles per side of the unit square",
        "128",
        Rule::AtLeast { min: 16, what: "the forcing's four cells per side need at least 16 particles per side" },
    ),
    Parameter::new("re", "Reynolds number U L / ν (Antuono et al.: 1e4, 1e5, 1e6)", "1e4", Rule::Positive),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
];

/// The velocity scale U.
const U: f64 = 1.0;

/// The forcing of the paper, in units of U and L = 1.
pub const FORCING: CellularForcing =
    CellularForcing { amplitude: 1.3 * U * U, wavenumber: 8.0 * PI, rise: 0.1, fall: 0.9, end: 1.0 };

/// The most spectra the figure draws (evenly spaced among the outputs, the last one always).
const MAX_SPECTRA: usize = 6;

/// The case.
#[derive(Debug)]
pub struct ForcedTaylorGreen2d {
    /// Particles per side.
    pub nx: usize,
    /// Reynolds number.
    pub re: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
    /// The spectra at the outputs of this process, with their times.
    spectra: Mutex<Vec<(f64, Vec<f64>)>>,
}

impl ForcedTaylorGreen2d {
    /// The case with these parameters.
    pub fn new(nx: usize, re: f64, hdx: f64, c0: f64) -> Self {
        ForcedTaylorGreen2d { nx, re, hdx, c0, spectra: Mutex::new(Vec::new()) }
    }

    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        Ok(Self::new(
            values.integer("nx") as usize,
            values.real("re"),
            values.real("hdx"),
            values.optional_real("c0").unwrap_or(10.0 * U),
        ))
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

    /// The force's power P = Σ m F(x, t)·v.
    pub fn forcing_power(system: &System<2>, t: f64) -> Result<f64> {
        let fluid = system.particles().get("fluid")?;
        let (x, v, m) = (fluid.vector("x")?, fluid.vector("v")?, fluid.scalar("m")?);
        Ok(x.iter().zip(v).zip(m).map(|((x, v), m)| m * FORCING.at(x, t).dot(v)).sum())
    }

    /// The energy budget over the rows: (work, viscous, model, numerical) with numerical =
    /// work − viscous − model − (E_k at the last row − at the first).
    pub fn budget(&self, times: &[f64], energy: &[f64], enstrophy: &[f64], power: &[f64], model: &[f64]) -> [f64; 4] {
        let last = |values: Vec<f64>| values.last().copied().unwrap_or(0.0);
        let viscous: Vec<f64> = enstrophy.iter().map(|z| 2.0 * self.nu() * z).collect();
        let work = last(cumulative_integral(times, power));
        let viscous = last(cumulative_integral(times, &viscous));
        let model = last(cumulative_integral(times, model));
        let gained = energy.last().copied().unwrap_or(0.0) - energy.first().copied().unwrap_or(0.0);
        [work, viscous, model, work - viscous - model - gained]
    }
}

impl Case<2> for ForcedTaylorGreen2d {
    fn name(&self) -> &str {
        "forced-tgv2d"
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
        Fluid { forcing: Some(FORCING), ..Fluid::new(1.0, self.c0, self.nu(), U, self.dx(), self.h()) }
    }

    fn domain(&self) -> Result<Domain<2>> {
        Domain::periodic(Vector::zeros(), Vector::repeat(1.0))
    }

    fn particles(&self) -> Result<Particles<2>> {
        exact_fluid(self.nx, self.dx(), self.h(), self.c0, |_| Vector::zeros(), |_| 0.0)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + U)).min(0.125 * h * h / self.nu())
    }

    fn times(&self) -> Vec<f64> {
        // The ends of the ramps, so that the work integral sees the envelope's corners.
        vec![FORCING.rise, FORCING.fall, FORCING.end]
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["enstrophy", "max_vorticity", "model_dissipation", "forcing_power"]
    }

    fn diagnostics(&self, system: &System<2>, t: f64) -> Result<Vec<f64>> {
        let [z, max_vorticity, model] = enstrophy_and_model_dissipation(system.domain(), system.particles())?;
        let spectrum = lattice_spectrum(system, self.nx, 1.0)?;
        self.spectra.lock().expect("not poisoned").push((t, spectrum));
        Ok(vec![z, max_vorticity, model, Self::forcing_power(system, t)?])
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let times = run.history.times();
        let energy = run.history.column("kinetic_energy");
        let (enstrophy, power) = (run.history.column("enstrophy"), run.history.column("forcing_power"));
        let model = run.history.column("model_dissipation");
        let [work, viscous, model_dissipated, numerical] = self.budget(&times, &energy, &enstrophy, &power, &model);
        let peak = energy
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (k, &e)| if e > best.1 { (k, e) } else { best });
        if let Some(dir) = run.dir {
            self.figures(run, dir)?;
        }
        Ok(vec![
            ("kinetic_energy_peak".into(), peak.1),
            ("kinetic_energy_peak_time".into(), times.get(peak.0).copied().unwrap_or(f64::NAN)),
            ("enstrophy".into(), enstrophy.last().copied().unwrap_or(f64::NAN)),
            ("forcing_work".into(), work),
            ("viscous_dissipation".into(), viscous),
            ("model_dissipation".into(), model_dissipated),
            ("numerical_dissipation".into(), numerical),
            ("numerical_dissipation_fraction".into(), if work > 0.0 { numerical / work } else { f64::NAN }),
        ])
    }
}

impl ForcedTaylorGreen2d {
    /// `forced-tgv2d.png` (the energy budget over time, the enstrophy, the spectra with the
    /// k⁻³ line), `forced-tgv2d-spectra.csv` and `forced-tgv2d-vorticity.png` at the end.
    fn figures(&self, run: &Finished<2>, dir: &std::path::Path) -> std::result::Result<(), String> {
        let times = run.history.times();
        let along = |values: &[f64]| times.iter().copied().zip(values.iter().copied()).collect::<Vec<_>>();
        let energy = run.history.column("kinetic_energy");
        let work = cumulative_integral(&times, &run.history.column("forcing_power"));
        let dissipation: Vec<f64> = run
            .history
            .column("enstrophy")
            .iter()
            .zip(run.history.column("model_dissipation"))
            .map(|(z, model)| 2.0 * self.nu() * z + model)
            .collect();
        let dissipated = cumulative_integral(&times, &dissipation);
        let balance: Vec<f64> = work.iter().zip(&dissipated).map(|(w, d)| energy[0] + w - d).collect();
        let spectra = self.spectra.lock().expect("not poisoned");
        let shells = self.nx / 2;
        // Shells below 10⁻¹² of the largest are round-off (the flow at rest, cells not yet
        // broken), not a spectrum.
        let log = |m: usize, e: f64, top: f64| (e > 1e-12 * top).then(|| ((m as f64).log10(), e.log10()));
        let shown: Vec<&(f64, Vec<f64>)> = spectra.iter().filter(|(t, _)| *t > 0.0).collect();
        let every = shown.len().div_ceil(MAX_SPECTRA).max(1);
        let mut spectrum_series: Vec<Series> = shown
            .iter()
            .enumerate()
            .filter(|(k, _)| (shown.len() - 1 - k).is_multiple_of(every))
            .map(|(_, (t, e))| {
                let top = e.iter().copied().fold(0.0, f64::max);
                let points = (1..shells.min(e.len())).filter_map(|m| log(m, e[m], top)).collect();
                Series::new(format!("t = {t:.2}"), points, Mark::Line)
            })
            .collect();
        // The k⁻³ line of the enstrophy cascade through the last spectrum at the forcing shell.
        let forcing_shell = (FORCING.wavenumber / (2.0 * PI)).round() as usize;
        if let Some((_, last)) = spectra.last()
            && let Some(&at_forcing) = last.get(forcing_shell)
            && at_forcing > 0.0
        {
            let line = [forcing_shell, shells]
                .map(|m| ((m as f64).log10(), (at_forcing * (m as f64 / forcing_shell as f64).powi(-3)).log10()));
            spectrum_series.insert(0, Series::new("exact: k⁻³ (enstrophy cascade)", line.to_vec(), Mark::Line));
        }
        plot::charts(
            &dir.join("forced-tgv2d.png"),
            &[
                Chart {
                    title: format!("forced tgv2d, {}, nx = {}, Re = {:e}: energy", run.scheme, self.nx, self.re),
                    x_label: "t U/L".into(),
                    y_label: "E_k".into(),
                    series: vec![
                        Series::new(format!("{} E_k", run.scheme), along(&energy), Mark::Line),
                        Series::new("E_k(0) + ∫ P dt: the work of the force", along(&work), Mark::Line),
                        Series::new("E_k(0) + ∫ (P − 2νZ − ⟨2ν_t S:S⟩) dt", along(&balance), Mark::Line),
                    ],
                },
                Chart {
                    title: "enstrophy".into(),
                    x_label: "t U/L".into(),
                    y_label: "Z = ½ Σ (m/ρ) ω²".into(),
                    series: vec![Series::new(run.scheme, along(&run.history.column("enstrophy")), Mark::Line)],
                },
                Chart {
                    title: "spectra (MLS onto the nx² grid)".into(),
                    x_label: "log₁₀ k L/2π".into(),
                    y_label: "log₁₀ E(k)".into(),
                    series: spectrum_series,
                },
            ],
        )?;
        let mut table = String::from("shell");
        for (t, _) in spectra.iter() {
            table += &format!(",E(t={t})");
        }
        table.push('\n');
        for m in 0..shells {
            table += &m.to_string();
            for (_, e) in spectra.iter() {
                table += &format!(",{:e}", e.get(m).copied().unwrap_or(0.0));
            }
            table.push('\n');
        }
        let path = dir.join("forced-tgv2d-spectra.csv");
        std::fs::write(&path, table).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        let points = vorticity_points(run.system.domain(), run.system.particles()).map_err(|e| e.to_string())?;
        plot::scalar_field(
            &dir.join("forced-tgv2d-vorticity.png"),
            &points,
            (0.0, 1.0),
            (0.0, 1.0),
            &format!("ω, {}, nx {}, Re {:e}, t = {:.2}", run.scheme, self.nx, self.re, run.t),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flow at rest takes no work; a uniform stream over whole cells neither (the force
    /// averages to zero); a stream along the force's own pattern takes ½A per unit mass.
    #[test]
    fn the_power_is_the_force_against_the_velocity() {
        let case = ForcedTaylorGreen2d::new(32, 1e4, 1.0, 10.0);
        let with = |velocity: &dyn Fn(&Vector<2>) -> Vector<2>| {
            let particles = exact_fluid(32, case.dx(), case.h(), 10.0, velocity, |_| 0.0).unwrap();
            let system = System::new(particles, case.domain().unwrap(), 3.0).unwrap();
            ForcedTaylorGreen2d::forcing_power(&system, 0.5).unwrap()
        };
        assert_eq!(with(&|_| Vector::zeros()), 0.0);
        assert!(with(&|_| Vector::<2>::new(1.0, 0.5)).abs() < 1e-12);
        let along = with(&|x| FORCING.at(x, 0.5) / FORCING.amplitude);
        assert!((along - 0.5 * FORCING.amplitude).abs() < 1e-12, "{along}");
    }

    #[test]
    fn the_budget_of_a_flow_that_keeps_the_work_is_closed() {
        let case = ForcedTaylorGreen2d::new(32, 1e4, 1.0, 10.0);
        let times: Vec<f64> = (0..11).map(|k| 0.1 * k as f64).collect();
        // P = 2, nothing dissipated: E_k = 2t; with Z = 5 the viscous share is 2ν·5 per unit time.
        let energy: Vec<f64> = times.iter().map(|t| 2.0 * t).collect();
        let [work, viscous, model, numerical] = case.budget(&times, &energy, &[0.0; 11], &[2.0; 11], &[0.0; 11]);
        assert!((work - 2.0).abs() < 1e-12 && viscous == 0.0 && model == 0.0 && numerical.abs() < 1e-12);
        let energy: Vec<f64> = times.iter().map(|t| (2.0 - 10.0 * case.nu() - 0.3) * t).collect();
        let [_, viscous, model, numerical] = case.budget(&times, &energy, &[5.0; 11], &[2.0; 11], &[0.3; 11]);
        assert!((viscous - 10.0 * case.nu()).abs() < 1e-12 && (model - 0.3).abs() < 1e-12);
        assert!(numerical.abs() < 1e-12, "{numerical}");
    }
}
