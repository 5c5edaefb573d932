//! Solid walls (Adami, Hu & Adams 2012) from the command line: the wall-bounded cases against
//! their exact solutions, and the errors of a wall setting where it does not belong.

use sph::driver::Summary;
use sph::run::simulate_line;

fn run(line: &str) -> Summary {
    simulate_line(&format!("{line} --quiet")).unwrap_or_else(|e| panic!("{line}: {e}"))
}

#[test]
fn poiseuille_flow_starts_up_as_the_series_says() {
    // Morris et al.'s start-up flow at nx = 20, Re = 10, to t = 1 (half way to the steady
    // parabola). Measured: L1 error of u 0.30 % of U for both at t = 1 (0.53 % and 0.55 % at
    // t = 2), centre line 0.23 % fast; the bound is 2 %.
    for scheme in ["edac", "wcsph"] {
        let s = run(&format!("sph run poiseuille --scheme {scheme} --nx 20 --tf 1"));
        assert!(s["l1_velocity_error"] < 0.02, "{scheme}: L1 error {}", s["l1_velocity_error"]);
        assert!(s["centreline_velocity_error"].abs() < 0.02, "{scheme}: {}", s["centreline_velocity_error"]);
    }
}

#[test]
fn the_hydrostatic_tank_holds_its_column() {
    // After gravity is switched on over t = 1 and the column settles, with wcsph: the bottom
    // pressure against ρ0 g H, the column at rest, no fluid particle in a wall (the clearance
    // of the first row was Δx/2 = 0.025 at t = 0). Measured at t = 3, nx = 20: bottom pressure
    // +0.78 % (it oscillates by ±0.5 % about +0.2 %), max |v| 1.3e-3 √(gH), clearance 0.024.
    let s = run("sph run hydrostatic-tank --scheme wcsph --nx 20 --tf 3");
    assert!(s["bottom_pressure_error"].abs() < 0.02, "{}", s["bottom_pressure_error"]);
    assert!(s["min_clearance"] > 0.0, "a fluid particle is in a wall: {}", s["min_clearance"]);
    assert!(s["max_fluid_velocity"] < 0.005, "the column creeps at {}", s["max_fluid_velocity"]);
    // delta-plus holds the column out of the walls, but its shifting keeps it moving at
    // about 1 % of √(gH) and the bottom pressure 1-3 % high (measured with α = 0.24: +2.5 % at
    // t = 3, max |v| 0.0085, clearance 0.014; without the artificial viscosity max |v| 0.028;
    // docs/validation.md): only the walls are checked here.
    let s = run("sph run hydrostatic-tank --scheme delta-plus --nx 20 --tf 3");
    assert!(s["min_clearance"] > 0.0, "delta-plus: a fluid particle is in a wall: {}", s["min_clearance"]);
}

#[test]
fn wall_settings_where_they_do_not_belong_are_one_line_errors() {
    for (line, expected) in [
        ("sph run tgv2d --wall free-slip", "--wall: the case `tgv2d` has no walls"),
        ("sph run poiseuille --wall sticky", "unknown wall condition `sticky`: the conditions are no-slip, free-slip"),
        (
            "sph run hydrostatic-tank --scheme edac",
            "the scheme `edac` cannot run a free surface: its background pressure, which the transport velocity \
             needs, would pull the surface apart; the schemes for free surfaces are wcsph, delta-plus, isph",
        ),
        (
            "sph run hydrostatic-tank --scheme tvf",
            "the scheme `tvf` cannot run a free surface: its background pressure, which the transport velocity \
             needs, would pull the surface apart; the schemes for free surfaces are wcsph, delta-plus, isph",
        ),
    ] {
        let e = simulate_line(&format!("{line} --max-steps 1 --quiet")).unwrap_err();
        assert_eq!(e, expected, "{line}");
    }
}

#[test]
fn free_slip_lets_the_channel_flow_slip() {
    // Without the wall's viscous drag the body force accelerates the whole channel alike:
    // u = F t everywhere (F = 8/Re), so the velocity at the walls is that of the centre.
    let line = "sph run poiseuille --nx 20 --tf 0.2 --outputs 1 --quiet";
    let slip = sph::run::simulate_line_with_history(&format!("{line} --wall free-slip")).unwrap();
    let no_slip = sph::run::simulate_line_with_history(line).unwrap();
    assert_eq!(slip.summary.label("wall"), Some("free-slip"));
    let centre = |o: &sph::driver::Outcome| o.history.last("centreline_velocity").unwrap();
    let (plug, exact) = (centre(&slip), 0.8 * 0.2);
    assert!((plug / exact - 1.0).abs() < 0.02, "free slip: {plug} against F t = {exact}");
    assert!(centre(&no_slip) < plug, "the no-slip walls hold the flow back");
    // The free-slip flow is uniform across: its max |v| is its centre's.
    assert!((slip.summary["max_velocity"] / plug - 1.0).abs() < 0.02);
}

#[test]
fn the_cavity_reaches_ghias_centre_lines() {
    // Re = 100 at 50 × 50 with tvf (PySPH's cavity scheme): the rms difference from Ghia et
    // al.'s points on both centre lines, in units of the lid speed. Measured at t = 6:
    // 0.0140 (u) and 0.0152 (v) (at t = 10: 0.0190 and 0.0159); the bound is 0.02 U.
    // edac gets 0.0119 and 0.0080 at t = 6, 0.0147 and 0.0081 at t = 10, in 1.3 times tvf's
    // time (docs/validation.md).
    let s = run("sph run cavity --scheme tvf --nx 50 --re 100 --tf 6 --outputs 6");
    assert!(s["ghia_rms_error_u"] < 0.02, "u: {}", s["ghia_rms_error_u"]);
    assert!(s["ghia_rms_error_v"] < 0.02, "v: {}", s["ghia_rms_error_v"]);
}

#[test]
fn the_dam_break_front_runs_within_the_experiments_scatter() {
    // The surge front to T = t √(2g/a) = 3 at nx = 20 against all the experimental points
    // (Martin & Moyce's two columns and Koshizuka & Oka), relative rms of Z: measured 5.4 %
    // (wcsph) and 4.2 % (delta-plus). The experiments differ from each other by 2 to 6.6 %
    // (relative rms where they overlap), the bound here. The computed fronts run ahead of the
    // experiments and more so at finer resolution (docs/validation.md).
    for scheme in ["wcsph", "delta-plus"] {
        let s = run(&format!("sph run dam-break --scheme {scheme} --nx 20 --outputs 44"));
        assert!(s["front_rms_relative_error"] < 0.066, "{scheme}: {}", s["front_rms_relative_error"]);
        assert!(s["front_rms_error"] < 0.2, "{scheme}: {} a", s["front_rms_error"]);
    }
}

#[test]
fn gotohs_wall_damping_acts_only_when_the_filter_is_wider_than_two_spacings() {
    // ν_t = min(C_s Δ, κ d_wall)² |S| with C_s = 0.1, κ = 0.4 (survey 2.24) against
    // Smagorinsky's (C_s Δ)² |S| with C_s = 0.12 on the same flow: the first fluid row is
    // Δx/2 from the wall's surface, so κ d_wall ≥ 0.2 Δx, and at Δ = Δx no particle is
    // damped: the ratio is (0.1/0.12)², to the 1e-5 by which the two flows differ (their
    // eddy viscosities differ; measured 0.694455 against 0.694444). At Δ = h = 2.5 Δx the
    // first rows are damped (measured: the mean ratio 0.6855).
    let eddy = |options: &str, model: &str| {
        let s = run(&format!("sph run poiseuille --nx 20 --tf 0.5 --outputs 1 --turbulence {model} {options}"));
        s["mean_eddy_viscosity"]
    };
    let undamped = (0.1f64 / 0.12).powi(2);
    let ratio = eddy("", "wall-smagorinsky") / eddy("", "smagorinsky");
    assert!((ratio / undamped - 1.0).abs() < 1e-4, "Δ = Δx: {ratio} against {undamped}");
    let wide = "--hdx 2.5 --kernel wendland-c2 --filter-width h";
    let ratio = eddy(wide, "wall-smagorinsky") / eddy(wide, "smagorinsky");
    assert!(ratio < 0.99 * undamped, "Δ = 2.5 Δx: {ratio} against {undamped}");
}
