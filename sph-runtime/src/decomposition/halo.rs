//! The halo of a rank: the particles of the other ranks within reach of its box.

use rayon::prelude::*;

use super::{Decomposition, Region};
use crate::error::{Result, SphError};
use crate::types::Vector;

impl<const D: usize> Decomposition<D> {
    /// The distance from `x` to the box of `rank`: zero inside it, otherwise to its nearest
    /// point, through the shortest image on periodic axes (the shortest image of `x` from the
    /// box's centre, less the box's half-widths: exact, as no box is wider than the domain).
    pub fn distance_to_region(&self, rank: usize, x: &Vector<D>) -> f64 {
        let Region { lo, hi } = &self.regions[rank];
        let centre = (lo + hi) * 0.5;
        let from_centre = self.domain.min_image(x - centre);
        Vector::<D>::from_fn(|a, _| (from_centre[a].abs() - 0.5 * (hi[a] - lo[a])).max(0.0)).norm()
    }

    /// The halo of every rank, by rank: the indices, in increasing order, of the particles
    /// other ranks own within `reach` of its box (the support radius plus the neighbour skin:
    /// every source a particle of the box can have until the lists are rebuilt).
    ///
    /// Fails when `reach` is negative or not finite.
    pub fn halos(&self, positions: &[Vector<D>], reach: f64) -> Result<Vec<Vec<usize>>> {
        if !(reach.is_finite() && reach >= 0.0) {
            return Err(SphError::BadSetting {
                what: "the reach of the halos".into(),
                reason: format!("{reach} must be a finite distance, zero or more"),
            });
        }
        let owners = self.owners(positions);
        Ok((0..self.ranks())
            .into_par_iter()
            .map(|rank| {
                (0..positions.len())
                    .filter(|&i| owners[i] != rank && self.distance_to_region(rank, &positions[i]) <= reach)
                    .collect()
            })
            .collect())
    }
}
