//! One complementarity Reynolds solve of the Table 5 bearing (smooth film coefficients of the
//! rough model at the default roughness) at three grids and two eccentricities, cold and
//! warm-started, against one numeric Cholesky factorisation of the same system; that unit of
//! cost and one back-substitution in band form (the cavitated columns cut the periodic
//! coupling, the default) and by the general sparse Cholesky (`use_band = false`).
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use journal_bearing::grid::Grid;
use journal_bearing::params::Params;
use journal_bearing::reynolds::{FilmCoeffs, ReynoldsSolver};
use journal_bearing::roughness::Surfaces;
use std::hint::black_box;

fn setup(nt: usize, nz: usize, eps: f64) -> (ReynoldsSolver, FilmCoeffs, f64) {
    let p = Params::default();
    let g = Grid::new(nt, nz, p.bearing_radius, p.bearing_width);
    let s = Surfaces::new(
        true,
        p.sigma(),
        p.journal_roughness,
        p.bearing_roughness,
        1.0,
    );
    let mut f = FilmCoeffs::new(g.len());
    for k in 0..nz {
        for i in 0..nt {
            let c = g.idx(i, k);
            let h = p.clearance * (1.0 + eps * g.sin[i]);
            let fa = s.factors(h);
            let k3 = fa.h_t.powi(3) / (12.0 * p.oil_viscosity);
            f.kx[c] = fa.phi_x * k3;
            f.kz[c] = fa.phi_z * k3;
            f.couette[c] = fa.h_t + fa.sigma_phi_s;
        }
    }
    let u = 1000.0 * std::f64::consts::PI / 30.0 * p.journal_radius();
    (ReynoldsSolver::new(&g, &[]).unwrap(), f, u)
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("reynolds_lcp");
    for &(nt, nz) in &[(72, 16), (144, 32), (288, 64)] {
        for &eps in &[0.6, 0.9] {
            let (mut s, f, u) = setup(nt, nz, eps);
            let n = nt * nz;
            let mut p = vec![0.0; n];
            let mut rhs = vec![0.0; n];
            let id = format!("{nt}x{nz}/eps{eps}");
            group.bench_function(BenchmarkId::new("cold", &id), |b| {
                b.iter(|| {
                    p.iter_mut().for_each(|v| *v = 0.0);
                    black_box(s.solve(&f, u, &mut p, &mut rhs).unwrap())
                })
            });
            // Warm start from the solution of a neighbouring time step (ε 0.2 % smaller).
            let (mut s2, f2, _) = setup(nt, nz, eps * 0.998);
            s2.solve(&f2, u, &mut p, &mut rhs).unwrap();
            let warm = p.clone();
            let it_warm = s
                .solve(&f, u, &mut { warm.clone() }, &mut rhs)
                .unwrap()
                .iterations;
            group.bench_function(BenchmarkId::new("warm", &id), |b| {
                b.iter(|| {
                    p.copy_from_slice(&warm);
                    black_box(s.solve(&f, u, &mut p, &mut rhs).unwrap())
                })
            });
            let it = s
                .solve(&f, u, &mut { vec![0.0; n] }, &mut rhs)
                .unwrap()
                .iterations;
            println!("{id}: cold start {it}, warm start {it_warm} active-set iterations");
            let mut exact = vec![0.0; n];
            s.solve(&f, u, &mut exact, &mut rhs).unwrap();
            for (form, band) in [("band", true), ("sparse", false)] {
                s.use_band = band;
                group.bench_function(
                    BenchmarkId::new(format!("one_factorisation_{form}"), &id),
                    |b| {
                        b.iter(|| {
                            // Started from its own solution the solve is one assembly, one numeric
                            // factorisation, one solve and one residual: the unit of cost.
                            p.copy_from_slice(&exact);
                            black_box(s.solve(&f, u, &mut p, &mut rhs).unwrap().iterations)
                        })
                    },
                );
                p.copy_from_slice(&exact);
                s.solve(&f, u, &mut p, &mut rhs).unwrap();
                group.bench_function(
                    BenchmarkId::new(format!("back_substitution_{form}"), &id),
                    |b| {
                        b.iter(|| {
                            rhs.iter_mut().for_each(|v| *v = 1.0);
                            s.solve_perturbation(&mut rhs);
                            black_box(rhs[0])
                        })
                    },
                );
            }
            s.use_band = true;
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);
