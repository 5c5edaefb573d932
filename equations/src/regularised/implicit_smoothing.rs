use sph_runtime::prelude::*;

/// SPH-α's smoothed velocity, the SPH inverse of the Helmholtz operator v = v̂ − α²∇²v̂
/// (Monaghan 2002, doi:10.1046/j.1365-8711.2002.05678.x; survey §2.5 before (2.112);
/// `../shared/formulas/models.md` §3.2):
///
/// v̂_i = v_i + ε Σ_j (m_j/M₀)(v̂_j − v̂_i) W_ij,
///
/// with M₀ = ρ0 and the scheme's kernel as K, as [`SmoothedVelocity`](super::SmoothedVelocity)
/// (whose explicit v̂ is this one's first iterate). It maps to the continuum α model with
/// α² = ε⟨|y|²⟩_W/(2d), ⟨|y|²⟩_W = ∫|y|²W(y) dy.
///
/// Solved by Jacobi iteration in an iterated group, each iterate from the last:
/// v̂_i ← (v_i + ε Σ_j c_ij v̂_j)/(1 + ε Σ_j c_ij), c_ij = (m_j/ρ0) W_ij ≥ 0 (the self pair on
/// both sides, where it cancels). Every kernel here is non-negative, so the iteration's
/// row sums are εΣc/(1 + εΣc) < 1: it contracts, by about ε/(1 + ε) per iterate (0.44 at
/// ε = 0.8), from any start. It starts from the last evaluation's v̂ and stops when no
/// particle's v̂ moves by more than `tolerance`.
///
/// Stores the smoothing velocity `vsmooth` = v̂ − v (what the integrator adds to v in the
/// position update, zero when ε = 0); accumulates `alpha_sum` = Σ_j c_ij v̂_j and
/// `alpha_weight` = Σ_j c_ij; `alpha_change` is each particle's last |Δv̂|. Reads `v` and
/// `vsmooth` at the sources, `m` at the sources and the pair's `wij`.
#[derive(Debug, Clone, Copy)]
pub struct ImplicitSmoothing {
    /// The smoothing ε.
    pub epsilon: f64,
    /// M₀ = ρ0.
    pub rho0: f64,
    /// The largest change of v̂ in an iterate at which the iteration stops.
    pub tolerance: f64,
}

#[equation]
impl ImplicitSmoothing {
    fn initialize(&self, d_alpha_sum: &mut Vector<D>, d_alpha_weight: &mut f64) {
        *d_alpha_sum = Vector::zeros();
        *d_alpha_weight = 0.0;
    }

    fn interact(
        &self,
        d_alpha_sum: &mut Vector<D>,
        d_alpha_weight: &mut f64,
        s_v: Vector<D>,
        s_vsmooth: Vector<D>,
        s_m: f64,
        wij: f64,
    ) {
        let weight = s_m / self.rho0 * wij;
        *d_alpha_sum += (s_v + s_vsmooth) * weight;
        *d_alpha_weight += weight;
    }

    fn post_loop(
        &self,
        d_v: Vector<D>,
        d_alpha_sum: Vector<D>,
        d_alpha_weight: f64,
        d_vsmooth: &mut Vector<D>,
        d_alpha_change: &mut f64,
    ) {
        let vhat = (d_v + d_alpha_sum * self.epsilon) / (1.0 + self.epsilon * d_alpha_weight);
        let smoothing = vhat - d_v;
        *d_alpha_change = (smoothing - *d_vsmooth).norm();
        *d_vsmooth = smoothing;
    }

    fn converged(&self, d_alpha_change: &[f64]) -> bool {
        d_alpha_change.iter().all(|&change| change <= self.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::QuinticSpline;
    use std::f64::consts::PI;

    /// The kernel's second moment ⟨|y|²⟩ = Σ_n Δx² |r_n|² W(|r_n|) on the lattice.
    fn second_moment(dx: f64, h: f64) -> f64 {
        let mut sum = 0.0;
        for i in -5..=5 {
            for j in -5..=5 {
                let r2 = ((i * i + j * j) as f64) * dx * dx;
                sum += dx * dx * r2 * Kernel::<2>::value(&QuinticSpline, r2.sqrt(), h);
            }
        }
        sum
    }

    #[test]
    fn it_inverts_the_helmholtz_operator_on_a_fourier_mode() {
        // v = (sin kx, 0) on a periodic 32² lattice: the converged v̂ is v/(1 + ε(Ŵ(0) − Ŵ(k)))
        // to the tolerance, and for resolved modes that is the continuum α model's
        // v/(1 + α²k²), α² = ε⟨|y|²⟩/(2d), to the discretisation error of the Helmholtz
        // operator (the k⁴ term of Ŵ), which falls as k⁴: 1.9 % at 8 cells per wavelength,
        // 13.5× less at 16 (k⁴'s 16 less the growth of the denominator 1 + α²k²).
        let (n, epsilon) = (32, 0.8);
        let dx = 1.0 / n as f64;
        let h = 1.3 * dx;
        let smoothing = ImplicitSmoothing { epsilon, rho0: 1.0, tolerance: 1e-13 };
        let mut deviations = Vec::new();
        for cells in [16.0, 8.0, 2.0] {
            let k = 2.0 * PI / (cells * dx);
            let x = square_lattice(n, 0.0);
            let v: Vec<Vector<2>> = x.iter().map(|x| Vector::<2>::new((k * x.x).sin(), 0.0)).collect();
            let extra = [
                ("vsmooth", PropertyKind::Vector),
                ("alpha_sum", PropertyKind::Vector),
                ("alpha_weight", PropertyKind::Scalar),
                ("alpha_change", PropertyKind::Scalar),
            ];
            let mut sys = system(fluid(x, h, dx * dx, 1.0, &extra), periodic(), 3.0);
            set_vector(&mut sys, "v", &v);
            let group = Group::new("smoothing", FLUID, &[FLUID], QuinticSpline, (smoothing,)).iterate(1, 100);
            group.boxed().run(&mut sys, 0.0, 0.0).unwrap();
            assert!(scalar(&sys, "alpha_change").iter().all(|&c| c <= 1e-13), "{cells} cells: not converged");
            let factor = 1.0
                / (1.0
                    + epsilon
                        * (lattice_transform(QuinticSpline, dx, h, 0.0) - lattice_transform(QuinticSpline, dx, h, k)));
            let vhat: Vec<Vector<2>> = vector(&sys, "vsmooth").iter().zip(&v).map(|(s, v)| v + s).collect();
            let error = vhat.iter().zip(&v).map(|(vhat, v)| (vhat.x - factor * v.x).abs()).fold(0.0, f64::max);
            assert!(error < 1e-12, "{cells} cells: factor {factor}, largest error {error:e}");
            if cells == 2.0 {
                assert!(factor < 0.6, "the shortest mode is damped most: {factor}");
            } else {
                let alpha2 = epsilon * second_moment(dx, h) / 4.0;
                deviations.push(factor * (1.0 + alpha2 * k * k) - 1.0);
            }
        }
        let ratio = deviations[1] / deviations[0];
        assert!(deviations[1].abs() < 0.02 && (10.0..17.0).contains(&ratio), "deviations {deviations:?}");
    }
}
