//! The cell list of one particle set: the cell of every particle and the particles of every
//! cell, by a stable counting sort in parallel over parts of the set.

use std::marker::PhantomData;

use rayon::prelude::*;

use super::domain::Domain;
use super::grid::{Grid, Misplaced};
use crate::particles::ParticleSet;
use crate::types::Vector;

/// The fewest particles in a part of the counting sort (see [`part_len`]).
const MIN_PART_LEN: usize = 2048;

/// Cells per rayon task when the parts' histograms are summed into cell starts: small enough
/// that the 10^4 cells of 10^5 particles in 2D make a few tasks (a serial sum of those took
/// 40 µs).
const CELL_BLOCK: usize = 1 << 12;

/// One particle set binned into the grid.
#[derive(Debug, Clone, Default)]
pub(crate) struct SetCells {
    /// The cell of every particle, by particle index.
    pub(crate) cell: Vec<u32>,
    /// The particles of cell `c` are `sorted[start[c]..start[c + 1]]`; `cells + 1` entries.
    pub(crate) start: Vec<u32>,
    /// Particle indices ordered by cell, by index within a cell (the counting sort is stable).
    /// Meaningful only when the particles are not in cell order (then they would be `0..len`
    /// themselves); otherwise it holds what an earlier rebuild left, its memory kept so that
    /// the scatter, which writes every slot, needs no clearing.
    pub(crate) sorted: Vec<u32>,
    /// The largest smoothing length of the set at binning.
    pub(crate) h_max: f64,
    /// True when the particles are in cell order, so that queries read the particles of a run
    /// of cells as one contiguous slice.
    pub(crate) in_order: bool,
    /// True when every position was inside the box on the periodic axes at binning (not only
    /// wrapped into it), so that pairs away from the periodic boundaries need no image.
    pub(crate) in_box: bool,
    /// For each part of the counting sort in turn, one entry per cell: its histogram, then its
    /// write cursors. Kept to reuse the allocation.
    counts: Vec<u32>,
    /// The cells in the new order while a reordering gathers them. Kept to reuse the
    /// allocation.
    new_cell: Vec<u32>,
}

/// A block of cells as [`SetCells::count_starts`] fills it.
struct CellBlock<'a> {
    /// The slot of the block's first particle.
    first: u32,
    /// The starts of the block's cells.
    start: &'a mut [u32],
    /// Each part's histogram over the block's cells, to become its cursors.
    parts: Vec<&'a mut [u32]>,
}

/// What binning one part of a set found.
#[derive(Debug, Clone, Copy)]
struct PartBins {
    /// Every position could be binned.
    binned: bool,
    /// Every position is in the box on the periodic axes.
    in_box: bool,
    /// The cells do not decrease along the part.
    ascending: bool,
    /// The cells of the first and the last particle.
    first: u32,
    last: u32,
}

impl SetCells {
    /// The number of particles binned.
    pub(crate) fn len(&self) -> usize {
        self.cell.len()
    }

    /// Bins the positions `x` (already checked to be at most `u32::MAX`) and sorts them by
    /// cell. On a position that cannot be binned, gives the first such particle and why,
    /// leaving the cells unusable.
    ///
    /// The set is cut into parts, one per thread ([`part_len`]); each bins its particles and
    /// counts them per cell, the counts are summed into cell starts, and each part writes its
    /// particles' indices to the slots it is given in every cell. Part `k`'s particles of a cell
    /// follow those of the parts before it, so the result is the serial stable sort, the same
    /// for any number of parts. A set found already in cell order is not sorted.
    pub(crate) fn bin<const D: usize>(
        &mut self,
        grid: &Grid<D>,
        domain: &Domain<D>,
        x: &[Vector<D>],
    ) -> Result<(), (usize, Misplaced)> {
        let n = x.len();
        let cells = grid.cells();
        let part_len = part_len(n, cells);
        self.cell.resize(n, 0);
        self.counts.resize(n.div_ceil(part_len) * cells, 0);
        let parts: Vec<PartBins> = self
            .cell
            .par_chunks_mut(part_len)
            .zip(x.par_chunks(part_len))
            .zip(self.counts.par_chunks_mut(cells))
            .map(|((cell, x), counts)| bin_part(grid, domain, x, cell, counts))
            .collect();
        if !parts.iter().all(|p| p.binned) {
            let i = x.iter().position(|x| grid.locate(domain, x).is_err()).expect("unbinned");
            let why = grid.locate(domain, &x[i]).expect_err("unbinned particle");
            return Err((i, why));
        }
        self.in_box = parts.iter().all(|p| p.in_box);
        self.in_order = parts.iter().all(|p| p.ascending) && parts.windows(2).all(|pair| pair[0].last <= pair[1].first);
        self.count_starts(cells, n);
        if !self.in_order {
            self.sorted.resize(n, 0);
            self.scatter(cells, part_len);
        }
        Ok(())
    }

    /// Sums the parts' histograms into the cell starts and turns each part's histogram into
    /// its write cursors: part `k` writes its particles of cell `c` from
    /// `start[c] + (the particles of cell c in parts before k)`. In parallel over blocks of
    /// cells: first the particles in each block, then, from their prefix sum, every block's
    /// starts and cursors.
    fn count_starts(&mut self, cells: usize, n: usize) {
        self.start.resize(cells + 1, 0);
        let counts = &self.counts;
        let in_block: Vec<u32> = (0..cells.div_ceil(CELL_BLOCK))
            .into_par_iter()
            .map(|b| {
                let block = b * CELL_BLOCK..((b + 1) * CELL_BLOCK).min(cells);
                counts.chunks(cells).map(|part| part[block.clone()].iter().sum::<u32>()).sum()
            })
            .collect();
        // Each block's starts and, for every part, its cursors in the block.
        let mut blocks: Vec<CellBlock<'_>> = Vec::with_capacity(in_block.len());
        let mut first = 0;
        for (&count, start) in in_block.iter().zip(self.start[..cells].chunks_mut(CELL_BLOCK)) {
            blocks.push(CellBlock { first, start, parts: Vec::new() });
            first += count;
        }
        for part in self.counts.chunks_mut(cells) {
            for (block, cursors) in blocks.iter_mut().zip(part.chunks_mut(CELL_BLOCK)) {
                block.parts.push(cursors);
            }
        }
        blocks.into_par_iter().for_each(|mut block| {
            let mut next = block.first;
            for (c, start) in block.start.iter_mut().enumerate() {
                *start = next;
                for part in &mut block.parts {
                    let count = part[c];
                    part[c] = next;
                    next += count;
                }
            }
        });
        self.start[cells] = n as u32;
    }

    /// Writes every particle's index to its slot in `sorted`, each part from its own cursors.
    fn scatter(&mut self, cells: usize, part_len: usize) {
        let slots = Slots::new(&mut self.sorted);
        self.cell.par_chunks(part_len).zip(self.counts.par_chunks_mut(cells)).enumerate().for_each(
            |(p, (cell, cursors))| {
                // Particles come in runs of one cell: the run's cursor stays in a register, and
                // goes back to memory only when the cell changes.
                let Some(&first) = cell.first() else { return };
                let (mut run_cell, mut cursor) = (first, cursors[first as usize]);
                for (k, &c) in cell.iter().enumerate() {
                    if c != run_cell {
                        cursors[run_cell as usize] = cursor;
                        (run_cell, cursor) = (c, cursors[c as usize]);
                    }
                    // SAFETY: the cursors of part p in cell c run over the slots
                    // `start[c] + (particles of c in the parts before p)` onwards, one per
                    // particle of c in part p, so no slot is written by two parts or twice.
                    unsafe { slots.write(cursor as usize, (p * part_len + k) as u32) };
                    cursor += 1;
                }
                cursors[run_cell as usize] = cursor;
            },
        );
    }

    /// Reorders `set`, the set binned, into cell order, and records that particle `k` is now
    /// the `k`-th in cell order: the set's properties and the particles' cells are gathered by
    /// `sorted` in one parallel pass ([`ParticleSet::reorder_with`]).
    pub(crate) fn reorder<const D: usize>(&mut self, set: &mut ParticleSet<D>) {
        self.new_cell.resize(self.cell.len(), 0);
        set.reorder_with(&self.sorted, Some((&self.cell, &mut self.new_cell)));
        std::mem::swap(&mut self.cell, &mut self.new_cell);
        self.in_order = true;
    }
}

/// The particles per part of the counting sort of `n` particles into `cells` cells: one part
/// per thread, but no part with fewer particles than [`MIN_PART_LEN`] or than cells, since
/// each part costs a histogram over all cells. The parts change the work, not the result.
fn part_len(n: usize, cells: usize) -> usize {
    n.div_ceil(rayon::current_num_threads()).max(MIN_PART_LEN).max(cells)
}

/// Bins one part: the cells of its positions `x` into `cell`, and their histogram into
/// `counts` (one entry per cell). Stops at the first position that cannot be binned.
fn bin_part<const D: usize>(
    grid: &Grid<D>,
    domain: &Domain<D>,
    x: &[Vector<D>],
    cell: &mut [u32],
    counts: &mut [u32],
) -> PartBins {
    counts.fill(0);
    let mut part = PartBins { binned: true, in_box: true, ascending: true, first: 0, last: 0 };
    // Particles come mostly in runs of one cell (those of a cell stay together between
    // rebuilds), counted as runs: incrementing one entry per particle would wait on the
    // previous increment of the same entry.
    let mut run = 0;
    for (k, (c, x)) in cell.iter_mut().zip(x).enumerate() {
        let Ok((found, in_box)) = grid.locate(domain, x) else {
            part.binned = false;
            return part;
        };
        let found = found as u32;
        *c = found;
        part.in_box &= in_box;
        if k == 0 {
            part.first = found;
        } else if found != part.last {
            counts[part.last as usize] += run;
            run = 0;
        }
        part.ascending &= found >= part.last;
        part.last = found;
        run += 1;
    }
    if run > 0 {
        counts[part.last as usize] += run;
    }
    part
}

/// The entries of a slice, written by several tasks at once at distinct indices: the slots of
/// the counting sort's scatter, which the parts' cursors hand out once each.
struct Slots<'a> {
    ptr: *mut u32,
    len: usize,
    _slice: PhantomData<&'a mut [u32]>,
}

// SAFETY: a `Slots` only writes, at indices its users guarantee distinct (see `write`).
unsafe impl Sync for Slots<'_> {}

impl<'a> Slots<'a> {
    fn new(slice: &'a mut [u32]) -> Self {
        Slots { ptr: slice.as_mut_ptr(), len: slice.len(), _slice: PhantomData }
    }

    /// Writes `value` at `i`.
    ///
    /// # Safety
    /// No other write to `i` happens during the life of the `Slots`.
    #[inline(always)]
    unsafe fn write(&self, i: usize, value: u32) {
        assert!(i < self.len, "slot {i} of {}", self.len);
        // SAFETY: in bounds, and the caller guarantees no other write to `i`.
        unsafe { self.ptr.add(i).write(value) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counting_sort_is_stable_and_complete() {
        let dom = Domain::<1>::periodic(Vector::zeros(), Vector::repeat(4.0)).unwrap();
        let grid = Grid::new(&dom, 0.99, 100).unwrap();
        assert_eq!(grid.cells(), 4);
        let x: Vec<Vector<1>> = [3.5, 0.1, 2.2, 0.7, 3.1, -0.5, 4.2].iter().map(|&v| Vector::repeat(v)).collect();
        let mut cells = SetCells::default();
        cells.bin(&grid, &dom, &x).unwrap();
        assert_eq!(cells.cell, vec![3, 0, 2, 0, 3, 3, 0]);
        assert_eq!(cells.start, vec![0, 3, 3, 4, 7]);
        assert_eq!(cells.sorted, vec![1, 3, 6, 2, 0, 4, 5]);
        assert!(!cells.in_order);
        let mut set = ParticleSet::<1>::new("set", x.len());
        set.set_vector("x", x.clone()).unwrap();
        cells.reorder(&mut set);
        assert!(cells.in_order);
        assert_eq!(cells.cell, vec![0, 0, 0, 2, 3, 3, 3]);
        let reordered: Vec<f64> = set.vector("x").unwrap().iter().map(|x| x[0]).collect();
        assert_eq!(reordered, vec![0.1, 0.7, 4.2, 2.2, 3.5, 3.1, -0.5]);
    }

    #[test]
    fn first_misplaced_particle_is_reported() {
        let dom = Domain::<1>::new(Vector::zeros(), Vector::repeat(4.0), [false]).unwrap();
        let grid = Grid::new(&dom, 1.0, 100).unwrap();
        let x: Vec<Vector<1>> = [1.0, 5.0, f64::NAN].iter().map(|&v| Vector::repeat(v)).collect();
        let mut cells = SetCells::default();
        assert_eq!(cells.bin(&grid, &dom, &x).unwrap_err(), (1, Misplaced::Outside(0)));
    }

    /// Bins `x` on a pool of `threads` threads (so into as many parts), giving the cells,
    /// starts, sorted indices (none when in order) and whether the set was found in order.
    fn bin_on(
        threads: usize,
        grid: &Grid<2>,
        dom: &Domain<2>,
        x: &[Vector<2>],
    ) -> (Vec<u32>, Vec<u32>, Vec<u32>, bool) {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut cells = SetCells::default();
            cells.bin(grid, dom, x).unwrap();
            let sorted = if cells.in_order { Vec::new() } else { cells.sorted };
            (cells.cell, cells.start, sorted, cells.in_order)
        })
    }

    #[test]
    fn parts_sort_as_one_serial_stable_sort() {
        use rand::{RngExt, SeedableRng};
        let dom = Domain::<2>::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap();
        let grid = Grid::new(&dom, 0.05, 1000).unwrap();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        // Some positions outside the box, to be wrapped.
        let x: Vec<Vector<2>> = (0..20_000).map(|_| Vector::from_fn(|_, _| rng.random_range(-0.2..1.2))).collect();
        let (cell, start, sorted, in_order) = bin_on(1, &grid, &dom, &x);
        assert!(!in_order);
        let mut want: Vec<u32> = (0..x.len() as u32).collect();
        want.sort_by_key(|&i| cell[i as usize]);
        assert_eq!(sorted, want);
        assert!(
            (0..grid.cells()).all(|c| sorted[start[c] as usize..start[c + 1] as usize]
                .iter()
                .all(|&i| cell[i as usize] as usize == c))
        );
        for threads in [2, 3, 4] {
            assert_eq!(bin_on(threads, &grid, &dom, &x), (cell.clone(), start.clone(), sorted.clone(), false));
        }
        // In cell order: found so on any number of parts.
        let ordered: Vec<Vector<2>> = sorted.iter().map(|&i| x[i as usize]).collect();
        for threads in [1, 2, 3] {
            let (_, _, sorted, in_order) = bin_on(threads, &grid, &dom, &ordered);
            assert!(in_order, "{threads} threads");
            assert!(sorted.is_empty());
        }
        // Each half in order but not the whole (the two parts on two threads): not in order.
        let mut halves = ordered.clone();
        halves.rotate_left(x.len() / 2);
        for threads in [1, 2, 3] {
            let (_, _, sorted, in_order) = bin_on(threads, &grid, &dom, &halves);
            assert!(!in_order, "{threads} threads");
            assert_eq!(sorted[0] as usize, x.len() - x.len() / 2);
        }
    }
}
