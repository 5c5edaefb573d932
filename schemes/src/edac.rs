//! EDAC in its transport-velocity form (Ramachandran & Puri 2019,
//! doi:10.1016/j.compfluid.2018.11.023), as PySPH's `EDACScheme` runs internal flows with a
//! background pressure: summation density and the average pressure of Basa, Quinlan &
//! Lastiwka (2009); then the pressure gradient with the average subtracted and the
//! background-pressure term of the transport velocity, the transport-velocity viscosity and
//! artificial stress (Adami, Hu & Adams 2013), and the EDAC pressure evolution (2.94).
//! Integrated in v, the transport velocity v̂ = v + h dv̂/dt, x (with v̂) and p.

use equations::basic::SummationDensity;
use equations::edac::{AveragePressure, EdacPressureEvolution, EdacPressureGradient};
use equations::tvf::{TvfArtificialStress, TvfViscosity};
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::integrator::{Integrated, Integrator};
use sph_runtime::solver::Scheme;

use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let mut stages = vec![Group::new("density", fluid, &[fluid], kernel, (SummationDensity, AveragePressure)).boxed()];
    stages.extend(model.stages(p, kernel));
    stages.push(
        Group::new(
            "rates",
            fluid,
            &[fluid],
            kernel,
            (
                EdacPressureGradient { pb: p.background_pressure },
                TvfViscosity { nu: p.nu },
                TvfArtificialStress,
                EdacPressureEvolution::new(p.c0, p.h),
                model.rates(p),
            ),
        )
        .boxed(),
    );
    Scheme::new("edac", stages, integrator(p, true), p.time_step.clone())
}

/// v with acc, v̂ = v + h acchat, x with v̂, and p with ap when `pressure` is evolved.
pub fn integrator(p: &FluidParameters, pressure: bool) -> Integrator {
    let fluid = p.fluid.as_str();
    let mut variables = vec![
        Integrated::new(fluid, "v", "acc"),
        Integrated::transport(fluid, "vhat", "v", "acchat"),
        Integrated::new(fluid, "x", "vhat"),
    ];
    if pressure {
        variables.push(Integrated::new(fluid, "p", "ap"));
    }
    Integrator::new(p.integrator, variables)
}
