//! δ-LES-SPH (Antuono, Marrone, Di Mascio & Colagrossi 2021, Phys. Fluids 33, 015102; the
//! closure of Meringolo et al. 2019, Comput. Fluids 179, 334), survey §2.3, (2.92)–(2.93):
//! δ-SPH whose viscosity and density diffusion come from a Smagorinsky-type closure, particle
//! by particle, with the particles moving at v + δu (the δ⁺ shift as a velocity) and the
//! quasi-Lagrangian terms that motion brings into continuity and momentum. Each term is an
//! equation of [`equations::les`] and [`equations::delta`], whose doc comments say which
//! source each follows and what is not verified (the papers could not be read here).
//!
//! Groups, in order:
//! 1. `equation of state` (fluid): p = c_0²(ρ − ρ_0) (linear, as the δ-SPH family);
//! 2. `correction matrix` (fluid ← fluid): Bonet–Lok's L;
//! 3. `closure` (fluid ← fluid): the shifting velocity δu on the plain kernel gradient,
//!    capped at U/2, and v̂ = v + δu; then with the renormalised gradient, ⟨∇ρ⟩, ∇v and from
//!    it ν_T = (C_S l)²‖D‖ and ν_δ = (C_δ l)²‖D‖ (C_S = 0.12, C_δ = 1.5, l = 2h, capped);
//! 4. the model's stages (a user's model; the built-in eddy-viscosity models are refused, the
//!    scheme has its own);
//! 5. `rates` (fluid ← fluid): the pressure gradient with the tensile-instability control,
//!    continuity for the shifted particles, the turbulent density diffusion, the viscosity
//!    K(ν + ν_T) in the Monaghan–Gingold form, the ALE momentum term, the body force, the
//!    model's term.
//!
//! Integrated: x with v̂ = v + δu, v with acc, ρ with arho; RK4 by default (the paper's). The
//! time step is the case's (acoustic and viscous limits); the closure's caps keep ν_T and ν_δ
//! within it. Walls and free surfaces it does not take yet ([`crate::check`] says so): its
//! shifting has no wall or surface treatment.

use equations::basic::LinearEquationOfState;
use equations::delta::DeltaSphPressureGradient;
use equations::gradient::{CorrectedKernelGradient, CorrectionMatrix, DensityGradient, VelocityGradient};
use equations::les::{
    AleContinuity, AleMomentumCorrection, DeltaLesClosure, LesShiftingVelocity, LesViscosity, TurbulentDensityDiffusion,
};
use sph_runtime::Kernel;
use sph_runtime::dsl::{EquationList, Group, Stage};
use sph_runtime::integrator::{Integrated, Integrator};
use sph_runtime::solver::Scheme;

use crate::{FluidParameters, Model};

/// The scheme; U of `p` (its velocity scale) is the shifting's U_max.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let shifting = LesShiftingVelocity::new(&kernel, p.dx, p.h, p.velocity_scale);
    let closure = (shifting, CorrectedKernelGradient, DensityGradient, VelocityGradient, DeltaLesClosure::new(p.c0));
    let mut stages = closure_stages(p, kernel, closure);
    stages.extend(model.stages(p, kernel));
    let rates = (
        DeltaSphPressureGradient { tensile_control: true },
        AleContinuity,
        TurbulentDensityDiffusion,
        LesViscosity { nu: p.nu, rho0: p.rho0 },
        AleMomentumCorrection { rho0: p.rho0 },
        p.body_force_equation::<D>(),
        model.rates(p),
    );
    stages.push(Group::new("rates", fluid, &[fluid], kernel, rates).boxed());
    crate::model::with_model(Scheme::new("delta-les", stages, integrator(p), p.time_step.clone()), p, kernel, model)
}

/// The stages before the model's of δ-LES-SPH and LES-SPH: `equation of state`,
/// `correction matrix` and `closure` (the group of `closure`, its equations).
pub(crate) fn closure_stages<const D: usize, K: Kernel<D>, E: EquationList<D> + 'static>(
    p: &FluidParameters,
    kernel: K,
    closure: E,
) -> Vec<Box<dyn Stage<D>>> {
    let fluid = p.fluid.as_str();
    vec![
        Group::new("equation of state", fluid, &[], kernel, (LinearEquationOfState::new(p.rho0, p.c0),)).boxed(),
        Group::new("correction matrix", fluid, &[fluid], kernel, (CorrectionMatrix,)).boxed(),
        Group::new("closure", fluid, &[fluid], kernel, closure).boxed(),
    ]
}

/// x with v̂ = v + δu, v with acc, ρ with arho.
pub fn integrator(p: &FluidParameters) -> Integrator {
    let fluid = p.fluid.as_str();
    let variables = vec![
        Integrated::new(fluid, "x", "vhat"),
        Integrated::new(fluid, "v", "acc"),
        Integrated::new(fluid, "rho", "arho"),
    ];
    Integrator::new(p.integrator, variables)
}
