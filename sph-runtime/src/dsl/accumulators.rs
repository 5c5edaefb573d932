//! The destination's written values during its neighbour traversal, kept in locals.
//!
//! What the pair phases of a group write at the destination (`d_acc: &mut Vector<D>`, ...) is
//! copied into an [`Accumulators`] before the destination's neighbours are traversed, updated
//! there pair after pair, and copied back once after the last neighbour. The sequence of
//! floating-point operations is the one of writing through to the columns, so the results are
//! bit-identical; but the values stay in registers instead of being stored and reloaded for
//! every pair (the compiler cannot know that the source columns read in between do not alias
//! the destination's), and the source values several equations read are loaded once.
//!
//! Equations of a group that write the same property share one slot, so their terms
//! interleave pair by pair exactly as when they wrote through to the column. The slot of every
//! written property is computed at compile time from the equations' [`Access`] lists
//! ([`slots`]), so after inlining each slot is a constant index and the accumulators are
//! split into scalars.
//!
//! This is sound for the same reasons the sweeps need no locks: a property written at
//! destinations in the pair phase is read neither at sources of the same set nor by value by
//! another equation of the group (`conflicts.rs`), so nothing can observe the column while its
//! value is held here.

use super::access::{Access, Phase, Side};
use crate::lanes::{LaneTensor, LaneVector, Lanes};
use crate::particles::PropertyKind;
use crate::types::{Tensor, Vector};

/// The most properties of one kind (scalar, vector, tensor) the pair phases of one group may
/// write at the destination; more is a compile-time error naming this limit.
pub const MAX_WRITTEN: usize = 8;

/// The values the pair phases of one group write at the destination, one slot per property.
#[derive(Debug, Clone, Copy)]
pub struct Accumulators<const D: usize> {
    /// Scalar properties.
    pub scalars: [f64; MAX_WRITTEN],
    /// Vector properties.
    pub vectors: [Vector<D>; MAX_WRITTEN],
    /// Tensor properties.
    pub tensors: [Tensor<D>; MAX_WRITTEN],
}

impl<const D: usize> Default for Accumulators<D> {
    #[inline(always)]
    fn default() -> Self {
        Accumulators {
            scalars: [0.0; MAX_WRITTEN],
            vectors: [Vector::zeros(); MAX_WRITTEN],
            tensors: [Tensor::zeros(); MAX_WRITTEN],
        }
    }
}

/// The lane form of [`Accumulators`]: what the lane bodies add at the destination, one sum
/// per lane, added over the lanes to the [`Accumulators`]' value when it is stored.
#[derive(Debug, Clone, Copy)]
pub struct LaneAccumulators<const D: usize> {
    /// Scalar slots.
    pub scalars: [Lanes; MAX_WRITTEN],
    /// Vector slots.
    pub vectors: [LaneVector<D>; MAX_WRITTEN],
    /// Tensor slots.
    pub tensors: [LaneTensor<D>; MAX_WRITTEN],
}

impl<const D: usize> Default for LaneAccumulators<D> {
    #[inline(always)]
    fn default() -> Self {
        LaneAccumulators {
            scalars: [Lanes::splat(0.0); MAX_WRITTEN],
            vectors: [LaneVector::zeros(); MAX_WRITTEN],
            tensors: [LaneTensor::zeros(); MAX_WRITTEN],
        }
    }
}

/// True for a property the pair phase writes at the destination.
const fn is_pair_write(a: &Access) -> bool {
    matches!(a.phase, Phase::Interact) && matches!(a.side, Side::Dst) && a.write
}

const fn kind_index(kind: PropertyKind) -> usize {
    match kind {
        PropertyKind::Scalar => 0,
        PropertyKind::Vector => 1,
        PropertyKind::Tensor => 2,
    }
}

const fn same_str(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut k = 0;
    while k < a.len() {
        if a[k] != b[k] {
            return false;
        }
        k += 1;
    }
    true
}

/// The slots of the properties equation `e` of a group writes in its pair phase, in the order
/// of its accesses (the order of its `&mut` destination arguments): entry k is the index, in
/// the array of the property's kind in [`Accumulators`], of its k-th written property.
/// `accesses` holds every equation's [`Access`] list, in the group's order; properties are
/// numbered per kind in the order they are first written, so equations writing the same
/// property get the same slot.
///
/// # Panics
///
/// At compile time (it is evaluated in a `const` block) when the group writes more than
/// [`MAX_WRITTEN`] properties of one kind, or one equation more than [`MAX_WRITTEN`] in all.
pub const fn slots(accesses: &[&[Access]], e: usize) -> [usize; MAX_WRITTEN] {
    // The distinct written properties so far, per kind: their names, and how many.
    let mut names: [[&str; MAX_WRITTEN]; 3] = [[""; MAX_WRITTEN]; 3];
    let mut counts = [0usize; 3];
    let mut out = [usize::MAX; MAX_WRITTEN];
    let mut written = 0;
    let mut q = 0;
    while q <= e {
        let list = accesses[q];
        let mut a = 0;
        while a < list.len() {
            let access = &list[a];
            if is_pair_write(access) {
                let kind = kind_index(access.kind);
                let mut slot = 0;
                while slot < counts[kind] && !same_str(names[kind][slot], access.property) {
                    slot += 1;
                }
                if slot == counts[kind] {
                    assert!(
                        slot < MAX_WRITTEN,
                        "a group's pair phases write more than MAX_WRITTEN properties of one kind"
                    );
                    names[kind][slot] = access.property;
                    counts[kind] += 1;
                }
                if q == e {
                    assert!(written < MAX_WRITTEN, "an equation's pair phase writes more than MAX_WRITTEN properties");
                    out[written] = slot;
                    written += 1;
                }
            }
            a += 1;
        }
        q += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const fn write(property: &'static str, kind: PropertyKind) -> Access {
        Access { phase: Phase::Interact, side: Side::Dst, property, kind, write: true }
    }

    #[test]
    fn shared_properties_share_a_slot() {
        let read = Access { write: false, ..write("p", PropertyKind::Scalar) };
        let init = Access { phase: Phase::Initialize, ..write("q", PropertyKind::Scalar) };
        let a: &[Access] = &[init, write("acc", PropertyKind::Vector), read, write("acchat", PropertyKind::Vector)];
        let b: &[Access] = &[write("ap", PropertyKind::Scalar), write("acc", PropertyKind::Vector)];
        let c: &[Access] = &[write("acchat", PropertyKind::Vector), write("s", PropertyKind::Tensor)];
        let all = [a, b, c];
        assert_eq!(slots(&all, 0)[..2], [0, 1]);
        assert_eq!(slots(&all, 1)[..2], [0, 0]);
        assert_eq!(slots(&all, 2)[..2], [1, 0]);
        assert_eq!(slots(&all, 2)[2], usize::MAX);
    }
}
