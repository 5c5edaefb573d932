//! How particle sets map onto the file: which HDF5 datasets hold which property, the names
//! of groups and attributes, and the checks that a set can be stored at all. The writer, the
//! reader and the XDMF side file all follow this one mapping.

use std::collections::BTreeMap;
use std::fmt;

use crate::particles::{ParticleSet, Particles, PropertyKind, Tag, names};

/// Root group of the solver state (`t`, `dt`, `count` as attributes).
pub(crate) const SOLVER_DATA: &str = "solver_data";
/// Attribute of `solver_data` besides PySPH's `t`, `dt`, `count`: the neighbour-search
/// rebuilds since t = 0.
pub(crate) const REBUILDS: &str = "rebuilds";
/// Root group of the particle sets.
pub(crate) const PARTICLES: &str = "particles";
/// Group of a set's per-particle datasets.
pub(crate) const ARRAYS: &str = "arrays";
/// Group of a set's vectors stored by components in [`ARRAYS`] (the position and the velocity),
/// again as `len × D` datasets: what XDMF readers take as geometry and vectors without a
/// `JOIN` function, which ParaView's Xdmf3 readers cannot read.
pub(crate) const XDMF_VECTORS: &str = "xdmf";
/// Group of a set's constants.
pub(crate) const CONSTANTS: &str = "constants";

/// Root attribute naming the producer of the file.
pub(crate) const ATTR_FORMAT: &str = "format";
/// The value of [`ATTR_FORMAT`].
pub(crate) const FORMAT: &str = "sph-runtime snapshot";
/// Root attribute: the version of this layout.
pub(crate) const ATTR_FORMAT_VERSION: &str = "format_version";
/// The value of [`ATTR_FORMAT_VERSION`].
pub(crate) const FORMAT_VERSION: i64 = 1;
/// Root attribute: the dimension `D` of the particles.
pub(crate) const ATTR_DIMENSION: &str = "dimension";
/// Attribute of `particles`: the set names, in the order of [`Particles::sets`].
pub(crate) const ATTR_SET_NAMES: &str = "set_names";
/// Root attributes: the names and values of the settings of the run that wrote the file
/// (what a restart must keep), two string arrays of one length; absent when not given.
pub(crate) const ATTR_RUN_SETTINGS: &str = "run_settings";
/// See [`ATTR_RUN_SETTINGS`].
pub(crate) const ATTR_RUN_VALUES: &str = "run_values";
/// Attribute of `particles/<set>`: the property names, in the order they were added.
pub(crate) const ATTR_PROPERTY_NAMES: &str = "property_names";
/// Attribute of `particles/<set>`: the kind of each property (`scalar`, `vector`, `tensor`).
pub(crate) const ATTR_PROPERTY_KINDS: &str = "property_kinds";

/// PySPH's per-particle tag: `tag` (int; 0 is a local, real particle).
pub(crate) const TAG: &str = "tag";
/// PySPH's processor id: `pid` (int; 0 in a serial run).
pub(crate) const PID: &str = "pid";
/// PySPH's global particle id: `gid` (unsigned int).
pub(crate) const GID: &str = "gid";
/// Dataset names that every set writes for PySPH and that no property or constant may take.
pub(crate) const RESERVED: [&str; 3] = [TAG, PID, GID];

/// PySPH's tag of a local (real) particle.
pub(crate) const PYSPH_LOCAL: i32 = 0;
/// PySPH's tag of a particle owned by another process ([`Tag::Remote`]): a halo copy, which a
/// snapshot should not hold (a distributed run writes the owners' particles); refused on reading.
pub(crate) const PYSPH_REMOTE: i32 = 1;
/// PySPH's tag of a ghost particle, which is what [`Tag::Boundary`] is written as.
pub(crate) const PYSPH_GHOST: i32 = 2;

/// Datasets of the position vector's components.
const POSITION_COMPONENTS: [&str; 3] = ["x", "y", "z"];
/// Datasets of the velocity vector's components.
const VELOCITY_COMPONENTS: [&str; 3] = ["u", "v", "w"];

/// The PySPH tag written for a particle's [`Tag`].
pub(crate) fn pysph_tag(tag: Tag) -> i32 {
    match tag {
        Tag::Real => PYSPH_LOCAL,
        Tag::Boundary => PYSPH_GHOST,
        Tag::Remote => PYSPH_REMOTE,
    }
}

/// The [`Tag`] of a PySPH tag value, if it has one.
pub(crate) fn tag_from_pysph(tag: i32) -> Option<Tag> {
    match tag {
        PYSPH_LOCAL => Some(Tag::Real),
        PYSPH_GHOST => Some(Tag::Boundary),
        _ => None,
    }
}

/// The name of a property kind in the file (`property_kinds`).
pub(crate) fn kind_name(kind: PropertyKind) -> &'static str {
    match kind {
        PropertyKind::Scalar => "scalar",
        PropertyKind::Vector => "vector",
        PropertyKind::Tensor => "tensor",
    }
}

/// The property kind named in the file, if the name is one.
pub(crate) fn kind_from_name(name: &str) -> Option<PropertyKind> {
    match name {
        "scalar" => Some(PropertyKind::Scalar),
        "vector" => Some(PropertyKind::Vector),
        "tensor" => Some(PropertyKind::Tensor),
        _ => None,
    }
}

/// Where one property's values live in `particles/<set>/arrays`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Storage {
    /// One dataset per component, `D` of them (the position as `x`, `y`, `z`; the velocity as
    /// `u`, `v`, `w`).
    Components(Vec<&'static str>),
    /// One flat dataset of `len × stride` values, the components of a particle together
    /// (row-major for tensors); `stride` is 1 for scalars.
    Flat {
        /// The dataset's name (the property's name).
        dataset: String,
        /// Values per particle.
        stride: usize,
    },
}

impl Storage {
    /// The storage of property `name` of kind `kind` in dimension `d` (at most 3 when it is
    /// the position or the velocity).
    pub(crate) fn of(name: &str, kind: PropertyKind, d: usize) -> Storage {
        let components = match (name, kind) {
            (names::POSITION, PropertyKind::Vector) => Some(&POSITION_COMPONENTS),
            (names::VELOCITY, PropertyKind::Vector) => Some(&VELOCITY_COMPONENTS),
            _ => None,
        };
        match components {
            Some(c) => Storage::Components(c[..d.min(3)].to_vec()),
            None => Storage::Flat { dataset: name.to_string(), stride: kind.components(d) },
        }
    }

    /// The dataset names, in component order.
    pub(crate) fn datasets(&self) -> Vec<&str> {
        match self {
            Storage::Components(c) => c.clone(),
            Storage::Flat { dataset, .. } => vec![dataset.as_str()],
        }
    }
}

/// One property of a set as the file describes it: its name and kind.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PropertyLayout {
    /// The property's name.
    pub name: String,
    /// What it holds per particle.
    pub kind: PropertyKind,
}

/// The shape of one particle set in a snapshot: its name, its number of particles and its
/// properties in order; everything the XDMF side file needs, without the values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SetLayout {
    /// The set's name.
    pub name: String,
    /// Number of particles.
    pub len: usize,
    /// The properties, in the order they were added to the set.
    pub properties: Vec<PropertyLayout>,
}

/// The shape of a whole snapshot: the dimension and every set's [`SetLayout`], in order. Made
/// from particles in memory with [`SnapshotLayout::of`] or from a file with
/// [`read_layout`](super::read_layout).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SnapshotLayout {
    /// The dimension `D` of the particles.
    pub dimension: usize,
    /// The sets, in the order of [`Particles::sets`].
    pub sets: Vec<SetLayout>,
}

impl SetLayout {
    /// The layout of one set.
    pub fn of<const D: usize>(set: &ParticleSet<D>) -> Self {
        SetLayout {
            name: set.name().to_string(),
            len: set.len(),
            properties: set.properties().map(|(name, kind)| PropertyLayout { name: name.to_string(), kind }).collect(),
        }
    }
}

impl SnapshotLayout {
    /// The layout of particles in memory.
    pub fn of<const D: usize>(particles: &Particles<D>) -> Self {
        SnapshotLayout { dimension: D, sets: particles.sets().iter().map(SetLayout::of).collect() }
    }
}

/// Why a name cannot be an HDF5 link name, if it cannot.
pub(crate) fn bad_link_name(name: &str) -> Option<&'static str> {
    if name.is_empty() {
        Some("it is empty")
    } else if name == "." {
        Some("`.` names the group itself in HDF5")
    } else if name.contains('/') {
        Some("it contains `/`, the HDF5 path separator")
    } else if name.contains('\0') {
        Some("it contains a NUL character")
    } else {
        None
    }
}

/// Checks that the sets can be written in this layout: names HDF5 accepts, at most three
/// dimensions, and no two properties (or a property and PySPH's `tag`, `pid`, `gid`) on the
/// same dataset name. Returns what is wrong, naming the set and property.
pub(crate) fn check_writable(layout: &SnapshotLayout) -> Result<(), String> {
    if !(1..=3).contains(&layout.dimension) {
        return Err(format!("PySPH's layout stores 1, 2 or 3 dimensions, not {}", layout.dimension));
    }
    let mut seen_sets = BTreeMap::new();
    for set in &layout.sets {
        if let Some(why) = bad_link_name(&set.name) {
            return Err(format!("particle set name `{}`: {why}", set.name));
        }
        if seen_sets.insert(set.name.as_str(), ()).is_some() {
            return Err(format!("two particle sets are named `{}`", set.name));
        }
        check_set(set, layout.dimension)?;
    }
    Ok(())
}

/// The dataset-name checks of one set.
fn check_set(set: &SetLayout, d: usize) -> Result<(), String> {
    let mut owner: BTreeMap<String, Owner<'_>> = RESERVED.iter().map(|&r| (r.to_string(), Owner::Pysph)).collect();
    for p in &set.properties {
        if let Some(why) = bad_link_name(&p.name) {
            return Err(format!("property name `{}` of particle set `{}`: {why}", p.name, set.name));
        }
        let storage = Storage::of(&p.name, p.kind, d);
        for ds in storage.datasets() {
            let me = Owner::Property(&p.name, p.kind, storage.clone());
            if let Some(other) = owner.insert(ds.to_string(), me.clone()) {
                return Err(format!(
                    "particle set `{}`: {me} and {other} would both be stored in dataset `{ds}`",
                    set.name
                ));
            }
        }
    }
    Ok(())
}

/// Checks a set's constant names: HDF5 link names, and not PySPH's `tag`, `pid`, `gid`
/// (PySPH refuses a constant named like a property when it loads the file).
pub(crate) fn check_constants(set: &str, constants: &BTreeMap<String, Vec<f64>>) -> Result<(), String> {
    for name in constants.keys() {
        if let Some(why) = bad_link_name(name) {
            return Err(format!("constant name `{name}` of particle set `{set}`: {why}"));
        }
        if RESERVED.contains(&name.as_str()) {
            return Err(format!(
                "constant `{name}` of particle set `{set}`: the name is PySPH's per-particle \
                 `{name}` array, which PySPH's loader would refuse as a constant"
            ));
        }
    }
    Ok(())
}

/// Who claims a dataset name, for the collision message.
#[derive(Debug, Clone)]
enum Owner<'a> {
    /// PySPH's own `tag`, `pid` or `gid`.
    Pysph,
    /// A property, with its storage.
    Property(&'a str, PropertyKind, Storage),
}

impl fmt::Display for Owner<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Owner::Pysph => f.write_str("PySPH's own per-particle array"),
            Owner::Property(name, kind, Storage::Components(c)) => {
                write!(f, "{kind} property `{name}` (written as datasets {})", c.join(", "))
            }
            Owner::Property(name, kind, Storage::Flat { .. }) => {
                write!(f, "{kind} property `{name}`")
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(d: usize, props: &[(&str, PropertyKind)]) -> SnapshotLayout {
        SnapshotLayout {
            dimension: d,
            sets: vec![SetLayout {
                name: "fluid".into(),
                len: 3,
                properties: props.iter().map(|&(name, kind)| PropertyLayout { name: name.into(), kind }).collect(),
            }],
        }
    }

    #[test]
    fn position_and_velocity_split_into_pysph_components() {
        use PropertyKind::*;
        assert_eq!(Storage::of("x", Vector, 2), Storage::Components(vec!["x", "y"]));
        assert_eq!(Storage::of("v", Vector, 3), Storage::Components(vec!["u", "v", "w"]));
        assert_eq!(Storage::of("gradv", Tensor, 2), Storage::Flat { dataset: "gradv".into(), stride: 4 });
        assert_eq!(Storage::of("x", Scalar, 3), Storage::Flat { dataset: "x".into(), stride: 1 });
    }

    #[test]
    fn dataset_name_collisions_are_refused_with_both_owners() {
        use PropertyKind::*;
        let err = check_writable(&layout(2, &[("x", Vector), ("y", Scalar)])).unwrap_err();
        assert_eq!(
            err,
            "particle set `fluid`: scalar property `y` and vector property `x` (written as \
             datasets x, y) would both be stored in dataset `y`"
        );
        let err = check_writable(&layout(3, &[("tag", Scalar)])).unwrap_err();
        assert_eq!(
            err,
            "particle set `fluid`: scalar property `tag` and PySPH's own per-particle array \
             would both be stored in dataset `tag`"
        );
        // In 2D the velocity has no `w`, so a scalar `w` is fine.
        assert!(check_writable(&layout(2, &[("v", Vector), ("w", Scalar)])).is_ok());
        assert!(check_writable(&layout(3, &[("v", Vector), ("w", Scalar)])).is_err());
    }

    #[test]
    fn bad_names_and_dimensions_are_refused() {
        use PropertyKind::*;
        assert!(check_writable(&layout(2, &[("a/b", Scalar)])).is_err());
        assert!(check_writable(&layout(4, &[])).is_err());
        let mut c = BTreeMap::new();
        c.insert("gid".to_string(), vec![1.0]);
        assert!(check_constants("fluid", &c).is_err());
    }
}
