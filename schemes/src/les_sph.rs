//! LES-SPH of Di Mascio, Antuono, Colagrossi & Marrone (2017, Phys. Fluids 29, 035102),
//! survey §2.3, (2.64)–(2.92): the SPH smoothing read as a Lagrangian LES filter, whose extra
//! terms are closed by a turbulent viscosity in the momentum equation (M₂ ≈ ∇·T) and a
//! turbulent density diffusion in the continuity equation (C₂ ≈ ∇·(ν_δ∇ρ)), with
//! ν_t = (C_S σ)²‖D‖ and ν_δ = (C_δ σ)²‖D‖. It is δ-LES-SPH before the shift: the particles
//! move with v (fully Lagrangian), so there is no δu, no ALE term and no tensile-instability
//! control (those came with the 2021 paper, [`crate::delta_les`]).
//!
//! **What could not be verified** (`docs/models/lagrangian-les.md`, "Di Mascio's LES-SPH"):
//! the paper was not reachable; its closures are known here only from the survey's thesis
//! rendering (`../shared/formulas/models.md` §1.4, partly garbled). So this scheme takes
//! those closures in the form δ-LES-SPH's equations give them: ∇·T by the Monaghan–Gingold
//! viscosity with ν + ν_T (which differs from the deviatoric 2ν_t D − ⅔ν_t tr D I only in its
//! compressible part), ∇·(ν_δ∇ρ) by δ-SPH's diffusion with the renormalised density gradient,
//! the length σ = l = 2h and C_S = 0.12, C_δ = 1.5 with their caps
//! ([`DeltaLesClosure`]). The isotropic sub-filter energy (a Yoshizawa term in the thesis, with
//! a garbled constant) is absorbed into the pressure.
//!
//! Groups, in order:
//! 1. `equation of state` (fluid): p = c_0²(ρ − ρ_0);
//! 2. `correction matrix` (fluid ← fluid): Bonet–Lok's L;
//! 3. `closure` (fluid ← fluid): the renormalised ⟨∇ρ⟩ and ∇v, then ν_T and ν_δ;
//! 4. the model's stages (a user's model; the built-in ones are refused);
//! 5. `rates` (fluid ← fluid): the symmetric pressure gradient, continuity, the turbulent
//!    density diffusion, the viscosity K(ν + ν_T), the body force, the model's term.
//!
//! Integrated: x with v, v with acc, ρ with arho; RK4 by default, as δ-LES-SPH. No walls or
//! free surface ([`crate::check`]): its closure has no wall treatment.

use equations::basic::ContinuityEquation;
use equations::delta::DeltaSphPressureGradient;
use equations::gradient::{CorrectedKernelGradient, DensityGradient, VelocityGradient};
use equations::les::{DeltaLesClosure, LesViscosity, TurbulentDensityDiffusion};
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::integrator::{Integrated, Integrator};
use sph_runtime::solver::Scheme;

use crate::delta_les::closure_stages;
use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let closure = (CorrectedKernelGradient, DensityGradient, VelocityGradient, DeltaLesClosure::new(p.c0));
    let mut stages = closure_stages(p, kernel, closure);
    stages.extend(model.stages(p, kernel));
    let rates = (
        DeltaSphPressureGradient { tensile_control: false },
        ContinuityEquation,
        TurbulentDensityDiffusion,
        LesViscosity { nu: p.nu, rho0: p.rho0 },
        p.body_force_equation::<D>(),
        model.rates(p),
    );
    stages.push(Group::new("rates", fluid, &[fluid], kernel, rates).boxed());
    let variables = vec![
        Integrated::new(fluid, "x", "v"),
        Integrated::new(fluid, "v", "acc"),
        Integrated::new(fluid, "rho", "arho"),
    ];
    let scheme = Scheme::new("les-sph", stages, Integrator::new(p.integrator, variables), p.time_step.clone());
    crate::model::with_model(scheme, p, kernel, model)
}
