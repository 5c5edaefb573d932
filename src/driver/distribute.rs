//! A run over several processes (`mpirun -n P sph run ...`, the `mpi` feature): the solver made
//! one rank's part of it, what cannot be distributed refused, and the particles gathered
//! whole for the diagnostics and the snapshots.

use std::ops::Deref;

use sph_runtime::distributed::{Communicator, Partition};
use sph_runtime::dsl::System;
use sph_runtime::solver::Solver;

use sph_runtime::{ParticleSet, Tag};

use super::HaloReport;
use crate::case::{Case, Fluid};

/// Makes `solver` rank `world.rank()`'s part of a run over `world`: the case and the scheme
/// checked for what a run over ranks takes, the particles cut by the domain decomposition,
/// the halo reaching `skin` past the support. Every rank calls this together.
pub fn distribute<const D: usize, C: Case<D> + ?Sized>(
    case: &C,
    fluid: &Fluid,
    solver: &mut Solver<D>,
    world: Box<dyn Communicator>,
    skin: f64,
) -> Result<(), String> {
    let ranks = world.size();
    let refuse = |why: String| Err(format!("`{}` cannot run over {ranks} processes yet: {why}", case.name()));
    if !solver.system.domain().periodic_axes().iter().all(|&p| p) || !fluid.solids.is_empty() {
        return refuse(
            "a run over several processes takes flows in a periodic box without walls or bodies (tgv2d, \
             shear-layer, forced-tgv2d, tgv3d, beltrami, isotropic3d); run it as one process"
                .into(),
        );
    }
    let scheme = solver.scheme();
    for stage in scheme.stages.iter().chain(&scheme.post_step) {
        if let Some(why) = stage.whole_field_because() {
            return refuse(format!(
                "the stage `{}` of scheme `{}` needs the whole field: {why}",
                stage.name(),
                scheme.name
            ));
        }
    }
    let partition = Partition::new(world, &mut solver.system, skin).map_err(|e| e.to_string())?;
    solver.distribute(Box::new(partition));
    Ok(())
}

/// The run's particles as one process holds them: the solver's own, or, in a run over
/// several processes, every rank's gathered (on every rank, which then computes the
/// diagnostics alike rather than wait for the first) into a system of their own.
pub enum Whole<'a, const D: usize> {
    /// The solver's system: a run of one process.
    Own(&'a System<D>),
    /// Every rank's particles together.
    Gathered(Box<System<D>>),
}

impl<'a, const D: usize> Whole<'a, D> {
    /// The particles of `solver`'s run now. Every rank calls this together.
    pub fn of(solver: &'a Solver<D>) -> sph_runtime::Result<Self> {
        let Some(exchange) = solver.exchange() else { return Ok(Whole::Own(&solver.system)) };
        let particles = exchange.gather(&solver.system)?;
        let own = &solver.system;
        Ok(Whole::Gathered(Box::new(System::new(particles, own.domain().clone(), own.radius_scale())?)))
    }
}

impl<const D: usize> Deref for Whole<'_, D> {
    type Target = System<D>;

    fn deref(&self) -> &System<D> {
        match self {
            Whole::Own(system) => system,
            Whole::Gathered(system) => system,
        }
    }
}

/// Whether any rank of `solver`'s run says yes: so that every rank stops at the same step
/// (Ctrl-C reaches the ranks at different moments).
pub fn any_rank<const D: usize>(solver: &Solver<D>, yes: bool) -> sph_runtime::Result<bool> {
    match solver.exchange() {
        None => Ok(yes),
        Some(exchange) => Ok(exchange.sum(&[f64::from(u8::from(yes))])?[0] > 0.0),
    }
}

/// What the first rank's halo cost over `steps` steps, for the summary; `None` for a run of one
/// process.
pub fn halo_report<const D: usize>(solver: &Solver<D>, steps: u64) -> Option<HaloReport> {
    let exchange = solver.exchange()?;
    let traffic = exchange.traffic();
    let sets = solver.system.particles().sets();
    let halo_particles = sets.iter().flat_map(ParticleSet::tags).filter(|&&t| t == Tag::Remote).count();
    Some(HaloReport {
        ranks: exchange.ranks(),
        owned: sets.iter().map(ParticleSet::len).sum::<usize>() - halo_particles,
        halo_particles,
        exchanges: traffic.exchanges,
        bytes_sent_per_step: 8.0 * traffic.values_sent as f64 / steps.max(1) as f64,
        replans: traffic.replans,
        migrated: traffic.migrated,
        rebalances: traffic.rebalances,
    })
}
