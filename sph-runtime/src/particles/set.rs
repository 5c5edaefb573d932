//! A particle set: named structure-of-arrays properties, a tag per particle, constants.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::fmt;
use std::ops::Range;

use rayon::prelude::*;

use super::property::{
    ChunkMut, Index, Kind, Order, PropertyData, PropertyKind, Run, ScalarKind, TensorKind, VectorKind, runs_of,
};
use super::reorder_chunk_len;
use crate::error::{Result, SphError};
use crate::types::{Tensor, Vector};

/// What a particle is, for equations that act on real particles only (`real` groups).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[repr(u8)]
pub enum Tag {
    /// A particle of the flow, owned by this run.
    #[default]
    Real = 0,
    /// A boundary particle (for example a dummy or ghost wall particle).
    Boundary = 1,
    /// A copy of a particle another process owns, in this process's halo
    /// ([`distributed`](crate::distributed)): read at sources, never a destination of a `real`
    /// group, refreshed by its owner before every stage.
    Remote = 2,
}

/// Names of the properties that the runtime itself reads (neighbour search, pair quantities).
pub mod names {
    /// Position, a vector.
    pub const POSITION: &str = "x";
    /// Velocity, a vector.
    pub const VELOCITY: &str = "v";
    /// Smoothing length, a scalar.
    pub const SMOOTHING_LENGTH: &str = "h";
    /// Density, a scalar.
    pub const DENSITY: &str = "rho";
    /// Mass, a scalar.
    pub const MASS: &str = "m";
}

/// One named property column.
#[derive(Debug, Clone, PartialEq)]
struct Column<const D: usize> {
    name: String,
    data: PropertyData<D>,
}

/// Memory that a reordering gathers the columns and tags into, then swaps with them: what it
/// swaps out is kept for the next reordering, so repeated reorderings of a set allocate nothing.
/// It is not part of the set's value: a clone starts without it, and sets compare equal
/// whatever it holds.
#[derive(Default)]
struct Spare<const D: usize> {
    /// One buffer per column, of the column's kind once fitted.
    columns: Vec<PropertyData<D>>,
    tags: Vec<Tag>,
}

impl<const D: usize> Spare<D> {
    /// Gives the spare columns the kinds of `columns` and every buffer `len` entries, reusing
    /// what is there.
    fn fit(&mut self, columns: &[Column<D>], len: usize) {
        self.columns.truncate(columns.len());
        for (i, c) in columns.iter().enumerate() {
            let kind = c.data.kind();
            match self.columns.get_mut(i) {
                Some(spare) if spare.kind() == kind => spare.resize(len),
                Some(spare) => *spare = PropertyData::zeros(kind, len),
                None => self.columns.push(PropertyData::zeros(kind, len)),
            }
        }
        self.tags.resize(len, Tag::Real);
    }
}

impl<const D: usize> Clone for Spare<D> {
    fn clone(&self) -> Self {
        Spare::default()
    }
}

impl<const D: usize> PartialEq for Spare<D> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl<const D: usize> fmt::Debug for Spare<D> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Spare {{ {} columns of {} }}", self.columns.len(), self.tags.len())
    }
}

/// The shortest mean run of consecutive old indices for which a reordering task copies
/// runs as slices rather than entries one by one. Between rebuilds most particles stay in
/// their cell, so a task's order is mostly long runs (copied as slices, the nnps bench's
/// warm-set rebuild took 10-25 % less time in interleaved A/B runs); the first rebuild of a
/// lattice, or a shuffled set, gives
/// runs of a few particles, for which the entry-by-entry gather is faster (break-even near
/// a mean of 4-5, by a micro-benchmark of ten scalar columns).
const MIN_MEAN_RUN: usize = 4;

thread_local! {
    /// A reordering task's runs ([`runs_of`]), kept per thread so that a rebuild allocates
    /// nothing once every thread has gathered a task.
    static RUNS: RefCell<Vec<Run>> = const { RefCell::new(Vec::new()) };
}

/// The share of a reordering that one task does: new particles `k..k + order.len()` of every
/// column, of the tags and of the caller's extra column, from the old particles `order`.
struct GatherTask<'a, I, const D: usize> {
    order: &'a [I],
    tags: &'a mut [Tag],
    /// The chunk of each spare column, in the order of the columns.
    columns: Vec<ChunkMut<'a, D>>,
    /// The chunk of the extra column's new order, if there is one.
    extra: Option<&'a mut [u32]>,
}

/// A set of particles (`fluid`, `wall`, ...) in `D` dimensions: named scalar, vector and tensor
/// properties stored as structure of arrays, one tag per particle, and named constants.
///
/// Properties keep the order in which they were added, so everything that walks them (output,
/// checks) is deterministic.
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleSet<const D: usize> {
    name: String,
    columns: Vec<Column<D>>,
    tags: Vec<Tag>,
    constants: BTreeMap<String, Vec<f64>>,
    spare: Spare<D>,
}

impl<const D: usize> ParticleSet<D> {
    /// An empty set of `len` real particles, with no property yet.
    pub fn new(name: impl Into<String>, len: usize) -> Self {
        ParticleSet {
            name: name.into(),
            columns: Vec::new(),
            tags: vec![Tag::Real; len],
            constants: BTreeMap::new(),
            spare: Spare::default(),
        }
    }

    /// The set's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.tags.len()
    }

    /// True when the set has no particle.
    pub fn is_empty(&self) -> bool {
        self.tags.is_empty()
    }

    /// Adds a property of zeros. Adding one that exists with the same kind keeps it as it is;
    /// with another kind it is an error.
    pub fn add_property(&mut self, name: &str, kind: PropertyKind) -> Result<&mut Self> {
        if let Some(found) = self.kind_of(name) {
            if found != kind {
                return Err(SphError::WrongKind {
                    set: self.name.clone(),
                    property: name.into(),
                    expected: kind,
                    found,
                });
            }
            return Ok(self);
        }
        self.columns.push(Column { name: name.into(), data: PropertyData::zeros(kind, self.len()) });
        Ok(self)
    }

    /// Adds (or replaces) a property with the given values, one per particle.
    pub fn set_property<K: Kind<D>>(&mut self, name: &str, values: Vec<K::Value>) -> Result<&mut Self> {
        if values.len() != self.len() {
            return Err(SphError::BadSetting {
                what: format!("property `{name}` of particle set `{}`", self.name),
                reason: format!("{} values given for {} particles", values.len(), self.len()),
            });
        }
        let mut data = PropertyData::zeros(K::KIND, 0);
        *K::column_mut(&mut data).expect("zeros has the element's kind") = values;
        match self.columns.iter_mut().find(|c| c.name == name) {
            Some(c) => c.data = data,
            None => self.columns.push(Column { name: name.into(), data }),
        }
        Ok(self)
    }

    /// The kind of a property, if the set has it.
    pub fn kind_of(&self, name: &str) -> Option<PropertyKind> {
        self.column(name).map(|c| c.data.kind())
    }

    /// True when the set has the property.
    pub fn has(&self, name: &str) -> bool {
        self.column(name).is_some()
    }

    /// Names and kinds of all properties, in the order they were added.
    pub fn properties(&self) -> impl Iterator<Item = (&str, PropertyKind)> {
        self.columns.iter().map(|c| (c.name.as_str(), c.data.kind()))
    }

    /// The storage of a property.
    pub fn data(&self, name: &str) -> Result<&PropertyData<D>> {
        self.column(name).map(|c| &c.data).ok_or_else(|| self.missing(name))
    }

    /// A property's values, typed by kind: `get::<VectorKind>("x")` gives `&[Vector<D>]`.
    pub fn get<K: Kind<D>>(&self, name: &str) -> Result<&[K::Value]> {
        let data = self.data(name)?;
        K::column(data).map(Vec::as_slice).ok_or_else(|| self.wrong_kind(name, K::KIND, data.kind()))
    }

    /// A property's values, typed and writable.
    pub fn get_mut<K: Kind<D>>(&mut self, name: &str) -> Result<&mut [K::Value]> {
        let Some(index) = self.columns.iter().position(|c| c.name == name) else {
            return Err(self.missing(name));
        };
        let found = self.columns[index].data.kind();
        if found != K::KIND {
            return Err(self.wrong_kind(name, K::KIND, found));
        }
        Ok(K::column_mut(&mut self.columns[index].data).expect("kind checked").as_mut_slice())
    }

    /// Removes a property and its values.
    pub fn remove_property(&mut self, name: &str) -> Result<()> {
        let Some(index) = self.columns.iter().position(|c| c.name == name) else {
            return Err(self.missing(name));
        };
        self.columns.remove(index);
        Ok(())
    }

    /// Takes a property's storage out of the set, leaving it empty (of the same kind) until
    /// [`put_back`](Self::put_back): to write one column while reading the others.
    pub(crate) fn take(&mut self, name: &str) -> Result<PropertyData<D>> {
        let Some(column) = self.columns.iter_mut().find(|c| c.name == name) else {
            return Err(self.missing(name));
        };
        let empty = PropertyData::zeros(column.data.kind(), 0);
        Ok(std::mem::replace(&mut column.data, empty))
    }

    /// Swaps the values of two properties of the same kind (no copy).
    pub(crate) fn swap_properties(&mut self, a: &str, b: &str) -> Result<()> {
        let (Some(i), Some(j)) =
            (self.columns.iter().position(|c| c.name == a), self.columns.iter().position(|c| c.name == b))
        else {
            return Err(self.missing(if self.has(a) { b } else { a }));
        };
        let (kind_a, kind_b) = (self.columns[i].data.kind(), self.columns[j].data.kind());
        if kind_a != kind_b {
            return Err(self.wrong_kind(b, kind_a, kind_b));
        }
        if i != j {
            let (low, high) = self.columns.split_at_mut(i.max(j));
            std::mem::swap(&mut low[i.min(j)].data, &mut high[0].data);
        }
        Ok(())
    }

    /// Puts back what [`take`](Self::take) took out of property `name`.
    pub(crate) fn put_back(&mut self, name: &str, data: PropertyData<D>) {
        let column = self.columns.iter_mut().find(|c| c.name == name).expect("a property taken is still there");
        debug_assert_eq!(data.len(), self.tags.len());
        column.data = data;
    }

    /// A scalar property.
    pub fn scalar(&self, name: &str) -> Result<&[f64]> {
        self.get::<ScalarKind>(name)
    }

    /// A scalar property, writable.
    pub fn scalar_mut(&mut self, name: &str) -> Result<&mut [f64]> {
        self.get_mut::<ScalarKind>(name)
    }

    /// A vector property.
    pub fn vector(&self, name: &str) -> Result<&[Vector<D>]> {
        self.get::<VectorKind>(name)
    }

    /// A vector property, writable.
    pub fn vector_mut(&mut self, name: &str) -> Result<&mut [Vector<D>]> {
        self.get_mut::<VectorKind>(name)
    }

    /// A tensor property.
    pub fn tensor(&self, name: &str) -> Result<&[Tensor<D>]> {
        self.get::<TensorKind>(name)
    }

    /// A tensor property, writable.
    pub fn tensor_mut(&mut self, name: &str) -> Result<&mut [Tensor<D>]> {
        self.get_mut::<TensorKind>(name)
    }

    /// Adds (or replaces) a scalar property with the given values.
    pub fn set_scalar(&mut self, name: &str, values: Vec<f64>) -> Result<&mut Self> {
        self.set_property::<ScalarKind>(name, values)
    }

    /// Adds (or replaces) a vector property with the given values.
    pub fn set_vector(&mut self, name: &str, values: Vec<Vector<D>>) -> Result<&mut Self> {
        self.set_property::<VectorKind>(name, values)
    }

    /// Adds (or replaces) a tensor property with the given values.
    pub fn set_tensor(&mut self, name: &str, values: Vec<Tensor<D>>) -> Result<&mut Self> {
        self.set_property::<TensorKind>(name, values)
    }

    /// A raw pointer to a property's first value, for the equation runtime, which writes each
    /// destination's own entry from one thread only. The pointer stays valid until particles
    /// are added, removed or reordered.
    pub fn column_ptr<K: Kind<D>>(&mut self, name: &str) -> Result<*mut K::Value> {
        self.get_mut::<K>(name).map(<[K::Value]>::as_mut_ptr)
    }

    /// The tags, one per particle.
    pub fn tags(&self) -> &[Tag] {
        &self.tags
    }

    /// The tags, writable.
    pub fn tags_mut(&mut self) -> &mut [Tag] {
        &mut self.tags
    }

    /// A constant of the set (PySPH's constants: a short array per set, not per particle).
    pub fn constant(&self, name: &str) -> Option<&[f64]> {
        self.constants.get(name).map(Vec::as_slice)
    }

    /// Sets a constant.
    pub fn set_constant(&mut self, name: &str, values: Vec<f64>) {
        self.constants.insert(name.into(), values);
    }

    /// A scalar constant, writable; created as 0 when it does not exist yet.
    pub fn scalar_constant_mut(&mut self, name: &str) -> &mut f64 {
        let c = self.constants.entry(name.into()).or_insert_with(|| vec![0.0]);
        if c.is_empty() {
            c.push(0.0);
        }
        &mut c[0]
    }

    /// All constants, by name.
    pub fn constants(&self) -> &BTreeMap<String, Vec<f64>> {
        &self.constants
    }

    /// Appends `count` real particles whose properties are all zero; returns their indices.
    pub fn add_particles(&mut self, count: usize) -> Range<usize> {
        let start = self.len();
        for c in &mut self.columns {
            c.data.grow(count);
        }
        self.tags.resize(start + count, Tag::Real);
        start..start + count
    }

    /// Removes the particles at the given indices (in any order, repeats allowed); the others
    /// keep their relative order.
    pub fn remove_particles(&mut self, indices: &[usize]) -> Result<()> {
        let mut keep = vec![true; self.len()];
        for &i in indices {
            if i >= self.len() {
                return Err(SphError::BadParticle {
                    set: self.name.clone(),
                    particle: i,
                    reason: format!("cannot remove it: the set has {} particles", self.len()),
                });
            }
            keep[i] = false;
        }
        for c in &mut self.columns {
            c.data.retain(&keep);
        }
        let mut k = keep.iter();
        self.tags.retain(|_| *k.next().unwrap_or(&true));
        Ok(())
    }

    /// Reorders all particles so that new particle `i` is old particle `order[i]`; `order`
    /// must be a permutation of `0..len`.
    ///
    /// The set keeps the memory it reorders through (one spare buffer per property, the size
    /// of the property), so that reordering again, as the neighbour search does after every
    /// rebuild, allocates nothing.
    pub fn permute(&mut self, order: &[usize]) -> Result<()> {
        let mut seen = vec![false; self.len()];
        let valid = order.len() == self.len()
            && order.iter().all(|&i| i < seen.len() && !std::mem::replace(&mut seen[i], true));
        if !valid {
            return Err(SphError::BadSetting {
                what: format!("reordering particle set `{}`", self.name),
                reason: format!("the order is not a permutation of 0..{}", self.len()),
            });
        }
        self.reorder(order);
        Ok(())
    }

    /// [`permute`](Self::permute) by an order known to be a permutation of `0..len` (the
    /// neighbour search's counting sort): not checked, except that every index is in range.
    pub(crate) fn reorder<I: Index>(&mut self, order: &[I]) {
        self.reorder_with(order, None);
    }

    /// [`reorder`](Self::reorder), gathering in the same pass a column the caller keeps for
    /// the set: `extra = (old, new)` gives `new[k] = old[order[k]]` (the neighbour search's
    /// cell of each particle), so that the particles are read once for all.
    pub(crate) fn reorder_with<I: Index>(&mut self, order: &[I], extra: Option<(&[u32], &mut [u32])>) {
        assert_eq!(order.len(), self.len(), "one index per particle");
        if let Some((old, new)) = &extra {
            assert!(old.len() == self.len() && new.len() == self.len(), "one extra entry per particle");
        }
        let (old_extra, new_extra) = extra.unzip();
        self.spare.fit(&self.columns, self.len());
        // One task per chunk of new indices gathers that chunk of every column, of the tags
        // and of the extra column into the spare buffers, so it reads its part of `order`
        // (cut into runs of consecutive indices, copied as slices when they are long enough)
        // once for all of them.
        let chunk = reorder_chunk_len(order.len());
        // Runs hold u32 indices.
        let by_runs = u32::try_from(order.len()).is_ok();
        let mut extra_chunks = new_extra.map(|new| new.chunks_mut(chunk));
        let mut tasks: Vec<GatherTask<'_, I, D>> = order
            .chunks(chunk)
            .zip(self.spare.tags.chunks_mut(chunk))
            .map(|(order, tags)| GatherTask {
                order,
                tags,
                columns: Vec::with_capacity(self.columns.len()),
                extra: extra_chunks.as_mut().and_then(Iterator::next),
            })
            .collect();
        for spare in &mut self.spare.columns {
            for (task, chunk) in tasks.iter_mut().zip(spare.chunks_mut(chunk)) {
                task.columns.push(chunk);
            }
        }
        let (columns, tags) = (&self.columns, &self.tags);
        tasks.into_par_iter().for_each(|task| {
            RUNS.with_borrow_mut(|runs| {
                if by_runs {
                    runs_of(task.order, runs);
                }
                let order = if by_runs && runs.len() * MIN_MEAN_RUN <= task.order.len() {
                    Order::Runs(runs)
                } else {
                    Order::Each(task.order)
                };
                for (chunk, c) in task.columns.into_iter().zip(columns) {
                    chunk.gather_from(&c.data, &order);
                }
                order.gather(tags, task.tags);
                if let (Some(new), Some(old)) = (task.extra, old_extra) {
                    order.gather(old, new);
                }
            });
        });
        for (c, spare) in self.columns.iter_mut().zip(&mut self.spare.columns) {
            std::mem::swap(&mut c.data, spare);
        }
        std::mem::swap(&mut self.tags, &mut self.spare.tags);
    }

    fn column(&self, name: &str) -> Option<&Column<D>> {
        self.columns.iter().find(|c| c.name == name)
    }

    fn missing(&self, name: &str) -> SphError {
        let available: Vec<&str> = self.columns.iter().map(|c| c.name.as_str()).collect();
        SphError::MissingProperty {
            set: self.name.clone(),
            property: name.into(),
            available: if available.is_empty() { "none".into() } else { available.join(", ") },
        }
    }

    fn wrong_kind(&self, name: &str, expected: PropertyKind, found: PropertyKind) -> SphError {
        SphError::WrongKind { set: self.name.clone(), property: name.into(), expected, found }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fluid() -> ParticleSet<2> {
        let mut set = ParticleSet::new("fluid", 3);
        set.add_property("rho", PropertyKind::Scalar).unwrap();
        set.set_vector("x", vec![Vector::<2>::new(0.0, 0.0), Vector::<2>::new(1.0, 0.0), Vector::<2>::new(2.0, 0.0)])
            .unwrap();
        set
    }

    #[test]
    fn typed_access_checks_kind() {
        let set = fluid();
        assert_eq!(set.scalar("rho").unwrap(), &[0.0; 3]);
        assert_eq!(set.vector("x").unwrap()[2], Vector::<2>::new(2.0, 0.0));
        let err = set.vector("rho").unwrap_err();
        assert_eq!(err.to_string(), "property `rho` of particle set `fluid` is a scalar, not a vector");
        let err = set.scalar("p").unwrap_err();
        assert_eq!(err.to_string(), "particle set `fluid` has no property `p` (it has: rho, x)");
    }

    #[test]
    fn a_2d_vector_stores_two_components() {
        assert_eq!(std::mem::size_of::<Vector<2>>(), 2 * std::mem::size_of::<f64>());
        assert_eq!(fluid().data("x").unwrap().to_flat().len(), 6);
    }

    #[test]
    fn adding_an_existing_property_with_another_kind_fails() {
        let mut set = fluid();
        assert!(set.add_property("rho", PropertyKind::Scalar).is_ok());
        assert!(matches!(set.add_property("rho", PropertyKind::Tensor), Err(SphError::WrongKind { .. })));
    }

    #[test]
    fn add_remove_and_permute_keep_columns_in_step() {
        let mut set = fluid();
        set.scalar_mut("rho").unwrap().copy_from_slice(&[10.0, 11.0, 12.0]);
        let added = set.add_particles(2);
        assert_eq!(added, 3..5);
        assert_eq!(set.scalar("rho").unwrap(), &[10.0, 11.0, 12.0, 0.0, 0.0]);
        set.tags_mut()[4] = Tag::Boundary;
        set.remove_particles(&[0, 3]).unwrap();
        assert_eq!(set.scalar("rho").unwrap(), &[11.0, 12.0, 0.0]);
        assert_eq!(set.tags(), &[Tag::Real, Tag::Real, Tag::Boundary]);
        set.permute(&[2, 0, 1]).unwrap();
        assert_eq!(set.scalar("rho").unwrap(), &[0.0, 11.0, 12.0]);
        assert_eq!(set.vector("x").unwrap()[1], Vector::<2>::new(1.0, 0.0));
        assert_eq!(set.tags()[0], Tag::Boundary);
        assert!(set.permute(&[0, 0, 1]).is_err());
        assert!(set.remove_particles(&[7]).is_err());
    }

    #[test]
    fn constants() {
        let mut set = fluid();
        *set.scalar_constant_mut("dt_cfl") = 0.5;
        assert_eq!(set.constant("dt_cfl"), Some(&[0.5][..]));
    }

    #[test]
    fn repeated_permutes_reuse_spare_buffers_and_match_fresh_sets() {
        let mut set = fluid();
        set.set_tensor("gradv", vec![Tensor::<2>::identity(); 3]).unwrap();
        set.scalar_mut("rho").unwrap().copy_from_slice(&[10.0, 11.0, 12.0]);
        set.tags_mut()[0] = Tag::Boundary;
        // A clone has no spare buffers: permuting it allocates them afresh.
        let check = |set: &mut ParticleSet<2>, order: &[usize]| {
            let mut fresh = set.clone();
            fresh.permute(order).unwrap();
            set.permute(order).unwrap();
            assert_eq!(*set, fresh);
        };
        check(&mut set, &[2, 0, 1]);
        check(&mut set, &[1, 2, 0]);
        assert_eq!(set.scalar("rho").unwrap(), &[10.0, 11.0, 12.0]);
        assert_eq!(set.tags(), &[Tag::Boundary, Tag::Real, Tag::Real]);
        // A property replaced by one of another kind, particles added and removed.
        set.set_vector("rho", vec![Vector::<2>::new(1.0, 2.0), Vector::<2>::zeros(), Vector::<2>::repeat(3.0)])
            .unwrap();
        check(&mut set, &[0, 2, 1]);
        assert_eq!(set.vector("rho").unwrap()[1], Vector::<2>::repeat(3.0));
        set.add_particles(2);
        set.vector_mut("x").unwrap()[4] = Vector::<2>::new(4.0, 0.0);
        check(&mut set, &[4, 0, 1, 2, 3]);
        assert_eq!(set.vector("x").unwrap()[0], Vector::<2>::new(4.0, 0.0));
        set.remove_particles(&[0, 1]).unwrap();
        check(&mut set, &[2, 1, 0]);
        assert_eq!(set.len(), 3);
        assert_eq!(set.tags(), &[Tag::Real, Tag::Real, Tag::Real]);
        assert_eq!(set.vector("x").unwrap()[2], Vector::<2>::new(2.0, 0.0));
    }

    /// A set of `n` particles whose every column and tag says which particle it was.
    fn numbered(n: usize) -> ParticleSet<3> {
        let mut set = ParticleSet::new("fluid", n);
        set.set_scalar("rho", (0..n).map(|i| i as f64).collect()).unwrap();
        set.set_vector("x", (0..n).map(|i| Vector::<3>::repeat(i as f64)).collect()).unwrap();
        set.set_tensor("gradv", (0..n).map(|i| Tensor::<3>::from_element(-(i as f64))).collect()).unwrap();
        for (i, tag) in set.tags_mut().iter_mut().enumerate() {
            if i % 3 == 0 {
                *tag = Tag::Boundary;
            }
        }
        set
    }

    #[test]
    fn reordering_by_runs_and_entry_by_entry_both_give_each_particle_its_values() {
        use rand::SeedableRng;
        use rand::seq::SliceRandom;
        let n = 50_000;
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        // Long runs (blocks of 100 in shuffled order), short runs (shuffled particles), and
        // both in one order, so that tasks of one reordering take different ways.
        let mut blocks: Vec<usize> = (0..n / 100).collect();
        blocks.shuffle(&mut rng);
        let long: Vec<usize> = blocks.iter().flat_map(|b| b * 100..(b + 1) * 100).collect();
        let mut short: Vec<usize> = (0..n).collect();
        short.shuffle(&mut rng);
        let mut mixed: Vec<usize> = (0..n).collect();
        mixed[n / 2..].shuffle(&mut rng);
        for order in [long, short, mixed] {
            let mut set = numbered(n);
            set.permute(&order).unwrap();
            let (rho, x, gradv) = (set.scalar("rho").unwrap(), set.vector("x").unwrap(), set.tensor("gradv").unwrap());
            for (k, &i) in order.iter().enumerate() {
                assert_eq!(rho[k], i as f64);
                assert_eq!(x[k], Vector::<3>::repeat(i as f64));
                assert_eq!(gradv[k], Tensor::<3>::from_element(-(i as f64)));
                assert_eq!(set.tags()[k], if i % 3 == 0 { Tag::Boundary } else { Tag::Real });
            }
        }
    }
}
