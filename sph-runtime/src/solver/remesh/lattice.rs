//! The lattice a set is remeshed onto: the periodic box's, or, in a box with plane walls, the
//! cells of the box with two rows of ghost nodes beyond each wall, folded back onto their
//! mirror images inside (the method of images at a wall): what M4′ spreads beyond a wall
//! returns to the node it mirrors, so the mass and the momentum are kept to round-off, and
//! the first row of nodes gets its whole share (M4′'s negative lobe lands on a ghost and is
//! folded back, not dropped as at a free edge). The nodes sit at the cells' centres, Δ/2 from
//! the walls, where the cases put their fluid lattices; a particle found beyond a wall is
//! mirrored back inside first.
//!
//! Bodies inside the box (a cylinder) are not plane walls: a node is *covered* where the
//! solid particles' M4′ count Σ_s W_gs exceeds the fluid's Σ_p W_gp (deep in a body 1 against
//! 0; at its surface the two meet), or where a body reaches a node too light to be kept (M4′'s
//! negative lobe at the fluid's edge), and what the fluid spread onto a covered node is moved
//! whole to the fluid node within two cells with the largest fluid count (the first in index
//! order on a tie): mass and momentum are kept, no particle is put inside a body, and the
//! error is that of a one-sided transfer at the body's surface, O(Δ).
//!
//! Every property's image is itself (an even extension). For the velocity at a no-slip wall
//! the odd image u′ = 2u_w − u (the wall's condition; a linear profile continued linearly)
//! was weighed against it: on a 1D column of 16 cells with particles jittered by up to
//! ±0.1, ±0.25, ±0.4 Δ, the rms error of the two nodes next to each wall, in units of
//! Δ |∂u/∂y|, was 0.083, 0.205, 0.318 with the odd image and 0.068, 0.168, 0.263 with the
//! even one (a linear profile; a parabola gave the same order), because the mass-weighted
//! ratio Σ m q W / Σ m W is off by the point set's first moment near the wall whichever
//! image is taken. The even image is also the one that exerts no force: remeshing moves no
//! momentum into the wall, the scheme's wall terms do.

use crate::analysis::Grid;
use crate::analysis::mesh::Deposit;
use crate::error::Result;
use crate::nnps::Domain;
use crate::types::Vector;

/// Rows of ghost nodes beyond each wall: M4′ reaches 2Δ.
const GHOSTS: usize = 2;

/// A box whose faces across the domain's bounded axes are plane walls: what a case that fills
/// such a box with fluid gives the remeshing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalledBox<const D: usize> {
    /// The corner of the box with the smallest coordinates (along a periodic axis: ignored,
    /// the lattice spans the period).
    pub lo: Vector<D>,
    /// The opposite corner.
    pub hi: Vector<D>,
}

/// The nodes a set is remeshed onto, and the images at its walls.
pub struct Lattice<const D: usize> {
    /// The grid deposited on: periodic, and along a walled axis the box's cells and
    /// [`GHOSTS`] nodes beyond each wall (which the deposit never wraps: no particle is more
    /// than 2Δ from a node inside).
    grid: Grid<D>,
    /// The walls, if any.
    walls: Option<WalledBox<D>>,
    /// The cells of the box along each axis.
    cells: [usize; D],
    /// Which axes have walls.
    walled: [bool; D],
}

impl<const D: usize> Lattice<D> {
    /// The lattice of a box periodic along every axis, on `grid`.
    pub fn periodic(grid: Grid<D>) -> Self {
        Lattice { cells: grid.shape(), grid, walls: None, walled: [false; D] }
    }

    /// The lattice of spacing about `dx` of `walls` in `domain`: periodic along the domain's
    /// periodic axes, walled along the others. `Err` says why there is none.
    pub fn walled(domain: &Domain<D>, walls: WalledBox<D>, dx: f64) -> std::result::Result<Self, String> {
        let periodic = domain.periodic_axes();
        let (mut cells, mut lo, mut hi) = ([0; D], *domain.lo(), *domain.hi());
        for a in 0..D {
            let (from, to) = if periodic[a] { (domain.lo()[a], domain.hi()[a]) } else { (walls.lo[a], walls.hi[a]) };
            let count = (to - from) / dx;
            cells[a] = count.round() as usize;
            if (count - count.round()).abs() > 1e-6 * count.max(1.0) {
                return Err(format!(
                    "along axis {a} the box [{from}, {to}] is {count} particle spacings, not a whole number of cells"
                ));
            }
            let least = if periodic[a] { 4 } else { 2 };
            if cells[a] < least {
                return Err(format!("the box is {count} particle spacings along axis {a}; the lattice needs {least}"));
            }
            if !periodic[a] {
                if walls.lo[a] < domain.lo()[a] || walls.hi[a] > domain.hi()[a] {
                    return Err(format!("along axis {a} the walled box [{from}, {to}] is not inside the domain"));
                }
                let spacing = (to - from) / cells[a] as f64;
                lo[a] = from - (GHOSTS as f64 - 0.5) * spacing;
                hi[a] = lo[a] + (cells[a] + 2 * GHOSTS) as f64 * spacing;
            }
        }
        let n: [usize; D] = std::array::from_fn(|a| cells[a] + if periodic[a] { 0 } else { 2 * GHOSTS });
        let grid = Grid::new(n, lo, hi, true).map_err(|e| e.to_string())?;
        Ok(Lattice { grid, walls: Some(walls), cells, walled: std::array::from_fn(|a| !periodic[a]) })
    }

    /// The grid the particles are deposited on.
    pub fn grid(&self) -> &Grid<D> {
        &self.grid
    }

    /// `positions`, each beyond a wall mirrored back inside it.
    pub fn inside(&self, positions: &[Vector<D>]) -> Vec<Vector<D>> {
        let Some(walls) = &self.walls else { return positions.to_vec() };
        positions
            .iter()
            .map(|x| {
                let mut x = *x;
                for a in (0..D).filter(|&a| self.walled[a]) {
                    if x[a] < walls.lo[a] {
                        x[a] = (2.0 * walls.lo[a] - x[a]).min(walls.hi[a]);
                    } else if x[a] > walls.hi[a] {
                        x[a] = (2.0 * walls.hi[a] - x[a]).max(walls.lo[a]);
                    }
                }
                x
            })
            .collect()
    }

    /// Whether node `node` (a linear index of [`grid`](Self::grid)) is inside the box.
    pub fn is_inside(&self, node: usize) -> bool {
        let index = self.grid.multi(node);
        (0..D).all(|a| !self.walled[a] || (GHOSTS..GHOSTS + self.cells[a]).contains(&index[a]))
    }

    /// The nodes covered by bodies whose particles are at `solids` (module doc), given the
    /// fluid's folded count `fluid` (Σ_p W_gp per node) and the nodes' masses `mass`, each
    /// with the node that takes what the fluid spread onto it (`None`: no fluid node within
    /// two cells). A node the body reaches whose mass is at most `least` counts as covered
    /// too: it would be dropped, and M4′'s negative lobe at the fluid's edge with it.
    pub fn covered(
        &self,
        solids: &[Vector<D>],
        fluid: &[f64],
        mass: &[f64],
        least: f64,
    ) -> Result<Vec<(usize, Option<usize>)>> {
        let inside: Vec<Vector<D>> = match &self.walls {
            // Walls beyond the box are the fold's; only what is inside can cover a node.
            Some(walls) => solids
                .iter()
                .filter(|x| (0..D).all(|a| !self.walled[a] || (walls.lo[a]..=walls.hi[a]).contains(&x[a])))
                .copied()
                .collect(),
            None => solids.to_vec(),
        };
        if inside.is_empty() {
            return Ok(Vec::new());
        }
        let solid = Deposit::new(&self.grid, &inside)?.of(&vec![1.0; inside.len()], 0.0)?;
        let is_covered = |g: usize| self.is_inside(g) && solid[g] > 0.0 && (solid[g] > fluid[g] || mass[g] <= least);
        let mut covered = Vec::new();
        for g in (0..self.grid.len()).filter(|&g| is_covered(g)) {
            let mut best: Option<(f64, usize)> = None;
            for offset in 0..5usize.pow(D as u32) {
                // The offsets in {−2, …, 2}^D, in a fixed order.
                let steps: [i64; D] = std::array::from_fn(|a| (offset / 5usize.pow(a as u32) % 5) as i64 - 2);
                let Some(target) = self.offset(g, steps) else { continue };
                if is_covered(target) {
                    continue;
                }
                let better = match best {
                    None => true,
                    Some((count, at)) => fluid[target] > count || (fluid[target] == count && target < at),
                };
                if better {
                    best = Some((fluid[target], target));
                }
            }
            covered.push((g, best.map(|(_, target)| target)));
        }
        Ok(covered)
    }

    /// The node `steps` away from `node` (linear indices), wrapped along the periodic axes;
    /// `None` if it is beyond a wall.
    pub fn offset(&self, node: usize, steps: [i64; D]) -> Option<usize> {
        let n = self.grid.shape();
        let mut index = self.grid.multi(node);
        for a in 0..D {
            let k = index[a] as i64 + steps[a];
            index[a] = if self.walled[a] {
                if !(0..n[a] as i64).contains(&k) {
                    return None;
                }
                k as usize
            } else {
                k.rem_euclid(n[a] as i64) as usize
            };
        }
        let target = self.grid.linear(index);
        self.is_inside(target).then_some(target)
    }

    /// Moves what is on each covered node to its taker (see [`covered`](Self::covered)) and
    /// empties it.
    pub fn uncover<T: Copy + std::ops::AddAssign>(
        &self,
        values: &mut [T],
        covered: &[(usize, Option<usize>)],
        zero: T,
    ) {
        for &(node, taker) in covered {
            if let Some(taker) = taker {
                let moved = values[node];
                values[taker] += moved;
            }
            values[node] = zero;
        }
    }

    /// Folds the ghost nodes onto their mirror images inside the box, across every wall in
    /// turn (a corner's across both), and empties them.
    pub fn fold<T: Copy + std::ops::AddAssign>(&self, values: &mut [T], zero: T) {
        for axis in (0..D).filter(|&a| self.walled[a]) {
            let n = self.cells[axis];
            for node in 0..self.grid.len() {
                let mut index = self.grid.multi(node);
                let j = index[axis];
                // Node j is (j − GHOSTS + ½)Δ from the wall at lo, its mirror as far inside.
                index[axis] = if j < GHOSTS {
                    2 * GHOSTS - 1 - j
                } else if j >= GHOSTS + n {
                    2 * (GHOSTS + n) - 1 - j
                } else {
                    continue;
                };
                let (target, ghost) = (self.grid.linear(index), values[node]);
                values[target] += ghost;
                values[node] = zero;
            }
        }
    }
}
