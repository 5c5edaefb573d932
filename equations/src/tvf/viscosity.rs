use sph_runtime::prelude::*;

use sph_runtime::terms::{harmonic_mean, morris_factor, volume_factor};

/// The viscous term of the transport-velocity formulation, survey eq. (2.18) (Adami, Hu &
/// Adams 2013, doi:10.1016/j.jcp.2013.01.043, eq. 8, after Morris, Fox & Zhu 1997,
/// doi:10.1006/jcph.1997.5776; PySPH's `transport_velocity.MomentumEquationViscosity`):
///
/// dv_i/dt += (1/m_i) Σ_j (𝒱_i² + 𝒱_j²) η̃_ij (x_ij · ∇_i W_ij)/(|x_ij|² + ε) v_ij,
/// η̃_ij = 2 η_i η_j/(η_i + η_j), η = ν ρ, ε = 0.01 h_ij²,
///
/// the harmonic mean of the dynamic viscosities (Adami et al.), with 𝒱 = 1/V from the
/// number density `V`. (x_ij · ∇W)/|x_ij|² = (∂W/∂r)/r is the paper's form; ε keeps it finite
/// for coincident particles. The survey prints v_ij/|r_ij| ∇W with η outside the sum; the
/// paper's scalar (1/r) ∂W/∂r and the pairwise η̃_ij are used here. Conserves linear
/// momentum.
///
/// Adds to `acc` (it does not zero it); reads `m`, `rho`, `V` at the destination, `rho`, `V`
/// at the sources, and the pair's `xij`, `vij`, `r2ij`, `hij`, `dwij`.
#[derive(Debug, Clone, Copy)]
pub struct TvfViscosity {
    /// Kinematic viscosity ν.
    pub nu: f64,
}

#[equation]
impl TvfViscosity {
    #[allow(non_snake_case)] // `V` is PySPH's name for the number density
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_m: f64,
        d_rho: f64,
        d_V: f64,
        s_rho: f64,
        s_V: f64,
        xij: Vector<D>,
        vij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        // η̃_ij = 2η_iη_j/(η_i + η_j) = ν · 2ρ_iρ_j/(ρ_i + ρ_j) for η = νρ.
        let eta = self.nu * harmonic_mean(d_rho, s_rho);
        *d_acc += vij * (volume_factor(d_V, s_V, d_m) * eta * morris_factor(&xij, &dwij, r2ij, hij));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::SummationDensity;
    use crate::testing::*;
    use crate::tvf::{TvfArtificialStress, TvfPressureGradient};
    use sph_runtime::kernel::{CubicSpline, QuinticSpline};

    #[test]
    fn two_particles_in_1d_by_hand() {
        // Cubic spline in 1D, h = 1, particles at 0 and 1: x_01 · ∇_0 W_01 = −1/2,
        // |x|² + ε = 1.01. m = 1, V = 2 (𝒱_i² + 𝒱_j² = 1/2), ρ = 1 and 3, ν = 0.1:
        //   η = 0.1 and 0.3, η̃ = 2 · 0.03/0.4 = 0.15; v = 1 and 0 (v_01 = 1):
        //   a_0 = (1/2) · 0.15 · (−1/2)/1.01 · 1 = −0.0375/1.01,  a_1 = +0.0375/1.01.
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let extra = [("acc", PropertyKind::Vector), ("V", PropertyKind::Scalar)];
        let mut sys = system(fluid(x, 1.0, 1.0, 1.0, &extra), open(), 2.0);
        set_scalar(&mut sys, "rho", &[1.0, 3.0]);
        set_scalar(&mut sys, "V", &[2.0, 2.0]);
        set_vector(&mut sys, "v", &[Vector::repeat(1.0), Vector::zeros()]);
        run(&mut sys, CubicSpline, (TvfViscosity { nu: 0.1 },));
        let acc = vector(&sys, "acc");
        assert_close(acc[0].x, -0.0375 / 1.01, 1e-15);
        assert_close(acc[1].x, 0.0375 / 1.01, 1e-15);
    }

    /// Σ_i m_i a_i = 0 and Σ_i m_i (â_i − a_i) = 0 to round-off for the whole
    /// transport-velocity momentum equation on a jittered periodic lattice.
    #[test]
    fn the_momentum_equation_conserves_momentum() {
        let n = 14;
        let dx = 1.0 / n as f64;
        let x = square_lattice(n, 0.5);
        let len = x.len();
        let extra = [
            ("acc", PropertyKind::Vector),
            ("acchat", PropertyKind::Vector),
            ("vhat", PropertyKind::Vector),
            ("p", PropertyKind::Scalar),
            ("V", PropertyKind::Scalar),
        ];
        let mut sys = system(fluid(x.clone(), 1.2 * dx, dx * dx, 1.0, &extra), periodic(), 3.0);
        let tau = 2.0 * std::f64::consts::PI;
        let v: Vec<Vector<2>> = x.iter().map(|p| Vector::<2>::new((tau * p.y).sin(), (tau * p.x).cos())).collect();
        let vhat: Vec<Vector<2>> =
            v.iter().enumerate().map(|(i, v)| v + Vector::<2>::new(noise(3 * i), noise(3 * i + 1)) * 0.1).collect();
        set_vector(&mut sys, "v", &v);
        set_vector(&mut sys, "vhat", &vhat);
        set_scalar(&mut sys, "p", &(0..len).map(|i| 100.0 * (1.0 + noise(7 * i))).collect::<Vec<_>>());
        run(&mut sys, QuinticSpline, (SummationDensity,));
        run(
            &mut sys,
            QuinticSpline,
            (TvfPressureGradient { pb: 100.0 }, TvfArtificialStress, TvfViscosity { nu: 0.01 }),
        );
        let m = scalar(&sys, "m");
        for name in ["acc", "acchat"] {
            let a = vector(&sys, name);
            let total: Vector<2> = a.iter().zip(&m).map(|(a, m)| a * *m).sum();
            let scale: f64 = a.iter().zip(&m).map(|(a, m)| a.norm() * m).sum();
            assert!(scale > 1.0, "{name}: Σ m |a| = {scale}");
            assert!(total.norm() < 1e-14 * scale, "{name}: Σ m a = {total} for Σ m |a| = {scale}");
        }
    }
}
