//! Start-up level benchmark: the Table 5 start-up (1 kN, 0 -> 1000 rpm in 0.1 s) through the
//! whole coupled model, as the README's Performance table.
//!
//! `cargo bench --bench startup` runs, in order:
//! 1. a criterion measurement of the first 10 ms of the start-up (asperity contact, the
//!    costliest part per simulated second) on the 72 x 12 grid;
//! 2. the table rows, each run once (wall and CPU time, real-time factor = CPU time over
//!    simulated time, solver statistics), printed as a Markdown table and written to
//!    target/startup_bench.csv;
//! 3. the work-precision scan: the 72 x 12 start-up at the default tolerances scaled by 4, 1,
//!    1/4 with each error-controlled integrator (ROS34PW2, the default, and ROS2) and with the
//!    fixed-step scheme, errors against the fine fixed-step reference
//!    tests/data/reference_startup_72x12.csv, written to target/startup_work_precision.csv
//!    (plotted by benches/plot_work_precision.py).
//!
//! STARTUP_BENCH=rows,scan,criterion (any subset; default all) chooses the parts;
//! STARTUP_ROWS=1,2,3 the table rows (3, the 60 s thermal transient on the default grid, takes
//! minutes).
use criterion::Criterion;
use journal_bearing::driver::{self, History, Row};
use journal_bearing::model::{Model, StepStats};
use journal_bearing::params::{Integrator, Params};
#[path = "../tests/common/reference.rs"]
mod reference;
use reference::reference;
use std::io::Write;
use std::time::Instant;

const LOAD: f64 = 1000.0;

fn omega_max() -> f64 {
    1000.0 * std::f64::consts::PI / 30.0
}

/// CPU time of this thread [s].
fn cpu_time() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

fn grid(n_theta: usize, n_z: usize) -> Params {
    Params {
        n_theta,
        n_z,
        ..Params::default()
    }
}

/// The start-up: `phases` of (duration, output step) after initialisation; the speed ramp ends
/// at 0.1 s and holds 1000 rpm after it.
fn run(p: Params, phases: &[(f64, f64)]) -> (Vec<Row>, StepStats, f64, f64) {
    let (w0, c0) = (Instant::now(), cpu_time());
    let mut m = Model::new(p).unwrap();
    m.initialize(0.0, LOAD).unwrap();
    let speed = History::ramp(omega_max(), 0.1);
    let load = History::constant(LOAD);
    let mut rows = Vec::new();
    let mut t = 0.0;
    for &(d, step) in phases {
        t += d;
        let r = driver::run(&mut m, &speed, &load, t, step, |_| {}).unwrap();
        rows.extend(r.into_iter().skip(if rows.is_empty() { 0 } else { 1 }));
    }
    (
        rows,
        *m.total_stats(),
        w0.elapsed().as_secs_f64(),
        cpu_time() - c0,
    )
}

struct Case {
    id: u32,
    name: &'static str,
    params: Params,
    phases: Vec<(f64, f64)>,
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            id: 1,
            name: "full model, 144 x 24, 0.1 s",
            params: grid(144, 24),
            phases: vec![(0.1, 1e-3)],
        },
        Case {
            id: 2,
            name: "full model, 72 x 12, 0.1 s",
            params: grid(72, 12),
            phases: vec![(0.1, 1e-3)],
        },
        Case {
            id: 3,
            name: "full model, 144 x 24, start-up then 60 s at 1000 rpm",
            params: grid(144, 24),
            phases: vec![(0.1, 1e-3), (60.0, 1.0)],
        },
    ]
}

fn switches(p: &Params) -> String {
    let on = |b: bool| if b { "on" } else { "off" };
    format!(
        "rough {}, elastic {}, thermal {}",
        on(p.roughness_on),
        on(p.elastic_on),
        on(p.thermal_on)
    )
}

/// Appends a line to the Markdown report and prints it.
fn md(out: &mut String, line: &str) {
    println!("{line}");
    out.push_str(line);
    out.push('\n');
}

fn rows_table(out: &mut String) {
    let wanted: Vec<u32> = std::env::var("STARTUP_ROWS")
        .unwrap_or_else(|_| "1,2,3".into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/target/startup_bench.csv");
    let mut csv = std::fs::File::create(path).unwrap();
    writeln!(csv, "run,grid,switches,simulated_s,wall_s,cpu_s,cpu_per_simulated_s,steps_accepted,steps_rejected,steps_failed,reynolds_solves,coupling_passes,stiffness_updates,thermal_steps,thermal_rejected,thermal_solves,thermal_film_solves").unwrap();
    md(out, "\n| run | grid | model | wall [s] | CPU [s] | CPU / simulated s | steps acc./rej. | Reynolds solves | coupling passes | thermal steps acc./rej. |");
    md(out, "|---|---|---|---|---|---|---|---|---|---|");
    for c in cases().into_iter().filter(|c| wanted.contains(&c.id)) {
        let sim: f64 = c.phases.iter().map(|p| p.0).sum();
        let g = format!("{} x {}", c.params.n_theta, c.params.n_z);
        let sw = switches(&c.params);
        let (_, s, wall, cpu) = run(c.params, &c.phases);
        md(
            out,
            &format!(
                "| {} | {g} | {sw} | {wall:.1} | {cpu:.1} | {:.1} | {} / {} | {} | {} | {} / {} |",
                c.name,
                cpu / sim,
                s.steps_accepted,
                s.steps_rejected,
                s.reynolds_solves,
                s.coupling_passes,
                s.thermal_steps,
                s.thermal_rejected
            ),
        );
        writeln!(
            csv,
            "\"{}\",{g},\"{sw}\",{sim},{wall:.3},{cpu:.3},{:.3},{},{},{},{},{},{},{},{},{},{}",
            c.name,
            cpu / sim,
            s.steps_accepted,
            s.steps_rejected,
            s.steps_failed,
            s.reynolds_solves,
            s.coupling_passes,
            s.stiffness_updates,
            s.thermal_steps,
            s.thermal_rejected,
            s.thermal_solves,
            s.thermal_film_solves
        )
        .unwrap();
    }
}

fn scan(out: &mut String) {
    let r = reference();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/target/startup_work_precision.csv"
    );
    let mut csv = std::fs::File::create(path).unwrap();
    writeln!(csv, "scheme,tolerance_factor,wall_s,cpu_s,steps_accepted,thermal_steps,max_contact_force_error_n,max_orbit_error_m,peak_temperature_error_k").unwrap();
    md(out, "\n| scheme | tolerance factor | CPU [s] | steps | max contact force error [% load] | max orbit error [% C] | peak T error [K] |");
    md(out, "|---|---|---|---|---|---|---|");
    let base = grid(72, 12);
    let mut runs: Vec<(&str, f64, Params)> = [
        ("ROS34PW2 (default)", Integrator::Ros34pw2),
        ("ROS2", Integrator::Ros2),
    ]
    .iter()
    .flat_map(|&(scheme, integrator)| {
        let base = &base;
        [4.0, 1.0, 0.25].into_iter().map(move |f| {
            let p = Params {
                integrator,
                rtol: base.rtol * f,
                atol: base.atol * f,
                atol_velocity: base.atol_velocity * f,
                thermal_atol: base.thermal_atol * f,
                ..base.clone()
            };
            (scheme, f, p)
        })
    })
    .collect();
    runs.push((
        "fixed 5e-5 s / 1e-4 s",
        f64::NAN,
        Params {
            integrator: Integrator::LinearlyImplicit,
            thermal_adaptive: false,
            ..base.clone()
        },
    ));
    for (scheme, f, p) in runs {
        let c = p.clearance;
        let (rows, s, wall, cpu) = run(p, &[(0.1, 1e-3)]);
        let (mut ef, mut eo) = (0.0f64, 0.0f64);
        for (a, b) in rows.iter().zip(&r) {
            ef = ef.max((a.outputs.contact_force - b[3]).abs());
            eo = eo.max(
                ((a.outputs.journal_x - b[1]).powi(2) + (a.outputs.journal_y - b[2]).powi(2))
                    .sqrt(),
            );
        }
        let peak = |v: &mut dyn Iterator<Item = f64>| v.fold(f64::MIN, f64::max);
        let et = peak(&mut rows.iter().map(|x| x.outputs.max_temperature))
            - peak(&mut r.iter().map(|x| x[4]));
        md(
            out,
            &format!(
                "| {scheme} | {} | {cpu:.1} | {} | {:.3} | {:.4} | {et:+.4} |",
                if f.is_finite() {
                    f.to_string()
                } else {
                    "–".into()
                },
                s.steps_accepted,
                100.0 * ef / LOAD,
                100.0 * eo / c
            ),
        );
        writeln!(
            csv,
            "{scheme},{f},{wall:.3},{cpu:.3},{},{},{ef:.6},{eo:.6e},{et:.6}",
            s.steps_accepted, s.thermal_steps
        )
        .unwrap();
    }
}

fn criterion_part() {
    let mut c = Criterion::default()
        .sample_size(10)
        .measurement_time(std::time::Duration::from_secs(20))
        .warm_up_time(std::time::Duration::from_secs(1))
        .configure_from_args();
    c.bench_function("startup/full/72x12/first_10ms", |b| {
        b.iter(|| run(grid(72, 12), &[(0.01, 1e-3)]))
    });
    c.final_summary();
}

/// The README's generated block: between these two lines, replaced whole by
/// `STARTUP_BENCH_README=1 cargo bench --bench startup`.
const BEGIN: &str =
    "<!-- begin: generated by `STARTUP_BENCH_README=1 cargo bench --bench startup` -->";
const END: &str = "<!-- end: generated -->";

/// Replaces the README's generated block with `body`.
fn update_readme(body: &str) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let text = std::fs::read_to_string(path).unwrap();
    let (Some(b), Some(e)) = (text.find(BEGIN), text.find(END)) else {
        panic!("README.md has no generated block ({BEGIN} … {END})");
    };
    let new = format!("{}{BEGIN}\n{body}{}", &text[..b], &text[e..]);
    std::fs::write(path, new).unwrap();
    println!("README.md: the generated block was replaced");
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let load = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|t| t.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "?".into());
    format!("{cpu}, {cores} cores, load average {load} at the end of the run")
}

fn main() {
    let parts = std::env::var("STARTUP_BENCH").unwrap_or_else(|_| "criterion,rows,scan".into());
    if parts.contains("criterion") {
        criterion_part();
    }
    let mut out = String::new();
    if parts.contains("rows") {
        rows_table(&mut out);
    }
    if parts.contains("scan") {
        md(
            &mut out,
            "\nWork against precision: the 72 × 12 start-up (0.1 s) at the default tolerances \
             scaled by the factor (`solver.rtol`, `solver.atol`, `solver.atol_velocity`, \
             `solver.thermal_atol`) with each error-controlled integrator (`solver.integrator` \
             3, the default, and 2) and the fixed-step scheme, errors against the fine \
             fixed-step reference `tests/data/reference_startup_72x12.csv`:",
        );
        scan(&mut out);
    }
    md(
        &mut out,
        &format!("\nMachine: {}; single-threaded.", machine()),
    );
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/target/startup_bench.md");
    std::fs::write(path, &out).unwrap();
    if std::env::var("STARTUP_BENCH_README").as_deref() == Ok("1") {
        update_readme(&out);
    }
}
