//! Reading a snapshot back: exactly the sets, properties, tags and constants that
//! [`write_snapshot`](super::write_snapshot) wrote, every `f64` bit-identical.

use std::fs;
use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

use hdf5::types::VarLenUnicode;
use hdf5::{Dataset, File, Group, H5Type, Location};

use super::layout::{self, PropertyLayout, SetLayout, SnapshotLayout, Storage};
use super::{FileContext, SolverInfo};
use crate::error::Result;
use crate::particles::{ParticleSet, Particles, PropertyKind};
use crate::types::{Tensor, Vector};

/// Reads a snapshot written by [`write_snapshot`](super::write_snapshot) in dimension `D`.
///
/// Errors name the file and what failed: a missing file, a file that is not HDF5, a file not
/// written by this crate, a snapshot of another dimension (`it holds a 3D snapshot, but it was
/// read as 2D`), a missing group, dataset or attribute, a dataset of the wrong type or length,
/// a tag that is neither PySPH's Local (0) nor Ghost (2).
pub fn read_snapshot<const D: usize>(path: impl AsRef<Path>) -> Result<(Particles<D>, SolverInfo)> {
    let path = path.as_ref();
    let cx = FileContext::new(path, "cannot read snapshot");
    let r = Reader::open(&cx, path)?;
    if r.dimension != D {
        return Err(cx.err(format!("it holds a {}D snapshot, but it was read as {D}D", r.dimension)));
    }
    let info = r.solver_info()?;
    let all = r.group(&r.file, layout::PARTICLES)?;
    let mut particles = Particles::new();
    for set_name in r.set_names(&all)? {
        let set = r.set::<D>(&all, &set_name)?;
        particles.add(set).map_err(|e| cx.err(e.to_string()))?;
    }
    Ok((particles, info))
}

/// The settings of the run that wrote the snapshot, as
/// [`write_snapshot_of_run`](super::write_snapshot_of_run) stored them; `None` for a file
/// written without them.
pub fn read_run_settings(path: impl AsRef<Path>) -> Result<Option<Vec<(String, String)>>> {
    let path = path.as_ref();
    let cx = FileContext::new(path, "cannot read snapshot");
    let r = Reader::open(&cx, path)?;
    let root = &r.file;
    if !r.has_attr(root, layout::ATTR_RUN_SETTINGS)? {
        return Ok(None);
    }
    let names = r.attr_strs(root, "/", layout::ATTR_RUN_SETTINGS)?;
    let values = r.attr_strs(root, "/", layout::ATTR_RUN_VALUES)?;
    if names.len() != values.len() {
        return Err(cx.err(format!("{} run settings but {} values", names.len(), values.len())));
    }
    Ok(Some(names.into_iter().zip(values).collect()))
}

/// Reads only the shape of a snapshot (dimension, sets, their sizes and properties) and the
/// solver state, without the particle values: enough to write an XDMF file for it.
pub fn read_layout(path: impl AsRef<Path>) -> Result<(SnapshotLayout, SolverInfo)> {
    let path = path.as_ref();
    let cx = FileContext::new(path, "cannot read snapshot");
    let r = Reader::open(&cx, path)?;
    let info = r.solver_info()?;
    let all = r.group(&r.file, layout::PARTICLES)?;
    let sets = r
        .set_names(&all)?
        .iter()
        .map(|name| r.set_layout(&all, name).map(|(shape, _)| shape))
        .collect::<Result<Vec<_>>>()?;
    Ok((SnapshotLayout { dimension: r.dimension, sets }, info))
}

/// The 8-byte signature at the start of an HDF5 superblock.
const HDF5_SIGNATURE: [u8; 8] = *b"\x89HDF\r\n\x1a\n";

/// True when the file has an HDF5 signature where the format allows one: at byte 0, or at
/// 512, 1024, 2048, ... after a user block.
fn has_hdf5_signature(path: &Path) -> std::io::Result<bool> {
    let mut f = fs::File::open(path)?;
    let len = f.metadata()?.len();
    let mut offset = 0u64;
    while offset + 8 <= len {
        let mut head = [0u8; 8];
        f.seek(SeekFrom::Start(offset))?;
        f.read_exact(&mut head)?;
        if head == HDF5_SIGNATURE {
            return Ok(true);
        }
        offset = if offset == 0 { 512 } else { offset * 2 };
    }
    Ok(false)
}

/// An open snapshot, with errors in the context of its file.
struct Reader<'a> {
    cx: &'a FileContext,
    file: File,
    dimension: usize,
}

impl<'a> Reader<'a> {
    /// Opens the file and checks that it is one of our snapshots.
    fn open(cx: &'a FileContext, path: &Path) -> Result<Self> {
        match fs::metadata(path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(cx.err("the file does not exist"));
            }
            Err(e) => return Err(cx.err(format!("cannot access it: {e}"))),
            Ok(m) if m.is_dir() => return Err(cx.err("it is a directory, not a file")),
            Ok(_) => {}
        }
        match has_hdf5_signature(path) {
            Ok(true) => {}
            Ok(false) => return Err(cx.err("it is not an HDF5 file (no HDF5 signature)")),
            Err(e) => return Err(cx.err(format!("cannot read it: {e}"))),
        }
        // Without HDF5's advisory lock: a snapshot is complete once it has its name (it is
        // written under another and renamed), and the shared lock a reader takes was seen to
        // fail now and then (EAGAIN) while other threads of the process wrote other files.
        let unlocked = File::with_options().with_fapl(|fapl| fapl.file_locking(false)).open(path);
        let file = cx.h5(|| "opening it with HDF5".into(), unlocked)?;
        let mut r = Reader { cx, file, dimension: 0 };
        let root: &Location = &r.file;
        if !r.has_attr(root, layout::ATTR_FORMAT)? {
            return Err(cx.err(format!(
                "its root group has no `{}` attribute: it was not written by sph-runtime \
                 (a file written by PySPH itself lacks the dimension and property kinds needed \
                 to read it back)",
                layout::ATTR_FORMAT
            )));
        }
        let format = r.attr_str(root, "/", layout::ATTR_FORMAT)?;
        if format != layout::FORMAT {
            return Err(cx.err(format!(
                "its `{}` attribute is {format:?}, not {:?}",
                layout::ATTR_FORMAT,
                layout::FORMAT
            )));
        }
        let version: i64 = r.attr_scalar(root, "/", layout::ATTR_FORMAT_VERSION)?;
        if version > layout::FORMAT_VERSION {
            return Err(cx.err(format!(
                "it has format version {version}, newer than the {} this build reads",
                layout::FORMAT_VERSION
            )));
        }
        let dimension: i64 = r.attr_scalar(root, "/", layout::ATTR_DIMENSION)?;
        r.dimension = match usize::try_from(dimension) {
            Ok(d @ 1..=3) => d,
            _ => return Err(cx.err(format!("its dimension {dimension} is not 1, 2 or 3"))),
        };
        Ok(r)
    }

    /// `t`, `dt` and `count` of `solver_data`.
    fn solver_info(&self) -> Result<SolverInfo> {
        let g = self.group(&self.file, layout::SOLVER_DATA)?;
        let at = layout::SOLVER_DATA;
        let count: i64 = self.attr_scalar(&g, at, "count")?;
        let rebuilds: i64 =
            if self.has_attr(&g, layout::REBUILDS)? { self.attr_scalar(&g, at, layout::REBUILDS)? } else { 0 };
        Ok(SolverInfo {
            t: self.attr_scalar(&g, at, "t")?,
            dt: self.attr_scalar(&g, at, "dt")?,
            count: u64::try_from(count)
                .map_err(|_| self.cx.err(format!("attribute `count` of `{at}` is negative ({count})")))?,
            rebuilds: u64::try_from(rebuilds).unwrap_or(0),
        })
    }

    /// The set names of `particles`, in order.
    fn set_names(&self, all: &Group) -> Result<Vec<String>> {
        self.attr_strs(all, layout::PARTICLES, layout::ATTR_SET_NAMES)
    }

    /// A set's layout, from the attributes of `particles/<set>` and the length of its `tag`
    /// dataset, and the group `particles/<set>`.
    fn set_layout(&self, all: &Group, name: &str) -> Result<(SetLayout, Group)> {
        let at = format!("{}/{name}", layout::PARTICLES);
        let group = self.group(all, &at)?;
        let names = self.attr_strs(&group, &at, layout::ATTR_PROPERTY_NAMES)?;
        let kinds = self.attr_strs(&group, &at, layout::ATTR_PROPERTY_KINDS)?;
        if names.len() != kinds.len() {
            return Err(self.cx.err(format!("`{at}` lists {} property names but {} kinds", names.len(), kinds.len())));
        }
        let properties = names
            .into_iter()
            .zip(kinds)
            .map(|(name, kind)| match layout::kind_from_name(&kind) {
                Some(kind) => Ok(PropertyLayout { name, kind }),
                None => Err(self
                    .cx
                    .err(format!("`{at}`: property `{name}` has kind {kind:?}, not scalar, vector or tensor"))),
            })
            .collect::<Result<Vec<_>>>()?;
        let arrays_at = format!("{at}/{}", layout::ARRAYS);
        let arrays = self.group(&group, &arrays_at)?;
        let tag = self.dataset(&arrays, &arrays_at, layout::TAG)?;
        let len = tag.size();
        Ok((SetLayout { name: name.to_string(), len, properties }, group))
    }

    /// One particle set with its values, tags and constants.
    fn set<const D: usize>(&self, all: &Group, name: &str) -> Result<ParticleSet<D>> {
        let (shape, group) = self.set_layout(all, name)?;
        let arrays_at = format!("{}/{name}/{}", layout::PARTICLES, layout::ARRAYS);
        let arrays = self.group(&group, &arrays_at)?;
        let n = shape.len;
        let mut set = ParticleSet::<D>::new(name, n);

        let tags: Vec<i32> = self.values(&arrays, &arrays_at, layout::TAG, n)?;
        for (i, (&raw, tag)) in tags.iter().zip(set.tags_mut()).enumerate() {
            *tag = layout::tag_from_pysph(raw).ok_or_else(|| {
                let meaning =
                    if raw == layout::PYSPH_REMOTE { " (PySPH's Remote: a particle of another MPI rank)" } else { "" };
                self.cx.err(format!(
                    "particle {i} of set `{name}` has tag {raw}{meaning}; only 0 (real) and 2 \
                     (boundary) are read"
                ))
            })?;
        }

        for p in &shape.properties {
            self.property(&mut set, &arrays, &arrays_at, p)?;
        }

        let constants_at = format!("{}/{name}/{}", layout::PARTICLES, layout::CONSTANTS);
        let constants = self.group(&group, &constants_at)?;
        let constant_names = self.cx.h5(|| format!("listing `{constants_at}`"), constants.member_names())?;
        for c in constant_names {
            let ds = self.dataset(&constants, &constants_at, &c)?;
            let values = self.read_exact::<f64>(&ds, &constants_at, &c, ds.size())?;
            set.set_constant(&c, values);
        }
        Ok(set)
    }

    /// Reads one property into `set`.
    fn property<const D: usize>(
        &self,
        set: &mut ParticleSet<D>,
        arrays: &Group,
        at: &str,
        p: &PropertyLayout,
    ) -> Result<()> {
        let n = set.len();
        let stored = match Storage::of(&p.name, p.kind, D) {
            Storage::Components(components) => {
                let columns =
                    components.iter().map(|ds| self.values::<f64>(arrays, at, ds, n)).collect::<Result<Vec<_>>>()?;
                let values = (0..n).map(|i| Vector::<D>::from_fn(|c, _| columns[c][i])).collect();
                set.set_vector(&p.name, values)
            }
            Storage::Flat { dataset, stride } => {
                let flat: Vec<f64> = self.values(arrays, at, &dataset, n * stride)?;
                match p.kind {
                    PropertyKind::Scalar => set.set_scalar(&p.name, flat),
                    PropertyKind::Vector => {
                        set.set_vector(&p.name, flat.chunks_exact(D).map(Vector::<D>::from_column_slice).collect())
                    }
                    PropertyKind::Tensor => {
                        set.set_tensor(&p.name, flat.chunks_exact(D * D).map(Tensor::<D>::from_row_slice).collect())
                    }
                }
            }
        };
        stored.map(|_| ()).map_err(|e| self.cx.err(e.to_string()))
    }

    /// The values of dataset `at/name`, which must hold exactly `len` values of type `T`.
    fn values<T: H5Type>(&self, parent: &Group, at: &str, name: &str, len: usize) -> Result<Vec<T>> {
        let ds = self.dataset(parent, at, name)?;
        self.read_exact(&ds, at, name, len)
    }

    /// Reads `len` values of type `T`, without any conversion, so that the bits are those
    /// written.
    fn read_exact<T: H5Type>(&self, ds: &Dataset, at: &str, name: &str, len: usize) -> Result<Vec<T>> {
        let what = || format!("reading dataset `{at}/{name}`");
        let dtype = self.cx.h5(what, ds.dtype())?;
        if !dtype.is::<T>() {
            return Err(self.cx.err(format!(
                "dataset `{at}/{name}` holds {}-byte values of another type than the {} \
                 written",
                dtype.size(),
                std::any::type_name::<T>()
            )));
        }
        if ds.ndim() != 1 || ds.size() != len {
            return Err(self
                .cx
                .err(format!("dataset `{at}/{name}` has shape {:?}, expected {len} values", ds.shape())));
        }
        if len == 0 {
            return Ok(Vec::new());
        }
        self.cx.h5(what, ds.as_reader().no_convert().read_raw())
    }

    /// A child group, or an error naming it.
    fn group(&self, parent: &Group, at: &str) -> Result<Group> {
        let name = at.rsplit('/').next().unwrap_or(at);
        if !parent.link_exists(name) {
            return Err(self.cx.err(format!("group `{at}` is missing")));
        }
        self.cx.h5(|| format!("opening group `{at}`"), parent.group(name))
    }

    /// A child dataset, or an error naming it.
    fn dataset(&self, parent: &Group, at: &str, name: &str) -> Result<Dataset> {
        if !parent.link_exists(name) {
            return Err(self.cx.err(format!("dataset `{at}/{name}` is missing")));
        }
        self.cx.h5(|| format!("opening dataset `{at}/{name}`"), parent.dataset(name))
    }

    fn has_attr(&self, loc: &Location, name: &str) -> Result<bool> {
        let names = self.cx.h5(|| "listing attributes".into(), loc.attr_names())?;
        Ok(names.iter().any(|n| n == name))
    }

    fn attr(&self, loc: &Location, at: &str, name: &str) -> Result<hdf5::Attribute> {
        if !self.has_attr(loc, name)? {
            return Err(self.cx.err(format!("attribute `{name}` of `{at}` is missing")));
        }
        self.cx.h5(|| format!("opening attribute `{name}` of `{at}`"), loc.attr(name))
    }

    fn attr_scalar<T: H5Type>(&self, loc: &Location, at: &str, name: &str) -> Result<T> {
        let a = self.attr(loc, at, name)?;
        self.cx.h5(|| format!("reading attribute `{name}` of `{at}`"), a.read_scalar())
    }

    fn attr_str(&self, loc: &Location, at: &str, name: &str) -> Result<String> {
        self.attr_scalar::<VarLenUnicode>(loc, at, name).map(|s| s.as_str().to_string())
    }

    fn attr_strs(&self, loc: &Location, at: &str, name: &str) -> Result<Vec<String>> {
        let a = self.attr(loc, at, name)?;
        if a.size() == 0 {
            return Ok(Vec::new());
        }
        let values: Vec<VarLenUnicode> =
            self.cx.h5(|| format!("reading attribute `{name}` of `{at}`"), a.read_raw())?;
        Ok(values.iter().map(|s| s.as_str().to_string()).collect())
    }
}
