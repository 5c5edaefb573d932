//! Properties that a scheme's equations write and nothing reads. A misspelt name runs without
//! error when the set holds both names (the guide's `VremanViscosity` writes `nu_t`, the
//! library's stress reads `nut` and sees zeros), so this lists them, with the similar name
//! that is read.
//!
//! "Read" is what the equations' `ACCESS` lists say: an argument taken by value (`d_p: f64`,
//! `s_m`, `d_h: &[f64]`), in any phase, at destinations or sources. A `&mut` argument may
//! read the old value too (`+=`), but what it reads feeds only the property itself, so it
//! makes the equation a writer, not a reader. The integrator (states, rates, bases), the
//! time-step rule and the pair quantities (through the runtime's own names) also read.

use std::collections::BTreeMap;
use std::fmt;

use crate::dsl::{Side, Stage};
use crate::particles::names;

use super::Scheme;

/// The runtime's own names: the pair quantities and the neighbour search read them.
const RUNTIME_NAMES: [&str; 5] =
    [names::POSITION, names::VELOCITY, names::SMOOTHING_LENGTH, names::DENSITY, names::MASS];

/// A property that some equation writes at destinations and nothing reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnreadProperty {
    /// The particle set.
    pub set: String,
    /// The property.
    pub property: String,
    /// The equations that write it, with their groups, in the scheme's order.
    pub writers: Vec<Writer>,
    /// A property of a similar name that is read, when there is one: maybe the name meant.
    pub similar: Option<SimilarName>,
}

/// An equation that writes a property, and its group.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Writer {
    /// The equation's type name.
    pub equation: String,
    /// The group's name.
    pub group: String,
}

/// A property read on the same set whose name is close to an unread one.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SimilarName {
    /// The property.
    pub property: String,
    /// Who reads it: equations' type names, or `the integrator`, `the time-step rule`.
    pub readers: Vec<String>,
}

impl fmt::Display for UnreadProperty {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let writers: Vec<String> =
            self.writers.iter().map(|w| format!("`{}` (group `{}`)", w.equation, w.group)).collect();
        write!(f, "`{}` of set `{}` is written by {} and read by nothing", self.property, self.set, join(&writers))?;
        if let Some(similar) = &self.similar {
            let readers: Vec<String> = similar.readers.iter().map(|r| quoted_reader(r)).collect();
            let verb = if readers.len() == 1 { "reads" } else { "read" };
            write!(
                f,
                "; is `{}` a misspelling of `{}`, which {} {verb}?",
                self.property,
                similar.property,
                join(&readers)
            )?;
        }
        Ok(())
    }
}

impl<const D: usize> Scheme<D> {
    /// Every property that an equation of the scheme writes at destinations and that nothing
    /// reads: no equation, the integrator, the time-step rule, the runtime (`x`, `v`, `h`,
    /// `rho`, `m`), nor the caller (`read_elsewhere`: what diagnostics or output use). See
    /// [`unread_properties`].
    pub fn unread_properties(&self, read_elsewhere: &[&str]) -> Vec<UnreadProperty> {
        unread_properties(self, read_elsewhere)
    }
}

/// Every property that an equation of `scheme` writes at destinations and that nothing
/// reads, in the order of its first writer, each with a similar name that is read (within two
/// edits, at most half the shorter name, or equal without underscores: `nu_t` and `nut`).
pub fn unread_properties<const D: usize>(scheme: &Scheme<D>, read_elsewhere: &[&str]) -> Vec<UnreadProperty> {
    let uses = Uses::of(scheme);
    uses.written
        .iter()
        .filter(|((set, property), _)| {
            !uses.read.contains_key(&(set.clone(), property.clone()))
                && !RUNTIME_NAMES.contains(&property.as_str())
                && !read_elsewhere.contains(&property.as_str())
        })
        .map(|((set, property), writers)| UnreadProperty {
            set: set.clone(),
            property: property.clone(),
            writers: writers.clone(),
            similar: uses.similar(set, property),
        })
        .collect()
}

/// Who writes and who reads each (set, property) of a scheme.
#[derive(Default)]
struct Uses {
    /// Written at destinations, in the order of the first writer.
    written: Vec<((String, String), Vec<Writer>)>,
    /// Read, with the readers in the scheme's order.
    read: BTreeMap<(String, String), Vec<String>>,
}

impl Uses {
    fn of<const D: usize>(scheme: &Scheme<D>) -> Self {
        let mut uses = Uses::default();
        for stage in scheme.stages.iter().chain(&scheme.post_step) {
            uses.add_stage(stage.as_ref());
        }
        for v in scheme.integrator.variables() {
            for property in
                [Some(&v.state), Some(&v.rate), v.base.as_ref(), v.extra_rate.as_ref()].into_iter().flatten()
            {
                uses.add_read(&v.set, property, "the integrator");
            }
        }
        for (set, property) in scheme.time_step.reads() {
            uses.add_read(set, property, "the time-step rule");
        }
        uses
    }

    fn add_stage<const D: usize>(&mut self, stage: &dyn Stage<D>) {
        for equation in stage.describe() {
            for access in equation.access {
                let (property, name) = (access.property, equation.name);
                match (access.side, access.write) {
                    (Side::Dst, true) => self.add_writer(stage.destination(), property, name, stage.name()),
                    (Side::Dst, false) => self.add_read(stage.destination(), property, name),
                    // Sources are read only.
                    (Side::Src, _) => stage.sources().iter().for_each(|set| self.add_read(set, property, name)),
                    // Set constants are not properties.
                    (Side::Const, _) => {}
                }
            }
        }
    }

    fn add_writer(&mut self, set: &str, property: &str, equation: &str, group: &str) {
        let writer = Writer { equation: equation.into(), group: group.into() };
        match self.written.iter_mut().find(|((s, p), _)| s == set && p == property) {
            Some((_, writers)) if writers.contains(&writer) => {}
            Some((_, writers)) => writers.push(writer),
            None => self.written.push(((set.into(), property.into()), vec![writer])),
        }
    }

    fn add_read(&mut self, set: &str, property: &str, reader: &str) {
        let readers = self.read.entry((set.into(), property.into())).or_default();
        if !readers.iter().any(|r| r == reader) {
            readers.push(reader.into());
        }
    }

    /// The read property of `set` whose name is closest to `property`, if close enough.
    fn similar(&self, set: &str, property: &str) -> Option<SimilarName> {
        self.read
            .iter()
            .filter(|((s, _), _)| s == set)
            .filter_map(|((_, p), readers)| name_distance(property, p).map(|d| (d, p, readers)))
            .min_by_key(|(d, _, _)| *d)
            .map(|(_, p, readers)| SimilarName { property: p.clone(), readers: readers.clone() })
    }
}

/// How far apart two names are when one may be a misspelling of the other: 0 when they differ
/// by underscores only, else their edit distance if at most 2 and at most half the shorter
/// name (`p` and `m` are one edit apart, and unrelated), unless one is the other with letters
/// added before or after: a derived name (the rate `arho` of `rho`, the average `pavg` of `p`).
fn name_distance(a: &str, b: &str) -> Option<usize> {
    if a.replace('_', "") == b.replace('_', "") {
        return Some(0);
    }
    let (short, long) = if a.len() <= b.len() { (a, b) } else { (b, a) };
    if long.starts_with(short) || long.ends_with(short) {
        return None;
    }
    let d = edit_distance(a, b);
    let shorter = a.chars().count().min(b.chars().count());
    (d <= 2 && 2 * d <= shorter).then_some(d)
}

/// Levenshtein distance (the macro crate has its own: a proc-macro crate exports only macros).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != *cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}

/// An equation's name in backquotes; `the integrator` and `the time-step rule` as they are.
fn quoted_reader(reader: &str) -> String {
    if reader.starts_with("the ") { reader.into() } else { format!("`{reader}`") }
}

/// `a`, `a and b`, `a, b and c`.
fn join(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dsl::Group;
    use crate::integrator::{Integrated, Integrator, IntegratorKind};
    use crate::kernel::CubicSpline;
    use crate::solver::TimeStep;
    use crate::{Tensor, Vector, equation};

    struct VelocityGradient;

    #[equation]
    impl VelocityGradient {
        fn initialize(&self, d_gradv: &mut Tensor<D>) {
            *d_gradv = Tensor::zeros();
        }
        fn interact(&self, d_gradv: &mut Tensor<D>, s_m: f64, s_rho: f64, vij: Vector<D>, dwij: Vector<D>) {
            *d_gradv -= vij * dwij.transpose() * (s_m / s_rho);
        }
    }

    /// The guide's model, which writes `nu_t`.
    struct VremanViscosity;

    #[equation]
    impl VremanViscosity {
        fn post_loop(&self, d_gradv: Tensor<D>, d_nu_t: &mut f64) {
            *d_nu_t = d_gradv.norm();
        }
    }

    /// The library's stress, which reads `nut`.
    struct EddyViscosityStress;

    #[equation]
    impl EddyViscosityStress {
        fn post_loop(&self, d_gradv: Tensor<D>, d_nut: f64, d_tau: &mut Tensor<D>) {
            *d_tau = d_gradv * d_nut;
        }
    }

    struct StressDivergence;

    #[equation]
    impl StressDivergence {
        fn initialize(&self, d_acc: &mut Vector<D>) {
            *d_acc = Vector::zeros();
        }
        fn interact(&self, d_acc: &mut Vector<D>, s_m: f64, d_tau: Tensor<D>, s_tau: Tensor<D>, dwij: Vector<D>) {
            *d_acc += (d_tau + s_tau) * dwij * s_m;
        }
    }

    /// Counts neighbours and reads the count in `post_loop`: a sum read by its own writer.
    struct Shepard;

    #[equation]
    impl Shepard {
        fn initialize(&self, d_wsum: &mut f64) {
            *d_wsum = 0.0;
        }
        fn interact(&self, d_wsum: &mut f64, s_m: f64, s_rho: f64, wij: f64) {
            *d_wsum += s_m / s_rho * wij;
        }
        fn post_loop(&self, d_wsum: f64, d_rho: &mut f64, d_nnbr: &mut f64) {
            *d_rho /= d_wsum;
            *d_nnbr = d_wsum;
        }
    }

    /// Adds to `nnbr` as well: both equations only write it.
    struct CountNeighbours;

    #[equation]
    impl CountNeighbours {
        fn interact(&self, d_nnbr: &mut f64) {
            *d_nnbr += 1.0;
        }
    }

    /// The pressure of a set, read at the neighbours of another.
    struct Pressure;

    #[equation]
    impl Pressure {
        fn post_loop(&self, d_rho: f64, d_p: &mut f64) {
            *d_p = d_rho - 1.0;
        }
    }

    struct BoundaryPressureForce;

    #[equation]
    impl BoundaryPressureForce {
        fn interact(&self, d_acc: &mut Vector<D>, s_p: f64, dwij: Vector<D>) {
            *d_acc -= dwij * s_p;
        }
    }

    fn scheme(stages: Vec<Box<dyn Stage<2>>>, variables: Vec<Integrated>) -> Scheme<2> {
        Scheme::new("test", stages, Integrator::new(IntegratorKind::Euler, variables), TimeStep::Fixed(1e-3))
    }

    fn motion(set: &str) -> Vec<Integrated> {
        vec![Integrated::new(set, "v", "acc"), Integrated::new(set, "x", "v")]
    }

    /// The guide's turbulence model, on the library's stress and force.
    fn guide_scheme() -> Scheme<2> {
        let k = CubicSpline;
        scheme(
            vec![
                Group::new("model", "fluid", &["fluid"], k, (VelocityGradient, VremanViscosity, EddyViscosityStress))
                    .boxed(),
                Group::new("momentum", "fluid", &["fluid"], k, (StressDivergence,)).boxed(),
            ],
            motion("fluid"),
        )
    }

    #[test]
    fn a_misspelt_name_is_reported_with_the_name_read() {
        let unread = guide_scheme().unread_properties(&[]);
        assert_eq!(
            unread,
            [UnreadProperty {
                set: "fluid".into(),
                property: "nu_t".into(),
                writers: vec![Writer { equation: "VremanViscosity".into(), group: "model".into() }],
                similar: Some(SimilarName { property: "nut".into(), readers: vec!["EddyViscosityStress".into()] }),
            }]
        );
        assert_eq!(
            unread[0].to_string(),
            "`nu_t` of set `fluid` is written by `VremanViscosity` (group `model`) and read by nothing; \
             is `nu_t` a misspelling of `nut`, which `EddyViscosityStress` reads?"
        );
    }

    #[test]
    fn a_sum_read_in_post_loop_is_read_and_one_only_accumulated_is_not() {
        let k = CubicSpline;
        let scheme = scheme(
            vec![Group::new("density", "fluid", &["fluid"], k, (Shepard, CountNeighbours)).boxed()],
            motion("fluid"),
        );
        let unread = scheme.unread_properties(&[]);
        let names: Vec<&str> = unread.iter().map(|u| u.property.as_str()).collect();
        // `wsum` is read in `post_loop`; `rho` is the runtime's; `nnbr` is written twice and
        // never read.
        assert_eq!(names, ["nnbr"]);
        assert_eq!(
            unread[0].to_string(),
            "`nnbr` of set `fluid` is written by `Shepard` (group `density`) and `CountNeighbours` \
             (group `density`) and read by nothing"
        );
        assert!(scheme.unread_properties(&["nnbr"]).is_empty());
    }

    #[test]
    fn the_integrator_and_the_time_step_rule_read() {
        let k = CubicSpline;
        let stages = || vec![Group::new("momentum", "fluid", &["fluid"], k, (StressDivergence,)).boxed()];
        // `acc` is the rate of `v` here, and `tau` is read at the neighbours.
        assert!(scheme(stages(), motion("fluid")).unread_properties(&[]).is_empty());
        // Without an integrated velocity, nothing reads `acc`...
        let mut still = scheme(stages(), vec![]);
        assert_eq!(still.unread_properties(&[]).len(), 1);
        // ...unless the force limit of the time step does.
        still.time_step = TimeStep::Adaptive {
            sets: vec!["fluid".into()],
            c0: 10.0,
            nu: 0.0,
            cfl: 0.25,
            viscous: 0.125,
            force: 0.25,
        };
        assert!(still.unread_properties(&[]).is_empty());
        // A transport velocity reads its base and its rate.
        let transport = vec![
            Integrated::new("fluid", "v", "au"),
            Integrated::transport("fluid", "vhat", "v", "acc"),
            Integrated::new("fluid", "x", "vhat"),
        ];
        let unread = scheme(stages(), transport).unread_properties(&[]);
        assert!(unread.is_empty(), "{unread:?}");
    }

    #[test]
    fn reads_are_counted_on_the_set_read() {
        let k = CubicSpline;
        // `p` of `wall` is read at the neighbours of `fluid`; `p` of `fluid` by nothing.
        let scheme = scheme(
            vec![
                Group::new("wall pressure", "wall", &[], k, (Pressure,)).boxed(),
                Group::new("fluid pressure", "fluid", &[], k, (Pressure,)).boxed(),
                Group::new("force", "fluid", &["wall"], k, (BoundaryPressureForce,)).boxed(),
            ],
            motion("fluid"),
        );
        let unread = scheme.unread_properties(&[]);
        assert_eq!(unread.len(), 1, "{unread:?}");
        assert_eq!((unread[0].set.as_str(), unread[0].property.as_str()), ("fluid", "p"));
        // The same name read on another set is not offered as the name meant.
        assert_eq!(unread[0].similar, None);
    }

    #[test]
    fn similar_names_are_close_relative_to_their_length() {
        assert_eq!(name_distance("nu_t", "nut"), Some(0));
        assert_eq!(name_distance("grad_v", "gradv"), Some(0));
        assert_eq!(name_distance("arho", "aroh"), Some(2));
        assert_eq!(name_distance("nut", "nit"), Some(1));
        // One letter in three is a different name; two in three too.
        assert_eq!(name_distance("p", "m"), None);
        assert_eq!(name_distance("cs", "au"), None);
        assert_eq!(name_distance("tau", "acc"), None);
        // A rate or an average of a property is its own name.
        assert_eq!(name_distance("arho", "rho"), None);
        assert_eq!(name_distance("pavg", "p"), None);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }
}
