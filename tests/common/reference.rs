//! The fine start-up references shipped in tests/data (their sources and settings are in
//! tests/data/README.md and in each file's header), read by tests/stepping.rs and
//! benches/startup.rs.

/// Rows of tests/data/reference_startup_72x12.csv (the Table 5 start-up by the fine
/// fixed-step scheme): time, journal x, y, contact force, T_max.
pub fn reference() -> Vec<[f64; 5]> {
    reference_file("reference_startup_72x12.csv")
}

/// Rows of the reference `name` in tests/data: time, journal x, y, contact force, T_max.
#[allow(dead_code)] // tests/stepping.rs reads the Proelss reference, benches/startup.rs does not
pub fn reference_file(name: &str) -> Vec<[f64; 5]> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let cols = [
        col("time"),
        col("journal.x"),
        col("journal.y"),
        col("contact_force"),
        col("max_temperature"),
    ];
    lines
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|v| v.parse().unwrap()).collect();
            cols.map(|c| f[c])
        })
        .collect()
}
