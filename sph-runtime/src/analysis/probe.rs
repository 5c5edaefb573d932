//! Values at chosen points (probes, centre lines), by Shepard's normalised SPH interpolation
//! over one or several particle sets:
//!
//! f(x) = Σ_j 𝒱_j f_j W(x − x_j, h_j) / Σ_j 𝒱_j W(x − x_j, h_j), 𝒱_j = m_j/ρ_j,
//!
//! exact for a constant field and, unlike the plain SPH sum, not lowered near a boundary where
//! the support is cut (a free surface, or a wall whose particles are left out). Walls carrying
//! an extrapolated field (Adami's wall pressure) can be taken as sources with the fluid: then
//! the support is full at the wall surface too. Each point sums over all particles of the
//! sets in their order, in parallel over the points: deterministic, and cheap for the few
//! hundred points a profile has.

use rayon::prelude::*;

use crate::error::Result;
use crate::kernel::Kernel;
use crate::nnps::Domain;
use crate::particles::{ParticleSet, names};
use crate::types::Vector;

/// Shepard's interpolation at `points` of the value `value(set, i)` of particle `i` of each of
/// the `sets`, with `kernel` at each particle's h; separations by the domain's minimum image.
/// `None` where no particle is in reach.
pub fn shepard<const D: usize, K: Kernel<D>>(
    kernel: &K,
    domain: &Domain<D>,
    sets: &[&ParticleSet<D>],
    points: &[Vector<D>],
    value: impl Fn(&ParticleSet<D>, usize) -> f64 + Sync,
) -> Result<Vec<Option<f64>>> {
    let mut columns = Vec::with_capacity(sets.len());
    for set in sets {
        let (x, h) = (set.vector(names::POSITION)?, set.scalar(names::SMOOTHING_LENGTH)?);
        let (m, rho) = (set.scalar(names::MASS)?, set.scalar(names::DENSITY)?);
        columns.push((*set, x, h, m, rho));
    }
    Ok(points
        .par_iter()
        .map(|point| {
            let (mut weight, mut sum) = (0.0, 0.0);
            for (set, x, h, m, rho) in &columns {
                for i in 0..x.len() {
                    let r = domain.min_image(point - x[i]).norm();
                    if r < kernel.support(h[i]) {
                        let w = m[i] / rho[i] * kernel.value(r, h[i]);
                        weight += w;
                        sum += w * value(set, i);
                    }
                }
            }
            (weight > 0.0).then(|| sum / weight)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::QuinticSpline;
    use crate::particles::PropertyKind;

    #[test]
    fn a_linear_field_at_the_centre_and_nothing_out_of_reach() {
        let n = 20;
        let dx = 1.0 / n as f64;
        let x: Vec<Vector<2>> =
            (0..n * n).map(|k| Vector::<2>::new(((k % n) as f64 + 0.5) * dx, ((k / n) as f64 + 0.5) * dx)).collect();
        let mut set = ParticleSet::new("fluid", n * n);
        set.set_scalar("p", x.iter().map(|x| 2.0 * x.x - x.y).collect()).unwrap();
        set.set_vector("x", x).unwrap();
        set.set_scalar("h", vec![dx; n * n]).unwrap().set_scalar("m", vec![dx * dx; n * n]).unwrap();
        set.add_property("rho", PropertyKind::Scalar).unwrap();
        set.scalar_mut("rho").unwrap().fill(1.0);
        let domain = Domain::new(Vector::repeat(-1.0), Vector::repeat(2.0), [false; 2]).unwrap();
        let points = [Vector::<2>::new(0.5, 0.5), Vector::<2>::new(0.31, 0.62), Vector::<2>::new(1.5, 0.5)];
        let values = shepard(&QuinticSpline, &domain, &[&set], &points, |s, i| s.scalar("p").unwrap()[i]).unwrap();
        // Shepard is exact for linear fields where the support is full and symmetric (a
        // lattice), up to the lattice's own error.
        assert!((values[0].unwrap() - 0.5).abs() < 1e-12, "{:?}", values[0]);
        assert!((values[1].unwrap() - (2.0 * 0.31 - 0.62)).abs() < 1e-3, "{:?}", values[1]);
        assert_eq!(values[2], None);
    }
}
