use sph_runtime::prelude::*;

/// How full a particle's kernel support is, for the free surface of δ⁺-SPH's shifting (Sun,
/// Colagrossi, Marrone & Zhang 2017, doi:10.1016/j.cma.2016.10.028, after Marrone et al.
/// 2010, doi:10.1016/j.jcp.2010.01.019):
///
/// λ_i = the least eigenvalue of Σ_j 𝒱_j x_ji ⊗ ∇_i W_ij (its symmetric part), 𝒱_j = m_j/ρ_j,
///
/// 1 inside the fluid, about ½ on a flat free surface, near 0 for a particle on its own; and
/// the kernel-sum gradient ∇C_i = Σ_j 𝒱_j ∇_i W_ij, which points from the free surface into
/// the fluid: −∇C/|∇C| is the outward normal. Walls as sources complete the support, so a
/// particle against a wall is not taken for a surface one.
///
/// Writes `lambda`, `gradc` and the matrix it sums, `lsurface`; reads `m`, `rho` at the
/// sources and the pair's `xij`, `dwij`.
#[derive(Debug, Clone, Copy, Default)]
pub struct FreeSurfaceIndicator;

#[equation]
impl FreeSurfaceIndicator {
    fn initialize(&self, d_lsurface: &mut Tensor<D>, d_gradc: &mut Vector<D>) {
        *d_lsurface = Tensor::zeros();
        *d_gradc = Vector::zeros();
    }

    fn interact(
        &self,
        d_lsurface: &mut Tensor<D>,
        d_gradc: &mut Vector<D>,
        s_m: f64,
        s_rho: f64,
        xij: Vector<D>,
        dwij: Vector<D>,
    ) {
        let volume = s_m / s_rho;
        // x_ji ⊗ ∇W with x_ji = −x_ij.
        *d_lsurface -= xij * dwij.transpose() * volume;
        *d_gradc += dwij * volume;
    }

    fn post_loop(&self, d_lsurface: Tensor<D>, d_lambda: &mut f64) {
        *d_lambda = least_eigenvalue(&d_lsurface);
    }
}

/// The least eigenvalue of the symmetric part of `m`, with 1 for the axes beyond D (so that
/// in 2D it is the least of the plane's two, or 1).
fn least_eigenvalue<const D: usize>(m: &Tensor<D>) -> f64 {
    let mut full = Tensor::<3>::identity();
    for a in 0..D {
        for b in 0..D {
            full[(a, b)] = 0.5 * (m[(a, b)] + m[(b, a)]);
        }
    }
    full.symmetric_eigenvalues().min()
}

/// δ⁺-SPH's shifting at a free surface (Sun et al. 2017, §2.3): none for a particle on the
/// surface (λ < `surface`), only its part along the surface near it (λ ≤ `inside`), where
/// the shift down the concentration gradient would otherwise push particles out through the
/// surface, and all of it inside:
///
/// δr_i ← 0 for λ_i < 0.4, (I − n ⊗ n) δr_i for 0.4 ≤ λ_i ≤ 0.75, δr_i above, n = −∇C/|∇C|,
///
/// with the thresholds of a public δ⁺ implementation (PySPH-based, Sun et al.'s eq. 31). Sun
/// et al. take n from the renormalised gradient of λ; the kernel-sum gradient ∇C of
/// [`FreeSurfaceIndicator`] gives the same direction at a surface and needs no second sweep
/// (the normal of Lind et al. 2012's free-surface shifting).
///
/// Run after the shifting's group. Reads `lambda`, `gradc`; writes `shift`.
#[derive(Debug, Clone, Copy)]
pub struct FreeSurfaceShifting {
    /// Below this λ a particle is on the surface: no shift.
    pub surface: f64,
    /// Up to this λ a particle is near the surface: the shift along it only.
    pub inside: f64,
}

impl Default for FreeSurfaceShifting {
    fn default() -> Self {
        FreeSurfaceShifting { surface: 0.4, inside: 0.75 }
    }
}

#[equation]
impl FreeSurfaceShifting {
    fn post_loop(&self, d_shift: &mut Vector<D>, d_lambda: f64, d_gradc: Vector<D>) {
        if d_lambda < self.surface {
            *d_shift = Vector::zeros();
        } else if d_lambda <= self.inside {
            let norm = d_gradc.norm();
            if norm > 0.0 {
                let n = d_gradc / norm;
                *d_shift -= n * n.dot(d_shift);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::QuinticSpline;

    #[test]
    fn the_surface_of_a_block_is_found_and_its_shift_kept_along_it() {
        // A 20 × 20 block of fluid in open space: λ ≈ 1 inside, about ½ on the edges, and
        // ∇C pointing inwards there.
        let n = 20;
        let dx = 1.0 / n as f64;
        let extra = [
            ("lsurface", PropertyKind::Tensor),
            ("gradc", PropertyKind::Vector),
            ("lambda", PropertyKind::Scalar),
            ("shift", PropertyKind::Vector),
        ];
        let x = square_lattice(n, 0.0);
        let mut sys = system(fluid(x.clone(), dx, dx * dx, 1.0, &extra), open(), 3.0);
        run(&mut sys, QuinticSpline, (FreeSurfaceIndicator,));
        let (lambda, gradc) = (scalar(&sys, "lambda"), vector(&sys, "gradc"));
        let centre = n / 2 * n + n / 2;
        assert!((lambda[centre] - 1.0).abs() < 1e-2, "inside: {}", lambda[centre]);
        let top = (n - 1) * n + n / 2;
        assert!(lambda[top] < 0.75 && lambda[top] > 0.3, "top edge: {}", lambda[top]);
        assert!(gradc[top].y < 0.0 && gradc[top].x.abs() < 1e-9 * gradc[top].y.abs(), "{}", gradc[top]);
        // A shift out of the top edge and along it: only the part along it is kept; inside
        // nothing changes.
        set_vector(&mut sys, "shift", &vec![Vector::<2>::new(0.3, 1.0); n * n]);
        Group::new("filter", FLUID, &[], QuinticSpline, (FreeSurfaceShifting::default(),))
            .boxed()
            .run(&mut sys, 0.0, 0.0)
            .unwrap();
        let shift = vector(&sys, "shift");
        assert!(shift[top].y.abs() < 1e-12 && (shift[top].x - 0.3).abs() < 1e-12, "{}", shift[top]);
        assert_eq!(shift[centre], Vector::<2>::new(0.3, 1.0));
        let corner = n * n - 1;
        assert!(lambda[corner] < 0.4, "corner: {}", lambda[corner]);
        assert_eq!(shift[corner], Vector::<2>::zeros());
    }
}
