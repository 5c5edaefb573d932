//! A restart is the run it continues. Every snapshot carries the settings of its run as the
//! command line had them ([`record`]: the case, its parameters, the scheme, the model and its
//! settings, the kernel, the integrator, the skin, a fixed step, the wall condition, the
//! program's version). `--restart` takes them from the snapshot ([`continued`]): an option
//! left out gets the snapshot's value, and one given with another value is an error naming
//! both. Only what may change between the parts of one run is free: [`FREE`].

use std::path::Path;

use clap::ArgMatches;
use clap::parser::ValueSource;
use sph_runtime::io::read_run_settings;

use crate::cases::CaseEntry;

/// The options a restart may change: when it ends, how often it writes, where, how fast.
pub const FREE: [&str; 10] =
    ["tf", "outputs", "rows-per-output", "threads", "restart", "overwrite", "quiet", "max-steps", "out", "help"];

/// The settings of the run `matches` describes, as (option, value): the case and the
/// program's version first, then every option but the [`FREE`] ones that has a value (a
/// default counts), numbers written one way (`1e4` and `10000` are one value), and the
/// integrator the run uses (`integrator`, the scheme's own when none is given).
pub fn record(case: &CaseEntry, matches: &ArgMatches, integrator: &str) -> Vec<(String, String)> {
    let mut record = vec![("case".to_string(), case.name.to_string()), ("version".into(), version())];
    for arg in super::command(case).get_arguments() {
        let Some(long) = arg.get_long() else { continue };
        if FREE.contains(&long) {
            continue;
        }
        if long == "integrator" {
            record.push((long.into(), integrator.into()));
            continue;
        }
        let Some(raw) = matches.get_raw(arg.get_id().as_str()) else { continue };
        let value: Vec<String> = raw.map(|v| canonical(&v.to_string_lossy())).collect();
        record.push((long.into(), value.join(" ")));
    }
    record
}

/// The words of `sph run CASE` (after the case) that continue the run of the snapshot `file`:
/// `args` with every recorded option it leaves out added with the snapshot's value. An option
/// given with a value other than the snapshot's, or one the snapshot's run did not have, is an
/// error naming both; so is a snapshot of another case. A snapshot without settings (written
/// by an older version, or by a run set up in code) cannot be checked: a note says so.
pub fn continued(case: &CaseEntry, args: &[String], matches: &ArgMatches, file: &Path) -> Result<Vec<String>, String> {
    let shown = file.display();
    let recorded = match read_run_settings(file).map_err(|e| e.to_string())? {
        Some(recorded) => recorded,
        None => {
            eprintln!("note: --restart {shown}: the snapshot does not record its run's settings; they are not checked");
            return Ok(args.to_vec());
        }
    };
    let value = |name: &str| recorded.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_str());
    if let Some(other) = value("case").filter(|c| *c != case.name) {
        return Err(format!("--restart {shown}: the snapshot is of a `{other}` run, not of `{}`", case.name));
    }
    if let Some(other) = value("version").filter(|v| *v != version()) {
        eprintln!("note: --restart {shown}: the snapshot was written by sph {other}, this is sph {}", version());
    }
    let scheme_default = matches
        .get_one::<String>("scheme")
        .and_then(|s| s.parse::<schemes::SchemeName>().ok())
        .map(|s| s.default_integrator().name().to_string())
        .unwrap_or_default();
    let integrator = matches.get_one::<String>("integrator").cloned().unwrap_or(scheme_default);
    let current = record(case, matches, &integrator);
    let mut words = args.to_vec();
    for arg in super::command(case).get_arguments() {
        let Some(long) = arg.get_long() else { continue };
        if FREE.contains(&long) {
            continue;
        }
        let given = matches.value_source(arg.get_id().as_str()) == Some(ValueSource::CommandLine);
        let now = current.iter().find(|(n, _)| n == long).map(|(_, v)| v.as_str());
        match (given, now, value(long)) {
            (true, Some(now), Some(then)) if now != then => {
                return Err(format!(
                    "--{long} {now}: the snapshot {shown} is of a run with --{long} {then}; a restart continues its \
                     run (leave the option out, or start a new run without --restart)"
                ));
            }
            (true, Some(now), None) => {
                return Err(format!(
                    "--{long} {now}: the snapshot {shown} is of a run without --{long}; a restart continues its run \
                     (leave the option out, or start a new run without --restart)"
                ));
            }
            (false, _, Some(then)) => {
                if !arg.get_action().takes_values() {
                    if then == "true" {
                        words.push(format!("--{long}"));
                    }
                } else {
                    words.extend([format!("--{long}"), then.to_string()]);
                }
            }
            _ => {}
        }
    }
    Ok(words)
}

/// The program's version, recorded with its runs.
fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// A number in one spelling (`1e4`, `10000.0` and `10000` are `10000`); other words as given.
fn canonical(text: &str) -> String {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => x.to_string(),
        _ => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::canonical;

    #[test]
    fn numbers_have_one_spelling() {
        assert_eq!(canonical("1e4"), "10000");
        assert_eq!(canonical("10000.0"), canonical("10000"));
        assert_eq!(canonical("0.5"), "0.5");
        assert_eq!(canonical("quintic"), "quintic");
    }
}
