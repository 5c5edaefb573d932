use sph_runtime::prelude::*;

use sph_runtime::terms::volume_factor;

/// The artificial stress of the transport-velocity formulation (Adami, Hu & Adams 2013,
/// doi:10.1016/j.jcp.2013.01.043, eq. 8; survey §2.1.3; PySPH's
/// `MomentumEquationArtificialStress`):
///
/// dv_i/dt += (1/m_i) Σ_j (𝒱_i² + 𝒱_j²) ½ (A_i + A_j) · ∇_i W_ij,
/// A = ρ v ⊗ (v̂ − v), i.e. A_kl = ρ v_k (v̂_l − v_l),
///
/// the momentum flux of advecting with v̂ instead of v. (A · ∇W)_k = Σ_l A_kl ∂_l W. The
/// term is in any dimension D (PySPH's class is 2D only: its z component is a FIXME).
/// It conserves linear momentum (½(A_i + A_j) is symmetric in i and j).
///
/// Adds to `acc` (it does not zero it); reads `m`, `rho`, `v`, `vhat`, `V` at the destination,
/// `rho`, `v`, `vhat`, `V` at the sources, and `dwij`.
#[derive(Debug, Clone, Copy, Default)]
pub struct TvfArtificialStress;

#[equation]
impl TvfArtificialStress {
    #[allow(non_snake_case)] // `V` is PySPH's name for the number density
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_m: f64,
        d_rho: f64,
        d_v: Vector<D>,
        d_vhat: Vector<D>,
        d_V: f64,
        s_rho: f64,
        s_v: Vector<D>,
        s_vhat: Vector<D>,
        s_V: f64,
        dwij: Vector<D>,
    ) {
        let stress = |rho: f64, v: Vector<D>, vhat: Vector<D>| (v * (vhat - v).transpose()) * rho;
        let a = (stress(d_rho, d_v, d_vhat) + stress(s_rho, s_v, s_vhat)) * 0.5;
        let volumes = volume_factor(d_V, s_V, d_m);
        *d_acc += a * dwij * volumes;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::CubicSpline;

    #[test]
    fn two_particles_in_2d_by_hand() {
        // Cubic spline in 2D, h = 1, σ₂ = 10/(7π); particles at (0, 0) and (1, 0):
        // ∇_0 W_01 = W'(1) x_01/r = σ₂ (−3/4)(−1, 0) = (3σ₂/4, 0), ∇_1 W_10 = −∇_0 W_01.
        // m = 1, ρ = 2, V = 1 (𝒱_i² + 𝒱_j² = 2).
        // Particle 0: v = (1, 2), v̂ = (1.5, 1) so v̂ − v = (0.5, −1),
        //   A_0 = 2 (1, 2) ⊗ (0.5, −1) = [[1, −2], [2, −4]].
        // Particle 1: v = (0, 1), v̂ = (1, 1), v̂ − v = (1, 0),
        //   A_1 = 2 (0, 1) ⊗ (1, 0) = [[0, 0], [2, 0]].
        // ½(A_0 + A_1) = [[0.5, −1], [2, −2]]; its first column times 3σ₂/4:
        //   a_0 = 2 · (0.5, 2) · 3σ₂/4 = (3σ₂/4, 3σ₂), a_1 = −a_0.
        let x = vec![Vector::<2>::new(0.0, 0.0), Vector::<2>::new(1.0, 0.0)];
        let extra = [("acc", PropertyKind::Vector), ("vhat", PropertyKind::Vector), ("V", PropertyKind::Scalar)];
        let mut sys = system(fluid(x, 1.0, 1.0, 2.0, &extra), open(), 2.0);
        set_scalar(&mut sys, "V", &[1.0, 1.0]);
        set_vector(&mut sys, "v", &[Vector::<2>::new(1.0, 2.0), Vector::<2>::new(0.0, 1.0)]);
        set_vector(&mut sys, "vhat", &[Vector::<2>::new(1.5, 1.0), Vector::<2>::new(1.0, 1.0)]);
        run(&mut sys, CubicSpline, (TvfArtificialStress,));
        let sigma = 10.0 / (7.0 * std::f64::consts::PI);
        let acc = vector(&sys, "acc");
        let expected = Vector::<2>::new(0.75 * sigma, 3.0 * sigma);
        assert!((acc[0] - expected).norm() < 1e-15, "{}", acc[0]);
        assert!((acc[1] + expected).norm() < 1e-15, "{}", acc[1]);
    }
}
