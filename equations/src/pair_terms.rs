//! Factors of a particle pair that several equations share, written once. In a fused group
//! each is computed with the same operations in every equation that uses it, so the compiler
//! computes it once per pair: the EDAC rates group needs 5 divisions per pair instead of 11.

use sph_runtime::Vector;

/// (𝒱_i² + 𝒱_j²)/m_i with the volumes 𝒱 = 1/V from the number density `V`: the pair
/// volume factor of the transport-velocity formulation (Adami, Hu & Adams 2013,
/// doi:10.1016/j.jcp.2013.01.043, eq. 5; survey eq. 2.18).
/// (As a product with 1/m_i, which, like 1/𝒱_i², is the destination's and is computed once per
/// destination, not per pair.)
#[allow(non_snake_case)] // `V` is PySPH's name for the number density
#[inline(always)]
pub fn volume_factor(d_V: f64, s_V: f64, d_m: f64) -> f64 {
    (1.0 / (d_V * d_V) + 1.0 / (s_V * s_V)) * (1.0 / d_m)
}

/// The harmonic mean 2ab/(a + b): the pairwise dynamic viscosity η_ij = ν · 2ρ_iρ_j/(ρ_i + ρ_j)
/// of Adami et al. (2013, eq. 8) for a uniform ν.
#[inline(always)]
pub fn harmonic_mean(a: f64, b: f64) -> f64 {
    2.0 * a * b * inverse_sum(a, b)
}

/// The density-weighted mean (ρ_j a_i + ρ_i a_j)/(ρ_i + ρ_j) of a quantity a: the pair
/// pressure p̃_ij of the transport-velocity formulation (Adami et al. 2013, eq. 5).
#[inline(always)]
pub fn density_weighted_mean(d_rho: f64, s_rho: f64, a_i: f64, a_j: f64) -> f64 {
    (s_rho * a_i + d_rho * a_j) * inverse_sum(d_rho, s_rho)
}

/// 1/(a + b), shared by [`harmonic_mean`] and [`density_weighted_mean`] of the same densities:
/// one division per pair for both.
#[inline(always)]
fn inverse_sum(a: f64, b: f64) -> f64 {
    1.0 / (a + b)
}

/// Morris' (x_ij · ∇_i W_ij)/(|x_ij|² + 0.01 h_ij²), the SPH second derivative's scalar
/// (Morris, Fox & Zhu 1997, doi:10.1006/jcph.1997.5776): (1/r) ∂W/∂r, kept finite for
/// coincident particles by 0.01 h².
#[inline(always)]
pub fn morris_factor<const D: usize>(xij: &Vector<D>, dwij: &Vector<D>, r2ij: f64, hij: f64) -> f64 {
    xij.dot(dwij) / (r2ij + 0.01 * hij * hij)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_by_hand() {
        assert_eq!(volume_factor(2.0, 4.0, 0.5), (0.25 + 0.0625) / 0.5);
        assert_eq!(harmonic_mean(1.0, 3.0), 1.5);
        assert_eq!(density_weighted_mean(1.0, 3.0, 2.0, 6.0), 3.0);
        let (xij, dwij) = (Vector::<2>::new(0.3, 0.4), Vector::<2>::new(-2.0, 1.0));
        assert!((morris_factor(&xij, &dwij, 0.25, 1.0) + 0.2 / 0.26).abs() < 1e-15);
    }
}
