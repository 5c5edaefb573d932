//! Several neighbours at once: the lane types the generated pair loops evaluate a chunk of
//! [`LANES`] neighbours of a destination with.
//!
//! `#[equation]` emits, beside each pair body as written, the same body over lane types:
//! `f64` becomes [`Lanes`], `Vector<D>` [`LaneVector`], `Tensor<D>` [`LaneTensor`], and the
//! equation's constants (`self.c0`) are broadcast ([`splat`]). A group whose pair bodies all
//! have such a twin traverses each destination's neighbours [`LANES`] at a time (the source
//! columns gathered into lanes, the pair quantities and every body computed lane-wise, the
//! destination's sums reduced over the lanes at the end in a fixed order), the last
//! `len % LANES` neighbours one by one. [`Real`] and [`PairVector`] let a helper of the pair
//! bodies (the [`terms`](crate::terms)) take either kind of value.
//!
//! The types are arrays operated on lane by lane in straight-line code, which the compiler
//! turns into packed instructions: four lanes of `f64` fill an AVX register (the workspace
//! builds for the machine's own CPU, `.cargo/config.toml`), two SSE2 registers otherwise.

mod branch;
mod matrix;
mod real;
mod scalar;

pub use branch::{Masked, ge, gt, le, lt, masked};
pub use matrix::{LaneMatrix, LaneTensor, LaneVector};
pub use real::{LaneValue, PairVector, Real, splat};
pub use scalar::{Lanes, Mask};

/// Neighbours evaluated at once.
pub const LANES: usize = 4;
