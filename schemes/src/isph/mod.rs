//! Incompressible SPH: the projection scheme of Cummins & Rudman (1999,
//! doi:10.1006/jcph.1999.6246) and Shao & Lo (2003, doi:10.1016/S0309-1708(03)00030-7), as the
//! survey's ISPH LES papers run it (§2.2.1: Gotoh et al. 2004, Shao & Gotoh 2005), following
//! `../shared/formulas/models.md` §9:
//!
//! 1. predictor, at the positions rⁿ: u* = uⁿ + Δt (ν∇²u + (1/ρ)∇·τ + f), r* = rⁿ + Δt u*;
//! 2. at r*, the pressure Poisson equation ∇·(∇p/ρ) = (∇·u*)/Δt (divergence-free) or
//!    (ρ0 − ρ*)/(ρ0 Δt²) with ρ* summed at r* (density-invariant), [`PressurePoisson`];
//! 3. correction u^{n+1} = u* − Δt ∇p/ρ with the symmetric pressure gradient (survey (2.34),
//!    written into `acc`, which the predictor's forces are done with);
//! 4. positions r^{n+1} = r* + Δt (u^{n+1} − u*) = rⁿ + Δt u^{n+1} (Wang & Liu 2020's form of
//!    step 4; Gotoh 2004 average uⁿ and u^{n+1} instead);
//! 5. the particles shifted down their concentration gradient, Sun et al. 2017's δ⁺ shift as
//!    strong as Skillen et al.'s (2013) Fickian one ([`SHIFT_PER_STEP`]), the velocity carried
//!    to the new position by its Taylor expansion
//!    (Xu, Stansby & Laurence 2009). Without it the projection does not keep the particles in
//!    order: the Taylor–Green vortex lost its accuracy by t = 0.3 (as PySPH's ISPH example
//!    says, "only works with --shift-freq=1"); without the carried velocity its L1 error at
//!    nx = 50 was larger (docs/validation.md).
//!
//! Groups, in order: with walls under no slip, `<wall> ghost velocity` (each solid set ←
//! fluid: Adami's); the model's stages; `predictor` (fluid ← fluid): the acceleration from
//! zero, body force, Morris' viscosity (Shao & Gotoh 2005's viscous term for a constant ν),
//! the model's term, and with the solids as sources Morris' viscosity against the ghost
//! velocity. The Euler integrator then takes v to u* and x to r*, and after the step:
//! `density` (density-invariant; ← fluid and solids) or `divergence` (divergence-free; the
//! fluid's own, with the number density over fluid and solids when relaxed), with a free
//! surface `free surface` (← fluid and solids: λ, which marks the surface particles, and the
//! correction matrix), `pressure` (the walls' Neumann condition in its right-hand side, the
//! surface's p = 0, [`PressurePoisson`]), with walls `<wall> pressure` (Adami's
//! extrapolation into the walls' `p`, for the diagnostics and snapshots that read it: the
//! forces take the mirrored pressure), `pressure gradient`, with walls `wall pressure
//! gradient` (fluid ← solids: the mirrored wall pressure), with a free surface `surface
//! pressure gradient` and `surface pressure force` (the renormalised gradient at the surface
//! particles, [`SurfacePressureForce`]), `correction` (fluid), which moves the particles,
//! `shift` (fluid ← fluid and solids, which complete the concentration: the shift and the
//! velocity gradient), with a free surface `free-surface shifting` (δ⁺'s: none on the
//! surface, along it near it) and `shifting`.
//!
//! A free surface takes a viscosity ([`crate::check`]): the scheme has no artificial one, and
//! the inviscid dam break's front ran ahead and blew up (docs/validation.md).
//!
//! No sound speed limits the step: [`time_step`] is the CFL, viscous and force limits of an
//! incompressible flow. The density stays ρ0 in the divergence-free form; the
//! density-invariant form keeps the summation density at r*.

mod pressure_poisson;

use std::fmt;
use std::str::FromStr;

use equations::basic::{MorrisViscosity, NumberDensity, PressureGradient, SummationDensity};
use equations::delta::{DeltaPlusShifting, FreeSurfaceIndicator, FreeSurfaceShifting};
use equations::gradient::{CorrectedKernelGradient, CorrectionMatrix, PressureFieldGradient, VelocityGradient};
use equations::isph::{
    ProjectVelocity, ResetAcceleration, ShiftWithVelocity, SurfacePressureForce, VelocityDivergence,
    WallVelocityDivergence,
};
use equations::walls::{MirrorWallPressureFieldGradient, MirrorWallPressureGradient, MorrisWallViscosity};
use sph_runtime::Kernel;
use sph_runtime::dsl::{Group, Nothing};
use sph_runtime::integrator::{Integrated, Integrator, IntegratorKind};
use sph_runtime::solver::{Scheme, TimeStep};

pub use pressure_poisson::{PressurePoisson, VELOCITY_DIVERGENCE, lattice_number_density};

use crate::name::by_name;
use crate::walls;
use crate::{FluidParameters, Model};

/// The right-hand side of the pressure equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PressureEquation {
    /// ∇·(∇p/ρ) = (∇·u*)/Δt: the corrected velocity is divergence-free (Cummins & Rudman 1999).
    #[default]
    DivergenceFree,
    /// ∇·(∇p/ρ*) = (ρ0 − ρ*)/(ρ0 Δt²): the density at the new positions returns to ρ0
    /// (Shao & Lo 2003; Gotoh et al. 2004).
    DensityInvariant,
}

impl PressureEquation {
    /// Both forms.
    pub const ALL: [PressureEquation; 2] = [PressureEquation::DivergenceFree, PressureEquation::DensityInvariant];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            PressureEquation::DivergenceFree => "divergence-free",
            PressureEquation::DensityInvariant => "density-invariant",
        }
    }
}

impl fmt::Display for PressureEquation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for PressureEquation {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name(s, &PressureEquation::ALL, PressureEquation::name, "pressure equation", "the forms are")
    }
}

/// How the projection solves for the pressure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// The right-hand side.
    pub equation: PressureEquation,
    /// The conjugate gradient stops once ‖b − A p‖ ≤ `tolerance` ‖b‖.
    pub tolerance: f64,
    /// ... or after this many iterations (counted unconverged in the summary).
    pub max_iterations: usize,
    /// α of the divergence-free form relaxed toward density invariance (Asai et al. 2012,
    /// doi:10.1155/2012/139583): the right-hand side (∇·u*)/Δt + α (n₀ − n*)/(n₀ Δt²), n* the
    /// number density Σ_j W_ij at r* (fluid and walls) and n₀ that of the undisturbed lattice;
    /// 0 for Cummins & Rudman's form alone; `None` for [`Projection::relaxation`]'s choice by
    /// the flow.
    pub density_relaxation: Option<f64>,
}

/// The density relaxation of a flow bounded by walls or a free surface unless told
/// otherwise. Without it the cavity's particles drifted into the lower half and left the
/// corner under the lid half empty, its centre lines several times further from Ghia's
/// (docs/validation.md).
pub const BOUNDED_DENSITY_RELAXATION: f64 = 0.05;

impl Projection {
    /// The density relaxation α of the flow `p`: the one given, or
    /// [`BOUNDED_DENSITY_RELAXATION`] where walls or a free surface bound the fluid and 0 in
    /// a periodic box, where the summation density of the strained lattice is off ρ0 while the
    /// flow is incompressible (on the Taylor–Green vortex α = 0.01 doubled the velocity error).
    pub fn relaxation(&self, p: &FluidParameters) -> f64 {
        let bounded = !p.solids.is_empty() || p.free_surface;
        self.density_relaxation.unwrap_or(if bounded { BOUNDED_DENSITY_RELAXATION } else { 0.0 })
    }
}

impl Default for Projection {
    /// Divergence-free, to a relative residual of 10⁻⁸ in at most 2000 iterations.
    fn default() -> Self {
        Projection {
            equation: PressureEquation::DivergenceFree,
            tolerance: 1e-8,
            max_iterations: 2000,
            density_relaxation: None,
        }
    }
}

/// The step of an incompressible scheme: the smallest of the CFL limit 0.25 h/U, the viscous
/// limit 0.125 h²/ν and the force limit 0.25 √(h/|g|) (the factors of the weakly
/// compressible schemes without the sound speed), U the flow's velocity scale.
pub fn time_step(p: &FluidParameters) -> f64 {
    let mut dt = 0.25 * p.h / p.velocity_scale;
    if p.nu > 0.0 {
        dt = dt.min(0.125 * p.h * p.h / p.nu);
    }
    let g = p.body_force.iter().map(|g| g * g).sum::<f64>().sqrt();
    if g > 0.0 {
        dt = dt.min(0.25 * (p.h / g).sqrt());
    }
    dt
}

/// The shift's strength: δ⁺'s CFL · Ma taken as `SHIFT_PER_STEP` · UΔt/h, so that
/// δr = −2hUΔt Σ_j [1 + R(W_ij/W(Δx))ⁿ] ∇_i W_ij 𝒱_j: Skillen et al.'s (Comput. Methods
/// Appl. Mech. Engrg. 265, 2013) Fickian shift D = A h U Δt with their A = 2. With 1 (δ⁺'s
/// own UΔt/h) the Taylor–Green vortex at h = Δx blew up by t = 0.15, and at h = 1.2 Δx its L1
/// error was 0.016 where 0.5 gives 0.012 at h = Δx (docs/validation.md).
pub const SHIFT_PER_STEP: f64 = 0.5;

/// Below this λ of [`FreeSurfaceIndicator`] a particle is on the free surface: p = 0.
pub const FREE_SURFACE: f64 = 0.75;

/// The scheme.
pub fn scheme<const D: usize, K: Kernel<D>, M: Model<D>>(p: &FluidParameters, kernel: K, model: &M) -> Scheme<D> {
    let fluid = p.fluid.as_str();
    let all = walls::with_solids(p, &[fluid]);
    let mut stages = walls::ghost_velocity_stages(p, kernel);
    stages.extend(model.stages(p, kernel));
    let predictor = Group::new(
        "predictor",
        fluid,
        &[fluid],
        kernel,
        (ResetAcceleration, p.body_force_equation::<D>(), MorrisViscosity { nu: p.nu }, model.rates(p)),
    );
    stages.push(walls::rates(predictor, p, (MorrisWallViscosity { nu: p.nu },), (Nothing,)));
    let variables = vec![Integrated::new(fluid, "v", "acc"), Integrated::new(fluid, "x", "v")];
    let integrator = Integrator::new(IntegratorKind::Euler, variables);
    let mut scheme = Scheme::new("isph", stages, integrator, TimeStep::Fixed(time_step(p)));
    // The walls complete the divergence (the flux through them, less the body force's part,
    // which the Neumann condition holds), the density and the particle concentration of the
    // shift.
    let solids = walls::sources(p);
    let wall_divergence = WallVelocityDivergence { g: p.body_force::<D>(), ramp: p.body_force_ramp };
    let right_hand_side = match p.projection.equation {
        PressureEquation::DivergenceFree if p.projection.relaxation(p) > 0.0 => {
            Group::new("divergence", fluid, &[fluid], kernel, (VelocityDivergence, NumberDensity))
                .with_sources(&solids, (wall_divergence, NumberDensity))
                .boxed()
        }
        PressureEquation::DivergenceFree => Group::new("divergence", fluid, &[fluid], kernel, (VelocityDivergence,))
            .with_sources(&solids, (wall_divergence,))
            .boxed(),
        PressureEquation::DensityInvariant => Group::new("density", fluid, &all, kernel, (SummationDensity,)).boxed(),
    };
    let projection = Projection { density_relaxation: Some(p.projection.relaxation(p)), ..p.projection };
    let mut pressure = PressurePoisson::new(fluid, kernel, projection, p.rho0)
        .with_walls(&solids, &p.body_force, p.body_force_ramp)
        .with_lattice::<D>(p.dx, p.h);
    if p.free_surface {
        pressure = pressure.with_free_surface(FREE_SURFACE);
    }
    // The shift per unit time, U/(2h) for δ⁺'s CFL · Ma: see `SHIFT_PER_STEP`.
    let shifting = DeltaPlusShifting::new(&kernel, p.dx, p.h, SHIFT_PER_STEP * p.velocity_scale / p.h, 1.0);
    scheme.post_step.push(right_hand_side);
    if p.free_surface {
        scheme
            .post_step
            .push(Group::new("free surface", fluid, &all, kernel, (FreeSurfaceIndicator, CorrectionMatrix)).boxed());
    }
    scheme.post_step.push(Box::new(pressure));
    // The walls' pressure for what reads it (the forces take the mirrored one).
    scheme.post_step.extend(walls::pressure_stages(p, kernel));
    scheme.post_step.push(Group::new("pressure gradient", fluid, &[fluid], kernel, (PressureGradient,)).boxed());
    if !solids.is_empty() {
        let mirror = MirrorWallPressureGradient { g: p.body_force::<D>(), ramp: p.body_force_ramp };
        scheme.post_step.push(Group::new("wall pressure gradient", fluid, &solids, kernel, (mirror,)).boxed());
    }
    if p.free_surface {
        let gradient = MirrorWallPressureFieldGradient { g: p.body_force::<D>(), ramp: p.body_force_ramp };
        scheme.post_step.push(
            Group::new(
                "surface pressure gradient",
                fluid,
                &[fluid],
                kernel,
                (CorrectedKernelGradient, PressureFieldGradient),
            )
            .with_sources(&solids, (CorrectedKernelGradient, gradient))
            .boxed(),
        );
        let force = SurfacePressureForce { surface: FREE_SURFACE };
        scheme.post_step.push(Group::new("surface pressure force", fluid, &[], kernel, (force,)).boxed());
    }
    scheme.post_step.extend([
        Group::new("correction", fluid, &[], kernel, (ProjectVelocity,)).update_nnps(true).boxed(),
        Group::new("shift", fluid, &all, kernel, (shifting, VelocityGradient)).boxed(),
    ]);
    if p.free_surface {
        let filter = FreeSurfaceShifting::default();
        scheme.post_step.push(Group::new("free-surface shifting", fluid, &[], kernel, (filter,)).boxed());
    }
    scheme.post_step.push(Group::new("shifting", fluid, &[], kernel, (ShiftWithVelocity,)).update_nnps(true).boxed());
    crate::model::with_model(scheme, p, kernel, model)
}
