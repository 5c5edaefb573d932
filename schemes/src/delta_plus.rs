//! δ⁺-SPH (Sun, Colagrossi, Marrone & Zhang 2017, doi:10.1016/j.cma.2016.10.028): weakly
//! compressible SPH with the δ-SPH density diffusion (Antuono et al. 2010, Marrone et al.
//! 2011; δ = 0.1) on the renormalised density gradient (Bonet & Lok correction, 2.110-2.111),
//! the linear equation of state, the symmetric pressure gradient (2.34), Morris viscosity
//! (2.52), and the δ⁺ particle shifting applied after each step.
//!
//! The shifting is computed with the rates (for PEC at the half step) and applied to the
//! positions after the step; the paper's Taylor correction of the other fields for the
//! displacement is left out (it is second order in the shift).

use equations::basic::{ContinuityEquation, LinearEquationOfState, MorrisViscosity, PressureGradient};
use equations::delta::{ApplyShifting, DeltaPlusShifting, DeltaSphDensityDiffusion};
use equations::gradient::{CorrectedKernelGradient, CorrectionMatrix, DensityGradient};
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::solver::Scheme;

use crate::{FluidParameters, Model};

/// The scheme; the Courant and Mach numbers of `p` scale the shifting (Sun et al. 2017,
/// eq. 26).
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let (cfl, mach) = (p.courant_number(), p.mach_number());
    let fluid = p.fluid.as_str();
    let mut stages = vec![
        Group::new("equation of state", fluid, &[], kernel, (LinearEquationOfState::new(p.rho0, p.c0),)).boxed(),
        Group::new("correction matrix", fluid, &[fluid], kernel, (CorrectionMatrix,)).boxed(),
        Group::new("density gradient", fluid, &[fluid], kernel, (CorrectedKernelGradient, DensityGradient)).boxed(),
    ];
    stages.extend(model.stages(p, kernel));
    stages.push(
        Group::new(
            "rates",
            fluid,
            &[fluid],
            kernel,
            (
                ContinuityEquation,
                DeltaSphDensityDiffusion::new(p.c0),
                PressureGradient,
                MorrisViscosity { nu: p.nu },
                DeltaPlusShifting::new(&kernel, p.dx, p.h, cfl, mach),
                model.rates(p),
            ),
        )
        .boxed(),
    );
    let mut scheme = Scheme::new("delta-plus", stages, crate::wcsph::integrator(p), p.time_step.clone());
    scheme.post_step.push(Group::new("shifting", fluid, &[], kernel, (ApplyShifting,)).update_nnps(true).boxed());
    scheme
}
