//! Ranks as threads of one process: the distributed machinery tested without MPI.

use std::sync::{Arc, Barrier, Mutex, PoisonError};

use super::communicator::{Communicator, one_a_rank};
use crate::error::Result;

/// One of several ranks that are threads of the same process, each with its own particles,
/// exchanging messages through shared memory ([`InProcess::ranks`]). For tests of the
/// distributed machinery, which then run without MPI; a run's transport is MPI.
pub struct InProcess {
    rank: usize,
    shared: Arc<Shared>,
}

/// The mailboxes of all ranks and the barrier they meet at.
struct Shared {
    size: usize,
    /// `mail[from * size + to]`, filled by `from` before the first barrier, emptied by `to`
    /// between the two.
    mail: Mutex<Vec<Vec<f64>>>,
    barrier: Barrier,
}

impl InProcess {
    /// `size` ranks, to be moved each into its own thread.
    pub fn ranks(size: usize) -> Vec<InProcess> {
        let shared =
            Arc::new(Shared { size, mail: Mutex::new(vec![Vec::new(); size * size]), barrier: Barrier::new(size) });
        (0..size).map(|rank| InProcess { rank, shared: shared.clone() }).collect()
    }
}

impl Communicator for InProcess {
    fn rank(&self) -> usize {
        self.rank
    }

    fn size(&self) -> usize {
        self.shared.size
    }

    fn exchange(&self, outgoing: Vec<Vec<f64>>) -> Result<Vec<Vec<f64>>> {
        let size = self.shared.size;
        one_a_rank(&outgoing, size)?;
        {
            let mut mail = self.shared.mail.lock().unwrap_or_else(PoisonError::into_inner);
            for (to, message) in outgoing.into_iter().enumerate() {
                mail[self.rank * size + to] = message;
            }
        }
        self.shared.barrier.wait();
        let incoming = {
            let mut mail = self.shared.mail.lock().unwrap_or_else(PoisonError::into_inner);
            (0..size).map(|from| std::mem::take(&mut mail[from * size + self.rank])).collect()
        };
        // No rank writes the next round before every rank has read this one.
        self.shared.barrier.wait();
        Ok(incoming)
    }
}
