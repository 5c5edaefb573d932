use sph_runtime::prelude::*;

/// The terms of the regularised models in the rates group, after the scheme's continuity and
/// momentum equations (Monaghan 2011, 2017 for SPH-ε, 2002 for SPH-α;
/// `../shared/formulas/models.md` §2.2 and §3.2, each from its particle Lagrangian with
/// M₀ = ρ0):
///
/// - the smoothing stress, survey eq. (2.118)'s third term (errata: the gradient is the
///   smoothing kernel's, here the same kernel),
///   dv_i/dt += (ε/2) Σ_j (m_j/M₀) |u_ij|² ∇_i W_ij, with u = v for SPH-ε (from
///   L = Σ m(v·ṙ − ½ v·v̂ − u)) and u = v̂ for SPH-α (from L = Σ m[½|v̂|² +
///   (ε/4)Σ_j (m_j/M₀)|v̂_ij|² W_ij − u], the frozen-ρ̄ reduction); it redistributes energy
///   without dissipating it (the sign is the Lagrangian's, checked by the conservation of
///   SPH-ε's Σ m(½ v·v̂ + u));
/// - continuity at the velocity that moves the particles, dρ_i/dt = Σ_j m_j v̂_ij·∇_i W_ij,
///   as the smoothing velocity's part Σ_j m_j (δv_i − δv_j)·∇_i W_ij, δv = v̂ − v, added to
///   the scheme's Σ_j m_j v_ij·∇_i W_ij (so ε = 0 adds exactly zero).
///
/// The momentum term is antisymmetric and along x_ij: momentum and angular momentum are
/// conserved. Writes `acc` and `arho`; reads `vsmooth` (δv) at both ends, `m` at the sources
/// and the pair's `vij` and `dwij`.
#[derive(Debug, Clone, Copy)]
pub struct SmoothingRates {
    /// The smoothing ε.
    pub epsilon: f64,
    /// M₀ = ρ0, as in [`SmoothedVelocity`](super::SmoothedVelocity).
    pub rho0: f64,
    /// Which velocity difference the stress squares.
    pub stress_of: StressVelocity,
}

/// The velocity whose pair difference the smoothing stress squares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StressVelocity {
    /// v_ij: SPH-ε.
    Velocity,
    /// v̂_ij: SPH-α.
    Smoothed,
}

impl SmoothingRates {
    /// SPH-ε's terms.
    pub fn sph_epsilon(epsilon: f64, rho0: f64) -> Self {
        SmoothingRates { epsilon, rho0, stress_of: StressVelocity::Velocity }
    }

    /// SPH-α's terms.
    pub fn sph_alpha(epsilon: f64, rho0: f64) -> Self {
        SmoothingRates { epsilon, rho0, stress_of: StressVelocity::Smoothed }
    }
}

#[equation]
impl SmoothingRates {
    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_arho: &mut f64,
        d_vsmooth: Vector<D>,
        s_vsmooth: Vector<D>,
        s_m: f64,
        vij: Vector<D>,
        dwij: Vector<D>,
    ) {
        let smoothing = d_vsmooth - s_vsmooth;
        let squared = match self.stress_of {
            StressVelocity::Velocity => vij.norm_squared(),
            StressVelocity::Smoothed => (vij + smoothing).norm_squared(),
        };
        *d_acc += dwij * (0.5 * self.epsilon * s_m / self.rho0 * squared);
        *d_arho += s_m * smoothing.dot(&dwij);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regularised::SmoothedVelocity;
    use crate::testing::*;
    use sph_runtime::kernel::QuinticSpline;

    #[test]
    fn the_pair_terms_exert_no_net_force_or_torque_on_a_rotating_patch() {
        // A jittered 10² patch in open space, turning at Ω = 3 about its centre with noise on
        // top, masses varying by ±25 %: Σ m a and Σ m x × a of the smoothing stress vanish to
        // round-off against the scale Σ m |a|.
        let n = 10;
        let x: Vec<Vector<2>> = square_lattice(n, 0.4);
        let centre = Vector::<2>::new(0.5, 0.5);
        let v: Vec<Vector<2>> = x
            .iter()
            .enumerate()
            .map(|(k, x)| {
                let r = x - centre;
                Vector::<2>::new(-3.0 * r.y + 0.3 * noise(3 * k), 3.0 * r.x + 0.3 * noise(3 * k + 1))
            })
            .collect();
        let m: Vec<f64> = (0..x.len()).map(|k| 0.01 * (1.0 + 0.5 * noise(3 * k + 2))).collect();
        let extra = [("vsmooth", PropertyKind::Vector), ("acc", PropertyKind::Vector), ("arho", PropertyKind::Scalar)];
        let mut sys = system(fluid(x.clone(), 0.13, 0.01, 1.0, &extra), open(), 3.0);
        set_vector(&mut sys, "v", &v);
        set_scalar(&mut sys, "m", &m);
        run(&mut sys, QuinticSpline, (SmoothedVelocity { epsilon: 0.8, rho0: 1.0 },));
        run(&mut sys, QuinticSpline, (SmoothingRates::sph_epsilon(0.8, 1.0),));
        let acc = vector(&sys, "acc");
        let (mut force, mut torque, mut scale) = (Vector::<2>::zeros(), 0.0, 0.0);
        for k in 0..x.len() {
            force += acc[k] * m[k];
            torque += m[k] * (x[k].x * acc[k].y - x[k].y * acc[k].x);
            scale += m[k] * acc[k].norm();
        }
        assert!(scale > 1e-3, "the term acts: Σ m |a| = {scale}");
        assert!(force.norm() < 1e-14 * scale, "net force {force:?} against {scale}");
        assert!(torque.abs() < 1e-14 * scale, "net torque {torque} against {scale}");
    }

    #[test]
    fn the_continuity_term_is_continuity_at_the_smoothed_velocity() {
        // With the scheme's continuity before it, dρ/dt is Σ m v̂_ij·∇W: the same sum with
        // v̂ in place of v.
        use crate::basic::ContinuityEquation;
        let x = square_lattice(8, 0.3);
        let v: Vec<Vector<2>> = (0..x.len()).map(|k| Vector::<2>::new(noise(2 * k), noise(2 * k + 1))).collect();
        let extra = [("vsmooth", PropertyKind::Vector), ("acc", PropertyKind::Vector), ("arho", PropertyKind::Scalar)];
        let mut sys = system(fluid(x.clone(), 0.16, 1.0 / 64.0, 1.0, &extra), periodic(), 3.0);
        set_vector(&mut sys, "v", &v);
        run(&mut sys, QuinticSpline, (SmoothedVelocity { epsilon: 0.5, rho0: 1.0 },));
        run(&mut sys, QuinticSpline, (ContinuityEquation, SmoothingRates::sph_epsilon(0.5, 1.0)));
        let with_model = scalar(&sys, "arho");
        let vhat: Vec<Vector<2>> = vector(&sys, "vsmooth").iter().zip(&v).map(|(s, v)| v + s).collect();
        let mut moved = system(fluid(x, 0.16, 1.0 / 64.0, 1.0, &[("arho", PropertyKind::Scalar)]), periodic(), 3.0);
        set_vector(&mut moved, "v", &vhat);
        run(&mut moved, QuinticSpline, (ContinuityEquation,));
        for (a, b) in with_model.iter().zip(scalar(&moved, "arho")) {
            assert_close(*a, b, 1e-12);
        }
    }
}
