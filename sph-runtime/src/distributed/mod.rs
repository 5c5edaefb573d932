//! Runs over several processes (issue 21): each rank owns the particles of its box of a
//! [`Decomposition`](crate::decomposition::Decomposition) and holds copies of the others'
//! within reach of it (its halo), kept up to date before every stage by a [`Partition`],
//! which the [`Solver`](crate::solver::Solver) calls through [`Exchange`](crate::solver::Exchange).
//!
//! The ranks talk through a [`Communicator`]: MPI in a run (the `sph` program's `mpi`
//! feature), [`InProcess`] threads in tests. Reductions ([`max`], [`min`], [`sum`]) gather
//! every rank's value and combine them in rank order, so every rank gets the same bits.

mod communicator;
mod in_process;
mod partition;
mod rows;
#[cfg(test)]
mod tests;

pub use communicator::{Communicator, SingleProcess, max, min, one_a_rank, sum};
pub use in_process::InProcess;
pub use partition::{GLOBAL_INDEX, PLANNED_POSITION, Partition, Traffic};
