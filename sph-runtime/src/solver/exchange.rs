//! What a run over several processes does around the stages.

use crate::distributed::Traffic;
use crate::dsl::{Stage, System};
use crate::error::Result;
use crate::particles::Particles;

/// The hooks a distributed run puts around the time loop ([`Partition`] is the one): the halo
/// brought up to date before every stage, and one time step for all ranks.
///
/// [`Partition`]: crate::distributed::Partition
pub trait Exchange<const D: usize>: Send {
    /// Before `stage` runs: the halo copies get what the stage reads at sources (the
    /// particles migrating first, when they have moved far enough).
    fn before_stage(&mut self, system: &mut System<D>, stage: &dyn Stage<D>) -> Result<()>;

    /// The step every rank takes, from this rank's `dt`: the smallest over the ranks.
    fn agree_on_step(&self, dt: f64) -> Result<f64>;

    /// Every rank's sums of `values`, added in the order of the ranks (a diagnostic's total).
    fn sum(&self, values: &[f64]) -> Result<Vec<f64>>;

    /// Every rank's own particles together, on every rank, as a run on one rank holds them:
    /// what a snapshot writes and the diagnostics read.
    fn gather(&self, system: &System<D>) -> Result<Particles<D>>;

    /// This rank (the first, 0, writes the run's files).
    fn rank(&self) -> usize;

    /// The number of ranks.
    fn ranks(&self) -> usize;

    /// What the halo has cost this rank so far.
    fn traffic(&self) -> Traffic;
}
