use sph_runtime::prelude::*;

use sph_runtime::terms::{harmonic_mean, morris_factor, volume_factor};

/// The EDAC pressure evolution, survey eq. (2.94) (Ramachandran & Puri 2019,
/// doi:10.1016/j.compfluid.2018.11.023, after Clausen 2013): pressure is advanced by
///
/// dp/dt = −ρ c² ∇·v + ν_edac ∇²p,
///
/// discretised as PySPH's `EDACEquation`:
///
/// dp_i/dt = Σ_j ρ_i c² (m_j/ρ_j) v_ij · ∇_i W_ij
///         + Σ_j (𝒱_i² + 𝒱_j²)/m_i · η_ij (x_ij · ∇_i W_ij)/(|x_ij|² + 0.01 h_ij²) (p_i − p_j),
///
/// with the volumes 𝒱 = 1/V from the number density `V` ([`SummationDensity`]) and the
/// harmonic mean η_ij = 2 ν_edac ρ_i ρ_j/(ρ_i + ρ_j). For uniform ρ and 𝒱 the damping term
/// is ν_edac times Morris' Laplacian 2 Σ_j 𝒱_j (p_i − p_j) x_ij·∇W/|x_ij|².
///
/// The damping viscosity is ν_edac = α h c / 8 with α = 0.5 (Ramachandran & Puri 2019;
/// PySPH's `EDACScheme` default `edac_alpha`), which [`EdacPressureEvolution::new`] sets;
/// PySPH uses the physical ν instead when α = 0.
///
/// [`SummationDensity`]: crate::basic::SummationDensity
///
/// Writes `ap` (zeroed in `initialize`); reads `m`, `rho`, `p`, `V` at both particles and
/// the pair's `xij`, `vij`, `r2ij`, `hij`, `dwij`.
#[derive(Debug, Clone, Copy)]
pub struct EdacPressureEvolution {
    /// The (artificial) sound speed c.
    pub c0: f64,
    /// The damping viscosity ν_edac of the pressure.
    pub nu: f64,
}

impl EdacPressureEvolution {
    /// The equation with ν_edac = α h c / 8, α = 0.5, for smoothing length `h`.
    pub fn new(c0: f64, h: f64) -> Self {
        Self::with_alpha(c0, h, 0.5)
    }

    /// The equation with ν_edac = `alpha` h c / 8.
    pub fn with_alpha(c0: f64, h: f64, alpha: f64) -> Self {
        EdacPressureEvolution { c0, nu: alpha * h * c0 / 8.0 }
    }
}

#[equation]
impl EdacPressureEvolution {
    fn initialize(&self, d_ap: &mut f64) {
        *d_ap = 0.0;
    }

    #[allow(non_snake_case)] // `V` is PySPH's name for the number density
    fn interact(
        &self,
        d_ap: &mut f64,
        d_m: f64,
        d_rho: f64,
        d_p: f64,
        d_V: f64,
        s_m: f64,
        s_rho: f64,
        s_p: f64,
        s_V: f64,
        xij: Vector<D>,
        vij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        let compression = d_rho * self.c0 * self.c0 * s_m / s_rho * vij.dot(&dwij);
        let eta = self.nu * harmonic_mean(d_rho, s_rho);
        let damping = volume_factor(d_V, s_V, d_m) * eta * morris_factor(&xij, &dwij, r2ij, hij) * (d_p - s_p);
        *d_ap += compression + damping;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::SummationDensity;
    use crate::testing::*;
    use sph_runtime::kernel::{CubicSpline, QuinticSpline};

    #[test]
    fn two_particles_in_1d_by_hand() {
        // Cubic spline in 1D, h = 1, particles at 0 and 1: ∇_0 W_01 = W'(1) · (x_01/r)
        // = (−1/2)(−1) = 1/2, x_01 · ∇W = −1/2, |x|² = 1. m = 1, ρ = 1, V = 2 (𝒱 = 1/2),
        // c = 10, ν = 0.1, v = (1, 0), p = (3, 1).
        //   compression: ρ c² (m/ρ) v_01 ∇W = 100 · 1 · 1/2 = 50,
        //   damping: (1/4 + 1/4)/1 · η (−1/2)/(1.01) · (3 − 1), η = 2 · 0.1 · 1/2 = 0.1,
        //            = −0.1/(2 · 1.01) · 2 · 1/2 = −0.05/1.01,
        //   ap_0 = 50 − 0.05/1.01; for particle 1, v_10 ∇_1 W_10 is the same (both flip)
        //   and p_1 − p_0 flips: ap_1 = 50 + 0.05/1.01.
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let extra = [("ap", PropertyKind::Scalar), ("p", PropertyKind::Scalar), ("V", PropertyKind::Scalar)];
        let mut sys = system(fluid(x, 1.0, 1.0, 1.0, &extra), open(), 2.0);
        set_vector(&mut sys, "v", &[Vector::repeat(1.0), Vector::zeros()]);
        set_scalar(&mut sys, "p", &[3.0, 1.0]);
        set_scalar(&mut sys, "V", &[2.0, 2.0]);
        run(&mut sys, CubicSpline, (EdacPressureEvolution { c0: 10.0, nu: 0.1 },));
        let ap = scalar(&sys, "ap");
        assert_close(ap[0], 50.0 - 0.05 / 1.01, 1e-14);
        assert_close(ap[1], 50.0 + 0.05 / 1.01, 1e-14);
        // ν_edac = α h c / 8.
        assert_eq!(EdacPressureEvolution::new(8.0, 0.5).nu, 0.25);
    }

    #[test]
    fn a_uniform_field_has_no_pressure_rate() {
        // Uniform velocity and pressure on a jittered periodic lattice (so ρ and V vary):
        // v_ij = 0 and p_i − p_j = 0 in every pair, so the rate is exactly zero.
        let n = 12;
        let dx = 1.0 / n as f64;
        let extra = [("ap", PropertyKind::Scalar), ("p", PropertyKind::Scalar), ("V", PropertyKind::Scalar)];
        let mut sys = system(fluid(square_lattice(n, 0.5), 1.2 * dx, dx * dx, 1.0, &extra), periodic(), 3.0);
        set_vector(&mut sys, "v", &vec![Vector::<2>::new(0.3, -0.7); n * n]);
        set_scalar(&mut sys, "p", &vec![12.5; n * n]);
        run(&mut sys, QuinticSpline, (SummationDensity,));
        run(&mut sys, QuinticSpline, (EdacPressureEvolution::new(10.0, 1.2 * dx),));
        assert!(scalar(&sys, "ap").iter().all(|&ap| ap == 0.0));
    }
}
