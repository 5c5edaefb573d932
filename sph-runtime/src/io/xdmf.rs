//! XDMF side files: small XML files that tell ParaView how to read the particle datasets of
//! snapshots, one snapshot ([`write_xdmf`]) or a whole run ([`write_xdmf_series`]).
//!
//! Each particle set is one `Uniform` grid of `Polyvertex` topology (one vertex per particle)
//! inside a spatial collection that carries the snapshot's `Time`; a series is a temporal
//! collection of those. Every `DataItem` is a plain HDF5 dataset of the stated dimensions, no
//! `Function` item: ParaView's Xdmf3 readers crash on a geometry joined with `JOIN` and skip
//! joined vectors. The geometry is `XY` (2D) or `XYZ` (3D), types both the XDMF 2 and XDMF 3
//! readers define, read from the `len × D` copy of the position in `particles/<set>/xdmf`;
//! the velocity is a `Vector` read from its copy there (PySPH's per-component `x`, `y`, `u`,
//! ... stay in `arrays`, for its loader). Every scalar is a `Scalar` attribute; other vectors
//! and tensors are read straight from their flat dataset, shaped `len × stride`: `Vector`,
//! `Tensor` (`len × 9`) for a 3D tensor, and `Matrix` (`len × 2 × 2`) for a 2D one, whose
//! nine-component `Tensor` type does not fit. Two-component vectors are padded to three by the
//! readers. The position is the geometry and is not repeated as an attribute.
//!
//! Checked with ParaView 5.11's `pvbatch` (Debian's `python3-paraview`): its "XDMF Reader"
//! (XDMF 2) and both Xdmf3 readers ("Xdmf3ReaderS", "Xdmf3ReaderT") open a 2D and a 3D run's
//! series with every time step, every attribute and the points' values equal to the HDF5's
//! (docs/reliability.md says how).
//!
//! Sets with no particle are left out: a grid of no points is not valid in XDMF.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use super::layout::{self, SetLayout, SnapshotLayout, Storage};
use super::{FileContext, SolverInfo, partial_path};
use crate::error::Result;
use crate::particles::{Particles, PropertyKind, names};

/// One snapshot in an XDMF file: which HDF5 file holds it, the shape of its particles and its
/// time.
#[derive(Debug, Clone, PartialEq)]
pub struct XdmfSnapshot {
    /// The HDF5 file as the XDMF file references it: a path relative to the XDMF file's
    /// folder (usually just the file name, with both files side by side) or an absolute one.
    pub h5_file: String,
    /// The sets and properties in the file.
    pub layout: SnapshotLayout,
    /// The snapshot's time.
    pub t: f64,
}

impl XdmfSnapshot {
    /// The entry for particles written (or to be written) to `h5_file`.
    pub fn of<const D: usize>(h5_file: impl Into<String>, particles: &Particles<D>, info: &SolverInfo) -> Self {
        XdmfSnapshot { h5_file: h5_file.into(), layout: SnapshotLayout::of(particles), t: info.t }
    }
}

/// Writes an XDMF file for one snapshot: `h5_file_name` is the HDF5 file as the XDMF file
/// references it (relative to the XDMF file's folder, or absolute).
pub fn write_xdmf<const D: usize>(
    path_xdmf: impl AsRef<Path>,
    h5_file_name: &str,
    particles: &Particles<D>,
    info: &SolverInfo,
) -> Result<()> {
    let path = path_xdmf.as_ref();
    let cx = FileContext::new(path, "cannot write XDMF file");
    let snapshot = XdmfSnapshot::of(h5_file_name, particles, info);
    let mut x = Xml::default();
    x.prologue();
    x.open("Domain", &[]);
    spatial(&cx, &mut x, &snapshot, "snapshot")?;
    x.close("Domain");
    x.epilogue();
    write_text(&cx, path, &x.out)
}

/// Writes one XDMF file for a whole run: a temporal collection of `snapshots`, in the order
/// given (which should be increasing time). ParaView opens the run as one time series.
pub fn write_xdmf_series(path: impl AsRef<Path>, snapshots: &[XdmfSnapshot]) -> Result<()> {
    let path = path.as_ref();
    let cx = FileContext::new(path, "cannot write XDMF file");
    let mut x = Xml::default();
    x.prologue();
    x.open("Domain", &[]);
    x.open("Grid", &[("Name", "run"), ("GridType", "Collection"), ("CollectionType", "Temporal")]);
    for (i, s) in snapshots.iter().enumerate() {
        spatial(&cx, &mut x, s, &format!("snapshot {i}"))?;
    }
    x.close("Grid");
    x.close("Domain");
    x.epilogue();
    write_text(&cx, path, &x.out)
}

/// Writes `text` to `<path>.partial`, then renames it to `path`.
fn write_text(cx: &FileContext, path: &Path, text: &str) -> Result<()> {
    let partial = partial_path(path);
    fs::write(&partial, text).and_then(|()| fs::rename(&partial, path)).map_err(|e| {
        let _ = fs::remove_file(&partial);
        cx.err(super::write_failure(&e))
    })
}

/// The spatial collection of one snapshot: its time and one grid per non-empty set.
fn spatial(cx: &FileContext, x: &mut Xml, s: &XdmfSnapshot, name: &str) -> Result<()> {
    let d = s.layout.dimension;
    if !(2..=3).contains(&d) {
        return Err(cx.err(format!("XDMF geometry needs 2 or 3 dimensions; `{}` holds {d}D particles", s.h5_file)));
    }
    layout::check_writable(&s.layout).map_err(|e| cx.err(e))?;
    x.open("Grid", &[("Name", name), ("GridType", "Collection"), ("CollectionType", "Spatial")]);
    x.empty("Time", &[("Value", &format!("{:?}", s.t))]);
    for set in s.layout.sets.iter().filter(|set| set.len > 0) {
        set_grid(cx, x, &s.h5_file, set, d)?;
    }
    x.close("Grid");
    Ok(())
}

/// The grid of one particle set.
fn set_grid(cx: &FileContext, x: &mut Xml, h5: &str, set: &SetLayout, d: usize) -> Result<()> {
    let has_position = set.properties.iter().any(|p| p.name == names::POSITION && p.kind == PropertyKind::Vector);
    if !has_position {
        return Err(cx.err(format!(
            "particle set `{}` of `{h5}` has no position vector `{}` to place its particles",
            set.name,
            names::POSITION
        )));
    }
    let n = set.len;
    let source = |group: &str, dataset: &str| format!("{h5}:/{}/{}/{group}/{dataset}", layout::PARTICLES, set.name);

    x.open("Grid", &[("Name", &set.name), ("GridType", "Uniform")]);
    x.empty(
        "Topology",
        &[("TopologyType", "Polyvertex"), ("NumberOfElements", &n.to_string()), ("NodesPerElement", "1")],
    );
    x.open("Geometry", &[("GeometryType", if d == 3 { "XYZ" } else { "XY" })]);
    x.heavy(&[n, d], &source(layout::XDMF_VECTORS, names::POSITION));
    x.close("Geometry");

    // The position is the geometry, not an attribute.
    for p in set.properties.iter().filter(|p| !(p.name == names::POSITION && p.kind == PropertyKind::Vector)) {
        let (attribute_type, dims) = match p.kind {
            PropertyKind::Scalar => ("Scalar", vec![n]),
            PropertyKind::Vector => ("Vector", vec![n, d]),
            PropertyKind::Tensor if d == 3 => ("Tensor", vec![n, d * d]),
            PropertyKind::Tensor => ("Matrix", vec![n, d, d]),
        };
        // A vector split into components in `arrays` is read from its `len × D` copy.
        let data = match Storage::of(&p.name, p.kind, d) {
            Storage::Components(_) => source(layout::XDMF_VECTORS, &p.name),
            Storage::Flat { dataset, .. } => source(layout::ARRAYS, &dataset),
        };
        x.open("Attribute", &[("Name", &p.name), ("AttributeType", attribute_type), ("Center", "Node")]);
        x.heavy(&dims, &data);
        x.close("Attribute");
    }
    x.close("Grid");
    Ok(())
}

/// A tiny indenting XML writer; attribute values and text are escaped.
#[derive(Default)]
struct Xml {
    out: String,
    depth: usize,
}

impl Xml {
    fn prologue(&mut self) {
        self.out.push_str("<?xml version=\"1.0\" ?>\n");
        self.out.push_str("<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n");
        self.open("Xdmf", &[("Version", "3.0")]);
    }

    fn epilogue(&mut self) {
        self.close("Xdmf");
    }

    fn tag(&mut self, name: &str, attrs: &[(&str, &str)], end: &str) {
        let _ = write!(self.out, "{:1$}<{name}", "", 2 * self.depth);
        for (k, v) in attrs {
            let _ = write!(self.out, " {k}=\"{}\"", escape(v));
        }
        self.out.push_str(end);
    }

    fn open(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.tag(name, attrs, ">\n");
        self.depth += 1;
    }

    fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) {
        self.tag(name, attrs, "/>\n");
    }

    fn close(&mut self, name: &str) {
        self.depth -= 1;
        let _ = writeln!(self.out, "{:1$}</{name}>", "", 2 * self.depth);
    }

    /// A DataItem reading 64-bit floats of the given dimensions from an HDF5 dataset.
    fn heavy(&mut self, dims: &[usize], source: &str) {
        let dims = dims.iter().map(usize::to_string).collect::<Vec<_>>().join(" ");
        self.tag(
            "DataItem",
            &[("Dimensions", &dims), ("NumberType", "Float"), ("Precision", "8"), ("Format", "HDF")],
            ">",
        );
        let _ = writeln!(self.out, "{}</DataItem>", escape(source));
    }
}

/// Escapes XML's five special characters.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;
    use crate::io::test_support::{info, sample};
    use crate::io::{read_layout, write_snapshot};
    use crate::particles::ParticleSet;

    /// One element of a parsed XML file: its path from the root (`Xdmf/Domain/Grid`), its
    /// attributes and its text.
    #[derive(Debug)]
    struct Element {
        path: String,
        attrs: BTreeMap<String, String>,
        text: String,
    }

    fn unescape(s: &str) -> String {
        s.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&apos;", "'").replace("&amp;", "&")
    }

    /// A minimal XML reader: checks that every tag is closed in order and that attributes
    /// are `name="value"`; skips the declaration and the DOCTYPE. Panics on malformed input.
    fn parse(xml: &str) -> Vec<Element> {
        let mut out: Vec<Element> = Vec::new();
        let mut open: Vec<(String, usize)> = Vec::new();
        let mut rest = xml;
        while let Some(start) = rest.find('<') {
            let text = rest[..start].trim();
            if !text.is_empty() {
                let &(_, i) = open.last().expect("text outside the root");
                out[i].text.push_str(&unescape(text));
            }
            let end = rest[start..].find('>').expect("unclosed tag") + start;
            let tag = &rest[start + 1..end];
            rest = &rest[end + 1..];
            if tag.starts_with('?') || tag.starts_with('!') {
                continue;
            }
            if let Some(name) = tag.strip_prefix('/') {
                let (top, _) = open.pop().expect("closing tag without an open one");
                assert_eq!(top, name, "tags closed out of order");
                continue;
            }
            let self_closing = tag.ends_with('/');
            let tag = tag.trim_end_matches('/');
            let (name, mut attrs_text) = tag.split_once(' ').unwrap_or((tag, ""));
            let mut attrs = BTreeMap::new();
            loop {
                attrs_text = attrs_text.trim_start();
                if attrs_text.is_empty() {
                    break;
                }
                let (key, after) = attrs_text.split_once("=\"").expect("attribute without =\"");
                let (value, after) = after.split_once('"').expect("unterminated attribute");
                assert!(!key.contains(' '), "bad attribute name {key:?}");
                attrs.insert(key.to_string(), unescape(value));
                attrs_text = after;
            }
            let mut path: Vec<&str> = open.iter().map(|(n, _)| n.as_str()).collect();
            path.push(name);
            out.push(Element { path: path.join("/"), attrs, text: String::new() });
            if !self_closing {
                open.push((name.to_string(), out.len() - 1));
            }
        }
        assert!(open.is_empty(), "unclosed elements: {open:?}");
        assert!(rest.trim().is_empty());
        out
    }

    /// Checks that every `DataItem` is a plain HDF one (no `Function`, which the Xdmf3 readers
    /// cannot read) naming a dataset of the file that holds as many values as its `Dimensions`
    /// say, in that shape for the `len × D` copies of the vectors (PySPH's strided arrays are
    /// flat); returns how many were checked.
    fn check_heavy_data(elements: &[Element], dir: &Path) -> usize {
        let items = elements.iter().filter(|e| e.path.ends_with("/DataItem"));
        assert!(items.clone().all(|e| e.attrs.get("Format").map(String::as_str) == Some("HDF")));
        assert!(elements.iter().all(|e| !e.attrs.contains_key("Function") && !e.attrs.contains_key("ItemType")));
        let mut checked = 0;
        for e in items {
            let (file, dataset) = e.text.split_once(':').expect("file:dataset");
            let f = hdf5::File::open(dir.join(file)).unwrap();
            let ds = f.dataset(dataset).unwrap_or_else(|_| panic!("{dataset} in {file}"));
            let dims: Vec<usize> = e.attrs["Dimensions"].split(' ').map(|d| d.parse::<usize>().unwrap()).collect();
            assert_eq!(ds.size(), dims.iter().product::<usize>(), "{}", e.text);
            if dataset.contains("/xdmf/") {
                assert_eq!(ds.shape(), dims, "{}", e.text);
            }
            assert!(ds.dtype().unwrap().is::<f64>());
            assert_eq!(e.attrs["Precision"], "8");
            checked += 1;
        }
        checked
    }

    fn find<'a>(elements: &'a [Element], path: &str, name: &str) -> &'a Element {
        elements
            .iter()
            .find(|e| e.path == path && e.attrs.get("Name").map(String::as_str) == Some(name))
            .unwrap_or_else(|| panic!("no {path} named {name}"))
    }

    const SET: &str = "Xdmf/Domain/Grid/Grid";
    const ATTRIBUTE: &str = "Xdmf/Domain/Grid/Grid/Attribute";

    #[test]
    fn a_3d_xdmf_file_is_well_formed_and_names_existing_datasets() {
        let dir = tempfile::tempdir().unwrap();
        let particles = sample::<3>();
        write_snapshot(dir.path().join("tgv_5.hdf5"), &particles, &info()).unwrap();
        write_xdmf(dir.path().join("tgv_5.xdmf"), "tgv_5.hdf5", &particles, &info()).unwrap();
        let xml = fs::read_to_string(dir.path().join("tgv_5.xdmf")).unwrap();
        let e = parse(&xml);

        assert_eq!(e[0].path, "Xdmf");
        assert_eq!(e[0].attrs["Version"], "3.0");
        let time = e.iter().find(|e| e.path == "Xdmf/Domain/Grid/Time").unwrap();
        assert_eq!(time.attrs["Value"].parse::<f64>().unwrap(), info().t);
        // Sets in order, the empty `probe` left out.
        let grids: Vec<&str> = e.iter().filter(|e| e.path == SET).map(|e| e.attrs["Name"].as_str()).collect();
        assert_eq!(grids, ["wall", "fluid"]);
        let topology = e.iter().filter(|e| e.path == "Xdmf/Domain/Grid/Grid/Topology").nth(1).unwrap();
        assert_eq!(topology.attrs["TopologyType"], "Polyvertex");
        assert_eq!(topology.attrs["NumberOfElements"], "7");
        let geometry = e.iter().find(|e| e.path == "Xdmf/Domain/Grid/Grid/Geometry").unwrap();
        assert_eq!(geometry.attrs["GeometryType"], "XYZ");
        let position = e.iter().find(|e| e.path == "Xdmf/Domain/Grid/Grid/Geometry/DataItem").unwrap();
        assert!(position.text.ends_with("/particles/wall/xdmf/x"), "{}", position.text);

        let kinds: Vec<(&str, &str)> = e
            .iter()
            .filter(|e| e.path == ATTRIBUTE)
            .map(|e| (e.attrs["Name"].as_str(), e.attrs["AttributeType"].as_str()))
            .collect();
        assert_eq!(
            kinds,
            [
                ("m", "Scalar"),
                ("rho", "Scalar"),
                ("v", "Vector"),
                ("gradv", "Tensor"),
                ("p", "Scalar"),
                ("a", "Vector")
            ]
        );
        let v = e.iter().find(|e| e.text.ends_with("/particles/fluid/xdmf/v")).unwrap();
        assert_eq!(v.attrs["Dimensions"], "7 3");
        // The wall's position, m, rho; the fluid's position, v, gradv, p, a.
        assert_eq!(check_heavy_data(&e, dir.path()), 8);
        let gradv = find(&e, ATTRIBUTE, "gradv");
        assert_eq!(gradv.attrs["Center"], "Node");
    }

    #[test]
    fn a_2d_xdmf_file_joins_x_and_y_into_xy() {
        let dir = tempfile::tempdir().unwrap();
        let particles = sample::<2>();
        write_snapshot(dir.path().join("tgv_5.hdf5"), &particles, &info()).unwrap();
        write_xdmf(dir.path().join("tgv_5.xdmf"), "tgv_5.hdf5", &particles, &info()).unwrap();
        let e = parse(&fs::read_to_string(dir.path().join("tgv_5.xdmf")).unwrap());
        let geometry = e.iter().find(|e| e.path == "Xdmf/Domain/Grid/Grid/Geometry").unwrap();
        assert_eq!(geometry.attrs["GeometryType"], "XY");
        let position = e.iter().find(|e| e.path == "Xdmf/Domain/Grid/Grid/Geometry/DataItem").unwrap();
        assert_eq!(position.attrs["Dimensions"], "3 2");
        assert_eq!(find(&e, ATTRIBUTE, "gradv").attrs["AttributeType"], "Matrix");
        let gradv_data = e.iter().find(|e| e.text.ends_with("fluid/arrays/gradv")).unwrap();
        assert_eq!(gradv_data.attrs["Dimensions"], "7 2 2");
        // The wall's position, m, rho; the fluid's position, v, gradv, p, a.
        assert_eq!(check_heavy_data(&e, dir.path()), 8);
    }

    #[test]
    fn a_series_is_one_temporal_collection_of_every_snapshot() {
        let dir = tempfile::tempdir().unwrap();
        let mut snapshots = Vec::new();
        for count in [0u64, 10, 20] {
            let mut particles = sample::<3>();
            // The number of particles may change over a run.
            particles.get_mut("fluid").unwrap().add_particles(count as usize / 10);
            let at = SolverInfo { t: count as f64 * 0.05, dt: 0.05, count, rebuilds: 0 };
            let name = crate::io::snapshot_file_name("tgv", count);
            write_snapshot(dir.path().join(&name), &particles, &at).unwrap();
            let (layout, read_at) = read_layout(dir.path().join(&name)).unwrap();
            snapshots.push(XdmfSnapshot { h5_file: name, layout, t: read_at.t });
        }
        write_xdmf_series(dir.path().join("tgv.xdmf"), &snapshots).unwrap();
        let e = parse(&fs::read_to_string(dir.path().join("tgv.xdmf")).unwrap());
        let run = e.iter().find(|e| e.path == "Xdmf/Domain/Grid").unwrap();
        assert_eq!(run.attrs["CollectionType"], "Temporal");
        let times: Vec<f64> = e
            .iter()
            .filter(|e| e.path == "Xdmf/Domain/Grid/Grid/Time")
            .map(|e| e.attrs["Value"].parse().unwrap())
            .collect();
        assert_eq!(times, [0.0, 0.5, 1.0]);
        let sizes: Vec<&str> = e
            .iter()
            .filter(|e| e.path == "Xdmf/Domain/Grid/Grid/Grid/Topology")
            .map(|e| e.attrs["NumberOfElements"].as_str())
            .collect();
        assert_eq!(sizes, ["3", "7", "3", "8", "3", "9"]);
        assert_eq!(check_heavy_data(&e, dir.path()), 3 * 8);
    }

    #[test]
    fn names_are_escaped_and_sets_without_position_refused() {
        let dir = tempfile::tempdir().unwrap();
        let mut set = ParticleSet::<2>::new("a&b \"c\"", 2);
        set.add_property("x", PropertyKind::Vector).unwrap();
        set.add_property("<p>", PropertyKind::Scalar).unwrap();
        let mut particles = Particles::new();
        particles.add(set).unwrap();
        let path = dir.path().join("odd.xdmf");
        write_xdmf(&path, "odd_0.hdf5", &particles, &info()).unwrap();
        let e = parse(&fs::read_to_string(&path).unwrap());
        find(&e, SET, "a&b \"c\"");
        find(&e, ATTRIBUTE, "<p>");

        let mut no_position = ParticleSet::<2>::new("cloud", 2);
        no_position.add_property("rho", PropertyKind::Scalar).unwrap();
        let mut particles = Particles::new();
        particles.add(no_position).unwrap();
        let err = write_xdmf(&path, "cloud_0.hdf5", &particles, &info()).unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "cannot write XDMF file `{}`: particle set `cloud` of `cloud_0.hdf5` has no \
                 position vector `x` to place its particles",
                path.display()
            )
        );
        let one_d = crate::io::test_support::sample::<1>();
        let err = write_xdmf(&path, "line_0.hdf5", &one_d, &info()).unwrap_err();
        assert!(err.to_string().contains("XDMF geometry needs 2 or 3 dimensions"), "{err}");
    }
}
