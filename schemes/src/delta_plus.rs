//! δ⁺-SPH (Sun, Colagrossi, Marrone & Zhang 2017, doi:10.1016/j.cma.2016.10.028): weakly
//! compressible SPH with the δ-SPH density diffusion (Antuono et al. 2010, Marrone et al.
//! 2011; δ = 0.1) on the renormalised density gradient (Bonet & Lok correction, 2.110-2.111),
//! the linear equation of state, the symmetric pressure gradient (2.34), Morris viscosity
//! (2.52), δ-SPH's artificial viscosity (Marrone et al. 2011, eq. 2; α of the case, 0 by
//! default) and the δ⁺ particle shifting applied after each step.
//!
//! The shifting is computed with the rates (for PEC at the half step) and applied to the
//! positions after the step; the paper's Taylor correction of the other fields for the
//! displacement is left out (it is second order in the shift).
//!
//! Groups, in order:
//! 1. `equation of state` (fluid): p from ρ (linear);
//! 2. with walls, `<wall> from the fluid` (each solid set ← fluid): Adami's pressure, the
//!    ghost velocity (no slip), ρ by the inverse linear law;
//! 3. `correction matrix` and `density gradient` (fluid ← fluid);
//! 4. with a free surface, `free surface` (fluid ← fluid and solids): λ, the least eigenvalue
//!    of the kernel-support matrix, and the kernel-sum gradient, for the shifting;
//! 5. the model's stages;
//! 6. `rates` (fluid ← fluid): continuity, the density diffusion (fluid–fluid pairs only, as
//!    TrixiParticles and PySPH do), pressure gradient, body force, Morris and artificial
//!    viscosity, the shifting, the model's term; with the solids as sources, continuity,
//!    pressure gradient, Morris' viscosity against the ghost velocity (no slip), the
//!    artificial viscosity and the shifting (the walls complete the particle concentration,
//!    so particles are not shifted into them);
//! 7. with a free surface, `free-surface shifting` (fluid): no shift on the surface, and
//!    only along it near it (Sun et al. 2017, §2.3);
//! 8. after the step, `shifting` (fluid): the positions move by the shift.
//!
//! Integrated: x with v, v with acc, ρ with arho.

use equations::basic::{ContinuityEquation, LinearEquationOfState, MorrisViscosity, PressureGradient};
use equations::delta::{
    ApplyShifting, DeltaPlusShifting, DeltaSphArtificialViscosity, DeltaSphDensityDiffusion, FreeSurfaceIndicator,
    FreeSurfaceShifting,
};
use equations::gradient::{CorrectedKernelGradient, CorrectionMatrix, DensityGradient};
use equations::walls::MorrisWallViscosity;
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::solver::Scheme;

use crate::walls::{self, WallDensity};
use crate::{FluidParameters, Model};

/// The scheme; the Courant and Mach numbers of `p` scale the shifting (Sun et al. 2017,
/// eq. 26).
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let (cfl, mach) = (p.courant_number(), p.mach_number());
    let fluid = p.fluid.as_str();
    let mut stages =
        vec![Group::new("equation of state", fluid, &[], kernel, (LinearEquationOfState::new(p.rho0, p.c0),)).boxed()];
    stages.extend(walls::stages(p, kernel, WallDensity::Linear));
    stages.push(Group::new("correction matrix", fluid, &[fluid], kernel, (CorrectionMatrix,)).boxed());
    stages.push(
        Group::new("density gradient", fluid, &[fluid], kernel, (CorrectedKernelGradient, DensityGradient)).boxed(),
    );
    if p.free_surface {
        let all = walls::with_solids(p, &[fluid]);
        stages.push(Group::new("free surface", fluid, &all, kernel, (FreeSurfaceIndicator,)).boxed());
    }
    stages.extend(model.stages(p, kernel));
    let shifting = DeltaPlusShifting::new(&kernel, p.dx, p.h, cfl, mach);
    let artificial = DeltaSphArtificialViscosity { alpha: p.artificial_viscosity, c0: p.c0, rho0: p.rho0 };
    let rates = Group::new(
        "rates",
        fluid,
        &[fluid],
        kernel,
        (
            ContinuityEquation,
            DeltaSphDensityDiffusion::new(p.c0),
            PressureGradient,
            p.body_force_equation::<D>(),
            MorrisViscosity { nu: p.nu },
            artificial,
            shifting,
            model.rates(p),
        ),
    );
    stages.push(walls::rates(
        rates,
        p,
        (ContinuityEquation, PressureGradient, MorrisWallViscosity { nu: p.nu }, artificial, shifting),
        (ContinuityEquation, PressureGradient, artificial, shifting),
    ));
    if p.free_surface {
        let filter = FreeSurfaceShifting::default();
        stages.push(Group::new("free-surface shifting", fluid, &[], kernel, (filter,)).boxed());
    }
    let mut scheme = Scheme::new("delta-plus", stages, crate::wcsph::integrator(p), p.time_step.clone());
    scheme.post_step.push(Group::new("shifting", fluid, &[], kernel, (ApplyShifting,)).update_nnps(true).boxed());
    crate::model::with_model(scheme, p, kernel, model)
}
