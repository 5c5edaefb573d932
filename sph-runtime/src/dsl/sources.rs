//! Equations of a group that run on the pairs with some source sets only: PySPH's
//! per-equation sources. A group's own equations see every one of its sources; a block
//! added with [`Group::with_sources`](super::Group::with_sources) adds the pair phases of its
//! equations over its own sources (the fluid's wall terms: the pressure gradient again, now
//! with the walls' extrapolated pressure, and the viscosity with their ghost velocity). A
//! block runs inside the group's traversal, for each destination right after the group's own
//! pairs and before its `post_loop`, with its own fused kernel; what it writes at the
//! destination goes through the columns between the two, so the sums are in the order of one
//! list of all pairs: the group's sources first, then each block's.
//!
//! Only the pair phase of a block's equations runs. An equation with an `initialize` or a
//! `post_loop` (the pressure gradient zeroes `acc` first) must therefore be among the group's
//! own equations too, where those phases run once; the check says so otherwise.

use super::access::{EquationInfo, Phases};
use super::accumulators::Accumulators;
use super::equation::EquationList;
use super::group::{Geometry, pair_quantities};
use super::system::NeighbourLists;
use crate::error::{Result, SphError};
use crate::kernel::Kernel;
use crate::nnps::{Domain, NeighbourList};
use crate::particles::ParticleSet;

/// A block of equations with its source sets, as a group holds it.
pub(super) trait SourceBlock<const D: usize>: Send + Sync {
    /// The source sets' names.
    fn sources(&self) -> &[String];
    /// The equations, in order.
    fn describe(&self) -> Vec<EquationInfo>;
    /// Checks that every equation of the block with phases besides its pair phase is among
    /// the group's `own` equations, and binds its columns on the sets (so a missing property is
    /// an error before the first run).
    fn check(
        &self,
        group: &str,
        own: &[EquationInfo],
        sets: &mut [ParticleSet<D>],
        dst: usize,
        sources: &[usize],
    ) -> Result<()>;
    /// The block's columns and neighbour lists for one sweep.
    fn bind<'a>(
        &'a self,
        sets: &mut [ParticleSet<D>],
        dst: usize,
        sources: &[usize],
        lists: NeighbourLists<'a>,
        domain: &'a Domain<D>,
    ) -> Result<Box<dyn BoundBlock + 'a>>;
}

/// A block bound for one sweep: runs its pairs for one destination.
pub(super) trait BoundBlock: Sync {
    /// Every pair of destination `i` with the block's sources.
    ///
    /// # Safety
    /// As the group's traversal: `i` is a destination visited by this task only.
    unsafe fn run(&self, i: usize, t: f64, dt: f64);
}

/// Equations `F` with kernel `K` on the pairs with `sources`.
pub(super) struct Block<const D: usize, K, F> {
    pub(super) sources: Vec<String>,
    pub(super) kernel: K,
    pub(super) equations: F,
}

impl<const D: usize, K: Kernel<D>, F: EquationList<D> + 'static> SourceBlock<D> for Block<D, K, F> {
    fn sources(&self) -> &[String] {
        &self.sources
    }

    fn describe(&self) -> Vec<EquationInfo> {
        F::describe()
    }

    fn check(
        &self,
        group: &str,
        own: &[EquationInfo],
        sets: &mut [ParticleSet<D>],
        dst: usize,
        sources: &[usize],
    ) -> Result<()> {
        let alone = |e: &&EquationInfo| !Phases::INTERACT.contains(e.phases) && !own.iter().any(|o| o.name == e.name);
        if let Some(e) = F::describe().iter().find(alone) {
            return Err(SphError::BadSetting {
                what: format!("group `{group}`"),
                reason: format!(
                    "`{}`, added for the sources {}, has phases besides its pair phase, and only its pairs \
                     run there: put it among the group's own equations too, where its other phases run once",
                    e.name,
                    self.sources.join(", ")
                ),
            });
        }
        F::bind_pair_dst(&mut sets[dst])?;
        Geometry::bind::<F>(&mut sets[dst])?;
        for &s in sources {
            F::bind_pair_src(&mut sets[s])?;
            Geometry::bind::<F>(&mut sets[s])?;
        }
        Ok(())
    }

    fn bind<'a>(
        &'a self,
        sets: &mut [ParticleSet<D>],
        dst: usize,
        sources: &[usize],
        lists: NeighbourLists<'a>,
        domain: &'a Domain<D>,
    ) -> Result<Box<dyn BoundBlock + 'a>> {
        let dst_cols = F::bind_pair_dst(&mut sets[dst])?;
        let dst_geometry = Geometry::bind::<F>(&mut sets[dst])?;
        let mut src = Vec::with_capacity(sources.len());
        for &s in sources {
            let cols = F::bind_pair_src(&mut sets[s])?;
            let geometry = Geometry::bind::<F>(&mut sets[s])?;
            let list = lists.get(dst, s).expect("neighbour lists were ensured");
            src.push((cols, geometry, list));
        }
        Ok(Box::new(Bound { block: self, domain, dst_cols, dst_geometry, src }))
    }
}

/// A [`Block`]'s columns, geometry and lists for one sweep.
struct Bound<'a, const D: usize, K, F: EquationList<D>> {
    block: &'a Block<D, K, F>,
    domain: &'a Domain<D>,
    dst_cols: F::PairDst,
    dst_geometry: Geometry<D>,
    src: Vec<(F::PairSrc, Geometry<D>, &'a NeighbourList)>,
}

// SAFETY: the columns are raw handles into the sets, which the group's traversal accesses
// under the same rules as its own columns (each destination by one task only).
unsafe impl<const D: usize, K: Sync, F: EquationList<D>> Sync for Bound<'_, D, K, F> {}

impl<const D: usize, K: Kernel<D>, F: EquationList<D>> BoundBlock for Bound<'_, D, K, F> {
    #[inline]
    unsafe fn run(&self, i: usize, t: f64, dt: f64) {
        let equations = &self.block.equations;
        // SAFETY: as the group's own pair loop (see `Group::interact`).
        unsafe {
            let values = F::load_pair_values(&self.dst_cols, i);
            let here = self.dst_geometry.at::<F>(i);
            let mut acc = Accumulators::default();
            F::load_accumulators(&self.dst_cols, i, &mut acc);
            for (cols, geometry, list) in &self.src {
                for &j in list.neighbours(i) {
                    let j = j as usize;
                    let mut pair = pair_quantities::<D, K, F>(&self.block.kernel, self.domain, &here, geometry, j);
                    equations.interact(&mut acc, &values, cols, i, j, &mut pair, t, dt);
                }
            }
            F::store_accumulators(&self.dst_cols, i, &acc);
        }
    }
}
