use sph_runtime::prelude::*;

use sph_runtime::terms::{harmonic_mean, morris_factor, volume_factor};

/// Morris' viscosity against a no-slip wall (Morris, Fox & Zhu 1997,
/// doi:10.1006/jcph.1997.5776, survey eq. 2.52, with the wall's ghost velocity of Adami, Hu &
/// Adams 2012, eq. 23):
///
/// dv_i/dt += Σ_w m_w 4ν/(ρ_i + ρ_w) (v_i − v_g,w) (x_iw · ∇_i W_iw) / (|x_iw|² + 0.01 h²),
///
/// [`MorrisViscosity`](crate::basic::MorrisViscosity) with the wall's ghost velocity v_g in
/// place of its velocity: the fluid's velocity extrapolated through the wall's, so the wall
/// drags the fluid as fluid moving at the mirrored velocity would. Leaving it out is free slip.
///
/// Run on the fluid with the wall sets as sources, beside the fluid–fluid viscosity. Adds to
/// `acc`; reads `v`, `rho` at the fluid, `m`, `rho`, `vg` at the wall.
#[derive(Debug, Clone, Copy)]
pub struct MorrisWallViscosity {
    /// Kinematic viscosity ν.
    pub nu: f64,
}

#[equation]
impl MorrisWallViscosity {
    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_v: Vector<D>,
        d_rho: f64,
        s_m: f64,
        s_rho: f64,
        s_vg: Vector<D>,
        xij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        let factor = s_m * 4.0 * self.nu / (d_rho + s_rho) * morris_factor(&xij, &dwij, r2ij, hij);
        *d_acc += (d_v - s_vg) * factor;
    }
}

/// The transport-velocity viscosity against a no-slip wall (Adami, Hu & Adams 2013,
/// doi:10.1016/j.jcp.2013.01.043, eq. 8, with the ghost velocity of Adami, Hu & Adams 2012;
/// PySPH's `SolidWallNoSlipBC`):
///
/// dv_i/dt += (1/m_i) Σ_w (𝒱_i² + 𝒱_w²) η̃_iw (x_iw · ∇_i W_iw)/(|x_iw|² + 0.01 h²) (v_i − v_g,w),
///
/// [`TvfViscosity`](crate::tvf::TvfViscosity) with the wall's ghost velocity v_g in place of
/// its velocity.
///
/// Run on the fluid with the wall sets as sources. Adds to `acc`; reads `m`, `v`, `rho`, `V`
/// at the fluid, `rho`, `V`, `vg` at the wall.
#[derive(Debug, Clone, Copy)]
pub struct TvfWallViscosity {
    /// Kinematic viscosity ν.
    pub nu: f64,
}

#[equation]
impl TvfWallViscosity {
    #[allow(non_snake_case, clippy::too_many_arguments)] // `V` is PySPH's number density
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_m: f64,
        d_v: Vector<D>,
        d_rho: f64,
        d_V: f64,
        s_rho: f64,
        s_V: f64,
        s_vg: Vector<D>,
        xij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        let eta = self.nu * harmonic_mean(d_rho, s_rho);
        *d_acc += (d_v - s_vg) * (volume_factor(d_V, s_V, d_m) * eta * morris_factor(&xij, &dwij, r2ij, hij));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::MorrisViscosity;
    use crate::testing::*;
    use crate::tvf::TvfViscosity;
    use sph_runtime::kernel::QuinticSpline;
    use sph_runtime::nnps::Domain;

    /// A fluid lattice over a wall lattice, the fluid with velocity `u(y)` and the wall with
    /// ghost velocity `vg` (and its own velocity equal to it).
    fn fluid_and_wall(u: impl Fn(f64) -> f64, vg: impl Fn(f64) -> f64) -> System<2> {
        let (nx, dx) = (16, 1.0 / 16.0);
        let layer = |y: f64| (0..nx).map(move |i| Vector::<2>::new((i as f64 + 0.5) * dx, y));
        let fluid_x: Vec<Vector<2>> = (0..6).flat_map(|k| layer((k as f64 + 0.5) * dx)).collect();
        let wall_x: Vec<Vector<2>> = (0..3).flat_map(|k| layer(-(k as f64 + 0.5) * dx)).collect();
        let mut fluid =
            fluid(fluid_x.clone(), dx, dx * dx, 1.0, &[("acc", PropertyKind::Vector), ("V", PropertyKind::Scalar)]);
        fluid.set_vector("v", fluid_x.iter().map(|x| Vector::<2>::new(u(x.y), 0.0)).collect()).unwrap();
        fluid.set_scalar("V", vec![1.0 / (dx * dx); fluid_x.len()]).unwrap();
        let n = wall_x.len();
        let velocity: Vec<Vector<2>> = wall_x.iter().map(|x| Vector::<2>::new(vg(x.y), 0.0)).collect();
        let mut wall = ParticleSet::new("wall", n);
        wall.set_vector("x", wall_x.clone()).unwrap().set_vector("v", velocity.clone()).unwrap();
        wall.set_vector("vg", velocity).unwrap();
        wall.set_scalar("h", vec![dx; n]).unwrap().set_scalar("m", vec![dx * dx; n]).unwrap();
        wall.set_scalar("rho", vec![1.0; n]).unwrap().set_scalar("V", vec![1.0 / (dx * dx); n]).unwrap();
        let mut particles = Particles::new();
        particles.add(fluid).unwrap();
        particles.add(wall).unwrap();
        let domain = Domain::new(Vector::<2>::new(0.0, -1.0), Vector::<2>::new(1.0, 2.0), [true, false]).unwrap();
        System::new(particles, domain, 3.0).unwrap()
    }

    fn run_both<E: sph_runtime::dsl::EquationList<2> + 'static, W: sph_runtime::dsl::EquationList<2> + 'static>(
        sys: &mut System<2>,
        fluid_terms: E,
        wall_terms: W,
    ) {
        Group::new("rates", FLUID, &[FLUID], QuinticSpline, fluid_terms)
            .with_sources(&["wall"], wall_terms)
            .boxed()
            .run(sys, 0.0, 0.0)
            .unwrap();
    }

    #[test]
    fn a_wall_with_the_ghost_velocity_acts_as_the_fluid_it_mirrors() {
        // With the ghost velocity of a linear shear u = y continued below the floor, the wall
        // terms are the fluid terms of the continued field: the viscous force of u = y is zero
        // everywhere, also at the wall (Couette flow is steady), up to the lattice's error.
        for tvf in [false, true] {
            let mut sys = fluid_and_wall(|y| y, |y| y);
            let init = |sys: &mut System<2>| {
                for a in sys.particles_mut().get_mut(FLUID).unwrap().vector_mut("acc").unwrap() {
                    *a = Vector::zeros();
                }
            };
            init(&mut sys);
            if tvf {
                run_both(&mut sys, (TvfViscosity { nu: 1.0 },), (TvfWallViscosity { nu: 1.0 },));
            } else {
                run_both(&mut sys, (MorrisViscosity { nu: 1.0 },), (MorrisWallViscosity { nu: 1.0 },));
            }
            let acc = vector(&sys, "acc");
            // Against the size of one term: ν u/Δx² = 16²/16 = 16 per pair.
            assert!(max_norm(&acc[..16 * 3]) < 1e-9 * 16.0, "tvf = {tvf}: {}", max_norm(&acc[..16 * 3]));
        }
    }

    #[test]
    fn a_wall_at_rest_under_a_moving_fluid_drags_it() {
        // A uniform fluid velocity over a wall at rest: the ghost velocity −u makes the first
        // rows decelerate, and only those near the wall.
        let mut sys = fluid_and_wall(|_| 1.0, |_| -1.0);
        run_both(&mut sys, (MorrisViscosity { nu: 0.01 },), (MorrisWallViscosity { nu: 0.01 },));
        let acc = vector(&sys, "acc");
        assert!(acc[..16].iter().all(|a| a.x < 0.0), "the first row is slowed");
        assert!(acc[16 * 4..].iter().all(|a| a.x.abs() < 1e-12), "rows beyond the support are not");
    }
}
