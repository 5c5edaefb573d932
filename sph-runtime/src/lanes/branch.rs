//! The lane form of an `if` in a pair body: its condition as a [`Mask`], and its sums at the
//! destination kept only in the lanes where the condition holds.

use std::ops::BitAnd;

use super::matrix::LaneMatrix;
use super::scalar::{Lanes, Mask};

/// `a < b` lane by lane (`f64` operands broadcast).
#[inline(always)]
pub fn lt(a: impl Into<Lanes>, b: impl Into<Lanes>) -> Mask {
    a.into().lt(b.into())
}

/// `a > b` lane by lane.
#[inline(always)]
pub fn gt(a: impl Into<Lanes>, b: impl Into<Lanes>) -> Mask {
    a.into().gt(b.into())
}

/// `a <= b` lane by lane.
#[inline(always)]
pub fn le(a: impl Into<Lanes>, b: impl Into<Lanes>) -> Mask {
    a.into().le(b.into())
}

/// `a >= b` lane by lane.
#[inline(always)]
pub fn ge(a: impl Into<Lanes>, b: impl Into<Lanes>) -> Mask {
    a.into().ge(b.into())
}

impl BitAnd for Mask {
    type Output = Mask;
    #[inline(always)]
    fn bitand(self, other: Mask) -> Mask {
        self.and(other)
    }
}

/// A lane value (or a number, broadcast) that can be zeroed where a mask does not hold.
pub trait Masked: Copy {
    /// Its lane form.
    type Lanes;

    /// `self` where `mask` holds, zero elsewhere (a NaN in a masked-off lane is dropped).
    fn masked(self, mask: Mask) -> Self::Lanes;
}

impl Masked for f64 {
    type Lanes = Lanes;
    #[inline(always)]
    fn masked(self, mask: Mask) -> Lanes {
        Lanes::splat(self).masked(mask)
    }
}

impl Masked for Lanes {
    type Lanes = Lanes;
    #[inline(always)]
    fn masked(self, mask: Mask) -> Lanes {
        Lanes::select(mask, self, Lanes::splat(0.0))
    }
}

impl<const R: usize, const C: usize> Masked for LaneMatrix<R, C> {
    type Lanes = Self;
    #[inline(always)]
    fn masked(self, mask: Mask) -> Self {
        self.map(|x| x.masked(mask))
    }
}

/// `value` where `mask` holds, zero elsewhere: a sum inside an `if` of a lane body.
#[inline(always)]
pub fn masked<T: Masked>(mask: Mask, value: T) -> T::Lanes {
    value.masked(mask)
}
