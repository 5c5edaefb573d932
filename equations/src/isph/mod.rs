//! The equations of incompressible SPH's projection (Cummins & Rudman 1999,
//! doi:10.1006/jcph.1999.6246; Shao & Lo 2003, doi:10.1016/S0309-1708(03)00030-7; survey
//! §2.2.1): the predictor's sum starts from zero, the divergence of the predicted velocity
//! (the divergence-free right-hand side of the pressure equation), the pressure gradient of
//! the correction and the correction itself. The pressure equation is solved by the scheme's
//! own stage (a matrix, not a sweep).

mod correction;
mod divergence;

pub use correction::{ProjectVelocity, ResetAcceleration, ShiftWithVelocity, SurfacePressureForce};
pub use divergence::{VelocityDivergence, WallVelocityDivergence};
