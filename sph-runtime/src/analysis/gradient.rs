//! The velocity gradient of a particle set from its snapshot, for diagnostics that the run's
//! equations do not compute (the vorticity and enstrophy of a case): the Bonet–Lok corrected
//! SPH gradient (survey eqs. 2.110-2.111),
//!
//! ∇v_i = Σ_j 𝒱_j (v_j − v_i) ⊗ L_i ∇_i W_ij, L_i = (Σ_j 𝒱_j ∇_i W_ij ⊗ x_ji)⁻¹, 𝒱 = m/ρ,
//!
//! exact for linear fields also where the support is cut. Other sets (walls, bodies) may be
//! sources with their own velocity: the prescribed one of a no-slip wall.

use rayon::prelude::*;

use crate::error::Result;
use crate::kernel::Kernel;
use crate::nnps::{Domain, NeighbourSearch};
use crate::particles::{Particles, names};
use crate::types::{Tensor, Vector};

/// G_kl = ∂v_k/∂x_l at every particle of `particles`' set `of`, with every set as a source.
/// A particle whose correction matrix is singular (too few neighbours) gets the plain SPH
/// gradient. Parallel over the particles, each summing its own neighbours in the lists'
/// order (the same result on any number of threads), in two passes over them (the
/// correction, then the gradient) that store nothing per pair, so a 64³ set needs no more
/// than its lists.
pub fn velocity_gradient<const D: usize, K: Kernel<D>>(
    kernel: &K,
    domain: &Domain<D>,
    particles: &Particles<D>,
    of: &str,
) -> Result<Vec<Tensor<D>>> {
    let dst = particles.index(of)?;
    let mut search = NeighbourSearch::new(domain.clone(), kernel.radius_scale())?;
    search.rebuild_in_place(particles)?;
    let set = &particles.sets()[dst];
    let (x, v, h) = (set.vector(names::POSITION)?, set.vector(names::VELOCITY)?, set.scalar(names::SMOOTHING_LENGTH)?);
    let mut sources = Vec::new();
    for (src, source) in particles.sets().iter().enumerate() {
        let list = search.neighbour_list(particles, dst, src);
        let (xs, vs, hs) =
            (source.vector(names::POSITION)?, source.vector(names::VELOCITY)?, source.scalar(names::SMOOTHING_LENGTH)?);
        let (m, rho) = (source.scalar(names::MASS)?, source.scalar(names::DENSITY)?);
        sources.push((list, xs, vs, hs, m, rho));
    }
    // Every pair of the particle i, in the lists' order: the source's index, j, x_ij, ∇W
    // and 𝒱_j.
    let pairs = |i: usize, visit: &mut dyn FnMut(usize, usize, Vector<D>, Vector<D>, f64)| {
        for (s, (list, xs, _, hs, m, rho)) in sources.iter().enumerate() {
            for &j in list.neighbours(i) {
                let j = j as usize;
                let xij = domain.min_image(x[i] - xs[j]);
                let dw = kernel.gradient(&xij, xij.norm(), 0.5 * (h[i] + hs[j]));
                visit(s, j, xij, dw, m[j] / rho[j]);
            }
        }
    };
    Ok((0..set.len())
        .into_par_iter()
        .map(|i| {
            let mut moment = Tensor::<D>::zeros();
            pairs(i, &mut |_, _, xij, dw, volume| moment -= dw * xij.transpose() * volume);
            let correction =
                moment.try_inverse().filter(|l| l.norm() * moment.norm() < 1e10).unwrap_or_else(Tensor::identity);
            let mut gradient = Tensor::<D>::zeros();
            pairs(i, &mut |s, j, _, dw, volume| {
                gradient += (sources[s].2[j] - v[i]) * (correction * dw).transpose() * volume;
            });
            gradient
        })
        .collect())
}

/// |ω|² of a gradient, ½ ‖G − Gᵀ‖² (in 2D ω_z², in 3D |∇×v|²).
pub fn vorticity_squared<const D: usize>(gradient: &Tensor<D>) -> f64 {
    0.5 * (gradient - gradient.transpose()).norm_squared()
}

/// ω_z = ∂v_y/∂x − ∂v_x/∂y of a gradient (2D, or the z component in 3D).
pub fn vorticity_z<const D: usize>(gradient: &Tensor<D>) -> f64 {
    if D < 2 { 0.0 } else { gradient[(1, 0)] - gradient[(0, 1)] }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::QuinticSpline;
    use crate::particles::ParticleSet;
    use crate::types::Vector;

    #[test]
    fn a_linear_field_is_differentiated_exactly_up_to_the_edges() {
        // u = 2y, v = x on a bounded lattice: ∇v = [[0, 2], [1, 0]] everywhere, the corners
        // included, thanks to the correction; ω = 1 − 2 = −1.
        let n = 12;
        let dx = 1.0 / n as f64;
        let x: Vec<Vector<2>> =
            (0..n * n).map(|k| Vector::<2>::new(((k % n) as f64 + 0.5) * dx, ((k / n) as f64 + 0.5) * dx)).collect();
        let mut set = ParticleSet::new("fluid", n * n);
        set.set_vector("v", x.iter().map(|p| Vector::<2>::new(2.0 * p.y, p.x)).collect()).unwrap();
        set.set_vector("x", x).unwrap();
        set.set_scalar("h", vec![dx; n * n]).unwrap().set_scalar("m", vec![dx * dx; n * n]).unwrap();
        set.set_scalar("rho", vec![1.0; n * n]).unwrap();
        let mut particles = Particles::new();
        particles.add(set).unwrap();
        let domain = Domain::new(Vector::repeat(-0.5), Vector::repeat(1.5), [false; 2]).unwrap();
        let gradients = velocity_gradient(&QuinticSpline, &domain, &particles, "fluid").unwrap();
        for g in &gradients {
            let exact = Tensor::<2>::new(0.0, 2.0, 1.0, 0.0);
            assert!((g - exact).norm() < 1e-10, "{g}");
            assert!((vorticity_z(g) + 1.0).abs() < 1e-10);
            assert!((vorticity_squared(g) - 1.0).abs() < 1e-10);
        }
    }
}
