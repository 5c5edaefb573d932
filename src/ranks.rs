//! The processes of a run: one, or, in a build with the `mpi` feature started by
//! `mpirun -n P`, the P processes of MPI's world, each owning a share of the particles
//! (`sph_runtime::distributed`, issue 21).

use sph_runtime::distributed::Communicator;

/// The environment variables by which `mpirun` (Open MPI's, MPICH's, Slurm's) tells a process
/// how many were started.
const WORLD_SIZE_VARIABLES: [&str; 3] = ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"];

/// MPI's world, when this process is one of several; `None` for a run of one process.
pub fn world() -> Option<Box<dyn Communicator>> {
    #[cfg(feature = "mpi")]
    {
        mpi_world::world()
    }
    #[cfg(not(feature = "mpi"))]
    {
        None
    }
}

/// True on the process that writes the run's files and prints its summary: the only one, or
/// MPI's rank 0.
pub fn is_lead() -> bool {
    world().is_none_or(|world| world.rank() == 0)
}

/// The number of processes `mpirun` says it started, when this build cannot talk to them
/// (no `mpi` feature) and there are several: each would run the whole case alone and write
/// over the others' files.
pub fn started_without_transport() -> Option<usize> {
    if cfg!(feature = "mpi") {
        return None;
    }
    processes_started(|name| std::env::var(name).ok())
}

/// The number of processes the launcher's variables (read by `variable`) say it started, when
/// more than one.
fn processes_started(variable: impl Fn(&str) -> Option<String>) -> Option<usize> {
    WORLD_SIZE_VARIABLES.iter().find_map(|name| variable(name)?.parse::<usize>().ok()).filter(|&size| size > 1)
}

#[cfg(feature = "mpi")]
pub use mpi_world::initialize;

#[cfg(feature = "mpi")]
mod mpi_world {
    use mpi::datatype::{Partition, PartitionMut};
    use mpi::environment::Universe;
    use mpi::topology::SimpleCommunicator;
    use mpi::traits::{Communicator as _, CommunicatorCollectives};
    use mpi::{Count, Threading};
    use sph_runtime::distributed::{Communicator, one_a_rank};
    use sph_runtime::{Result, SphError};

    /// Starts MPI: the universe it returns finalises MPI when dropped, so `main` holds it to the
    /// end. The threading level asked for is "serialized": one thread calls MPI at a time (the
    /// one that runs the time loop, which a `--threads` pool makes one of its workers), while
    /// rayon's workers compute.
    pub fn initialize() -> std::result::Result<Universe, String> {
        let (universe, threading) = mpi::initialize_with_threading(Threading::Serialized)
            .ok_or_else(|| "MPI was initialised twice".to_string())?;
        if threading < Threading::Serialized {
            return Err(format!(
                "this MPI library gives threading level {threading:?}, and a run's worker threads need at least \
                 Serialized"
            ));
        }
        Ok(universe)
    }

    /// MPI's world when MPI was started and has more than one process.
    pub fn world() -> Option<Box<dyn Communicator>> {
        if !mpi::environment::is_initialized() || mpi::environment::is_finalized() {
            return None;
        }
        let world = SimpleCommunicator::world();
        (world.size() > 1).then(|| Box::new(World(world)) as Box<dyn Communicator>)
    }

    /// MPI's world communicator as the ranks' transport.
    struct World(SimpleCommunicator);

    // SAFETY: MPI is initialised at level Serialized, and a run calls its communicator from
    // the one thread that runs its time loop, one call at a time.
    unsafe impl Send for World {}

    fn counts(lengths: impl Iterator<Item = usize>) -> Result<Vec<Count>> {
        lengths
            .map(|n| {
                Count::try_from(n).map_err(|_| SphError::BadSetting {
                    what: "an MPI message".into(),
                    reason: format!("{n} values are more than MPI's count can hold: use more ranks"),
                })
            })
            .collect()
    }

    fn displacements(counts: &[Count]) -> Vec<Count> {
        counts.iter().scan(0, |at, &n| Some(std::mem::replace(at, *at + n))).collect()
    }

    /// The concatenated `buffer` split by `counts`.
    fn split(buffer: &[f64], counts: &[Count]) -> Vec<Vec<f64>> {
        let mut at = 0;
        counts
            .iter()
            .map(|&n| {
                let part = buffer[at..at + n as usize].to_vec();
                at += n as usize;
                part
            })
            .collect()
    }

    impl Communicator for World {
        fn rank(&self) -> usize {
            self.0.rank() as usize
        }

        fn size(&self) -> usize {
            self.0.size() as usize
        }

        fn exchange(&self, outgoing: Vec<Vec<f64>>) -> Result<Vec<Vec<f64>>> {
            one_a_rank(&outgoing, self.size())?;
            let send_counts = counts(outgoing.iter().map(Vec::len))?;
            let mut receive_counts = vec![0 as Count; self.size()];
            self.0.all_to_all_into(&send_counts[..], &mut receive_counts[..]);
            let send: Vec<f64> = outgoing.concat();
            let mut receive = vec![0.0; receive_counts.iter().map(|&n| n as usize).sum()];
            let (send_at, receive_at) = (displacements(&send_counts), displacements(&receive_counts));
            self.0.all_to_all_varcount_into(
                &Partition::new(&send[..], &send_counts[..], &send_at[..]),
                &mut PartitionMut::new(&mut receive[..], &receive_counts[..], &receive_at[..]),
            );
            Ok(split(&receive, &receive_counts))
        }

        fn all_gather(&self, values: &[f64]) -> Result<Vec<Vec<f64>>> {
            let mine = counts(std::iter::once(values.len()))?;
            let mut all_counts = vec![0 as Count; self.size()];
            self.0.all_gather_into(&mine[0], &mut all_counts[..]);
            let mut receive = vec![0.0; all_counts.iter().map(|&n| n as usize).sum()];
            let at = displacements(&all_counts);
            self.0.all_gather_varcount_into(values, &mut PartitionMut::new(&mut receive[..], &all_counts[..], &at[..]));
            Ok(split(&receive, &all_counts))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::processes_started;

    #[test]
    fn the_launchers_variables_tell_how_many_processes_it_started() {
        let with = |pairs: &'static [(&'static str, &'static str)]| {
            move |name: &str| pairs.iter().find(|(n, _)| *n == name).map(|(_, v)| v.to_string())
        };
        assert_eq!(processes_started(with(&[("OMPI_COMM_WORLD_SIZE", "3")])), Some(3));
        assert_eq!(processes_started(with(&[("PMI_SIZE", "2")])), Some(2));
        assert_eq!(processes_started(with(&[("OMPI_COMM_WORLD_SIZE", "1")])), None);
        assert_eq!(processes_started(with(&[("SLURM_NTASKS", "many")])), None);
        assert_eq!(processes_started(with(&[])), None);
    }
}
