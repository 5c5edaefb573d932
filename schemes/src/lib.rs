//! SPH schemes: ordered equation groups, an integrator and a time-step rule, selectable by
//! name, each with any model that plugs in through [`Model`] (the built-in eddy-viscosity
//! models, or a user's own). One file per scheme, assembled from small functions; each
//! scheme's rustdoc lists its groups and integrated variables.
#![deny(missing_docs)]

mod compiled;
pub mod delta_les;
pub mod delta_plus;
pub mod edac;
pub mod isph;
mod les_model;
pub mod les_sph;
mod model;
mod name;
mod parameters;
mod regularised;
mod turbulence;
pub mod tvf;
mod vorticity_correction;
pub mod walls;
pub mod wcsph;

pub use compiled::{Compiled, Dim, build_named};
pub use isph::{BOUNDED_DENSITY_RELAXATION, PressureEquation, Projection};
pub use les_model::DeltaLesTerms;
pub use model::{Laminar, Model};
pub use name::SchemeName;
pub use parameters::{FluidParameters, WallCondition};
pub use regularised::{Regularised, Smoothing};
pub use turbulence::{EddyViscosity, FilterWidth, SubgridForce, Turbulence, TurbulenceModel};
pub use vorticity_correction::VorticityCorrection;

use equations::turbulence::{McgEddyViscosity, SubgridStressDivergence};
use sph_runtime::Kernel;
use sph_runtime::solver::Scheme;

/// The scheme `name` with `kernel` and the built-in eddy-viscosity model `turbulence`, if
/// any. Check the pair first with [`check`].
pub fn build<const D: usize, K: Kernel<D>>(
    name: SchemeName,
    p: &FluidParameters,
    kernel: K,
    turbulence: Option<&Turbulence>,
) -> Scheme<D> {
    let Some(turbulence) = turbulence else {
        return build_with(name, p, kernel, &Laminar);
    };
    let turbulence = turbulence.clone();
    if turbulence.model == TurbulenceModel::Langevin {
        return turbulence::langevin(build_with(name, p, kernel, &Laminar), &turbulence, p, kernel);
    }
    match turbulence.model.force() {
        Some(SubgridForce::StressDivergence) => {
            build_with(name, p, kernel, &EddyViscosity { turbulence, force: SubgridStressDivergence })
        }
        Some(SubgridForce::MonaghanClearyGingold) => {
            build_with(name, p, kernel, &EddyViscosity { turbulence, force: McgEddyViscosity })
        }
        // Only EDAC evolves the pressure the model diffuses ([`check`] refuses the others);
        // building it for EDAC alone keeps the other schemes from compiling a copy with it.
        Some(SubgridForce::DeltaLes) => match name {
            SchemeName::Edac => edac::scheme(p, kernel, &DeltaLesTerms),
            _ => refused(name, turbulence.model),
        },
        // Likewise the regularised models on the continuity schemes whose particles move at v
        // (one model type for both, so each scheme is compiled once with it).
        None => {
            let model = match turbulence.model {
                TurbulenceModel::SphAlpha => Regularised::sph_alpha(turbulence.epsilon),
                _ => Regularised::sph_epsilon(turbulence.epsilon),
            };
            match name {
                SchemeName::Wcsph => wcsph::scheme(p, kernel, &model),
                SchemeName::DeltaPlus => delta_plus::scheme(p, kernel, &model),
                _ => refused(name, turbulence.model),
            }
        }
    }
}

/// The panic of [`build`] for a pair [`check`] refuses: a caller that skipped the check.
fn refused(name: SchemeName, model: TurbulenceModel) -> ! {
    panic!("the scheme `{name}` cannot take the model `{model}`: `schemes::check` says so")
}

/// The scheme `name` with `kernel` and any `model`: a user's model goes into a built-in
/// scheme through this.
pub fn build_with<const D: usize, K: Kernel<D>, M: Model<D>>(
    name: SchemeName,
    p: &FluidParameters,
    kernel: K,
    model: &M,
) -> Scheme<D> {
    match name {
        SchemeName::Wcsph => wcsph::scheme(p, kernel, model),
        SchemeName::Edac => edac::scheme(p, kernel, model),
        SchemeName::Tvf => tvf::scheme(p, kernel, model),
        SchemeName::DeltaPlus => delta_plus::scheme(p, kernel, model),
        SchemeName::DeltaLes => delta_les::scheme(p, kernel, model),
        SchemeName::LesSph => les_sph::scheme(p, kernel, model),
        SchemeName::Isph => isph::scheme(p, kernel, model),
    }
}

/// Whether scheme `name` can run the flow of `p` (the transport-velocity schemes and
/// δ-LES-SPH take no free surface, δ-LES-SPH no walls) with the turbulence model, and the
/// model has what it needs ([`Turbulence::check`]): an error saying why not, and what it
/// takes.
pub fn check(
    name: SchemeName,
    p: &FluidParameters,
    turbulence: Option<&Turbulence>,
) -> std::result::Result<(), String> {
    if p.free_surface && !name.takes_free_surface() {
        let takes: Vec<&str> = SchemeName::ALL.iter().filter(|s| s.takes_free_surface()).map(|s| s.name()).collect();
        let why = match name {
            SchemeName::DeltaLes => "its particle shifting has no free-surface treatment yet",
            SchemeName::LesSph => "its closure has no free-surface treatment",
            _ => "its background pressure, which the transport velocity needs, would pull the surface apart",
        };
        return Err(format!(
            "the scheme `{name}` cannot run a free surface: {why}; the schemes for free surfaces are {}",
            takes.join(", ")
        ));
    }
    if p.free_surface && name == SchemeName::Isph && p.nu == 0.0 {
        return Err("the scheme `isph` cannot run an inviscid free surface: it has no artificial viscosity, and \
             without one the dam break's front ran ahead and blew up at T = 1.8 (docs/validation.md); give the \
             flow a viscosity (`--re`; δ⁺'s artificial viscosity α = 0.1 is ν = α h c0/8, Re ≈ 90 at nx = 30)"
            .into());
    }
    if !p.solids.is_empty() && !name.takes_walls() {
        let takes: Vec<&str> = SchemeName::ALL.iter().filter(|s| s.takes_walls()).map(|s| s.name()).collect();
        let why = match name {
            SchemeName::LesSph => "its closure has no wall treatment",
            _ => "its particle shifting has no wall treatment",
        };
        return Err(format!(
            "the scheme `{name}` cannot run a flow with walls yet: {why}; the schemes for walls are {}",
            takes.join(", ")
        ));
    }
    let Some(turbulence) = turbulence else {
        return Ok(());
    };
    let models = name.turbulence_models();
    if models.contains(&turbulence.model) {
        return turbulence.check(p);
    }
    let names: Vec<&str> = models.iter().map(|m| m.name()).collect();
    let hint = match turbulence.model {
        TurbulenceModel::DeltaLes => {
            " (δ-LES-SPH's terms diffuse the pressure EDAC evolves: `--scheme edac`; δ-LES-SPH itself is `--scheme delta-les`)"
        }
        TurbulenceModel::SphEpsilon | TurbulenceModel::SphAlpha if !name.moves_particles_at_v() => {
            " (the regularised models move the particles with their smoothed velocity, and this scheme moves them with \
             a velocity of its own: `--scheme wcsph` or `--scheme delta-plus`)"
        }
        _ => "",
    };
    Err(format!(
        "the scheme `{name}` cannot take the turbulence model `{}`: it takes {}{hint}",
        turbulence.model,
        if names.is_empty() { "none".to_string() } else { names.join(", ") }
    ))
}
