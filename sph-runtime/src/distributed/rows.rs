//! Particles as messages: the values of some properties of some particles of a set, packed
//! property after property into a list of `f64`, and unpacked into rows of a set.

use crate::error::{Result, SphError};
use crate::particles::{ParticleSet, PropertyData, Tag};
use crate::types::{Tensor, Vector};

/// Appends to `out` the values of `properties` of particles `rows` of `set`: every row of the
/// first property, then of the next (components of one particle together).
pub(super) fn pack<const D: usize>(
    set: &ParticleSet<D>,
    properties: &[String],
    rows: &[usize],
    out: &mut Vec<f64>,
) -> Result<()> {
    for name in properties {
        match set.data(name)? {
            PropertyData::Scalar(v) => out.extend(rows.iter().map(|&i| v[i])),
            PropertyData::Vector(v) => rows.iter().for_each(|&i| out.extend_from_slice(v[i].as_slice())),
            PropertyData::Tensor(v) => rows.iter().for_each(|&i| out.extend_from_slice(v[i].as_slice())),
        }
    }
    Ok(())
}

/// Writes the values [`pack`] packed for `properties` of `rows.len()` particles into particles
/// `rows` of `set`; returns the number of values read from the front of `data`.
pub(super) fn unpack<const D: usize>(
    set: &mut ParticleSet<D>,
    properties: &[String],
    rows: &[usize],
    data: &[f64],
) -> Result<usize> {
    let mut at = 0;
    for name in properties {
        let kind = set.kind_of(name).ok_or_else(|| missing(set, name))?;
        let width = kind.components(D);
        let values = data.get(at..at + width * rows.len()).ok_or_else(|| short(set, name))?;
        at += values.len();
        match set.data(name)? {
            PropertyData::Scalar(_) => {
                let column = set.scalar_mut(name)?;
                rows.iter().zip(values).for_each(|(&i, &v)| column[i] = v);
            }
            PropertyData::Vector(_) => {
                let column = set.vector_mut(name)?;
                rows.iter()
                    .zip(values.chunks_exact(width))
                    .for_each(|(&i, v)| column[i] = Vector::from_column_slice(v));
            }
            PropertyData::Tensor(_) => {
                let column = set.tensor_mut(name)?;
                rows.iter()
                    .zip(values.chunks_exact(width))
                    .for_each(|(&i, v)| column[i] = Tensor::from_column_slice(v));
            }
        }
    }
    Ok(at)
}

/// Appends to `out` the tags of particles `rows` of `set`, as numbers.
pub(super) fn pack_tags<const D: usize>(set: &ParticleSet<D>, rows: &[usize], out: &mut Vec<f64>) {
    out.extend(rows.iter().map(|&i| f64::from(set.tags()[i] as u8)));
}

/// Writes the tags [`pack_tags`] packed into particles `rows` of `set`; returns the number of
/// values read.
pub(super) fn unpack_tags<const D: usize>(set: &mut ParticleSet<D>, rows: &[usize], data: &[f64]) -> Result<usize> {
    let values = data.get(..rows.len()).ok_or_else(|| short(set, "tag"))?;
    for (&i, &v) in rows.iter().zip(values) {
        set.tags_mut()[i] = match v as u8 {
            0 => Tag::Real,
            1 => Tag::Boundary,
            _ => Tag::Remote,
        };
    }
    Ok(rows.len())
}

fn missing<const D: usize>(set: &ParticleSet<D>, name: &str) -> SphError {
    SphError::BadSetting {
        what: format!("particles received for set `{}`", set.name()),
        reason: format!("they carry `{name}`, which this rank's set lacks: every rank must run the same scheme"),
    }
}

fn short<const D: usize>(set: &ParticleSet<D>, name: &str) -> SphError {
    SphError::BadSetting {
        what: format!("particles received for set `{}`", set.name()),
        reason: format!("the message ends before their `{name}`: every rank must run the same scheme"),
    }
}
