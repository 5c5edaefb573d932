//! One named per-particle array: its kind, its storage, and the element types that map to it.

use std::fmt;

use crate::types::{Tensor, Vector};

/// What a property holds per particle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PropertyKind {
    /// One `f64`.
    Scalar,
    /// A [`Vector<D>`].
    Vector,
    /// A [`Tensor<D>`] (`D × D`).
    Tensor,
}

impl PropertyKind {
    /// Number of `f64` components per particle in dimension `d`.
    pub fn components(self, d: usize) -> usize {
        match self {
            PropertyKind::Scalar => 1,
            PropertyKind::Vector => d,
            PropertyKind::Tensor => d * d,
        }
    }
}

impl fmt::Display for PropertyKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PropertyKind::Scalar => "scalar",
            PropertyKind::Vector => "vector",
            PropertyKind::Tensor => "tensor",
        })
    }
}

/// The storage of one property: a structure-of-arrays column, one value per particle.
#[derive(Debug, Clone, PartialEq)]
pub enum PropertyData<const D: usize> {
    /// Scalars.
    Scalar(Vec<f64>),
    /// Vectors of `D` components.
    Vector(Vec<Vector<D>>),
    /// `D × D` tensors.
    Tensor(Vec<Tensor<D>>),
}

impl<const D: usize> PropertyData<D> {
    /// A column of `len` zeros of the given kind.
    pub fn zeros(kind: PropertyKind, len: usize) -> Self {
        match kind {
            PropertyKind::Scalar => PropertyData::Scalar(vec![0.0; len]),
            PropertyKind::Vector => PropertyData::Vector(vec![Vector::zeros(); len]),
            PropertyKind::Tensor => PropertyData::Tensor(vec![Tensor::zeros(); len]),
        }
    }

    /// The kind stored.
    pub fn kind(&self) -> PropertyKind {
        match self {
            PropertyData::Scalar(_) => PropertyKind::Scalar,
            PropertyData::Vector(_) => PropertyKind::Vector,
            PropertyData::Tensor(_) => PropertyKind::Tensor,
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        match self {
            PropertyData::Scalar(v) => v.len(),
            PropertyData::Vector(v) => v.len(),
            PropertyData::Tensor(v) => v.len(),
        }
    }

    /// True when the column holds no particle.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends `count` zeros.
    pub(crate) fn grow(&mut self, count: usize) {
        match self {
            PropertyData::Scalar(v) => v.resize(v.len() + count, 0.0),
            PropertyData::Vector(v) => v.resize(v.len() + count, Vector::zeros()),
            PropertyData::Tensor(v) => v.resize(v.len() + count, Tensor::zeros()),
        }
    }

    /// Keeps the particles for which `keep` is true, in order.
    pub(crate) fn retain(&mut self, keep: &[bool]) {
        fn go<T>(v: &mut Vec<T>, keep: &[bool]) {
            let mut k = keep.iter();
            v.retain(|_| *k.next().unwrap_or(&true));
        }
        match self {
            PropertyData::Scalar(v) => go(v, keep),
            PropertyData::Vector(v) => go(v, keep),
            PropertyData::Tensor(v) => go(v, keep),
        }
    }

    /// Sets the number of particles to `len`: appends zeros or drops the last entries.
    pub(crate) fn resize(&mut self, len: usize) {
        match self {
            PropertyData::Scalar(v) => v.resize(len, 0.0),
            PropertyData::Vector(v) => v.resize(len, Vector::zeros()),
            PropertyData::Tensor(v) => v.resize(len, Tensor::zeros()),
        }
    }

    /// The column in chunks of `len` entries (the last may be shorter), to gather into.
    pub(crate) fn chunks_mut(&mut self, len: usize) -> Box<dyn Iterator<Item = ChunkMut<'_, D>> + '_> {
        match self {
            PropertyData::Scalar(v) => Box::new(v.chunks_mut(len).map(ChunkMut::Scalar)),
            PropertyData::Vector(v) => Box::new(v.chunks_mut(len).map(ChunkMut::Vector)),
            PropertyData::Tensor(v) => Box::new(v.chunks_mut(len).map(ChunkMut::Tensor)),
        }
    }

    /// The values as a flat list of `f64`, components of one particle together (row-major
    /// for tensors).
    pub fn to_flat(&self) -> Vec<f64> {
        match self {
            PropertyData::Scalar(v) => v.clone(),
            PropertyData::Vector(v) => v.iter().flat_map(|x| x.iter().copied()).collect(),
            PropertyData::Tensor(v) => {
                v.iter().flat_map(|t| (0..D).flat_map(move |r| (0..D).map(move |c| t[(r, c)]))).collect()
            }
        }
    }
}

/// A chunk of one column, as [`PropertyData::chunks_mut`] gives them.
pub(crate) enum ChunkMut<'a, const D: usize> {
    Scalar(&'a mut [f64]),
    Vector(&'a mut [Vector<D>]),
    Tensor(&'a mut [Tensor<D>]),
}

impl<const D: usize> ChunkMut<'_, D> {
    /// Overwrites entry `k` of the chunk with entry `order[k]` of `from`, a column of the same
    /// kind, read as `order` says.
    pub(crate) fn gather_from<I: Index>(self, from: &PropertyData<D>, order: &Order<'_, I>) {
        match (self, from) {
            (ChunkMut::Scalar(to), PropertyData::Scalar(from)) => order.gather(from, to),
            (ChunkMut::Vector(to), PropertyData::Vector(from)) => order.gather(from, to),
            (ChunkMut::Tensor(to), PropertyData::Tensor(from)) => order.gather(from, to),
            (_, from) => panic!("gathering a {} column into a chunk of another kind", from.kind()),
        }
    }
}

/// An index into a column, as reorderings give them: `usize`, or the neighbour search's `u32`.
pub(crate) trait Index: Copy + Send + Sync {
    /// The index as `usize`.
    fn index(self) -> usize;
}

impl Index for usize {
    #[inline(always)]
    fn index(self) -> usize {
        self
    }
}

impl Index for u32 {
    #[inline(always)]
    fn index(self) -> usize {
        self as usize
    }
}

/// The old indices of a run of new entries of a reordering, `order[k]` for every `k`, and how
/// to read them: one by one, or as runs of consecutive indices, each copied as one slice.
pub(crate) enum Order<'a, I> {
    /// Entry by entry.
    Each(&'a [I]),
    /// By runs ([`runs_of`]), which copy faster when they are long.
    Runs(&'a [Run]),
}

/// A run of a reordering: new entries `to..to + len` are old entries `from..from + len`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Run {
    pub(crate) to: u32,
    pub(crate) from: u32,
    pub(crate) len: u32,
}

impl<I: Index> Order<'_, I> {
    /// `to[k] = from[order[k]]` for every `k`.
    pub(crate) fn gather<T: Copy>(&self, from: &[T], to: &mut [T]) {
        match self {
            Order::Each(order) => {
                assert_eq!(order.len(), to.len(), "one index per entry gathered");
                for (to, &i) in to.iter_mut().zip(*order) {
                    *to = from[i.index()];
                }
            }
            Order::Runs(runs) => {
                for run in *runs {
                    let (to_start, from_start, len) = (run.to as usize, run.from as usize, run.len as usize);
                    if len == 1 {
                        to[to_start] = from[from_start];
                    } else {
                        to[to_start..to_start + len].copy_from_slice(&from[from_start..from_start + len]);
                    }
                }
            }
        }
    }
}

/// Cuts `order`, indices below `u32::MAX`, into its runs of consecutive indices, into `runs`
/// (cleared first); new entries are counted from the start of `order`.
pub(crate) fn runs_of<I: Index>(order: &[I], runs: &mut Vec<Run>) {
    runs.clear();
    let Some(first) = order.first() else { return };
    let mut run = Run { to: 0, from: first.index() as u32, len: 1 };
    for (k, i) in order.iter().enumerate().skip(1) {
        let i = i.index() as u32;
        if i == run.from + run.len {
            run.len += 1;
        } else {
            runs.push(run);
            run = Run { to: k as u32, from: i, len: 1 };
        }
    }
    runs.push(run);
}

/// A kind of property as a type, with the value type of one particle's entry: `f64`,
/// [`Vector<D>`] or [`Tensor<D>`]. Typed access to a column goes through this trait, so asking
/// for the wrong kind is an error and not a reinterpretation. (The kind is a marker type, not
/// the value type itself, because in one dimension a vector and a tensor are the same type.)
pub trait Kind<const D: usize>: Send + Sync + 'static {
    /// The value of one particle.
    type Value: Copy + Send + Sync + 'static;
    /// The kind as a value.
    const KIND: PropertyKind;
    /// The column, when it holds this kind.
    fn column(data: &PropertyData<D>) -> Option<&Vec<Self::Value>>;
    /// The column, mutably, when it holds this kind.
    fn column_mut(data: &mut PropertyData<D>) -> Option<&mut Vec<Self::Value>>;
}

macro_rules! kind_marker {
    ($marker:ident, $variant:ident, $value:ty, $doc:literal) => {
        #[doc = $doc]
        #[derive(Debug, Clone, Copy)]
        pub struct $marker;

        impl<const D: usize> Kind<D> for $marker {
            type Value = $value;
            const KIND: PropertyKind = PropertyKind::$variant;
            fn column(data: &PropertyData<D>) -> Option<&Vec<Self::Value>> {
                match data {
                    PropertyData::$variant(v) => Some(v),
                    _ => None,
                }
            }
            fn column_mut(data: &mut PropertyData<D>) -> Option<&mut Vec<Self::Value>> {
                match data {
                    PropertyData::$variant(v) => Some(v),
                    _ => None,
                }
            }
        }
    };
}

kind_marker!(ScalarKind, Scalar, f64, "Scalar properties: `f64` per particle.");
kind_marker!(VectorKind, Vector, Vector<D>, "Vector properties: [`Vector<D>`] per particle.");
kind_marker!(TensorKind, Tensor, Tensor<D>, "Tensor properties: [`Tensor<D>`] per particle.");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_order_cuts_into_its_runs_of_consecutive_indices() {
        let mut runs = vec![Run { to: 9, from: 9, len: 9 }];
        runs_of::<u32>(&[], &mut runs);
        assert!(runs.is_empty());
        let order: [u32; 7] = [5, 6, 7, 2, 3, 9, 4];
        runs_of(&order, &mut runs);
        let run = |to, from, len| Run { to, from, len };
        assert_eq!(runs, [run(0, 5, 3), run(3, 2, 2), run(5, 9, 1), run(6, 4, 1)]);
        let from: Vec<f64> = (0..10).map(|i| i as f64 * 1.5).collect();
        let (mut by_runs, mut each) = (vec![0.0; 7], vec![0.0; 7]);
        Order::<u32>::Runs(&runs).gather(&from, &mut by_runs);
        Order::Each(&order).gather(&from, &mut each);
        assert_eq!(by_runs, each);
        assert_eq!(each, order.map(|i| from[i as usize]));
    }
}
