//! Factors of a particle pair that several equations share, written once and generic over
//! [`Real`]: the same call serves a pair body and its lane twin (see [`lanes`](crate::lanes)),
//! and `#[equation]` knows these names, so a body that calls them still vectorises (a call to
//! any other function keeps the body scalar). In a fused group each is computed with the same
//! operations in every equation that uses it, so the compiler computes it once per pair: the
//! EDAC rates group needs 5 divisions per pair instead of 11.

use crate::lanes::{PairVector, Real};

/// (𝒱_i² + 𝒱_j²)/m_i with the volumes 𝒱 = 1/V from the number density `V`: the pair
/// volume factor of the transport-velocity formulation (Adami, Hu & Adams 2013,
/// doi:10.1016/j.jcp.2013.01.043, eq. 5; survey eq. 2.18).
/// (As a product with 1/m_i, which, like 1/𝒱_i², is the destination's and is computed once per
/// destination, not per pair.)
#[allow(non_snake_case)] // `V` is PySPH's name for the number density
#[inline(always)]
pub fn volume_factor<R: Real>(d_V: R, s_V: R, d_m: R) -> R {
    let one = R::constant(1.0);
    (one / (d_V * d_V) + one / (s_V * s_V)) * (one / d_m)
}

/// The harmonic mean 2ab/(a + b): the pairwise dynamic viscosity η_ij = ν · 2ρ_iρ_j/(ρ_i + ρ_j)
/// of Adami et al. (2013, eq. 8) for a uniform ν.
#[inline(always)]
pub fn harmonic_mean<R: Real>(a: R, b: R) -> R {
    R::constant(2.0) * a * b * inverse_sum(a, b)
}

/// The density-weighted mean (ρ_j a_i + ρ_i a_j)/(ρ_i + ρ_j) of a quantity a: the pair
/// pressure p̃_ij of the transport-velocity formulation (Adami et al. 2013, eq. 5).
#[inline(always)]
pub fn density_weighted_mean<R: Real>(d_rho: R, s_rho: R, a_i: R, a_j: R) -> R {
    (s_rho * a_i + d_rho * a_j) * inverse_sum(d_rho, s_rho)
}

/// 1/(a + b), shared by [`harmonic_mean`] and [`density_weighted_mean`] of the same densities:
/// one division per pair for both.
#[inline(always)]
fn inverse_sum<R: Real>(a: R, b: R) -> R {
    R::constant(1.0) / (a + b)
}

/// Morris' (x_ij · ∇_i W_ij)/(|x_ij|² + 0.01 h_ij²), the SPH second derivative's scalar
/// (Morris, Fox & Zhu 1997, doi:10.1006/jcph.1997.5776): (1/r) ∂W/∂r, kept finite for
/// coincident particles by 0.01 h².
#[inline(always)]
pub fn morris_factor<V: PairVector>(xij: &V, dwij: &V, r2ij: V::Real, hij: V::Real) -> V::Real {
    xij.dot(dwij) / (r2ij + V::Real::constant(0.01) * hij * hij)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vector;
    use crate::lanes::{LaneValue, Lanes};

    #[test]
    fn factors_by_hand() {
        assert_eq!(volume_factor(2.0, 4.0, 0.5), (0.25 + 0.0625) / 0.5);
        assert_eq!(harmonic_mean(1.0, 3.0), 1.5);
        assert_eq!(density_weighted_mean(1.0, 3.0, 2.0, 6.0), 3.0);
        let (xij, dwij) = (Vector::<2>::new(0.3, 0.4), Vector::<2>::new(-2.0, 1.0));
        assert!((morris_factor(&xij, &dwij, 0.25, 1.0) + 0.2 / 0.26).abs() < 1e-15);
    }

    #[test]
    fn every_lane_gives_the_scalar_bits() {
        let (a, b) = (Lanes::new([1.0, 2.5, 0.3, 7.0]), Lanes::new([3.0, 0.25, 1.1, 2.0]));
        let (xij, dwij) = (Vector::<2>::new(0.3, 0.4), Vector::<2>::new(-2.0, 1.0));
        let (lx, ldw) = (xij.splat(), (dwij * 2.0).splat());
        for k in 0..4 {
            let (x, y) = (a[k], b[k]);
            assert_eq!(volume_factor(a, b, a)[k], volume_factor(x, y, x));
            assert_eq!(harmonic_mean(a, b)[k], harmonic_mean(x, y));
            assert_eq!(density_weighted_mean(a, b, b, a)[k], density_weighted_mean(x, y, y, x));
            assert_eq!(morris_factor(&lx, &ldw, a, b)[k], morris_factor(&xij, &(dwij * 2.0), x, y));
        }
    }
}
