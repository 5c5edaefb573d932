//! The dimension-dependent factor σ_D / h^D shared by every kernel.

use crate::lanes::Lanes;

/// σ_D / h^D, for the normalisation constants `sigma` = [σ_1, σ_2, σ_3] and `inv_h` = 1/h.
///
/// The kernels are defined for D = 1, 2 and 3 only: any other `D` is rejected when the
/// calling kernel is instantiated (a compile-time error, never a run-time panic). After
/// monomorphisation this is one constant times `inv_h` multiplied by itself D - 1 times.
#[inline(always)]
pub(crate) const fn sigma_over_h_pow<const D: usize>(sigma: [f64; 3], inv_h: f64) -> f64 {
    const { assert!(D >= 1 && D <= 3, "SPH kernels are defined for D = 1, 2 and 3 only") };
    let inv_h_pow = match D {
        1 => inv_h,
        2 => inv_h * inv_h,
        _ => inv_h * inv_h * inv_h,
    };
    sigma[D - 1] * inv_h_pow
}

/// σ_D/hᴰ · shape(q), q = r/h, for r < radius · h and 0 beyond: the frame every kernel
/// shares. The cut-off compares r with the same product `support()` uses, so a kernel is zero
/// at its support radius exactly. `inv_h` is `1.0 / h`, computed by the caller (once for
/// many pairs of the same h).
#[inline(always)]
pub(crate) fn radial<const D: usize>(
    sigma: [f64; 3],
    radius: f64,
    r: f64,
    h: f64,
    inv_h: f64,
    shape: impl FnOnce(f64) -> f64,
) -> f64 {
    let w = if r < radius * h { shape(r * inv_h) } else { 0.0 };
    sigma_over_h_pow::<D>(sigma, inv_h) * w
}

/// d/dr of [`radial`]: σ_D/h^{D+1} · slope(q), with `slope` = d shape/dq; `inv_h` = `1.0 / h`.
#[inline(always)]
pub(crate) fn radial_derivative<const D: usize>(
    sigma: [f64; 3],
    radius: f64,
    r: f64,
    h: f64,
    inv_h: f64,
    slope: impl FnOnce(f64) -> f64,
) -> f64 {
    let dw = if r < radius * h { slope(r * inv_h) } else { 0.0 };
    sigma_over_h_pow::<D>(sigma, inv_h) * inv_h * dw
}

/// [`radial`] in every lane, with the shape computed in all lanes and zero selected beyond
/// the support: lane by lane the bits of [`radial`].
#[inline(always)]
pub(crate) fn radial_lanes<const D: usize>(
    sigma: [f64; 3],
    radius: f64,
    r: Lanes,
    h: Lanes,
    inv_h: Lanes,
    shape: impl FnOnce(Lanes) -> Lanes,
) -> Lanes {
    let w = Lanes::select(r.lt(h * radius), shape(r * inv_h), Lanes::splat(0.0));
    inv_h.map(|inv_h| sigma_over_h_pow::<D>(sigma, inv_h)) * w
}

/// [`radial_derivative`] in every lane, as [`radial_lanes`].
#[inline(always)]
pub(crate) fn radial_derivative_lanes<const D: usize>(
    sigma: [f64; 3],
    radius: f64,
    r: Lanes,
    h: Lanes,
    inv_h: Lanes,
    slope: impl FnOnce(Lanes) -> Lanes,
) -> Lanes {
    let dw = Lanes::select(r.lt(h * radius), slope(r * inv_h), Lanes::splat(0.0));
    inv_h.map(|inv_h| sigma_over_h_pow::<D>(sigma, inv_h)) * inv_h * dw
}
