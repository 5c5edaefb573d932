use sph_runtime::prelude::*;

/// The pressure a wall particle w has for fluid particle i under the wall's Neumann condition
/// ∂p/∂n = ρ (g − a_w)·n, imposed pair by pair: i's pressure continued to w by that gradient,
///
/// p_w|_i − p_i = ρ_i (g − a_w)·(x_w − x_i) = −ρ_i (g − a_w)·x_iw,
///
/// Adami, Hu & Adams' (2012, eq. 27) extrapolation with the one fluid particle of the pair in
/// its sums, `x_fluid_wall` x_iw = x_i − x_w (the pair's x_ij with the fluid as destination),
/// `g` the body force as switched on at this time. It is the part of the projection's
/// condition ∂p/∂n = (ρ/Δt)(u* − u_w)·n that the predictor's Δt (g − a_w) makes, without
/// the viscous force, as Adami et al. take it; the rest, the flux (uⁿ − u_w)·n that a step
/// left, the divergence counts
/// ([`WallVelocityDivergence`](crate::isph::WallVelocityDivergence)). With the whole
/// u* − u_w here the dam break's pressure was three times hydrostatic.
pub fn mirror_pressure_difference<const D: usize>(
    g: Vector<D>,
    wall_acc: Vector<D>,
    fluid_rho: f64,
    x_fluid_wall: Vector<D>,
) -> f64 {
    -fluid_rho * (g - wall_acc).dot(&x_fluid_wall)
}

/// [`mirror_pressure_difference`] at time `t`, with `g` switched on over `ramp` as the
/// fluid's body force: what the correction's two wall equations take.
fn ramped_mirror_difference<const D: usize>(
    g: Vector<D>,
    ramp: f64,
    t: f64,
    wall_acc: Vector<D>,
    fluid_rho: f64,
    x_fluid_wall: Vector<D>,
) -> f64 {
    mirror_pressure_difference(g * crate::basic::ramp_factor(t, ramp), wall_acc, fluid_rho, x_fluid_wall)
}

/// The symmetric pressure gradient (survey eq. 2.34) against a wall whose pressure is, for
/// each fluid particle i, i's own continued into the wall by the projection's Neumann
/// condition ([`mirror_pressure_difference`]):
///
/// dv_i/dt −= Σ_w m_w (p_i/ρ_i² + p_w|_i/ρ_w²) ∇_i W_iw,
///
/// the wall force of the incompressible scheme, whose pressure equation imposes the same
/// condition (the walls are not unknowns). Run on the fluid with the wall sets as the sources
/// of a group of its own, after the fluid–fluid
/// [`PressureGradient`](crate::basic::PressureGradient) (which zeroes `acc`): it reads `acc`
/// at the walls, which a fluid-to-fluid group summing `acc` may not. Reads `p`, `rho` at the
/// fluid, `m`, `rho`, `acc` at the wall.
#[derive(Debug, Clone, Copy)]
pub struct MirrorWallPressureGradient<const D: usize> {
    /// The body force per unit mass g.
    pub g: Vector<D>,
    /// The time over which g is switched on, as the fluid's body force.
    pub ramp: f64,
}

#[equation]
impl<const D: usize> MirrorWallPressureGradient<D> {
    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_p: f64,
        d_rho: f64,
        s_m: f64,
        s_rho: f64,
        s_acc: Vector<D>,
        xij: Vector<D>,
        dwij: Vector<D>,
        t: f64,
    ) {
        let wall_p = d_p + ramped_mirror_difference(self.g, self.ramp, t, s_acc, d_rho, xij);
        let factor = d_p / (d_rho * d_rho) + wall_p / (s_rho * s_rho);
        *d_acc -= dwij * (s_m * factor);
    }
}

/// The walls' part of the pressure field's gradient ⟨∇p⟩_i = Σ_j (p_j − p_i) 𝒱_j ∇_i W_ij
/// ([`PressureFieldGradient`](crate::gradient::PressureFieldGradient), the fluid's part)
/// against the mirrored wall pressure of [`mirror_pressure_difference`]:
///
/// ⟨∇p⟩_i += Σ_w (p_w|_i − p_i) 𝒱_w ∇_i W_iw,
///
/// renormalised after [`CorrectedKernelGradient`](crate::gradient::CorrectedKernelGradient):
/// exact then for the hydrostatic pressure however little fluid the particle has around it.
/// Run with the wall sets as sources beside the fluid's `PressureFieldGradient`. Reads `rho`
/// at the fluid, `m`, `rho`, `acc` at the wall; adds to `gradp`.
#[derive(Debug, Clone, Copy)]
pub struct MirrorWallPressureFieldGradient<const D: usize> {
    /// The body force per unit mass g.
    pub g: Vector<D>,
    /// The time over which g is switched on, as the fluid's body force.
    pub ramp: f64,
}

#[equation]
impl<const D: usize> MirrorWallPressureFieldGradient<D> {
    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_gradp: &mut Vector<D>,
        d_rho: f64,
        s_m: f64,
        s_rho: f64,
        s_acc: Vector<D>,
        xij: Vector<D>,
        dwij: Vector<D>,
        t: f64,
    ) {
        *d_gradp += dwij * (ramped_mirror_difference(self.g, self.ramp, t, s_acc, d_rho, xij) * s_m / s_rho);
    }
}
