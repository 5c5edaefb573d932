//! Particle sets and collections of them.

mod collection;
mod property;
mod set;

pub use collection::Particles;
pub use property::{Kind, PropertyData, PropertyKind, ScalarKind, TensorKind, VectorKind};
pub use set::{ParticleSet, Tag, names};

/// Particles per rayon task when a pass over `n` particles is cut into about `per_thread`
/// tasks per thread, so that the threads finish together, but into tasks of at least 1024
/// particles, so that a task's fixed cost (about a microsecond) stays small, and of at most
/// `max`. Only the split of the work depends on the number of threads, never a result.
fn task_len(n: usize, per_thread: usize, max: usize) -> usize {
    n.div_ceil(per_thread * rayon::current_num_threads()).clamp(1024, max)
}

/// Particles per rayon task of a light pass over `n` particles (the check of the smoothing
/// lengths): about four tasks per thread, of at most 16384 particles.
pub(crate) fn chunk_len(n: usize) -> usize {
    task_len(n, 4, 16384)
}

/// Particles per rayon task of a reordering: about sixteen tasks per thread, of at most 4096
/// particles. A task gathers every property of its particles (some 100 bytes each), so it
/// takes 10-40 µs; with fewer, longer tasks the thread that finishes first waits on the other
/// for up to a task, and a worker that wakes late (10-80 µs here) finds no task left. Public
/// so that the nnps bench's copy control cuts its copy into the same tasks.
pub fn reorder_chunk_len(n: usize) -> usize {
    task_len(n, 16, 4096)
}

/// Entries per rayon task, at least, in a pass that does a few operations per entry (the
/// integrator's updates, the wrap of positions, the checks for non-finite values). Waking a
/// sleeping worker costs 10 to 45 µs on a shared two-core machine (an empty parallel pass over
/// 10^4 entries: 1.7 µs on one thread, 10-45 µs on two after 50-200 µs of serial work, by a
/// micro-benchmark), which is more than such a pass over 65536 entries takes on one thread.
pub(crate) const CHEAP_PER_TASK: usize = 1 << 16;
