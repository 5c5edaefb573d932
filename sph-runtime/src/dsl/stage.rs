//! A finished group, type-erased: a scheme is a runtime sequence of statically fused stages.

use super::access::EquationInfo;
use super::system::System;
use crate::error::Result;

/// One step of a scheme: a group whose equations were fused at compile time.
pub trait Stage<const D: usize>: Send {
    /// The group's name.
    fn name(&self) -> &str;
    /// The destination set's name.
    fn destination(&self) -> &str;
    /// The source sets' names.
    fn sources(&self) -> &[String];
    /// The equations, in order.
    fn describe(&self) -> Vec<EquationInfo>;
    /// Checks, without running, that every property each equation needs is on the sets with
    /// the right kind, and that the equations' accesses can run in one parallel sweep.
    fn check(&self, system: &mut System<D>) -> Result<()>;
    /// Runs the group at time `t` with step `dt`.
    fn run(&mut self, system: &mut System<D>, t: f64, dt: f64) -> Result<()>;
    /// How an iterated group's sweeps went so far; `None` for a stage that does not iterate.
    fn iterations(&self) -> Option<Iterations> {
        None
    }
    /// Why the group's pair loop runs one neighbour at a time (the equations without a lane
    /// twin, each with the construct that kept it scalar), or `None` when it runs
    /// [`LANES`](crate::lanes::LANES) at once or has no pair loop.
    fn scalar_because(&self) -> Option<String> {
        None
    }
    /// Why the stage cannot run on one rank's share of the particles of a distributed run (it
    /// needs the whole field at once: a remeshing, an FFT, a global solve), or `None` when it
    /// can: a group, whose pair sweep reads the halo the ranks exchange before it.
    fn whole_field_because(&self) -> Option<String> {
        None
    }
}

/// The sweeps of an iterated group (`.iterate(min, max)`) since it was built (a restarted run
/// counts from its restart): the summary's account of an implicit solve, and the warning when
/// it stopped at its limit unconverged.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Iterations {
    /// Times the group ran.
    pub runs: u64,
    /// Sweeps over all its runs.
    pub sweeps: u64,
    /// The most sweeps of one run.
    pub most: u64,
    /// The iteration limit.
    pub limit: u64,
    /// Runs that stopped at the limit without every `converged` agreeing.
    pub unconverged: u64,
}

impl Iterations {
    /// Counts one run of `sweeps` sweeps, converged or not.
    pub fn record(&mut self, sweeps: u64, converged: bool) {
        self.runs += 1;
        self.sweeps += sweeps;
        self.most = self.most.max(sweeps);
        self.unconverged += u64::from(!converged);
    }

    /// Sweeps per run.
    pub fn mean(&self) -> f64 {
        self.sweeps as f64 / self.runs.max(1) as f64
    }
}
