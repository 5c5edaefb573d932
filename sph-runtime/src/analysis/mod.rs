//! Turbulence analysis (survey §3.2): particle-to-grid interpolation, energy spectra and their
//! slopes, finite-time Lyapunov exponents, time series of flow diagnostics, and values at
//! chosen points ([`probe`]).
//!
//! Grids store vector fields one array per component, x fastest ([`grid`]).

// Numerical code here indexes components by axis (`v[a]`, `n[a]`), as the formulas do.
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is deliberate: it also rejects NaN, which `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod biot_savart;
pub mod diagnostics;
pub mod fft;
pub mod fit;
pub mod ftle;
pub mod gradient;
pub mod grid;
pub mod interpolate;
pub mod mesh;
pub mod probe;
pub mod rescale;
pub mod spectrum;
pub mod stream_function;
pub mod synthetic;

pub use fit::{SlopeFit, fit_slope};
pub use grid::{Grid, ScalarField, VectorField};
pub use rescale::rescaled_to_spectrum;
pub use spectrum::{EnergySpectrum, SpectrumAnalyser, energy_spectrum, kernel_wavenumber};
pub use synthetic::{SyntheticField, SyntheticSpec, jittered_lattice};
