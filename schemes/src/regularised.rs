//! The regularised models (survey §2.5): the particles move with a smoothed velocity v̂ and
//! the momentum takes the smoothing stress of the particle Lagrangian. On wcsph and
//! delta-plus (the continuity schemes whose particles move at v):
//!
//! - SPH-ε, `--turbulence sph-eps --epsilon E` (Monaghan 2011,
//!   doi:10.1016/j.euromechflu.2011.04.002, and 2017, doi:10.1016/j.euromechflu.2017.03.011;
//!   (2.117-2.120)): v̂ explicit, one sweep;
//! - SPH-α, `--turbulence sph-alpha --epsilon E` (Monaghan 2002,
//!   doi:10.1046/j.1365-8711.2002.05678.x): v̂ the SPH inverse of the Helmholtz operator,
//!   iterated to convergence each evaluation.
//!
//! A stage computes the smoothing velocity v̂ − v, the rates group takes the smoothing stress
//! and continuity at v̂, and the particles move with v̂. The dissipation is the scheme's
//! (Morris' viscosity, and Monaghan's artificial viscosity with α of the case, (2.119) with
//! the errata's denominator, on wcsph). The smoothing and its stress act between fluid
//! particles only: near a wall a particle's v̂ is smoothed over fewer neighbours.

use equations::regularised::{ImplicitSmoothing, SmoothedVelocity, SmoothingRates};
use sph_runtime::Kernel;
use sph_runtime::dsl::{Group, Stage};

use crate::{FluidParameters, Model};

/// How v̂ follows from v.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Smoothing {
    /// SPH-ε: v̂ = v + ε Σ_j (m_j/ρ0)(v_j − v_i) W_ij.
    Explicit,
    /// SPH-α: v̂ = v + ε Σ_j (m_j/ρ0)(v̂_j − v̂_i) W_ij, solved by Jacobi iteration.
    Implicit,
}

/// A regularised model with smoothing ε ∈ [0, 1]: 0 is the scheme itself, bit for bit.
#[derive(Debug, Clone, Copy)]
pub struct Regularised {
    /// Explicit (SPH-ε) or implicit (SPH-α).
    pub smoothing: Smoothing,
    /// The smoothing ε.
    pub epsilon: f64,
}

impl Regularised {
    /// The iterates SPH-α's smoothing may take; it contracts by about ε/(1 + ε) ≤ ½ per
    /// iterate ([`ImplicitSmoothing`]), so 60 reach 1e-18 of the first change.
    pub const MAX_ITERATIONS: usize = 60;

    /// SPH-ε with smoothing `epsilon`.
    pub fn sph_epsilon(epsilon: f64) -> Self {
        Regularised { smoothing: Smoothing::Explicit, epsilon }
    }

    /// SPH-α with smoothing `epsilon`.
    pub fn sph_alpha(epsilon: f64) -> Self {
        Regularised { smoothing: Smoothing::Implicit, epsilon }
    }
}

impl<const D: usize> Model<D> for Regularised {
    type Rates = SmoothingRates;

    fn name(&self) -> String {
        match self.smoothing {
            Smoothing::Explicit => "sph-eps".into(),
            Smoothing::Implicit => "sph-alpha".into(),
        }
    }

    /// `smoothed velocity` (fluid ← fluid): v̂ − v, explicit (2.117) or iterated until no v̂
    /// changes by more than 1e-10 U.
    fn stages<K: Kernel<D>>(&self, p: &FluidParameters, kernel: K) -> Vec<Box<dyn Stage<D>>> {
        let (fluid, epsilon, rho0) = (p.fluid.as_str(), self.epsilon, p.rho0);
        let group = match self.smoothing {
            Smoothing::Explicit => {
                Group::new("smoothed velocity", fluid, &[fluid], kernel, (SmoothedVelocity { epsilon, rho0 },)).boxed()
            }
            Smoothing::Implicit => {
                let tolerance = 1e-10 * p.velocity_scale.max(f64::MIN_POSITIVE);
                let smoothing = ImplicitSmoothing { epsilon, rho0, tolerance };
                Group::new("smoothed velocity", fluid, &[fluid], kernel, (smoothing,))
                    .iterate(1, Self::MAX_ITERATIONS)
                    .boxed()
            }
        };
        vec![group]
    }

    fn rates(&self, p: &FluidParameters) -> SmoothingRates {
        match self.smoothing {
            Smoothing::Explicit => SmoothingRates::sph_epsilon(self.epsilon, p.rho0),
            Smoothing::Implicit => SmoothingRates::sph_alpha(self.epsilon, p.rho0),
        }
    }

    /// The particles move with v̂ = v + `vsmooth` (2.120).
    fn added_advection(&self) -> Option<&'static str> {
        Some("vsmooth")
    }
}
