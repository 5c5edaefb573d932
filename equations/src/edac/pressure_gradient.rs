use sph_runtime::prelude::*;

use sph_runtime::terms::{density_weighted_mean, volume_factor};

/// The EDAC momentum pressure gradient with the transport velocity (Ramachandran & Puri
/// 2019, doi:10.1016/j.compfluid.2018.11.023; PySPH's `edac.MomentumEquationPressureGradient`):
/// the transport-velocity form (Adami, Hu & Adams 2013, doi:10.1016/j.jcp.2013.01.043,
/// survey eq. (2.18) with the ERRATA's denominator ρ_i + ρ_j) with the average pressure p̄_i
/// of Basa, Quinlan & Lastiwka (2009) subtracted,
///
/// dv_i/dt = −(1/m_i) Σ_j (𝒱_i² + 𝒱_j²) p̃_ij ∇_i W_ij,
/// p̃_ij = (ρ_j (p_i − p̄_i) + ρ_i (p_j − p̄_i))/(ρ_i + ρ_j),
///
/// and the background-pressure acceleration of the transport velocity
///
/// dv̂_i/dt − dv_i/dt = −(p_b/m_i) Σ_j (𝒱_i² + 𝒱_j²) ∇_i W_ij,
///
/// with 𝒱 = 1/V from the number density `V`. With p̄ = 0 this is
/// [`TvfPressureGradient`](crate::tvf::TvfPressureGradient). Subtracting p̄_i makes the
/// force of a uniform pressure exactly zero on any particle distribution, at the price of
/// exact momentum conservation (p̄_i differs between particles). PySPH's examples take
/// p_b = ρ0 c0² (the scheme's reference pressure); p_b = 0 turns the transport velocity off.
///
/// Writes `acc` and `acchat` (both zeroed in `initialize`, so it comes first among the
/// equations adding to them); reads `m`, `rho`, `p`, `pavg`, `V` at the destination, `rho`,
/// `p`, `V` at the sources, and `dwij`. Needs `pavg` from [`AveragePressure`](super::AveragePressure)
/// in an earlier group.
#[derive(Debug, Clone, Copy)]
pub struct EdacPressureGradient {
    /// The background pressure p_b of the transport velocity.
    pub pb: f64,
}

#[equation]
impl EdacPressureGradient {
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
        d_pavg: f64,
        d_V: f64,
        s_rho: f64,
        s_p: f64,
        s_V: f64,
        dwij: Vector<D>,
    ) {
        let pij = density_weighted_mean(d_rho, s_rho, d_p - d_pavg, s_p - d_pavg);
        let volumes = volume_factor(d_V, s_V, d_m);
        *d_acc -= dwij * (volumes * pij);
        *d_acchat -= dwij * (volumes * self.pb);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::SummationDensity;
    use crate::edac::AveragePressure;
    use crate::testing::*;
    use crate::tvf::TvfPressureGradient;
    use sph_runtime::kernel::{CubicSpline, QuinticSpline};

    fn extra() -> [(&'static str, PropertyKind); 6] {
        [
            ("acc", PropertyKind::Vector),
            ("acchat", PropertyKind::Vector),
            ("p", PropertyKind::Scalar),
            ("pavg", PropertyKind::Scalar),
            ("nnbr", PropertyKind::Scalar),
            ("V", PropertyKind::Scalar),
        ]
    }

    #[test]
    fn two_particles_in_1d_by_hand() {
        // Cubic spline in 1D, h = 1, particles at 0 and 1: ∇_0 W_01 = 1/2 (see the cubic's
        // W'(1) = −1/2), ∇_1 W_10 = −1/2. m = 1, V = 2 (𝒱² = 1/4), ρ = 1 and 3,
        // p = 4 and 8, p̄ = 6 at both (set by hand), p_b = 10.
        //   i = 0: p̃ = (3 (4 − 6) + 1 (8 − 6))/4 = −1, a = −(1/4 + 1/4) · (−1) · 1/2 = 1/4,
        //          â − a = −(1/2) · 10 · 1/2 = −2.5
        //   i = 1: p̃ = (1 (8 − 6) + 3 (4 − 6))/4 = −1, a = −(1/2)(−1)(−1/2) = −1/4,
        //          â − a = +2.5
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let mut sys = system(fluid(x, 1.0, 1.0, 1.0, &extra()), open(), 2.0);
        set_scalar(&mut sys, "rho", &[1.0, 3.0]);
        set_scalar(&mut sys, "p", &[4.0, 8.0]);
        set_scalar(&mut sys, "pavg", &[6.0, 6.0]);
        set_scalar(&mut sys, "V", &[2.0, 2.0]);
        run(&mut sys, CubicSpline, (EdacPressureGradient { pb: 10.0 },));
        let (acc, acchat) = (vector(&sys, "acc"), vector(&sys, "acchat"));
        assert_close(acc[0].x, 0.25, 1e-15);
        assert_close(acc[1].x, -0.25, 1e-15);
        assert_close(acchat[0].x, -2.5, 1e-15);
        assert_close(acchat[1].x, 2.5, 1e-15);
    }

    #[test]
    fn a_uniform_pressure_exerts_no_force_on_a_disordered_distribution() {
        // p = 100 everywhere on a jittered periodic lattice: the transport-velocity
        // gradient gives a spurious force (Σ_j (𝒱_i² + 𝒱_j²) ∇W ≠ 0 off the lattice),
        // which subtracting p̄_i = 100 removes exactly.
        let n = 12;
        let dx = 1.0 / n as f64;
        let mut sys = system(fluid(square_lattice(n, 0.5), 1.2 * dx, dx * dx, 1.0, &extra()), periodic(), 3.0);
        set_scalar(&mut sys, "p", &vec![100.0; n * n]);
        run(&mut sys, QuinticSpline, (SummationDensity, AveragePressure));
        run(&mut sys, QuinticSpline, (TvfPressureGradient { pb: 0.0 },));
        let spurious = max_norm(&vector(&sys, "acc"));
        assert!(spurious > 1.0, "TVF form: |a| up to {spurious}");
        run(&mut sys, QuinticSpline, (EdacPressureGradient { pb: 0.0 },));
        assert_eq!(max_norm(&vector(&sys, "acc")), 0.0);
    }
}
