//! Seeded random divergence-free velocity fields with a prescribed power-law spectrum, for
//! validating spectra and particle-to-grid interpolation.
//!
//! The field is a finite Fourier series on the periodic cube `[lo, lo + L)^D`,
//!
//! ```text
//! u(x) = Σ_k û(k) e^{i κ·(x - lo)},   κ = 2π k / L,  k ∈ Z^D,  k_min ≤ |k| ≤ k_max,
//! ```
//!
//! with `û(-k) = conj(û(k))` (so `u` is real) and `κ · û(k) = 0` (so `∇·u = 0`). Each mode has
//! a uniformly random direction in the plane normal to `k` and a random phase (the projection
//! of a complex Gaussian vector, normalised). All modes of one shell `m = round(|k|)` share the
//! shell's energy equally: `½|û(k)|² = E(m) / N_m`, where `N_m` is the number of lattice modes of
//! the shell inside `[k_min, k_max]` and `E(m) = C m^p` the target; `C` is set so that the mean
//! kinetic energy ½⟨|u|²⟩ is the one asked for. So the shell spectrum of the field is `C m^p`
//! exactly (up to round-off), and the lattice-count fluctuations of the shells (±10 % at
//! m < 10 in 3D) do not bias a slope fit.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;
use rustfft::FftDirection;
use rustfft::num_complex::Complex;

use super::fft::FftNd;
use super::grid::{Grid, VectorField, bad};
use crate::error::Result;
use crate::types::Vector;

/// What synthetic field to make.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyntheticSpec<const D: usize> {
    /// Seed of the random stream (PCG64): the same seed gives the same field.
    pub seed: u64,
    /// The exponent `p` of `E(k) ∝ k^p` (−5/3 for 3D Kolmogorov, −3 for the 2D enstrophy
    /// cascade).
    pub exponent: f64,
    /// Smallest |k| of a mode, in units of 2π/L (≥ 1).
    pub k_min: f64,
    /// Largest |k| of a mode, in units of 2π/L.
    pub k_max: f64,
    /// Target mean kinetic energy ½⟨|u|²⟩.
    pub kinetic_energy: f64,
    /// Lower corner of the periodic cube.
    pub lo: Vector<D>,
    /// Edge length L of the periodic cube.
    pub length: f64,
}

impl<const D: usize> SyntheticSpec<D> {
    /// The inertial-range spectrum of the dimension on the unit cube: `k^{-5/3}` in 3D
    /// (Kolmogorov 1941), `k^{-3}` in 2D (Kraichnan 1967), modes `1 ≤ |k| ≤ k_max`, ½⟨|u|²⟩ = ½.
    pub fn inertial(seed: u64, k_max: f64) -> Self {
        SyntheticSpec {
            seed,
            exponent: if D == 2 { -3.0 } else { -5.0 / 3.0 },
            k_min: 1.0,
            k_max,
            kinetic_energy: 0.5,
            lo: Vector::zeros(),
            length: 1.0,
        }
    }
}

/// One Fourier mode of the canonical half (`-k` is its conjugate).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Mode<const D: usize> {
    k: [i64; D],
    amp: [Complex<f64>; D],
}

/// A synthetic divergence-free field: the modes of one half of Fourier space.
#[derive(Debug, Clone, PartialEq)]
pub struct SyntheticField<const D: usize> {
    spec: SyntheticSpec<D>,
    k_int_max: i64,
    modes: Vec<Mode<D>>,
}

impl<const D: usize> SyntheticField<D> {
    /// Draws the field (see the module docs). Errors for `D` other than 2 or 3, an empty or
    /// negative k range, or a non-positive length or energy.
    pub fn new(spec: SyntheticSpec<D>) -> Result<Self> {
        if !(spec.kinetic_energy > 0.0 && spec.exponent.is_finite()) {
            return Err(bad("synthetic field", "the kinetic energy must be positive, the exponent finite".into()));
        }
        Self::draw(spec, |m| (m as f64).powf(spec.exponent), Some(spec.kinetic_energy))
    }

    /// Draws a field whose shell `m` (|k| rounded, in units of 2π/L) carries the energy
    /// `shell_energy(m)` exactly, for a tabulated spectrum such as a measured one: the modes,
    /// directions and phases as [`new`](Self::new) draws them, with `spec.exponent` and
    /// `spec.kinetic_energy` unused. Errors as `new`, and for an energy that is negative or
    /// not finite.
    pub fn with_shell_energies(spec: SyntheticSpec<D>, shell_energy: impl Fn(usize) -> f64) -> Result<Self> {
        Self::draw(spec, shell_energy, None)
    }

    /// The modes of [`new`](Self::new), shell `m` carrying `shell_energy(m)`, all scaled to
    /// the mean kinetic energy `normalise` when given.
    fn draw(spec: SyntheticSpec<D>, shell_energy: impl Fn(usize) -> f64, normalise: Option<f64>) -> Result<Self> {
        let what = "synthetic field";
        if D != 2 && D != 3 {
            return Err(bad(what, format!("only 2D and 3D are supported, not {D}D")));
        }
        if !(spec.k_min >= 1.0 && spec.k_max >= spec.k_min && spec.k_max.is_finite()) {
            return Err(bad(what, format!("need 1 ≤ k_min ≤ k_max < ∞, got [{}, {}]", spec.k_min, spec.k_max)));
        }
        if !(spec.length > 0.0) {
            return Err(bad(what, format!("the length must be positive, got {}", spec.length)));
        }
        let kmax = spec.k_max.floor() as i64;
        let side = (2 * kmax + 1) as usize;
        // The canonical half of the modes in [k_min, k_max], in a fixed order, with shells.
        let mut wavevectors: Vec<([i64; D], f64, usize)> = Vec::new();
        for lin in 0..side.pow(D as u32) {
            let mut k = [0i64; D];
            let mut rest = lin;
            for ka in k.iter_mut() {
                *ka = (rest % side) as i64 - kmax;
                rest /= side;
            }
            // Canonical half: the first non-zero component is positive.
            if k.iter().find(|&&c| c != 0).is_none_or(|&c| c < 0) {
                continue;
            }
            let kn = k.iter().map(|&c| (c * c) as f64).sum::<f64>().sqrt();
            if kn < spec.k_min || kn > spec.k_max {
                continue;
            }
            wavevectors.push((k, kn, kn.round() as usize));
        }
        if wavevectors.is_empty() {
            return Err(bad(what, "no lattice mode lies in [k_min, k_max]".into()));
        }
        let shells = wavevectors.iter().map(|w| w.2).max().unwrap_or(0) + 1;
        let mut pairs_in_shell = vec![0usize; shells];
        for w in &wavevectors {
            pairs_in_shell[w.2] += 1;
        }
        // Only the shells that hold modes (shell 0 never does: k^p may be infinite there).
        let energies: Vec<f64> =
            (0..shells).map(|m| if pairs_in_shell[m] > 0 { shell_energy(m) } else { 0.0 }).collect();
        if let Some((m, e)) = energies.iter().enumerate().find(|(_, e)| !(e.is_finite() && **e >= 0.0)) {
            return Err(bad(what, format!("the energy of shell {m} is {e}: it must be finite and not negative")));
        }
        let mut rng = Pcg64::seed_from_u64(spec.seed);
        let mut total = 0.0;
        let mut modes = Vec::with_capacity(wavevectors.len());
        for (k, kn, m) in wavevectors {
            let kv: [f64; D] = std::array::from_fn(|a| k[a] as f64 / kn);
            let unit = random_transverse(&mut rng, &kv);
            // Shell energy E(m) = m^p over N_m = 2 · pairs modes: ½|û|² = E / N_m, and the
            // pair ±k carries |û|² = E(m) / pairs.
            let pair_energy = energies[m] / pairs_in_shell[m] as f64;
            total += pair_energy;
            let modulus = pair_energy.sqrt();
            modes.push(Mode { k, amp: unit.map(|c| c * modulus) });
        }
        if let Some(kinetic_energy) = normalise {
            let scale = (kinetic_energy / total).sqrt();
            for m in &mut modes {
                for c in &mut m.amp {
                    *c *= scale;
                }
            }
        }
        Ok(SyntheticField { spec, k_int_max: kmax, modes })
    }

    /// The specification it was drawn from.
    pub fn spec(&self) -> &SyntheticSpec<D> {
        &self.spec
    }

    /// Number of independent modes (half of the non-zero Fourier coefficients).
    pub fn mode_count(&self) -> usize {
        self.modes.len()
    }

    /// The exact mean kinetic energy ½⟨|u|²⟩ = Σ_{half} |û|².
    pub fn kinetic_energy(&self) -> f64 {
        self.modes.iter().map(|m| m.amp.iter().map(|c| c.norm_sqr()).sum::<f64>()).sum()
    }

    /// The exact shell spectrum: `E(m) = Σ_{round|k| = m} ½|û(k)|²` (both halves), the
    /// reference for [`super::spectrum::energy_spectrum`].
    pub fn exact_spectrum(&self) -> Vec<f64> {
        let shells = (self.spec.k_max * (D as f64).sqrt()).ceil() as usize + 2;
        let mut e = vec![0.0; shells];
        for m in &self.modes {
            let kn = m.k.iter().map(|&c| (c * c) as f64).sum::<f64>().sqrt();
            e[kn.round() as usize] += m.amp.iter().map(|c| c.norm_sqr()).sum::<f64>();
        }
        e
    }

    /// The velocity at the nodes of a periodic grid over the field's cube, by inverse FFT
    /// (exact up to round-off). The grid needs more than `2 k_max` nodes per axis.
    pub fn on_grid(&self, grid: &Grid<D>) -> Result<VectorField<D>> {
        let what = "synthetic field on a grid";
        let same_box = (0..D).all(|a| {
            (grid.lo()[a] - self.spec.lo[a]).abs() <= 1e-12 * self.spec.length
                && (grid.lengths()[a] - self.spec.length).abs() <= 1e-12 * self.spec.length
        });
        if !grid.is_periodic() || !same_box {
            return Err(bad(what, "the grid must be periodic over the field's cube [lo, lo + L)".into()));
        }
        let shape = grid.shape();
        if shape.iter().any(|&n| (n as i64) <= 2 * self.k_int_max) {
            return Err(bad(
                what,
                format!(
                    "{shape:?} nodes cannot hold modes up to |k_a| = {}: need more than {} per axis",
                    self.k_int_max,
                    2 * self.k_int_max
                ),
            ));
        }
        let fft = FftNd::new(shape, FftDirection::Inverse);
        let mut field = VectorField::zeros(*grid);
        let index = |k: &[i64; D], sign: i64| -> usize {
            let mut idx = [0usize; D];
            for a in 0..D {
                idx[a] = (sign * k[a]).rem_euclid(shape[a] as i64) as usize;
            }
            grid.linear(idx)
        };
        let mut buffer = vec![Complex::new(0.0, 0.0); grid.len()];
        for first in (0..D).step_by(2) {
            let second = (first + 1 < D).then_some(first + 1);
            buffer.iter_mut().for_each(|z| *z = Complex::new(0.0, 0.0));
            let i = Complex::new(0.0, 1.0);
            for m in &self.modes {
                let b = second.map_or(Complex::new(0.0, 0.0), |s| m.amp[s]);
                buffer[index(&m.k, 1)] += m.amp[first] + i * b;
                buffer[index(&m.k, -1)] += m.amp[first].conj() + i * b.conj();
            }
            fft.process(&mut buffer);
            for (l, z) in buffer.iter().enumerate() {
                field.components[first][l] = z.re;
                if let Some(s) = second {
                    field.components[s][l] = z.im;
                }
            }
        }
        Ok(field)
    }

    /// The exact velocity at arbitrary points, by summing the Fourier series (rayon over
    /// points; per-axis phase tables make each mode cost D complex products).
    /// Cost: points × modes; about 10⁴ points × 10³ modes per millisecond-core.
    pub fn sample(&self, points: &[Vector<D>]) -> Vec<Vector<D>> {
        let kmax = self.k_int_max as usize;
        let w = 2.0 * std::f64::consts::PI / self.spec.length;
        points
            .par_iter()
            .map_init(Vec::new, |table: &mut Vec<Complex<f64>>, x| {
                // table[a (kmax+1) + m] = e^{i w m (x_a - lo_a)}, m = 0..=kmax.
                table.clear();
                for a in 0..D {
                    let step = Complex::from_polar(1.0, w * (x[a] - self.spec.lo[a]));
                    let mut z = Complex::new(1.0, 0.0);
                    for _ in 0..=kmax {
                        table.push(z);
                        z *= step;
                    }
                }
                let mut u = [Complex::new(0.0, 0.0); D];
                for m in &self.modes {
                    let mut ph = Complex::new(1.0, 0.0);
                    for a in 0..D {
                        let e = table[a * (kmax + 1) + m.k[a].unsigned_abs() as usize];
                        ph *= if m.k[a] < 0 { e.conj() } else { e };
                    }
                    for a in 0..D {
                        u[a] += m.amp[a] * ph;
                    }
                }
                Vector::from_fn(|a, _| 2.0 * u[a].re)
            })
            .collect()
    }
}

/// A random unit complex vector normal to the unit vector `k`: the projection
/// `(I - k kᵀ) g` of a complex Gaussian vector `g`, normalised.
fn random_transverse<const D: usize>(rng: &mut Pcg64, k: &[f64; D]) -> [Complex<f64>; D] {
    loop {
        let g: [Complex<f64>; D] = std::array::from_fn(|_| Complex::new(gaussian(rng), gaussian(rng)));
        let kg: Complex<f64> = (0..D).map(|a| g[a] * k[a]).sum();
        let p: [Complex<f64>; D] = std::array::from_fn(|a| g[a] - kg * k[a]);
        let norm = p.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
        if norm > 1e-8 {
            return p.map(|c| c / norm);
        }
    }
}

/// A standard normal variate (Box–Muller).
fn gaussian(rng: &mut Pcg64) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>(); // in (0, 1]
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// `n^D` particle positions on the cell centres `lo + (i + ½) Δ` of the cube `[lo, lo + L)^D`
/// (`Δ = L/n`), each displaced by a uniform random amount in `[-jitter/2, jitter/2] Δ` per
/// axis and wrapped into the cube; x-index fastest. `jitter = 0` gives the regular lattice.
pub fn jittered_lattice<const D: usize>(
    n: usize,
    lo: Vector<D>,
    length: f64,
    jitter: f64,
    seed: u64,
) -> Result<Vec<Vector<D>>> {
    if n == 0 || !(length > 0.0) || !(0.0..=1.0).contains(&jitter) {
        return Err(bad(
            "jittered lattice",
            format!("need n ≥ 1, L > 0 and 0 ≤ jitter ≤ 1; got n = {n}, L = {length}, jitter = {jitter}"),
        ));
    }
    let dx = length / n as f64;
    let mut rng = Pcg64::seed_from_u64(seed);
    let total = n.pow(D as u32);
    Ok((0..total)
        .map(|lin| {
            let mut rest = lin;
            Vector::from_fn(|a, _| {
                let i = rest % n;
                rest /= n;
                let shift = if jitter > 0.0 { jitter * (rng.random::<f64>() - 0.5) } else { 0.0 };
                let x = (i as f64 + 0.5 + shift) * dx;
                lo[a] + x.rem_euclid(length)
            })
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::fit::fit_slope;
    use crate::analysis::spectrum::energy_spectrum;

    /// Spectral derivative check of ∇·u = 0 on the grid (exact for a band-limited field):
    /// here simply that κ·û = 0 mode by mode.
    #[test]
    fn the_field_is_divergence_free_real_and_has_the_asked_energy() {
        let f = SyntheticField::<3>::new(SyntheticSpec::inertial(7, 6.0)).unwrap();
        for m in &f.modes {
            let div: Complex<f64> = (0..3).map(|a| m.amp[a] * m.k[a] as f64).sum();
            assert!(div.norm() < 1e-14);
        }
        assert!((f.kinetic_energy() - 0.5).abs() < 1e-14);
        let grid = Grid::<3>::cube(16, 0.0, 1.0, true).unwrap();
        let u = f.on_grid(&grid).unwrap();
        assert!((u.mean_kinetic_energy() - 0.5).abs() < 1e-13);
        // Exact sampling agrees with the inverse FFT at the nodes.
        let nodes: Vec<Vector<3>> = (0..grid.len()).step_by(97).map(|l| grid.point_linear(l)).collect();
        let s = f.sample(&nodes);
        for (j, l) in (0..grid.len()).step_by(97).enumerate() {
            assert!((s[j] - u.at(l)).norm() < 1e-12, "{} vs {}", s[j], u.at(l));
        }
    }

    #[test]
    fn same_seed_same_field_and_bad_specs_are_errors() {
        let a = SyntheticField::<2>::new(SyntheticSpec::inertial(3, 5.0)).unwrap();
        let b = SyntheticField::<2>::new(SyntheticSpec::inertial(3, 5.0)).unwrap();
        assert_eq!(a, b);
        let mut bad_spec = SyntheticSpec::<2>::inertial(3, 5.0);
        bad_spec.k_min = 0.0;
        assert!(SyntheticField::new(bad_spec).is_err());
        assert!(SyntheticField::<1>::new(SyntheticSpec::inertial(3, 5.0)).is_err());
        let small = Grid::<2>::cube(10, 0.0, 1.0, true).unwrap();
        assert!(a.on_grid(&small).is_err());
        assert!(jittered_lattice::<2>(0, Vector::zeros(), 1.0, 0.1, 1).is_err());
    }

    /// Validation: the grid spectrum of a synthetic k^{-5/3} field (3D) and k^{-3} field (2D)
    /// has the fitted slope within ±0.05 of the target.
    #[test]
    fn synthetic_slopes_are_recovered_from_the_grid() {
        let f3 = SyntheticField::<3>::new(SyntheticSpec::inertial(11, 20.0)).unwrap();
        let g3 = Grid::<3>::cube(48, 0.0, 1.0, true).unwrap();
        let s3 = energy_spectrum(&f3.on_grid(&g3).unwrap()).unwrap();
        let fit3 = fit_slope(&s3.shell_numbers(), &s3.energy, 2.0, 18.0).unwrap();
        eprintln!(
            "3D synthetic k^-5/3: fitted slope {:.6} over k in [2, 18] (error {:.1e})",
            fit3.slope,
            fit3.slope + 5.0 / 3.0
        );
        assert!((fit3.slope + 5.0 / 3.0).abs() < 0.05, "{fit3:?}");
        assert!(((s3.total() - 0.5) / 0.5).abs() < 1e-12);

        let f2 = SyntheticField::<2>::new(SyntheticSpec::inertial(12, 60.0)).unwrap();
        let g2 = Grid::<2>::cube(128, 0.0, 1.0, true).unwrap();
        let s2 = energy_spectrum(&f2.on_grid(&g2).unwrap()).unwrap();
        let fit2 = fit_slope(&s2.shell_numbers(), &s2.energy, 2.0, 50.0).unwrap();
        eprintln!(
            "2D synthetic k^-3: fitted slope {:.6} over k in [2, 50] (error {:.1e})",
            fit2.slope,
            fit2.slope + 3.0
        );
        assert!((fit2.slope + 3.0).abs() < 0.05, "{fit2:?}");
        // The grid spectrum is the exact one, shell by shell.
        let exact = f2.exact_spectrum();
        for m in 0..exact.len().min(s2.energy.len()) {
            assert!((s2.energy[m] - exact[m]).abs() < 1e-14, "shell {m}");
        }
    }

    #[test]
    fn a_tabulated_spectrum_is_drawn_shell_by_shell() {
        let mut spec = SyntheticSpec::<3>::inertial(5, 8.0);
        spec.length = 2.0 * std::f64::consts::PI;
        let table = |m: usize| 0.1 * (m as f64).powi(2) * (-(m as f64) / 2.0).exp();
        let f = SyntheticField::with_shell_energies(spec, table).unwrap();
        let exact = f.exact_spectrum();
        for (m, e) in exact.iter().enumerate().take(9).skip(1) {
            assert!((e - table(m)).abs() < 1e-15, "shell {m}: {e} against {}", table(m));
        }
        assert!(SyntheticField::with_shell_energies(spec, |m| if m == 3 { -1.0 } else { 1.0 }).is_err());
    }

    #[test]
    fn jittered_lattice_stays_in_the_box() {
        let p = jittered_lattice::<3>(5, Vector::repeat(-1.0), 2.0, 1.0, 9).unwrap();
        assert_eq!(p.len(), 125);
        assert!(p.iter().all(|x| x.iter().all(|&c| (-1.0..1.0).contains(&c))));
        let q = jittered_lattice::<2>(4, Vector::zeros(), 1.0, 0.0, 9).unwrap();
        assert_eq!(q[1], Vector::<2>::new(0.375, 0.125));
    }
}
