//! Vortex-based corrections (survey §2.6): put back, after each step, vorticity the
//! viscosity took.
//!
//! Liu et al.'s viscosity-based vorticity correction (IEEE VR 2019) is two stages after each
//! step: [`LostVorticity`], an SPH group that finds the vorticity to restore (2.121-2.124),
//! then a grid solve of its stream function and the velocity from its curl (2.125-2.126),
//! which is not a pair sum and lives with the scheme that adds it
//! (`schemes::VorticityCorrection`).

mod lost_vorticity;

pub use lost_vorticity::LostVorticity;
