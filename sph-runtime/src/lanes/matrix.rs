//! [`LaneMatrix`]: an `R × C` matrix for each lane, entry by entry a [`Lanes`], with the
//! operations the pair bodies of the equation library use, under nalgebra's names.
//! [`LaneVector`] and [`LaneTensor`] are its `D × 1` and `D × D` forms, as nalgebra's
//! `Vector<D>` and `Tensor<D>` are of `SMatrix` (and, as there, one type when D = 1).

use std::ops::{Add, AddAssign, Div, DivAssign, Index, Mul, MulAssign, Neg, Sub, SubAssign};

use nalgebra::SMatrix;

use super::scalar::Lanes;

/// An `R × C` matrix per lane: entry (r, c) of every lane in `self.0[r][c]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaneMatrix<const R: usize, const C: usize>(pub [[Lanes; C]; R]);

/// A `Vector<D>` per lane.
pub type LaneVector<const D: usize> = LaneMatrix<D, 1>;

/// A `Tensor<D>` per lane.
pub type LaneTensor<const D: usize> = LaneMatrix<D, D>;

impl<const R: usize, const C: usize> LaneMatrix<R, C> {
    /// The matrix of entries `f(r, c)`, in loops the compiler unrolls (see [`Lanes::build`]).
    #[inline(always)]
    pub fn build(f: impl Fn(usize, usize) -> Lanes) -> Self {
        let mut out = [[Lanes::splat(0.0); C]; R];
        for (r, row) in out.iter_mut().enumerate() {
            for (c, entry) in row.iter_mut().enumerate() {
                *entry = f(r, c);
            }
        }
        LaneMatrix(out)
    }

    /// Zero in every lane.
    #[inline(always)]
    pub fn zeros() -> Self {
        LaneMatrix([[Lanes::splat(0.0); C]; R])
    }

    /// `m` in every lane.
    #[inline(always)]
    pub fn splat(m: SMatrix<f64, R, C>) -> Self {
        LaneMatrix::build(|r, c| Lanes::splat(m[(r, c)]))
    }

    /// The matrix of lane `lane`.
    #[inline(always)]
    pub fn lane(&self, lane: usize) -> SMatrix<f64, R, C> {
        SMatrix::from_fn(|r, c| self.0[r][c][lane])
    }

    /// The sum over the lanes, entry by entry in [`Lanes::sum`]'s order.
    #[inline(always)]
    pub fn sum(&self) -> SMatrix<f64, R, C> {
        SMatrix::from_fn(|r, c| self.0[r][c].sum())
    }

    /// `f` of every entry.
    #[inline(always)]
    pub fn map(self, f: impl Fn(Lanes) -> Lanes) -> Self {
        LaneMatrix::build(|r, c| f(self.0[r][c]))
    }

    /// `f` of the entries of `self` and `other`, entry by entry.
    #[inline(always)]
    pub fn zip(self, other: Self, f: impl Fn(Lanes, Lanes) -> Lanes) -> Self {
        LaneMatrix::build(|r, c| f(self.0[r][c], other.0[r][c]))
    }

    /// The transpose, lane by lane.
    #[inline(always)]
    pub fn transpose(&self) -> LaneMatrix<C, R> {
        LaneMatrix::build(|c, r| self.0[r][c])
    }

    /// Σ aᵣ꜀ bᵣ꜀ lane by lane, column by column (nalgebra's `dot`: the dot product of
    /// vectors, the Frobenius product of matrices).
    #[inline(always)]
    pub fn dot(&self, other: &Self) -> Lanes {
        let mut sum = self.0[0][0] * other.0[0][0];
        for c in 0..C {
            for r in 0..R {
                if r + c > 0 {
                    sum += self.0[r][c] * other.0[r][c];
                }
            }
        }
        sum
    }

    /// The squared (Frobenius) norm, lane by lane.
    #[inline(always)]
    pub fn norm_squared(&self) -> Lanes {
        self.dot(self)
    }

    /// The (Frobenius) norm, lane by lane.
    #[inline(always)]
    pub fn norm(&self) -> Lanes {
        self.norm_squared().sqrt()
    }

    /// |·| of every entry (nalgebra's `abs`).
    #[inline(always)]
    pub fn abs(self) -> Self {
        self.map(Lanes::abs)
    }
}

impl<const D: usize> LaneMatrix<D, D> {
    /// The identity in every lane.
    #[inline(always)]
    pub fn identity() -> Self {
        LaneMatrix::build(|r, c| Lanes::splat(if r == c { 1.0 } else { 0.0 }))
    }

    /// The trace, lane by lane, summed along the diagonal in order.
    #[inline(always)]
    pub fn trace(&self) -> Lanes {
        let mut sum = self.0[0][0];
        for a in 1..D {
            sum += self.0[a][a];
        }
        sum
    }
}

impl<const D: usize> Index<usize> for LaneMatrix<D, 1> {
    type Output = Lanes;
    #[inline(always)]
    fn index(&self, a: usize) -> &Lanes {
        &self.0[a][0]
    }
}

impl<const R: usize, const C: usize> Index<(usize, usize)> for LaneMatrix<R, C> {
    type Output = Lanes;
    #[inline(always)]
    fn index(&self, (r, c): (usize, usize)) -> &Lanes {
        &self.0[r][c]
    }
}

/// The matrix product, lane by lane (outer products a bᵀ, T v, A B).
impl<const R: usize, const K: usize, const C: usize> Mul<LaneMatrix<K, C>> for LaneMatrix<R, K> {
    type Output = LaneMatrix<R, C>;
    #[inline(always)]
    fn mul(self, b: LaneMatrix<K, C>) -> LaneMatrix<R, C> {
        LaneMatrix::build(|r, c| {
            let mut sum = self.0[r][0] * b.0[0][c];
            for k in 1..K {
                sum += self.0[r][k] * b.0[k][c];
            }
            sum
        })
    }
}

impl<const R: usize, const C: usize> Neg for LaneMatrix<R, C> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|x| -x)
    }
}

/// + and − of lane matrices, and with a matrix broadcast to every lane, on either side.
macro_rules! additive {
    ($op:ident, $method:ident, $assign:ident, $assign_method:ident) => {
        impl<const R: usize, const C: usize> $op for LaneMatrix<R, C> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                self.zip(other, |a, b| a.$method(b))
            }
        }
        impl<const R: usize, const C: usize> $op<SMatrix<f64, R, C>> for LaneMatrix<R, C> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: SMatrix<f64, R, C>) -> Self {
                self.$method(LaneMatrix::splat(other))
            }
        }
        impl<const R: usize, const C: usize> $op<LaneMatrix<R, C>> for SMatrix<f64, R, C> {
            type Output = LaneMatrix<R, C>;
            #[inline(always)]
            fn $method(self, other: LaneMatrix<R, C>) -> LaneMatrix<R, C> {
                LaneMatrix::splat(self).$method(other)
            }
        }
        impl<const R: usize, const C: usize> $assign for LaneMatrix<R, C> {
            #[inline(always)]
            fn $assign_method(&mut self, other: Self) {
                *self = (*self).$method(other);
            }
        }
        impl<const R: usize, const C: usize> $assign<SMatrix<f64, R, C>> for LaneMatrix<R, C> {
            #[inline(always)]
            fn $assign_method(&mut self, other: SMatrix<f64, R, C>) {
                *self = (*self).$method(other);
            }
        }
    };
}

/// × and ÷ by a number in every lane or by one per lane, and the number on the left of ×.
macro_rules! scaling {
    ($scalar:ty) => {
        impl<const R: usize, const C: usize> Mul<$scalar> for LaneMatrix<R, C> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, s: $scalar) -> Self {
                self.map(|x| x * s)
            }
        }
        impl<const R: usize, const C: usize> Div<$scalar> for LaneMatrix<R, C> {
            type Output = Self;
            #[inline(always)]
            fn div(self, s: $scalar) -> Self {
                self.map(|x| x / s)
            }
        }
        impl<const R: usize, const C: usize> Mul<LaneMatrix<R, C>> for $scalar {
            type Output = LaneMatrix<R, C>;
            #[inline(always)]
            fn mul(self, m: LaneMatrix<R, C>) -> LaneMatrix<R, C> {
                m.map(|x| self * x)
            }
        }
        impl<const R: usize, const C: usize> MulAssign<$scalar> for LaneMatrix<R, C> {
            #[inline(always)]
            fn mul_assign(&mut self, s: $scalar) {
                *self = *self * s;
            }
        }
        impl<const R: usize, const C: usize> DivAssign<$scalar> for LaneMatrix<R, C> {
            #[inline(always)]
            fn div_assign(&mut self, s: $scalar) {
                *self = *self / s;
            }
        }
    };
}

additive!(Add, add, AddAssign, add_assign);
additive!(Sub, sub, SubAssign, sub_assign);
scaling!(Lanes);
scaling!(f64);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::{Tensor, Vector};

    fn lanes_of(f: impl Fn(usize) -> Vector<3>) -> LaneVector<3> {
        LaneMatrix::build(|a, _| Lanes::build(|k| f(k)[a]))
    }

    #[test]
    fn every_lane_is_nalgebras_result() {
        let a = lanes_of(|k| Vector::<3>::new(1.0 + k as f64, -0.5, 0.25 * k as f64));
        let b = lanes_of(|k| Vector::<3>::new(0.3, 2.0 - k as f64, 1.5));
        let s = Lanes::new([0.5, -1.0, 3.0, 0.1]);
        let outer = a * b.transpose();
        let t = outer * 2.0 + LaneTensor::identity();
        for k in 0..4 {
            let (x, y) = (a.lane(k), b.lane(k));
            let close = |p: f64, q: f64| assert!((p - q).abs() <= 1e-14 * q.abs().max(1.0), "{p} {q}");
            close(a.dot(&b)[k], x.dot(&y));
            close(a.norm()[k], x.norm());
            assert_eq!((a + b).lane(k), x + y);
            assert_eq!((a * s).lane(k), x * s[k]);
            assert_eq!((b / 4.0).lane(k), y / 4.0);
            assert_eq!(outer.lane(k), x * y.transpose());
            let tk = (x * y.transpose()) * 2.0 + Tensor::identity();
            assert_eq!(t.lane(k), tk);
            assert!((t * a).lane(k).relative_eq(&(tk * x), 1e-14, 1e-14));
            assert!((t * t.transpose()).lane(k).relative_eq(&(tk * tk.transpose()), 1e-14, 1e-14));
            close(t.trace()[k], tk.trace());
            close(t.dot(&t)[k], tk.dot(&tk));
            close(t.norm()[k], tk.norm());
            assert_eq!((Vector::<3>::new(1.0, 2.0, 3.0) - a).lane(k), Vector::<3>::new(1.0, 2.0, 3.0) - x);
            assert_eq!(a[1][k], x[1]);
        }
        assert_eq!(a.sum(), (0..4).map(|k| a.lane(k)).fold(Vector::zeros(), |s, v| s + v));
    }
}
