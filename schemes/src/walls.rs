//! The solid walls of a scheme (Adami, Hu & Adams 2012, the generalized wall boundary
//! condition): the stages that give every solid set its pressure, density and ghost velocity
//! from the fluid before the rates, and the choices every scheme makes the same way.

use equations::basic::NumberDensity;
use equations::walls::{
    AdamiGhostVelocity, AdamiWallPressure, InverseLinearEquationOfState, InverseTaitEquationOfState, WallWeight,
};
use sph_runtime::Kernel;
use sph_runtime::dsl::{Equation, EquationList, Group, Nothing, Stage};

use crate::{FluidParameters, WallCondition};

/// What a wall particle's density is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WallDensity {
    /// From its pressure by the inverse Tait law, with its sound speed (WCSPH).
    Tait,
    /// From its pressure by the inverse linear law (δ⁺-SPH).
    Linear,
    /// The case's ρ0, unchanged; its number density V from the fluid and the walls around it
    /// (EDAC and TVF, whose volumes are 1/V).
    Constant,
}

/// For each solid set of `p`, the stage that sets its pressure (with the body force and its
/// own acceleration), its density by `density` and, for no slip, its ghost velocity, from
/// the fluid; none without solids. Run before the rates group, after the fluid's pressure is
/// known.
pub fn stages<const D: usize, K: Kernel<D>>(
    p: &FluidParameters,
    kernel: K,
    density: WallDensity,
) -> Vec<Box<dyn Stage<D>>> {
    let mut stages = Vec::new();
    let pressure = AdamiWallPressure { g: p.body_force::<D>(), ramp: p.body_force_ramp, clip_negative: p.free_surface };
    let all: Vec<&str> = std::iter::once(p.fluid.as_str()).chain(p.solids.iter().map(String::as_str)).collect();
    for solid in &p.solids {
        let tait = InverseTaitEquationOfState::new(p.rho0, p.c0);
        let linear = InverseLinearEquationOfState { rho0: p.rho0, c0: p.c0 };
        let stage = match (p.wall, density) {
            (WallCondition::NoSlip, WallDensity::Tait) => wall(p, solid, kernel, pressure, AdamiGhostVelocity, tait),
            (WallCondition::NoSlip, WallDensity::Linear) => {
                wall(p, solid, kernel, pressure, AdamiGhostVelocity, linear)
            }
            (WallCondition::NoSlip, WallDensity::Constant) => {
                wall(p, solid, kernel, pressure, AdamiGhostVelocity, Nothing)
            }
            (WallCondition::FreeSlip, WallDensity::Tait) => wall(p, solid, kernel, pressure, Nothing, tait),
            (WallCondition::FreeSlip, WallDensity::Linear) => wall(p, solid, kernel, pressure, Nothing, linear),
            (WallCondition::FreeSlip, WallDensity::Constant) => wall(p, solid, kernel, pressure, Nothing, Nothing),
        };
        stages.push(stage);
        if density == WallDensity::Constant {
            stages.push(Group::new(&format!("{solid} volume"), solid, &all, kernel, (NumberDensity,)).boxed());
        }
    }
    stages
}

/// For each solid set of `p` under no slip, the stage that gives it the ghost velocity its
/// viscous term needs (Adami's, from the fluid) and nothing else: for a scheme that imposes
/// the walls' pressure itself (ISPH's Neumann condition); none under free slip.
pub fn ghost_velocity_stages<const D: usize, K: Kernel<D>>(p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
    if p.wall == WallCondition::FreeSlip {
        return Vec::new();
    }
    let name = |solid: &str| format!("{solid} ghost velocity");
    p.solids
        .iter()
        .map(|solid| {
            Group::new(&name(solid), solid, &[p.fluid.as_str()], kernel, (WallWeight, AdamiGhostVelocity)).boxed()
        })
        .collect()
}

/// For each solid set of `p`, the stage that writes its pressure, Adami's extrapolation from
/// the fluid, and nothing else: for a scheme whose forces take the walls' pressure another
/// way (ISPH's mirrored pressure, pair by pair), so that what reads a wall's `p` (a case's
/// diagnostics, the snapshots) sees the wall pressure the fluid's implies.
pub fn pressure_stages<const D: usize, K: Kernel<D>>(p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
    let pressure = AdamiWallPressure { g: p.body_force::<D>(), ramp: p.body_force_ramp, clip_negative: p.free_surface };
    p.solids
        .iter()
        .map(|solid| {
            let name = format!("{solid} pressure");
            Group::new(&name, solid, &[p.fluid.as_str()], kernel, (WallWeight, pressure)).boxed()
        })
        .collect()
}

/// The stage of one solid set: its kernel weight, pressure, ghost velocity and density from
/// the fluid, in one sweep.
fn wall<const D: usize, K: Kernel<D>, G: Equation<D> + 'static, R: Equation<D> + 'static>(
    p: &FluidParameters,
    solid: &str,
    kernel: K,
    pressure: AdamiWallPressure<D>,
    ghost: G,
    density: R,
) -> Box<dyn Stage<D>> {
    Group::new(
        &format!("{solid} from the fluid"),
        solid,
        &[p.fluid.as_str()],
        kernel,
        (WallWeight, pressure, ghost, density),
    )
    .boxed()
}

/// A scheme's rates group with the solids of `p` as further sources: their equations
/// `no_slip` or `free_slip` by the wall condition; the group alone without solids.
pub fn rates<const D: usize, K, E, N, F>(
    rates: Group<D, K, E>,
    p: &FluidParameters,
    no_slip: N,
    free_slip: F,
) -> Box<dyn Stage<D>>
where
    K: Kernel<D>,
    E: EquationList<D> + 'static,
    N: EquationList<D> + 'static,
    F: EquationList<D> + 'static,
{
    let solids = sources(p);
    match (solids.is_empty(), p.wall) {
        (true, _) => rates.boxed(),
        (false, WallCondition::NoSlip) => rates.with_sources(&solids, no_slip).boxed(),
        (false, WallCondition::FreeSlip) => rates.with_sources(&solids, free_slip).boxed(),
    }
}

/// The solid sets of `p`, as the sources of a group.
pub fn sources(p: &FluidParameters) -> Vec<&str> {
    p.solids.iter().map(String::as_str).collect()
}

/// `sources` followed by the solid sets.
pub fn with_solids<'a>(p: &'a FluidParameters, sources: &[&'a str]) -> Vec<&'a str> {
    sources.iter().copied().chain(p.solids.iter().map(String::as_str)).collect()
}
