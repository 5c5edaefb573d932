//! A kernel chosen at run time, as one type.

use super::{Kernel, KernelKind};
use crate::lanes::{LaneVector, Lanes};
use crate::types::Vector;

/// The kernel named by a [`KernelKind`], as a [`Kernel`]: every evaluation matches on the
/// kind and calls the concrete kernel, so it gives the same bits as that kernel.
///
/// Why: code generic over `K: Kernel<D>` and compiled for every kernel with
/// [`with_kernel!`](crate::with_kernel) is compiled six times over; compiled with `AnyKernel`
/// it is compiled once for all of them, at the price of a branch per kernel evaluation that
/// is the same for the whole run (so always predicted). [`with_kernel_or_any!`](crate::with_kernel_or_any)
/// keeps the default kernel, the quintic spline, on its own copy and sends the others here.
///
/// ```
/// use sph_runtime::kernel::{AnyKernel, Kernel, KernelKind, WendlandC4};
///
/// let any = AnyKernel(KernelKind::WendlandC4);
/// assert_eq!(Kernel::<2>::value(&any, 0.7, 1.0), Kernel::<2>::value(&WendlandC4, 0.7, 1.0));
/// assert_eq!(Kernel::<3>::name(&any), "wendland-c4");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct AnyKernel(pub KernelKind);

impl<const D: usize> Kernel<D> for AnyKernel {
    const NAME: &'static str = "any";

    fn name(&self) -> &'static str {
        self.0.name()
    }

    #[inline(always)]
    fn radius_scale(&self) -> f64 {
        crate::with_kernel!(self.0, |k| Kernel::<D>::radius_scale(&k))
    }

    #[inline(always)]
    fn value(&self, r: f64, h: f64) -> f64 {
        crate::with_kernel!(self.0, |k| Kernel::<D>::value(&k, r, h))
    }

    #[inline(always)]
    fn dwdr(&self, r: f64, h: f64) -> f64 {
        crate::with_kernel!(self.0, |k| Kernel::<D>::dwdr(&k, r, h))
    }

    #[inline(always)]
    fn gradient(&self, xij: &Vector<D>, r: f64, h: f64) -> Vector<D> {
        crate::with_kernel!(self.0, |k| Kernel::<D>::gradient(&k, xij, r, h))
    }

    #[inline(always)]
    fn value_inv_h(&self, r: f64, h: f64, inv_h: f64) -> f64 {
        crate::with_kernel!(self.0, |k| Kernel::<D>::value_inv_h(&k, r, h, inv_h))
    }

    #[inline(always)]
    fn dwdr_inv_h(&self, r: f64, h: f64, inv_h: f64) -> f64 {
        crate::with_kernel!(self.0, |k| Kernel::<D>::dwdr_inv_h(&k, r, h, inv_h))
    }

    #[inline(always)]
    fn value_lanes(&self, r: Lanes, h: Lanes, inv_h: Lanes) -> Lanes {
        crate::with_kernel!(self.0, |k| Kernel::<D>::value_lanes(&k, r, h, inv_h))
    }

    #[inline(always)]
    fn dwdr_lanes(&self, r: Lanes, h: Lanes, inv_h: Lanes) -> Lanes {
        crate::with_kernel!(self.0, |k| Kernel::<D>::dwdr_lanes(&k, r, h, inv_h))
    }

    #[inline(always)]
    fn gradient_lanes(&self, xij: &LaneVector<D>, r: Lanes, h: Lanes, inv_h: Lanes) -> LaneVector<D> {
        crate::with_kernel!(self.0, |k| Kernel::<D>::gradient_lanes(&k, xij, r, h, inv_h))
    }

    #[inline(always)]
    fn gradient_inv_h(&self, xij: &Vector<D>, r: f64, h: f64, inv_h: f64) -> Vector<D> {
        crate::with_kernel!(self.0, |k| Kernel::<D>::gradient_inv_h(&k, xij, r, h, inv_h))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{CubicSpline, Gaussian, QuinticSpline, WendlandC2, WendlandC4, WendlandC6};

    /// Every evaluation of `AnyKernel(kind)` has the bits of the concrete kernel's.
    fn same_bits<const D: usize, K: Kernel<D>>(kind: KernelKind, kernel: K) {
        let any = AnyKernel(kind);
        assert_eq!(Kernel::<D>::name(&any), K::NAME);
        assert_eq!(Kernel::<D>::radius_scale(&any), kernel.radius_scale());
        let h = 0.037;
        // A unit direction in D dimensions.
        let direction = Vector::<D>::from_iterator([0.48, 0.6, 0.64].into_iter().take(D)).normalize();
        for step in 0..200 {
            let r = step as f64 * 0.017 * h;
            let xij = direction * r;
            assert_eq!(Kernel::<D>::value(&any, r, h).to_bits(), kernel.value(r, h).to_bits());
            assert_eq!(Kernel::<D>::dwdr(&any, r, h).to_bits(), kernel.dwdr(r, h).to_bits());
            assert_eq!(Kernel::<D>::value_inv_h(&any, r, h, 1.0 / h), kernel.value_inv_h(r, h, 1.0 / h));
            assert_eq!(
                Kernel::<D>::gradient_inv_h(&any, &xij, r, h, 1.0 / h),
                kernel.gradient_inv_h(&xij, r, h, 1.0 / h)
            );
            assert_eq!(Kernel::<D>::gradient(&any, &xij, r, h), kernel.gradient(&xij, r, h));
        }
    }

    fn every_kernel<const D: usize>() {
        same_bits::<D, _>(KernelKind::CubicSpline, CubicSpline);
        same_bits::<D, _>(KernelKind::QuinticSpline, QuinticSpline);
        same_bits::<D, _>(KernelKind::WendlandC2, WendlandC2);
        same_bits::<D, _>(KernelKind::WendlandC4, WendlandC4);
        same_bits::<D, _>(KernelKind::WendlandC6, WendlandC6);
        same_bits::<D, _>(KernelKind::Gaussian, Gaussian);
    }

    #[test]
    fn any_kernel_gives_the_bits_of_the_kernel_it_names() {
        every_kernel::<1>();
        every_kernel::<2>();
        every_kernel::<3>();
    }
}
