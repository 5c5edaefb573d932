use sph_runtime::prelude::*;

use sph_runtime::terms::morris_factor;

/// The log law of the wall and the standard wall functions of the k-ε model (Launder &
/// Spalding 1974), as SPHinXsys applies them to the first fluid layer next to a particle wall
/// (`../shared/formulas/walls-and-cases.md` §5, `models.md` §6.3):
///
/// u_k = C_μ^{1/4} √k, y⁺ = u_k y/ν, u⁺ = ln(E y⁺)/κ (log layer) or u⁺ = y⁺ (viscous
/// sublayer), the wall shear τ_w/ρ = u_k U_t/u⁺ of the tangential velocity U_t at distance y.
///
/// The sublayer ends where the two laws meet, y⁺ = ln(E y⁺)/κ (11.53 for κ = 0.41, E = 9.8;
/// SPHinXsys' 11.225 is the crossing for Fluent's κ = 0.4187, E = 9.793), so the wall
/// viscosity ν_w = ν y⁺/u⁺ is continuous and never below ν.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallLaw {
    /// Von Kármán's constant κ.
    pub kappa: f64,
    /// The log law's E (u⁺ = ln(E y⁺)/κ, B = ln(E)/κ).
    pub e: f64,
    /// C_μ of the k-ε model, which relates k to the friction velocity (k = u_τ²/√C_μ).
    pub c_mu: f64,
    /// The kinematic viscosity ν.
    pub nu: f64,
    /// The y⁺ where the sublayer meets the log layer.
    pub sublayer_edge: f64,
}

impl WallLaw {
    /// The law with κ = 0.41, E = 9.8 (B = 5.57), C_μ = 0.09 and viscosity `nu`.
    pub fn standard(nu: f64) -> Self {
        Self::new(0.41, 9.8, 0.09, nu)
    }

    /// The law with the given constants; the sublayer's edge from them by the fixed point
    /// y ← ln(E y)/κ, a contraction for y > 1/κ.
    pub fn new(kappa: f64, e: f64, c_mu: f64, nu: f64) -> Self {
        let mut edge: f64 = 11.0;
        for _ in 0..100 {
            edge = (e * edge).ln() / kappa;
        }
        WallLaw { kappa, e, c_mu, nu, sublayer_edge: edge }
    }

    /// The velocity scale u_k = C_μ^{1/4} √k of the turbulence at the wall.
    pub fn velocity_scale(&self, k: f64) -> f64 {
        self.c_mu.powf(0.25) * k.max(0.0).sqrt()
    }

    /// y⁺ = u_k y/ν.
    pub fn y_plus(&self, k: f64, y: f64) -> f64 {
        self.velocity_scale(k) * y / self.nu
    }

    /// Whether y⁺ lies in the log layer.
    pub fn in_log_layer(&self, y_plus: f64) -> bool {
        y_plus > self.sublayer_edge
    }

    /// u⁺(y⁺): ln(E y⁺)/κ in the log layer, y⁺ in the sublayer.
    pub fn u_plus(&self, y_plus: f64) -> f64 {
        if self.in_log_layer(y_plus) { (self.e * y_plus).ln() / self.kappa } else { y_plus }
    }

    /// The wall viscosity ν_w = ν y⁺/u⁺ at distance `y` with turbulent energy `k`: the
    /// viscosity whose stress ν_w U_t/y across the distance to the wall is the wall function's
    /// τ_w (OpenFOAM's `nutkWallFunction` writes the same as ν_t = ν(y⁺κ/ln(E y⁺) − 1)); ν in
    /// the sublayer.
    pub fn wall_viscosity(&self, k: f64, y: f64) -> f64 {
        let y_plus = self.y_plus(k, y);
        if self.in_log_layer(y_plus) { self.nu * y_plus / self.u_plus(y_plus) } else { self.nu }
    }

    /// The wall shear stress per unit density τ_w/ρ = ν_w U_t/y.
    pub fn wall_shear(&self, k: f64, y: f64, tangential_speed: f64) -> f64 {
        self.wall_viscosity(k, y) * tangential_speed / y
    }

    /// The production of k in the first layer, τ_w ∂U/∂y with the log law's gradient
    /// ∂U/∂y = τ_w/(u_k κ y) (SPHinXsys; Versteeg & Malalasekera §9.2); zero in the sublayer.
    pub fn production(&self, k: f64, y: f64, wall_shear: f64) -> f64 {
        if self.in_log_layer(self.y_plus(k, y)) {
            wall_shear * wall_shear / (self.velocity_scale(k) * self.kappa * y)
        } else {
            0.0
        }
    }

    /// The dissipation of the first layer, ε = u_k³/(κ y) in the log layer (which with
    /// k = u_τ²/√C_μ is the u_τ³/(κ y) of equilibrium), 2kν/y² in the sublayer.
    pub fn dissipation(&self, k: f64, y: f64) -> f64 {
        if self.in_log_layer(self.y_plus(k, y)) {
            self.velocity_scale(k).powi(3) / (self.kappa * y)
        } else {
            2.0 * k * self.nu / (y * y)
        }
    }
}

/// The wall function at each fluid particle near a wall: the distance y to the nearest wall
/// particle's surface, the wall's normal there and its velocity (in the interaction, the
/// first nearest in the fixed neighbour order), then the tangential speed U_t relative to
/// the wall and, by [`WallLaw`], the wall viscosity ν_w and the wall shear τ_w/ρ.
///
/// Run on the fluid with the solids as sources, before the rates. Writes `wall_distance`
/// (`beyond` where no wall is within reach), `wall_normal`, `wall_velocity`, `wall_nu` (ν
/// where no wall is within reach) and `wall_shear`; reads `k` and `v` at the fluid, `v` at
/// the walls.
#[derive(Debug, Clone, Copy)]
pub struct WallFunction {
    /// The law.
    pub law: WallLaw,
    /// The distance reported when no wall particle is within reach.
    pub beyond: f64,
    /// The depth of the wall's first layer of particles under its surface (Δx/2 on a lattice
    /// wall).
    pub surface: f64,
}

#[equation]
impl WallFunction {
    fn initialize(&self, d_wall_distance: &mut f64, d_wall_normal: &mut Vector<D>, d_wall_velocity: &mut Vector<D>) {
        *d_wall_distance = self.beyond;
        *d_wall_normal = Vector::zeros();
        *d_wall_velocity = Vector::zeros();
    }

    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_wall_distance: &mut f64,
        d_wall_normal: &mut Vector<D>,
        d_wall_velocity: &mut Vector<D>,
        s_v: Vector<D>,
        xij: Vector<D>,
        rij: f64,
    ) {
        let distance = (rij - self.surface).max(0.0);
        if distance < *d_wall_distance && rij > 0.0 {
            *d_wall_distance = distance;
            *d_wall_normal = xij / rij;
            *d_wall_velocity = s_v;
        }
    }

    fn post_loop(
        &self,
        d_wall_distance: f64,
        d_wall_normal: Vector<D>,
        d_wall_velocity: Vector<D>,
        d_k: f64,
        d_v: Vector<D>,
        d_wall_nu: &mut f64,
        d_wall_shear: &mut f64,
    ) {
        if d_wall_distance >= self.beyond || d_wall_distance <= 0.0 {
            *d_wall_nu = self.law.nu;
            *d_wall_shear = 0.0;
            return;
        }
        let relative = d_v - d_wall_velocity;
        let tangential = relative - d_wall_normal * relative.dot(&d_wall_normal);
        // τ_w = ν_w U_t/y ([`WallLaw::wall_shear`]) from the ν_w just found: the log once.
        *d_wall_nu = self.law.wall_viscosity(d_k, d_wall_distance);
        *d_wall_shear = *d_wall_nu * tangential.norm() / d_wall_distance;
    }
}

/// The wall function's share of the viscous force against a no-slip wall: the scheme's wall
/// viscosity acts with ν, and this adds the rest of ν_w,
///
/// dv_i/dt += Σ_w m_w 4(ν_w,i − ν)/(ρ_i + ρ_w) (v_i − v_g,w) (x_iw · ∇_i W_iw)/(|x_iw|² + 0.01 h²),
///
/// [`MorrisWallViscosity`](crate::walls::MorrisWallViscosity) with the particle's wall
/// viscosity: the fluid–wall pairs then carry the log law's stress τ_w = ν_w U/y instead of
/// ν U/y, which at a first layer with y⁺ of 30–100 is 3–10 times too small. Zero in the
/// viscous sublayer, where ν_w = ν.
///
/// Run on the fluid with the solids as sources, after the rates group. Adds to `acc`; reads
/// `wall_nu` (from [`WallFunction`]), `v`, `rho` at the fluid, `m`, `rho`, `vg` at the wall.
#[derive(Debug, Clone, Copy)]
pub struct WallFunctionStress {
    /// The kinematic viscosity ν, which the scheme's wall viscosity already applies.
    pub nu: f64,
}

#[equation]
impl WallFunctionStress {
    #[allow(clippy::too_many_arguments)]
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_wall_nu: f64,
        d_v: Vector<D>,
        d_rho: f64,
        s_m: f64,
        s_rho: f64,
        s_vg: Vector<D>,
        xij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        let extra = d_wall_nu - self.nu;
        let factor = s_m * 4.0 * extra / (d_rho + s_rho) * morris_factor(&xij, &dwij, r2ij, hij);
        *d_acc += (d_v - s_vg) * factor;
    }
}

/// The first layer's production of k by the wall function, P = τ_w²/(u_k κ y)
/// ([`WallLaw::production`]), in place of the one from the SPH velocity gradient, which the
/// wall truncates: for the fluid particles nearer the wall than `layer`.
///
/// Rewrites `k_production` there; reads `wall_distance` and `wall_shear` (from
/// [`WallFunction`]) and `k`.
#[derive(Debug, Clone, Copy)]
pub struct WallFunctionProduction {
    /// The law.
    pub law: WallLaw,
    /// The thickness of the first layer (the particle spacing Δx).
    pub layer: f64,
}

#[equation]
impl WallFunctionProduction {
    fn post_loop(&self, d_wall_distance: f64, d_wall_shear: f64, d_k: f64, d_k_production: &mut f64) {
        if d_wall_distance < self.layer {
            *d_k_production = self.law.production(d_k, d_wall_distance, d_wall_shear);
        }
    }
}

/// The first layer's ε by the wall function, ε = u_k³/(κ y) or 2kν/y²
/// ([`WallLaw::dissipation`]), imposed after the step on the fluid particles nearer the wall
/// than `layer`, as SPHinXsys and the finite-volume codes do.
///
/// Rewrites `epsilon` there; reads `wall_distance` (from [`WallFunction`]) and `k`.
#[derive(Debug, Clone, Copy)]
pub struct WallFunctionDissipation {
    /// The law.
    pub law: WallLaw,
    /// The thickness of the first layer (the particle spacing Δx).
    pub layer: f64,
}

#[equation]
impl WallFunctionDissipation {
    fn post_loop(&self, d_wall_distance: f64, d_k: f64, d_epsilon: &mut f64) {
        if d_wall_distance < self.layer && d_k > 0.0 {
            *d_epsilon = self.law.dissipation(d_k, d_wall_distance);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use crate::walls::MorrisWallViscosity;
    use sph_runtime::kernel::QuinticSpline;
    use sph_runtime::nnps::Domain;

    /// Six rows of fluid moving at u(y) = `u` over three rows of wall at rest (ghost velocity
    /// −u), periodic in x, spacing 1/16; k uniform.
    fn over_a_wall(u: f64, k: f64) -> System<2> {
        let (nx, dx) = (16, 1.0 / 16.0);
        let layer = |y: f64| (0..nx).map(move |i| Vector::<2>::new((i as f64 + 0.5) * dx, y));
        let fluid_x: Vec<Vector<2>> = (0..6).flat_map(|r| layer((r as f64 + 0.5) * dx)).collect();
        let wall_x: Vec<Vector<2>> = (0..3).flat_map(|r| layer(-(r as f64 + 0.5) * dx)).collect();
        let extra = [
            ("acc", PropertyKind::Vector),
            ("k", PropertyKind::Scalar),
            ("wall_distance", PropertyKind::Scalar),
            ("wall_normal", PropertyKind::Vector),
            ("wall_velocity", PropertyKind::Vector),
            ("wall_nu", PropertyKind::Scalar),
            ("wall_shear", PropertyKind::Scalar),
        ];
        let mut fluid = fluid(fluid_x.clone(), dx, dx * dx, 1.0, &extra);
        fluid.set_vector("v", vec![Vector::<2>::new(u, 0.0); fluid_x.len()]).unwrap();
        fluid.set_scalar("k", vec![k; fluid_x.len()]).unwrap();
        let n = wall_x.len();
        let mut wall = ParticleSet::new("wall", n);
        wall.set_vector("x", wall_x).unwrap().set_vector("v", vec![Vector::zeros(); n]).unwrap();
        wall.set_vector("vg", vec![Vector::<2>::new(-u, 0.0); n]).unwrap();
        wall.set_scalar("h", vec![dx; n]).unwrap().set_scalar("m", vec![dx * dx; n]).unwrap();
        wall.set_scalar("rho", vec![1.0; n]).unwrap();
        let mut particles = Particles::new();
        particles.add(fluid).unwrap();
        particles.add(wall).unwrap();
        let domain = Domain::new(Vector::<2>::new(0.0, -1.0), Vector::<2>::new(1.0, 2.0), [true, false]).unwrap();
        System::new(particles, domain, 3.0).unwrap()
    }

    fn wall_function(law: WallLaw) -> WallFunction {
        WallFunction { law, beyond: 3.0 / 16.0, surface: 0.5 / 16.0 }
    }

    fn in_wall_group<E: sph_runtime::dsl::EquationList<2> + 'static>(sys: &mut System<2>, equations: E) {
        Group::new("walls", FLUID, &["wall"], QuinticSpline, equations).boxed().run(sys, 0.0, 0.0).unwrap();
    }

    #[test]
    fn the_nearest_wall_gives_each_row_its_distance_normal_and_shear() {
        // The first row sits Δx/2 above the wall's surface, the second 3Δx/2, the rest beyond
        // reach (3Δx from the first wall row's centre: the support); the normal points into
        // the fluid and the tangential speed is u.
        let (dx, u, k) = (1.0 / 16.0, 2.0, 0.5);
        let law = WallLaw::standard(1e-4);
        let mut sys = over_a_wall(u, k);
        in_wall_group(&mut sys, (wall_function(law),));
        let (distance, normal) = (scalar(&sys, "wall_distance"), vector(&sys, "wall_normal"));
        let (nu_w, shear) = (scalar(&sys, "wall_nu"), scalar(&sys, "wall_shear"));
        for i in 0..16 {
            assert!((distance[i] - 0.5 * dx).abs() < 1e-12, "{}", distance[i]);
            assert!((normal[i] - Vector::<2>::new(0.0, 1.0)).norm() < 1e-12, "{}", normal[i]);
            assert!((nu_w[i] - law.wall_viscosity(k, 0.5 * dx)).abs() < 1e-15);
            assert!((shear[i] - law.wall_shear(k, 0.5 * dx, u)).abs() < 1e-12);
            assert!(nu_w[i] > 5.0 * law.nu, "y⁺ = {}: the log layer, ν_w = ν y⁺/u⁺ = 7ν", law.y_plus(k, 0.5 * dx));
            assert!((distance[16 + i] - 1.5 * dx).abs() < 1e-12);
            assert_eq!(distance[48 + i], 3.0 / 16.0, "beyond reach");
            assert_eq!(nu_w[48 + i], law.nu);
        }
    }

    #[test]
    fn the_wall_stress_is_the_wall_viscosity_over_the_laminar_one() {
        // Against a wall at rest the stress adds (ν_w − ν)/ν times the laminar wall viscosity's
        // drag, row by row; with k so small that every row is in the sublayer it adds nothing.
        let law = WallLaw::standard(1e-4);
        for (k, in_log_layer) in [(0.5, true), (1e-12, false)] {
            let mut laminar = over_a_wall(1.0, k);
            in_wall_group(&mut laminar, (wall_function(law), MorrisWallViscosity { nu: law.nu }));
            let mut modelled = over_a_wall(1.0, k);
            in_wall_group(&mut modelled, (wall_function(law),));
            in_wall_group(&mut modelled, (MorrisWallViscosity { nu: law.nu }, WallFunctionStress { nu: law.nu }));
            let (a, b, nu_w) = (vector(&laminar, "acc"), vector(&modelled, "acc"), scalar(&modelled, "wall_nu"));
            for i in 0..32 {
                assert!(a[i].x < 0.0, "the wall drags row {}", i / 16);
                let expected = a[i] * (nu_w[i] / law.nu);
                assert!((b[i] - expected).norm() < 1e-9 * expected.norm(), "{i}: {} against {}", b[i], expected);
                assert_eq!(nu_w[i] > law.nu, in_log_layer);
            }
        }
    }

    #[test]
    fn the_sublayer_ends_where_the_two_laws_meet() {
        let law = WallLaw::standard(1e-3);
        let edge = law.sublayer_edge;
        assert!((edge - (law.e * edge).ln() / law.kappa).abs() < 1e-12, "{edge}");
        assert!((11.0..12.0).contains(&edge), "{edge}");
        // The wall viscosity is continuous there and ν below it.
        let k_at = |y_plus: f64, y: f64| (y_plus * law.nu / y / law.c_mu.powf(0.25)).powi(2);
        let y = 0.01;
        let below = law.wall_viscosity(k_at(edge * (1.0 - 1e-9), y), y);
        let above = law.wall_viscosity(k_at(edge * (1.0 + 1e-9), y), y);
        assert_eq!(below, law.nu);
        assert!((above / below - 1.0).abs() < 1e-6, "{below} {above}");
    }

    #[test]
    fn at_equilibrium_the_wall_function_gives_back_the_friction_velocity() {
        // k = u_τ²/√C_μ and U_t on the log law at y: τ_w = u_τ², P = ε = u_τ³/(κ y), and
        // ν_w U/y = u_τ².
        let (nu, u_tau) = (1.0 / 395.0, 1.0);
        let law = WallLaw::standard(nu);
        let k = u_tau * u_tau / law.c_mu.sqrt();
        for y in [0.05, 0.1, 0.3] {
            let y_plus = y * u_tau / nu;
            let u = u_tau * (law.e * y_plus).ln() / law.kappa;
            assert!((law.y_plus(k, y) / y_plus - 1.0).abs() < 1e-12);
            let shear = law.wall_shear(k, y, u);
            assert!((shear / (u_tau * u_tau) - 1.0).abs() < 1e-12, "y = {y}: τ_w = {shear}");
            let epsilon = u_tau.powi(3) / (law.kappa * y);
            assert!((law.production(k, y, shear) / epsilon - 1.0).abs() < 1e-12);
            assert!((law.dissipation(k, y) / epsilon - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn in_the_sublayer_the_wall_is_laminar() {
        let law = WallLaw::standard(1.0);
        let (k, y) = (1e-4, 0.1);
        assert!(!law.in_log_layer(law.y_plus(k, y)));
        assert_eq!(law.wall_viscosity(k, y), 1.0);
        assert_eq!(law.wall_shear(k, y, 2.0), 20.0);
        assert_eq!(law.production(k, y, 20.0), 0.0);
        assert!((law.dissipation(k, y) - 2.0 * k / (y * y)).abs() < 1e-15);
    }
}
