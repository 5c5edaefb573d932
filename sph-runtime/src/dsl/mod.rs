//! The equation runtime: what `#[equation]` generates code against, and the groups that run
//! fused equations over particle sets.
//!
//! An equation is a struct of constants and an impl block of phase methods whose argument
//! names say what they read and write (PySPH's convention): `d_rho` reads the destination's
//! density, `d_arho: &mut f64` writes its rate, `s_m` reads the source's mass, `dwij` is the
//! kernel gradient of the pair. A [`Group`] runs a tuple of equations on a destination set
//! with some source sets: one sweep of the `initialize` phases, one parallel traversal of each
//! destination's neighbours running every pair body in order (pair quantities computed once,
//! only those asked for), one sweep of the `post_loop` phases, then the `reduce` phases.
//! Equations that see only some of the sources (a fluid's wall terms) are added to a group
//! with [`Group::with_sources`] and run in the same traversal.

mod access;
mod accumulators;
mod column;
mod conflicts;
mod equation;
mod group;
mod pair;
mod sources;
mod stage;
mod system;

pub use access::{Access, EquationInfo, PairNeeds, Phase, Phases, Side};
pub use accumulators::{Accumulators, LaneAccumulators, MAX_WRITTEN, slots as accumulator_slots};
pub use column::{Col, bind, bind_constant};
pub use equation::{Equation, EquationList, Nothing};
pub use group::{Group, GroupOptions};
pub use pair::{LanePair, Pair};
pub use stage::{Iterations, Stage};
pub use system::{LISTED_POSITION, System};

#[cfg(test)]
mod tests;
