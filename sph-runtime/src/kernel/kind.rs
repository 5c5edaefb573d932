//! The kernel chosen at run time, by name, and [`with_kernel!`](crate::with_kernel) to
//! monomorphise code over it.

use std::fmt;
use std::str::FromStr;

use super::Kernel;
use crate::error::SphError;

/// Which smoothing kernel to use, as chosen at run time (from a command line or a file).
///
/// The kernels themselves are zero-sized types so that code generic over `K: Kernel<D>` is
/// compiled once per kernel; [`with_kernel!`](crate::with_kernel) turns a `KernelKind` into
/// such a value. The text form is each kernel's [`Kernel::NAME`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum KernelKind {
    /// [`CubicSpline`](super::CubicSpline), `cubic`, support 2h.
    CubicSpline,
    /// [`QuinticSpline`](super::QuinticSpline), `quintic`, support 3h.
    QuinticSpline,
    /// [`WendlandC2`](super::WendlandC2), `wendland-c2`, support 2h.
    WendlandC2,
    /// [`WendlandC4`](super::WendlandC4), `wendland-c4`, support 2h.
    WendlandC4,
    /// [`WendlandC6`](super::WendlandC6), `wendland-c6`, support 2h.
    WendlandC6,
    /// [`Gaussian`](super::Gaussian), `gaussian`, truncated at 3h.
    Gaussian,
}

/// The name of a kernel; the same in every dimension.
fn name_of<K: Kernel<3>>(_kernel: K) -> &'static str {
    K::NAME
}

impl KernelKind {
    /// Every kernel, in the order of the enum.
    pub const ALL: [KernelKind; 6] = [
        KernelKind::CubicSpline,
        KernelKind::QuinticSpline,
        KernelKind::WendlandC2,
        KernelKind::WendlandC4,
        KernelKind::WendlandC6,
        KernelKind::Gaussian,
    ];

    /// The kernel's [`Kernel::NAME`] (`cubic`, `quintic`, `wendland-c2`, ...).
    pub fn name(self) -> &'static str {
        crate::with_kernel!(self, |k| name_of(k))
    }

    /// The support radius in units of h, as [`Kernel::radius_scale`].
    pub fn radius_scale(self) -> f64 {
        crate::with_kernel!(self, |k| Kernel::<3>::radius_scale(&k))
    }

    /// The accepted names, comma separated, for messages.
    fn allowed_names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }
}

impl fmt::Display for KernelKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for KernelKind {
    type Err = SphError;

    /// Parses a kernel's [`Kernel::NAME`]; anything else is a [`SphError::BadSetting`] that
    /// lists the accepted names.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL.into_iter().find(|kind| kind.name() == s).ok_or_else(|| SphError::BadSetting {
            what: "kernel".to_string(),
            reason: format!("unknown kernel `{s}`; the kernels are: {}", Self::allowed_names()),
        })
    }
}

/// Evaluates an expression with a concrete kernel value chosen by a [`KernelKind`].
///
/// `with_kernel!(kind, |k| expr)` matches on `kind` and evaluates `expr` with `k` bound to
/// the zero-sized kernel ([`CubicSpline`](crate::kernel::CubicSpline), ...), so that `expr`
/// (typically a call of a function generic over `K: Kernel<D>`) is compiled once per kernel
/// and the hot loops inside it call the kernel directly, with no dynamic dispatch. Every arm
/// must give `expr` the same type.
///
/// ```
/// use sph_runtime::{Kernel, KernelKind, with_kernel};
///
/// /// The density of a particle with one neighbour, in 2D.
/// fn density<K: Kernel<2>>(kernel: K, r: f64, h: f64) -> f64 {
///     kernel.value(0.0, h) + kernel.value(r, h)
/// }
///
/// let kind: KernelKind = "wendland-c2".parse().unwrap();
/// let rho = with_kernel!(kind, |k| density(k, 0.5, 1.0));
/// assert_eq!(rho, density(sph_runtime::kernel::WendlandC2, 0.5, 1.0));
/// ```
#[macro_export]
macro_rules! with_kernel {
    ($kind:expr, |$k:ident| $body:expr $(,)?) => {
        match $kind {
            $crate::kernel::KernelKind::CubicSpline => {
                let $k = $crate::kernel::CubicSpline;
                $body
            }
            $crate::kernel::KernelKind::QuinticSpline => {
                let $k = $crate::kernel::QuinticSpline;
                $body
            }
            $crate::kernel::KernelKind::WendlandC2 => {
                let $k = $crate::kernel::WendlandC2;
                $body
            }
            $crate::kernel::KernelKind::WendlandC4 => {
                let $k = $crate::kernel::WendlandC4;
                $body
            }
            $crate::kernel::KernelKind::WendlandC6 => {
                let $k = $crate::kernel::WendlandC6;
                $body
            }
            $crate::kernel::KernelKind::Gaussian => {
                let $k = $crate::kernel::Gaussian;
                $body
            }
        }
    };
}

/// As [`with_kernel!`], but compiles `expr` twice only: with `k` the
/// [`QuinticSpline`](crate::kernel::QuinticSpline), the default kernel, and with `k` an
/// [`AnyKernel`](crate::kernel::AnyKernel) for every other kind (the same bits, a predicted
/// branch per kernel evaluation). For code compiled for many schemes and models, where six
/// copies each would dominate the build.
///
/// ```
/// use sph_runtime::{Kernel, KernelKind, with_kernel_or_any};
///
/// fn support<K: Kernel<2>>(kernel: K, h: f64) -> f64 {
///     kernel.support(h)
/// }
///
/// assert_eq!(with_kernel_or_any!(KernelKind::Gaussian, |k| support(k, 1.0)), 3.0);
/// assert_eq!(with_kernel_or_any!(KernelKind::WendlandC2, |k| support(k, 1.0)), 2.0);
/// ```
#[macro_export]
macro_rules! with_kernel_or_any {
    ($kind:expr, |$k:ident| $body:expr $(,)?) => {
        match $kind {
            $crate::kernel::KernelKind::QuinticSpline => {
                let $k = $crate::kernel::QuinticSpline;
                $body
            }
            other => {
                let $k = $crate::kernel::AnyKernel(other);
                $body
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{CubicSpline, Gaussian, QuinticSpline, WendlandC2, WendlandC4, WendlandC6};
    use crate::types::Vector;

    #[test]
    fn names_are_the_kernels_names() {
        let names = KernelKind::ALL.map(KernelKind::name);
        assert_eq!(names, ["cubic", "quintic", "wendland-c2", "wendland-c4", "wendland-c6", "gaussian"]);
        assert_eq!(KernelKind::CubicSpline.name(), <CubicSpline as Kernel<2>>::NAME);
        assert_eq!(KernelKind::QuinticSpline.name(), <QuinticSpline as Kernel<2>>::NAME);
        assert_eq!(KernelKind::WendlandC2.name(), <WendlandC2 as Kernel<2>>::NAME);
        assert_eq!(KernelKind::WendlandC4.name(), <WendlandC4 as Kernel<2>>::NAME);
        assert_eq!(KernelKind::WendlandC6.name(), <WendlandC6 as Kernel<2>>::NAME);
        assert_eq!(KernelKind::Gaussian.name(), <Gaussian as Kernel<2>>::NAME);
    }

    #[test]
    fn display_and_from_str_round_trip() {
        for kind in KernelKind::ALL {
            let text = kind.to_string();
            assert_eq!(text, kind.name());
            assert_eq!(text.parse::<KernelKind>(), Ok(kind));
        }
    }

    #[test]
    fn unknown_name_lists_the_allowed_names() {
        for bad in ["cubic-spline", "Cubic", "", "wendland"] {
            let err = bad.parse::<KernelKind>().unwrap_err();
            assert_eq!(
                err.to_string(),
                format!(
                    "kernel: unknown kernel `{bad}`; the kernels are: \
                     cubic, quintic, wendland-c2, wendland-c4, wendland-c6, gaussian"
                )
            );
        }
    }

    #[test]
    fn radius_scales() {
        let scales = KernelKind::ALL.map(KernelKind::radius_scale);
        assert_eq!(scales, [2.0, 3.0, 2.0, 2.0, 2.0, 3.0]);
    }

    /// W, dW/dr, ∇W and the support of `kernel` at a few points.
    fn samples_of<const D: usize, K: Kernel<D>>(kernel: K) -> Vec<f64> {
        let h = 0.8;
        let mut out = Vec::new();
        for i in 0..40 {
            let r = 0.08 * i as f64;
            let xij = Vector::<D>::from_fn(|k, _| r / (k + 1) as f64);
            out.push(kernel.value(r, h));
            out.push(kernel.dwdr(r, h));
            out.extend(kernel.gradient(&xij, xij.norm(), h).iter());
            out.push(kernel.support(h));
        }
        out
    }

    /// The samples of the kernel of `kind`, through the macro.
    fn via_macro<const D: usize>(kind: KernelKind) -> Vec<f64> {
        crate::with_kernel!(kind, |k| samples_of::<D, _>(k))
    }

    /// The samples of the kernel of `kind`, with the kernel type named by hand.
    fn via_match<const D: usize>(kind: KernelKind) -> Vec<f64> {
        match kind {
            KernelKind::CubicSpline => samples_of::<D, _>(CubicSpline),
            KernelKind::QuinticSpline => samples_of::<D, _>(QuinticSpline),
            KernelKind::WendlandC2 => samples_of::<D, _>(WendlandC2),
            KernelKind::WendlandC4 => samples_of::<D, _>(WendlandC4),
            KernelKind::WendlandC6 => samples_of::<D, _>(WendlandC6),
            KernelKind::Gaussian => samples_of::<D, _>(Gaussian),
        }
    }

    #[test]
    fn with_kernel_gives_the_direct_kernel() {
        for kind in KernelKind::ALL {
            assert_eq!(via_macro::<1>(kind), via_match::<1>(kind), "{kind} in 1D");
            assert_eq!(via_macro::<2>(kind), via_match::<2>(kind), "{kind} in 2D");
            assert_eq!(via_macro::<3>(kind), via_match::<3>(kind), "{kind} in 3D");
        }
    }

    #[test]
    fn with_kernel_binds_distinct_kernels() {
        // The value at the origin differs between every pair of kernels, so a macro arm
        // bound to the wrong kernel would show.
        let w0 = KernelKind::ALL.map(|kind| crate::with_kernel!(kind, |k| Kernel::<3>::value(&k, 0.0, 1.0)));
        for i in 0..w0.len() {
            for j in 0..i {
                assert_ne!(w0[i], w0[j], "{} and {}", KernelKind::ALL[i], KernelKind::ALL[j]);
            }
        }
    }
}
