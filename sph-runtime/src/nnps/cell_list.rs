//! The neighbour search: its settings, and the rebuild that bins (and reorders) all particle
//! sets into one grid of cells.

use super::bins::SetCells;
use super::check::{self, LargestH};
use super::domain::Domain;
use super::grid::{self, Grid};
use crate::error::{Result, SphError};
use crate::particles::{Particles, names};
use crate::types::Vector;

/// The default limit on the number of cells of the grid (2^26, about 67 million: 256 MiB of
/// cell starts per particle set). A 10^8-particle 3D run with cells of two particle spacings
/// needs about 10^7.
pub const DEFAULT_MAX_CELLS: usize = 1 << 26;

/// A cell-linked-list neighbour search over all particle sets of a simulation, periodic by
/// minimum image. See the [module documentation](super) for the algorithm and its guarantees.
///
/// Use: [`rebuild`](Self::rebuild) (or [`rebuild_in_place`](Self::rebuild_in_place)) whenever
/// positions or smoothing lengths have changed, then any number of queries.
#[derive(Debug, Clone)]
pub struct NeighbourSearch<const D: usize> {
    pub(crate) domain: Domain<D>,
    pub(crate) radius_scale: f64,
    max_cells: usize,
    /// The grid of the last successful rebuild; `None` before one, or after a failed one. Its
    /// cells are the support plus the skin wide in 2D, half that in 3D where the box is not
    /// sparse ([`grid::FINE_REACH`]).
    pub(crate) grid: Option<Grid<D>>,
    /// The largest support radius of the last rebuild.
    pub(crate) support: f64,
    /// How much farther than the support neighbour lists reach (see [`Self::set_skin`]).
    pub(crate) skin: f64,
    /// The largest smoothing length of the last rebuild, over all sets.
    pub(crate) largest_h: f64,
    /// One cell list per particle set, in the order of `Particles::sets`.
    pub(crate) sets: Vec<SetCells>,
}

impl<const D: usize> NeighbourSearch<D> {
    /// A search over `domain` for kernels whose support is `radius_scale` · h
    /// ([`Kernel::radius_scale`](crate::Kernel::radius_scale)).
    ///
    /// Fails when `radius_scale` is not positive and finite, or when `D` is 0.
    pub fn new(domain: Domain<D>, radius_scale: f64) -> Result<Self> {
        if !(radius_scale > 0.0 && radius_scale.is_finite()) {
            return Err(SphError::BadSetting {
                what: "neighbour search radius scale".into(),
                reason: format!("{radius_scale} must be positive and finite"),
            });
        }
        if D == 0 {
            return Err(SphError::BadSetting {
                what: "neighbour search dimension".into(),
                reason: "must be at least 1".into(),
            });
        }
        Ok(NeighbourSearch {
            domain,
            radius_scale,
            max_cells: DEFAULT_MAX_CELLS,
            grid: None,
            support: 0.0,
            skin: 0.0,
            largest_h: 0.0,
            sets: Vec::new(),
        })
    }

    /// The domain.
    pub fn domain(&self) -> &Domain<D> {
        &self.domain
    }

    /// The support radius in units of h.
    pub fn radius_scale(&self) -> f64 {
        self.radius_scale
    }

    /// The largest support radius of the last rebuild (`radius_scale` · max h), which the
    /// cells are at least as wide as (or two of them, where 3D cells are half the support); 0
    /// before a rebuild.
    pub fn support(&self) -> f64 {
        self.support
    }

    /// The number of cells per axis of the last rebuild, or `None` before a successful one.
    pub fn cell_counts(&self) -> Option<[usize; D]> {
        self.grid.as_ref().map(Grid::dims)
    }

    /// The cell sides of the last rebuild, or `None` before a successful one.
    pub fn cell_sides(&self) -> Option<Vector<D>> {
        self.grid.as_ref().map(Grid::side)
    }

    /// The cell (linear index, axis 0 fastest) of every particle of set `set` at the last
    /// rebuild, or `None` when there is no such set or no successful rebuild.
    pub fn cells_of(&self, set: usize) -> Option<&[u32]> {
        self.grid.as_ref()?;
        self.sets.get(set).map(|s| s.cell.as_slice())
    }

    /// The distance beyond the support that neighbour lists reach (0 unless set).
    pub fn skin(&self) -> f64 {
        self.skin
    }

    /// Makes neighbour lists reach `skin` farther than the support: the rule becomes
    /// |x_ij| < `radius_scale` · max(h_i, h_j) + `skin`, and the cells are at least the support
    /// plus the skin wide. Such a list still holds every pair within the support after each
    /// particle moved by less than `skin / 2` (with h unchanged), so it can be reused over
    /// several steps by a sweep that skips the pairs beyond the support (Verlet lists). Takes
    /// effect at the next rebuild. Fails unless `skin` is finite and not negative.
    pub fn set_skin(&mut self, skin: f64) -> Result<()> {
        if !(skin >= 0.0 && skin.is_finite()) {
            return Err(SphError::BadSetting {
                what: "neighbour search skin".into(),
                reason: format!("{skin} must be finite and not negative"),
            });
        }
        self.skin = skin;
        Ok(())
    }

    /// The largest number of cells a rebuild may allocate ([`DEFAULT_MAX_CELLS`] unless
    /// changed); a grid that needs more fails with an error instead of exhausting memory.
    pub fn max_cells(&self) -> usize {
        self.max_cells
    }

    /// Changes the limit on the number of cells.
    pub fn set_max_cells(&mut self, max_cells: usize) {
        self.max_cells = max_cells;
    }

    /// Validates every set, bins all particle sets into one grid of cells whose side is at
    /// least the largest support radius (`radius_scale` · max h over all sets), reorders each
    /// set's particles by cell ([`ParticleSet::permute`](crate::ParticleSet::permute), so all
    /// properties move together; the sort is stable, so the order is deterministic), and keeps
    /// the cell lists for the queries. A set already in cell order is not permuted.
    ///
    /// Fails, naming the set, the particle and why, on a missing `x` or `h`, an `h` that is not
    /// positive and finite, a position that is not finite or lies outside the box on a
    /// non-periodic axis, a periodic axis shorter than two support radii, or a grid of more
    /// than [`max_cells`](Self::max_cells) cells. After a failure, queries fail until a
    /// rebuild succeeds; the particles are reordered only when binning succeeded.
    pub fn rebuild(&mut self, particles: &mut Particles<D>) -> Result<()> {
        self.bin(particles)?;
        for (set, cells) in particles.sets_mut().iter_mut().zip(&mut self.sets) {
            if !cells.in_order {
                cells.reorder(set);
            }
        }
        Ok(())
    }

    /// The same binning and validation as [`rebuild`](Self::rebuild), without reordering: the
    /// particles keep their indices.
    ///
    /// Cheaper than a rebuild, whose time is mostly the permutation of every property; and
    /// after small moves the particles are still nearly in cell order, so lists cost about
    /// the same (a few per cent more in the benchmark). A solver may reorder with
    /// [`rebuild`](Self::rebuild) every few steps and bin in place in between.
    pub fn rebuild_in_place(&mut self, particles: &Particles<D>) -> Result<()> {
        self.bin(particles)
    }

    /// Validates and bins every set.
    fn bin(&mut self, particles: &Particles<D>) -> Result<()> {
        self.grid = None;
        self.support = 0.0;
        self.largest_h = 0.0;
        let sets = particles.sets();
        let mut largest = LargestH { h: 0.0, set: 0 };
        let mut h_max = Vec::with_capacity(sets.len());
        for (s, set) in sets.iter().enumerate() {
            check::particle_count(set)?;
            set.vector(names::POSITION)?;
            let h = check::largest_h(set)?;
            if h > largest.h {
                largest = LargestH { h, set: s };
            }
            h_max.push(h);
        }
        let radius_scale = self.radius_scale;
        check::periodic_lengths(&self.domain, radius_scale, largest, sets)?;
        let support = radius_scale * largest.h;
        let particles: usize = sets.iter().map(|s| s.len()).sum();
        let fine_limit = self.max_cells.min(grid::FINE_CELLS_PER_PARTICLE * particles.max(1));
        let fine = (D >= 3).then(|| Grid::with_reach(&self.domain, support + self.skin, grid::FINE_REACH, fine_limit));
        let grid = match fine {
            Some(Ok(grid)) => grid,
            _ => Grid::new(&self.domain, support + self.skin, self.max_cells).map_err(|cells| {
                check::too_many_cells(&self.domain, radius_scale, largest, sets, cells, self.max_cells)
            })?,
        };
        self.sets.resize_with(sets.len(), SetCells::default);
        for ((set, cells), h) in sets.iter().zip(&mut self.sets).zip(h_max) {
            let x = set.vector(names::POSITION)?;
            cells.bin(&grid, &self.domain, x).map_err(|(i, why)| check::misplaced(&self.domain, set, i, &x[i], why))?;
            cells.h_max = h;
        }
        self.grid = Some(grid);
        self.support = support;
        self.largest_h = largest.h;
        Ok(())
    }
}
