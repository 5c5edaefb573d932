//! The grid of cells over the domain: cell counts per axis, binning of positions, and the
//! runs of cells around a cell that a query visits.

use super::domain::Domain;
use crate::types::Vector;

/// Relative margin by which a cell is wider than the support: binning rounds positions, and the
/// margin keeps a pair closer than the support from landing two cells apart after rounding
/// (up to about 10^8 cells per axis).
pub(crate) const CELL_MARGIN: f64 = 1e-7;

/// Cells per support radius (with the skin) on each axis that a 3D grid takes when it can: 2,
/// so that a neighbour stencil reaches 2 cells on each side. With cells half the support wide
/// and the stencil's cells beyond the support skipped, a support (with the skin) of 3.6 Δx has
/// about 560 candidates, against 1320 for cells as wide as it (the sphere holds 195). In 2D
/// cells stay a support wide (3 × 3 runs of consecutive cells cost less than the skipping),
/// and so do 3D grids that would need more than [`FINE_CELLS_PER_PARTICLE`] cells a particle.
pub(crate) const FINE_REACH: usize = 2;

/// The most cells per particle a grid of half-support cells may have: a sparse box (a few
/// particles in a large open domain) keeps cells a support wide, with 8 times fewer cells.
pub(crate) const FINE_CELLS_PER_PARTICLE: usize = 4;

/// Why a position cannot be binned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Misplaced {
    /// A component is NaN or infinite.
    NotFinite,
    /// Outside the box on this non-periodic axis.
    Outside(usize),
}

/// The distinct cell coordinates a query visits on one axis: up to two inclusive runs,
/// ascending (two when the stencil wraps around a periodic axis).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Span {
    runs: [(usize, usize); 2],
    count: usize,
}

impl Span {
    fn one(first: usize, last: usize) -> Self {
        Span { runs: [(first, last), (0, 0)], count: 1 }
    }

    fn two(a: (usize, usize), b: (usize, usize)) -> Self {
        Span { runs: [a, b], count: 2 }
    }

    fn runs(&self) -> &[(usize, usize)] {
        &self.runs[..self.count]
    }
}

/// A regular grid of `dims[0] × ... × dims[D-1]` cells over the domain, each at least the
/// support radius wide. Cells are numbered linearly with axis 0 fastest:
/// `cell = k0 + dims[0] * (k1 + dims[1] * k2)`.
#[derive(Debug, Clone)]
pub(crate) struct Grid<const D: usize> {
    dims: [usize; D],
    strides: [usize; D],
    lo: Vector<D>,
    hi: Vector<D>,
    side: Vector<D>,
    inv_side: Vector<D>,
    periodic: [bool; D],
    cells: usize,
    /// Cells per support: how many cells a neighbour stencil reaches on each side.
    reach: usize,
}

impl<const D: usize> Grid<D> {
    /// The grid whose cells are at least `support` wide (one cell per axis when `support` is
    /// zero: no particle). On a periodic axis of length `L` that is `floor(L / support)` cells,
    /// so the cells tile the period exactly. Fails with the number of cells it would need when
    /// that is more than `max_cells`.
    pub(crate) fn new(domain: &Domain<D>, support: f64, max_cells: usize) -> Result<Self, f64> {
        Self::with_reach(domain, support, 1, max_cells)
    }

    /// The grid whose cells are at least `support / reach` wide, so that a stencil of `reach`
    /// cells on each side covers the support; as [`new`](Self::new) otherwise.
    pub(crate) fn with_reach(domain: &Domain<D>, support: f64, reach: usize, max_cells: usize) -> Result<Self, f64> {
        let length = domain.length();
        let min_side = support / reach as f64 * (1.0 + CELL_MARGIN);
        let mut counts = [1.0f64; D];
        for a in 0..D {
            if support > 0.0 {
                counts[a] = (length[a] / min_side).floor().max(1.0);
            }
        }
        let total: f64 = counts.iter().product();
        if total > max_cells as f64 {
            return Err(total);
        }
        let mut dims = [1usize; D];
        let mut strides = [1usize; D];
        let mut side = Vector::<D>::zeros();
        let mut inv_side = Vector::<D>::zeros();
        let mut stride = 1;
        for a in 0..D {
            dims[a] = counts[a] as usize;
            strides[a] = stride;
            stride *= dims[a];
            side[a] = length[a] / counts[a];
            inv_side[a] = counts[a] / length[a];
        }
        Ok(Grid {
            dims,
            strides,
            lo: *domain.lo(),
            hi: *domain.hi(),
            side,
            inv_side,
            periodic: domain.periodic_axes(),
            cells: stride,
            reach,
        })
    }

    /// The number of cells.
    pub(crate) fn cells(&self) -> usize {
        self.cells
    }

    /// The number of cells per axis.
    pub(crate) fn dims(&self) -> [usize; D] {
        self.dims
    }

    /// The cell sides.
    pub(crate) fn side(&self) -> Vector<D> {
        self.side
    }

    /// How many cells a neighbour stencil reaches on each side: the cells per support.
    pub(crate) fn stencil_reach(&self) -> usize {
        self.reach
    }

    /// The linear cell of a particle position: wrapped on periodic axes (any distance
    /// outside), required inside `[lo, hi]` on the others.
    #[cfg(test)]
    pub(crate) fn cell_of(&self, domain: &Domain<D>, x: &Vector<D>) -> Result<usize, Misplaced> {
        self.locate(domain, x).map(|(cell, _)| cell)
    }

    /// The linear cell of a particle position, as [`cell_of`](Self::cell_of), and whether the
    /// position lies in `[lo, hi)` on every periodic axis (rather than being wrapped into it).
    /// The inner loop of binning: a position inside the box costs one pair of comparisons
    /// per axis, and only one outside is examined further.
    #[inline(always)]
    pub(crate) fn locate(&self, domain: &Domain<D>, x: &Vector<D>) -> Result<(usize, bool), Misplaced> {
        let mut cell = 0;
        let mut in_box = true;
        for a in 0..D {
            let mut v = x[a];
            // False for NaN too.
            if !(v >= self.lo[a] && v < self.hi[a]) {
                if !v.is_finite() {
                    return Err(Misplaced::NotFinite);
                }
                if self.periodic[a] {
                    v = domain.wrap_axis(a, v);
                    in_box = false;
                } else if v < self.lo[a] || v > self.hi[a] {
                    return Err(Misplaced::Outside(a));
                }
            }
            cell += self.coord(a, v) * self.strides[a];
        }
        Ok((cell, in_box))
    }

    /// The cell coordinates of any finite point: wrapped on periodic axes, clamped to the
    /// nearest cell on the others (a point outside the box still finds the particles within
    /// the support of it, which all lie in the boundary cells). `None` when not finite.
    pub(crate) fn point_coords(&self, domain: &Domain<D>, x: &Vector<D>) -> Option<[usize; D]> {
        let mut k = [0; D];
        for (a, (k, &v)) in k.iter_mut().zip(x.iter()).enumerate() {
            if !v.is_finite() {
                return None;
            }
            let v = if self.periodic[a] { domain.wrap_axis(a, v) } else { v.clamp(self.lo[a], self.hi[a]) };
            *k = self.coord(a, v);
        }
        Some(k)
    }

    /// The lower corner of the cell at coordinates `k`.
    pub(crate) fn cell_lo(&self, k: &[usize; D]) -> Vector<D> {
        Vector::from_fn(|a, _| self.lo[a] + k[a] as f64 * self.side[a])
    }

    /// The coordinates of a linear cell.
    #[inline]
    pub(crate) fn coords(&self, mut cell: usize) -> [usize; D] {
        self.dims.map(|n| {
            let k = cell % n;
            cell /= n;
            k
        })
    }

    /// The coordinate on axis `a` of a value inside `[lo, hi]`.
    #[inline(always)]
    fn coord(&self, a: usize, v: f64) -> usize {
        // Non-negative, so the saturating cast is a floor (to `u32`, which holds any cell
        // coordinate and converts in fewer instructions); `hi` itself goes to the last cell.
        (((v - self.lo[a]) * self.inv_side[a]) as u32 as usize).min(self.dims[a] - 1)
    }

    /// How many cells on each side a query of support radius `support` must reach on axis
    /// `a` (1 for any support up to the one the grid was built for).
    pub(crate) fn reach(&self, a: usize, support: f64) -> usize {
        let cells = (support * (1.0 + CELL_MARGIN) / self.side[a]).ceil();
        if cells.is_nan() || cells <= 1.0 { 1 } else { cells.min(self.dims[a] as f64) as usize }
    }

    /// True when a pair found through the stencil around cell `k` may need its periodic image:
    /// the stencil ([`stencil_reach`](Self::stencil_reach) cells on each side) wraps around a
    /// periodic axis, or that axis has fewer than 2 reach + 4 cells. Otherwise two particles in
    /// the box and in the stencil are less than reach + 1 cells, less than half the period less
    /// a cell, apart on every periodic axis: the separation is its own minimum image (bit for
    /// bit, since `min_image` leaves components under half a period alone), and stays so for
    /// particles that moved by up to half a cell since binning.
    pub(crate) fn needs_images(&self, k: &[usize; D]) -> bool {
        let reach = self.reach;
        (0..D)
            .any(|a| self.periodic[a] && (self.dims[a] < 2 * reach + 4 || k[a] < reach || k[a] + reach >= self.dims[a]))
    }

    /// The distinct coordinates within `reach` cells of coordinate `k` on axis `a`, each once:
    /// wrapped on a periodic axis, clipped on the others. A periodic axis with fewer than
    /// `2 reach + 1` cells is visited whole, once, so a cell is never visited twice.
    pub(crate) fn span(&self, a: usize, k: usize, reach: usize) -> Span {
        let n = self.dims[a];
        if !self.periodic[a] {
            return Span::one(k.saturating_sub(reach), (k + reach).min(n - 1));
        }
        if 2 * reach + 1 >= n {
            Span::one(0, n - 1)
        } else if k < reach {
            Span::two((0, k + reach), (k + n - reach, n - 1))
        } else if k + reach >= n {
            Span::two((0, k + reach - n), (k - reach, n - 1))
        } else {
            Span::one(k - reach, k + reach)
        }
    }

    /// The spans of all axes around cell coordinates `k`.
    pub(crate) fn spans(&self, k: &[usize; D], reach: &[usize; D]) -> [Span; D] {
        std::array::from_fn(|a| self.span(a, k[a], reach[a]))
    }

    /// Calls `f(first, last, k)` for every run of consecutive linear cells `first..=last` of the
    /// block of cells that `spans` describes, in ascending cell order: runs along axis 0, for
    /// every combination of the coordinates on the other axes. `k` holds the coordinates of
    /// cell `first` (so that a caller needs no division to find them).
    pub(crate) fn for_each_run(&self, spans: &[Span; D], mut f: impl FnMut(usize, usize, &[usize; D])) {
        if D == 0 {
            return;
        }
        // An odometer over axes 1..D, axis 1 turning fastest (it has the smallest stride).
        let mut run = [0usize; D];
        let mut k: [usize; D] = std::array::from_fn(|a| spans[a].runs[0].0);
        loop {
            let base: usize = (1..D).map(|a| k[a] * self.strides[a]).sum();
            for &(first, last) in spans[0].runs() {
                k[0] = first;
                f(base + first, base + last, &k);
            }
            let mut a = 1;
            loop {
                if a == D {
                    return;
                }
                let span = &spans[a];
                if k[a] < span.runs[run[a]].1 {
                    k[a] += 1;
                    break;
                }
                if run[a] + 1 < span.count {
                    run[a] += 1;
                    k[a] = span.runs[run[a]].0;
                    break;
                }
                run[a] = 0;
                k[a] = span.runs[0].0;
                a += 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(lengths: [f64; 2], periodic: [bool; 2], support: f64) -> (Domain<2>, Grid<2>) {
        let dom = Domain::new(Vector::<2>::zeros(), Vector::<2>::new(lengths[0], lengths[1]), periodic).unwrap();
        let g = Grid::new(&dom, support, 1 << 20).unwrap();
        (dom, g)
    }

    fn cells_visited(g: &Grid<2>, k: [usize; 2]) -> Vec<usize> {
        let mut out = Vec::new();
        g.for_each_run(&g.spans(&k, &[1, 1]), |a, b, first| {
            assert_eq!(*first, g.coords(a), "the coordinates of the run's first cell");
            out.extend(a..=b)
        });
        out
    }

    #[test]
    fn cell_counts_floor_the_box_over_the_support() {
        let (_, g) = grid([1.0, 0.75], [true, false], 0.1);
        assert_eq!(g.dims(), [9, 7]);
        assert!(g.side()[0] >= 0.1 && g.side()[1] >= 0.1);
        // An exact multiple loses one cell to the margin, so cells stay wider than the support.
        let (_, g) = grid([1.0, 0.5], [true, true], 0.25);
        assert_eq!(g.dims(), [3, 1]);
        let (_, g) = grid([1.0, 1.0], [true, true], 0.0);
        assert_eq!(g.cells(), 1);
    }

    #[test]
    fn too_many_cells_is_reported() {
        let dom = Domain::<2>::periodic(Vector::zeros(), Vector::repeat(1e6)).unwrap();
        assert!(Grid::new(&dom, 1e-3, 1 << 20).unwrap_err() > 9.9e17);
        let total = Grid::new(&dom, 1e-300, 1 << 20).unwrap_err();
        assert!(total.is_infinite());
    }

    #[test]
    fn binning_wraps_periodic_axes_and_rejects_outside() {
        let (dom, g) = grid([1.0, 1.0], [true, false], 0.25);
        assert_eq!(g.dims(), [3, 3]);
        let cell = |x: f64, y: f64| g.cell_of(&dom, &Vector::<2>::new(x, y));
        assert_eq!(cell(0.0, 0.0), Ok(0));
        assert_eq!(cell(1.0f64.next_down(), 1.0), Ok(2 + 3 * 2));
        assert_eq!(cell(-1e-12, 0.5), Ok(2 + 3));
        assert_eq!(cell(1.0, 0.5), Ok(3));
        assert_eq!(cell(0.5, 1.0 + 1e-12), Err(Misplaced::Outside(1)));
        assert_eq!(cell(f64::NAN, 0.5), Err(Misplaced::NotFinite));
        assert_eq!(g.point_coords(&dom, &Vector::<2>::new(0.5, 7.0)), Some([1, 2]));
        assert_eq!(g.coords(2 + 3 * 2), [2, 2]);
    }

    #[test]
    fn stencils_visit_each_cell_once_in_ascending_order() {
        // 5 × 4 cells, periodic in x only.
        let (_, g) = grid([5.0, 4.0], [true, false], 1.0 - 1e-3);
        assert_eq!(g.dims(), [5, 4]);
        assert_eq!(cells_visited(&g, [0, 0]), vec![0, 1, 4, 5, 6, 9]);
        assert_eq!(cells_visited(&g, [2, 1]), vec![1, 2, 3, 6, 7, 8, 11, 12, 13]);
        assert_eq!(cells_visited(&g, [4, 3]), vec![10, 13, 14, 15, 18, 19]);
        // Two cells on a periodic axis: both, once each.
        let (_, g) = grid([2.0, 2.0], [true, true], 1.0 - 1e-3);
        assert_eq!(cells_visited(&g, [1, 0]), vec![0, 1, 2, 3]);
        // One cell.
        let (_, g) = grid([2.0, 2.0], [true, true], 1.5);
        assert_eq!(cells_visited(&g, [0, 0]), vec![0]);
    }

    #[test]
    fn reach_grows_with_the_query_support() {
        let (_, g) = grid([10.0, 10.0], [true, true], 1.0);
        assert_eq!(g.reach(0, 0.5), 1);
        assert_eq!(g.reach(0, 1.0), 1);
        assert_eq!(g.reach(0, 2.5), 3);
        assert_eq!(g.reach(0, 1e300), g.dims()[0]);
        let mut out = Vec::new();
        g.for_each_run(&g.spans(&[0, 0], &[2, 0]), |a, b, _| out.extend(a..=b));
        assert_eq!(out, vec![0, 1, 2, 7, 8]);
    }
}
