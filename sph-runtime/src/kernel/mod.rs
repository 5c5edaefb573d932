//! SPH smoothing kernels W(r, h), generic in the dimension.
//!
//! One short trait and one file per kernel family. Every kernel is normalised so that
//! ∫ W dV = 1 in the dimension `D` it is evaluated in (1, 2 or 3).
//!
//! | kernel            | name          | support | smoothness |
//! |-------------------|---------------|---------|------------|
//! | [`CubicSpline`]   | `cubic`       | 2h      | C²         |
//! | [`QuinticSpline`] | `quintic`     | 3h      | C⁴         |
//! | [`WendlandC2`]    | `wendland-c2` | 2h      | C²         |
//! | [`WendlandC4`]    | `wendland-c4` | 2h      | C⁴         |
//! | [`WendlandC6`]    | `wendland-c6` | 2h      | C⁶         |
//! | [`Gaussian`]      | `gaussian`    | 3h      | truncated  |
//!
//! [`KernelKind`] names a kernel chosen at run time; [`with_kernel!`](crate::with_kernel)
//! monomorphises code over it, and [`with_kernel_or_any!`](crate::with_kernel_or_any)
//! compiles it twice only, for the quintic spline and for [`AnyKernel`].
//!
//! Only D = 1, 2 and 3 are supported; another dimension is a compile-time error:
//!
//! ```compile_fail
//! use sph_runtime::kernel::{CubicSpline, Kernel};
//! let w = Kernel::<4>::value(&CubicSpline, 0.5, 1.0);
//! ```

mod any;
mod cubic_spline;
mod gaussian;
mod kind;
mod norm;
mod quintic_spline;
mod wendland;

#[cfg(test)]
mod tests;

pub use any::AnyKernel;
pub use cubic_spline::CubicSpline;
pub use gaussian::Gaussian;
pub use kind::KernelKind;
pub use quintic_spline::QuinticSpline;
pub use wendland::{WendlandC2, WendlandC4, WendlandC6};

use crate::lanes::{LaneVector, Lanes};
use crate::types::Vector;

/// A smoothing kernel in `D` dimensions, radially symmetric with compact support.
///
/// `r` is a distance, `h` the smoothing length; the kernel is zero for `r ≥ support(h)`.
pub trait Kernel<const D: usize>: Copy + Send + Sync + 'static {
    /// Short name, as accepted on the command line (`cubic`, `quintic`, `wendland-c2`, ...).
    const NAME: &'static str;

    /// This kernel's name: [`NAME`](Self::NAME), except for a kernel whose name is a value
    /// ([`AnyKernel`]).
    fn name(&self) -> &'static str {
        Self::NAME
    }

    /// The support radius in units of h: W(r, h) = 0 for r ≥ `radius_scale()` · h.
    fn radius_scale(&self) -> f64;

    /// The support radius for smoothing length `h`.
    #[inline(always)]
    fn support(&self, h: f64) -> f64 {
        self.radius_scale() * h
    }

    /// The kernel value W(r, h).
    fn value(&self, r: f64, h: f64) -> f64;

    /// The radial derivative dW/dr at (r, h).
    fn dwdr(&self, r: f64, h: f64) -> f64;

    /// The gradient ∇_i W_ij with respect to x_i, for `xij` = x_i - x_j and `r` = |xij|:
    /// (dW/dr) xij / r, and zero at r = 0.
    #[inline(always)]
    fn gradient(&self, xij: &Vector<D>, r: f64, h: f64) -> Vector<D> {
        if r > 1e-12 * h { xij * (self.dwdr(r, h) / r) } else { Vector::zeros() }
    }

    /// [`value`](Self::value), given also `inv_h`, which must be `1.0 / h` exactly: the
    /// neighbour traversal computes it once per destination and reuses it for every pair of
    /// the same h, which saves a division per pair and changes no bit. The built-in kernels
    /// implement [`value`](Self::value) through this; by default it ignores `inv_h`.
    #[inline(always)]
    fn value_inv_h(&self, r: f64, h: f64, inv_h: f64) -> f64 {
        let _ = inv_h;
        self.value(r, h)
    }

    /// [`dwdr`](Self::dwdr), given also `inv_h` = `1.0 / h` (as for
    /// [`value_inv_h`](Self::value_inv_h)).
    #[inline(always)]
    fn dwdr_inv_h(&self, r: f64, h: f64, inv_h: f64) -> f64 {
        let _ = inv_h;
        self.dwdr(r, h)
    }

    /// [`gradient`](Self::gradient), given also `inv_h` = `1.0 / h` (as for
    /// [`value_inv_h`](Self::value_inv_h)).
    #[inline(always)]
    fn gradient_inv_h(&self, xij: &Vector<D>, r: f64, h: f64, inv_h: f64) -> Vector<D> {
        if r > 1e-12 * h { xij * (self.dwdr_inv_h(r, h, inv_h) / r) } else { Vector::zeros() }
    }

    /// [`value_inv_h`](Self::value_inv_h) in every lane (the lane pair loops). By default lane
    /// by lane through it; a kernel whose shape is branch-free computes all lanes at once.
    #[inline(always)]
    fn value_lanes(&self, r: Lanes, h: Lanes, inv_h: Lanes) -> Lanes {
        Lanes::build(|k| self.value_inv_h(r[k], h[k], inv_h[k]))
    }

    /// [`dwdr_inv_h`](Self::dwdr_inv_h) in every lane, as [`value_lanes`](Self::value_lanes).
    #[inline(always)]
    fn dwdr_lanes(&self, r: Lanes, h: Lanes, inv_h: Lanes) -> Lanes {
        Lanes::build(|k| self.dwdr_inv_h(r[k], h[k], inv_h[k]))
    }

    /// [`gradient_inv_h`](Self::gradient_inv_h) in every lane: each lane the bits of the
    /// scalar gradient with that lane's values.
    #[inline(always)]
    fn gradient_lanes(&self, xij: &LaneVector<D>, r: Lanes, h: Lanes, inv_h: Lanes) -> LaneVector<D> {
        let factor = self.dwdr_lanes(r, h, inv_h) / r;
        *xij * Lanes::select(r.gt(h * 1e-12), factor, Lanes::splat(0.0))
    }
}
