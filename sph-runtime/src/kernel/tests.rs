//! Checks shared by every kernel, in 1D, 2D and 3D: normalisation by lattice quadrature,
//! vanishing gradient sums, dW/dr and ∇W against finite differences of W, support, sign and
//! monotonicity, and values against an independent computation. `kernel_tests!` gives each
//! kernel one module of tests (`kernel::tests::cubic_spline::normalised_3d`, ...).

use super::*;
use crate::with_kernel;

/// The smoothing length of the tests: not 1, so that a wrong power of h shows.
const H: f64 = 0.7;

/// Calls `f` at (i + offset) Δx for every integer vector i in [lo, hi]^D.
fn for_each_lattice_point<const D: usize>(lo: i64, hi: i64, dx: f64, offset: &Vector<D>, mut f: impl FnMut(Vector<D>)) {
    let mut index = [lo; D];
    loop {
        f(Vector::<D>::from_fn(|k, _| (index[k] as f64 + offset[k]) * dx));
        let mut k = 0;
        loop {
            if k == D {
                return;
            }
            index[k] += 1;
            if index[k] <= hi {
                break;
            }
            index[k] = lo;
            k += 1;
        }
    }
}

/// A small deterministic generator of numbers in [0, 1) (SplitMix64).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A scale of |dW/dr| for absolute tolerances: W(0)/h.
fn derivative_scale<const D: usize, K: Kernel<D>>(kernel: K) -> f64 {
    kernel.value(0.0, H) / H
}

/// ∫ W dV by the midpoint rule on cells of side h/`cells_per_h`: the cell centres
/// (i + 1/2) Δx of one orthant, times 2^D by symmetry.
fn assert_normalised<const D: usize, K: Kernel<D>>(kernel: K, cells_per_h: f64) {
    let dx = H / cells_per_h;
    let n = (kernel.support(H) / dx).ceil() as i64;
    let mut sum = 0.0;
    for_each_lattice_point::<D>(0, n, dx, &Vector::repeat(0.5), |x| {
        sum += kernel.value(x.norm(), H);
    });
    let integral = sum * dx.powi(D as i32) * f64::from(1u32 << D);
    assert!((integral - 1.0).abs() < 1e-6, "{} in {D}D: ∫ W dV = {integral} at Δx = h/{cells_per_h}", K::NAME);
}

/// |Σ_j V_j ∇W_ij| / Σ_j V_j |∇W_ij| for particle i at `offset` Δx among particles j on the
/// lattice of spacing Δx = h/`cells_per_h` (V_j = Δxᴰ).
fn relative_gradient_sum<const D: usize, K: Kernel<D>>(kernel: K, cells_per_h: f64, offset: [f64; 3]) -> f64 {
    let dx = H / cells_per_h;
    let n = (kernel.support(H) / dx).ceil() as i64 + 1;
    let xi = Vector::<D>::from_fn(|k, _| offset[k] * dx);
    let mut sum = Vector::<D>::zeros();
    let mut sum_abs = 0.0;
    for_each_lattice_point::<D>(-n, n, dx, &Vector::zeros(), |xj| {
        let xij = xi - xj;
        let grad = kernel.gradient(&xij, xij.norm(), H);
        sum += grad;
        sum_abs += grad.norm();
    });
    assert!(sum_abs > 0.0, "{} in {D}D: no neighbours", K::NAME);
    sum.norm() / sum_abs
}

/// On a lattice point the neighbours pair off, x_j and 2x_i - x_j, and the sum is zero to
/// round-off, at the usual spacing h = 1.3 Δx and at a fine one.
fn assert_gradient_sum_vanishes_on_lattice<const D: usize, K: Kernel<D>>(kernel: K) {
    for cells_per_h in [1.3, 10.0] {
        let rel = relative_gradient_sum::<D, K>(kernel, cells_per_h, [0.0; 3]);
        assert!(rel < 1e-14, "{} in {D}D, h/Δx = {cells_per_h}: {rel:e}", K::NAME);
    }
}

/// Off a lattice point the sum is the lattice quadrature of ∫ ∇W dV = 0: not zero to
/// round-off but to the quadrature error, which falls fast with Δx (at h = 1.3 Δx it is
/// 10⁻⁴-10⁻² of Σ V |∇W|, depending on the kernel); checked at a fine spacing.
fn assert_gradient_sum_small_off_lattice<const D: usize, K: Kernel<D>>(kernel: K, cells_per_h: f64) {
    let rel = relative_gradient_sum::<D, K>(kernel, cells_per_h, [0.31, 0.17, 0.43]);
    assert!(rel < 1e-5, "{} in {D}D, h/Δx = {cells_per_h}: {rel:e}", K::NAME);
}

/// Central difference of `value` with step δ = 10⁻⁵ h, at r ± δ.
fn central_difference<const D: usize, K: Kernel<D>>(kernel: K, r: f64) -> f64 {
    let delta = 1e-5 * H;
    (kernel.value(r + delta, H) - kernel.value(r - delta, H)) / (2.0 * delta)
}

/// dW/dr against central differences at 2000 radii in (0, support), relative 10⁻⁶ (with an
/// absolute floor of 10⁻⁹ W(0)/h where dW/dr itself goes to zero, at 0 and at the support).
fn assert_dwdr_matches_finite_differences<const D: usize, K: Kernel<D>>(kernel: K) {
    let support = kernel.support(H);
    let floor = 1e-9 * derivative_scale::<D, K>(kernel);
    let n = 2000;
    for i in 0..n {
        let r = support * (i as f64 + 0.5) / n as f64;
        let exact = kernel.dwdr(r, H);
        let numeric = central_difference::<D, K>(kernel, r);
        assert!(
            (exact - numeric).abs() <= 1e-6 * exact.abs() + floor,
            "{} in {D}D at r/h = {}: dW/dr = {exact}, finite difference {numeric}",
            K::NAME,
            r / H
        );
    }
}

/// ∇W against central differences of W(|x|) in each coordinate, at 500 points x spread
/// over the support, relative 10⁻⁶ of |∇W| (with the same floor).
fn assert_gradient_matches_finite_differences<const D: usize, K: Kernel<D>>(kernel: K) {
    let support = kernel.support(H);
    let floor = 1e-9 * derivative_scale::<D, K>(kernel);
    let delta = 1e-5 * H;
    let mut uniform = Uniform(D as u64);
    for _ in 0..500 {
        let direction = Vector::<D>::from_fn(|_, _| uniform.next() - 0.5).normalize();
        let x = direction * (support * (0.001 + 0.998 * uniform.next()));
        let exact = kernel.gradient(&x, x.norm(), H);
        let numeric = Vector::<D>::from_fn(|k, _| {
            let mut step = Vector::<D>::zeros();
            step[k] = delta;
            (kernel.value((x + step).norm(), H) - kernel.value((x - step).norm(), H)) / (2.0 * delta)
        });
        assert!(
            (exact - numeric).norm() <= 1e-6 * exact.norm() + floor,
            "{} in {D}D at x/h = {:?}: ∇W = {exact:?}, finite difference {numeric:?}",
            K::NAME,
            (x / H).as_slice()
        );
    }
}

/// W, dW/dr and ∇W are exactly zero at the support radius and beyond, for several h (where
/// r/h rounds below the radius scale, too), and W ≥ 0 just inside.
fn assert_zero_at_and_beyond_support<const D: usize, K: Kernel<D>>(kernel: K) {
    for h in [0.1, 0.3, 0.7, 1.0, 1.1, 2.9] {
        let support = kernel.support(h);
        assert_eq!(kernel.value(support, h), 0.0, "{} in {D}D, h = {h}", K::NAME);
        assert_eq!(kernel.dwdr(support, h), 0.0, "{} in {D}D, h = {h}", K::NAME);
        let inside = support.next_down();
        assert!(kernel.value(inside, h) >= 0.0, "{} in {D}D, h = {h}", K::NAME);
        assert!(kernel.dwdr(inside, h) <= 0.0, "{} in {D}D, h = {h}", K::NAME);
    }
    let support = kernel.support(H);
    for r in [support, support * (1.0 + 1e-15), 1.5 * support, 1e3 * support, f64::INFINITY] {
        assert_eq!(kernel.value(r, H), 0.0, "{} in {D}D: W at r = {r}", K::NAME);
        assert_eq!(kernel.dwdr(r, H), 0.0, "{} in {D}D: dW/dr at r = {r}", K::NAME);
    }
    let x = Vector::<D>::repeat(support);
    assert_eq!(kernel.gradient(&x, x.norm(), H), Vector::<D>::zeros());
}

/// W(0) > 0, dW/dr(0) = 0, ∇W(0) = 0, and on 10⁴ radii up to the support W ≥ 0, W
/// non-increasing and dW/dr ≤ 0.
fn assert_positive_and_decreasing<const D: usize, K: Kernel<D>>(kernel: K) {
    let support = kernel.support(H);
    assert!(kernel.value(0.0, H) > 0.0);
    assert!(kernel.dwdr(0.0, H).abs() <= 1e-14 * derivative_scale::<D, K>(kernel));
    assert_eq!(kernel.gradient(&Vector::<D>::zeros(), 0.0, H), Vector::<D>::zeros());
    let n = 10_000;
    let mut previous = kernel.value(0.0, H);
    for i in 1..=n {
        let r = support * i as f64 / n as f64;
        let w = kernel.value(r, H);
        assert!(w >= 0.0, "{} in {D}D: W({r}) = {w}", K::NAME);
        assert!(w <= previous, "{} in {D}D: W increases at r = {r}", K::NAME);
        assert!(kernel.dwdr(r, H) <= 0.0, "{} in {D}D: dW/dr > 0 at r = {r}", K::NAME);
        previous = w;
    }
}

/// The lane forms give, lane by lane, the scalar forms' bits: at radii inside and beyond the
/// support, at r = 0, with h per lane.
fn assert_lanes_are_the_scalar_bits<const D: usize, K: Kernel<D>>(kernel: K) {
    use crate::lanes::{LaneVector, Lanes};
    let direction = Vector::<D>::from_iterator([0.48, 0.6, 0.64].into_iter().take(D)).normalize();
    for step in 0..60 {
        let r = Lanes::build(|k| (step * 4 + k) as f64 * 0.013 * H);
        let h = Lanes::build(|k| H * (1.0 + 0.1 * k as f64));
        let inv_h = h.recip();
        let x = LaneVector::<D>::build(|a, _| r * direction[a]);
        let (w, dw, grad) =
            (kernel.value_lanes(r, h, inv_h), kernel.dwdr_lanes(r, h, inv_h), kernel.gradient_lanes(&x, r, h, inv_h));
        for k in 0..4 {
            let (rk, hk) = (r[k], h[k]);
            assert_eq!(w[k].to_bits(), kernel.value_inv_h(rk, hk, 1.0 / hk).to_bits(), "{} W({rk})", K::NAME);
            assert_eq!(dw[k].to_bits(), kernel.dwdr_inv_h(rk, hk, 1.0 / hk).to_bits(), "{} dW/dr({rk})", K::NAME);
            assert_eq!(grad.lane(k), kernel.gradient_inv_h(&x.lane(k), rk, hk, 1.0 / hk), "{} ∇W({rk})", K::NAME);
        }
    }
}

/// One module of tests per kernel; the numbers are the cells per h of the normalisation
/// quadrature in 1D, 2D and 3D and of the off-lattice gradient sums in 2D and 3D.
macro_rules! kernel_tests {
    ($($module:ident: $kernel:expr, normalised $n1:expr, $n2:expr, $n3:expr;)*) => {$(
        mod $module {
            use super::*;

            #[test]
            fn lanes_are_the_scalar_bits() {
                assert_lanes_are_the_scalar_bits::<1, _>($kernel);
                assert_lanes_are_the_scalar_bits::<2, _>($kernel);
                assert_lanes_are_the_scalar_bits::<3, _>($kernel);
            }

            #[test]
            fn normalised_1d() {
                assert_normalised::<1, _>($kernel, $n1);
            }

            #[test]
            fn normalised_2d() {
                assert_normalised::<2, _>($kernel, $n2);
            }

            #[test]
            fn normalised_3d() {
                assert_normalised::<3, _>($kernel, $n3);
            }

            #[test]
            fn gradient_sum_vanishes_on_lattice() {
                assert_gradient_sum_vanishes_on_lattice::<1, _>($kernel);
                assert_gradient_sum_vanishes_on_lattice::<2, _>($kernel);
                assert_gradient_sum_vanishes_on_lattice::<3, _>($kernel);
            }

            #[test]
            fn gradient_sum_small_off_lattice() {
                assert_gradient_sum_small_off_lattice::<1, _>($kernel, 20.0);
                assert_gradient_sum_small_off_lattice::<2, _>($kernel, 20.0);
                assert_gradient_sum_small_off_lattice::<3, _>($kernel, 10.0);
            }

            #[test]
            fn dwdr_matches_finite_differences() {
                assert_dwdr_matches_finite_differences::<1, _>($kernel);
                assert_dwdr_matches_finite_differences::<2, _>($kernel);
                assert_dwdr_matches_finite_differences::<3, _>($kernel);
            }

            #[test]
            fn gradient_matches_finite_differences() {
                assert_gradient_matches_finite_differences::<1, _>($kernel);
                assert_gradient_matches_finite_differences::<2, _>($kernel);
                assert_gradient_matches_finite_differences::<3, _>($kernel);
            }

            #[test]
            fn zero_at_and_beyond_support() {
                assert_zero_at_and_beyond_support::<1, _>($kernel);
                assert_zero_at_and_beyond_support::<2, _>($kernel);
                assert_zero_at_and_beyond_support::<3, _>($kernel);
            }

            #[test]
            fn positive_and_decreasing() {
                assert_positive_and_decreasing::<1, _>($kernel);
                assert_positive_and_decreasing::<2, _>($kernel);
                assert_positive_and_decreasing::<3, _>($kernel);
            }
        }
    )*};
}

// The truncated Gaussian jumps by ~10⁻⁴ W(0) at 3h; the lattice quadrature of that jump
// converges slowly (≈5·10⁻⁷ at h/20 in 3D), so it gets twice the resolution.
kernel_tests! {
    cubic_spline: CubicSpline, normalised 100.0, 40.0, 20.0;
    quintic_spline: QuinticSpline, normalised 100.0, 40.0, 20.0;
    wendland_c2: WendlandC2, normalised 100.0, 40.0, 20.0;
    wendland_c4: WendlandC4, normalised 100.0, 40.0, 20.0;
    wendland_c6: WendlandC6, normalised 100.0, 40.0, 20.0;
    gaussian: Gaussian, normalised 200.0, 80.0, 40.0;
}

/// W(q, h = 1) computed independently (with sympy, from the literature forms and exact
/// normalisation integrals; the Wendland forms from Wendland's recursion), by dimension.
const REFERENCE_VALUES: [(usize, KernelKind, f64, f64); 42] = {
    use KernelKind::*;
    [
        (1, CubicSpline, 0.5, 0.4791666666666667),
        (1, CubicSpline, 1.5, 0.020833333333333332),
        (1, QuinticSpline, 0.5, 0.4380208333333333),
        (1, QuinticSpline, 1.5, 0.06171875),
        (1, QuinticSpline, 2.5, 0.00026041666666666666),
        (1, WendlandC2, 0.5, 0.46142578125),
        (1, WendlandC2, 1.5, 0.03173828125),
        (1, WendlandC4, 0.5, 0.48944091796875),
        (1, WendlandC4, 1.5, 0.00677490234375),
        (1, WendlandC6, 0.5, 0.48932142555713654),
        (1, WendlandC6, 1.5, 0.0013530999422073364),
        (1, Gaussian, 0.5, 0.43940099605410693),
        (1, Gaussian, 1.5, 0.05946645825543229),
        (1, Gaussian, 2.5, 0.0010891661753984834),
        (2, CubicSpline, 0.5, 0.32683604384942794),
        (2, CubicSpline, 1.5, 0.014210262776062084),
        (2, QuinticSpline, 0.5, 0.2450170371291809),
        (2, QuinticSpline, 1.5, 0.03452380368585962),
        (2, QuinticSpline, 2.5, 0.00014567005774624312),
        (2, WendlandC2, 0.5, 0.3525033309886901),
        (2, WendlandC2, 1.5, 0.008703785950338026),
        (2, WendlandC4, 0.5, 0.4116145201416484),
        (2, WendlandC4, 1.5, 0.0021091624156999375),
        (2, WendlandC6, 0.5, 0.44940907919152095),
        (2, WendlandC6, 1.5, 0.0004676402851735397),
        (2, Gaussian, 0.5, 0.24793058568431234),
        (2, Gaussian, 1.5, 0.03355375603660568),
        (2, Gaussian, 2.5, 0.0006145584789271543),
        (3, CubicSpline, 0.5, 0.22878523069459955),
        (3, CubicSpline, 1.5, 0.009947183943243459),
        (3, QuinticSpline, 0.5, 0.13942636160446248),
        (3, QuinticSpline, 1.5, 0.019645688287905833),
        (3, QuinticSpline, 2.5, 8.289319952702882e-05),
        (3, WendlandC2, 0.5, 0.2643774982415175),
        (3, WendlandC2, 1.5, 0.006527839462753519),
        (3, WendlandC4, 0.5, 0.3537312282467291),
        (3, WendlandC4, 1.5, 0.0018125614509921337),
        (3, WendlandC6, 0.5, 0.4300985328200103),
        (3, WendlandC6, 1.5, 0.00044754636666998913),
        (3, Gaussian, 0.5, 0.1399241369236694),
        (3, Gaussian, 1.5, 0.018936672702203373),
        (3, Gaussian, 2.5, 0.00034683725896770705),
    ]
};

/// W(q h, h) = h⁻ᴰ W(q, 1) for the reference table, at h = 0.7.
fn value_in<const D: usize>(kind: KernelKind, q: f64) -> f64 {
    with_kernel!(kind, |k| Kernel::<D>::value(&k, q * H, H) * H.powi(D as i32))
}

#[test]
fn values_match_independent_reference() {
    for (dim, kind, q, expected) in REFERENCE_VALUES {
        let value = match dim {
            1 => value_in::<1>(kind, q),
            2 => value_in::<2>(kind, q),
            _ => value_in::<3>(kind, q),
        };
        assert!(
            (value - expected).abs() <= 1e-13 * expected,
            "{kind} in {dim}D at q = {q}: {value}, expected {expected}"
        );
    }
}
