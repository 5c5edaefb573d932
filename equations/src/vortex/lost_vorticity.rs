use sph_runtime::prelude::*;

use sph_runtime::terms::morris_factor;

/// The vorticity the viscosity took in the last step, scaled to be put back: Liu et al.'s
/// viscosity-based vorticity correction (IEEE VR 2019), survey eqs. (2.121-2.124) with the
/// corrections of `../shared/formulas/models.md` §7.2:
///
/// - (2.121) ω_i = Σ_j 𝒱_j v_ij × ∇_i W_ij, 𝒱_j = m_j/ρ_j (the survey's minus sign is wrong
///   under its own v_ij = v_i − v_j: a rigid rotation must give ω = 2Ω), kept here as the
///   antisymmetric tensor Ω = G − Gᵀ of the plain SPH gradient G = −Σ_j 𝒱_j v_ij ⊗ ∇_i W_ij
///   ([`VelocityGradient`](crate::gradient::VelocityGradient)): Ω_kl = ∂v_k/∂x_l − ∂v_l/∂x_k,
///   so ω_z = Ω_yx in 2D and ω = (Ω_zy, Ω_xz, Ω_yx) in 3D, one form for both;
/// - (2.122) v_ν,i = v_i + a_ν,i Δt, with a_ν Morris' laminar viscosity (survey (2.52),
///   [`MorrisViscosity`](crate::basic::MorrisViscosity)) of the fluid's ν: the same
///   operator on every scheme, so that the energy the correction restores does not depend
///   on how the scheme writes its own viscosity;
/// - (2.124) R_i = (|v_i|² − |v_ν,i|²)/|v_i|², the fraction of its kinetic energy the
///   viscosity would take in the step (the survey writes the difference the other way round
///   with "if |v_ν| > |v|", which never holds for a dissipation), 0 where it is not positive;
/// - (2.123) δω_i = α √R_i ω_i.
///
/// √R is of order √(ν k² Δt): the vorticity restored per unit time grows as Δt^(−1/2) as the
/// step shrinks, so α is a strength for one resolution and time step, not a constant of the
/// flow (the paper is for visual effects).
///
/// Writes `lost_vorticity` (the tensor α √R Ω) and `viscous_acc` (a_ν), both zeroed in
/// `initialize`; reads `v` and `rho` at the destination, `m` and `rho` at the sources and the
/// pair's `xij`, `vij`, `r2ij`, `hij` and `dwij`, and the step Δt.
#[derive(Debug, Clone, Copy)]
pub struct LostVorticity {
    /// The strength α of the correction.
    pub alpha: f64,
    /// The kinematic viscosity ν.
    pub nu: f64,
}

#[equation]
impl LostVorticity {
    fn initialize(&self, d_lost_vorticity: &mut Tensor<D>, d_viscous_acc: &mut Vector<D>) {
        *d_lost_vorticity = Tensor::zeros();
        *d_viscous_acc = Vector::zeros();
    }

    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_lost_vorticity: &mut Tensor<D>,
        d_viscous_acc: &mut Vector<D>,
        d_rho: f64,
        s_m: f64,
        s_rho: f64,
        xij: Vector<D>,
        vij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        // The velocity gradient G, made antisymmetric after the loop.
        *d_lost_vorticity -= vij * dwij.transpose() * (s_m / s_rho);
        *d_viscous_acc += vij * (s_m * 4.0 * self.nu / (d_rho + s_rho) * morris_factor(&xij, &dwij, r2ij, hij));
    }

    fn post_loop(&self, d_lost_vorticity: &mut Tensor<D>, d_viscous_acc: Vector<D>, d_v: Vector<D>, dt: f64) {
        let energy = d_v.norm_squared();
        let after = (d_v + d_viscous_acc * dt).norm_squared();
        let lost = if energy > 0.0 { ((energy - after) / energy).max(0.0) } else { 0.0 };
        let gradient = *d_lost_vorticity;
        *d_lost_vorticity = (gradient - gradient.transpose()) * (self.alpha * lost.sqrt());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::QuinticSpline;

    fn extra() -> [(&'static str, PropertyKind); 2] {
        [("lost_vorticity", PropertyKind::Tensor), ("viscous_acc", PropertyKind::Vector)]
    }

    /// A uniform flow has no vorticity and loses nothing: nothing is restored, exactly.
    #[test]
    fn a_uniform_flow_loses_nothing() {
        let n = 16;
        let dx = 1.0 / n as f64;
        let x = square_lattice(n, 0.3);
        let mut sys = system(fluid(x.clone(), 1.2 * dx, dx * dx, 1.0, &extra()), periodic(), 3.0);
        set_vector(&mut sys, "v", &vec![Vector::<2>::new(0.7, -0.2); x.len()]);
        run_with_dt(&mut sys, QuinticSpline, (LostVorticity { alpha: 1.0, nu: 0.01 },), 1e-3);
        assert!(tensor(&sys, "lost_vorticity").iter().all(|omega| *omega == Tensor::<2>::zeros()));
    }

    /// A rigid rotation has vorticity but no viscous loss (∇²v = 0): R vanishes to round-off
    /// away from the free edges, and so does what is restored.
    #[test]
    fn a_rigid_rotation_loses_nothing() {
        let n = 24;
        let dx = 1.0 / n as f64;
        let x = square_lattice(n, 0.0);
        let mut sys = system(fluid(x.clone(), 1.2 * dx, dx * dx, 1.0, &extra()), open(), 3.0);
        let v: Vec<Vector<2>> = x.iter().map(|p| Vector::<2>::new(0.5 - p.y, p.x - 0.5) * 3.0).collect();
        set_vector(&mut sys, "v", &v);
        run_with_dt(&mut sys, QuinticSpline, (LostVorticity { alpha: 1.0, nu: 0.01 },), 1e-3);
        let omega = tensor(&sys, "lost_vorticity");
        let inner = |p: &Vector<2>| p.iter().all(|c| (0.2..0.8).contains(c));
        for (p, omega) in x.iter().zip(&omega) {
            if inner(p) {
                assert!(omega.norm() < 1e-6 * 6.0, "at {p}: {omega}");
            }
        }
    }

    /// A shear wave v = (sin 2πy, 0) on a periodic lattice: a_ν = −ν k² v, so
    /// R = 1 − (1 − ν k² Δt)², and δω_z = α √R ω_z with ω_z = −k cos ky, to the SPH
    /// operators' error on the lattice.
    #[test]
    fn a_shear_wave_gives_back_the_square_root_of_its_energy_loss() {
        let n = 32;
        let dx = 1.0 / n as f64;
        let x = square_lattice(n, 0.0);
        let mut sys = system(fluid(x.clone(), 1.2 * dx, dx * dx, 1.0, &extra()), periodic(), 3.0);
        let k = 2.0 * std::f64::consts::PI;
        let v: Vec<Vector<2>> = x.iter().map(|p| Vector::<2>::new((k * p.y).sin(), 0.0)).collect();
        set_vector(&mut sys, "v", &v);
        let (alpha, nu, dt) = (0.5, 0.01, 1e-3);
        run_with_dt(&mut sys, QuinticSpline, (LostVorticity { alpha, nu },), dt);
        let decay: f64 = 1.0 - nu * k * k * dt;
        let expected = alpha * (1.0 - decay * decay).sqrt();
        let (omega, acc) = (tensor(&sys, "lost_vorticity"), vector(&sys, "viscous_acc"));
        for i in 0..x.len() {
            if (k * x[i].y).sin().abs() > 0.5 {
                assert_close(acc[i].x / v[i].x, -nu * k * k, 0.02 * nu * k * k);
                // Antisymmetric, ω_z = ∂v/∂x − ∂u/∂y = −k cos ky.
                assert_eq!(omega[i][(1, 0)], -omega[i][(0, 1)]);
                assert_close(omega[i][(1, 0)], expected * -k * (k * x[i].y).cos(), 0.02 * expected * k);
            }
        }
    }
}
