//! Recursive coordinate bisection: a box's longest axis cut where the particle count splits in
//! proportion to the ranks on either side, each side cut again, down to one box a rank.

use std::ops::Range;

use super::{Decomposition, Node, Region};
use crate::error::{Result, SphError};
use crate::nnps::Domain;
use crate::types::Vector;

impl<const D: usize> Decomposition<D> {
    /// The domain cut into `ranks` boxes holding as many of `positions` each as the cuts allow.
    ///
    /// A box of `ranks = p` is cut so that its first `p / 2` ranks get `p / 2` parts in `p` of
    /// its particles, along its longest axis (the next longest when the particles there cannot
    /// be told apart). Cuts fall halfway between two particles, never on one, so no particle
    /// is on a boundary; a cut moves from the ideal count to the nearest gap between distinct
    /// coordinates, so a lattice plane is never split.
    ///
    /// Fails when `ranks` is zero or exceeds the particle count (every rank owns at least one
    /// particle), or when coinciding particles leave some box with no cut that gives each
    /// side one particle a rank.
    pub fn bisect(domain: &Domain<D>, positions: &[Vector<D>], ranks: usize) -> Result<Self> {
        let bad = |reason: String| SphError::BadSetting { what: "the domain decomposition".into(), reason };
        if ranks == 0 {
            return Err(bad("the number of ranks is 0: it must be at least 1".into()));
        }
        if ranks > positions.len() {
            return Err(bad(format!(
                "{ranks} ranks for {} particles: every rank must own at least one particle",
                positions.len()
            )));
        }
        let wrapped: Vec<Vector<D>> = positions.iter().map(|x| domain.wrap(*x)).collect();
        let mut builder = Builder { positions: &wrapped, nodes: Vec::new(), regions: vec![None; ranks] };
        let mut particles: Vec<usize> = (0..positions.len()).collect();
        let whole = Region { lo: *domain.lo(), hi: *domain.hi() };
        builder.split(whole, &mut particles, 0..ranks).map_err(bad)?;
        let regions = builder.regions.into_iter().map(|r| r.expect("every rank gets a box")).collect();
        Ok(Decomposition { domain: domain.clone(), nodes: builder.nodes, regions })
    }
}

/// The tree of cuts and the boxes, as they are made.
struct Builder<'a, const D: usize> {
    positions: &'a [Vector<D>],
    nodes: Vec<Node>,
    regions: Vec<Option<Region<D>>>,
}

impl<const D: usize> Builder<'_, D> {
    /// Cuts `region`, holding `particles`, among `ranks`; returns its node.
    fn split(&mut self, region: Region<D>, particles: &mut [usize], ranks: Range<usize>) -> Result<usize, String> {
        let node = self.nodes.len();
        self.nodes.push(Node::Rank(ranks.start));
        if ranks.len() == 1 {
            self.regions[ranks.start] = Some(region);
            return Ok(node);
        }
        let below_ranks = ranks.len() / 2;
        let allowed = below_ranks..=particles.len() - (ranks.len() - below_ranks);
        let ideal = (particles.len() * below_ranks + ranks.len() / 2) / ranks.len();
        let (axis, count, at) = longest_first(&region)
            .into_iter()
            .find_map(|axis| self.cut(particles, axis, ideal, &allowed).map(|(count, at)| (axis, count, at)))
            .ok_or_else(|| {
                format!(
                    "{} particles of the box {:?}..{:?} coincide too much to give each of {} ranks one",
                    particles.len(),
                    region.lo.as_slice(),
                    region.hi.as_slice(),
                    ranks.len()
                )
            })?;
        // `cut` left `particles` sorted along `axis`: the first `count` are below the cut.
        let (below_particles, above_particles) = particles.split_at_mut(count);
        let (mut below_region, mut above_region) = (region.clone(), region);
        below_region.hi[axis] = at;
        above_region.lo[axis] = at;
        let middle = ranks.start + below_ranks;
        let below = self.split(below_region, below_particles, ranks.start..middle)?;
        let above = self.split(above_region, above_particles, middle..ranks.end)?;
        self.nodes[node] = Node::Cut { axis, at, below, above };
        Ok(node)
    }

    /// Where to cut `particles` along `axis`: the count below the cut nearest to `ideal` in
    /// `allowed` that falls between two distinct coordinates, and the cut halfway between
    /// them; `None` when there is none. Sorts `particles` along `axis` (ties by index, so the
    /// order is the same for every listing of the same positions).
    fn cut(
        &self,
        particles: &mut [usize],
        axis: usize,
        ideal: usize,
        allowed: &std::ops::RangeInclusive<usize>,
    ) -> Option<(usize, f64)> {
        let x = |i: usize| self.positions[i][axis];
        particles.sort_unstable_by(|&a, &b| x(a).total_cmp(&x(b)).then(a.cmp(&b)));
        let gap = |count: usize| allowed.contains(&count) && x(particles[count - 1]) < x(particles[count]);
        let count = (0..=particles.len()).find_map(|offset| {
            [ideal.checked_sub(offset), ideal.checked_add(offset)].into_iter().flatten().find(|&c| gap(c))
        })?;
        let (a, b) = (x(particles[count - 1]), x(particles[count]));
        // Halfway, but strictly above `a` when a and b are neighbouring floating-point numbers.
        let half = a + 0.5 * (b - a);
        Some((count, if half > a { half } else { b }))
    }
}

/// The axes of `region` from the longest to the shortest (the lower axis first on ties).
fn longest_first<const D: usize>(region: &Region<D>) -> Vec<usize> {
    let mut axes: Vec<usize> = (0..D).collect();
    axes.sort_by(|&a, &b| {
        let (la, lb) = (region.hi[a] - region.lo[a], region.hi[b] - region.lo[b]);
        lb.total_cmp(&la).then(a.cmp(&b))
    });
    axes
}
