//! `summary.json`: the run's settings, what it cost, and its results, in one flat object.

use serde::ser::SerializeMap;

use crate::case::Value;

/// What a run came to: its settings, its cost and its results (the last diagnostics and
/// the case's comparison with exact or reference data).
#[derive(Debug, Clone)]
pub struct Summary {
    /// The case.
    pub case: String,
    /// Its dimension.
    pub dimension: usize,
    /// The scheme.
    pub scheme: String,
    /// Further settings by name (the turbulence model, its filter width, the wall condition).
    pub labels: Vec<(String, String)>,
    /// The kernel.
    pub kernel: String,
    /// The integrator.
    pub integrator: String,
    /// The case's parameters.
    pub parameters: Vec<(String, Value)>,
    /// Particles of every set.
    pub particles: usize,
    /// The memory a particle costs, estimated (columns and neighbour lists, see
    /// [`memory`](super::memory)).
    pub bytes_per_particle: f64,
    /// Steps since t = 0 (a restart counts those before it).
    pub steps: u64,
    /// The time reached.
    pub t_final: f64,
    /// The last time step.
    pub dt: f64,
    /// Worker threads.
    pub threads: usize,
    /// Wall time of the steps and outputs of this run.
    pub wall_seconds: f64,
    /// Wall time per step of this run, in milliseconds.
    pub ms_per_step: f64,
    /// The neighbour skin, as a fraction of h.
    pub skin: f64,
    /// Rebuilds of the neighbour search (binning and reordering) in this run.
    pub rebuilds: u64,
    /// The results by name: the last diagnostics, then the case's comparison.
    pub results: Vec<(String, f64)>,
    /// What looked wrong: a property written and read by nothing (the scheme's check), kinetic
    /// energy growing where nothing puts energy in, a density off its bounds (the run's watch).
    pub warnings: Vec<String>,
    /// True when the run stopped before the final time (`--max-steps`, Ctrl-C, a failure).
    pub stopped_early: bool,
    /// Why the run failed (a blow-up, a non-finite value), naming the last good snapshot;
    /// `None` for a run that did not fail. Its results are then the last good diagnostics.
    pub failed: Option<String>,
    /// Where the wall time went: each stage, the neighbour search, the integrator, the
    /// checks and the output, in seconds and as a share of `wall_seconds`.
    pub seconds_by_part: Vec<PartTime>,
    /// The sweeps of every iterated group (SPH-α's implicit smoothing, say) in this run;
    /// written only when the scheme has one.
    pub iterations: Vec<IterationCount>,
    /// The groups whose pair loops run one neighbour at a time, with the equations that keep
    /// them so (see `sph_runtime::lanes`); written only when there are some.
    pub scalar_groups: Vec<ScalarGroup>,
    /// A run over several processes: its ranks and what the first rank's halo cost; written
    /// only for such a run.
    pub halo: Option<HaloReport>,
}

/// What a run over several processes spent on its halo, as the first rank saw it (its time is
/// the `halo exchange` part of `seconds_by_part`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct HaloReport {
    /// The processes of the run.
    pub ranks: usize,
    /// The particles the first rank owned at the end.
    pub owned: usize,
    /// Its halo copies of the others' at the end.
    pub halo_particles: usize,
    /// Halo exchanges (one before every stage that sweeps pairs).
    pub exchanges: u64,
    /// Bytes the first rank sent to the others in halo exchanges, per step.
    pub bytes_sent_per_step: f64,
    /// Times the halos were made afresh (particles migrating), the first included.
    pub replans: u64,
    /// Particles the first rank sent to a new owner.
    pub migrated: u64,
    /// Times the domain was cut afresh after the first.
    pub rebalances: u64,
}

/// A group whose pair loop has no lane form.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ScalarGroup {
    /// The group.
    pub group: String,
    /// Its equations without a lane twin, and the construct of each that keeps it scalar.
    pub because: String,
}

/// How an iterated group's solves went over a run.
#[derive(Debug, Clone, serde::Serialize)]
pub struct IterationCount {
    /// The group.
    pub group: String,
    /// Times it ran (every stage of every step).
    pub runs: u64,
    /// Sweeps per run.
    pub mean_sweeps: f64,
    /// The most sweeps of one run.
    pub most_sweeps: u64,
    /// Its limit.
    pub limit: u64,
    /// Runs that stopped at the limit unconverged.
    pub unconverged: u64,
}

impl IterationCount {
    /// The account of `group` from its stage's count.
    pub fn of(group: &str, count: sph_runtime::dsl::Iterations) -> Self {
        IterationCount {
            group: group.into(),
            runs: count.runs,
            mean_sweeps: count.mean(),
            most_sweeps: count.most,
            limit: count.limit,
            unconverged: count.unconverged,
        }
    }

    /// The warning for a solve that stopped at its limit, if it did.
    pub fn warning(&self) -> Option<String> {
        (self.unconverged > 0).then(|| {
            format!(
                "the iterated group `{}` stopped at its limit of {} sweeps unconverged in {} of its {} runs: \
                 there its result is the last sweep's, not the solve's",
                self.group, self.limit, self.unconverged, self.runs
            )
        })
    }
}

/// The wall time of one part of a run.
#[derive(Debug, Clone, serde::Serialize)]
pub struct PartTime {
    /// The part: a stage's name, `neighbour search`, `integrator`, `checks` or `output`.
    pub part: String,
    /// Seconds.
    pub seconds: f64,
    /// Share of the run's wall time.
    pub share: f64,
}

impl Summary {
    /// A result or a numeric parameter by name.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.results
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
            .or_else(|| self.parameters.iter().find(|(n, _)| n == name).and_then(|(_, v)| v.as_f64()))
    }

    /// A label by name (`turbulence`, `filter_width`, `wall`).
    pub fn label(&self, name: &str) -> Option<&str> {
        self.labels.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_str())
    }

    /// The summary as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary serialises")
    }
}

impl std::ops::Index<&str> for Summary {
    type Output = f64;

    /// A result or numeric parameter; panics with the names there are when there is none.
    fn index(&self, name: &str) -> &f64 {
        self.results
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
            .or_else(|| {
                self.parameters.iter().find(|(n, _)| n == name).and_then(|(_, v)| match v {
                    Value::Real(x) => Some(x),
                    _ => None,
                })
            })
            .unwrap_or_else(|| {
                let names: Vec<&str> = self.results.iter().map(|(n, _)| n.as_str()).collect();
                panic!("the summary has no result `{name}`: it has {}", names.join(", "))
            })
    }
}

impl serde::Serialize for Summary {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(None)?;
        map.serialize_entry("case", &self.case)?;
        map.serialize_entry("dimension", &self.dimension)?;
        map.serialize_entry("scheme", &self.scheme)?;
        for (name, value) in &self.labels {
            map.serialize_entry(name, value)?;
        }
        map.serialize_entry("kernel", &self.kernel)?;
        map.serialize_entry("integrator", &self.integrator)?;
        for (name, value) in &self.parameters {
            map.serialize_entry(name, value)?;
        }
        map.serialize_entry("particles", &self.particles)?;
        map.serialize_entry("bytes_per_particle", &self.bytes_per_particle.round())?;
        map.serialize_entry("steps", &self.steps)?;
        map.serialize_entry("t_final", &self.t_final)?;
        map.serialize_entry("dt", &self.dt)?;
        map.serialize_entry("threads", &self.threads)?;
        map.serialize_entry("wall_seconds", &self.wall_seconds)?;
        map.serialize_entry("ms_per_step", &self.ms_per_step)?;
        map.serialize_entry("skin", &self.skin)?;
        map.serialize_entry("rebuilds", &self.rebuilds)?;
        for (name, value) in &self.results {
            map.serialize_entry(name, value)?;
        }
        map.serialize_entry("warnings", &self.warnings)?;
        map.serialize_entry("stopped_early", &self.stopped_early)?;
        map.serialize_entry("failed", &self.failed)?;
        map.serialize_entry("seconds_by_part", &self.seconds_by_part)?;
        if !self.iterations.is_empty() {
            map.serialize_entry("iterations", &self.iterations)?;
        }
        if !self.scalar_groups.is_empty() {
            map.serialize_entry("scalar_groups", &self.scalar_groups)?;
        }
        if let Some(halo) = &self.halo {
            map.serialize_entry("halo", halo)?;
        }
        map.end()
    }
}
