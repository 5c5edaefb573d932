//! Schemes by name, as the command line gives them.

use std::fmt;
use std::str::FromStr;

use sph_runtime::integrator::IntegratorKind;

use crate::TurbulenceModel;

/// The schemes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SchemeName {
    /// Weakly compressible SPH: Tait equation of state, continuity, symmetric pressure
    /// gradient, Morris viscosity (Monaghan 1994; Morris et al. 1997).
    Wcsph,
    /// Entropically damped artificial compressibility in its transport-velocity form
    /// (Ramachandran & Puri 2019), as PySPH runs internal flows.
    Edac,
    /// The transport-velocity formulation (Adami, Hu & Adams 2013).
    Tvf,
    /// δ⁺-SPH: density diffusion and particle shifting (Sun et al. 2017).
    DeltaPlus,
    /// δ-LES-SPH: δ-SPH with a turbulent viscosity and density diffusivity per particle and
    /// the particles shifted at v + δu (Antuono et al. 2021).
    DeltaLes,
    /// LES-SPH: the Lagrangian LES of Di Mascio et al. 2017, δ-LES-SPH's closure with the
    /// particles moving at v.
    LesSph,
    /// Incompressible SPH: the projection of Cummins & Rudman (1999) and Shao & Lo (2003),
    /// a pressure Poisson equation solved every step.
    Isph,
}

impl SchemeName {
    /// Every scheme.
    pub const ALL: [SchemeName; 7] = [
        SchemeName::Wcsph,
        SchemeName::Edac,
        SchemeName::Tvf,
        SchemeName::DeltaPlus,
        SchemeName::DeltaLes,
        SchemeName::LesSph,
        SchemeName::Isph,
    ];

    /// The turbulence models the scheme takes: every eddy-viscosity model and k-ε on every
    /// weakly compressible scheme, since each adds a stage before the momentum group and one
    /// force term to it (k-ε its transport after the step as well); none on
    /// δ-LES-SPH and LES-SPH, which are turbulence models themselves (a second eddy viscosity
    /// would count the subgrid stress twice); δ-LES-SPH's terms (`delta-les`) on EDAC alone,
    /// the one scheme that evolves the pressure they diffuse; SPH-ε and SPH-α on the schemes whose
    /// particles move at v and whose density follows continuity ([`Self::moves_particles_at_v`]);
    /// the eddy-viscosity models on ISPH (Gotoh et al. 2004's wall-damped Smagorinsky, Shao &
    /// Gotoh 2005's Smagorinsky), whose force goes into its predictor.
    pub fn turbulence_models(self) -> &'static [TurbulenceModel] {
        use TurbulenceModel::*;
        const EDAC: [TurbulenceModel; 10] =
            [MixingLength, Smagorinsky, Sps, WallSmagorinsky, Wale, Sigma, SmagMcg, DeltaLes, KEpsilon, Langevin];
        const EDDY_VISCOSITY: [TurbulenceModel; 7] =
            [MixingLength, Smagorinsky, Sps, WallSmagorinsky, Wale, Sigma, SmagMcg];
        const TVF: [TurbulenceModel; 9] =
            [MixingLength, Smagorinsky, Sps, WallSmagorinsky, Wale, Sigma, SmagMcg, KEpsilon, Langevin];
        const CONTINUITY: [TurbulenceModel; 11] = [
            MixingLength,
            Smagorinsky,
            Sps,
            WallSmagorinsky,
            Wale,
            Sigma,
            SmagMcg,
            SphEpsilon,
            SphAlpha,
            KEpsilon,
            Langevin,
        ];
        match self {
            SchemeName::DeltaLes | SchemeName::LesSph => &[],
            SchemeName::Edac => &EDAC,
            SchemeName::Tvf => &TVF,
            SchemeName::Isph => &EDDY_VISCOSITY,
            SchemeName::Wcsph | SchemeName::DeltaPlus => &CONTINUITY,
        }
    }

    /// True when the scheme's particles move at v (x integrated with v), so that a model may
    /// move them with a velocity of its own ([`Model::added_advection`](crate::Model::added_advection)):
    /// wcsph, delta-plus and les-sph. EDAC, TVF and δ-LES-SPH move them with their
    /// transport or shifting velocity.
    pub fn moves_particles_at_v(self) -> bool {
        matches!(self, SchemeName::Wcsph | SchemeName::DeltaPlus | SchemeName::LesSph)
    }

    /// True when the scheme runs flows with walls: all but δ-LES-SPH, whose shifting has no
    /// wall treatment yet, and LES-SPH, whose closure has none.
    pub fn takes_walls(self) -> bool {
        !matches!(self, SchemeName::DeltaLes | SchemeName::LesSph)
    }

    /// The integrator the scheme runs with unless told otherwise: RK4 for δ-LES-SPH (its
    /// paper's) and LES-SPH, Euler for ISPH (its fractional step), PEC (PySPH's) for the
    /// others.
    pub fn default_integrator(self) -> IntegratorKind {
        match self {
            SchemeName::DeltaLes | SchemeName::LesSph => IntegratorKind::Rk4,
            SchemeName::Isph => IntegratorKind::Euler,
            _ => IntegratorKind::Pec,
        }
    }

    /// True when the scheme runs with the integrator `kind`: ISPH's projection is a
    /// fractional step of its own (predictor, pressure, correction) and takes Euler only;
    /// every other scheme takes every integrator.
    pub fn takes_integrator(self, kind: IntegratorKind) -> bool {
        self != SchemeName::Isph || kind == IntegratorKind::Euler
    }

    /// True when the scheme runs flows with a free surface (its pressure may fall to zero at
    /// the surface): the continuity schemes and ISPH (p = 0 on the surface particles). EDAC
    /// here is its transport-velocity form for internal flows, and TVF needs its background
    /// pressure.
    pub fn takes_free_surface(self) -> bool {
        matches!(self, SchemeName::Wcsph | SchemeName::DeltaPlus | SchemeName::Isph)
    }

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            SchemeName::Wcsph => "wcsph",
            SchemeName::Edac => "edac",
            SchemeName::Tvf => "tvf",
            SchemeName::DeltaPlus => "delta-plus",
            SchemeName::DeltaLes => "delta-les",
            SchemeName::LesSph => "les-sph",
            SchemeName::Isph => "isph",
        }
    }
}

impl fmt::Display for SchemeName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for SchemeName {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name(s, &SchemeName::ALL, SchemeName::name, "scheme", "the schemes are")
    }
}

/// The choice of `all` called `s` on the command line, or the error naming `what` it is
/// and listing the choices after `listing` ("the schemes are").
pub(crate) fn by_name<T: Copy>(
    s: &str,
    all: &[T],
    name: fn(T) -> &'static str,
    what: &str,
    listing: &str,
) -> Result<T, String> {
    all.iter().copied().find(|&choice| name(choice) == s).ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(|&choice| name(choice)).collect();
        format!("unknown {what} `{s}`: {listing} {}", names.join(", "))
    })
}
