//! Regularised models (survey §2.5): the particles move with a smoothed velocity, and the
//! momentum equation takes the term that keeps the particle Lagrangian's conservation.
//!
//! SPH-ε (Monaghan 2011, doi:10.1016/j.euromechflu.2011.04.002; 2017,
//! doi:10.1016/j.euromechflu.2017.03.011) is two groups: [`SmoothedVelocity`] before the rates
//! (v̂ − v of (2.117), the smoothing velocity), then [`SmoothingRates`] fused with the
//! scheme's continuity and momentum (the smoothing stress of (2.118) and the continuity at
//! v̂); the integrator moves the particles with v plus the smoothing velocity, v̂ (2.120).

//!
//! SPH-α (Monaghan 2002, doi:10.1046/j.1365-8711.2002.05678.x) is the same with v̂ implicit:
//! [`ImplicitSmoothing`] iterated to convergence, then [`SmoothingRates`] with the stress of
//! v̂_ij.

mod implicit_smoothing;
mod smoothed_velocity;
mod smoothing_rates;

pub use implicit_smoothing::ImplicitSmoothing;
pub use smoothed_velocity::SmoothedVelocity;
pub use smoothing_rates::{SmoothingRates, StressVelocity};
