//! Verification of the shell deformation model (docs/model.md §6, §7): closed-form Lamé solutions of a
//! pressurised and of a uniformly heated annulus with a fixed outer surface, Maxwell–Betti
//! reciprocity, mesh convergence, linearity and locality of the influence coefficients.
//!
//! # Closed forms used (annulus a = R_B ≤ r ≤ b = R_B + t_shell, u(b) = 0, σ_rr(a) = −p)
//! Radial displacement u = A r + B/r; with λ, μ the Lamé constants,
//! - plane strain (ε_zz = 0): σ_rr = 2(λ+μ) A − 2μ B/r² − 3K α ΔT, 3K = 3λ + 2μ;
//! - generalized plane stress (σ_zz = 0): the same with λ replaced by λ* = 2λμ/(λ+2μ) and 3K
//!   by 2(λ*+μ) = E/(1−ν).
//!
//! Writing λ' = 2(λ+μ) (plane strain) or λ'* = 2(λ*+μ) = E/(1−ν) (plane stress), u(b) = 0 gives
//! A = −B/b², and the traction condition at the bore gives
//! - bore displacement under bore pressure p (outward):  u(a) = p·a(b²−a²) / (λ'a² + 2μb²);
//! - bore displacement under a uniform rise ΔT, no pressure (inward growth, positive):
//!   δ_T = c_T·α ΔT·a(b²−a²) / (λ'a² + 2μb²), c_T = 3K (plane strain) or λ'* (plane stress).
//!
//! Thin-shell limits (t ≪ a): u(a) → p t/(λ+2μ) (confined compression) and
//! δ_T → α ΔT t (1+ν)/(1−ν) (plane strain), α ΔT t (1+ν) (plane stress).
//!
//! Which reference applies: with roller ends (u_z = 0 at z = 0, L, no shear) the plane-strain
//! field u_r(r), u_z = 0 satisfies every equation and boundary condition, so the FE model with
//! [`EndCondition::AxiallyConstrained`] must reproduce the plane-strain closed form exactly up to
//! discretisation error. The bearing itself has free ends; no closed form exists, and its
//! mid-width values are only checked to lie between the two bounds (for pressure the free
//! shell is more compliant than plane strain; for heating the bonded layer is less constrained
//! than plane strain and more than plane stress).
//!
//! This test binary installs a counting global allocator (the only `unsafe` here) so that the
//! claim "no allocation in `deflection`" is checked, not asserted by hand.
use journal_bearing::elastic::{ElasticShell, EndCondition};
use journal_bearing::grid::Grid;
use journal_bearing::params::Params;

mod common;
use common::counting::allocations;

fn params(n_theta: usize, n_z: usize, n_r: usize) -> Params {
    Params {
        n_theta,
        n_z,
        n_r_shell: n_r,
        ..Params::default()
    }
}

fn grid(p: &Params) -> Grid {
    Grid::new(p.n_theta, p.n_z, p.bearing_radius, p.bearing_width)
}

fn shell(p: &Params, ends: EndCondition) -> ElasticShell {
    ElasticShell::with_ends(p, &grid(p), ends).expect("elastic model")
}

/// Material and geometry constants of the closed forms.
struct Annulus {
    a: f64,
    b: f64,
    lambda: f64,
    mu: f64,
    e: f64,
    nu: f64,
    alpha: f64,
}

impl Annulus {
    fn of(p: &Params) -> Annulus {
        let (e, nu) = (p.bearing_e, p.bearing_nu);
        Annulus {
            a: p.bearing_radius,
            b: p.bearing_radius + p.shell_thickness,
            lambda: e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)),
            mu: e / (2.0 * (1.0 + nu)),
            e,
            nu,
            alpha: p.bearing_alpha,
        }
    }
    fn denominator(&self, lambda_prime: f64) -> f64 {
        lambda_prime * self.a * self.a + 2.0 * self.mu * self.b * self.b
    }
    fn geometric(&self) -> f64 {
        self.a * (self.b * self.b - self.a * self.a)
    }
    /// Bore displacement per unit bore pressure, plane strain [m/Pa].
    fn pressure_plane_strain(&self) -> f64 {
        self.geometric() / self.denominator(2.0 * (self.lambda + self.mu))
    }
    /// Bore displacement per unit bore pressure, generalized plane stress [m/Pa].
    fn pressure_plane_stress(&self) -> f64 {
        self.geometric() / self.denominator(self.e / (1.0 - self.nu))
    }
    /// Inward bore growth per kelvin of uniform heating, plane strain [m/K].
    fn thermal_plane_strain(&self) -> f64 {
        (3.0 * self.lambda + 2.0 * self.mu) * self.alpha * self.geometric()
            / self.denominator(2.0 * (self.lambda + self.mu))
    }
    /// Inward bore growth per kelvin of uniform heating, generalized plane stress [m/K].
    fn thermal_plane_stress(&self) -> f64 {
        let lp = self.e / (1.0 - self.nu);
        lp * self.alpha * self.geometric() / self.denominator(lp)
    }
}

fn max_rel_err(values: &[f64], reference: f64) -> f64 {
    values
        .iter()
        .map(|v| ((v - reference) / reference).abs())
        .fold(0.0, f64::max)
}

/// Mean of the two cell rows next to mid-width (n_z even) or the middle row (n_z odd).
fn mid_width(values: &[f64], n_theta: usize, n_z: usize) -> f64 {
    let rows: Vec<usize> = if n_z.is_multiple_of(2) {
        vec![n_z / 2 - 1, n_z / 2]
    } else {
        vec![n_z / 2]
    };
    let s: f64 = rows
        .iter()
        .map(|&k| values[k * n_theta..(k + 1) * n_theta].iter().sum::<f64>())
        .sum();
    s / (rows.len() * n_theta) as f64
}

fn uniform_response(sh: &ElasticShell) -> Vec<f64> {
    let n = sh.len();
    let mut d = vec![0.0; n];
    sh.deflection(&vec![1.0; n], &mut d);
    d
}

fn uniform_heating(sh: &mut ElasticShell) -> Vec<f64> {
    let mut d = vec![0.0; sh.len()];
    sh.thermal_growth(&vec![1.0; sh.n_shell_cells()], &mut d);
    d
}

/// The references themselves: at t = 1e-4·R_B the closed forms reach their thin-shell limits
/// to 1e-3 (the first correction is of order t/R_B = 1e-4).
#[test]
fn closed_forms_have_the_thin_shell_limits() {
    const THIN_RTOL: f64 = 1e-3;
    let mut p = Params::default();
    p.shell_thickness = 1e-4 * p.bearing_radius;
    let an = Annulus::of(&p);
    let t = p.shell_thickness;
    let confined = t / (an.lambda + 2.0 * an.mu);
    assert!((an.pressure_plane_strain() / confined - 1.0).abs() < THIN_RTOL);
    let pe = an.alpha * t * (1.0 + an.nu) / (1.0 - an.nu);
    assert!((an.thermal_plane_strain() / pe - 1.0).abs() < THIN_RTOL);
    let ps = an.alpha * t * (1.0 + an.nu);
    assert!((an.thermal_plane_stress() / ps - 1.0).abs() < THIN_RTOL);
}

/// Radial discretisation error of the plane-strain bore displacement with n_r_shell = 4 linear
/// layers (the θ and z interpolation is exact for this axisymmetric, z-uniform field); it is
/// second order in Δr (see `lame_error_converges_under_radial_refinement`), measured 1.6e-4.
const LAME_PLANE_STRAIN_RTOL: f64 = 3e-4;

/// Test 1a: uniform bore pressure, outer surface fixed, roller ends: every bore cell's summed
/// influence coefficients equal the plane-strain Lamé displacement p·a(b²−a²)/(2(λ+μ)a² + 2μb²).
#[test]
fn uniform_pressure_with_roller_ends_matches_plane_strain_lame() {
    let p = params(72, 16, 4);
    let an = Annulus::of(&p);
    let d = uniform_response(&shell(&p, EndCondition::AxiallyConstrained));
    let err = max_rel_err(&d, an.pressure_plane_strain());
    assert!(
        err < LAME_PLANE_STRAIN_RTOL,
        "plane-strain Lamé error {err:e}"
    );
}

/// Free-end mid-width ratio to plane strain, pinned from this model (72×16×4) as a snapshot:
/// it catches a change of the model that the loose physical bracket would let through.
const FREE_END_PRESSURE_RATIO: f64 = 1.1063;
const FREE_END_PRESSURE_RATIO_TOL: f64 = 1e-3;

/// Test 1b: the bearing itself (free ends). No closed form: the mid-width bore displacement
/// must lie between plane strain (axially confined, stiffer) and generalized plane stress
/// (σ_zz = 0, softer); it is 1.106× plane strain, the bonded 8 mm wide layer being mostly
/// confined at mid-width.
#[test]
fn uniform_pressure_with_free_ends_lies_between_plane_strain_and_plane_stress() {
    let p = params(72, 16, 4);
    let an = Annulus::of(&p);
    let d = uniform_response(&shell(&p, EndCondition::Free));
    let mid = mid_width(&d, p.n_theta, p.n_z);
    let (pe, ps) = (an.pressure_plane_strain(), an.pressure_plane_stress());
    assert!(
        pe < mid && mid < ps,
        "mid-width {mid:e} outside [{pe:e}, {ps:e}]"
    );
    let ratio = mid / pe;
    assert!(
        (ratio - FREE_END_PRESSURE_RATIO).abs() < FREE_END_PRESSURE_RATIO_TOL,
        "ratio {ratio}"
    );
    // Uniform in θ (rotational symmetry) to round-off.
    for k in 0..p.n_z {
        let row = &d[k * p.n_theta..(k + 1) * p.n_theta];
        assert!(row
            .iter()
            .all(|v| (v - row[0]).abs() <= 1e-12 * row[0].abs()));
    }
}

/// Maxwell–Betti with equal cell areas: G(a,b) = G(b,a). The FE load and output operators
/// are transposes of each other (consistent face loads, face-centre averaging), so the identity
/// is exact up to round-off: tolerance 1e-12 of the largest coefficient.
const RECIPROCITY_RTOL: f64 = 1e-12;

/// Test 2: reciprocity over every pair of bore cells of the default grid, both end conditions.
#[test]
fn influence_coefficients_are_reciprocal() {
    for ends in [EndCondition::Free, EndCondition::AxiallyConstrained] {
        let p = params(72, 16, 4);
        let sh = shell(&p, ends);
        let n = sh.len();
        let gmax = (0..n).map(|c| sh.influence(c, c)).fold(0.0, f64::max);
        let mut worst = 0.0f64;
        for a in 0..n {
            for b in 0..a {
                let d = (sh.influence(a, b) - sh.influence(b, a)).abs();
                assert!(d.is_finite(), "G({a}, {b}) not finite");
                worst = worst.max(d);
            }
        }
        assert!(
            worst <= RECIPROCITY_RTOL * gmax,
            "{ends:?}: asymmetry {:e}",
            worst / gmax
        );
    }
}

/// Test 3a: the plane-strain Lamé error decreases under radial refinement n_r = 1, 2, 4, 8 at
/// second order: each halving of Δr must divide the error by at least 2^1.9 (measured 3.95–4.0).
#[test]
fn lame_error_converges_under_radial_refinement() {
    const MIN_ORDER: f64 = 1.9;
    let mut errors = Vec::new();
    for nr in [1, 2, 4, 8] {
        let p = params(24, 4, nr);
        let an = Annulus::of(&p);
        let d = uniform_response(&shell(&p, EndCondition::AxiallyConstrained));
        errors.push(max_rel_err(&d, an.pressure_plane_strain()));
    }
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(order > MIN_ORDER, "errors {errors:?}, order {order}");
    }
}

/// Test 3b: a physical pressure patch (θ ∈ [0, 30°], z ∈ [2, 6] mm, free ends) on meshes refined
/// in all three directions (24×4×1, 48×8×2, 96×16×4, 192×32×8): the mean deflection over the
/// patch converges, the successive differences shrinking by at least 1.8× per refinement
/// (no closed form; Cauchy convergence of a mesh-aligned integral quantity).
#[test]
fn patch_load_converges_under_mesh_refinement() {
    const MIN_CONTRACTION: f64 = 1.8;
    let mut means = Vec::new();
    for level in 0..4 {
        let f = 1usize << level;
        let p = params(24 * f, 4 * f, f);
        let sh = shell(&p, EndCondition::Free);
        let n = p.n_theta;
        let in_patch = |c: usize| {
            let (i, k) = (c % n, c / n);
            i < 2 * f && k >= f && k < 3 * f
        };
        let pressure: Vec<f64> = (0..sh.len())
            .map(|c| if in_patch(c) { 1.0 } else { 0.0 })
            .collect();
        let mut d = vec![0.0; sh.len()];
        sh.deflection(&pressure, &mut d);
        let cells: Vec<f64> = (0..sh.len())
            .filter(|&c| in_patch(c))
            .map(|c| d[c])
            .collect();
        means.push(cells.iter().sum::<f64>() / cells.len() as f64);
    }
    let diffs: Vec<f64> = means.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    for w in diffs.windows(2) {
        assert!(
            w[0] > MIN_CONTRACTION * w[1],
            "patch means {means:?}, differences {diffs:?}"
        );
    }
}

/// Test 4a: uniform heating ΔT, outer surface fixed, roller ends: the inward bore growth equals
/// the plane-strain closed form 3K·αΔT·a(b²−a²)/(2(λ+μ)a² + 2μb²), same radial discretisation
/// error as the pressure case.
#[test]
fn uniform_heating_with_roller_ends_matches_plane_strain() {
    const DT: f64 = 25.0;
    let p = params(72, 16, 4);
    let an = Annulus::of(&p);
    let mut sh = shell(&p, EndCondition::AxiallyConstrained);
    let mut d = vec![0.0; sh.len()];
    sh.thermal_growth(&vec![DT; sh.n_shell_cells()], &mut d);
    let err = max_rel_err(&d, DT * an.thermal_plane_strain());
    assert!(err < LAME_PLANE_STRAIN_RTOL, "heated annulus error {err:e}");
    assert!(
        d.iter().all(|&v| v > 0.0),
        "heating must grow the bore into the gap"
    );
}

/// Free-end mid-width thermal growth relative to plane strain, pinned from this model (snapshot).
const FREE_END_THERMAL_RATIO: f64 = 0.9112;
const FREE_END_THERMAL_RATIO_TOL: f64 = 1e-3;

/// Test 4b: free ends (the bearing): mid-width growth between generalized plane stress (σ_zz = 0,
/// the layer free to expand axially: smaller) and plane strain (fully confined: larger).
#[test]
fn uniform_heating_with_free_ends_lies_between_plane_stress_and_plane_strain() {
    let p = params(72, 16, 4);
    let an = Annulus::of(&p);
    let d = uniform_heating(&mut shell(&p, EndCondition::Free));
    let mid = mid_width(&d, p.n_theta, p.n_z);
    let (pe, ps) = (an.thermal_plane_strain(), an.thermal_plane_stress());
    assert!(
        ps < mid && mid < pe,
        "mid-width {mid:e} outside [{ps:e}, {pe:e}]"
    );
    let ratio = mid / pe;
    assert!(
        (ratio - FREE_END_THERMAL_RATIO).abs() < FREE_END_THERMAL_RATIO_TOL,
        "ratio {ratio}"
    );
}

/// Thermal map: superposition over layers (linearity) and every layer's heating grows the bore.
/// Linearity holds to round-off: 1e-12 of the total.
#[test]
fn thermal_growth_superposes_over_layers() {
    const LINEARITY_RTOL: f64 = 1e-12;
    let p = params(36, 8, 4);
    let mut sh = shell(&p, EndCondition::Free);
    let per_layer = p.n_theta * p.n_z;
    let total = uniform_heating(&mut sh);
    let mut sum = vec![0.0; sh.len()];
    for l in 0..p.n_r_shell {
        let dt: Vec<f64> = (0..sh.n_shell_cells())
            .map(|c| if c / per_layer == l { 1.0 } else { 0.0 })
            .collect();
        let mut d = vec![0.0; sh.len()];
        sh.thermal_growth(&dt, &mut d);
        assert!(
            mid_width(&d, p.n_theta, p.n_z) > 0.0,
            "layer {l} heating must grow the bore"
        );
        sum.iter_mut().zip(&d).for_each(|(s, v)| *s += v);
    }
    let scale = total.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for (s, t) in sum.iter().zip(&total) {
        assert!((s - t).abs() <= LINEARITY_RTOL * scale);
    }
}

/// Test 5: deflection is linear (to round-off, 1e-12 of the result), positive and largest at a
/// loaded cell, and decays with distance. Around the circumference |G| decreases monotonically
/// with distance from the loaded cell; small negative values two or more cells away (Poisson
/// coupling pulls the neighbouring bore slightly inward) stay below 3% of the self-compliance.
#[test]
fn deflection_is_linear_positive_at_the_load_and_decays() {
    const LINEARITY_RTOL: f64 = 1e-12;
    const FAR_FIELD_FRACTION: f64 = 0.03;
    let p = params(72, 16, 4);
    let sh = shell(&p, EndCondition::Free);
    let (n, nz) = (p.n_theta, p.n_z);
    let nc = sh.len();
    // Linearity with two arbitrary fields.
    let p1: Vec<f64> = (0..nc)
        .map(|c| 1e6 * (1.0 + (c as f64 * 0.37).sin()))
        .collect();
    let p2: Vec<f64> = (0..nc).map(|c| 3e5 * (c as f64 * 0.11).cos()).collect();
    let (mut d1, mut d2, mut d12) = (vec![0.0; nc], vec![0.0; nc], vec![0.0; nc]);
    sh.deflection(&p1, &mut d1);
    sh.deflection(&p2, &mut d2);
    let combo: Vec<f64> = p1.iter().zip(&p2).map(|(a, b)| 2.0 * a - 3.0 * b).collect();
    sh.deflection(&combo, &mut d12);
    let scale = d12.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for c in 0..nc {
        assert!((d12[c] - (2.0 * d1[c] - 3.0 * d2[c])).abs() <= LINEARITY_RTOL * scale);
    }
    // One loaded cell at mid-width, column 10.
    let (i0, k0) = (10, nz / 2);
    let src = i0 + n * k0;
    let mut pres = vec![0.0; nc];
    pres[src] = 10e6;
    let mut d = vec![0.0; nc];
    sh.deflection(&pres, &mut d);
    let peak = d[src];
    assert!(peak > 0.0, "loaded cell must move outward");
    assert!((peak - 10e6 * sh.influence(src, src)).abs() <= 1e-12 * peak);
    assert!(
        d.iter().all(|&v| v <= peak),
        "loaded cell must have the largest deflection"
    );
    let mut prev = peak;
    for dist in 1..=n / 2 {
        let v = d[(i0 + dist) % n + n * k0].abs();
        assert!(
            v <= prev,
            "|δ| not decreasing at circumferential distance {dist}"
        );
        prev = v;
    }
    // Axially: positive and decreasing for the first three neighbours on either side.
    for side in [-1i64, 1] {
        let mut prev = peak;
        for dist in 1..=3i64 {
            let v = d[i0 + n * (k0 as i64 + side * dist) as usize];
            assert!(
                v > 0.0 && v < prev,
                "axial neighbour {dist} (side {side}): {v:e}"
            );
            prev = v;
        }
    }
    let far = (0..nc)
        .filter(|&c| (c % n).abs_diff(i0) > 2 || (c / n).abs_diff(k0) > 4)
        .map(|c| d[c].abs())
        .fold(0.0, f64::max);
    assert!(
        far < FAR_FIELD_FRACTION * peak,
        "far field {:e} of peak",
        far / peak
    );
    // A positive patch gives an outward deflection over the whole patch.
    let mut patch = vec![0.0; nc];
    for k in 6..10 {
        for i in 20..26 {
            patch[i + n * k] = 5e6;
        }
    }
    sh.deflection(&patch, &mut d);
    for k in 6..10 {
        for i in 20..26 {
            assert!(d[i + n * k] > 0.0);
        }
    }
}

/// The compliance of a cell to its own pressure G(c,c) is positive and largest at the free
/// ends of the shell, where the unsupported edge gives more than at mid-width.
#[test]
fn own_compliance_is_largest_at_the_free_ends() {
    let p = params(72, 16, 4);
    let sh = shell(&p, EndCondition::Free);
    let diag = |k: usize| sh.influence(p.n_theta * k, p.n_theta * k);
    let diag_max = (0..sh.len())
        .map(|c| sh.influence(c, c))
        .fold(0.0, f64::max);
    let mid = diag(p.n_z / 2);
    assert!(mid > 0.0);
    // The two ends mirror each other (to round-off).
    let (near, far) = (diag(0), diag(p.n_z - 1));
    assert_eq!(near.max(far), diag_max);
    assert!((near - far).abs() <= 1e-12 * diag_max, "{near} vs {far}");
    assert!(near > mid);
}

#[test]
fn inconsistent_inputs_are_refused() {
    let p = params(72, 16, 4);
    let wrong = Grid::new(72, 16, 2.0 * p.bearing_radius, p.bearing_width);
    assert!(ElasticShell::new(&p, &wrong).is_err());
    let bad_nu = Params {
        bearing_nu: 0.5,
        ..p.clone()
    };
    assert!(ElasticShell::new(&bad_nu, &grid(&bad_nu)).is_err());
    let no_layers = Params {
        n_r_shell: 0,
        ..p.clone()
    };
    assert!(ElasticShell::new(&no_layers, &grid(&no_layers)).is_err());
}

/// Reproducible pseudo-random pressure field in [−5, 25] MPa (both signs, so that no term
/// dominates the sums), xorshift64*.
fn random_pressure(len: usize, seed: u64) -> Vec<f64> {
    let mut x = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    (0..len)
        .map(|_| {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            let u = (x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
            -5e6 + 30e6 * u
        })
        .collect()
}

/// The FFT convolution of `deflection` equals the direct circulant product `deflection_direct`
/// to round-off: both evaluate the same finite sum exactly, the FFT with O(ε log n) relative
/// error of the largest term. Non-power-of-two grids (144 = 2⁴·3², 90 = 2·3²·5), an odd
/// n_theta (no Nyquist mode, 45×6), odd n_z (the middle row of the mirror split: 36×7, 8×1),
/// random fields (no symmetry in z, so both mirror parts count), and single loads at the
/// periodic seam (ξ = 0 and n_theta − 1) and off the mid-plane, which also pin the
/// convolution direction against `influence`.
#[test]
fn fft_deflection_equals_direct_product() {
    const FFT_VS_DIRECT_RTOL: f64 = 1e-12;
    let max_abs = |v: &[f64]| v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    for (nt, nz) in [(144, 24), (90, 10), (45, 6), (36, 7), (8, 1)] {
        let p = params(nt, nz, 4);
        let sh = shell(&p, EndCondition::Free);
        let nc = sh.len();
        let (mut fft, mut direct) = (vec![0.0; nc], vec![0.0; nc]);
        let (mut worst_random, mut worst_point) = (0.0f64, 0.0f64);
        for seed in 1..=3 {
            let pres = random_pressure(nc, seed + nt as u64);
            sh.deflection(&pres, &mut fft);
            sh.deflection_direct(&pres, &mut direct);
            let scale = max_abs(&direct);
            assert!(scale > 0.0);
            let err = fft
                .iter()
                .zip(&direct)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / scale;
            worst_random = worst_random.max(err);
        }
        for src in [0, nt - 1, nt * (nz / 2), nt * nz - 1] {
            let mut pres = vec![0.0; nc];
            pres[src] = 1e7;
            sh.deflection(&pres, &mut fft);
            let col: Vec<f64> = (0..nc).map(|c| 1e7 * sh.influence(c, src)).collect();
            let scale = max_abs(&col);
            let err = fft
                .iter()
                .zip(&col)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                / scale;
            worst_point = worst_point.max(err);
        }
        println!(
            "{nt}x{nz}: max |FFT - direct| / max |direct| = {worst_random:.2e} (random), \
             {worst_point:.2e} (point loads vs influence)"
        );
        let worst = worst_random.max(worst_point);
        assert!(
            worst <= FFT_VS_DIRECT_RTOL,
            "{nt}x{nz}: FFT deflection differs from the direct product by {worst:e} of the max"
        );
    }
}

/// `deflection` allocates nothing after construction (plans and scratch are made in `new`),
/// and the shell can be moved to another thread (`Send`) despite its interior scratch.
#[test]
fn deflection_does_not_allocate_and_shell_is_send() {
    fn assert_send<T: Send>(_: &T) {}
    let p = params(90, 10, 2);
    let sh = shell(&p, EndCondition::Free);
    assert_send(&sh);
    let pres = random_pressure(sh.len(), 7);
    let mut d = vec![0.0; sh.len()];
    sh.deflection(&pres, &mut d);
    let before = allocations();
    for _ in 0..5 {
        sh.deflection(&pres, &mut d);
    }
    assert_eq!(allocations(), before, "deflection allocated");
    let moved = std::thread::spawn(move || {
        let mut d2 = vec![0.0; sh.len()];
        sh.deflection(&pres, &mut d2);
        d2
    })
    .join()
    .expect("thread");
    assert_eq!(moved, d);
}
