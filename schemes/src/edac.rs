//! EDAC in its transport-velocity form (Ramachandran & Puri 2019,
//! doi:10.1016/j.compfluid.2018.11.023), as PySPH's `EDACScheme` runs internal flows with a
//! background pressure: summation density and the average pressure of Basa, Quinlan &
//! Lastiwka (2009); then the pressure gradient with the average subtracted and the
//! background-pressure term of the transport velocity, the transport-velocity viscosity and
//! artificial stress (Adami, Hu & Adams 2013), and the EDAC pressure evolution (2.94).
//!
//! Groups, in order:
//! 1. `density` (fluid ← fluid and solids): summation density (and, without walls, the
//!    average pressure in the same sweep);
//! 2. with walls, `<wall> from the fluid` (each solid set ← fluid): Adami's pressure and the
//!    ghost velocity (no slip), the wall's density staying ρ0; `<wall> volume` (← fluid and
//!    solids): its number density; then `average pressure` (fluid ← fluid and solids), which
//!    takes the walls' new pressure;
//! 3. the model's stages;
//! 4. `rates` (fluid ← fluid): pressure gradient, body force, viscosity, artificial stress,
//!    the EDAC pressure evolution, the model's term; with the solids as sources, the pressure
//!    gradient, the viscosity against the ghost velocity (no slip) and the pressure evolution
//!    (with the walls' pressure and prescribed velocity, as TrixiParticles and PySPH do).
//!
//! Integrated: v with acc, v̂ = v + h dv̂/dt, x with v̂, p with ap. A free surface it cannot
//! take in this form (the background pressure would pull the surface apart): [`crate::check`]
//! refuses it.

use equations::basic::SummationDensity;
use equations::edac::{AveragePressure, EdacPressureEvolution, EdacPressureGradient};
use equations::tvf::{TvfArtificialStress, TvfViscosity};
use equations::walls::TvfWallViscosity;
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::integrator::{Integrated, Integrator};
use sph_runtime::solver::Scheme;

use crate::walls::{self, WallDensity};
use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let all = walls::with_solids(p, &[fluid]);
    let mut stages = if p.solids.is_empty() {
        vec![Group::new("density", fluid, &[fluid], kernel, (SummationDensity, AveragePressure)).boxed()]
    } else {
        let mut stages = vec![Group::new("density", fluid, &all, kernel, (SummationDensity,)).boxed()];
        stages.extend(walls::stages(p, kernel, WallDensity::Constant));
        stages.push(Group::new("average pressure", fluid, &all, kernel, (AveragePressure,)).boxed());
        stages
    };
    stages.extend(model.stages(p, kernel));
    let pressure = EdacPressureGradient { pb: p.background_pressure };
    let evolution = EdacPressureEvolution::new(p.c0, p.h);
    let rates = Group::new(
        "rates",
        fluid,
        &[fluid],
        kernel,
        (
            pressure,
            p.body_force_equation::<D>(),
            TvfViscosity { nu: p.nu },
            TvfArtificialStress,
            evolution,
            model.rates(p),
        ),
    );
    stages.push(walls::rates(rates, p, (pressure, TvfWallViscosity { nu: p.nu }, evolution), (pressure, evolution)));
    crate::model::with_model(Scheme::new("edac", stages, integrator(p, true), p.time_step.clone()), p, kernel, model)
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
