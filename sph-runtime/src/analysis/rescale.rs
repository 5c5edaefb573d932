//! A periodic velocity field brought to a prescribed shell spectrum, keeping its phases: the
//! rescaling by which an LES of decaying turbulence starts from a precursor run (the phases of
//! a developed cascade) with the measured spectrum (Rogallo 1981; Kang, Chester & Meneveau
//! 2003 for Comte-Bellot & Corrsin).
//!
//! On a cubic periodic grid: every component is transformed, each mode made solenoidal
//! (û ← û − k (k·û)/|k|²), the energy of shell m (the modes with round(|k|/Δk) = m, from
//! [`SpectrumAnalyser`]'s map) summed, and every mode of shell m
//! multiplied by √(E_target(m) / E(m)) for 1 ≤ m ≤ `largest_shell`; the mean and the shells
//! above are set to zero. The scale depends on |k| only and the projection is odd in k, so a
//! real field stays real (the imaginary parts left are round-off, dropped).

use rayon::prelude::*;
use rustfft::FftDirection;
use rustfft::num_complex::Complex;

use super::fft::FftNd;
use super::grid::{VectorField, bad};
use super::spectrum::{SpectrumAnalyser, signed_index};
use crate::error::Result;
use crate::types::Vector;

/// Modes per rayon task when the shells' energies are summed.
const MODES_PER_TASK: usize = 1 << 14;

/// `field` made solenoidal, with shell m carrying `shell_energy(m)` (in the normalisation of
/// [`energy_spectrum`](super::energy_spectrum): Σ E = ½⟨|u|²⟩) for 1 ≤ m ≤ `largest_shell`
/// and nothing else. Fails on a grid that is not a periodic cube, on a `largest_shell` the
/// grid does not hold whole (above n/2 − 1), on a target that is negative or not finite, and
/// on a shell with a target but no energy in the field to scale.
pub fn rescaled_to_spectrum<const D: usize>(
    field: &VectorField<D>,
    shell_energy: impl Fn(usize) -> f64,
    largest_shell: usize,
) -> Result<VectorField<D>> {
    let grid = field.grid;
    let shape = grid.shape();
    let lengths = grid.lengths();
    let what = "rescaling to a spectrum";
    if !grid.is_periodic() || shape.iter().any(|&n| n != shape[0]) || lengths.iter().any(|&l| l != lengths[0]) {
        return Err(bad(what, "the grid must be a periodic cube (the shells are spheres of whole wavenumbers)".into()));
    }
    let n = shape[0];
    if largest_shell + 1 > n / 2 {
        return Err(bad(
            what,
            format!("shell {largest_shell} is not whole on a grid of {n} per side: at most {}", (n / 2).max(1) - 1),
        ));
    }
    let nodes = grid.len();
    // The integer wavenumber vector of every mode; its shell is the spectrum's.
    let wavenumber = |lin: usize| -> Vector<D> {
        let index = grid.multi(lin);
        Vector::from_fn(|a, _| signed_index(index[a], n) as f64)
    };
    let analyser = SpectrumAnalyser::new(&grid)?;
    let shell_of = analyser.mode_shells();
    let forward = analyser.forward();
    let mut modes: Vec<Vec<Complex<f64>>> = (0..D)
        .map(|a| {
            let mut z: Vec<Complex<f64>> = field.components[a].iter().map(|&u| Complex::new(u, 0.0)).collect();
            forward.process(&mut z);
            z
        })
        .collect();
    // Solenoidal, mode by mode.
    let mut by_mode: Vec<[Complex<f64>; D]> = (0..nodes).map(|l| std::array::from_fn(|a| modes[a][l])).collect();
    by_mode.par_iter_mut().enumerate().for_each(|(lin, u)| {
        let k = wavenumber(lin);
        let k2 = k.norm_squared();
        if k2 > 0.0 {
            let along: Complex<f64> = (0..D).map(|a| u[a] * k[a]).sum::<Complex<f64>>() / k2;
            for a in 0..D {
                u[a] -= along * k[a];
            }
        }
    });
    // Shell energies, in fixed chunks summed in order: the same for any thread count.
    let shells = largest_shell + 1;
    let partial: Vec<Vec<f64>> = by_mode
        .par_chunks(MODES_PER_TASK)
        .zip(shell_of.par_chunks(MODES_PER_TASK))
        .map(|(chunk, chunk_shells)| {
            let mut e = vec![0.0; shells];
            for (u, &m) in chunk.iter().zip(chunk_shells) {
                let m = m as usize;
                if m < shells {
                    e[m] += u.iter().map(Complex::norm_sqr).sum::<f64>();
                }
            }
            e
        })
        .collect();
    let norm = 0.5 / (nodes as f64 * nodes as f64);
    let mut energy = vec![0.0; shells];
    for p in partial {
        for (e, v) in energy.iter_mut().zip(p) {
            *e += v * norm;
        }
    }
    let mut scale = vec![0.0; shells];
    for m in 1..shells {
        let target = shell_energy(m);
        if !(target.is_finite() && target >= 0.0) {
            return Err(bad(what, format!("the target energy of shell {m} is {target}: it must be finite and ≥ 0")));
        }
        if target > 0.0 && energy[m] <= 0.0 {
            return Err(bad(what, format!("shell {m} of the field has no energy to scale to {target}")));
        }
        scale[m] = if target > 0.0 { (target / energy[m]).sqrt() } else { 0.0 };
    }
    by_mode.par_iter_mut().zip(shell_of).for_each(|(u, &m)| {
        let m = m as usize;
        let s = if m < shells { scale[m] } else { 0.0 };
        for c in u.iter_mut() {
            *c *= s;
        }
    });
    let inverse = FftNd::new(shape, FftDirection::Inverse);
    let components: [Vec<f64>; D] = std::array::from_fn(|a| {
        let z = &mut modes[a];
        z.par_iter_mut().zip(&by_mode).for_each(|(z, u)| *z = u[a]);
        inverse.process(z);
        z.iter().map(|z| z.re / nodes as f64).collect()
    });
    VectorField::from_components(grid, components)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::Grid;
    use crate::analysis::{SyntheticField, SyntheticSpec, energy_spectrum};

    /// The periodic grid of n³ nodes over (2π)³.
    fn cube(n: usize) -> Grid<3> {
        Grid::cube(n, 0.0, 2.0 * std::f64::consts::PI, true).expect("a cube")
    }

    /// A random solenoidal field with energy in shells 1 to 7, of 16³ nodes.
    fn random_field(seed: u64) -> VectorField<3> {
        let spec = SyntheticSpec {
            seed,
            exponent: 0.0,
            k_min: 1.0,
            k_max: 7.0,
            kinetic_energy: 1.0,
            lo: Vector::zeros(),
            length: 2.0 * std::f64::consts::PI,
        };
        let synthetic = SyntheticField::with_shell_energies(spec, |m| 1.0 / (1.0 + m as f64)).expect("a field");
        synthetic.on_grid(&cube(16)).expect("on the grid")
    }

    #[test]
    fn the_shells_get_the_target_and_the_phases_stay() {
        let field = random_field(3);
        let target = |m: usize| 0.1 * (m as f64).powf(-5.0 / 3.0);
        let rescaled = rescaled_to_spectrum(&field, target, 5).expect("rescaled");
        let spectrum = energy_spectrum(&rescaled).expect("spectrum");
        for m in 1..=5 {
            assert!((spectrum.energy[m] / target(m) - 1.0).abs() < 1e-12, "shell {m}: {}", spectrum.energy[m]);
        }
        assert!(spectrum.energy[0] < 1e-28 && spectrum.energy[6..].iter().all(|e| *e < 1e-28));
        // Within a shell every mode is scaled alike: the field of shell 3 alone is the
        // original's times one factor, so the two are parallel node by node.
        let alone = |f: &VectorField<3>| rescaled_to_spectrum(f, |m| if m == 3 { 1.0 } else { 0.0 }, 5);
        let (a, b) = (alone(&field).expect("shell 3"), alone(&rescaled).expect("shell 3"));
        let dot: f64 =
            (0..3).map(|c| a.components[c].iter().zip(&b.components[c]).map(|(x, y)| x * y).sum::<f64>()).sum();
        let norm = |f: &VectorField<3>| (0..3).map(|c| f.components[c].iter().map(|x| x * x).sum::<f64>()).sum::<f64>();
        assert!((dot / (norm(&a) * norm(&b)).sqrt() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_result_is_solenoidal() {
        // A gradient field (curl-free) plus a solenoidal one: the gradient part goes.
        let grid = cube(16);
        let field = VectorField::from_fn(grid, |x| {
            Vector::<3>::new(
                (2.0 * x[0]).cos() + (x[1] + x[2]).sin(),
                (x[1]).sin() * 0.5 + (2.0 * x[2]).cos(),
                (x[0] - x[1]).cos(),
            )
        });
        let solenoidal = rescaled_to_spectrum(&field, |m| if m <= 2 { 0.3 } else { 0.0 }, 2).expect("rescaled");
        // Divergence by the spectral derivative of every mode: k·û = 0.
        let forward = FftNd::new([16; 3], FftDirection::Forward);
        let transformed: Vec<Vec<Complex<f64>>> = (0..3)
            .map(|a| {
                let mut z: Vec<Complex<f64>> = solenoidal.components[a].iter().map(|&u| Complex::new(u, 0.0)).collect();
                forward.process(&mut z);
                z
            })
            .collect();
        let largest = (0..grid.len())
            .map(|lin| {
                let index = grid.multi(lin);
                (0..3).map(|a| transformed[a][lin] * signed_index(index[a], 16) as f64).sum::<Complex<f64>>().norm()
            })
            .fold(0.0, f64::max);
        assert!(largest < 1e-10, "{largest}");
    }

    #[test]
    fn bad_grids_and_targets_are_refused() {
        let field = random_field(1);
        let err = rescaled_to_spectrum(&field, |_| 1.0, 8).unwrap_err().to_string();
        assert!(err.contains("shell 8 is not whole on a grid of 16 per side: at most 7"), "{err}");
        let err = rescaled_to_spectrum(&field, |_| -1.0, 3).unwrap_err().to_string();
        assert!(err.contains("the target energy of shell 1 is -1"), "{err}");
        let empty = VectorField::zeros(cube(16));
        let err = rescaled_to_spectrum(&empty, |_| 1.0, 3).unwrap_err().to_string();
        assert!(err.contains("shell 1 of the field has no energy"), "{err}");
    }
}
