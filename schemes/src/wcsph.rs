//! Weakly compressible SPH (Monaghan 1994, doi:10.1006/jcph.1994.1034): the Tait equation of
//! state (2.1), the continuity equation (2.2), the symmetric pressure gradient (2.34) and
//! Morris' laminar viscosity (2.52), integrated in x, v and ρ.

use equations::basic::{
    ContinuityEquation, MonaghanArtificialViscosity, MorrisViscosity, PressureGradient, TaitEquationOfState,
};
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::integrator::{Integrated, Integrator};
use sph_runtime::solver::Scheme;

use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let mut stages =
        vec![Group::new("equation of state", fluid, &[], kernel, (TaitEquationOfState::new(p.rho0, p.c0),)).boxed()];
    stages.extend(model.stages(p, kernel));
    stages.push(
        Group::new(
            "rates",
            fluid,
            &[fluid],
            kernel,
            (
                ContinuityEquation,
                PressureGradient,
                MorrisViscosity { nu: p.nu },
                MonaghanArtificialViscosity::new(p.artificial_viscosity),
                model.rates(p),
            ),
        )
        .boxed(),
    );
    Scheme::new("wcsph", stages, integrator(p), p.time_step.clone())
}

/// x with v, v with acc, ρ with dρ/dt: the integrator of the continuity-based schemes.
pub fn integrator(p: &FluidParameters) -> Integrator {
    let fluid = p.fluid.as_str();
    let variables = vec![
        Integrated::new(fluid, "x", "v"),
        Integrated::new(fluid, "v", "acc"),
        Integrated::new(fluid, "rho", "arho"),
    ];
    Integrator::new(p.integrator, variables)
}
