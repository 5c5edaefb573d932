//! What a rank must receive of its halo before a stage runs: only what the stage reads at
//! sources (issue 21: "send only those").

use std::collections::BTreeSet;

use crate::dsl::{PairNeeds, Phases, Side, Stage};
use crate::particles::names;

/// The properties `stage` reads at its sources, sorted by name: what its equations' `ACCESS`
/// lists read there (`s_m`, `s_p`), and, when it sweeps pairs, what the neighbour lists and the
/// pair quantities read (positions and smoothing lengths; velocities for `vij`, densities for
/// `rhoij`). Empty for a stage without pairs: it reads no other particle.
pub fn halo_properties<const D: usize>(stage: &dyn Stage<D>) -> Vec<&'static str> {
    let equations = stage.describe();
    let mut read = BTreeSet::new();
    for equation in equations.iter().filter(|e| e.phases.contains(Phases::INTERACT)) {
        read.extend([names::POSITION, names::SMOOTHING_LENGTH]);
        if equation.pair.intersects(PairNeeds::VIJ) {
            read.insert(names::VELOCITY);
        }
        if equation.pair.intersects(PairNeeds::RHOIJ) {
            read.insert(names::DENSITY);
        }
        read.extend(equation.access.iter().filter(|a| a.side == Side::Src).map(|a| a.property));
    }
    read.into_iter().collect()
}
