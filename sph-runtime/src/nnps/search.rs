//! The queries of a neighbour search: neighbour lists (parallel over destinations) and the
//! neighbours of an arbitrary point.

use std::ops::Range;

use rayon::prelude::*;

use super::bins::SetCells;
use super::cell_list::NeighbourSearch;
use super::domain::Domain;
use super::grid::Grid;
use super::neighbour_list::{Block, NeighbourList, ROWS_PER_BLOCK};
use crate::error::{Result, SphError};
use crate::lanes::{LANES, LaneVector, Lanes};
use crate::particles::{ParticleSet, Particles, names};
use crate::types::Vector;

/// Particles per rayon task when the smoothing lengths are checked.
const MIN_LEN: usize = 4096;

/// One particle set as a query reads it.
struct SetView<'a, const D: usize> {
    x: &'a [Vector<D>],
    h: &'a [f64],
    cells: &'a SetCells,
}

impl<const D: usize> NeighbourSearch<D> {
    /// The neighbours in set `src` of every particle of set `dst` (indices into
    /// [`Particles::sets`]), from the positions as they are now and the binning of the last
    /// rebuild.
    ///
    /// Neighbour rule: |x_ij| < `radius_scale` · max(h_i, h_j) (plus the
    /// [`skin`](Self::set_skin), if any), with x_ij = x_i - x_j the periodic minimum image. A particle is its own neighbour when `dst == src` (the PySPH
    /// convention: the self-contribution W(0) is included). Rows are ordered by cell (linear
    /// index, ascending), then by index, the same for any number of threads. Built in parallel
    /// over destinations.
    ///
    /// The result is exact for the positions and smoothing lengths of the last rebuild, and
    /// still exact after each particle moved by at most half the excess of the stencil's reach
    /// over the support and the skin (the [`cell_sides`](Self::cell_sides), twice them where
    /// 3D cells are half the support, less the [`support`](Self::support) and the [`skin`](Self::skin)) on every axis;
    /// beyond that, pairs can be missed: rebuild after the particles move.
    ///
    /// # Panics
    ///
    /// Where [`neighbour_list_into`](Self::neighbour_list_into) fails, with its message.
    pub fn neighbour_list(&self, particles: &Particles<D>, dst: usize, src: usize) -> NeighbourList {
        let mut list = NeighbourList::new();
        if let Err(e) = self.neighbour_list_into(particles, dst, src, &mut list) {
            panic!("neighbour list of set {dst} from set {src}: {e}");
        }
        list
    }

    /// [`neighbour_list`](Self::neighbour_list) into an existing list, reusing its memory.
    ///
    /// Fails when there was no successful rebuild, when `dst` or `src` is not a set, when a
    /// set's size changed since the rebuild, or when its smoothing lengths grew beyond the
    /// support the grid was built for (or became NaN).
    pub fn neighbour_list_into(
        &self,
        particles: &Particles<D>,
        dst: usize,
        src: usize,
        list: &mut NeighbourList,
    ) -> Result<()> {
        let grid = self.grid_checked(particles)?;
        let d = self.view(particles, dst)?;
        let s = self.view(particles, src)?;
        self.check_h(&particles.sets()[dst], d.h)?;
        let src_h_max = self.check_h(&particles.sets()[src], s.h)?;
        let sides = grid.side();
        let builder = RowBuilder {
            domain: &self.domain,
            grid,
            radius_scale: self.radius_scale,
            src_h_max,
            skin: self.skin,
            slack: (grid.stencil_reach() as f64 * sides.min() - (self.support + self.skin)).max(0.0)
                + 1e-9 * sides.min(),
            in_box: d.cells.in_box && s.cells.in_box,
            src: &s,
        };
        list.fill(d.x.len(), |first, block| {
            let rows = first..(first + ROWS_PER_BLOCK).min(d.x.len());
            builder.fill(&d, rows, block);
        });
        Ok(())
    }

    /// The neighbours within the support now, from a list with a skin: row `i` of `list` gets
    /// the entries of row `i` of `wide` that satisfy the rule of
    /// [`neighbour_list`](Self::neighbour_list) without the skin (|x_ij| < `radius_scale` ·
    /// max(h_i, h_j), same rounding), in the order of `wide`. When `wide` was built with a skin
    /// and every particle has moved by less than half the skin since (h unchanged), that is
    /// every neighbour. Much cheaper than a new list: it looks at the pairs of `wide` only, not
    /// at every particle of the stencil's cells. In parallel over destinations.
    ///
    /// Fails when `dst` or `src` is not a set, or when `wide` has not one row per destination.
    pub fn narrow_list_into(
        &self,
        particles: &Particles<D>,
        dst: usize,
        src: usize,
        wide: &NeighbourList,
        list: &mut NeighbourList,
    ) -> Result<()> {
        let point = |set: usize| -> Result<(&[Vector<D>], &[f64])> {
            let p = particles.sets().get(set).ok_or_else(|| SphError::BadSetting {
                what: "neighbour search".into(),
                reason: format!("no particle set {set}: there are {}", particles.sets().len()),
            })?;
            Ok((p.vector(names::POSITION)?, p.scalar(names::SMOOTHING_LENGTH)?))
        };
        let ((xd, hd), (xs, hs)) = (point(dst)?, point(src)?);
        if wide.len() != xd.len() {
            return Err(SphError::BadSetting {
                what: "narrowing a neighbour list".into(),
                reason: format!("the list has {} rows for {} destinations", wide.len(), xd.len()),
            });
        }
        let (rs, domain) = (self.radius_scale, &self.domain);
        // No source's support exceeds this: a destination's at least as large is the pair's
        // (max(rs hi, rs hj) = rs hi, bit for bit), and its row needs no source's h.
        let src_support = rs * hs.par_iter().copied().with_min_len(MIN_LEN).reduce(|| 0.0, f64::max);
        list.fill(xd.len(), |first, block| {
            let mut found: Vec<u32> = Vec::new();
            for i in first..(first + ROWS_PER_BLOCK).min(xd.len()) {
                let row = wide.neighbours(i);
                found.resize(found.len().max(row.len()), 0);
                let (xi, si) = (xd[i], rs * hd[i]);
                // Without branches on the outcome, as in a list build.
                let n = if si >= src_support {
                    narrow_row(domain, xi, xs, row, &mut found, |_| Lanes::splat(si), |_| si)
                } else {
                    narrow_row(
                        domain,
                        xi,
                        xs,
                        row,
                        &mut found,
                        |j| Lanes::splat(si).max(Lanes::build(|k| rs * hs[j[k]])),
                        |j| si.max(rs * hs[j]),
                    )
                };
                block.push_row(&found[..n]);
            }
        });
        Ok(())
    }

    /// Calls `f(j, x - x_j, r)` (minimum image, and its length r) for every particle `j` of set
    /// `src` with r < `radius_scale` · max(h, h_j), in order of cell, then index. For
    /// interpolation onto grids: `x` may be anywhere (outside the box on a non-periodic axis
    /// too) and `h` any size; `h` ≤ 0 counts only the particles' own h. Every particle is
    /// reported at most once (with its nearest image, should `radius_scale` · h exceed half a
    /// periodic box). Nothing is reported for a point that is not finite.
    ///
    /// Uses the smoothing lengths of the last rebuild to bound the search.
    ///
    /// # Panics
    ///
    /// When there was no successful rebuild, when `src` is not a set, or when its size changed
    /// since the rebuild.
    pub fn for_each_neighbour_of_point(
        &self,
        particles: &Particles<D>,
        src: usize,
        x: Vector<D>,
        h: f64,
        mut f: impl FnMut(usize, Vector<D>, f64),
    ) {
        let checked = self.grid_checked(particles).and_then(|grid| Ok((grid, self.view(particles, src)?)));
        let (grid, s) = match checked {
            Ok(found) => found,
            Err(e) => panic!("neighbours of a point in set {src}: {e}"),
        };
        let Some(k) = grid.point_coords(&self.domain, &x) else {
            return;
        };
        let rs = self.radius_scale;
        let support = rs * h.max(s.cells.h_max);
        let reach = std::array::from_fn(|a| grid.reach(a, support));
        let start = &s.cells.start;
        grid.for_each_run(&grid.spans(&k, &reach), |first, last, _| {
            let run = start[first] as usize..start[last + 1] as usize;
            let mut visit = |j: usize| {
                let d = self.domain.min_image(x - s.x[j]);
                let r2 = d.norm_squared();
                let sj = rs * h.max(s.h[j]);
                if r2 < sj * sj {
                    f(j, d, r2.sqrt());
                }
            };
            if s.cells.in_order {
                run.for_each(visit);
            } else {
                s.cells.sorted[run].iter().for_each(|&j| visit(j as usize));
            }
        });
    }

    /// The grid, when the last rebuild succeeded for these sets.
    fn grid_checked(&self, particles: &Particles<D>) -> Result<&Grid<D>> {
        let grid = self.grid.as_ref().ok_or_else(|| SphError::BadSetting {
            what: "neighbour search".into(),
            reason: "no successful rebuild yet: call rebuild before querying".into(),
        })?;
        if particles.sets().len() != self.sets.len() {
            return Err(SphError::BadSetting {
                what: "neighbour search".into(),
                reason: format!(
                    "the last rebuild binned {} particle sets, there are {} now: rebuild after \
                     adding sets",
                    self.sets.len(),
                    particles.sets().len()
                ),
            });
        }
        Ok(grid)
    }

    /// One set with its cell list, checked to be the size it was binned at.
    fn view<'a>(&'a self, particles: &'a Particles<D>, set: usize) -> Result<SetView<'a, D>> {
        let Some(p) = particles.sets().get(set) else {
            return Err(SphError::BadSetting {
                what: "neighbour search".into(),
                reason: format!("no particle set {set}: there are {}", particles.sets().len()),
            });
        };
        let cells = &self.sets[set];
        if p.len() != cells.len() {
            return Err(SphError::BadSetting {
                what: format!("particle set `{}`", p.name()),
                reason: format!(
                    "it has {} particles, the last rebuild binned {}: rebuild after adding or \
                     removing particles",
                    p.len(),
                    cells.len()
                ),
            });
        }
        Ok(SetView { x: p.vector(names::POSITION)?, h: p.scalar(names::SMOOTHING_LENGTH)?, cells })
    }

    /// The largest smoothing length of a set now; fails when it is too large for the grid (or
    /// NaN).
    fn check_h(&self, set: &ParticleSet<D>, h: &[f64]) -> Result<f64> {
        // NaN wins, so a NaN h fails the test below.
        let h_max =
            h.par_iter().copied().with_min_len(MIN_LEN).reduce(|| 0.0, |a, b| if a.is_nan() || a > b { a } else { b });
        // The same product as at the rebuild, so the h of the rebuild always passes.
        if h_max.is_nan() || self.radius_scale * h_max > self.support {
            return Err(SphError::BadSetting {
                what: format!("particle set `{}`", set.name()),
                reason: format!(
                    "its largest smoothing length is now {h_max}, more than the {} the last \
                     rebuild binned for: rebuild after changing h",
                    self.largest_h
                ),
            });
        }
        Ok(h_max)
    }
}

/// Builds neighbour rows of destinations against one source set.
struct RowBuilder<'a, const D: usize> {
    domain: &'a Domain<D>,
    grid: &'a Grid<D>,
    radius_scale: f64,
    /// The largest smoothing length of the sources.
    src_h_max: f64,
    /// The distance beyond the support that the rows reach.
    skin: f64,
    /// How much farther than the support a stencil cell must be to be skipped: the excess of
    /// the cell side over the support (so particles that moved that little since binning are
    /// still found, as without skipping), plus a hair for rounding.
    slack: f64,
    /// Both sets were inside the box at binning: pairs away from the boundaries need no image.
    in_box: bool,
    src: &'a SetView<'a, D>,
}

impl<const D: usize> RowBuilder<'_, D> {
    /// Appends the rows of destinations `rows` to `block`.
    fn fill(&self, dst: &SetView<'_, D>, rows: Range<usize>, block: &mut Block) {
        if self.src.cells.in_order {
            self.fill_rows::<true>(dst, rows, block)
        } else {
            self.fill_rows::<false>(dst, rows, block)
        }
    }

    /// [`fill`](Self::fill), for sources in cell order (`IN_ORDER`) or not.
    fn fill_rows<const IN_ORDER: bool>(&self, dst: &SetView<'_, D>, rows: Range<usize>, block: &mut Block) {
        // The cells around the current destination cell; destinations sorted by cell share
        // them, so they are recomputed only when the cell changes.
        let mut stencil: Vec<StencilRun<D>> = Vec::with_capacity((2 * self.grid.stencil_reach() + 1).pow(D as u32));
        let mut stencil_cell = u32::MAX;
        let mut cell_lo = Vector::<D>::zeros();
        let mut images = true;
        // Room for every candidate of a row: each is written, and kept by advancing the count.
        let mut found: Vec<u32> = Vec::new();
        for i in rows {
            let cell = dst.cells.cell[i];
            if cell != stencil_cell {
                let k = self.grid.coords(cell as usize);
                let candidates = self.stencil(&k, &mut stencil);
                // The lanes of a run's last four may write up to three past its candidates.
                if found.len() < candidates + LANES {
                    found.resize(candidates + LANES, 0);
                }
                images = !self.in_box || self.grid.needs_images(&k);
                cell_lo = self.grid.cell_lo(&k);
                stencil_cell = cell;
            }
            let (xi, hi) = (dst.x[i], dst.h[i]);
            let faces = if skips_cells::<D>() { self.face_distances(&xi, &cell_lo) } else { [[0.0; CODES]; D] };
            let n = if images {
                self.row::<IN_ORDER, true>(xi, hi, &stencil, &faces, &mut found)
            } else {
                self.row::<IN_ORDER, false>(xi, hi, &stencil, &faces, &mut found)
            };
            block.push_row(&found[..n]);
        }
    }

    /// The runs of source cells within the grid's stencil reach of cell coordinates `k`
    /// (consecutive cells along axis 0), ascending, each with its cells' particles and where
    /// they lie (see [`StencilRun`]); where cells are not skipped, runs that touch are merged.
    /// Gives the number of particles in them.
    fn stencil(&self, k: &[usize; D], stencil: &mut Vec<StencilRun<D>>) -> usize {
        stencil.clear();
        let start = &self.src.cells.start;
        let dims = self.grid.dims();
        let reach = self.grid.stencil_reach();
        let spans = self.grid.spans(k, &[reach; D]);
        let code = |ax: usize, kc: usize| offset_code(k[ax], kc, dims[ax], self.domain.is_periodic(ax), reach);
        let mut candidates = 0;
        self.grid.for_each_run(&spans, |first, last, kc| {
            let (a, b) = (start[first], start[last + 1]);
            if a == b {
                return;
            }
            candidates += (b - a) as usize;
            if !skips_cells::<D>() {
                match stencil.last_mut() {
                    Some(prev) if prev.starts[prev.cells as usize] == a => prev.starts[prev.cells as usize] = b,
                    _ => stencil.push(StencilRun::whole(a, b)),
                }
                return;
            }
            debug_assert!(last - first < CODES, "a run of a stencil spans at most its width");
            let mut run = StencilRun::whole(a, b);
            run.cells = (last - first + 1) as u8;
            for (c, cell) in (first..=last).enumerate() {
                run.starts[c] = start[cell];
                run.codes[c] = code(0, kc[0] + c);
            }
            run.starts[run.cells as usize] = b;
            run.side = std::array::from_fn(|ax| if ax == 0 { 0 } else { code(ax, kc[ax]) });
            stencil.push(run);
        });
        candidates
    }

    /// The squared distances from `xi` to the cells up to the stencil's reach from its own (at
    /// `cell_lo`) on each axis, indexed by [`StencilRun::codes`] and [`StencilRun::side`];
    /// never more than the true distances, also for a particle that has left its cell since
    /// binning.
    #[inline(always)]
    fn face_distances(&self, xi: &Vector<D>, cell_lo: &Vector<D>) -> [[f64; CODES]; D] {
        let (side, length) = (self.grid.side(), self.domain.length());
        std::array::from_fn(|a| {
            let mut u = xi[a] - cell_lo[a];
            // On a periodic axis, the image of xi nearest to the cell's centre: the position
            // binned there may lie whole periods away, or have crossed the boundary since.
            let off_centre = u - 0.5 * side[a];
            if self.domain.is_periodic(a) && off_centre.abs() > 0.5 * length[a] {
                u -= length[a] * (off_centre / length[a]).round();
            }
            let mut table = [0.0; CODES];
            let reach = self.grid.stencil_reach();
            for m in 1..=reach {
                let farther = (m - 1) as f64 * side[a];
                let below = (u + farther).max(0.0);
                let above = (side[a] - u + farther).max(0.0);
                table[m] = below * below;
                table[reach + m] = above * above;
            }
            table
        })
    }

    /// Writes the neighbours of a destination at `xi` with smoothing length `hi` to the front
    /// of `found` (as long as all candidates of `stencil`, and [`LANES`] more) and gives their
    /// number. In 3D, cells whose distance from `xi` (from `faces`) exceeds the largest support
    /// are skipped: of the 5³ cells of half the support, those off the sphere's edges and
    /// corners.
    ///
    /// Without branches on the outcome: every candidate is written at the end of the kept ones
    /// and kept by advancing the count, since whether a candidate is in is hard to predict.
    /// Sources in cell order are tested four at a time ([`Lanes`]), with the scalar test's
    /// bits lane by lane. With `IMAGES` false the separation is taken as it is (see
    /// [`Grid::needs_images`]).
    #[inline(always)]
    fn row<const IN_ORDER: bool, const IMAGES: bool>(
        &self,
        xi: Vector<D>,
        hi: f64,
        stencil: &[StencilRun<D>],
        faces: &[[f64; CODES]; D],
        found: &mut [u32],
    ) -> usize {
        let rs = self.radius_scale;
        let si = rs * hi;
        // A cell farther than this holds no neighbour.
        let reach = rs * hi.max(self.src_h_max) + self.skin + self.slack;
        let reach2 = reach * reach;
        let (x, h) = (self.src.x, self.src.h);
        // In or not: r² < (rs max(hi, hj) + skin)², with max(rs hi, rs hj) the same rounding
        // as rs max(hi, hj); adding a skin of 0 changes no bit.
        let skin = self.skin;
        let here = LaneVector::<D>::splat(xi);
        let within = |xj: &Vector<D>, hj: f64| {
            let d = xi - xj;
            let r2 = if IMAGES { self.domain.min_image(d) } else { d }.norm_squared();
            let s = si.max(rs * hj) + skin;
            r2 < s * s
        };
        let mut n = 0;
        for run in stencil {
            let (a, b) = if skips_cells::<D>() {
                // The run's cells within reach. Their distances on axis 0 grow away from the
                // destination's cell, so they are consecutive: one loop over their particles.
                let (mut first, mut end) = (run.cells as usize, 0);
                for c in 0..run.cells as usize {
                    let gap2 = (1..D).fold(faces[0][run.codes[c] as usize], |g, a| g + faces[a][run.side[a] as usize]);
                    if gap2 < reach2 {
                        first = first.min(c);
                        end = c + 1;
                    }
                }
                if first >= end {
                    continue;
                }
                (run.starts[first] as usize, run.starts[end] as usize)
            } else {
                (run.starts[0] as usize, run.starts[run.cells as usize] as usize)
            };
            if IN_ORDER {
                // The run's particles are source indices a..b, read four at a time, the last
                // chunk's lanes past the run repeating its last particle and left out.
                for k in (a..b).step_by(LANES) {
                    let mut j = [0; LANES];
                    for (l, j) in j.iter_mut().enumerate() {
                        *j = (k + l).min(b - 1);
                    }
                    let there = LaneVector::<D>::build(|ax, _| Lanes::build(|l| x[j[l]][ax]));
                    let d = here - there;
                    let r2 = if IMAGES { self.domain.min_image_lanes(d) } else { d }.norm_squared();
                    let s = Lanes::splat(si).max(Lanes::build(|l| h[j[l]]) * rs) + skin;
                    let inside = r2.lt(s * s).bits() & ((1 << (b - k).min(LANES)) - 1);
                    for l in 0..LANES {
                        found[n] = (k + l) as u32;
                        n += ((inside >> l) & 1) as usize;
                    }
                }
            } else {
                for &j in &self.src.cells.sorted[a..b] {
                    found[n] = j;
                    n += usize::from(within(&x[j as usize], h[j as usize]));
                }
            }
        }
        n
    }
}

/// Writes the entries `j` of `row` with |x_i − x_j| (minimum image) < `support(j)` to the front
/// of `found` and gives their number, in the order of `row`, without branches on the outcome.
/// Four entries at a time ([`Lanes`]; `lane_support` is `support` of four), the last
/// `len % 4` one by one, with the same bits either way: the lanes' minimum image, squares and
/// sums are the scalar ones lane by lane. Generic in the supports so that a constant one is
/// folded into the loop.
#[inline(always)]
fn narrow_row<const D: usize>(
    domain: &Domain<D>,
    xi: Vector<D>,
    xs: &[Vector<D>],
    row: &[u32],
    found: &mut [u32],
    lane_support: impl Fn(&[usize; LANES]) -> Lanes,
    support: impl Fn(usize) -> f64,
) -> usize {
    let (chunks, rest) = row.as_chunks::<LANES>();
    let here = LaneVector::<D>::splat(xi);
    let mut n = 0;
    for chunk in chunks {
        let mut j = [0; LANES];
        for (j, &c) in j.iter_mut().zip(chunk) {
            *j = c as usize;
        }
        let there = LaneVector::<D>::build(|a, _| Lanes::build(|k| xs[j[k]][a]));
        let r2 = domain.min_image_lanes(here - there).norm_squared();
        let s = lane_support(&j);
        let inside = r2.lt(s * s).bits();
        for (k, &c) in chunk.iter().enumerate() {
            found[n] = c;
            n += ((inside >> k) & 1) as usize;
        }
    }
    for &j in rest {
        let r2 = domain.min_image(xi - xs[j as usize]).norm_squared();
        let s = support(j as usize);
        found[n] = j;
        n += usize::from(r2 < s * s);
    }
    n
}

/// True when stencil cells beyond the support are skipped: in 3D, where with cells half the
/// support wide it leaves 560 candidates of 1 000 in the 5³ cells (with cells a support wide,
/// skipping left 1320 of 1730); in 2D, with cells a support wide, it would save a tenth and
/// cost more than it saves, so there runs of consecutive cells are scanned whole.
const fn skips_cells<const D: usize>() -> bool {
    D >= 3
}

/// The largest reach of a stencil, in cells on each side of its own.
const MAX_REACH: usize = super::grid::FINE_REACH;

/// The number of codes of [`offset_code`]: the cell itself, `MAX_REACH` below, `MAX_REACH` above.
const CODES: usize = 2 * MAX_REACH + 1;

/// Where stencil cell coordinate `kc` lies on one axis of `n` cells relative to the
/// destination's `k`, as an index into [`RowBuilder::face_distances`]'s table: 0 for the same
/// cell, m for m cells below, `reach` + m for m cells above. On a periodic axis so short
/// that the cell is within reach both ways, 0: no skipping on that axis (never a neighbour
/// missed, only fewer cells skipped).
fn offset_code(k: usize, kc: usize, n: usize, periodic: bool, reach: usize) -> u8 {
    let (below, above) =
        if periodic { ((k + n - kc) % n, (kc + n - k) % n) } else { (k.wrapping_sub(kc), kc.wrapping_sub(k)) };
    let code = if kc == k || (below <= reach && above <= reach) {
        0
    } else if below <= reach {
        below
    } else {
        reach + above
    };
    code as u8
}

/// A run of consecutive source cells (along axis 0) of a destination cell's stencil.
#[derive(Debug, Clone, Copy)]
struct StencilRun<const D: usize> {
    /// The particles of its `c`-th cell are `sorted[starts[c]..starts[c + 1]]`
    /// (`starts[c]..starts[c + 1]` themselves when in cell order), for `c < cells`.
    starts: [u32; CODES + 1],
    /// The number of its cells (1 for a merged run where cells are not skipped).
    cells: u8,
    /// Where each cell lies on axis 0 ([`offset_code`]).
    codes: [u8; CODES],
    /// Where the run lies on the other axes ([`offset_code`]; entry 0 unused).
    side: [u8; D],
}

impl<const D: usize> StencilRun<D> {
    /// The particles `a..b`, as one cell.
    fn whole(a: u32, b: u32) -> Self {
        let mut starts = [0; CODES + 1];
        (starts[0], starts[1]) = (a, b);
        StencilRun { starts, cells: 1, codes: [0; CODES], side: [0; D] }
    }
}
