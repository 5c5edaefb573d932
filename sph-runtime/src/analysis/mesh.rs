//! Particle–mesh transfer with Monaghan's M4′ kernel ([`m4_prime`]) on a periodic grid: what
//! a particle method that solves part of its flow on a mesh needs (a vorticity correction's
//! stream function, remeshing).
//!
//! - [`deposit`]: each node receives Σ_p Q_p Π_a M4′((x_g − x_p)_a/Δ_a) of the particles'
//!   extensive amounts Q_p (mass, momentum, circulation). M4′ is a partition of unity for any
//!   offset, so the nodes' total is the particles' to round-off, and its first and second
//!   moments vanish: the transfer is third-order.
//! - [`sample`]: each particle takes Σ_g f_g Π_a M4′((x_p − x_g)_a/Δ_a) of a nodal field,
//!   which reproduces polynomials up to degree 2 exactly.
//!
//! Both are parallel over their outputs, each summing in a fixed order (the deposit gathers
//! the particles of the 4^D cells around its node, in index order), so the result is the
//! same on any number of threads.

use std::ops::{AddAssign, Mul};

use rayon::prelude::*;

use super::grid::{Grid, bad};
use super::interpolate::m4_prime;
use crate::error::Result;
use crate::nnps::Domain;
use crate::types::Vector;

/// The periodic lattice of `domain` in cells of about `dx` (the particle spacing): what a
/// particle–mesh stage transfers onto. `Err` says why there is none: the domain is not
/// periodic along every axis, or is less than 4 cells wide along one.
pub fn periodic_lattice<const D: usize>(domain: &Domain<D>, dx: f64) -> std::result::Result<Grid<D>, String> {
    if !domain.periodic_axes().iter().all(|&p| p) {
        return Err(format!("the domain is {}, not periodic along every axis", domain.describe()));
    }
    let length = domain.length();
    let mut n = [0; D];
    for a in 0..D {
        n[a] = (length[a] / dx).round() as usize;
        if n[a] < 4 {
            return Err(format!(
                "the box is {} particle spacings along axis {a}; the lattice needs at least 4",
                length[a] / dx
            ));
        }
    }
    Grid::new(n, *domain.lo(), *domain.hi(), true).map_err(|e| e.to_string())
}

/// A value the transfer can carry: a scalar, a vector or a tensor.
pub trait Amount: Copy + Send + Sync + AddAssign + Mul<f64, Output = Self> {}

impl<T: Copy + Send + Sync + AddAssign + Mul<f64, Output = T>> Amount for T {}

/// The periodic grid's cell that holds `x` (wrapped into the box) and `x`'s offset from the
/// cell's node, in grid units, each component in [0, 1).
fn cell<const D: usize>(grid: &Grid<D>, x: &Vector<D>) -> ([usize; D], [f64; D]) {
    let (lo, spacing, n) = (grid.lo(), grid.spacing(), grid.shape());
    let mut index = [0; D];
    let mut offset = [0.0; D];
    for a in 0..D {
        let u = (x[a] - lo[a]) / spacing[a];
        let floor = u.floor();
        // rem_euclid of an in-range float index: exact.
        index[a] = (floor as i64).rem_euclid(n[a] as i64) as usize;
        offset[a] = (u - floor).clamp(0.0, 1.0 - f64::EPSILON);
    }
    (index, offset)
}

/// Every multi-index offset in {first, …, first + 3}^D, in a fixed order.
fn stencil<const D: usize>(first: i64) -> Vec<[i64; D]> {
    let mut all = vec![[0i64; D]];
    for a in 0..D {
        all = all
            .into_iter()
            .flat_map(|o| {
                (first..first + 4).map(move |k| {
                    let mut o = o;
                    o[a] = k;
                    o
                })
            })
            .collect();
    }
    all
}

fn wrapped<const D: usize>(n: [usize; D], index: [usize; D], offset: &[i64; D]) -> [usize; D] {
    let mut out = [0; D];
    for a in 0..D {
        out[a] = (index[a] as i64 + offset[a]).rem_euclid(n[a] as i64) as usize;
    }
    out
}

/// The grid must be periodic with at least 4 nodes per axis, so that the kernel's 4^D
/// stencil never meets a node twice.
fn check<const D: usize>(grid: &Grid<D>, particles: usize, values: usize, what: &str) -> Result<()> {
    if !grid.is_periodic() {
        return Err(bad(what, "the M4′ transfer needs a periodic grid".into()));
    }
    if let Some(a) = (0..D).find(|&a| grid.shape()[a] < 4) {
        return Err(bad(what, format!("axis {a} has {} nodes; the M4′ stencil needs at least 4", grid.shape()[a])));
    }
    if particles != values {
        return Err(bad(what, format!("{particles} positions and {values} values")));
    }
    Ok(())
}

/// The amounts `amounts` of the particles at `positions`, spread onto the nodes of the
/// periodic `grid` with M4′ (module doc); `zero` is the empty amount. Nodes in the grid's
/// storage order (x fastest).
pub fn deposit<const D: usize, T: Amount>(
    grid: &Grid<D>,
    positions: &[Vector<D>],
    amounts: &[T],
    zero: T,
) -> Result<Vec<T>> {
    Deposit::new(grid, positions)?.of(amounts, zero)
}

/// The particles at `positions` binned by the cells of a periodic grid, once, for the
/// deposit of several amounts of the same particles ([`deposit`] is one of them).
pub struct Deposit<'a, const D: usize> {
    grid: &'a Grid<D>,
    /// Each particle's cell and its offset in it.
    cells: Vec<([usize; D], [f64; D])>,
    /// The particles of cell c are `order[start[c]..start[c + 1]]`, in index order.
    start: Vec<usize>,
    order: Vec<usize>,
}

impl<'a, const D: usize> Deposit<'a, D> {
    /// Bins `positions` on `grid` (periodic, at least 4 nodes per axis).
    pub fn new(grid: &'a Grid<D>, positions: &[Vector<D>]) -> Result<Self> {
        check(grid, positions.len(), positions.len(), "M4′ deposit")?;
        // A counting sort, stable: each cell's particles in index order.
        let cells: Vec<([usize; D], [f64; D])> = positions.par_iter().map(|x| cell(grid, x)).collect();
        let mut start = vec![0usize; grid.len() + 1];
        for (index, _) in &cells {
            start[grid.linear(*index) + 1] += 1;
        }
        for c in 0..grid.len() {
            start[c + 1] += start[c];
        }
        let mut next = start.clone();
        let mut order = vec![0usize; positions.len()];
        for (p, (index, _)) in cells.iter().enumerate() {
            let c = grid.linear(*index);
            order[next[c]] = p;
            next[c] += 1;
        }
        Ok(Deposit { grid, cells, start, order })
    }

    /// The amounts `amounts` of the binned particles spread onto the nodes (module doc);
    /// `zero` is the empty amount.
    pub fn of<T: Amount>(&self, amounts: &[T], zero: T) -> Result<Vec<T>> {
        let (grid, cells, start, order) = (self.grid, &self.cells, &self.start, &self.order);
        check(grid, cells.len(), amounts.len(), "M4′ deposit")?;
        // A particle in cell g + o (o ∈ {−2, …, 1}) at offset f is (o + f) Δ from node g.
        let stencil = stencil::<D>(-2);
        let n = grid.shape();
        Ok((0..grid.len())
            .into_par_iter()
            .map(|node| {
                let g = grid.multi(node);
                let mut sum = zero;
                for o in &stencil {
                    let c = grid.linear(wrapped(n, g, o));
                    for &p in &order[start[c]..start[c + 1]] {
                        let f = &cells[p].1;
                        let mut w = 1.0;
                        for a in 0..D {
                            w *= m4_prime(o[a] as f64 + f[a]);
                        }
                        if w != 0.0 {
                            sum += amounts[p] * w;
                        }
                    }
                }
                sum
            })
            .collect())
    }
}

/// The nodal field `field` of the periodic `grid` (storage order, x fastest) at `positions`,
/// with M4′ (module doc); `zero` is the empty value.
pub fn sample<const D: usize, T: Amount>(
    grid: &Grid<D>,
    field: &[T],
    positions: &[Vector<D>],
    zero: T,
) -> Result<Vec<T>> {
    check(grid, grid.len(), field.len(), "M4′ sample")?;
    // Node c + o (o ∈ {−1, …, 2}) is (f − o) Δ from a particle at offset f in cell c.
    let stencil = stencil::<D>(-1);
    let n = grid.shape();
    Ok(positions
        .par_iter()
        .map(|x| {
            let (c, f) = cell(grid, x);
            let mut sum = zero;
            for o in &stencil {
                let mut w = 1.0;
                for a in 0..D {
                    w *= m4_prime(f[a] - o[a] as f64);
                }
                if w != 0.0 {
                    sum += field[grid.linear(wrapped(n, c, o))] * w;
                }
            }
            sum
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::synthetic::jittered_lattice;
    use std::f64::consts::PI;

    fn scattered(n: usize, seed: u64) -> Vec<Vector<2>> {
        // Particles anywhere in (and a few beyond) the box [0, 1)².
        let mut state = seed;
        let mut next = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n).map(|_| Vector::<2>::new(1.2 * next() - 0.1, 1.2 * next() - 0.1)).collect()
    }

    #[test]
    fn a_deposit_keeps_the_total_and_the_first_moment() {
        // Σ_g Q_g = Σ_p Q_p, and Σ_g Q_g x_g = Σ_p Q_p x_p for particles away from the seam.
        let grid = Grid::<2>::cube(16, 0.0, 1.0, true).unwrap();
        let x: Vec<Vector<2>> = scattered(500, 7).into_iter().map(|p| p * 0.5 + Vector::repeat(0.25)).collect();
        let q: Vec<f64> = (0..x.len()).map(|k| 1.0 + (k % 7) as f64).collect();
        let nodes = deposit(&grid, &x, &q, 0.0).unwrap();
        let total: f64 = q.iter().sum();
        assert!((nodes.iter().sum::<f64>() - total).abs() < 1e-12 * total);
        let moment: Vector<2> = x.iter().zip(&q).map(|(p, q)| p * *q).sum();
        let on_grid: Vector<2> = nodes.iter().enumerate().map(|(g, q)| grid.point_linear(g) * *q).sum();
        assert!((moment - on_grid).norm() < 1e-12 * total);
    }

    #[test]
    fn sampling_reproduces_quadratics_and_converges_at_third_order() {
        // A quadratic (in the interior, away from the period's seam) is exact; a smooth
        // periodic field converges at order ≥ 3.
        let x = scattered(400, 3);
        let quadratic = |p: &Vector<2>| 0.3 + p.x - 2.0 * p.y + p.x * p.y - 0.7 * p.y * p.y;
        let grid = Grid::<2>::cube(64, -1.0, 3.0, true).unwrap();
        let field: Vec<f64> = grid.points().iter().map(quadratic).collect();
        for (p, value) in x.iter().zip(sample(&grid, &field, &x, 0.0).unwrap()) {
            assert!((value - quadratic(p)).abs() < 1e-12, "at {p}: {value}");
        }
        let wave = |p: &Vector<2>| (2.0 * PI * p.x).sin() * (2.0 * PI * p.y).cos();
        let error = |n: usize| {
            let grid = Grid::<2>::cube(n, 0.0, 1.0, true).unwrap();
            let field: Vec<f64> = grid.points().iter().map(wave).collect();
            let values = sample(&grid, &field, &x, 0.0).unwrap();
            x.iter().zip(values).map(|(p, v)| (v - wave(p)).abs()).fold(0.0, f64::max)
        };
        let (coarse, fine) = (error(16), error(32));
        assert!(coarse / fine > 7.0, "errors {coarse:e} and {fine:e}: order {:.2}", (coarse / fine).log2());
    }

    #[test]
    fn a_lattice_deposit_of_a_constant_density_is_that_density() {
        // One particle per node, jittered: the volume-weighted deposit of a constant is the
        // constant times the cell volume, at every node, to round-off only for no jitter.
        let grid = Grid::<2>::cube(12, 0.0, 1.0, true).unwrap();
        let x = jittered_lattice::<2>(12, Vector::zeros(), 1.0, 0.0, 1).unwrap();
        let cell = grid.cell_volume();
        let nodes = deposit(&grid, &x, &vec![2.5 * cell; x.len()], 0.0).unwrap();
        for q in nodes {
            assert!((q / cell - 2.5).abs() < 1e-12, "{}", q / cell);
        }
    }

    #[test]
    fn bad_grids_and_lengths_are_errors() {
        let x = vec![Vector::<2>::zeros(); 3];
        let bounded = Grid::<2>::cube(8, 0.0, 1.0, false).unwrap();
        assert!(deposit(&bounded, &x, &[1.0; 3], 0.0).unwrap_err().to_string().contains("periodic"));
        let small = Grid::<2>::cube(3, 0.0, 1.0, true).unwrap();
        assert!(deposit(&small, &x, &[1.0; 3], 0.0).unwrap_err().to_string().contains("at least 4"));
        let grid = Grid::<2>::cube(8, 0.0, 1.0, true).unwrap();
        assert!(deposit(&grid, &x, &[1.0; 2], 0.0).is_err());
        assert!(sample(&grid, &[1.0; 3], &x, 0.0).is_err());
    }
}
