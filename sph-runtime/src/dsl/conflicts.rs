//! The access rules of a fused pair sweep, checked when a group is built (bevy's rule:
//! neither side writes what the other reads):
//!
//! 1. a property written at destinations in the pair phase must not be read at source
//!    particles of the same set, since each neighbour would then see a value that depends on
//!    the order of the sweep;
//! 2. a property one equation accumulates in the pair phase must not be read (by value) in
//!    the pair phase by another equation of the group, which would see a partial sum.
//!    Several equations may all add into the same property (`&mut`), as the pressure
//!    gradient and the viscosity add into the acceleration.

use super::access::{EquationInfo, PairNeeds, Phase, Side};
use crate::error::{Result, SphError};
use crate::particles::names;

/// The properties the runtime reads at source particles to form the pair quantities.
pub fn implied_source_reads(needs: PairNeeds) -> Vec<&'static str> {
    let mut reads = Vec::new();
    let geometry = PairNeeds::XIJ.with(PairNeeds::RIJ).with(PairNeeds::R2IJ).with(PairNeeds::WIJ).with(PairNeeds::DWIJ);
    if needs.intersects(geometry) {
        reads.push(names::POSITION);
    }
    if needs.intersects(PairNeeds::HIJ.with(PairNeeds::WIJ).with(PairNeeds::DWIJ)) {
        reads.push(names::SMOOTHING_LENGTH);
    }
    if needs.contains(PairNeeds::VIJ) {
        reads.push(names::VELOCITY);
    }
    if needs.contains(PairNeeds::RHOIJ) {
        reads.push(names::DENSITY);
    }
    reads
}

/// Checks the group's equations for conflicting accesses; `same_set` is true when one of
/// the sources is the destination set.
pub fn check(group: &str, set: &str, equations: &[EquationInfo], same_set: bool) -> Result<()> {
    partial_sums(group, equations)?;
    if !same_set {
        return Ok(());
    }
    let pair_needs = equations.iter().fold(PairNeeds::NONE, |acc, e| acc.with(e.pair));
    let implied = implied_source_reads(pair_needs);
    for writer in equations {
        for write in writer.access.iter().filter(|a| a.phase == Phase::Interact && a.side == Side::Dst && a.write) {
            let reader = equations.iter().find(|e| {
                e.access
                    .iter()
                    .any(|a| a.phase == Phase::Interact && a.side == Side::Src && a.property == write.property)
            });
            let what = match reader {
                Some(reader) => format!("`{}` reads `s_{}`", reader.name, write.property),
                None if implied.contains(&write.property) => {
                    format!("the pair quantities read `{}` at the neighbours", write.property)
                }
                None => continue,
            };
            return Err(SphError::AccessConflict {
                group: group.into(),
                reason: format!(
                    "`{}` writes `d_{}` in its pair phase while {what} of the same set `{set}`; \
                     a neighbour would see a value that depends on the order of the sweep: \
                     put them in two groups",
                    writer.name, write.property
                ),
            });
        }
    }
    Ok(())
}

/// True when the per-destination phases (`initialize`, `post_loop`) can run inside the pair
/// sweep, each destination's right before and right after its own pair loop: when no
/// property they write is read at source particles of the same set in the pair phase (by an
/// equation or by the pair quantities). Then a sweep sees exactly what the three separate
/// passes would show it, so the results are the same bit for bit, in one pass instead of three.
pub fn per_destination_phases_fuse(equations: &[EquationInfo], same_set: bool) -> bool {
    if !same_set {
        return true;
    }
    let pair_needs = equations.iter().fold(PairNeeds::NONE, |acc, e| acc.with(e.pair));
    let implied = implied_source_reads(pair_needs);
    let read_at_sources = |property: &str| {
        implied.contains(&property)
            || equations.iter().any(|e| {
                e.access.iter().any(|a| a.phase == Phase::Interact && a.side == Side::Src && a.property == property)
            })
    };
    !equations.iter().any(|e| {
        e.access.iter().any(|a| {
            matches!(a.phase, Phase::Initialize | Phase::PostLoop)
                && a.side == Side::Dst
                && a.write
                && read_at_sources(a.property)
        })
    })
}

/// Rule 2: no equation reads in the pair phase what another accumulates there.
fn partial_sums(group: &str, equations: &[EquationInfo]) -> Result<()> {
    let in_pair_phase = |a: &&super::access::Access| a.phase == Phase::Interact && a.side == Side::Dst;
    for writer in equations {
        for write in writer.access.iter().filter(in_pair_phase).filter(|a| a.write) {
            let reader = equations
                .iter()
                .filter(|e| e.name != writer.name)
                .find(|e| e.access.iter().filter(in_pair_phase).any(|a| !a.write && a.property == write.property));
            if let Some(reader) = reader {
                return Err(SphError::AccessConflict {
                    group: group.into(),
                    reason: format!(
                        "`{}` reads `d_{p}` in its pair phase while `{}` accumulates `d_{p}` in the same \
                         traversal, so it would see a partial sum: put `{}` in a later group",
                        reader.name,
                        writer.name,
                        reader.name,
                        p = write.property
                    ),
                });
            }
        }
    }
    Ok(())
}
