//! Binding property names to columns, once per launch: the generated code asks for a column
//! by name and kind and gets a raw handle that the sweeps index.

use crate::error::{Result, SphError};
use crate::particles::{Kind, ParticleSet};

/// A handle to one property column of a particle set, as the sweeps use it.
///
/// The runtime's sweeps are parallel over destinations and each destination writes only its
/// own entries; group construction rejects any group in which one equation writes a property
/// that another reads at source particles of the same set. Within those rules the handle is
/// shared between threads without locks.
#[derive(Debug)]
pub struct Col<T> {
    ptr: *mut T,
}

impl<T> Clone for Col<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Col<T> {}

// SAFETY: see the type's documentation: writes are to distinct entries, one thread each.
unsafe impl<T: Send> Send for Col<T> {}
// SAFETY: as above.
unsafe impl<T: Sync> Sync for Col<T> {}

impl<T: crate::lanes::LaneValue> Col<T> {
    /// The values at `indices`, one per lane.
    ///
    /// # Safety
    /// Every index is in range of the set the column was bound on.
    #[inline(always)]
    pub unsafe fn gather(self, indices: &[usize; crate::lanes::LANES]) -> T::Lanes {
        unsafe { T::gather(self.ptr, indices) }
    }
}

impl<T: Copy> Col<T> {
    /// The value at `i`.
    ///
    /// # Safety
    /// `i` is below the set's length, the set is alive and unchanged in size, and no other
    /// thread writes entry `i`.
    #[inline(always)]
    pub unsafe fn get(self, i: usize) -> T {
        unsafe { *self.ptr.add(i) }
    }

    /// The entry at `i`, writable.
    ///
    /// # Safety
    /// As [`Col::get`], and no other reference to entry `i` is alive while this one is.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn at<'a>(self, i: usize) -> &'a mut T {
        unsafe { &mut *self.ptr.add(i) }
    }

    /// The whole column of `len` entries (for `reduce` and `converged`).
    ///
    /// # Safety
    /// `len` is the set's length and nothing writes the column while the slice lives.
    #[inline(always)]
    pub unsafe fn slice<'a>(self, len: usize) -> &'a [T] {
        unsafe { std::slice::from_raw_parts(self.ptr, len) }
    }

    /// The whole column, writable.
    ///
    /// # Safety
    /// As [`Col::slice`], and no other reference to the column is alive.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn slice_mut<'a>(self, len: usize) -> &'a mut [T] {
        unsafe { std::slice::from_raw_parts_mut(self.ptr, len) }
    }
}

/// The column of property `property` of kind `K` on `set`, for equation `equation`; an error
/// that names the equation, the property, the set and the kind when it is missing or of
/// another kind.
pub fn bind<const D: usize, K: Kind<D>>(
    set: &mut ParticleSet<D>,
    equation: &'static str,
    property: &str,
) -> Result<Col<K::Value>> {
    let reason = match set.kind_of(property) {
        None => {
            let have: Vec<&str> = set.properties().map(|(n, _)| n).collect();
            format!(
                "the set has no such property (it has: {})",
                if have.is_empty() { "none".into() } else { have.join(", ") }
            )
        }
        Some(found) if found != K::KIND => format!("the set stores it as a {found}"),
        Some(_) => {
            let ptr = set.column_ptr::<K>(property).expect("the kind was checked");
            return Ok(Col { ptr });
        }
    };
    Err(SphError::EquationAccess {
        equation: equation.into(),
        property: property.into(),
        set: set.name().into(),
        kind: K::KIND,
        reason,
    })
}

/// A scalar constant of the set for `reduce`/`converged`: created as 0 when the equation
/// writes it, an error naming the equation when it reads one that does not exist.
pub fn bind_constant<const D: usize>(
    set: &mut ParticleSet<D>,
    equation: &'static str,
    constant: &str,
    write: bool,
) -> Result<*mut f64> {
    if !write && set.constant(constant).is_none_or(<[f64]>::is_empty) {
        return Err(SphError::EquationAccess {
            equation: equation.into(),
            property: format!("constant {constant}"),
            set: set.name().into(),
            kind: crate::PropertyKind::Scalar,
            reason: "the set has no such constant".into(),
        });
    }
    Ok(set.scalar_constant_mut(constant) as *mut f64)
}
