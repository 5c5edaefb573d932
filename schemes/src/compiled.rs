//! Every built-in scheme with every kernel and every built-in model, compiled once, here, for
//! 2D and 3D.
//!
//! [`build`](crate::build) is generic, so each crate that calls it with a kernel type
//! compiles its own copy of all the schemes it can reach (release builds share no generic
//! code between crates). A program that picks the scheme, kernel and model at run time
//! reaches every scheme × 6 kernels × its models, and compiling that for two dimensions, and
//! again for its unit tests, doubled the build. [`build_named`] takes the kernel as a value
//! and calls into the copies compiled in this crate: the caller compiles none. And each
//! scheme is compiled with two kernels only ([`with_kernel_or_any!`]): the quintic spline,
//! every case's default, and [`AnyKernel`](sph_runtime::kernel::AnyKernel) for the other
//! five (same bits; a branch per kernel evaluation). With six copies this crate was most of
//! the build (the figures are in `docs/ARCHITECTURE.md`).

use sph_runtime::KernelKind;
use sph_runtime::dsl::Stage;
use sph_runtime::solver::Scheme;
use sph_runtime::with_kernel_or_any;

use crate::{FluidParameters, SchemeName, Turbulence, VorticityCorrection};

/// The dimension `D` as a type, for [`Compiled`].
pub struct Dim<const D: usize>;

/// The dimensions whose built-in schemes this crate compiles: 2 and 3.
pub trait Compiled<const D: usize> {
    /// The scheme `name` with the kernel `kernel` and the built-in model `turbulence`, if any.
    fn build(name: SchemeName, p: &FluidParameters, kernel: KernelKind, turbulence: Option<&Turbulence>) -> Scheme<D>;

    /// The after-step stages of `correction` with the kernel `kernel`.
    fn vorticity_correction(
        correction: &VorticityCorrection,
        p: &FluidParameters,
        kernel: KernelKind,
    ) -> Vec<Box<dyn Stage<D>>>;
}

impl Compiled<2> for Dim<2> {
    #[inline(never)]
    fn build(name: SchemeName, p: &FluidParameters, kernel: KernelKind, turbulence: Option<&Turbulence>) -> Scheme<2> {
        with_kernel_or_any!(kernel, |k| crate::build::<2, _>(name, p, k, turbulence))
    }

    #[inline(never)]
    fn vorticity_correction(
        correction: &VorticityCorrection,
        p: &FluidParameters,
        kernel: KernelKind,
    ) -> Vec<Box<dyn Stage<2>>> {
        correction.stages_named::<2>(p, kernel)
    }
}

impl Compiled<3> for Dim<3> {
    #[inline(never)]
    fn build(name: SchemeName, p: &FluidParameters, kernel: KernelKind, turbulence: Option<&Turbulence>) -> Scheme<3> {
        with_kernel_or_any!(kernel, |k| crate::build::<3, _>(name, p, k, turbulence))
    }

    #[inline(never)]
    fn vorticity_correction(
        correction: &VorticityCorrection,
        p: &FluidParameters,
        kernel: KernelKind,
    ) -> Vec<Box<dyn Stage<3>>> {
        correction.stages_named::<3>(p, kernel)
    }
}

/// The scheme `name` with the kernel named by `kernel` and the built-in model `turbulence`,
/// if any, from the copies compiled in this crate (check the pair first with
/// [`check`](crate::check)). What a program that chooses at run time calls.
pub fn build_named<const D: usize>(
    name: SchemeName,
    p: &FluidParameters,
    kernel: KernelKind,
    turbulence: Option<&Turbulence>,
) -> Scheme<D>
where
    Dim<D>: Compiled<D>,
{
    <Dim<D> as Compiled<D>>::build(name, p, kernel, turbulence)
}
