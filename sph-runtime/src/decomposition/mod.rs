//! Domain decomposition, for runs over several processes (issue 21, MPI): which process (rank)
//! owns which particles, and which particles of the others each rank needs (its halo).
//!
//! The domain is cut by recursive coordinate bisection ([`Decomposition::bisect`]): the longest
//! axis of a box is cut where the particle count splits in proportion to the ranks on either
//! side, and each side is cut again, down to one box a rank. A particle's owner follows from
//! its position and the cuts alone ([`Decomposition::owner`]), so every process can tell where
//! a particle that left its box has to go. A rank's halo ([`Decomposition::halos`]) is every
//! particle of the other ranks within a reach (the support plus the neighbour skin) of its
//! box, the shortest image on periodic axes: what its pair sweeps read at sources.
//!
//! What a halo must carry is what the stage about to run reads at sources
//! ([`halo_properties`]).
//!
//! Results do not depend on the order of the particles: the cuts are taken from positions
//! sorted by coordinate, so a restart that lists them in another order decomposes the same.

mod bisection;
mod halo;
mod halo_properties;
#[cfg(test)]
mod tests;

pub use halo_properties::halo_properties;

use crate::nnps::Domain;
use crate::types::Vector;

/// The box of one rank: `lo ≤ x < hi` on every axis (up to the domain's closed upper bound on
/// a non-periodic axis).
#[derive(Debug, Clone, PartialEq)]
pub struct Region<const D: usize> {
    /// The lower corner.
    pub lo: Vector<D>,
    /// The upper corner.
    pub hi: Vector<D>,
}

/// One node of the tree of cuts: a rank's box, or a cut with the two sides below it.
#[derive(Debug, Clone, PartialEq)]
enum Node {
    Rank(usize),
    Cut { axis: usize, at: f64, below: usize, above: usize },
}

/// The domain cut into one box a rank.
#[derive(Debug, Clone, PartialEq)]
pub struct Decomposition<const D: usize> {
    domain: Domain<D>,
    /// The tree of cuts, its root first: a coordinate below a cut goes to its `below` side.
    nodes: Vec<Node>,
    /// The box of every rank.
    regions: Vec<Region<D>>,
}

impl<const D: usize> Decomposition<D> {
    /// The number of ranks.
    pub fn ranks(&self) -> usize {
        self.regions.len()
    }

    /// The box of `rank`.
    ///
    /// # Panics
    ///
    /// When `rank` is not below [`ranks`](Self::ranks).
    pub fn region(&self, rank: usize) -> &Region<D> {
        &self.regions[rank]
    }

    /// The domain that was cut.
    pub fn domain(&self) -> &Domain<D> {
        &self.domain
    }

    /// The rank that owns a particle at `x` (wrapped into the domain on its periodic axes).
    pub fn owner(&self, x: &Vector<D>) -> usize {
        let x = self.domain.wrap(*x);
        let mut node = 0;
        loop {
            match self.nodes[node] {
                Node::Rank(rank) => return rank,
                Node::Cut { axis, at, below, above } => node = if x[axis] < at { below } else { above },
            }
        }
    }

    /// The owner of every particle.
    pub fn owners(&self, positions: &[Vector<D>]) -> Vec<usize> {
        positions.iter().map(|x| self.owner(x)).collect()
    }

    /// How many particles every rank owns.
    pub fn counts(&self, positions: &[Vector<D>]) -> Vec<usize> {
        let mut counts = vec![0; self.ranks()];
        for x in positions {
            counts[self.owner(x)] += 1;
        }
        counts
    }

    /// True when the most loaded rank owns more than `threshold` times the mean count (1.1:
    /// rebalance past 10 % above the mean): the particles have moved enough since the cuts
    /// were made that the slowest rank holds the others up.
    pub fn needs_rebalance(&self, positions: &[Vector<D>], threshold: f64) -> bool {
        imbalance(&self.counts(positions)) > threshold
    }
}

/// The largest count over the mean count: 1 when every rank holds as many particles.
pub fn imbalance(counts: &[usize]) -> f64 {
    let total: usize = counts.iter().sum();
    if total == 0 {
        return 1.0;
    }
    let largest = counts.iter().copied().max().unwrap_or(0);
    largest as f64 * counts.len() as f64 / total as f64
}
