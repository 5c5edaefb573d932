//! The simulation box: its bounds, which axes are periodic, minimum images and wrapping.

use std::fmt::Write;

use crate::error::{Result, SphError};
use crate::lanes::{LaneVector, Lanes};
use crate::types::Vector;

/// An axis-aligned box `[lo, hi]` in `D` dimensions, periodic or not on each axis.
///
/// On a periodic axis the box is the half-open interval `[lo, hi)` and separations are taken
/// as their shortest periodic image ([`Domain::min_image`]); on a non-periodic axis particles
/// must stay inside the closed interval `[lo, hi]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Domain<const D: usize> {
    lo: Vector<D>,
    hi: Vector<D>,
    periodic: [bool; D],
    length: Vector<D>,
    half_length: Vector<D>,
}

impl<const D: usize> Domain<D> {
    /// The box `[lo, hi]`, periodic on the axes where `periodic` is true.
    ///
    /// Fails when a bound is not finite or when `lo` is not below `hi` on some axis.
    pub fn new(lo: Vector<D>, hi: Vector<D>, periodic: [bool; D]) -> Result<Self> {
        for a in 0..D {
            let (l, h) = (lo[a], hi[a]);
            let reason = if !l.is_finite() || !h.is_finite() {
                Some(format!("the bounds lo = {l}, hi = {h} must be finite"))
            } else if l >= h {
                Some(format!("lo = {l} must be below hi = {h}"))
            } else if !(h - l).is_finite() {
                Some(format!("the length hi - lo = {} overflows", h - l))
            } else {
                None
            };
            if let Some(reason) = reason {
                return Err(SphError::BadSetting { what: format!("axis {a} of the domain"), reason });
            }
        }
        let length = hi - lo;
        Ok(Domain { lo, hi, periodic, length, half_length: length * 0.5 })
    }

    /// The box `[lo, hi)`, periodic on every axis.
    pub fn periodic(lo: Vector<D>, hi: Vector<D>) -> Result<Self> {
        Self::new(lo, hi, [true; D])
    }

    /// The lower corner.
    pub fn lo(&self) -> &Vector<D> {
        &self.lo
    }

    /// The upper corner.
    pub fn hi(&self) -> &Vector<D> {
        &self.hi
    }

    /// The edge lengths `hi - lo`.
    pub fn length(&self) -> Vector<D> {
        self.length
    }

    /// True when `axis` is periodic.
    ///
    /// # Panics
    ///
    /// When `axis >= D`.
    pub fn is_periodic(&self, axis: usize) -> bool {
        self.periodic[axis]
    }

    /// The periodicity of every axis.
    pub fn periodic_axes(&self) -> [bool; D] {
        self.periodic
    }

    /// The shortest periodic image of a separation `d = x_i - x_j`: on each periodic axis of
    /// length `L` the component is brought into `[-L/2, L/2]` (robust for any `|d|`, also
    /// `|d| > L`); other axes are left as they are.
    #[inline(always)]
    pub fn min_image(&self, mut d: Vector<D>) -> Vector<D> {
        for a in 0..D {
            // Cheap test first: almost every pair is already its own nearest image, and the
            // others are one period away when both positions lie in the box.
            if self.periodic[a] && d[a].abs() > self.half_length[a] {
                let l = self.length[a];
                d[a] -= l.copysign(d[a]);
                if d[a].abs() > self.half_length[a] {
                    d[a] -= l * (d[a] / l).round();
                }
            }
        }
        d
    }

    /// [`min_image`](Self::min_image) in every lane, with its bits lane by lane: one period
    /// off in all lanes at once, a farther image (a lane still beyond half a period) lane by
    /// lane.
    #[inline(always)]
    pub fn min_image_lanes(&self, mut d: LaneVector<D>) -> LaneVector<D> {
        for a in 0..D {
            if !self.periodic[a] {
                continue;
            }
            let (l, half) = (self.length[a], Lanes::splat(self.half_length[a]));
            let c = d.0[a][0];
            let once = Lanes::select(c.abs().gt(half), c - Lanes::splat(l).copysign(c), c);
            d.0[a][0] = if once.abs().gt(half).any() {
                once.map(|x| if x.abs() > self.half_length[a] { x - l * (x / l).round() } else { x })
            } else {
                once
            };
        }
        d
    }

    /// The position brought into `[lo, hi)` on the periodic axes (any distance outside);
    /// non-periodic axes are left as they are.
    #[inline]
    pub fn wrap(&self, mut x: Vector<D>) -> Vector<D> {
        for a in 0..D {
            if self.periodic[a] {
                x[a] = self.wrap_axis(a, x[a]);
            }
        }
        x
    }

    /// One coordinate brought into `[lo, hi)` of a periodic axis.
    #[inline(always)]
    pub(crate) fn wrap_axis(&self, a: usize, v: f64) -> f64 {
        let (lo, hi) = (self.lo[a], self.hi[a]);
        if v >= lo && v < hi {
            return v;
        }
        let w = v - self.length[a] * ((v - lo) / self.length[a]).floor();
        // Rounding can land exactly on hi (for v just below lo) or a hair outside: clamp.
        if w >= hi || w < lo { lo } else { w }
    }

    /// The box as text, `[lo0, hi0] × [lo1, hi1]`, with `)` closing periodic axes.
    pub fn describe(&self) -> String {
        let mut s = String::new();
        for a in 0..D {
            if a > 0 {
                s.push_str(" × ");
            }
            let close = if self.periodic[a] { ')' } else { ']' };
            let _ = write!(s, "[{}, {}{close}", self.lo[a], self.hi[a]);
        }
        s
    }
}

/// A point as text, `(x0, x1, ...)`, for error messages.
pub(crate) fn describe_point<const D: usize>(x: &Vector<D>) -> String {
    let parts: Vec<String> = x.iter().map(|v| v.to_string()).collect();
    format!("({})", parts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Domain<2> {
        Domain::new(Vector::<2>::new(0.0, -1.0), Vector::<2>::new(2.0, 1.0), [true, false]).unwrap()
    }

    #[test]
    fn min_image_matches_nearest_of_all_images() {
        let dom = unit_box();
        for &dx in &[0.3, -0.3, 0.99, 1.01, -1.01, 2.5, -2.5, 7.9, -13.2, 0.0] {
            let d = dom.min_image(Vector::<2>::new(dx, 1.7));
            // Nearest image by search over many shifts.
            let best =
                (-10..=10).map(|k| dx + 2.0 * k as f64).min_by(|a: &f64, b: &f64| a.abs().total_cmp(&b.abs())).unwrap();
            assert!((d[0].abs() - best.abs()).abs() < 1e-12, "{dx}: {} vs {best}", d[0]);
            assert!(d[0].abs() <= 1.0 + 1e-12);
            assert_eq!(d[1], 1.7, "non-periodic axis untouched");
        }
    }

    #[test]
    fn min_image_lanes_has_the_scalar_bits() {
        let dom = unit_box();
        let cases = [0.3, -0.3, 0.99, 1.01, -1.01, 2.5, -2.5, 7.9, -13.2, 0.0, 1.0, -1.0];
        for chunk in cases.chunks(4) {
            let d = crate::lanes::LaneVector::<2>::build(|a, _| {
                crate::lanes::Lanes::build(|k| if a == 0 { chunk[k] } else { 1.7 * chunk[k] })
            });
            let lanes = dom.min_image_lanes(d);
            for (k, separation) in chunk.iter().enumerate() {
                assert_eq!(lanes.lane(k), dom.min_image(d.lane(k)), "{separation}");
            }
        }
    }

    #[test]
    fn wrap_brings_into_half_open_box() {
        let dom = unit_box();
        for &x in &[0.0, 1.999, 2.0, -1e-300, -0.5, 4.25, -7.75, 2.0 + 1e-15] {
            let w = dom.wrap(Vector::<2>::new(x, 3.0));
            assert!(w[0] >= 0.0 && w[0] < 2.0, "{x} -> {}", w[0]);
            let shift = (x - w[0]) / 2.0;
            assert!((shift - shift.round()).abs() < 1e-9, "{x} -> {}", w[0]);
            assert_eq!(w[1], 3.0);
        }
        assert_eq!(dom.wrap(Vector::<2>::new(2.0, 0.0))[0], 0.0);
    }

    #[test]
    fn bad_bounds_are_rejected() {
        let e = Domain::new(Vector::<2>::new(0.0, 1.0), Vector::<2>::new(1.0, 1.0), [false; 2]);
        assert_eq!(e.unwrap_err().to_string(), "axis 1 of the domain: lo = 1 must be below hi = 1");
        let e = Domain::periodic(Vector::<2>::new(f64::NAN, 0.0), Vector::<2>::new(1.0, 1.0));
        assert_eq!(e.unwrap_err().to_string(), "axis 0 of the domain: the bounds lo = NaN, hi = 1 must be finite");
    }

    #[test]
    fn describes_itself() {
        assert_eq!(unit_box().describe(), "[0, 2) × [-1, 1]");
        assert_eq!(describe_point(&Vector::<3>::new(0.5, -1.0, 2.25)), "(0.5, -1, 2.25)");
    }
}
