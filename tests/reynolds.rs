//! Reynolds solver: Raimondi–Boyd finite bearing, Ocvirk short bearing, complementarity checks.
use journal_bearing::grid::Grid;
use journal_bearing::reynolds::{FilmCoeffs, ReynoldsSolver};
use std::f64::consts::PI;

struct Case {
    r: f64,
    l: f64,
    c: f64,
    eta: f64,
    omega: f64,
}

/// Load [N] and attitude angle [rad] of the smooth rigid bearing at eccentricity ratio eps
/// (journal displaced straight down), on an n_theta × n_z grid.
fn load_and_attitude(case: &Case, eps: f64, n_theta: usize, n_z: usize) -> (f64, f64) {
    solve_case(case, eps, n_theta, n_z).0
}

/// Solves the case; returns ((load, attitude), p, residual w, clipped unconstrained p).
fn solve_case(
    case: &Case,
    eps: f64,
    n_theta: usize,
    n_z: usize,
) -> ((f64, f64), Vec<f64>, Vec<f64>, Vec<f64>) {
    let g = Grid::new(n_theta, n_z, case.r, case.l);
    // Thickest film at the centre of column i_max; journal displaced opposite.
    let i_max = n_theta / 4;
    let th_max = g.theta(i_max);
    let (dir_x, dir_y) = (-(th_max.cos()), -(th_max.sin()));
    let n = g.len();
    let mut f = FilmCoeffs::new(n);
    for k in 0..n_z {
        for i in 0..n_theta {
            let c = g.idx(i, k);
            let h = case.c - eps * case.c * (dir_x * g.cos[i] + dir_y * g.sin[i]);
            f.kx[c] = h.powi(3) / (12.0 * case.eta);
            f.kz[c] = f.kx[c];
            f.couette[c] = h;
        }
    }
    // Raimondi–Boyd's film starts at the thickest film: p = 0 held along that axial line.
    let held: Vec<(usize, f64)> = (0..n_z).map(|k| (g.idx(i_max, k), 0.0)).collect();
    let mut s = ReynoldsSolver::new(&g, &held).unwrap();
    let mut p = vec![0.0; n];
    let mut rhs = vec![0.0; n];
    s.solve(&f, case.omega * case.r, &mut p, &mut rhs).unwrap();
    let w_res = s.residual().to_vec();
    let mut p_free = vec![0.0; n];
    s.solve_unconstrained(&f, case.omega * case.r, &mut p_free)
        .unwrap();
    let clipped: Vec<f64> = p_free.iter().map(|&v| v.max(0.0)).collect();
    let (mut fx, mut fy) = (0.0, 0.0);
    for k in 0..n_z {
        for i in 0..n_theta {
            let c = g.idx(i, k);
            fx -= p[c] * g.cos[i] * g.area();
            fy -= p[c] * g.sin[i] * g.area();
        }
    }
    // Load on the journal balances the film force: W = −F. Line of centres points down (0, −1).
    let (wx, wy) = (-fx, -fy);
    let w = (wx * wx + wy * wy).sqrt();
    let cosang = (wx * dir_x + wy * dir_y) / w;
    ((w, cosang.clamp(-1.0, 1.0).acos()), p, w_res, clipped)
}

fn sommerfeld(case: &Case, w: f64) -> f64 {
    let n_rps = case.omega / (2.0 * PI);
    case.eta * n_rps * case.l * 2.0 * case.r / w * (case.r / case.c).powi(2)
}

fn rb_rows() -> Vec<(f64, f64, f64)> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/raimondi_boyd_LD1.csv"
    ))
    .expect("reference table tests/data/raimondi_boyd_LD1.csv");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("eps"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            (v[0], v[1], v[2])
        })
        .collect()
}

/// Raimondi–Boyd tolerances, the figures the README states: Sommerfeld number within 1.5 %
/// and attitude angle within 0.1° at every tabulated ε. Measured on [`RB_GRID`]: worst
/// S error 1.43 % (ε = 0.4), worst attitude error 0.058° (ε = 0.97); the chart values of S
/// are themselves read to about 2 %, the attitude angles come from a converged
/// finite-difference solution (see the table's header).
const RB_S_TOL: f64 = 0.015;
const RB_PHI_TOL_DEG: f64 = 0.1;
/// Grid of the Raimondi–Boyd comparison: 144 × 48 cells (Δθ = 2.5°, L/48).
const RB_GRID: (usize, usize) = (144, 48);

fn rb_case() -> Case {
    // L/D = 1; speed and viscosity drop out of S.
    Case {
        r: 0.012,
        l: 0.024,
        c: 4e-5,
        eta: 0.06,
        omega: 100.0,
    }
}

#[test]
fn raimondi_boyd_finite_bearing_ld1() {
    let case = rb_case();
    let (mut worst_s, mut worst_phi) = ((0.0f64, 0.0), (0.0f64, 0.0));
    for (eps, s_rb, phi_rb) in rb_rows() {
        let (w, phi) = load_and_attitude(&case, eps, RB_GRID.0, RB_GRID.1);
        let s = sommerfeld(&case, w);
        let (es, ephi) = ((s / s_rb - 1.0).abs(), (phi.to_degrees() - phi_rb).abs());
        eprintln!(
            "eps {eps}: S {s:.5} vs {s_rb} ({:+.2} %), phi {:.3} vs {phi_rb} deg",
            100.0 * (s / s_rb - 1.0),
            phi.to_degrees()
        );
        if es > worst_s.0 {
            worst_s = (es, eps);
        }
        if ephi > worst_phi.0 {
            worst_phi = (ephi, eps);
        }
        assert!(es <= RB_S_TOL, "eps {eps}: S {s} vs {s_rb}");
        assert!(
            ephi <= RB_PHI_TOL_DEG,
            "eps {eps}: phi {} vs {phi_rb}",
            phi.to_degrees()
        );
    }
    eprintln!(
        "worst: S {:.2} % at eps {}, attitude {:.3} deg at eps {}",
        100.0 * worst_s.0,
        worst_s.1,
        worst_phi.0,
        worst_phi.1
    );
}

#[test]
fn mesh_refinement_converges() {
    // Load at ε = 0.8 on grids refined by 2 each way; the 288 × 96 solution is the reference.
    // Central differences are second order: each refinement must cut the error by at least
    // 2.5 (4 in the asymptotic range; the free boundary costs some of it).
    let case = rb_case();
    let w_ref = load_and_attitude(&case, 0.8, 288, 96).0;
    let errs: Vec<f64> = [(36, 12), (72, 24), (144, 48)]
        .iter()
        .map(|&(a, b)| (load_and_attitude(&case, 0.8, a, b).0 / w_ref - 1.0).abs())
        .collect();
    assert!(
        errs[0] / errs[1] > 2.5 && errs[1] / errs[2] > 2.5,
        "errors {errs:?}"
    );
}

#[test]
fn short_bearing_limit_approaches_ocvirk() {
    // Ocvirk (docs/model.md §14): W = η U L³/(4C²)·ε√(16ε² + π²(1−ε²))/(1−ε²)². The finite solution
    // approaches it from below as L/D → 0 (the neglected circumferential flow lowers the load):
    // the ratio must rise towards 1 and be within 3 % at L/D = 1/16 (the side-leakage correction
    // is O((L/D)²) relative, about 1–2 % there at ε = 0.5).
    let eps: f64 = 0.5;
    let mut ratios = vec![];
    for ld in [0.5, 0.25, 1.0 / 16.0] {
        let case = Case {
            r: 0.012,
            l: 0.024 * ld,
            c: 4e-5,
            eta: 0.06,
            omega: 100.0,
        };
        let (w, _) = load_and_attitude(&case, eps, 144, 16);
        let u = case.omega * case.r;
        let w_ocvirk = case.eta * u * case.l.powi(3) / (4.0 * case.c * case.c)
            * eps
            * (16.0 * eps * eps + PI * PI * (1.0 - eps * eps)).sqrt()
            / (1.0 - eps * eps).powi(2);
        ratios.push(w / w_ocvirk);
    }
    assert!(ratios[0] < ratios[1] && ratios[1] < ratios[2], "{ratios:?}");
    assert!((ratios[2] - 1.0).abs() < 0.03, "{ratios:?}");
}

#[test]
fn complementarity_conditions_hold_and_differ_from_clipping() {
    let case = rb_case();
    let (_, p, w, clipped) = solve_case(&case, 0.7, 72, 24);
    let p_max = p.iter().cloned().fold(0.0, f64::max);
    let w_max = w.iter().map(|v| v.abs()).fold(0.0, f64::max);
    // Tolerances from round-off of the sparse solve: 1e-10 of the largest magnitudes.
    let (tp, tw) = (1e-10 * p_max, 1e-10 * w_max);
    let mut n_cav = 0;
    let held_col = 72 / 4; // the column held at p = 0 (its residual is the supply flow)
    for c in 0..p.len() {
        if c % 72 == held_col {
            continue;
        }
        assert!(p[c] >= 0.0, "p < 0 at {c}");
        if p[c] == 0.0 {
            n_cav += 1;
            assert!(w[c] >= -tw, "outflow residual {} < 0 where p = 0", w[c]);
        } else {
            assert!(w[c].abs() <= tw, "Reynolds residual {} where p > 0", w[c]);
        }
        assert!((p[c] * w[c]).abs() <= tp * w_max);
    }
    assert!(
        n_cav > p.len() / 4,
        "expected a cavitated zone, got {n_cav} cells"
    );
    let diff = p
        .iter()
        .zip(&clipped)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        diff > 0.05 * p_max,
        "complementarity solution should differ from clipping: {diff}"
    );
}

/// Film coefficients of a converging–diverging gap on a small grid, with a contact-like zone
/// (upwind weight 1), a blend band (weight ½) and the full film (weight 0), and a squeeze term.
fn blended_film(g: &Grid, u_weight: impl Fn(usize) -> f64) -> FilmCoeffs {
    let (c0, eta) = (4e-5, 0.06);
    let mut f = FilmCoeffs::new(g.len());
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            let h = c0 * (1.0 + 0.85 * g.cos[i]) * (1.0 + 0.1 * g.z(k) / g.width);
            f.kx[c] = 0.9 * h.powi(3) / (12.0 * eta);
            f.kz[c] = 1.1 * h.powi(3) / (12.0 * eta);
            f.couette[c] = h + 2e-7;
            f.squeeze[c] = 1e-4 * g.sin[i];
            f.upwind[c] = u_weight(i);
        }
    }
    f
}

/// Largest finite-volume imbalance of p, relative to the largest Couette flux, with the Couette
/// face values taken as `face(c, ce)` (the face between c and its east neighbour ce, U > 0):
/// Σ_faces g (p_nb − p_c) = (U/2)(F_e − F_w) Δz + A φ_c ∂h/∂t in every cell (docs/model.md §3),
/// with harmonic-mean conductances and the ends at p = 0 half a cell from the last centres.
fn fv_imbalance(
    g: &Grid,
    f: &FilmCoeffs,
    u: f64,
    p: &[f64],
    face: impl Fn(usize, usize) -> f64,
) -> f64 {
    // The largest imbalance below is a fold of f64::max, which would skip a NaN.
    assert!(p.iter().all(|v| v.is_finite()), "pressure not finite");
    let hm = |a: f64, b: f64| 2.0 * a * b / (a + b);
    let (dx, dz) = (g.dx(), g.dz);
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for k in 0..g.n_z {
        for i in 0..g.n_theta {
            let c = g.idx(i, k);
            let (w, e) = g.west_east(i);
            let (cw, ce) = (g.idx(w, k), g.idx(e, k));
            let mut net = hm(f.kx[c], f.kx[ce]) * dz / dx * (p[ce] - p[c])
                + hm(f.kx[c], f.kx[cw]) * dz / dx * (p[cw] - p[c]);
            for (nb, inside) in [(k.wrapping_sub(1), k > 0), (k + 1, k + 1 < g.n_z)] {
                net += if inside {
                    let cn = g.idx(i, nb);
                    hm(f.kz[c], f.kz[cn]) * dx / dz * (p[cn] - p[c])
                } else {
                    f.kz[c] * dx / (0.5 * dz) * (0.0 - p[c])
                };
            }
            let flux_e = 0.5 * u * face(c, ce) * dz;
            let flux_w = 0.5 * u * face(cw, c) * dz;
            scale = scale.max(flux_e.abs());
            worst = worst.max((net - (flux_e - flux_w) - g.area() * f.squeeze[c]).abs());
        }
    }
    worst / scale
}

/// Contact-zone upwinding (docs/model.md §3): where a cell's upwind weight is w, the Couette
/// face value is (1 − w)·mean + w·upstream with the larger weight of the two cells. The
/// unconstrained solution must satisfy the finite-volume balance written with those faces to
/// round-off, and must NOT satisfy the all-central balance (so the test fails if the weights
/// are ignored).
#[test]
fn contact_zone_upwinding_enters_the_couette_faces() {
    let g = Grid::new(24, 6, 0.012, 0.008);
    let weight = |i: usize| match i {
        9..=14 => 1.0,
        7 | 8 | 15 | 16 => 0.5,
        _ => 0.0,
    };
    let f = blended_film(&g, weight);
    let u = 1.2;
    let mut s = ReynoldsSolver::new(&g, &[]).unwrap();
    let mut p = vec![0.0; g.len()];
    s.solve_unconstrained(&f, u, &mut p).unwrap();
    let blended = |c: usize, ce: usize| {
        let w = f.upwind[c].max(f.upwind[ce]);
        (1.0 - w) * 0.5 * (f.couette[c] + f.couette[ce]) + w * f.couette[c]
    };
    let central = |c: usize, ce: usize| 0.5 * (f.couette[c] + f.couette[ce]);
    let (e_blend, e_central) = (
        fv_imbalance(&g, &f, u, &p, blended),
        fv_imbalance(&g, &f, u, &p, central),
    );
    // Round-off of a 144-unknown Cholesky solve on the scaled system: ~1e-13 of the fluxes.
    assert!(e_blend < 1e-9, "imbalance with blended faces {e_blend:e}");
    assert!(
        e_central > 1e-3,
        "the upwinding should change the balance: {e_central:e}"
    );
    // With every weight zero the same solver gives the central balance.
    let f0 = blended_film(&g, |_| 0.0);
    s.solve_unconstrained(&f0, u, &mut p).unwrap();
    let central0 = |c: usize, ce: usize| 0.5 * (f0.couette[c] + f0.couette[ce]);
    assert!(fv_imbalance(&g, &f0, u, &p, central0) < 1e-9);
}

/// Held (oil-hole) cells keep their supply pressure exactly through the complementarity solve,
/// and feed their neighbours: with the cells held at 0.3 MPa in what is otherwise the cavitated
/// (diverging) zone, the pressure there is the supply pressure instead of 0.
#[test]
fn held_cells_keep_the_supply_pressure_in_the_cavitated_zone() {
    let g = Grid::new(24, 6, 0.012, 0.008);
    let f = blended_film(&g, |_| 0.0);
    let u = 1.2;
    // Diverging gap: h = C(1 + 0.85 cos θ) grows for θ ∈ (π, 2π); cell 18 is at 277.5°.
    let holes: Vec<usize> = (2..4).map(|k| g.idx(18, k)).collect();
    let supply = 3e5;
    let solve = |held: &[(usize, f64)]| {
        let mut s = ReynoldsSolver::new(&g, held).unwrap();
        let mut p = vec![0.0; g.len()];
        let mut rhs = vec![0.0; g.len()];
        s.solve(&f, u, &mut p, &mut rhs).unwrap();
        p
    };
    let free = solve(&[]);
    let held: Vec<(usize, f64)> = holes.iter().map(|&c| (c, supply)).collect();
    let fed = solve(&held);
    for &c in &holes {
        assert_eq!(free[c], 0.0, "cell {c} is cavitated without the hole");
        assert_eq!(fed[c], supply, "cell {c} holds the supply pressure");
    }
    // The hole pressurises its neighbourhood (the axial neighbours in the same column).
    for c in [g.idx(18, 1), g.idx(18, 4)] {
        assert!(fed[c] > 0.0 && free[c] == 0.0, "cell {c}: {}", fed[c]);
    }
}

/// The coefficient assembly sets the upwind weight from H = h/σ of rough surfaces: 1 in
/// asperity contact (H ≤ 1), 0 in the full film (H ≥ 3), the smoothstep 3t² − 2t³ of
/// t = (3 − H)/2 between; smooth surfaces are never upwinded.
#[test]
fn upwind_weights_follow_the_contact_ratio() {
    use journal_bearing::reynolds::FlowFactors;
    use journal_bearing::roughness::Surfaces;
    let sigma = 0.55e-6;
    let rough = Surfaces::new(true, sigma, 0.512e-6, 0.2e-6, 1.0);
    let hh = [-1.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0];
    let h: Vec<f64> = hh.iter().map(|x| x * sigma).collect();
    let n = h.len();
    let (dhdt, eta) = (vec![0.0; n], vec![0.05; n]);
    let mut f = FilmCoeffs::new(n);
    let mut flow = FlowFactors::new(n);
    f.assemble(&rough, &h, &dhdt, &eta, 1.0, &mut flow).unwrap();
    for (c, &x) in hh.iter().enumerate() {
        let t: f64 = ((3.0 - x) / 2.0).clamp(0.0, 1.0);
        assert_eq!(f.upwind[c], t * t * (3.0 - 2.0 * t), "H {x}");
    }
    assert_eq!(&f.upwind[..3], &[1.0, 1.0, 1.0]);
    assert_eq!(&f.upwind[6..], &[0.0, 0.0]);
    let smooth = rough.with_roughness(false);
    let h: Vec<f64> = hh.iter().map(|x| (x.abs() + 0.5) * sigma).collect();
    f.assemble(&smooth, &h, &dhdt, &eta, 1.0, &mut flow)
        .unwrap();
    assert!(f.upwind.iter().all(|&w| w == 0.0));
}
