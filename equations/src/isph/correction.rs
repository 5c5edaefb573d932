use sph_runtime::prelude::*;

/// Starts the predictor's acceleration from zero: the viscous, body and sub-particle forces
/// that follow add to it (the predictor's u* = uⁿ + Δt(ν∇²u + ∇·τ/ρ + f),
/// `../shared/formulas/models.md` §9.1). Writes `acc`.
#[derive(Debug, Clone, Copy, Default)]
pub struct ResetAcceleration;

#[equation]
impl ResetAcceleration {
    fn initialize(&self, d_acc: &mut Vector<D>) {
        *d_acc = Vector::zeros();
    }
}

/// The projection's correction u^{n+1} = u* − Δt (∇p/ρ) and the positions it moves,
/// r^{n+1} = r* + Δt (u^{n+1} − u*), so that r^{n+1} = rⁿ + Δt u^{n+1} (the position update
/// of Wang & Liu 2020, `../shared/formulas/models.md` §9.1 step 4). Reads `acc`, which the
/// correction's [`PressureGradient`] (survey (2.34), the symmetric form of §9.4) has just
/// made −∇p/ρ (the predictor's acceleration is spent by then, as in PySPH's ISPH); writes
/// `v` and `x`.
///
/// [`PressureGradient`]: crate::basic::PressureGradient
#[derive(Debug, Clone, Copy, Default)]
pub struct ProjectVelocity;

#[equation]
impl ProjectVelocity {
    fn post_loop(&self, d_v: &mut Vector<D>, d_x: &mut Vector<D>, d_acc: Vector<D>, dt: f64) {
        let change = d_acc * dt;
        *d_v += change;
        *d_x += change * dt;
    }
}

/// The correction's pressure force at the free surface: −⟨∇p⟩_i/ρ_i, the renormalised
/// (Bonet & Lok 1999) gradient of the pressure field, in place of the symmetric form's for the
/// particles whose support is emptier than `surface` (λ of
/// [`FreeSurfaceIndicator`](crate::delta::FreeSurfaceIndicator)). A surface particle has
/// p = 0 and about half a support: the symmetric gradient sums the half there is, and against
/// a wall it held about half the particle's weight, so that the dam break's front went
/// through the floor; the renormalised gradient is exact for a linear pressure on any
/// support and holds it. Inside the fluid the symmetric form stays (it conserves momentum).
/// Reads `lambda`, `gradp`, `rho`; writes `acc` (after the pressure gradient's groups).
#[derive(Debug, Clone, Copy)]
pub struct SurfacePressureForce {
    /// The λ below which a particle is on the surface.
    pub surface: f64,
}

#[equation]
impl SurfacePressureForce {
    fn post_loop(&self, d_acc: &mut Vector<D>, d_gradp: Vector<D>, d_rho: f64, d_lambda: f64) {
        if d_lambda < self.surface {
            *d_acc = -d_gradp / d_rho;
        }
    }
}

/// The shifting of ISPH's particles after the correction and the velocity they carry: the
/// displacement δr_i = Δt · `shift`, `shift` a shift per unit time ([`DeltaPlusShifting`],
/// Sun et al. 2017 eq. 26, with CFL · Ma per unit time: the scheme sets it), and the velocity
/// taken to the new position by its Taylor expansion, u_i ← u_i + (∇u)_i δr_i (Xu, Stansby &
/// Laurence, J. Comput. Phys. 228, 2009). Reads `shift` and `gradv` (G_kl = ∂v_k/∂x_l),
/// writes `x` and `v`.
///
/// [`DeltaPlusShifting`]: crate::delta::DeltaPlusShifting
#[derive(Debug, Clone, Copy, Default)]
pub struct ShiftWithVelocity;

#[equation]
impl ShiftWithVelocity {
    fn post_loop(&self, d_x: &mut Vector<D>, d_v: &mut Vector<D>, d_shift: Vector<D>, d_gradv: Tensor<D>, dt: f64) {
        let displacement = d_shift * dt;
        *d_x += displacement;
        *d_v += d_gradv * displacement;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::CubicSpline;

    #[test]
    fn the_correction_by_hand_in_1d() {
        // Cubic spline in 1D, h = 1, particles at 0 and 1: ∇_0 W_01 = 1/2. m = 1, ρ = 1 and 2,
        // p = 1 and 4: −Σ m (p_i/ρ_i² + p_j/ρ_j²)∇W = −2 · 1/2 = −1 at particle 0, +1 at 1.
        // With Δt = 0.1: Δv = ∓0.1, Δx = ∓0.01.
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let extra = [("acc", PropertyKind::Vector), ("p", PropertyKind::Scalar)];
        let mut sys = system(fluid(x, 1.0, 1.0, 1.0, &extra), open(), 2.0);
        set_scalar(&mut sys, "rho", &[1.0, 2.0]);
        set_scalar(&mut sys, "p", &[1.0, 4.0]);
        run(&mut sys, CubicSpline, (crate::basic::PressureGradient,));
        let acc = vector(&sys, "acc");
        assert_close(acc[0].x, -1.0, 1e-15);
        assert_close(acc[1].x, 1.0, 1e-15);
        run_with_dt(&mut sys, CubicSpline, (ProjectVelocity,), 0.1);
        let (v, x) = (vector(&sys, "v"), vector(&sys, "x"));
        assert_close(v[0].x, -0.1, 1e-15);
        assert_close(v[1].x, 0.1, 1e-15);
        assert_close(x[0].x, -0.01, 1e-15);
        assert_close(x[1].x, 1.01, 1e-15);
    }

    #[test]
    fn a_shift_carries_the_velocity_of_a_linear_field() {
        // v = (3y, 0), so ∂v_x/∂y = 3; a shift rate of (0.5, 2) over Δt = 0.1 moves a particle
        // by (0.05, 0.2) and its velocity by 3 · 0.2 = 0.6 along x.
        let x = vec![Vector::<2>::new(0.25, 0.5)];
        let extra = [("shift", PropertyKind::Vector), ("gradv", PropertyKind::Tensor)];
        let mut sys = system(fluid(x, 0.1, 1.0, 1.0, &extra), open(), 2.0);
        set_vector(&mut sys, "v", &[Vector::<2>::new(1.5, 0.0)]);
        set_vector(&mut sys, "shift", &[Vector::<2>::new(0.5, 2.0)]);
        let mut gradient = Tensor::<2>::zeros();
        gradient[(0, 1)] = 3.0;
        sys.particles_mut().get_mut(FLUID).unwrap().tensor_mut("gradv").unwrap()[0] = gradient;
        Group::new("test", FLUID, &[], CubicSpline, (ShiftWithVelocity,)).boxed().run(&mut sys, 0.0, 0.1).unwrap();
        let (v, x) = (vector(&sys, "v"), vector(&sys, "x"));
        assert_close(x[0].x, 0.3, 1e-15);
        assert_close(x[0].y, 0.7, 1e-15);
        assert_close(v[0].x, 2.1, 1e-15);
        assert_close(v[0].y, 0.0, 1e-15);
    }
}
