//! The transport-velocity formulation (Adami, Hu & Adams 2013, doi:10.1016/j.jcp.2013.01.043;
//! survey's mSPH, 2.14-2.18): summation density (2.15), the linear equation of state
//! p = c0²(ρ − ρ0) (2.16), then the pressure gradient with the background pressure's term
//! for the transport velocity (2.18, errata: denominator ρ_i + ρ_j), the viscosity and the
//! artificial stress.
//!
//! Groups, in order:
//! 1. `density` (fluid ← fluid and solids): summation density and number density;
//! 2. `equation of state` (fluid);
//! 3. with walls, `<wall> from the fluid` (each solid set ← fluid): Adami's pressure and the
//!    ghost velocity (no slip), the wall's density staying ρ0; `<wall> volume` (← fluid and
//!    solids): its number density;
//! 4. the model's stages;
//! 5. `rates` (fluid ← fluid): pressure gradient with the background pressure, body force,
//!    viscosity, artificial stress, the model's term; with the solids as sources, the
//!    pressure gradient and the viscosity against the ghost velocity (no slip).
//!
//! Integrated: v with acc, v̂ = v + h dv̂/dt, x with v̂. A free surface it cannot take (the
//! background pressure would pull the surface apart): [`crate::check`] refuses it.

use equations::basic::{LinearEquationOfState, SummationDensity};
use equations::tvf::{TvfArtificialStress, TvfPressureGradient, TvfViscosity};
use equations::walls::TvfWallViscosity;
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::solver::Scheme;

use crate::walls::{self, WallDensity};
use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let all = walls::with_solids(p, &[fluid]);
    let mut stages = vec![
        Group::new("density", fluid, &all, kernel, (SummationDensity,)).boxed(),
        Group::new("equation of state", fluid, &[], kernel, (LinearEquationOfState::new(p.rho0, p.c0),)).boxed(),
    ];
    stages.extend(walls::stages(p, kernel, WallDensity::Constant));
    stages.extend(model.stages(p, kernel));
    let pressure = TvfPressureGradient { pb: p.background_pressure };
    let rates = Group::new(
        "rates",
        fluid,
        &[fluid],
        kernel,
        (pressure, p.body_force_equation::<D>(), TvfViscosity { nu: p.nu }, TvfArtificialStress, model.rates(p)),
    );
    stages.push(walls::rates(rates, p, (pressure, TvfWallViscosity { nu: p.nu }), (pressure,)));
    let scheme = Scheme::new("tvf", stages, crate::edac::integrator(p, false), p.time_step.clone());
    crate::model::with_model(scheme, p, kernel, model)
}
