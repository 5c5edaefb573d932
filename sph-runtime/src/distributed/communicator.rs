//! How the processes of a distributed run talk: an exchange of messages between every pair of
//! ranks, and the reductions built on it in a fixed order.

use crate::error::{Result, SphError};

/// The processes (ranks) of one run and a way to send each of them a message at once. Every
/// rank calls each method together with the others, in the same order (a collective call);
/// messages are lists of `f64`, which carry the particles' values exactly.
///
/// The run's transport is MPI (the `sph` program's `mpi` feature); [`InProcess`] runs ranks as
/// threads of one process, for tests; [`SingleProcess`] is a run of one rank.
///
/// [`InProcess`]: super::InProcess
pub trait Communicator: Send {
    /// This process's rank, `0..size()`.
    fn rank(&self) -> usize;

    /// The number of ranks.
    fn size(&self) -> usize;

    /// Sends `outgoing[q]` to every rank `q` (this one's own entry comes back to it) and
    /// returns what every rank sent this one, by rank. `outgoing` has one message a rank.
    fn exchange(&self, outgoing: Vec<Vec<f64>>) -> Result<Vec<Vec<f64>>>;

    /// Every rank's `values`, by rank.
    fn all_gather(&self, values: &[f64]) -> Result<Vec<Vec<f64>>> {
        self.exchange(vec![values.to_vec(); self.size()])
    }
}

/// The largest of every rank's `value`.
pub fn max(communicator: &dyn Communicator, value: f64) -> Result<f64> {
    Ok(communicator.all_gather(&[value])?.iter().map(|v| v[0]).fold(f64::NEG_INFINITY, f64::max))
}

/// The smallest of every rank's `value`.
pub fn min(communicator: &dyn Communicator, value: f64) -> Result<f64> {
    Ok(communicator.all_gather(&[value])?.iter().map(|v| v[0]).fold(f64::INFINITY, f64::min))
}

/// The sums over the ranks of every rank's `values`, added in the order of the ranks, so that
/// every rank gets the same bits, run after run.
pub fn sum(communicator: &dyn Communicator, values: &[f64]) -> Result<Vec<f64>> {
    let all = communicator.all_gather(values)?;
    let mut total = vec![0.0; values.len()];
    for rank in &all {
        if rank.len() != values.len() {
            return Err(SphError::BadSetting {
                what: "a sum over the ranks".into(),
                reason: format!("one rank sums {} values, another {}", rank.len(), values.len()),
            });
        }
        total.iter_mut().zip(rank).for_each(|(t, v)| *t += v);
    }
    Ok(total)
}

/// A run of one process: every message comes back to it.
#[derive(Debug, Clone, Copy, Default)]
pub struct SingleProcess;

impl Communicator for SingleProcess {
    fn rank(&self) -> usize {
        0
    }

    fn size(&self) -> usize {
        1
    }

    fn exchange(&self, outgoing: Vec<Vec<f64>>) -> Result<Vec<Vec<f64>>> {
        one_a_rank(&outgoing, 1)?;
        Ok(outgoing)
    }
}

/// Fails unless `outgoing` has one message for each of `size` ranks: every transport's check
/// of [`Communicator::exchange`]'s argument.
pub fn one_a_rank(outgoing: &[Vec<f64>], size: usize) -> Result<()> {
    if outgoing.len() == size {
        Ok(())
    } else {
        Err(SphError::BadSetting {
            what: "a message exchange between ranks".into(),
            reason: format!("{} messages for {size} ranks: there must be one a rank", outgoing.len()),
        })
    }
}
