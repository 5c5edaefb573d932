//! Neighbour search: cell-linked lists with periodic boundaries by minimum image.
//!
//! # Algorithm
//!
//! All particle sets (`fluid`, `wall`, ...) are binned into one regular grid over the
//! [`Domain`], whose cells are at least the largest support radius wide
//! (`radius_scale` · max h over all sets, plus the skin) in 2D and at least half that in 3D
//! (unless that would make more than 4 cells a particle: a sparse box keeps whole cells).
//! On an axis of length `L` there are `floor(L / side)` cells, so on a periodic axis the cells
//! tile the period exactly whatever the box size; every neighbour of a particle then lies in
//! its own cell or in one of the `3^D` cells around it, or, with half cells, within two cells
//! of its own (the `5^3` cells of 3D).
//!
//! [`NeighbourSearch::rebuild`] bins every set with a stable counting sort, in parallel over
//! parts of the set (one per thread): each part bins its particles and counts them per cell,
//! the counts are summed into cell starts and each part's cursors, and each part writes its
//! particles to the slots its cursors give (a run of particles in one cell keeps its cursor in
//! a register). That is linear in particles plus cells times parts, and the result is the
//! serial sort's for any number of parts. It then reorders each set by cell, all properties
//! and the particles' cells together, gathering them in parallel in short tasks (16 per
//! thread, so that a worker that wakes late still finds work; the particles that kept their
//! order since the last rebuild, most of them, are copied as slices) into spare buffers that
//! the set keeps and swapping them in (so a rebuild allocates nothing), so that the particles
//! of one cell, and of one row of cells, sit next to each other in memory. A set found already in cell
//! order (a wall that does not move) is neither sorted nor reordered. The cell order is the
//! **linear cell index with axis 0 fastest**, not a Morton curve. A stencil is only 3
//! (2D) or 5 (3D) cells wide, so what locality buys is contiguity, and the linear order gives
//! the most of it: the cells of a stencil row along axis 0 are consecutive in memory (one
//! contiguous run of source particles per row, 3 runs in 2D, rows of 5 cells in 3D),
//! consecutive destinations share the same stencil, and the sweep over destinations walks the
//! rows of the grid in order, so the 3 (2D) or 25 (3D) rows in use stay in cache. A Morton
//! order would keep rows of cells together only inside its blocks, split stencil rows into
//! several runs and make the periodic wrap of a stencil irregular, for a gain in page locality
//! that matters at grid sizes well beyond ours (10^6 particles in 3D: 66^3 cells).
//! [`NeighbourSearch::rebuild_in_place`] bins without reordering.
//!
//! [`NeighbourSearch::neighbour_list`] builds, in parallel over destinations, one compressed
//! row of source indices per destination ([`NeighbourList`]). The rule is
//! |x_ij| < `radius_scale` · max(h_i, h_j) with x_ij the periodic minimum image
//! ([`Domain::min_image`]); a particle is its own neighbour. No ghost particles are made.
//! Each task fills one block of [`ROWS_PER_BLOCK`] consecutive rows in place, with one pass
//! over the candidates (no count pass): every candidate of a row is written after the kept
//! ones and kept by advancing a count, without a branch on the outcome; sources in cell order
//! are tested four at a time ([`Lanes`](crate::lanes::Lanes)), with the scalar test's bits. A list rebuilt into
//! the same [`NeighbourList`] ([`NeighbourSearch::neighbour_list_into`]) reuses the blocks'
//! memory. Destinations sorted by cell share the runs of source particles of their stencil,
//! computed once per cell; sources in cell order are read as contiguous slices; away from
//! the periodic boundaries the separations need no minimum image; and in 3D the cells of the
//! stencil that lie farther than the support from the destination are skipped: with cells
//! half the support wide, 560 candidates are left of a support (with the default skin) that
//! holds 195 neighbours, against 1320 with cells a support wide and the stencil's edge and
//! corner cells skipped (which took about half the neighbour search's time in tgv3d at 32³).
//!
//! # Periodic boundaries
//!
//! A periodic axis must be at least two support radii long. Then a pair has at most one
//! periodic image within the support: two images of `x_j` are `L` apart, so if both were
//! closer than the support `s` to `x_i` they would be closer than `2s ≤ L` to each other,
//! which they are not. So the minimum image finds every pair exactly once. The stencil visits
//! each distinct cell once: on a periodic axis of only one or two cells, the cells to the left
//! and to the right are the same cell and are visited once. Positions outside the box on a
//! periodic axis (by any amount) are wrapped for binning; the positions themselves are not
//! changed ([`Domain::wrap`] does that for an integrator).
//!
//! # Determinism
//!
//! The binning, the reordering and every row of a neighbour list are deterministic functions of
//! the particles: the sort is stable (how the work is split over threads changes only the
//! work), and each row lists its neighbours by cell (ascending linear index), then by index
//! within the cell (ascending after a rebuild). Rows are built independently, each into the
//! block of its destination, so a list is bit-identical for any number of threads and any split
//! of the blocks over them. Sums over a row in that order are therefore reproducible too.
//!
//! # Errors
//!
//! Bad input is a [`SphError`](crate::SphError) that names the particle set, the particle and
//! why (a non-positive or NaN h, a non-finite position, a particle outside a non-periodic box,
//! a periodic box shorter than two support radii, a grid with an absurd number of cells, a
//! missing `x` or `h`), found before any neighbour loop runs.

mod bins;
mod cell_list;
mod check;
mod domain;
mod grid;
mod neighbour_list;
mod search;
#[cfg(test)]
mod tests;

pub use cell_list::{DEFAULT_MAX_CELLS, NeighbourSearch};
pub use domain::Domain;
pub use neighbour_list::{NeighbourList, ROWS_PER_BLOCK};
