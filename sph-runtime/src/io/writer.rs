//! Writing a snapshot: particles and solver state to one HDF5 file in PySPH's layout (see the
//! [module documentation](super) for the layout).

use std::fs;
use std::path::Path;

use hdf5::types::VarLenUnicode;
use hdf5::{Group, H5Type, Location};

use super::layout::{self, SnapshotLayout, Storage};
use super::{FileContext, SolverInfo, partial_path};
use crate::error::Result;
use crate::particles::{ParticleSet, Particles, PropertyData};

/// Writes all particle sets and the solver state to the HDF5 file `path`, replacing it if it
/// exists. The file is written as `<path>.partial` and renamed when complete.
///
/// Refused before anything is written, with an error naming the set and property: names HDF5
/// cannot store (empty, `.`, containing `/`), properties whose datasets would collide (see the
/// module documentation), constants named `tag`, `pid` or `gid`, and `D` above 3.
pub fn write_snapshot<const D: usize>(
    path: impl AsRef<Path>,
    particles: &Particles<D>,
    info: &SolverInfo,
) -> Result<()> {
    write_snapshot_of_run(path, particles, info, &[])
}

/// [`write_snapshot`] with the settings of the run that writes it, (name, value) pairs that
/// [`read_run_settings`](super::read_run_settings) gives back: what a restart must keep.
pub fn write_snapshot_of_run<const D: usize>(
    path: impl AsRef<Path>,
    particles: &Particles<D>,
    info: &SolverInfo,
    run: &[(String, String)],
) -> Result<()> {
    let path = path.as_ref();
    let cx = FileContext::new(path, "cannot write snapshot");
    let shape = SnapshotLayout::of(particles);
    layout::check_writable(&shape).map_err(|e| cx.err(e))?;
    for set in particles.sets() {
        layout::check_constants(set.name(), set.constants()).map_err(|e| cx.err(e))?;
    }

    let partial = partial_path(path);
    let written = write_file(&cx, &partial, particles, info, run);
    let renamed = written.and_then(|()| {
        fs::rename(&partial, path)
            .map_err(|e| cx.err(format!("renaming the complete `{}` to it failed: {e}", partial.display())))
    });
    if renamed.is_err() {
        let _ = fs::remove_file(&partial);
    }
    renamed
}

/// Writes the whole file at `target` and closes it.
fn write_file<const D: usize>(
    cx: &FileContext,
    target: &Path,
    particles: &Particles<D>,
    info: &SolverInfo,
    run: &[(String, String)],
) -> Result<()> {
    let file = cx.h5(|| format!("creating `{}`", target.display()), hdf5::File::create(target))?;
    {
        let w = Writer { cx };
        w.attr_str(&file, "/", layout::ATTR_FORMAT, layout::FORMAT)?;
        w.attr_scalar(&file, "/", layout::ATTR_FORMAT_VERSION, layout::FORMAT_VERSION)?;
        w.attr_scalar(&file, "/", layout::ATTR_DIMENSION, D as i64)?;
        if !run.is_empty() {
            let (names, values): (Vec<&str>, Vec<&str>) = run.iter().map(|(n, v)| (n.as_str(), v.as_str())).unzip();
            w.attr_strs(&file, "/", layout::ATTR_RUN_SETTINGS, &names)?;
            w.attr_strs(&file, "/", layout::ATTR_RUN_VALUES, &values)?;
        }

        let solver = w.group(&file, layout::SOLVER_DATA)?;
        w.attr_scalar(&solver, layout::SOLVER_DATA, "t", info.t)?;
        w.attr_scalar(&solver, layout::SOLVER_DATA, "dt", info.dt)?;
        // h5py stores a Python int as int64; PySPH reads `int(count)`.
        let count = i64::try_from(info.count)
            .map_err(|_| cx.err(format!("step count {} does not fit an int64", info.count)))?;
        w.attr_scalar(&solver, layout::SOLVER_DATA, "count", count)?;
        w.attr_scalar(
            &solver,
            layout::SOLVER_DATA,
            layout::REBUILDS,
            i64::try_from(info.rebuilds).unwrap_or(i64::MAX),
        )?;

        let all = w.group(&file, layout::PARTICLES)?;
        let set_names: Vec<&str> = particles.sets().iter().map(|s| s.name()).collect();
        w.attr_strs(&all, layout::PARTICLES, layout::ATTR_SET_NAMES, &set_names)?;
        for set in particles.sets() {
            w.set(&all, set)?;
        }
    }
    cx.h5(|| "closing the file".into(), file.close())
}

/// Writes groups, datasets and attributes, with errors in the context of one file.
struct Writer<'a> {
    cx: &'a FileContext,
}

impl Writer<'_> {
    /// One particle set: `particles/<set>` with its `arrays` and `constants`.
    fn set<const D: usize>(&self, parent: &Group, set: &ParticleSet<D>) -> Result<()> {
        let at = format!("{}/{}", layout::PARTICLES, set.name());
        let group = self.group(parent, &at)?;
        let (names, kinds): (Vec<&str>, Vec<&str>) =
            set.properties().map(|(name, kind)| (name, layout::kind_name(kind))).unzip();
        self.attr_strs(&group, &at, layout::ATTR_PROPERTY_NAMES, &names)?;
        self.attr_strs(&group, &at, layout::ATTR_PROPERTY_KINDS, &kinds)?;

        let arrays_at = format!("{at}/{}", layout::ARRAYS);
        let arrays = self.group(&group, &arrays_at)?;
        for (name, kind) in set.properties() {
            let data = set.data(name)?;
            match Storage::of(name, kind, D) {
                Storage::Components(components) => {
                    let PropertyData::Vector(values) = data else {
                        unreachable!("only vectors are split into components")
                    };
                    for (c, ds) in components.into_iter().enumerate() {
                        let column: Vec<f64> = values.iter().map(|v| v[c]).collect();
                        self.pysph_array(&arrays, &arrays_at, ds, "double", 1, 0.0, &column)?;
                    }
                }
                Storage::Flat { dataset, stride } => {
                    let flat = data.to_flat();
                    self.pysph_array(&arrays, &arrays_at, &dataset, "double", stride, 0.0, &flat)?;
                }
            }
        }
        let tags: Vec<i32> = set.tags().iter().map(|&t| layout::pysph_tag(t)).collect();
        self.pysph_array(&arrays, &arrays_at, layout::TAG, "int", 1, 0i32, &tags)?;
        let pids = vec![0i32; set.len()];
        self.pysph_array(&arrays, &arrays_at, layout::PID, "int", 1, 0i32, &pids)?;
        let len = u32::try_from(set.len()).map_err(|_| {
            self.cx.err(format!(
                "particle set `{}` has {} particles, more than PySPH's unsigned int `gid` counts",
                set.name(),
                set.len()
            ))
        })?;
        let gids: Vec<u32> = (0..len).collect();
        self.pysph_array(&arrays, &arrays_at, layout::GID, "unsigned int", 1, u32::MAX, &gids)?;

        let vectors_at = format!("{at}/{}", layout::XDMF_VECTORS);
        let vectors = self.group(&group, &vectors_at)?;
        for (name, kind) in set.properties() {
            if let (Storage::Components(_), PropertyData::Vector(values)) =
                (Storage::of(name, kind, D), set.data(name)?)
            {
                let flat: Vec<f64> = values.iter().flat_map(|v| v.iter().copied()).collect();
                self.shaped(&vectors, &vectors_at, name, vec![values.len(), D], &flat)?;
            }
        }

        let constants_at = format!("{at}/{}", layout::CONSTANTS);
        let constants = self.group(&group, &constants_at)?;
        for (name, values) in set.constants() {
            self.dataset(&constants, &constants_at, name, values)?;
        }
        Ok(())
    }

    /// A dataset of `arrays` with PySPH's attributes `name`, `type`, `stride`, `stored` and
    /// `default`.
    #[allow(clippy::too_many_arguments)]
    fn pysph_array<T: H5Type>(
        &self,
        parent: &Group,
        at: &str,
        name: &str,
        pysph_type: &str,
        stride: usize,
        default: T,
        values: &[T],
    ) -> Result<()> {
        let ds = self.dataset(parent, at, name, values)?;
        let ds_at = format!("{at}/{name}");
        self.attr_str(&ds, &ds_at, "name", name)?;
        self.attr_str(&ds, &ds_at, "type", pysph_type)?;
        self.attr_scalar(&ds, &ds_at, "stride", stride as i64)?;
        self.attr_scalar(&ds, &ds_at, "stored", true)?;
        self.attr_scalar(&ds, &ds_at, "default", default)?;
        Ok(())
    }

    /// A one-dimensional dataset holding `values`.
    fn dataset<T: H5Type>(&self, parent: &Group, at: &str, name: &str, values: &[T]) -> Result<hdf5::Dataset> {
        self.shaped(parent, at, name, vec![values.len()], values)
    }

    /// A dataset of the given shape holding `values`, row-major.
    fn shaped<T: H5Type>(
        &self,
        parent: &Group,
        at: &str,
        name: &str,
        shape: Vec<usize>,
        values: &[T],
    ) -> Result<hdf5::Dataset> {
        let what = || format!("writing dataset `{at}/{name}`");
        let ds = self.cx.h5(what, parent.new_dataset::<T>().shape(shape).create(name))?;
        if !values.is_empty() {
            self.cx.h5(what, ds.write_raw(values))?;
        }
        Ok(ds)
    }

    /// A new group (`at` is its path, for messages).
    fn group(&self, parent: &Group, at: &str) -> Result<Group> {
        let name = at.rsplit('/').next().unwrap_or(at);
        self.cx.h5(|| format!("creating group `{at}`"), parent.create_group(name))
    }

    /// A scalar attribute.
    fn attr_scalar<T: H5Type>(&self, loc: &Location, at: &str, name: &str, value: T) -> Result<()> {
        self.cx.h5(
            || format!("writing attribute `{name}` of `{at}`"),
            loc.new_attr::<T>().shape(()).create(name).and_then(|a| a.write_scalar(&value)),
        )
    }

    /// A scalar string attribute, variable-length UTF-8 (what h5py writes for a `str`).
    fn attr_str(&self, loc: &Location, at: &str, name: &str, value: &str) -> Result<()> {
        let value = self.vlen(at, name, value)?;
        self.attr_scalar(loc, at, name, value)
    }

    /// A one-dimensional attribute of strings.
    fn attr_strs(&self, loc: &Location, at: &str, name: &str, values: &[&str]) -> Result<()> {
        let values = values.iter().map(|v| self.vlen(at, name, v)).collect::<Result<Vec<_>>>()?;
        self.cx.h5(
            || format!("writing attribute `{name}` of `{at}`"),
            loc.new_attr::<VarLenUnicode>()
                .shape(values.len())
                .create(name)
                .and_then(|a| if values.is_empty() { Ok(()) } else { a.write_raw(&values) }),
        )
    }

    fn vlen(&self, at: &str, name: &str, value: &str) -> Result<VarLenUnicode> {
        value
            .parse::<VarLenUnicode>()
            .map_err(|e| self.cx.err(format!("attribute `{name}` of `{at}`: cannot store {value:?}: {e}")))
    }
}
