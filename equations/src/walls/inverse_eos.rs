use sph_runtime::prelude::*;

/// The density of a wall particle from its pressure by the inverse Tait equation of state
/// (Adami, Hu & Adams 2012, eq. 28; survey eq. 2.1 solved for ρ):
///
/// ρ_w = ρ_0 (p_w/B + 1)^{1/γ}, B = ρ_0 c_0²/γ, and its sound speed c_w = c_0 (ρ_w/ρ_0)^{(γ−1)/2},
///
/// so that the fluid's continuity and pressure terms see the wall as fluid at the wall's
/// pressure. p_w/B + 1 is kept at 10⁻³ or more: the Tait law has no density for p ≤ −B, and a
/// wall pressure below the fluid's own least (−B) is an extrapolation's overshoot.
///
/// Run on a wall set after [`AdamiWallPressure`](super::AdamiWallPressure), in `post_loop` of
/// the same group. Writes `rho` and `cs`; reads `p`.
#[derive(Debug, Clone, Copy)]
pub struct InverseTaitEquationOfState {
    /// Reference density ρ_0.
    pub rho0: f64,
    /// Reference sound speed c_0.
    pub c0: f64,
    /// Exponent γ.
    pub gamma: f64,
}

impl InverseTaitEquationOfState {
    /// The inverse of [`TaitEquationOfState::new`](crate::basic::TaitEquationOfState::new) (γ = 7).
    pub fn new(rho0: f64, c0: f64) -> Self {
        InverseTaitEquationOfState { rho0, c0, gamma: 7.0 }
    }
}

#[equation]
impl InverseTaitEquationOfState {
    fn post_loop(&self, d_p: f64, d_rho: &mut f64, d_cs: &mut f64) {
        let stiffness = self.rho0 * self.c0 * self.c0 / self.gamma;
        let ratio = (d_p / stiffness + 1.0).max(1e-3).powf(1.0 / self.gamma);
        *d_rho = self.rho0 * ratio;
        *d_cs = self.c0 * ratio.powf(0.5 * (self.gamma - 1.0));
    }
}

/// The density of a wall particle from its pressure by the inverse linear equation of state
/// (survey eq. 2.16 solved for ρ; PySPH's wall density for TVF):
///
/// ρ_w = ρ_0 + p_w/c_0², kept at 10⁻³ ρ_0 or more.
///
/// Run on a wall set after [`AdamiWallPressure`](super::AdamiWallPressure), in `post_loop` of
/// the same group. Writes `rho`; reads `p`.
#[derive(Debug, Clone, Copy)]
pub struct InverseLinearEquationOfState {
    /// Reference density ρ_0.
    pub rho0: f64,
    /// Sound speed c_0.
    pub c0: f64,
}

#[equation]
impl InverseLinearEquationOfState {
    fn post_loop(&self, d_p: f64, d_rho: &mut f64) {
        *d_rho = (self.rho0 + d_p / (self.c0 * self.c0)).max(1e-3 * self.rho0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::{LinearEquationOfState, TaitEquationOfState};
    use crate::testing::*;
    use sph_runtime::kernel::CubicSpline;

    #[test]
    fn the_inverse_laws_undo_the_laws() {
        let x = [0.0, 1.0, 2.0].map(Vector::<1>::new).to_vec();
        let extra = [("p", PropertyKind::Scalar), ("cs", PropertyKind::Scalar)];
        let mut sys = system(fluid(x, 1.0, 1.0, 1.0, &extra), open(), 2.0);
        let densities = [0.98, 1.0, 1.03];
        set_scalar(&mut sys, "rho", &densities);
        Group::new("eos", FLUID, &[], CubicSpline, (TaitEquationOfState::new(1.0, 10.0),))
            .boxed()
            .run(&mut sys, 0.0, 0.0)
            .unwrap();
        let cs = scalar(&sys, "cs");
        set_scalar(&mut sys, "rho", &[0.0; 3]);
        Group::new("inverse", FLUID, &[], CubicSpline, (InverseTaitEquationOfState::new(1.0, 10.0),))
            .boxed()
            .run(&mut sys, 0.0, 0.0)
            .unwrap();
        for ((rho, expected), (c, c_expected)) in
            scalar(&sys, "rho").iter().zip(densities).zip(scalar(&sys, "cs").iter().zip(cs))
        {
            assert_close(*rho, expected, 1e-13);
            assert_close(*c, c_expected, 1e-13);
        }
        Group::new("eos", FLUID, &[], CubicSpline, (LinearEquationOfState::new(1.0, 10.0),))
            .boxed()
            .run(&mut sys, 0.0, 0.0)
            .unwrap();
        set_scalar(&mut sys, "rho", &[0.0; 3]);
        Group::new("inverse", FLUID, &[], CubicSpline, (InverseLinearEquationOfState { rho0: 1.0, c0: 10.0 },))
            .boxed()
            .run(&mut sys, 0.0, 0.0)
            .unwrap();
        for (rho, expected) in scalar(&sys, "rho").iter().zip(densities) {
            assert_close(*rho, expected, 1e-13);
        }
    }
}
