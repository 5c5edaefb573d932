//! Decaying homogeneous isotropic turbulence (survey §3.1.3): Comte-Bellot & Corrsin's (1971)
//! grid turbulence in a periodic box, the classic test of an LES model.
//!
//! The box is 18π cm (about 11 meshes M = 5.08 cm, as it is usually taken), scaled to (2π)³:
//! the unit of length is ℓ = 9 cm and the unit of time 1 s, so shell m of the box is the
//! wavenumber κ = m/ℓ, E(κ) in cm³/s² is E/ℓ³ in the case's units, the air's
//! ν = 0.15 cm²/s is 0.15/81, and the stations tU0/M = 98 and 171 are 0.284 s and 0.655 s
//! after the first (`assets/reference/cbc_spectrum.dat`).
//!
//! The particles start on the lattice of cell centres with a seeded, divergence-free random
//! velocity (`sph_runtime::analysis::synthetic`) whose shell m carries E(m) of the first
//! station exactly (log-log interpolation of the table, its first segment extended below
//! κ = 0.15/cm), for every shell up to one below the lattice's Nyquist (nx/2 − 1) or up to
//! `--shells M` (the field an LES starts from: the shells the kernel resolves), at rest
//! pressure p = 0; `--spectrum passot-pouquet --k0 K` takes the model spectrum
//! E(k) = 16 √(2/π) u0²/k0 (k/k0)⁴ e^{−2(k/k0)²} with the first station's u0 instead.
//! c0 = 10 max|u|, h = Δx, the quintic spline.
//!
//! Diagnostics at every row and at the two stations: E_k of the particles. The summary's
//! `energy_ratio_station2` and `energy_ratio_station3` are E_k at the stations over the
//! measured energy of the shells the initial field fills, 1 ≤ m ≤ nx/2 − 1 or `--shells`
//! (the ratio is 1 at t = 0). At t = 0 and at the stations the case also takes
//! the spectrum of the MLS interpolation of v onto the lattice's grid, for the figure and for
//! `resolved_energy_ratio_station2/3` (the shells the kernel resolves, normalised by their
//! t = 0 value); it is not used for `energy_ratio`, because the interpolation itself damps
//! the shells near the kernel's wavenumber (to 36 % of the energy of shells 1–5 at 16³).

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use sph_runtime::Kernel;
use sph_runtime::analysis::interpolate::{Method, ParticleField, interpolate};
use sph_runtime::analysis::{
    Grid, SyntheticField, SyntheticSpec, VectorField, kernel_wavenumber, rescaled_to_spectrum,
};
use sph_runtime::dsl::System;
use sph_runtime::io::{read_run_settings, read_snapshot};
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::nnps::Domain;
use sph_runtime::{Particles, Result, Vector};

use super::build::{fluid_set, lattice};
use super::reference::comte_bellot_corrsin;
use super::spectra::lattice_spectrum;
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 8] = [
    Parameter::new(
        "nx",
        "Particles per side of the (2π)³ box (18π cm)",
        "64",
        Rule::AtLeast { min: 8, what: "the box needs at least 8 particles per side" },
    ),
    Parameter::new(
        "spectrum",
        "Initial spectrum: Comte-Bellot & Corrsin's first station, or Passot-Pouquet's model",
        "cbc",
        Rule::OneOf(&["cbc", "passot-pouquet"]),
    ),
    Parameter::new("k0", "Shell of the Passot-Pouquet spectrum's peak", "4", Rule::Positive),
    Parameter::optional(
        "from",
        "Start from the velocity of this snapshot of an isotropic3d run (a precursor from the random field), \
         MLS-interpolated onto the lattice, made solenoidal and rescaled shell by shell to the spectrum: the phases \
         of a developed cascade with the measured energies",
        Rule::File,
    ),
    Parameter::optional(
        "shells",
        "Largest shell of the initial field and of the energy ratios (default nx/2 − 1, one below the lattice's Nyquist)",
        Rule::AtLeast { min: 1, what: "the field needs at least shell 1" },
    ),
    Parameter::new("seed", "Seed of the random phases and directions", "1", Rule::Natural),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 max|u| of the initial field)", Rule::Positive),
];

/// The unit of length, ℓ = 18π cm / 2π, in cm.
const LENGTH_UNIT_CM: f64 = 9.0;

/// The air's kinematic viscosity, 0.15 cm²/s, in ℓ²/s.
const NU: f64 = 0.15 / (LENGTH_UNIT_CM * LENGTH_UNIT_CM);

/// The second and third stations, in s after the first.
pub const STATIONS: [f64; 2] = [0.284, 0.655];

/// The initial spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spectrum {
    /// Comte-Bellot & Corrsin's first station.
    ComteBellotCorrsin,
    /// Passot & Pouquet's model, peaked at the shell `k0`.
    PassotPouquet {
        /// The shell of the peak.
        k0: f64,
    },
}

/// The case.
#[derive(Debug)]
pub struct Isotropic3d {
    /// Particles per side.
    pub nx: usize,
    /// The initial spectrum.
    pub spectrum: Spectrum,
    /// The seed of the field.
    pub seed: u64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed (`None`: 10 max|u|).
    pub c0: Option<f64>,
    /// The largest shell of the initial field and of the ratios (`None`: nx/2 − 1).
    pub shells: Option<usize>,
    /// The snapshot of a precursor run whose phases the initial field takes (`None`: random).
    pub from: Option<PathBuf>,
    /// The largest speed of the initial field (for c0 and the time step).
    max_speed: f64,
    /// The spectra computed at t = 0 and at the stations in this process, for the figure.
    spectra: Mutex<Vec<(f64, Vec<f64>)>>,
}

impl Isotropic3d {
    /// The case at resolution `nx` from the first station of Comte-Bellot & Corrsin.
    pub fn new(nx: usize, seed: u64) -> std::result::Result<Self, String> {
        Self::with(nx, Spectrum::ComteBellotCorrsin, seed, 1.0, None, None, None)
    }

    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        let spectrum = match values.text("spectrum") {
            "passot-pouquet" => Spectrum::PassotPouquet { k0: values.real("k0") },
            _ => Spectrum::ComteBellotCorrsin,
        };
        let (nx, seed) = (values.integer("nx") as usize, values.integer("seed") as u64);
        let shells = values.get("shells").map(|_| values.integer("shells") as usize);
        let from = values.get("from").map(|_| PathBuf::from(values.text("from")));
        Self::with(nx, spectrum, seed, values.real("hdx"), values.optional_real("c0"), shells, from)
    }

    /// The case, its initial field drawn once for its largest speed.
    fn with(
        nx: usize,
        spectrum: Spectrum,
        seed: u64,
        hdx: f64,
        c0: Option<f64>,
        shells: Option<usize>,
        from: Option<PathBuf>,
    ) -> std::result::Result<Self, String> {
        let nyquist = lattice_shells(nx);
        if let Some(m) = shells.filter(|&m| m > nyquist) {
            return Err(format!(
                "--shells {m}: the lattice of nx = {nx} carries shells up to {nyquist} (one below its Nyquist, nx/2)"
            ));
        }
        // The field is drawn on an nx³ grid here, before the driver's own memory check: about
        // 100 bytes a node with the FFT's buffers.
        let grid = crate::driver::memory::Estimate { particles: (nx as f64).powi(3), bytes_per_particle: 100.0 };
        grid.check(crate::driver::memory::available(), &format!("the initial field of `isotropic3d` at nx = {nx}"))?;
        if let Some(path) = &from {
            let settings = read_run_settings(path).map_err(|e| format!("--from {}: {e}", path.display()))?;
            let case = settings.as_ref().and_then(|s| s.iter().find(|(n, _)| n == "case")).map(|(_, v)| v.as_str());
            if case != Some("isotropic3d") {
                return Err(format!(
                    "--from {}: the snapshot is {}, not of an isotropic3d run (a precursor of this case)",
                    path.display(),
                    case.map_or("of a run that does not record its case".to_string(), |c| format!("of a `{c}` run"))
                ));
            }
        }
        let mut case =
            Isotropic3d { nx, spectrum, seed, hdx, c0, shells, from, max_speed: 1.0, spectra: Mutex::new(Vec::new()) };
        let v = case.velocities().map_err(|e| e.to_string())?;
        case.max_speed = v.iter().map(|v| v.norm()).fold(0.0, f64::max);
        Ok(case)
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        2.0 * PI / self.nx as f64
    }

    /// Smoothing length.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    /// The energy of shell `m` at the start, in the case's units.
    pub fn initial_shell_energy(&self, m: usize) -> f64 {
        match self.spectrum {
            Spectrum::ComteBellotCorrsin => measured_shell_energy(0, m),
            Spectrum::PassotPouquet { k0 } => {
                let u0_squared =
                    2.0 / 3.0 * (1..=self.largest_shell()).map(|m| measured_shell_energy(0, m)).sum::<f64>();
                let q = m as f64 / k0;
                16.0 * (2.0 / PI).sqrt() * u0_squared / k0 * q.powi(4) * (-2.0 * q * q).exp()
            }
        }
    }

    /// The largest shell of the initial field: `--shells`, or one below the lattice's Nyquist.
    pub fn largest_shell(&self) -> usize {
        self.shells.unwrap_or(lattice_shells(self.nx))
    }

    /// The measured energy at station `station` (0, 1, 2) of the shells the lattice carries.
    pub fn measured_energy(&self, station: usize) -> f64 {
        (1..=self.largest_shell()).map(|m| measured_shell_energy(station, m)).sum()
    }

    /// The initial velocity at the particles (the lattice of cell centres, x fastest): the
    /// random field, or the precursor's rescaled.
    fn velocities(&self) -> Result<Vec<Vector<3>>> {
        let (n, dx) = (self.nx, self.dx());
        // The grid's nodes are the particles' positions.
        let grid = Grid::cube(n, 0.5 * dx, 2.0 * PI, true)?;
        let u = match &self.from {
            Some(path) => self.precursor_field(path, &grid)?,
            None => self.random_field(&grid)?,
        };
        Ok(lattice(Vector::zeros(), [n; 3], dx)
            .iter()
            .map(|x| {
                let index = [0, 1, 2].map(|a| ((x[a] - 0.5 * dx) / dx).round() as usize % n);
                u.at(grid.linear(index))
            })
            .collect())
    }

    /// The precursor's velocity at the nodes of `grid` (MLS), solenoidal, its shells rescaled
    /// to the initial spectrum.
    fn precursor_field(&self, path: &Path, grid: &Grid<3>) -> Result<VectorField<3>> {
        let (particles, _) = read_snapshot::<3>(path)?;
        let field = ParticleField::from_set(particles.get("fluid")?, "v")?;
        let gridded = interpolate(&field, grid, Method::Mls, &QuinticSpline)?;
        rescaled_to_spectrum(&gridded.field, |m| self.initial_shell_energy(m), self.largest_shell())
    }

    /// The seeded random field with the initial spectrum at the nodes of `grid`.
    fn random_field(&self, grid: &Grid<3>) -> Result<VectorField<3>> {
        let lo = Vector::<3>::repeat(0.5 * self.dx());
        let spec = SyntheticSpec {
            seed: self.seed,
            exponent: 0.0,
            k_min: 1.0,
            k_max: self.largest_shell() as f64,
            kinetic_energy: 1.0,
            lo,
            length: 2.0 * PI,
        };
        let field =
            SyntheticField::with_shell_energies(spec, |m| if m == 0 { 0.0 } else { self.initial_shell_energy(m) })?;
        field.on_grid(grid)
    }

    /// The last shell the kernel resolves, below its wavenumber 2π/R (R = 3h, the support of
    /// the quintic spline that interpolates the spectra): 10 at 32³, 21 at 64³.
    pub fn resolved_shell(&self) -> usize {
        (kernel_wavenumber(Kernel::<3>::support(&QuinticSpline, self.h())).floor() as usize)
            .clamp(1, self.largest_shell())
    }

    /// `resolved_energy_ratio_station2/3`: the energy of the interpolated field's shells 1 to
    /// [`resolved_shell`](Self::resolved_shell) at the station over the measured energy of the
    /// same shells, divided by that ratio at t = 0 (the interpolation's own damping of the
    /// lattice's field), so 1 at the start as the particles' ratio is. It counts only the
    /// scales the kernel resolves: energy that has gone below the kernel (particle noise, to
    /// which the smoothed velocity gradient and so the eddy viscosity are blind) is left out.
    /// Only for a run that started in this process (the t = 0 spectrum is not in a restart).
    fn resolved_energy_ratios(&self) -> Vec<(String, f64)> {
        let spectra = self.spectra.lock().expect("not poisoned");
        let resolved = self.resolved_shell();
        let ratio = |station: usize, t: f64| {
            let (_, spectrum) = spectra.iter().find(|(s, _)| (s - t).abs() < 1e-9)?;
            let computed: f64 = spectrum.iter().take(resolved + 1).skip(1).sum();
            let measured: f64 = (1..=resolved).map(|m| measured_shell_energy(station, m)).sum();
            Some(computed / measured)
        };
        let Some(initial) = ratio(0, 0.0) else { return Vec::new() };
        (1..3)
            .filter_map(|station| {
                let r = ratio(station, STATIONS[station - 1])?;
                Some((format!("resolved_energy_ratio_station{}", station + 1), r / initial))
            })
            .collect()
    }

    /// The shell spectrum of the fluid's velocity, MLS-interpolated onto the lattice's grid.
    pub fn spectrum_of(&self, system: &System<3>) -> Result<Vec<f64>> {
        lattice_spectrum(system, self.nx, 2.0 * PI)
    }
}

/// The shells a lattice of `nx` per side carries whole: up to one below its Nyquist, nx/2.
fn lattice_shells(nx: usize) -> usize {
    (nx / 2).saturating_sub(1).max(1)
}

/// Comte-Bellot & Corrsin's E at shell m of the box (κ = m/ℓ), station 0, 1 or 2, in the
/// case's units: log-log interpolation of the table, the first segment extended below its
/// range, zero above it or where the table has no value.
pub fn measured_shell_energy(station: usize, m: usize) -> f64 {
    let table = comte_bellot_corrsin();
    let kappa = m as f64 / LENGTH_UNIT_CM;
    let points: Vec<(f64, f64)> =
        table.iter().filter(|r| r[station + 1] > 0.0).map(|r| (r[0].ln(), r[station + 1].ln())).collect();
    if m == 0 || points.len() < 2 || kappa.ln() > points[points.len() - 1].0 {
        return 0.0;
    }
    let k = kappa.ln();
    let segment = points.windows(2).find(|w| k <= w[1].0).unwrap_or(&points[points.len() - 2..]);
    let (a, b) = (segment[0], segment[1]);
    let e = a.1 + (b.1 - a.1) * (k - a.0) / (b.0 - a.0);
    e.exp() / LENGTH_UNIT_CM.powi(3)
}

impl Case<3> for Isotropic3d {
    fn name(&self) -> &str {
        "isotropic3d"
    }

    fn parameters(&self) -> Values {
        let (spectrum, k0) = match self.spectrum {
            Spectrum::ComteBellotCorrsin => ("cbc", f64::NAN),
            Spectrum::PassotPouquet { k0 } => ("passot-pouquet", k0),
        };
        let mut values = vec![
            ("nx", Value::Integer(self.nx as i64)),
            ("spectrum", Value::Text(spectrum.into())),
            ("seed", Value::Natural(self.seed)),
            ("hdx", Value::Real(self.hdx)),
        ];
        if k0.is_finite() {
            values.push(("k0", Value::Real(k0)));
        }
        if let Some(m) = self.shells {
            values.push(("shells", Value::Integer(m as i64)));
        }
        if let Some(path) = &self.from {
            values.push(("from", Value::Text(path.display().to_string())));
        }
        Values::of(values)
    }

    fn fluid(&self) -> Fluid {
        Fluid::new(1.0, self.c0.unwrap_or(10.0 * self.max_speed), NU, self.max_speed, self.dx(), self.h())
    }

    fn domain(&self) -> Result<Domain<3>> {
        Domain::periodic(Vector::zeros(), Vector::repeat(2.0 * PI))
    }

    fn particles(&self) -> Result<Particles<3>> {
        let dx = self.dx();
        let x = lattice(Vector::zeros(), [self.nx; 3], dx);
        let count = x.len();
        let v = self.velocities()?;
        let mut particles = Particles::new();
        particles.add(fluid_set(x, v, dx.powi(3), self.h(), vec![1.0; count], vec![0.0; count])?)?;
        Ok(particles)
    }

    fn time_step(&self) -> f64 {
        let (h, fluid) = (self.h(), self.fluid());
        (0.25 * h / (fluid.c0 + fluid.velocity_scale)).min(0.125 * h * h / NU)
    }

    fn times(&self) -> Vec<f64> {
        STATIONS.to_vec()
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["energy"]
    }

    fn diagnostics(&self, system: &System<3>, t: f64) -> Result<Vec<f64>> {
        let fluid = system.particles().get("fluid")?;
        let (v, m) = (fluid.vector("v")?, fluid.scalar("m")?);
        let energy = v.iter().zip(m).map(|(v, m)| 0.5 * m * v.norm_squared()).sum::<f64>() / m.iter().sum::<f64>();
        if t == 0.0 || STATIONS.iter().any(|s| (t - s).abs() < 1e-9) {
            let spectrum = self.spectrum_of(system)?;
            self.spectra.lock().expect("not poisoned").push((t, spectrum));
        }
        Ok(vec![energy])
    }

    fn report(&self, run: &Finished<3>) -> std::result::Result<Vec<(String, f64)>, String> {
        let times = run.history.times();
        let energy = run.history.column("energy");
        let at = |t: f64| times.iter().position(|s| (s - t).abs() < 1e-9).map(|i| energy[i]);
        let mut fields = Vec::new();
        if self.spectrum == Spectrum::ComteBellotCorrsin {
            for (station, &t) in [0.0, STATIONS[0], STATIONS[1]].iter().enumerate() {
                if let Some(e) = at(t) {
                    fields.push((format!("energy_ratio_station{}", station + 1), e / self.measured_energy(station)));
                }
            }
        }
        if self.spectrum == Spectrum::ComteBellotCorrsin {
            fields.extend(self.resolved_energy_ratios());
        }
        if let Some(dir) = run.dir {
            self.figure(run, &dir.join("isotropic3d.png"))?;
        }
        Ok(fields)
    }
}

impl Isotropic3d {
    /// The measured and computed spectra (log-log), and the energy histories.
    fn figure(&self, run: &Finished<3>, path: &std::path::Path) -> std::result::Result<(), String> {
        // Shells of round-off (those above the initial field's, at 1e-30) would stretch the
        // axis over 30 decades: a curve is drawn down to 1e-10 of its largest value.
        let log = |points: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
            let largest = points.iter().map(|p| p.1).fold(0.0, f64::max);
            points
                .into_iter()
                .filter(|p| p.0 > 0.0 && p.1 > 1e-10 * largest)
                .map(|(k, e)| (k.log10(), e.log10()))
                .collect()
        };
        let shells = self.largest_shell() + 1;
        let mut series: Vec<Series> = (0..3)
            .map(|station| {
                let points = (1..shells).map(|m| (m as f64, measured_shell_energy(station, m))).collect();
                Series::new(
                    format!("exact: Comte-Bellot & Corrsin, station {}", station + 1),
                    log(points),
                    Mark::Circles,
                )
            })
            .collect();
        for (t, spectrum) in self.spectra.lock().expect("not poisoned").iter() {
            let points = spectrum.iter().enumerate().skip(1).map(|(m, &e)| (m as f64, e)).collect();
            series.push(Series::new(format!("{}, t = {t:.3} s", run.scheme), log(points), Mark::Line));
        }
        let times = run.history.times();
        let history = |name: &str| times.iter().copied().zip(run.history.column(name)).collect::<Vec<_>>();
        let measured: Vec<(f64, f64)> =
            [0.0, STATIONS[0], STATIONS[1]].iter().enumerate().map(|(s, &t)| (t, self.measured_energy(s))).collect();
        plot::charts(
            path,
            &[
                Chart {
                    title: format!(
                        "isotropic3d, {}, {}³: spectra (computed: MLS onto the lattice)",
                        run.scheme, self.nx
                    ),
                    x_label: "log₁₀ k (shells of the 18π cm box)".into(),
                    y_label: "log₁₀ E(k)".into(),
                    series,
                },
                Chart {
                    title: "energy".into(),
                    x_label: "t [s]".into(),
                    y_label: "E_k".into(),
                    series: vec![
                        Series::new(
                            format!("exact: measured, shells 1 to {}", self.largest_shell()),
                            measured,
                            Mark::Circles,
                        ),
                        Series::new(format!("{}: E_k", run.scheme), history("energy"), Mark::Line),
                    ],
                },
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_interpolated_in_log_log() {
        // κ = 0.5/cm is a row of the table (457 cm³/s² at the first station): shell 4.5 would
        // be it; shell 9 is κ = 1/cm (270).
        assert!((measured_shell_energy(0, 9) * 729.0 - 270.0).abs() < 1e-9);
        // Beyond the measured range of the third station (17.5/cm): zero.
        assert_eq!(measured_shell_energy(2, 170), 0.0);
        // Below the table, the first segment's slope continues.
        let (e1, e2) = (measured_shell_energy(0, 1), measured_shell_energy(0, 2));
        assert!(e1 > 0.0 && e1 < e2);
    }
}
