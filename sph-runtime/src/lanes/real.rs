//! What a value the pair bodies compute with is, whether one lane or [`LANES`]: the traits
//! that let one helper serve both the scalar body and its lane twin.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

use super::LANES;
use super::scalar::Lanes;
use nalgebra::SMatrix;

use super::matrix::{LaneMatrix, LaneVector};
use crate::types::Vector;

/// A real number: `f64`, or [`Lanes`] of them. A helper generic over it gives, for `f64`,
/// the bits it gave written for `f64` alone (the same operations in the same order).
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
{
    /// The constant `x` (in every lane).
    fn constant(x: f64) -> Self;

    /// max(self, 0), as `f64::max` gives it.
    fn positive_part(self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn constant(x: f64) -> f64 {
        x
    }

    #[inline(always)]
    fn positive_part(self) -> f64 {
        self.max(0.0)
    }
}

impl Real for Lanes {
    #[inline(always)]
    fn constant(x: f64) -> Lanes {
        Lanes::splat(x)
    }

    #[inline(always)]
    fn positive_part(self) -> Lanes {
        self.max(0.0)
    }
}

/// A vector of the pair bodies: `Vector<D>` over `f64`, or [`LaneVector`] over [`Lanes`].
pub trait PairVector: Copy {
    /// Its components' type.
    type Real: Real;

    /// The dot product (nalgebra's for `Vector<D>`).
    fn dot(&self, other: &Self) -> Self::Real;
}

impl<const D: usize> PairVector for Vector<D> {
    type Real = f64;

    #[inline(always)]
    fn dot(&self, other: &Self) -> f64 {
        nalgebra::Matrix::dot(self, other)
    }
}

impl<const D: usize> PairVector for LaneVector<D> {
    type Real = Lanes;

    #[inline(always)]
    fn dot(&self, other: &Self) -> Lanes {
        LaneVector::dot(self, other)
    }
}

/// A property's value type (`f64`, or a matrix: `Vector<D>`, `Tensor<D>`) and its lane form.
pub trait LaneValue: Copy {
    /// The value in every lane.
    type Lanes: Copy;

    /// The values at `indices` of the column starting at `column`.
    ///
    /// # Safety
    /// Every index is in range of the column.
    unsafe fn gather(column: *const Self, indices: &[usize; LANES]) -> Self::Lanes;

    /// `self` in every lane.
    fn splat(self) -> Self::Lanes;
}

impl LaneValue for f64 {
    type Lanes = Lanes;

    #[inline(always)]
    unsafe fn gather(column: *const f64, indices: &[usize; LANES]) -> Lanes {
        Lanes::build(|k| unsafe { *column.add(indices[k]) })
    }

    #[inline(always)]
    fn splat(self) -> Lanes {
        Lanes::splat(self)
    }
}

impl<const R: usize, const C: usize> LaneValue for SMatrix<f64, R, C> {
    type Lanes = LaneMatrix<R, C>;

    #[inline(always)]
    unsafe fn gather(column: *const SMatrix<f64, R, C>, indices: &[usize; LANES]) -> LaneMatrix<R, C> {
        LaneMatrix::build(|r, c| Lanes::build(|k| unsafe { (&*column.add(indices[k]))[(r, c)] }))
    }

    #[inline(always)]
    fn splat(self) -> LaneMatrix<R, C> {
        LaneMatrix::splat(self)
    }
}

/// `value` in every lane: how a lane body sees the equation's constants (`self.c0`).
#[inline(always)]
pub fn splat<T: LaneValue>(value: T) -> T::Lanes {
    value.splat()
}
