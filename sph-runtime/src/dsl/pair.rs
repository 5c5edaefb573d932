//! The quantities of one particle pair that equations can ask for by name.

use crate::lanes::{LaneVector, Lanes};
use crate::types::Vector;

/// The pair quantities of a (destination i, source j) pair. The runtime fills only the ones
/// the group's equations ask for (the others stay zero); an equation that declares
/// `&mut wij` or `&mut dwij` rewrites them for the equations after it in the group.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pair<const D: usize> {
    /// x_i - x_j, the periodic minimum image.
    pub xij: Vector<D>,
    /// v_i - v_j.
    pub vij: Vector<D>,
    /// |x_ij|.
    pub rij: f64,
    /// |x_ij|².
    pub r2ij: f64,
    /// (h_i + h_j)/2, the smoothing length the kernel is evaluated with.
    pub hij: f64,
    /// (ρ_i + ρ_j)/2.
    pub rhoij: f64,
    /// W(r_ij, h_ij).
    pub wij: f64,
    /// ∇_i W(r_ij, h_ij).
    pub dwij: Vector<D>,
}

impl<const D: usize> Default for Pair<D> {
    fn default() -> Self {
        Pair {
            xij: Vector::zeros(),
            vij: Vector::zeros(),
            rij: 0.0,
            r2ij: 0.0,
            hij: 0.0,
            rhoij: 0.0,
            wij: 0.0,
            dwij: Vector::zeros(),
        }
    }
}

/// The pair quantities of [`LANES`](crate::lanes::LANES) neighbours of one destination, lane
/// by lane: what a lane body reads (it rewrites none).
#[derive(Debug, Clone, Copy)]
pub struct LanePair<const D: usize> {
    /// x_i - x_j, the periodic minimum image.
    pub xij: LaneVector<D>,
    /// v_i - v_j.
    pub vij: LaneVector<D>,
    /// |x_ij|.
    pub rij: Lanes,
    /// |x_ij|².
    pub r2ij: Lanes,
    /// (h_i + h_j)/2.
    pub hij: Lanes,
    /// (ρ_i + ρ_j)/2.
    pub rhoij: Lanes,
    /// W(r_ij, h_ij).
    pub wij: Lanes,
    /// ∇_i W(r_ij, h_ij).
    pub dwij: LaneVector<D>,
}

impl<const D: usize> Default for LanePair<D> {
    #[inline(always)]
    fn default() -> Self {
        let zero = Lanes::splat(0.0);
        LanePair {
            xij: LaneVector::zeros(),
            vij: LaneVector::zeros(),
            rij: zero,
            r2ij: zero,
            hij: zero,
            rhoij: zero,
            wij: zero,
            dwij: LaneVector::zeros(),
        }
    }
}
