//! Weakly compressible SPH (Monaghan 1994, doi:10.1006/jcph.1994.1034): the Tait equation of
//! state (2.1), the continuity equation (2.2), the symmetric pressure gradient (2.34),
//! Morris' laminar viscosity (2.52) and Monaghan's artificial viscosity (α of the case, 0 by
//! default), integrated in x, v and ρ.
//!
//! Groups, in order:
//! 1. `equation of state` (fluid): p and c from ρ (Tait, γ = 7);
//! 2. with walls, `<wall> from the fluid` (each solid set ← fluid): Adami's pressure, the
//!    ghost velocity (no slip), ρ and c by the inverse Tait law;
//! 3. the model's stages;
//! 4. `rates` (fluid ← fluid): continuity, pressure gradient, body force, Morris and
//!    artificial viscosity, the model's term; with the solids as sources, continuity,
//!    pressure gradient, Morris' viscosity against the ghost velocity (no slip) and the
//!    artificial viscosity.
//!
//! Integrated: x with v, v with acc, ρ with arho.

use equations::basic::{
    ContinuityEquation, MonaghanArtificialViscosity, MorrisViscosity, PressureGradient, TaitEquationOfState,
};
use equations::walls::MorrisWallViscosity;
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::integrator::{Integrated, Integrator};
use sph_runtime::solver::Scheme;

use crate::walls::{self, WallDensity};
use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let mut stages =
        vec![Group::new("equation of state", fluid, &[], kernel, (TaitEquationOfState::new(p.rho0, p.c0),)).boxed()];
    stages.extend(walls::stages(p, kernel, WallDensity::Tait));
    stages.extend(model.stages(p, kernel));
    let artificial = MonaghanArtificialViscosity::new(p.artificial_viscosity);
    let rates = Group::new(
        "rates",
        fluid,
        &[fluid],
        kernel,
        (
            ContinuityEquation,
            PressureGradient,
            p.body_force_equation::<D>(),
            MorrisViscosity { nu: p.nu },
            artificial,
            model.rates(p),
        ),
    );
    stages.push(walls::rates(
        rates,
        p,
        (ContinuityEquation, PressureGradient, MorrisWallViscosity { nu: p.nu }, artificial),
        (ContinuityEquation, PressureGradient, artificial),
    ));
    crate::model::with_model(Scheme::new("wcsph", stages, integrator(p), p.time_step.clone()), p, kernel, model)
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
