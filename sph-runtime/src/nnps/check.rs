//! Validation of the input of a neighbour search, and its error messages: each names the
//! particle set, the particle and what is wrong.

use rayon::prelude::*;

use super::domain::{Domain, describe_point};
use super::grid::Misplaced;
use crate::error::{Result, SphError};
use crate::particles::{ParticleSet, chunk_len, names};
use crate::types::Vector;

/// The largest smoothing length of the particles, and the set it is in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LargestH {
    /// The smoothing length.
    pub(crate) h: f64,
    /// The index of its set.
    pub(crate) set: usize,
}

/// Fails when a set has more particles than `u32` indices can number.
pub(crate) fn particle_count<const D: usize>(set: &ParticleSet<D>) -> Result<()> {
    if set.len() > u32::MAX as usize {
        return Err(SphError::BadSetting {
            what: format!("particle set `{}`", set.name()),
            reason: format!(
                "{} particles; the neighbour search numbers particles with u32, at most {}",
                set.len(),
                u32::MAX
            ),
        });
    }
    Ok(())
}

/// The largest smoothing length of a set (0 for an empty set); fails on the first `h` that
/// is not positive and finite.
pub(crate) fn largest_h<const D: usize>(set: &ParticleSet<D>) -> Result<f64> {
    let h = set.scalar(names::SMOOTHING_LENGTH)?;
    // One pass over chunks, the particle only looked up on failure.
    let (valid, largest) = h
        .par_chunks(chunk_len(h.len()))
        .map(|h| {
            // In lanes, so that the loop vectorises rather than waiting on one running maximum.
            let (mut valid, mut largest) = (true, [0.0f64; 8]);
            for h in h.chunks(8) {
                for (largest, &h) in largest.iter_mut().zip(h) {
                    // `&`, not `&&`: no branch, so the loop vectorises.
                    valid &= (h > 0.0) & (h < f64::INFINITY);
                    *largest = if h > *largest { h } else { *largest };
                }
            }
            (valid, largest.into_iter().fold(0.0, f64::max))
        })
        .reduce(|| (true, 0.0), |a, b| (a.0 && b.0, a.1.max(b.1)));
    if !valid {
        let i = h.iter().position(|&h| !(h > 0.0 && h.is_finite())).expect("invalid h");
        return Err(SphError::BadParticle {
            set: set.name().into(),
            particle: i,
            reason: format!("smoothing length `h` = {} must be positive and finite", h[i]),
        });
    }
    Ok(largest)
}

/// Fails when a periodic axis is shorter than two support radii: then a pair could have two
/// images within the support, and the minimum image would miss one of them.
pub(crate) fn periodic_lengths<const D: usize>(
    domain: &Domain<D>,
    radius_scale: f64,
    largest: LargestH,
    sets: &[ParticleSet<D>],
) -> Result<()> {
    let support = radius_scale * largest.h;
    for a in 0..D {
        let length = domain.length()[a];
        if domain.is_periodic(a) && length < 2.0 * support {
            return Err(SphError::BadSetting {
                what: format!("periodic axis {a} of the neighbour search domain"),
                reason: format!(
                    "its length {length} is shorter than two support radii, 2 × {support} = {} \
                     ({}); enlarge the box or reduce h",
                    2.0 * support,
                    origin(radius_scale, largest, sets),
                ),
            });
        }
    }
    Ok(())
}

/// The error for a grid that would need more than `max_cells` cells.
pub(crate) fn too_many_cells<const D: usize>(
    domain: &Domain<D>,
    radius_scale: f64,
    largest: LargestH,
    sets: &[ParticleSet<D>],
    cells: f64,
    max_cells: usize,
) -> SphError {
    SphError::BadSetting {
        what: "neighbour search grid".into(),
        reason: format!(
            "the box {} in cells at least one support radius {} wide ({}) needs {cells:.3e} \
             cells, more than the limit of {max_cells}; check the box and h, or raise the \
             limit with NeighbourSearch::set_max_cells",
            domain.describe(),
            radius_scale * largest.h,
            origin(radius_scale, largest, sets),
        ),
    }
}

/// The error for a particle whose position cannot be binned.
pub(crate) fn misplaced<const D: usize>(
    domain: &Domain<D>,
    set: &ParticleSet<D>,
    particle: usize,
    x: &Vector<D>,
    why: Misplaced,
) -> SphError {
    let reason = match why {
        Misplaced::NotFinite => format!("position `x` = {} is not finite", describe_point(x)),
        Misplaced::Outside(a) => format!(
            "position `x` = {} is outside the box {} on non-periodic axis {a}",
            describe_point(x),
            domain.describe()
        ),
    };
    SphError::BadParticle { set: set.name().into(), particle, reason }
}

/// Where the support radius comes from, for messages: the first particle of the largest h.
fn origin<const D: usize>(radius_scale: f64, largest: LargestH, sets: &[ParticleSet<D>]) -> String {
    let set = &sets[largest.set];
    let particle =
        set.scalar(names::SMOOTHING_LENGTH).ok().and_then(|h| h.iter().position(|&h| h == largest.h)).unwrap_or(0);
    format!("radius scale {radius_scale} × largest h {}, of particle {particle} of set `{}`", largest.h, set.name())
}
