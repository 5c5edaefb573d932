//! Tests of the neighbour search against brute force, of its ordering guarantees and of its
//! error messages. The helpers here build seeded random particle sets and the O(N²) reference.

mod brute_force;
mod edges;
mod errors;
mod order;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use super::{Domain, NeighbourList, NeighbourSearch};
use crate::particles::{ParticleSet, Particles};
use crate::types::Vector;

/// A seeded generator.
pub(super) fn rng(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

/// A box from its corners.
pub(super) fn domain<const D: usize>(lo: [f64; D], hi: [f64; D], periodic: [bool; D]) -> Domain<D> {
    Domain::new(Vector::from(lo), Vector::from(hi), periodic).unwrap()
}

/// A set of `n` particles uniformly at random in `[lo, hi)` (per axis), with h uniform in
/// `h` except the last particle's, which is `h.1` (so the largest h is known), and a scalar
/// `id` holding each particle's original index.
pub(super) fn random_set<const D: usize>(
    name: &str,
    n: usize,
    lo: [f64; D],
    hi: [f64; D],
    h: (f64, f64),
    rng: &mut Pcg64,
) -> ParticleSet<D> {
    let x = (0..n).map(|_| Vector::from_fn(|a, _| rng.random_range(lo[a]..hi[a]))).collect();
    let h = (0..n).map(|i| if i + 1 == n || h.0 == h.1 { h.1 } else { rng.random_range(h.0..h.1) }).collect();
    set_from(name, x, h)
}

/// A set with the given positions and smoothing lengths, and an `id` property.
pub(super) fn set_from<const D: usize>(name: &str, x: Vec<Vector<D>>, h: Vec<f64>) -> ParticleSet<D> {
    let mut set = ParticleSet::new(name, x.len());
    let id = (0..x.len()).map(|i| i as f64).collect();
    set.set_vector("x", x).unwrap();
    set.set_scalar("h", h).unwrap();
    set.set_scalar("id", id).unwrap();
    set
}

/// Particles made of the given sets.
pub(super) fn particles<const D: usize>(sets: Vec<ParticleSet<D>>) -> Particles<D> {
    let mut p = Particles::new();
    for s in sets {
        p.add(s).unwrap();
    }
    p
}

/// The reference: for every destination, the ascending indices of all sources with
/// |min_image(x_i - x_j)| < radius_scale · max(h_i, h_j), by testing every pair.
pub(super) fn brute_force<const D: usize>(
    domain: &Domain<D>,
    radius_scale: f64,
    dst: &ParticleSet<D>,
    src: &ParticleSet<D>,
) -> Vec<Vec<u32>> {
    brute_force_with_skin(domain, radius_scale, 0.0, dst, src)
}

/// [`brute_force`] with the rule |x_ij| < radius_scale · max(h_i, h_j) + `skin`.
pub(super) fn brute_force_with_skin<const D: usize>(
    domain: &Domain<D>,
    radius_scale: f64,
    skin: f64,
    dst: &ParticleSet<D>,
    src: &ParticleSet<D>,
) -> Vec<Vec<u32>> {
    let (xd, hd) = (dst.vector("x").unwrap(), dst.scalar("h").unwrap());
    let (xs, hs) = (src.vector("x").unwrap(), src.scalar("h").unwrap());
    (0..xd.len())
        .map(|i| {
            (0..xs.len())
                .filter(|&j| {
                    let r2 = domain.min_image(xd[i] - xs[j]).norm_squared();
                    let s = radius_scale * hd[i].max(hs[j]) + skin;
                    r2 < s * s
                })
                .map(|j| j as u32)
                .collect()
        })
        .collect()
}

/// Asserts that `list` has exactly the pairs of the brute force, each once, and that every
/// row is in ascending (cell, index) order.
pub(super) fn assert_matches_brute_force<const D: usize>(
    search: &NeighbourSearch<D>,
    p: &Particles<D>,
    dst: usize,
    src: usize,
    list: &NeighbourList,
) {
    let sets = p.sets();
    let expected = brute_force_with_skin(search.domain(), search.radius_scale(), search.skin(), &sets[dst], &sets[src]);
    assert_eq!(list.len(), expected.len());
    let cells = search.cells_of(src).unwrap();
    let mut pairs = 0;
    for (i, want) in expected.iter().enumerate() {
        let row = list.neighbours(i);
        let mut got = row.to_vec();
        got.sort_unstable();
        assert_eq!(&got, want, "destination {i} of set `{}`, sources in set `{}`", sets[dst].name(), sets[src].name());
        let key = |j: u32| (cells[j as usize], j);
        assert!(row.windows(2).all(|w| key(w[0]) < key(w[1])), "row {i} not in (cell, index) order: {row:?}");
        pairs += want.len();
    }
    assert_eq!(list.pairs(), pairs);
}

/// Checks every (destination, source) pair of sets against brute force.
pub(super) fn check_all_pairs<const D: usize>(search: &NeighbourSearch<D>, p: &Particles<D>) {
    for dst in 0..p.sets().len() {
        for src in 0..p.sets().len() {
            let list = search.neighbour_list(p, dst, src);
            assert_matches_brute_force(search, p, dst, src, &list);
        }
    }
}

/// The neighbours of a point by brute force, ascending, with their separations.
pub(super) fn brute_force_point<const D: usize>(
    domain: &Domain<D>,
    radius_scale: f64,
    src: &ParticleSet<D>,
    x: Vector<D>,
    h: f64,
) -> Vec<(usize, Vector<D>, f64)> {
    let (xs, hs) = (src.vector("x").unwrap(), src.scalar("h").unwrap());
    (0..xs.len())
        .filter_map(|j| {
            let d = domain.min_image(x - xs[j]);
            let r2 = d.norm_squared();
            let s = radius_scale * h.max(hs[j]);
            (r2 < s * s).then(|| (j, d, r2.sqrt()))
        })
        .collect()
}

/// Checks the point query against brute force at `points`, with query lengths `hs`.
pub(super) fn check_points<const D: usize>(
    search: &NeighbourSearch<D>,
    p: &Particles<D>,
    src: usize,
    points: &[Vector<D>],
    hs: &[f64],
) {
    for (x, &h) in points.iter().zip(hs) {
        let mut got = Vec::new();
        search.for_each_neighbour_of_point(p, src, *x, h, |j, d, r| got.push((j, d, r)));
        let cells = search.cells_of(src).unwrap();
        let key = |j: usize| (cells[j], j);
        assert!(got.windows(2).all(|w| key(w[0].0) < key(w[1].0)));
        got.sort_by_key(|g| g.0);
        let want = brute_force_point(search.domain(), search.radius_scale(), &p.sets()[src], *x, h);
        assert_eq!(got, want, "point {x:?}, h = {h}");
    }
}

/// Random points in a box enlarged by `margin` on every side.
pub(super) fn random_points<const D: usize>(
    n: usize,
    lo: [f64; D],
    hi: [f64; D],
    margin: f64,
    rng: &mut Pcg64,
) -> Vec<Vector<D>> {
    (0..n).map(|_| Vector::from_fn(|a, _| rng.random_range(lo[a] - margin..hi[a] + margin))).collect()
}
