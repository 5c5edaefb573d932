use sph_runtime::prelude::*;

use sph_runtime::terms::{density_weighted_mean, volume_factor};

/// The transport-velocity pressure gradient, survey eq. (2.18) (Adami, Hu & Adams 2013,
/// doi:10.1016/j.jcp.2013.01.043, eqs. 7, 8 and 13 as PySPH's
/// `transport_velocity.MomentumEquationPressureGradient` numbers them):
///
/// dv_i/dt = −(1/m_i) Σ_j (𝒱_i² + 𝒱_j²) p̃_ij ∇_i W_ij,
/// p̃_ij = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j),
///
/// the density-weighted inter-particle pressure, with the denominator ρ_i + ρ_j of the
/// ERRATA (some copies of the survey print ρ_i + ρ_i), and the background-pressure
/// acceleration that the transport velocity v̂ adds,
///
/// dv̂_i/dt − dv_i/dt = −(p_b/m_i) Σ_j (𝒱_i² + 𝒱_j²) ∇_i W_ij,
///
/// with 𝒱 = 1/V from the number density `V` ([`SummationDensity`]). Both sums are
/// antisymmetric in i and j, so the term conserves linear momentum exactly. p_b is the
/// background pressure: Adami et al. take it of the order of the reference pressure ρ0 c0²,
/// PySPH's examples p_b = ρ0 c0². PySPH 1.0b2, the version the comparisons run, uses it in
/// this term as here; its source at commit 023f3b5 sets `self.pb = 0.0` in the constructor
/// whatever `pb` is passed, which turns the `acchat` term off.
///
/// [`SummationDensity`]: crate::basic::SummationDensity
///
/// Writes `acc` and `acchat` (both zeroed in `initialize`, so it comes first among the
/// equations adding to them); reads `m`, `rho`, `p`, `V` at the destination, `rho`, `p`, `V`
/// at the sources, and `dwij`.
#[derive(Debug, Clone, Copy)]
pub struct TvfPressureGradient {
    /// The background pressure p_b of the transport velocity.
    pub pb: f64,
}

#[equation]
impl TvfPressureGradient {
    fn initialize(&self, d_acc: &mut Vector<D>, d_acchat: &mut Vector<D>) {
        *d_acc = Vector::zeros();
        *d_acchat = Vector::zeros();
    }

    #[allow(non_snake_case)] // `V` is PySPH's name for the number density
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_acchat: &mut Vector<D>,
        d_m: f64,
        d_rho: f64,
        d_p: f64,
        d_V: f64,
        s_rho: f64,
        s_p: f64,
        s_V: f64,
        dwij: Vector<D>,
    ) {
        let pij = density_weighted_mean(d_rho, s_rho, d_p, s_p);
        let volumes = volume_factor(d_V, s_V, d_m);
        *d_acc -= dwij * (volumes * pij);
        *d_acchat -= dwij * (volumes * self.pb);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::CubicSpline;

    #[test]
    fn two_particles_in_1d_by_hand() {
        // Cubic spline in 1D, h = 1, particles at 0 and 1: ∇_0 W_01 = 1/2, ∇_1 W_10 = −1/2.
        // m = 2, V = 1 and 2 (𝒱_0² + 𝒱_1² = 1 + 1/4 = 5/4), ρ = 1 and 3, p = 4 and 8,
        // p_b = 10:
        //   p̃ = (3 · 4 + 1 · 8)/4 = 5,
        //   a_0 = −(5/4)/2 · 5 · 1/2 = −25/16,   â_0 − a_0 = −(5/4)/2 · 10 · 1/2 = −25/8,
        //   a_1 = +25/16,                        â_1 − a_1 = +25/8.
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let extra = [
            ("acc", PropertyKind::Vector),
            ("acchat", PropertyKind::Vector),
            ("p", PropertyKind::Scalar),
            ("V", PropertyKind::Scalar),
        ];
        let mut sys = system(fluid(x, 1.0, 2.0, 1.0, &extra), open(), 2.0);
        set_scalar(&mut sys, "rho", &[1.0, 3.0]);
        set_scalar(&mut sys, "p", &[4.0, 8.0]);
        set_scalar(&mut sys, "V", &[1.0, 2.0]);
        run(&mut sys, CubicSpline, (TvfPressureGradient { pb: 10.0 },));
        let (acc, acchat) = (vector(&sys, "acc"), vector(&sys, "acchat"));
        assert_close(acc[0].x, -25.0 / 16.0, 1e-15);
        assert_close(acc[1].x, 25.0 / 16.0, 1e-15);
        assert_close(acchat[0].x, -25.0 / 8.0, 1e-15);
        assert_close(acchat[1].x, 25.0 / 8.0, 1e-15);
    }
}
