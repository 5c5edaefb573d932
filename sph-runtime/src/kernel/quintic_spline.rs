//! The quintic B-spline (M6) kernel of Morris.

use std::f64::consts::FRAC_1_PI;

use super::Kernel;
use super::norm::{radial, radial_derivative, radial_derivative_lanes, radial_lanes};
use crate::lanes::{Lanes, Real};

/// The support radius in units of h. The cut-off is tested on r against `RADIUS * h`, the
/// same product as [`Kernel::support`], not on q = r/h, so that W = 0 exactly at
/// r = support(h) whatever the rounding of r/h.
const RADIUS: f64 = 3.0;

/// Normalisation constants σ_D for D = 1, 2, 3 (see [`QuinticSpline`] for the 3D value).
const SIGMA: [f64; 3] = [1.0 / 120.0, 7.0 / 478.0 * FRAC_1_PI, 1.0 / 120.0 * FRAC_1_PI];

/// t⁴ and t⁵ by three multiplications.
#[inline(always)]
fn pow4_pow5<R: Real>(t: R) -> (R, R) {
    let t2 = t * t;
    let t4 = t2 * t2;
    (t4, t4 * t)
}

/// The shape (3 − q)⁵₊ − 6 (2 − q)⁵₊ + 15 (1 − q)⁵₊, for one lane or several.
///
/// Without branches on q (hard to predict over a neighbour list): beyond a knot the term is
/// (0)⁵ = 0, and adding or subtracting 0 changes no bit, so this is the piecewise sum exactly.
#[inline(always)]
fn shape<R: Real>(q: R) -> R {
    let mut w = pow4_pow5((R::constant(3.0) - q).positive_part()).1;
    w -= pow4_pow5((R::constant(2.0) - q).positive_part()).1 * 6.0;
    w += pow4_pow5((R::constant(1.0) - q).positive_part()).1 * 15.0;
    w
}

/// The slope of [`shape`] over −5: (3 − q)⁴₊ − 6 (2 − q)⁴₊ + 15 (1 − q)⁴₊, branch-free as it.
#[inline(always)]
fn slope<R: Real>(q: R) -> R {
    let mut dw = pow4_pow5((R::constant(3.0) - q).positive_part()).0;
    dw -= pow4_pow5((R::constant(2.0) - q).positive_part()).0 * 6.0;
    dw += pow4_pow5((R::constant(1.0) - q).positive_part()).0 * 15.0;
    dw * -5.0
}

/// The quintic B-spline (M6) kernel, support 3h.
///
/// With q = r/h and (x)₊ = max(x, 0):
///
/// ```text
/// W(r, h) = σ_D/hᴰ [ (3 - q)₊⁵ - 6 (2 - q)₊⁵ + 15 (1 - q)₊⁵ ]
/// ```
///
/// with σ_1 = 1/120, σ_2 = 7/(478π), σ_3 = 1/(120π), so that ∫ W dV = 1 in D dimensions.
/// The kernel is C⁴ and dW/dr vanishes at r = 0.
///
/// On the constants: the 3D value 3/(359π), often quoted in the literature, integrates to
/// 360/359 ≈ 1.0028 (and the 1D value is sometimes misprinted as 120 for 1/120). The exact
/// values follow from ∫₀^a q^{D-1} (a - q)⁵ dq = a^{D+5} (D-1)! 5!/(D+5)!:
/// 4π (3⁸ - 6·2⁸ + 15)/168 = 120π in 3D, 2π (3⁷ - 6·2⁷ + 15)/42 = 478π/7 in 2D and
/// 2 (3⁶ - 6·2⁶ + 15)/6 = 120 in 1D.
///
/// Reference: J. P. Morris, P. J. Fox & Y. Zhu (1997), *Modeling low Reynolds number
/// incompressible flows using SPH*, J. Comput. Phys. 136, 214-226,
/// doi:10.1006/jcph.1997.5776 (after J. P. Morris (1996), PhD thesis, Monash University).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct QuinticSpline;

impl<const D: usize> Kernel<D> for QuinticSpline {
    const NAME: &'static str = "quintic";

    #[inline(always)]
    fn radius_scale(&self) -> f64 {
        RADIUS
    }

    #[inline(always)]
    fn value(&self, r: f64, h: f64) -> f64 {
        Kernel::<D>::value_inv_h(self, r, h, 1.0 / h)
    }

    #[inline(always)]
    fn value_inv_h(&self, r: f64, h: f64, inv_h: f64) -> f64 {
        radial::<D>(SIGMA, RADIUS, r, h, inv_h, shape)
    }

    #[inline(always)]
    fn dwdr(&self, r: f64, h: f64) -> f64 {
        Kernel::<D>::dwdr_inv_h(self, r, h, 1.0 / h)
    }

    #[inline(always)]
    fn dwdr_inv_h(&self, r: f64, h: f64, inv_h: f64) -> f64 {
        radial_derivative::<D>(SIGMA, RADIUS, r, h, inv_h, slope)
    }

    #[inline(always)]
    fn value_lanes(&self, r: Lanes, h: Lanes, inv_h: Lanes) -> Lanes {
        radial_lanes::<D>(SIGMA, RADIUS, r, h, inv_h, shape)
    }

    #[inline(always)]
    fn dwdr_lanes(&self, r: Lanes, h: Lanes, inv_h: Lanes) -> Lanes {
        radial_derivative_lanes::<D>(SIGMA, RADIUS, r, h, inv_h, slope)
    }
}
