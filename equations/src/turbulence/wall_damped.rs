use sph_runtime::prelude::*;

use super::strain::strain_rate_magnitude;

/// Gotoh, Shibahara & Sakai's wall-damped Smagorinsky eddy viscosity (Gotoh et al. 2004),
/// survey eqs. (2.24)-(2.25):
///
/// ν_t = min(C_s Δ, κ d_wall)² |S|, |S| = √(2 S:S), C_s = 0.1, κ = 0.4,
///
/// with d_wall the distance to the nearest wall particle ([`WallDistance`]). Far from walls
/// it is the Smagorinsky model; near one the length shrinks with the distance, as a mixing
/// length does in the log layer. The survey writes Δ = Δx, the particle spacing.
///
/// Writes `nut` in `post_loop` from `gradv` and `wall_distance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallDampedSmagorinsky {
    /// The Smagorinsky constant C_s.
    pub cs: f64,
    /// The von Kármán constant κ.
    pub kappa: f64,
    /// The filter width Δ.
    pub delta: f64,
}

impl WallDampedSmagorinsky {
    /// Gotoh et al.'s constants C_s = 0.1, κ = 0.4, with filter width `delta`.
    pub fn new(delta: f64) -> Self {
        WallDampedSmagorinsky { cs: 0.1, kappa: 0.4, delta }
    }

    /// ν_t for the velocity gradient `gradv` at distance `wall_distance` from the wall.
    pub fn eddy_viscosity<const D: usize>(&self, gradv: &Tensor<D>, wall_distance: f64) -> f64 {
        let length = (self.cs * self.delta).min(self.kappa * wall_distance);
        length * length * strain_rate_magnitude(gradv)
    }
}

#[equation]
impl WallDampedSmagorinsky {
    fn post_loop(&self, d_gradv: Tensor<D>, d_wall_distance: f64, d_nut: &mut f64) {
        *d_nut = self.eddy_viscosity(&d_gradv, d_wall_distance);
    }
}

/// The distance from each particle to the wall's surface, d_wall of (2.24): the distance to
/// the nearest wall particle less `surface`, the depth of the wall's first layer of particles
/// under its surface (Δx/2 for walls in layers of spacing Δx, as SPHinXsys measures it), or
/// `beyond` when no wall particle is within the search radius.
///
/// Run on the fluid with the wall set as source; with no source it leaves `beyond` (take the
/// search radius). Walls beyond the search radius are not seen, and that loses nothing: the
/// wall length κ d_wall is shorter than C_s Δ only within C_s Δ/κ = Δ/4 of a wall, well
/// inside the support.
///
/// That is also why the damping never acts on a particle discretisation at the survey's
/// constants: the first fluid particles sit Δx/2 from the surface, where κ d_wall = 0.2 Δx
/// exceeds C_s Δ = 0.1 Δx (0.13 Δx with Δ = h = 1.3 Δx), so the model is Smagorinsky's at
/// every particle unless Δ ≥ 2Δx (docs/validation.md).
///
/// Writes `wall_distance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallDistance {
    /// The distance reported when no wall particle is within the search radius.
    pub beyond: f64,
    /// The depth of the wall's first layer of particles under its surface.
    pub surface: f64,
}

#[equation]
impl WallDistance {
    fn initialize(&self, d_wall_distance: &mut f64) {
        *d_wall_distance = self.beyond;
    }

    fn interact(&self, d_wall_distance: &mut f64, rij: f64) {
        *d_wall_distance = d_wall_distance.min((rij - self.surface).max(0.0));
    }
}
