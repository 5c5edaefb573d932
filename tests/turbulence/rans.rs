//! The k-ε model from the command line: the homogeneous decay against the exact law, k and ε
//! positive from tiny values in a shear flow, restarts and thread counts change nothing, and
//! the settings' errors; the Langevin model's draws, the same for any thread count and after a
//! restart, another with another seed.

use super::regularised::{final_fluid, restart_and_threads, run};

/// k₀ = 0.01 and ε₀ = k₀/(C_ε2 − 1) = 0.0108696, so that τ = 1.
const DECAY: &str = "--turbulence k-epsilon --initial-k 0.01 --initial-epsilon 0.010869565217391304";

#[test]
fn homogeneous_decay_follows_the_exact_law() {
    // A box at rest, 5τ: the update is first order in Δt (1760 steps of 0.28 % of τ), so k is
    // within 0.34 % and ε within 0.86 % of k₀(1 + t/τ)^(−n), ε₀(1 + t/τ)^(−n−1) (measured);
    // on every scheme that takes the model, since at rest none of them moves a particle.
    for scheme in ["edac", "wcsph", "tvf", "delta-plus"] {
        let s = run(&format!("sph run homogeneous --scheme {scheme} --nx 8 --tf 5 {DECAY}"));
        assert!((s["decay_time"] - 1.0).abs() < 1e-12, "{scheme}: τ = {}", s["decay_time"]);
        assert!(s["k_decay_error"] < 0.005, "{scheme}: k off by {}", s["k_decay_error"]);
        assert!(s["epsilon_decay_error"] < 0.01, "{scheme}: ε off by {}", s["epsilon_decay_error"]);
        assert!(s["k_final"] < 0.15 * 0.01, "{scheme}: k fell to {}", s["k_final"]);
    }
    // Halving the step halves the error: the first order of the update.
    let coarse = run(&format!("sph run homogeneous --nx 8 --tf 5 {DECAY}"));
    let fine = run(&format!("sph run homogeneous --nx 8 --tf 5 --dt 0.0014204545454545455 {DECAY}"));
    let ratio = coarse["k_decay_error"] / fine["k_decay_error"];
    assert!((1.9..2.1).contains(&ratio), "error ratio {ratio}");
}

#[test]
fn k_and_epsilon_stay_positive_from_tiny_values_in_a_shear_flow() {
    // The Taylor-Green vortex produces k where it strains; started from 10⁻³⁰ both stay positive
    // and finite everywhere, and k grows where the strain is largest.
    let dir = tempfile::tempdir().unwrap();
    let line = "sph run tgv2d --scheme wcsph --nx 16 --re 1000 --tf 0.2 --outputs 1 --turbulence k-epsilon \
                --initial-k 1e-30 --initial-epsilon 1e-30";
    let fluid = final_fluid(line, dir.path());
    let (k, epsilon) = (fluid.scalar("k").unwrap(), fluid.scalar("epsilon").unwrap());
    for (&k, &epsilon) in k.iter().zip(epsilon) {
        assert!(k > 0.0 && k.is_finite() && epsilon > 0.0 && epsilon.is_finite(), "k = {k}, ε = {epsilon}");
    }
    // ε/k = 1 destroys k at unit rate; the production √C_μ k S of the strained cells beats it.
    let largest = k.iter().fold(0.0, |a: f64, &b| a.max(b));
    assert!(largest > 1.2e-30, "no production: largest k {largest}");
}

#[test]
fn k_epsilon_restarts_and_runs_on_any_thread_count_bit_identical() {
    restart_and_threads(
        "sph run tgv2d --scheme edac --nx 16 --re 1000 --tf 0.02 --outputs 2 --turbulence k-epsilon --gradient-correction",
    );
}

#[test]
fn bad_k_epsilon_settings_are_one_line_errors() {
    let line = "sph run tgv2d --nx 16 --max-steps 1";
    for (extra, expected) in [
        (
            "--turbulence wale --initial-k 0.1",
            "--initial-k is a setting of `--turbulence k-epsilon` and `langevin`, not of `wale`".to_string(),
        ),
        (
            "--turbulence k-epsilon --initial-epsilon 0",
            "--initial-epsilon 0: the initial ε must be positive (k-ε divides by both)".into(),
        ),
        (
            "--initial-k 0.1",
            "--initial-k is a setting of a turbulence model, and the run has none: give --turbulence MODEL \
             (`sph run CASE --help` lists them)"
                .into(),
        ),
        (
            "--turbulence langevin",
            "`--turbulence langevin` takes its k and ε either from the mixing length at equilibrium (give \
             --mixing-length L_m) or fixed (give --initial-k K and --initial-epsilon E, no mixing length)"
                .into(),
        ),
        (
            "--turbulence wale --langevin-seed 2",
            "--langevin-seed is a setting of `--turbulence langevin`, not of `wale`".into(),
        ),
        (
            "--turbulence k-epsilon --scheme delta-les",
            "the scheme `delta-les` cannot take the turbulence model `k-epsilon`: it takes none".into(),
        ),
    ] {
        let e = sph::run::simulate_line(&format!("{line} {extra}")).unwrap_err();
        assert_eq!(e, expected);
    }
    // The wall functions' y⁺ divides by ν: an inviscid case with no-slip walls is refused.
    let e =
        sph::run::simulate_line("sph run dam-break --nx 8 --max-steps 1 --turbulence k-epsilon --initial-epsilon 0.01")
            .unwrap_err();
    assert_eq!(
        e,
        "k-ε's wall functions need a viscosity ν > 0 (the log law's y⁺ = u_k y/ν), and the case has ν = 0: give the \
         case a viscosity (its Reynolds number), or run its walls with --wall free-slip"
    );
}

/// The Langevin model with fixed k = ε = 0.01 in the box at rest.
const LANGEVIN: &str = "sph run homogeneous --nx 8 --tf 0.02 --outputs 2 --turbulence langevin --initial-k 0.01 \
                        --initial-epsilon 0.01";

#[test]
fn langevin_draws_are_the_same_on_any_thread_count_and_after_a_restart() {
    restart_and_threads(&format!("{LANGEVIN} --langevin-seed 4"));
}

#[test]
fn langevin_stirs_the_box_at_rest_on_every_scheme_and_another_seed_stirs_it_otherwise() {
    // From rest, the increments √(C₀ε dt) ξ give the box kinetic energy: after n steps
    // ⟨|v′|²⟩ ≈ d C₀ ε t less the relaxation, E_k of order ½ · 2 · 0.933 · 0.01 · 0.02 = 1.9e-4.
    for scheme in ["edac", "wcsph", "tvf", "delta-plus"] {
        let s = run(&format!("{LANGEVIN} --scheme {scheme}"));
        assert!((5e-5..5e-4).contains(&s["kinetic_energy"]), "{scheme}: E_k = {}", s["kinetic_energy"]);
    }
    let (one, two) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let first = final_fluid(&format!("{LANGEVIN} --langevin-seed 1"), one.path());
    let second = final_fluid(&format!("{LANGEVIN} --langevin-seed 2"), two.path());
    assert!(first.vector("v").unwrap() != second.vector("v").unwrap(), "two seeds drew the same");
}

#[test]
fn the_laminar_channel_follows_the_poiseuille_start_up() {
    // Re_τ = 10 from rest, 10 particles across: the walls' viscosity against Morris et al.'s
    // series, mean |u − u_exact| 0.78 % of the laminar centre-line velocity at t = 4 (measured;
    // 0.81 % at 20 across and t = 20, when the centre line is within 0.05 % of Re_τ/2).
    let s = run("sph run channel --re-tau 10 --start rest --ny 10 --tf 4");
    assert!(s["laminar_l1_error"] < 0.012, "laminar error {}", s["laminar_l1_error"]);
    assert!(s["centreline_velocity"] > 3.0, "the flow did not start: {}", s["centreline_velocity"]);
}

#[test]
fn k_epsilon_with_wall_functions_holds_the_channel_on_the_log_law() {
    // Re_τ = 395, 10 particles across (the first at y⁺ = 39.5), from Reichardt's profile: with
    // k-ε and its wall functions u⁺ stays within 0.45 of the log law (rms over 30 < y⁺ < 316,
    // measured) and the bulk velocity near the 17.4 u_τ of the DNS at this Re_τ; without a
    // model the laminar flow accelerates off it (rms 1.99 and bulk 19.3 at t = 2; rms 9.3 at t = 20
    // at 20 across).
    let modelled = run("sph run channel --ny 10 --tf 2 --turbulence k-epsilon");
    assert!(modelled["log_law_rms_error"] < 0.6, "k-ε: rms {}", modelled["log_law_rms_error"]);
    assert!((17.0..18.5).contains(&modelled["bulk_velocity"]), "k-ε: bulk {}", modelled["bulk_velocity"]);
    let laminar = run("sph run channel --ny 10 --tf 2");
    assert!(laminar["log_law_rms_error"] > 1.5, "no model: rms {}", laminar["log_law_rms_error"]);
    assert!(laminar["bulk_velocity"] > modelled["bulk_velocity"] + 0.8, "no model: bulk {}", laminar["bulk_velocity"]);
}
