//! [`Lanes`]: one `f64` for each of [`LANES`] neighbours, in one `wide::f64x4`.
//!
//! Every operation is the scalar one in each lane: arithmetic and `sqrt` are exactly rounded
//! (IEEE), so lane by lane the bits of the scalar result, whatever the instruction set (one
//! AVX instruction with `target-cpu=native` on this machine, two SSE2 ones otherwise). No
//! operation is fused (no FMA), for the same reason. What has no packed instruction with the
//! scalar's bits (`powi`, `exp`, rounding) runs lane by lane through the scalar function.

use std::ops::{Add, AddAssign, Div, DivAssign, Index, Mul, MulAssign, Neg, Sub, SubAssign};

use wide::f64x4;

use super::LANES;

/// One `f64` per lane.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Lanes(f64x4);

/// A lane-wise condition, for [`Lanes::select`]: all bits set in a lane that holds.
#[derive(Debug, Clone, Copy)]
pub struct Mask(f64x4);

impl Mask {
    /// True when every lane holds.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0.to_bitmask() == (1 << LANES) - 1
    }

    /// True when some lane holds.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.to_bitmask() != 0
    }

    /// Bit `k` set where lane `k` holds.
    #[inline(always)]
    pub fn bits(self) -> u32 {
        self.0.to_bitmask()
    }

    /// Both masks.
    #[inline(always)]
    pub fn and(self, other: Mask) -> Mask {
        Mask(self.0 & other.0)
    }

    /// Whether each lane holds.
    pub fn to_array(self) -> [bool; LANES] {
        let bits = self.0.to_bitmask();
        let mut out = [false; LANES];
        for (k, o) in out.iter_mut().enumerate() {
            *o = bits & (1 << k) != 0;
        }
        out
    }
}

impl Lanes {
    /// The lanes of `values`.
    #[inline(always)]
    pub const fn new(values: [f64; LANES]) -> Lanes {
        Lanes(f64x4::new(values))
    }

    /// Every lane `x`.
    #[inline(always)]
    pub const fn splat(x: f64) -> Lanes {
        Lanes(f64x4::splat(x))
    }

    /// The lanes `f(0)`, `f(1)`, ...: a gather, or a scalar function lane by lane.
    #[inline(always)]
    pub fn build(f: impl Fn(usize) -> f64) -> Lanes {
        let mut out = [0.0; LANES];
        for (k, o) in out.iter_mut().enumerate() {
            *o = f(k);
        }
        Lanes::new(out)
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> [f64; LANES] {
        self.0.to_array()
    }

    /// `f` of every lane, one lane at a time (for what has no packed form).
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Lanes {
        let values = self.to_array();
        Lanes::build(|k| f(values[k]))
    }

    /// The lane-wise comparison `self < other`.
    #[inline(always)]
    pub fn lt(self, other: Lanes) -> Mask {
        Mask(self.0.simd_lt(other.0))
    }

    /// The lane-wise comparison `self > other`.
    #[inline(always)]
    pub fn gt(self, other: Lanes) -> Mask {
        Mask(self.0.simd_gt(other.0))
    }

    /// The lane-wise comparison `self <= other`.
    #[inline(always)]
    pub fn le(self, other: Lanes) -> Mask {
        Mask(self.0.simd_le(other.0))
    }

    /// The lane-wise comparison `self >= other`.
    #[inline(always)]
    pub fn ge(self, other: Lanes) -> Mask {
        Mask(self.0.simd_ge(other.0))
    }

    /// The lane-wise comparison `self == other`.
    #[inline(always)]
    pub fn eq_lanes(self, other: Lanes) -> Mask {
        Mask(self.0.simd_eq(other.0))
    }

    /// `if_true` where `mask` holds, `if_false` elsewhere.
    #[inline(always)]
    pub fn select(mask: Mask, if_true: Lanes, if_false: Lanes) -> Lanes {
        Lanes(mask.0.select(if_true.0, if_false.0))
    }

    /// The sum of the lanes, pairwise in lane order: (l₀ + l₁) + (l₂ + l₃), the same bits
    /// whatever the thread count.
    #[inline(always)]
    pub fn sum(self) -> f64 {
        let l = self.to_array();
        (l[0] + l[1]) + (l[2] + l[3])
    }

    /// √ of every lane.
    #[inline(always)]
    pub fn sqrt(self) -> Lanes {
        Lanes(self.0.sqrt())
    }

    /// |·| of every lane.
    #[inline(always)]
    pub fn abs(self) -> Lanes {
        Lanes(self.0.abs())
    }

    /// 1/· of every lane.
    #[inline(always)]
    pub fn recip(self) -> Lanes {
        Lanes(f64x4::ONE / self.0)
    }

    /// `f64::max` lane by lane (a NaN lane takes the other value, as `f64::max` does).
    #[inline(always)]
    pub fn max(self, other: impl Into<Lanes>) -> Lanes {
        Lanes(self.0.max(other.into().0))
    }

    /// `f64::min` lane by lane.
    #[inline(always)]
    pub fn min(self, other: impl Into<Lanes>) -> Lanes {
        Lanes(self.0.min(other.into().0))
    }

    /// `f64::powi` lane by lane (one lane at a time).
    #[inline(always)]
    pub fn powi(self, n: i32) -> Lanes {
        self.map(|x| x.powi(n))
    }

    /// `f64::exp` lane by lane (one lane at a time).
    #[inline(always)]
    pub fn exp(self) -> Lanes {
        self.map(f64::exp)
    }

    /// `f64::copysign` lane by lane: the magnitude of `self` with the sign of `sign`.
    #[inline(always)]
    pub fn copysign(self, sign: Lanes) -> Lanes {
        Lanes(self.0.copysign(sign.0))
    }
}

impl From<f64> for Lanes {
    #[inline(always)]
    fn from(x: f64) -> Lanes {
        Lanes::splat(x)
    }
}

impl Index<usize> for Lanes {
    type Output = f64;
    #[inline(always)]
    fn index(&self, lane: usize) -> &f64 {
        &self.0.as_array()[lane]
    }
}

impl Neg for Lanes {
    type Output = Lanes;
    #[inline(always)]
    fn neg(self) -> Lanes {
        Lanes(-self.0)
    }
}

/// `Lanes ∘ Lanes`, `Lanes ∘ f64` and `f64 ∘ Lanes` for an arithmetic operator, and its
/// assigning form: a body can mix lanes with the equation's constants and literals.
macro_rules! arithmetic {
    ($op:ident, $method:ident, $assign:ident, $assign_method:ident) => {
        impl $op for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, other: Lanes) -> Lanes {
                Lanes(self.0.$method(other.0))
            }
        }
        impl $op<f64> for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, other: f64) -> Lanes {
                Lanes(self.0.$method(f64x4::splat(other)))
            }
        }
        impl $op<Lanes> for f64 {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, other: Lanes) -> Lanes {
                Lanes(f64x4::splat(self).$method(other.0))
            }
        }
        impl $assign for Lanes {
            #[inline(always)]
            fn $assign_method(&mut self, other: Lanes) {
                *self = (*self).$method(other);
            }
        }
        impl $assign<f64> for Lanes {
            #[inline(always)]
            fn $assign_method(&mut self, other: f64) {
                *self = (*self).$method(other);
            }
        }
    };
}

arithmetic!(Add, add, AddAssign, add_assign);
arithmetic!(Sub, sub, SubAssign, sub_assign);
arithmetic!(Mul, mul, MulAssign, mul_assign);
arithmetic!(Div, div, DivAssign, div_assign);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lane_is_the_scalar_operation() {
        // Through `black_box`, so that the scalar side is not folded at compile time (where
        // `powi` is computed more exactly than at run time).
        let (a, b) = std::hint::black_box((Lanes::new([1.5, -2.0, 3.25, 0.1]), Lanes::new([0.3, 7.0, -1.0, 0.7])));
        for k in 0..LANES {
            let (x, y) = std::hint::black_box((a[k], b[k]));
            assert_eq!((a + b)[k], x + y);
            assert_eq!((a - b)[k], x - y);
            assert_eq!((a * b)[k], x * y);
            assert_eq!((a / b)[k], x / y);
            assert_eq!((2.0 / a)[k], 2.0 / x);
            assert_eq!((a - 0.5)[k], x - 0.5);
            assert_eq!(a.abs().sqrt()[k], x.abs().sqrt());
            assert_eq!(a.max(0.0)[k], x.max(0.0));
            assert_eq!(a.min(b)[k], x.min(y));
            assert_eq!(a.powi(5)[k], x.powi(5));
            assert_eq!((-a)[k], -x);
        }
        assert_eq!(a.sum(), (1.5 - 2.0) + (3.25 + 0.1));
        let mask = a.lt(b);
        assert_eq!(mask.to_array(), [false, true, false, true]);
        assert_eq!(mask.bits(), 0b1010);
        assert_eq!(Lanes::select(mask, a, b), Lanes::new([0.3, -2.0, -1.0, 0.1]));
        assert!(!mask.all() && a.eq_lanes(a).all());
    }
}
