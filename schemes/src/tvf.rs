//! The transport-velocity formulation (Adami, Hu & Adams 2013, doi:10.1016/j.jcp.2013.01.043;
//! survey's mSPH, 2.14-2.18): summation density (2.15), the linear equation of state
//! p = c0²(ρ − ρ0) (2.16), then the pressure gradient with the background pressure's term
//! for the transport velocity (2.18, errata: denominator ρ_i + ρ_j), the viscosity and the
//! artificial stress. Integrated in v, v̂ = v + h dv̂/dt and x (with v̂).

use equations::basic::{LinearEquationOfState, SummationDensity};
use equations::tvf::{TvfArtificialStress, TvfPressureGradient, TvfViscosity};
use sph_runtime::Kernel;
use sph_runtime::dsl::Group;
use sph_runtime::solver::Scheme;

use crate::{FluidParameters, Model};

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let mut stages = vec![
        Group::new("density", fluid, &[fluid], kernel, (SummationDensity,)).boxed(),
        Group::new("equation of state", fluid, &[], kernel, (LinearEquationOfState::new(p.rho0, p.c0),)).boxed(),
    ];
    stages.extend(model.stages(p, kernel));
    stages.push(
        Group::new(
            "rates",
            fluid,
            &[fluid],
            kernel,
            (
                TvfPressureGradient { pb: p.background_pressure },
                TvfViscosity { nu: p.nu },
                TvfArtificialStress,
                model.rates(p),
            ),
        )
        .boxed(),
    );
    Scheme::new("tvf", stages, crate::edac::integrator(p, false), p.time_step.clone())
}
