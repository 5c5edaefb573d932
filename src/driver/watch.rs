//! Warnings for results that run on but are wrong: kinetic energy that grows where nothing
//! puts energy in, and a density that leaves what a weakly compressible fluid allows. Looked
//! at on every diagnostics row; each warning is said once, during the run, and kept for the
//! summary's `warnings`.

use sph_runtime::dsl::System;
use sph_runtime::particles::names;

use crate::case::Fluid;

/// The growth of the kinetic energy over its value at the start that is flagged when nothing
/// puts energy in: 1 %, above the exchange with the compressional energy of a weakly
/// compressible start (Ma² ≈ 1 % at c0 = 10 U) being far smaller in practice.
const ENERGY_GROWTH: f64 = 0.01;

/// The density change |ρ/ρ0 − 1| past which a weakly compressible fluid is no longer nearly
/// incompressible: ten times the 1 % that c0 = 10 U is chosen for.
const DENSITY_CHANGE: f64 = 0.1;

/// What a run is watched for.
pub struct Watch {
    /// Something puts energy in: a body force, a forcing, moving bodies or walls.
    energy_input: bool,
    initial_energy: Option<f64>,
    /// The growth that counts: [`ENERGY_GROWTH`] of the start, and at least 10⁻⁶ of ½MU².
    floor: f64,
    rho0: f64,
    /// The scheme integrates the density (continuity): its bounds are watched.
    density_integrated: bool,
    free_surface: bool,
    energy_warned: bool,
    density_warned: bool,
}

impl Watch {
    /// A watch over the case's `fluid` in `system` as it starts; `moving_bodies` when the case
    /// prescribes motions, `density_integrated` when the scheme integrates the density (a
    /// summed density counts particles, and is not watched).
    pub fn new<const D: usize>(
        fluid: &Fluid,
        system: &System<D>,
        moving_bodies: bool,
        density_integrated: bool,
    ) -> Self {
        let moving_walls = fluid.solids.iter().any(|name| {
            let set = system.particles().get(name).ok();
            set.and_then(|s| s.vector(names::VELOCITY).ok()).is_some_and(|v| v.iter().any(|v| v.norm() > 0.0))
        });
        let mass: f64 = system
            .particles()
            .get(&fluid.set)
            .ok()
            .and_then(|s| s.scalar(names::MASS).ok().map(|m| m.iter().sum()))
            .unwrap_or(0.0);
        Watch {
            energy_input: moving_bodies
                || moving_walls
                || fluid.forcing.is_some()
                || fluid.body_force.iter().any(|g| *g != 0.0),
            initial_energy: None,
            floor: 1e-6 * 0.5 * mass * fluid.velocity_scale * fluid.velocity_scale,
            rho0: fluid.rho0,
            density_integrated,
            free_surface: fluid.free_surface,
            energy_warned: false,
            density_warned: false,
        }
    }

    /// Watches a restarted run against the kinetic energy at the start of the run it continues.
    pub fn started_with(&mut self, kinetic_energy: f64) {
        self.initial_energy = Some(kinetic_energy);
    }

    /// The warnings that the fluid's state at step `step`, time `t`, with kinetic energy
    /// `kinetic_energy`, raises for the first time.
    pub fn look<const D: usize>(
        &mut self,
        system: &System<D>,
        fluid: &str,
        kinetic_energy: f64,
        step: u64,
        t: f64,
    ) -> Vec<String> {
        let mut warnings = Vec::new();
        let initial = *self.initial_energy.get_or_insert(kinetic_energy);
        if !self.energy_input && !self.energy_warned && kinetic_energy > initial * (1.0 + ENERGY_GROWTH) + self.floor {
            self.energy_warned = true;
            warnings.push(format!(
                "the kinetic energy grew to {:.4} times its initial value by t = {t} (step {step}), though nothing \
                 puts energy into this case: the run is unstable (try a smaller --dt, or another scheme)",
                kinetic_energy / initial.max(f64::MIN_POSITIVE)
            ));
        }
        if self.density_integrated
            && !self.density_warned
            && let Some((particle, rho)) = self.out_of_bounds(system, fluid)
        {
            self.density_warned = true;
            warnings.push(format!(
                "the density of particle {particle} of set `{fluid}` is {rho:.4e} at t = {t} (step {step}), {:+.1} % \
                 off ρ0 = {}: past ±{:.0} % a weakly compressible fluid is not nearly incompressible (raise c0, or \
                 lower the velocities)",
                100.0 * (rho / self.rho0 - 1.0),
                self.rho0,
                100.0 * DENSITY_CHANGE
            ));
        }
        warnings
    }

    /// The first fluid particle whose density is not positive or is more than
    /// [`DENSITY_CHANGE`] off ρ0 (above only, at a free surface, where a summed density falls).
    fn out_of_bounds<const D: usize>(&self, system: &System<D>, fluid: &str) -> Option<(usize, f64)> {
        let rho = system.particles().get(fluid).ok()?.scalar(names::DENSITY).ok()?;
        let (low, high) = (self.rho0 * (1.0 - DENSITY_CHANGE), self.rho0 * (1.0 + DENSITY_CHANGE));
        let bad = |rho: f64| rho <= 0.0 || rho > high || (!self.free_surface && rho < low);
        rho.iter().position(|&r| bad(r)).map(|i| (i, rho[i]))
    }
}
