//! Kinetic-energy spectra of gridded velocity fields, summed over spherical shells.
//!
//! The discrete form of survey eqs. (3.13)-(3.15): with `N` nodes and the unnormalised DFT
//! `Û(k) = Σ_x u(x) e^{-ik·x}`, the Fourier coefficient is `û(k) = Û(k)/N`, the modal energy
//! is `½|û(k)|²` (survey 3.14) and the shell spectrum is
//!
//! ```text
//! E(m) = Σ_{k : round(|k|/Δk) = m} ½ |û(k)|²,    Δk = 2π / L
//! ```
//!
//! (survey 3.15: the shell sum plays the role of the `B = 2πk` or `4πk²` factor). By
//! Parseval, `Σ_m E(m) = ½⟨|u|²⟩`, the mean kinetic energy per unit mass of the gridded
//! field. The spectral density per unit wavenumber is `E(m)/Δk` ([`EnergySpectrum::density`]).
//!
//! Two real components are transformed together as `z = u_a + i u_b`: because both `k` and
//! `-k` fall in the same shell, `Σ_shell |Ẑ(k)|² = Σ_shell (|Û_a|² + |Û_b|²)`, which halves
//! the number of FFTs without unpacking.

use rayon::prelude::*;
use rustfft::FftDirection;
use rustfft::num_complex::Complex;

use super::fft::FftNd;
use super::grid::{Grid, VectorField, bad};
use crate::error::Result;

/// Grid nodes per rayon task when binning modes into shells.
const MODES_PER_TASK: usize = 1 << 14;

/// A shell-summed kinetic-energy spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct EnergySpectrum {
    /// Shell width Δk = 2π / L_max (the fundamental wavenumber of the longest box edge).
    pub dk: f64,
    /// Shell wavenumbers `m Δk`, m = 0, 1, ... (shell 0 holds the mean flow).
    pub k: Vec<f64>,
    /// Energy of each shell, `Σ ½|û|²` over the modes with `round(|k|/Δk) = m`.
    pub energy: Vec<f64>,
    /// Number of Fourier modes in each shell.
    pub modes: Vec<usize>,
    /// The largest shell index whose sphere lies entirely inside the resolved modes
    /// (`min_a n_a/2 · (2π/L_a) / Δk`, rounded down): shells above it are incomplete.
    pub complete_shells: usize,
}

impl EnergySpectrum {
    /// Sum of all shells: the mean kinetic energy ½⟨|u|²⟩ of the field (Parseval).
    pub fn total(&self) -> f64 {
        self.energy.iter().sum()
    }

    /// Spectral density `E(m)/Δk`, energy per unit wavenumber.
    pub fn density(&self) -> Vec<f64> {
        self.energy.iter().map(|e| e / self.dk).collect()
    }

    /// Shell index (integer |k| in units of Δk) as a float, for fits: `k[m] / dk`.
    pub fn shell_numbers(&self) -> Vec<f64> {
        (0..self.k.len()).map(|m| m as f64).collect()
    }
}

/// The kernel wavenumber `k_R = 2π / R` of a kernel with support radius `R` (the `k_R` mark of
/// the survey's figs. 2.17-2.18, Colagrossi 2021): scales below it are not resolved by SPH.
pub fn kernel_wavenumber(support_radius: f64) -> f64 {
    2.0 * std::f64::consts::PI / support_radius
}

/// Computes energy spectra of vector fields on one periodic grid; the FFT is planned once in
/// [`SpectrumAnalyser::new`] and reused by every [`SpectrumAnalyser::spectrum`] call.
#[derive(Debug)]
pub struct SpectrumAnalyser<const D: usize> {
    grid: Grid<D>,
    fft: FftNd<D>,
    dk: f64,
    /// Shell index of every node in storage order.
    shell: Vec<u32>,
    shells: usize,
    complete: usize,
}

impl<const D: usize> SpectrumAnalyser<D> {
    /// Plans the FFT and the shell of every mode for a periodic grid.
    pub fn new(grid: &Grid<D>) -> Result<Self> {
        if !grid.is_periodic() {
            return Err(bad(
                "energy spectrum",
                "the grid must be periodic (the DFT assumes one period of the field)".into(),
            ));
        }
        let shape = grid.shape();
        let lengths = grid.lengths();
        let l_max = lengths.iter().cloned().fold(0.0, f64::max);
        let dk = 2.0 * std::f64::consts::PI / l_max;
        let shell: Vec<u32> = (0..grid.len())
            .into_par_iter()
            .map(|lin| {
                let idx = grid.multi(lin);
                let mut k2 = 0.0;
                for a in 0..D {
                    let ka = signed_index(idx[a], shape[a]) as f64 * (l_max / lengths[a]);
                    k2 += ka * ka;
                }
                k2.sqrt().round() as u32
            })
            .collect();
        let shells = shell.iter().copied().max().unwrap_or(0) as usize + 1;
        let complete = (0..D).map(|a| ((shape[a] / 2) as f64 * l_max / lengths[a]).floor() as usize).min().unwrap_or(0);
        Ok(SpectrumAnalyser { grid: *grid, fft: FftNd::new(shape, FftDirection::Forward), dk, shell, shells, complete })
    }

    /// The grid planned for.
    pub fn grid(&self) -> &Grid<D> {
        &self.grid
    }

    /// The shell of every mode, in the grid's storage order (the FFT's output order).
    pub(crate) fn mode_shells(&self) -> &[u32] {
        &self.shell
    }

    /// The forward transform planned for the grid.
    pub(crate) fn forward(&self) -> &FftNd<D> {
        &self.fft
    }

    /// The shell spectrum of a vector field on the planned grid (see the module docs for the
    /// normalisation: `Σ E = ½⟨|u|²⟩`).
    pub fn spectrum(&self, field: &VectorField<D>) -> Result<EnergySpectrum> {
        if field.grid != self.grid {
            return Err(bad("energy spectrum", "the field's grid is not the grid the analyser was planned for".into()));
        }
        let n = self.grid.len();
        let mut energy = vec![0.0; self.shells];
        let mut buffer = vec![Complex::new(0.0, 0.0); n];
        for pair in field.components.chunks(2) {
            let (re, im) = (&pair[0], pair.get(1));
            buffer.par_iter_mut().enumerate().for_each(|(l, z)| {
                *z = Complex::new(re[l], im.map_or(0.0, |c| c[l]));
            });
            self.fft.process(&mut buffer);
            self.bin(&buffer, &mut energy);
        }
        let norm = 0.5 / (n as f64 * n as f64);
        for e in &mut energy {
            *e *= norm;
        }
        let mut modes = vec![0usize; self.shells];
        for &s in &self.shell {
            modes[s as usize] += 1;
        }
        Ok(EnergySpectrum {
            dk: self.dk,
            k: (0..self.shells).map(|m| m as f64 * self.dk).collect(),
            energy,
            modes,
            complete_shells: self.complete,
        })
    }

    /// Adds `|Ẑ(k)|²` of every mode to its shell: fixed chunks, partial sums added in chunk
    /// order, so the result does not depend on the thread count.
    fn bin(&self, z: &[Complex<f64>], energy: &mut [f64]) {
        let shells = self.shells;
        let partial: Vec<Vec<f64>> = z
            .par_chunks(MODES_PER_TASK)
            .zip(self.shell.par_chunks(MODES_PER_TASK))
            .map(|(zc, sc)| {
                let mut e = vec![0.0; shells];
                for (v, &s) in zc.iter().zip(sc) {
                    e[s as usize] += v.norm_sqr();
                }
                e
            })
            .collect();
        for p in partial {
            for (e, v) in energy.iter_mut().zip(p) {
                *e += v;
            }
        }
    }
}

/// The energy spectrum of one field (plans a [`SpectrumAnalyser`] and uses it once).
pub fn energy_spectrum<const D: usize>(field: &VectorField<D>) -> Result<EnergySpectrum> {
    SpectrumAnalyser::new(&field.grid)?.spectrum(field)
}

/// The signed wavenumber of DFT index `i` of `n`: `i` for `i ≤ n/2`, else `i - n`.
#[inline]
pub(crate) fn signed_index(i: usize, n: usize) -> i64 {
    if i <= n / 2 { i as i64 } else { i as i64 - n as i64 }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::PI;

    use super::*;
    use crate::types::Vector;

    #[test]
    fn a_single_mode_puts_all_its_energy_in_its_shell_2d() {
        // u = (sin(3y)·a, 0) + (0, cos(4x)·b) on [0, 2π)²: shells 3 and 4.
        let grid = Grid::<2>::cube(32, 0.0, 2.0 * PI, true).unwrap();
        let (a, b) = (0.7, 1.3);
        let field = VectorField::from_fn(grid, |x| Vector::<2>::new(a * (3.0 * x[1]).sin(), b * (4.0 * x[0]).cos()));
        let s = energy_spectrum(&field).unwrap();
        assert!((s.dk - 1.0).abs() < 1e-15);
        // ⟨sin²⟩ = ½, so the mean kinetic energy of each mode is a²/4.
        assert!((s.energy[3] - a * a / 4.0).abs() < 1e-14, "{}", s.energy[3]);
        assert!((s.energy[4] - b * b / 4.0).abs() < 1e-14, "{}", s.energy[4]);
        for (m, e) in s.energy.iter().enumerate() {
            if m != 3 && m != 4 {
                assert!(e.abs() < 1e-28, "shell {m}: {e}");
            }
        }
        assert_eq!(s.complete_shells, 16);
    }

    #[test]
    fn a_single_mode_puts_all_its_energy_in_its_shell_3d() {
        // k = (2, 1, 2) has |k| = 3 exactly, in a box of length 1 (Δk = 2π).
        let grid = Grid::<3>::cube(16, 0.0, 1.0, true).unwrap();
        let k = Vector::<3>::new(2.0, 1.0, 2.0) * 2.0 * PI;
        // A divergence-free direction: e ⟂ k.
        let e = Vector::<3>::new(1.0, 0.0, -1.0);
        let field = VectorField::from_fn(grid, |x| e * (k.dot(x) + 0.4).cos());
        let s = energy_spectrum(&field).unwrap();
        let total = field.mean_kinetic_energy();
        assert!((total - 0.5).abs() < 1e-14);
        assert!((s.energy[3] - total).abs() < 1e-14);
        assert!(s.energy.iter().enumerate().all(|(m, e)| m == 3 || e.abs() < 1e-28));
        assert!((s.dk - 2.0 * PI).abs() < 1e-14);
    }

    #[test]
    fn parseval_holds_for_an_arbitrary_field() {
        let grid = Grid::<3>::new([8, 10, 12], Vector::<3>::zeros(), Vector::<3>::new(1.0, 1.25, 1.5), true).unwrap();
        let field = VectorField::from_fn(grid, |x| {
            Vector::<3>::new((7.1 * x[0] * x[1]).sin() + 0.3, (x[2] * 13.0).cos() * x[0], (x[0] + x[1] + x[2]).exp())
        });
        let s = energy_spectrum(&field).unwrap();
        let ke = field.mean_kinetic_energy();
        eprintln!("Parseval: relative error {:.1e}", (s.total() - ke) / ke);
        assert!(((s.total() - ke) / ke).abs() < 1e-12, "{} vs {ke}", s.total());
        assert_eq!(s.modes.iter().sum::<usize>(), grid.len());
    }

    #[test]
    fn the_analyser_is_reusable_and_rejects_other_grids() {
        let grid = Grid::<2>::cube(8, 0.0, 1.0, true).unwrap();
        let an = SpectrumAnalyser::new(&grid).unwrap();
        let f = VectorField::from_fn(grid, |x| Vector::<2>::new(x[0], x[1] * x[1]));
        assert_eq!(an.spectrum(&f).unwrap(), an.spectrum(&f).unwrap());
        let other = Grid::<2>::cube(16, 0.0, 1.0, true).unwrap();
        assert!(an.spectrum(&VectorField::zeros(other)).is_err());
        let bounded = Grid::<2>::cube(8, 0.0, 1.0, false).unwrap();
        assert!(SpectrumAnalyser::new(&bounded).is_err());
    }

    #[test]
    fn kernel_wavenumber_is_two_pi_over_the_support() {
        assert!((kernel_wavenumber(0.5) - 4.0 * PI).abs() < 1e-15);
    }
}
