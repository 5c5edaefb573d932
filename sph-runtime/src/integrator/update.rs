//! The column arithmetic of the integrators: `out = a + c · b` over whole properties, in
//! parallel and element by element (so deterministic), for any kind.

use std::ops::{AddAssign, Mul};

use rayon::prelude::*;

use crate::error::{Result, SphError};
use crate::particles::{CHEAP_PER_TASK, Kind, ParticleSet, PropertyKind, ScalarKind, TensorKind, VectorKind};
use crate::types::{Tensor, Vector};

/// `set[out] = set[a] + c · set[b]`; `out` may be `a` or `b`.
pub fn axpy<const D: usize>(set: &mut ParticleSet<D>, out: &str, a: &str, c: f64, b: &str) -> Result<()> {
    combine(set, out, a, &[(c, b)])
}

/// `set[out] = set[a] + Σ c_k · set[b_k]`; `out` may be among the inputs.
pub fn combine<const D: usize>(set: &mut ParticleSet<D>, out: &str, a: &str, terms: &[(f64, &str)]) -> Result<()> {
    let kind = set.data(a)?.kind();
    for (_, b) in terms {
        let found = set.data(b)?.kind();
        if found != kind {
            return Err(SphError::WrongKind { set: set.name().into(), property: b.to_string(), expected: kind, found });
        }
    }
    set.add_property(out, kind)?;
    match kind {
        PropertyKind::Scalar => combine_as::<D, ScalarKind>(set, out, a, terms),
        PropertyKind::Vector => combine_as::<D, VectorKind>(set, out, a, terms),
        PropertyKind::Tensor => combine_as::<D, TensorKind>(set, out, a, terms),
    }
    Ok(())
}

/// [`combine`] on properties of kind `K`, all checked to be there: the output is taken out
/// of the set while the inputs are read in place, and an input that is the output itself is
/// read from the entry before it is overwritten (element by element, so that is exact).
fn combine_as<const D: usize, K: Kind<D>>(set: &mut ParticleSet<D>, out: &str, a: &str, terms: &[(f64, &str)])
where
    K::Value: AddAssign + Mul<f64, Output = K::Value>,
{
    let mut target = set.take(out).expect("the output was added");
    {
        let set = &*set;
        // `None`: the output itself.
        let column = |name: &str| (name != out).then(|| set.get::<K>(name).expect("kinds were checked"));
        let base = column(a);
        let terms: Vec<(f64, Option<&[K::Value]>)> = terms.iter().map(|(c, b)| (*c, column(b))).collect();
        let values = K::column_mut(&mut target).expect("the output has the kind");
        values.par_iter_mut().enumerate().with_min_len(CHEAP_PER_TASK).for_each(|(i, o)| {
            let own = *o;
            let at = |column: Option<&[K::Value]>| column.map_or(own, |c| c[i]);
            let mut value = at(base);
            for (c, b) in &terms {
                value += at(*b) * *c;
            }
            *o = value;
        });
    }
    set.put_back(out, target);
}

/// Particles per task of [`combine_all`], at least: its pass does several updates per
/// particle, so it is worth splitting over threads from a few thousand particles on (at 10^4
/// particles and 2 threads it took 0.27 ms per step on one thread).
const PARTICLES_PER_TASK: usize = 2048;

/// One update of a set's properties, `out = a + Σ c_k · b_k` (a copy without terms).
#[derive(Debug, Clone, PartialEq)]
pub struct Combination {
    /// The property written.
    pub out: String,
    /// The base.
    pub a: String,
    /// The terms (c_k, b_k).
    pub terms: Vec<(f64, String)>,
}

/// Applies `combinations` to `set` in order, element by element, in one pass over the
/// particles: a combination reads what those before it wrote at the same particle, so the
/// result is that of one [`combine`] after the other, bit for bit, at one pass's cost.
pub fn combine_all<const D: usize>(set: &mut ParticleSet<D>, combinations: &[Combination]) -> Result<()> {
    let mut columns = Vec::with_capacity(combinations.len());
    for c in combinations {
        let kind = set.data(&c.a)?.kind();
        for (_, b) in &c.terms {
            let found = set.data(b)?.kind();
            if found != kind {
                return Err(SphError::WrongKind { set: set.name().into(), property: b.clone(), expected: kind, found });
            }
        }
        set.add_property(&c.out, kind)?;
    }
    // Every property is there now: the pointers stay valid for the pass.
    for c in combinations {
        let out = Column::of(set, &c.out)?;
        let a = Column::of(set, &c.a)?;
        let terms = c.terms.iter().map(|(k, b)| Ok((*k, Column::of(set, b)?))).collect::<Result<Vec<_>>>()?;
        columns.push((out, a, terms));
    }
    let columns = Columns(columns);
    let n = set.len();
    let chunks = n.div_ceil(CHUNK);
    (0..chunks).into_par_iter().with_min_len(PARTICLES_PER_TASK / CHUNK).for_each(|k| {
        let chunk = k * CHUNK..((k + 1) * CHUNK).min(n);
        // Combination after combination over the chunk: particle i of a combination reads
        // what those before it wrote at i, as element by element.
        for (out, a, terms) in columns.get() {
            // SAFETY: every column has `n` entries and stays in place during the pass; the
            // chunk is read and written by this task only; each entry is read before the
            // output entry of the same index is written.
            unsafe {
                match (out, a) {
                    (Column::Scalar(o), Column::Scalar(a)) => update(*o, *a, terms, chunk.clone(), |c| match c {
                        Column::Scalar(b) => *b,
                        _ => unreachable!("kinds were checked"),
                    }),
                    (Column::Vector(o), Column::Vector(a)) => update(*o, *a, terms, chunk.clone(), |c| match c {
                        Column::Vector(b) => *b,
                        _ => unreachable!("kinds were checked"),
                    }),
                    (Column::Tensor(o), Column::Tensor(a)) => update(*o, *a, terms, chunk.clone(), |c| match c {
                        Column::Tensor(b) => *b,
                        _ => unreachable!("kinds were checked"),
                    }),
                    _ => unreachable!("kinds were checked"),
                }
            }
        }
    });
    Ok(())
}

/// Particles of one chunk of [`combine_all`]: a combination is applied to a chunk at a time,
/// in a loop the compiler can vectorise.
const CHUNK: usize = 512;

/// `out[i] = a[i] + Σ c_k · b_k[i]` for `i` in `chunk`, the terms' columns given by `column`.
///
/// # Safety
/// Every column has the entries of `chunk`, no other thread touches them, and `out` may be
/// `a` or a term's column only where each entry is read before it is written.
#[inline(always)]
unsafe fn update<T: Copy + AddAssign + Mul<f64, Output = T>, const D: usize>(
    out: *mut T,
    a: *mut T,
    terms: &[(f64, Column<D>)],
    chunk: std::ops::Range<usize>,
    column: impl Fn(&Column<D>) -> *mut T,
) {
    unsafe {
        match terms {
            // A copy and an update by one term, the integrators' usual steps, as plain loops.
            [] => chunk.for_each(|i| out.add(i).write(a.add(i).read())),
            [(c, b)] => {
                let b = column(b);
                chunk.for_each(|i| {
                    let mut value = a.add(i).read();
                    value += b.add(i).read() * *c;
                    out.add(i).write(value);
                })
            }
            _ => {
                let terms: Vec<(f64, *mut T)> = terms.iter().map(|(c, b)| (*c, column(b))).collect();
                chunk.for_each(|i| {
                    let mut value = a.add(i).read();
                    for (c, b) in &terms {
                        value += b.add(i).read() * *c;
                    }
                    out.add(i).write(value);
                })
            }
        }
    }
}

/// A column of some kind, by its first entry.
#[derive(Clone, Copy)]
enum Column<const D: usize> {
    Scalar(*mut f64),
    Vector(*mut Vector<D>),
    Tensor(*mut Tensor<D>),
}

impl<const D: usize> Column<D> {
    fn of(set: &mut ParticleSet<D>, name: &str) -> Result<Self> {
        Ok(match set.data(name)?.kind() {
            PropertyKind::Scalar => Column::Scalar(set.column_ptr::<ScalarKind>(name)?),
            PropertyKind::Vector => Column::Vector(set.column_ptr::<VectorKind>(name)?),
            PropertyKind::Tensor => Column::Tensor(set.column_ptr::<TensorKind>(name)?),
        })
    }
}

/// The columns of a [`combine_all`] pass: (out, a, terms) of each combination.
type Combined<const D: usize> = (Column<D>, Column<D>, Vec<(f64, Column<D>)>);

/// The columns of a [`combine_all`] pass, shared by its tasks.
struct Columns<const D: usize>(Vec<Combined<D>>);

// SAFETY: the pass writes each index from one task only (see `combine_all`).
unsafe impl<const D: usize> Sync for Columns<D> {}

impl<const D: usize> Columns<D> {
    fn get(&self) -> &[Combined<D>] {
        &self.0
    }
}

/// `set[out] = set[a]`.
pub fn copy<const D: usize>(set: &mut ParticleSet<D>, out: &str, a: &str) -> Result<()> {
    combine(set, out, a, &[])
}
