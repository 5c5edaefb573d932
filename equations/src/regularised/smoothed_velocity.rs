use sph_runtime::prelude::*;

/// SPH-ε's smoothed velocity, survey eq. (2.117) (Monaghan 2011, 2017):
///
/// v̂_i = v_i − ε Σ_j (m_j/M₀) v_ij W_ij, 0 ≤ ε ≤ 1,
///
/// with the scheme's kernel as the smoothing kernel K (h′ = h; Monaghan's h′/h could not be
/// verified, `../shared/formulas/models.md` §2.3) and M₀ = ρ0, the survey's constant: the
/// weights m_j/ρ0 are then fixed, so the Lagrangian Σ m(v·ṙ − ½ v·v̂ − u) gives the momentum
/// term of [`SmoothingRates`](super::SmoothingRates) exactly and Σ m(½ v·v̂ + u) is
/// conserved without dissipation. (GIZMO's m_j/ρ̄_ij is for a density that is a function of
/// the positions; with an integrated density it would add a non-conservative term of order
/// ε Ma².) Σ_j (m_j/ρ0) W_ij ≈ 1, so v̂ ≈ (1 − ε) v + ε⟨v⟩: a short-scale mode is scaled by
/// about 1 − ε, a long one hardly at all. It is XSPH ([`XSPHCorrection`]) with M₀ for ρ̄_ij.
///
/// Writes the smoothing velocity `vsmooth` = v̂ − v (zeroed in `initialize`), which the
/// integrator adds to v in the position update: a zero ε then moves the particles bit for
/// bit as without the model, and a predictor that reuses the last evaluation's rates (PEC)
/// reuses only this correction, with the current v. Reads `m` at the sources and the pair's
/// `vij` and `wij`.
///
/// [`XSPHCorrection`]: crate::basic::XSPHCorrection
#[derive(Debug, Clone, Copy)]
pub struct SmoothedVelocity {
    /// The smoothing ε.
    pub epsilon: f64,
    /// M₀ = ρ0.
    pub rho0: f64,
}

#[equation]
impl SmoothedVelocity {
    fn initialize(&self, d_vsmooth: &mut Vector<D>) {
        *d_vsmooth = Vector::zeros();
    }

    fn interact(&self, d_vsmooth: &mut Vector<D>, s_m: f64, vij: Vector<D>, wij: f64) {
        *d_vsmooth -= vij * (self.epsilon * s_m / self.rho0 * wij);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::QuinticSpline;
    use std::f64::consts::PI;

    /// ∫ W(|r|) cos(k x) d²r by the midpoint rule on a fine grid over the support: the
    /// kernel's Fourier transform at (k, 0).
    fn kernel_transform(kernel: QuinticSpline, h: f64, k: f64) -> f64 {
        let (reach, n) = (Kernel::<2>::support(&kernel, h), 800);
        let step = 2.0 * reach / n as f64;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let (x, y) = (-reach + (i as f64 + 0.5) * step, -reach + (j as f64 + 0.5) * step);
                sum += Kernel::<2>::value(&kernel, (x * x + y * y).sqrt(), h) * (k * x).cos();
            }
        }
        sum * step * step
    }

    #[test]
    fn a_fourier_mode_is_scaled_by_one_minus_epsilon_times_one_minus_the_kernel_transform() {
        // v = (sin kx, 0) on a periodic 32² lattice, m/ρ0 = Δx²: v̂ = (1 − ε (Ŵ(0) − Ŵ(k))) v,
        // with Ŵ the lattice's sum (to round-off; Ŵ(0) = Σ_j (m_j/ρ0) W_ij ≈ 1), which for a resolved mode (8 cells per
        // wavelength) is the kernel's transform to the lattice's aliasing (measured 5e-5,
        // the quintic at h = 1.3 Δx). The shortest mode (2 cells) keeps about 1 − ε.
        let (n, epsilon) = (32, 0.8);
        let dx = 1.0 / n as f64;
        let h = 1.3 * dx;
        for cells in [8.0, 2.0] {
            let k = 2.0 * PI / (cells * dx);
            let x = square_lattice(n, 0.0);
            let v: Vec<Vector<2>> = x.iter().map(|x| Vector::<2>::new((k * x.x).sin(), 0.0)).collect();
            let mut sys = system(fluid(x, h, dx * dx, 1.0, &[("vsmooth", PropertyKind::Vector)]), periodic(), 3.0);
            set_vector(&mut sys, "v", &v);
            run(&mut sys, QuinticSpline, (SmoothedVelocity { epsilon, rho0: 1.0 },));
            let transform = lattice_transform(QuinticSpline, dx, h, k);
            let factor = 1.0 - epsilon * (lattice_transform(QuinticSpline, dx, h, 0.0) - transform);
            let vhat: Vec<Vector<2>> = vector(&sys, "vsmooth").iter().zip(&v).map(|(s, v)| v + s).collect();
            let error = vhat.iter().zip(&v).map(|(vhat, v)| (vhat.x - factor * v.x).abs()).fold(0.0, f64::max);
            assert!(error < 1e-13, "{cells} cells: factor {factor}, largest error {error:e}");
            assert!(vhat.iter().all(|v| v.y == 0.0));
            if cells == 8.0 {
                assert_close(transform, kernel_transform(QuinticSpline, h, k), 1e-4);
                assert!(factor > 0.8, "a resolved mode keeps most of itself: {factor}");
            } else {
                // 0.214: Ŵ(0) − Ŵ(π/Δx) = 0.98 on this lattice, not 1.
                assert!((factor - (1.0 - epsilon)).abs() < 0.02, "the shortest mode keeps about 1 − ε: {factor}");
            }
        }
    }

    #[test]
    fn without_smoothing_the_correction_is_zero() {
        let x = square_lattice(8, 0.3);
        let v: Vec<Vector<2>> = (0..x.len()).map(|k| Vector::<2>::new(noise(2 * k), noise(2 * k + 1))).collect();
        let mut sys = system(fluid(x, 0.16, 1.0 / 64.0, 1.0, &[("vsmooth", PropertyKind::Vector)]), periodic(), 3.0);
        set_vector(&mut sys, "v", &v);
        run(&mut sys, QuinticSpline, (SmoothedVelocity { epsilon: 0.0, rho0: 1.0 },));
        assert!(vector(&sys, "vsmooth").iter().all(|s| *s == Vector::<2>::zeros()));
    }
}
