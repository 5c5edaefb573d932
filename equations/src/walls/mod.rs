//! Solid walls as particle sets (Adami, Hu & Adams 2012, doi:10.1016/j.jcp.2012.05.005, the
//! generalized wall boundary condition): each wall particle gets from the fluid around it a
//! pressure that balances the body force and its own acceleration ([`AdamiWallPressure`],
//! over the kernel weights of [`WallWeight`]), a density from it ([`InverseTaitEquationOfState`],
//! [`InverseLinearEquationOfState`]; constant in EDAC and TVF) and, for no slip, a ghost
//! velocity that the fluid's viscous term sees ([`AdamiGhostVelocity`], [`MorrisWallViscosity`],
//! [`TvfWallViscosity`]). The fluid's other terms (continuity, pressure gradient, EDAC's
//! pressure equation) take the walls as sources with their extrapolated pressure and their own
//! (prescribed) velocity, as TrixiParticles does. The incompressible scheme imposes the
//! Neumann condition pair by pair instead ([`MirrorWallPressureGradient`]).

mod inverse_eos;
mod mirror_pressure;
mod pressure;
mod viscosity;

pub use inverse_eos::{InverseLinearEquationOfState, InverseTaitEquationOfState};
pub use mirror_pressure::{MirrorWallPressureFieldGradient, MirrorWallPressureGradient, mirror_pressure_difference};
pub use pressure::{AdamiGhostVelocity, AdamiWallPressure, WallWeight};
pub use viscosity::{MorrisWallViscosity, TvfWallViscosity};
