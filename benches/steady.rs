//! Steady equilibrium of the Table 5 bearing under 1 kN at 1000 rpm (`steady --load 1000`),
//! from a fresh state each time (the model and its symbolic factorisation built once, outside
//! the timing): rigid isothermal smooth at 144 × 32 and 288 × 64, and the default mixed
//! elastic model (rough, elastic shell, isothermal) at the default grid. Prints the numeric
//! factorisations and back-substitutions one equilibrium costs, on the model's grid and on its
//! coarse levels (the rigid film's nested start, `src/model/coarse.rs`).
use criterion::{criterion_group, criterion_main, Criterion};
use journal_bearing::model::Model;
use journal_bearing::params::Params;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let omega = 1000.0 * std::f64::consts::PI / 30.0;
    let mut g = c.benchmark_group("steady_equilibrium");
    for (name, rough, elastic, nt, nz) in [
        ("rigid_smooth/144x32", false, false, 144, 32),
        ("rigid_smooth/288x64", false, false, 288, 64),
        ("rough_elastic/144x24", true, true, 144, 24),
    ] {
        let mut p = Params::default();
        p.roughness_on = rough;
        p.elastic_on = elastic;
        p.thermal_on = false;
        p.n_theta = nt;
        p.n_z = nz;
        let mut m = Model::new(p).unwrap();
        let fresh = m.state().clone();
        let (f0, b0) = m.reynolds_counts();
        let (cf0, cb0) = m.coarse_reynolds_counts();
        m.initialize_at_speed(0.0, 1000.0, omega).unwrap();
        let (f1, b1) = m.reynolds_counts();
        let (cf1, cb1) = m.coarse_reynolds_counts();
        println!(
            "{name}: eccentricity ratio {:.6}, {} factorisations, {} back-substitutions; \
             coarse levels {} and {}",
            m.outputs().eccentricity_ratio,
            f1 - f0,
            b1 - b0,
            cf1 - cf0,
            cb1 - cb0
        );
        g.bench_function(name, |b| {
            b.iter(|| {
                m.set_state(&fresh).unwrap();
                black_box(m.initialize_at_speed(0.0, 1000.0, omega).unwrap())
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);
