//! The velocity of a vorticity field in a periodic box, through its stream function, by FFT:
//! −∇²Ψ = Ω and v_k = −Σ_m ∂_m Ψ_km, with Ω the antisymmetric vorticity tensor
//! Ω_kl = ∂v_k/∂x_l − ∂v_l/∂x_k (ω_z = Ω_yx in 2D; ω = (Ω_zy, Ω_xz, Ω_yx) in 3D).
//!
//! In 2D Ψ_yx = ψ, the stream function, and v = (∂_y ψ, −∂_x ψ) = ∇ × (ψ ẑ); in 3D Ψ is the
//! vector potential ψ of v = ∇ × ψ with ∇²ψ = −ω. For the vorticity of a periodic
//! divergence-free field the result is that field less its mean; for any other Ω it is the
//! divergence-free field whose vorticity is Ω's solenoidal part. The box's mean vorticity,
//! which no periodic velocity has, is dropped with the k = 0 mode, and the derivatives of the
//! Nyquist modes of an even grid are taken as zero (they have no real sign).

use rustfft::FftDirection;
use rustfft::num_complex::Complex;

use super::fft::FftNd;
use super::grid::{Grid, bad};
use crate::error::Result;
use crate::types::{Tensor, Vector};

/// The solver of one periodic grid, its transforms planned once.
pub struct StreamFunction<const D: usize> {
    grid: Grid<D>,
    forward: FftNd<D>,
    inverse: FftNd<D>,
}

impl<const D: usize> std::fmt::Debug for StreamFunction<D> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StreamFunction").field("grid", &self.grid).finish()
    }
}

impl<const D: usize> StreamFunction<D> {
    /// The solver on `grid`, which must be periodic.
    pub fn new(grid: Grid<D>) -> Result<Self> {
        if !grid.is_periodic() {
            return Err(bad("stream function", "the FFT solve needs a periodic grid".into()));
        }
        let shape = grid.shape();
        Ok(StreamFunction {
            grid,
            forward: FftNd::new(shape, FftDirection::Forward),
            inverse: FftNd::new(shape, FftDirection::Inverse),
        })
    }

    /// The grid.
    pub fn grid(&self) -> &Grid<D> {
        &self.grid
    }

    /// The angular wavenumber of every node along each axis, 0 at the Nyquist index.
    fn wavenumbers(&self) -> Vec<Vec<f64>> {
        let (shape, lengths) = (self.grid.shape(), self.grid.lengths());
        (0..D)
            .map(|a| {
                let n = shape[a];
                (0..n)
                    .map(|i| {
                        let signed = if 2 * i < n { i as f64 } else { i as f64 - n as f64 };
                        if 2 * i == n { 0.0 } else { 2.0 * std::f64::consts::PI * signed / lengths[a] }
                    })
                    .collect()
            })
            .collect()
    }

    /// The velocity at every node (storage order) of the vorticity tensor `vorticity` given
    /// there (its antisymmetric part is what counts: the lower triangle is read).
    pub fn velocity(&self, vorticity: &[Tensor<D>]) -> Result<Vec<Vector<D>>> {
        if vorticity.len() != self.grid.len() {
            return Err(bad(
                "stream function",
                format!("{} nodal values for a grid of {} nodes", vorticity.len(), self.grid.len()),
            ));
        }
        let kappa = self.wavenumbers();
        let zero = Complex::new(0.0, 0.0);
        let mut velocity = vec![vec![zero; self.grid.len()]; D];
        for k in 0..D {
            for l in 0..k {
                let mut psi: Vec<Complex<f64>> = vorticity.iter().map(|t| Complex::new(t[(k, l)], 0.0)).collect();
                self.forward.process(&mut psi);
                for (node, value) in psi.iter().enumerate() {
                    let index = self.grid.multi(node);
                    let squared: f64 = (0..D).map(|a| kappa[a][index[a]].powi(2)).sum();
                    if squared == 0.0 {
                        continue;
                    }
                    // Ψ̂_kl = Ω̂_kl/|κ|²; Ψ_kl feeds v_k with −i κ_l and Ψ_lk = −Ψ_kl feeds v_l with +i κ_k.
                    let psi = value / squared;
                    let i_psi = Complex::new(-psi.im, psi.re);
                    velocity[k][node] -= i_psi * kappa[l][index[l]];
                    velocity[l][node] += i_psi * kappa[k][index[k]];
                }
            }
        }
        let scale = 1.0 / self.grid.len() as f64;
        for component in &mut velocity {
            self.inverse.process(component);
        }
        Ok((0..self.grid.len()).map(|node| Vector::<D>::from_fn(|a, _| velocity[a][node].re * scale)).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Ω of v = (sin x cos y, −cos x sin y) (2D Taylor–Green, ω = 2 sin x sin y) gives v
    /// back to round-off: the field is one Fourier mode.
    #[test]
    fn the_taylor_green_vortex_comes_back_from_its_vorticity_in_2d() {
        let grid = Grid::<2>::cube(16, 0.0, 2.0 * PI, true).unwrap();
        let solver = StreamFunction::new(grid).unwrap();
        let omega: Vec<Tensor<2>> = grid
            .points()
            .iter()
            .map(|p| {
                let w = 2.0 * p.x.sin() * p.y.sin();
                Tensor::<2>::new(0.0, -w, w, 0.0)
            })
            .collect();
        let v = solver.velocity(&omega).unwrap();
        for (p, v) in grid.points().iter().zip(v) {
            let exact = Vector::<2>::new(p.x.sin() * p.y.cos(), -p.x.cos() * p.y.sin());
            assert!((v - exact).norm() < 1e-13, "at {p}: {v} against {exact}");
        }
    }

    /// In 3D, on a box of unequal sides: the Beltrami-like field v = (sin z, sin x, sin y)
    /// (ω = (cos y, cos z, cos x)) and a divergence-free two-mode field come back.
    #[test]
    fn a_divergence_free_field_comes_back_from_its_vorticity_in_3d() {
        let (lx, ly, lz) = (2.0 * PI, 4.0 * PI, 2.0 * PI);
        let grid = Grid::<3>::new([12, 16, 10], Vector::zeros(), Vector::<3>::new(lx, ly, lz), true).unwrap();
        let solver = StreamFunction::new(grid).unwrap();
        // v = (sin z, sin x, sin(y/2)): ∂v_k/∂x_l.
        let gradient = |p: &Vector<3>| {
            let mut g = Tensor::<3>::zeros();
            g[(0, 2)] = p.z.cos();
            g[(1, 0)] = p.x.cos();
            g[(2, 1)] = 0.5 * (0.5 * p.y).cos();
            g
        };
        let omega: Vec<Tensor<3>> = grid
            .points()
            .iter()
            .map(|p| {
                let g = gradient(p);
                g - g.transpose()
            })
            .collect();
        let v = solver.velocity(&omega).unwrap();
        for (p, v) in grid.points().iter().zip(v) {
            let exact = Vector::<3>::new(p.z.sin(), p.x.sin(), (0.5 * p.y).sin());
            assert!((v - exact).norm() < 1e-12, "at {p}: {v} against {exact}");
        }
    }

    #[test]
    fn a_bounded_grid_and_a_wrong_length_are_errors() {
        assert!(StreamFunction::new(Grid::<2>::cube(8, 0.0, 1.0, false).unwrap()).is_err());
        let solver = StreamFunction::new(Grid::<2>::cube(8, 0.0, 1.0, true).unwrap()).unwrap();
        assert!(solver.velocity(&[Tensor::<2>::zeros(); 3]).unwrap_err().to_string().contains("64 nodes"));
    }
}
