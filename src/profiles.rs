//! Fixed-size field profiles: the grid fields resampled to points that do not depend on `grid.*`,
//! so that an FMU (whose variables cannot change with the grid) can output field distributions.
//!
//! - Circumferential profiles on the mid-plane z = L/2: [`N_THETA`] points θ_j = j·5°,
//!   j = 0…71, θ counter-clockwise from +x (docs/model.md §1).
//! - Axial profiles: [`N_Z`] points z_k = k·L/16, k = 0…16, along the cell column of the
//!   largest bore-surface temperature (temperature, thermal expansion) or of the largest total
//!   pressure p + p_c (fluid pressure, contact pressure, film thickness, elastic deformation); the
//!   two angles are outputs too.
//!
//! Resampling: linear interpolation between cell centres (bilinear on the mid-plane; periodic in
//! θ). Beyond the outermost cell centres (the last half cell at z = 0 and z = L) the fluid
//! pressure runs linearly to its boundary value 0 there (docs/model.md §3); the other fields have
//! no boundary value and are held at the outermost centre value. This is an approximation of
//! the field between the centres, not a higher-order reconstruction.
//!
//! [`compute`] works on slices of the grid fields and writes into a [`Profiles`] owned by the
//! caller: no allocation.
#![forbid(unsafe_code)]

use crate::grid::Grid;
use crate::model::Model;
use crate::thermal::{BoreInterface, ThermalState};
use std::sync::OnceLock;

/// Points of a circumferential profile (5° apart).
pub const N_THETA: usize = 72;
/// Points of an axial profile (z/L = 0, 1/16, …, 1).
pub const N_Z: usize = 17;

/// The profiled fields, in the order of [`FIELDS`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    Temperature = 0,
    FluidPressure = 1,
    ContactPressure = 2,
    FilmThickness = 3,
    ElasticDeformation = 4,
    ThermalExpansion = 5,
}

/// Number of profiled fields.
pub const N_FIELDS: usize = 6;

/// One profiled field: name part, unit, display unit, description, and which axial column it
/// follows.
pub struct FieldDef {
    pub field: Field,
    /// The `FIELD` of `profile.theta.FIELD[j]` / `profile.z.FIELD[k]`.
    pub name: &'static str,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    /// Axial profile through the column of the largest bore-surface temperature (true) or of
    /// the largest total pressure p + p_c (false).
    pub axial_at_max_temperature: bool,
    /// The field's boundary value at z = 0 and z = L, if it has one.
    pub end_value: Option<f64>,
}

/// The profiled fields (one source for the FMI variables, their documentation and the CSV).
pub static FIELDS: [FieldDef; N_FIELDS] = [
    FieldDef {
        field: Field::Temperature,
        name: "temperature",
        unit: "K",
        display_unit: Some("degC"),
        description: "Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off)",
        axial_at_max_temperature: true,
        end_value: None,
    },
    FieldDef {
        field: Field::FluidPressure,
        name: "fluid_pressure",
        unit: "Pa",
        display_unit: Some("MPa"),
        description: "Fluid-film pressure (gauge)",
        axial_at_max_temperature: false,
        end_value: Some(0.0),
    },
    FieldDef {
        field: Field::ContactPressure,
        name: "contact_pressure",
        unit: "Pa",
        display_unit: Some("MPa"),
        description: "Asperity contact pressure",
        axial_at_max_temperature: false,
        end_value: None,
    },
    FieldDef {
        field: Field::FilmThickness,
        name: "film_thickness",
        unit: "m",
        display_unit: Some("um"),
        description: "Nominal film thickness h (with elastic and thermal deformation)",
        axial_at_max_temperature: false,
        end_value: None,
    },
    FieldDef {
        field: Field::ElasticDeformation,
        name: "elastic_deformation",
        unit: "m",
        display_unit: Some("um"),
        description: "Elastic radial deflection of the bore (opens the gap)",
        axial_at_max_temperature: false,
        end_value: None,
    },
    FieldDef {
        field: Field::ThermalExpansion,
        name: "thermal_expansion",
        unit: "m",
        display_unit: Some("um"),
        description: "Thermal reduction of the gap: bore growth plus journal growth",
        axial_at_max_temperature: true,
        end_value: None,
    },
];

/// θ_j of circumferential point j [rad].
pub fn theta_of(j: usize) -> f64 {
    j as f64 * 2.0 * std::f64::consts::PI / N_THETA as f64
}

/// z_k / L of axial point k.
pub fn z_fraction_of(k: usize) -> f64 {
    k as f64 / (N_Z - 1) as f64
}

/// The profiles of every field at one time, SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Profiles {
    /// `theta[f][j]`: field f at θ_j on the mid-plane.
    pub theta: [[f64; N_THETA]; N_FIELDS],
    /// `z[f][k]`: field f at z_k along its axial column.
    pub z: [[f64; N_Z]; N_FIELDS],
    /// θ of the cell column of the largest bore-surface temperature [rad].
    pub theta_max_temperature: f64,
    /// θ of the cell column of the largest total pressure p + p_c [rad].
    pub theta_max_pressure: f64,
}

impl Default for Profiles {
    fn default() -> Self {
        Profiles {
            theta: [[0.0; N_THETA]; N_FIELDS],
            z: [[0.0; N_Z]; N_FIELDS],
            theta_max_temperature: 0.0,
            theta_max_pressure: 0.0,
        }
    }
}

/// What a profile variable is: a point of a field's profile, or one of the two column angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Theta(Field, usize),
    Z(Field, usize),
    ThetaMaxTemperature,
    ThetaMaxPressure,
}

impl Profiles {
    pub fn get(&self, s: Slot) -> f64 {
        match s {
            Slot::Theta(f, j) => self.theta[f as usize][j],
            Slot::Z(f, k) => self.z[f as usize][k],
            Slot::ThetaMaxTemperature => self.theta_max_temperature,
            Slot::ThetaMaxPressure => self.theta_max_pressure,
        }
    }
}

/// One profile variable: FMI name, unit, display unit, description, slot.
pub struct ProfileVar {
    pub name: String,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub slot: Slot,
}

/// Every profile variable, in FMI order: for each field `profile.theta.FIELD[0..72]`, then for
/// each field `profile.z.FIELD[0..17]`, then `profile.z.theta_max_temperature` and
/// `profile.z.theta_max_pressure`. Built once.
pub fn variables() -> &'static [ProfileVar] {
    static TABLE: OnceLock<Vec<ProfileVar>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut v = Vec::with_capacity(N_FIELDS * (N_THETA + N_Z) + 2);
        for d in &FIELDS {
            for j in 0..N_THETA {
                v.push(ProfileVar {
                    name: format!("profile.theta.{}[{j}]", d.name),
                    unit: d.unit,
                    display_unit: d.display_unit,
                    description: format!(
                        "{} on the mid-plane z = L/2 at theta = {} deg (counter-clockwise from +x)",
                        d.description,
                        j * 360 / N_THETA
                    ),
                    slot: Slot::Theta(d.field, j),
                });
            }
        }
        for d in &FIELDS {
            let column = if d.axial_at_max_temperature {
                "profile.z.theta_max_temperature"
            } else {
                "profile.z.theta_max_pressure"
            };
            for k in 0..N_Z {
                v.push(ProfileVar {
                    name: format!("profile.z.{}[{k}]", d.name),
                    unit: d.unit,
                    display_unit: d.display_unit,
                    description: format!(
                        "{} at z/L = {}/{} along the cell column at {column}",
                        d.description,
                        k,
                        N_Z - 1
                    ),
                    slot: Slot::Z(d.field, k),
                });
            }
        }
        v.push(ProfileVar {
            name: "profile.z.theta_max_temperature".into(),
            unit: "rad",
            display_unit: Some("deg"),
            description: "Angle of the cell column of the largest bore-surface temperature (axial temperature and thermal-expansion profiles)".into(),
            slot: Slot::ThetaMaxTemperature,
        });
        v.push(ProfileVar {
            name: "profile.z.theta_max_pressure".into(),
            unit: "rad",
            display_unit: Some("deg"),
            description: "Angle of the cell column of the largest total pressure p + p_c (axial pressure, contact-pressure, film and elastic profiles)".into(),
            slot: Slot::ThetaMaxPressure,
        });
        v
    })
}

/// Cell values of the profiled fields, as functions of the flat cell index (`i + n_theta k`).
pub trait CellFields {
    fn value(&self, field: Field, cell: usize) -> f64;
    /// Bore-surface temperature and total pressure p + p_c of a cell (the two column criteria);
    /// a source may compute them together.
    fn temperature_and_total_pressure(&self, cell: usize) -> (f64, f64) {
        (
            self.value(Field::Temperature, cell),
            self.value(Field::FluidPressure, cell) + self.value(Field::ContactPressure, cell),
        )
    }
}

/// The fields of a [`Model`]'s state: fluid pressure, deformations and temperatures as stored,
/// film thickness and contact pressure recomputed from the journal position and deformations.
struct ModelFields<'a> {
    model: &'a Model,
    /// Thermal state, interface and asperity heat flux per contact pressure μ_c U [W/(m² Pa)].
    thermal: Option<(&'a ThermalState, BoreInterface, f64)>,
    t_isothermal: f64,
}

impl CellFields for ModelFields<'_> {
    fn value(&self, field: Field, c: usize) -> f64 {
        let st = self.model.state();
        match field {
            Field::Temperature => match &self.thermal {
                Some((ts, bi, mu_u)) => {
                    let f = self.model.film_of_state(c);
                    bi.temperature(ts, c, f.h_flow, mu_u * f.pc)
                }
                None => self.t_isothermal,
            },
            Field::FluidPressure => st.p[c],
            Field::ContactPressure => self.model.film_of_state(c).pc,
            Field::FilmThickness => self.model.film_of_state(c).h,
            Field::ElasticDeformation => st.delta_e[c],
            Field::ThermalExpansion => st.delta_tb[c] + st.delta_tj[c / self.model.grid().n_theta],
        }
    }

    fn temperature_and_total_pressure(&self, c: usize) -> (f64, f64) {
        let f = self.model.film_of_state(c);
        let t = match &self.thermal {
            Some((ts, bi, mu_u)) => bi.temperature(ts, c, f.h_flow, mu_u * f.pc),
            None => self.t_isothermal,
        };
        (t, self.model.state().p[c] + f.pc)
    }
}

/// The profiles of a model's state (no allocation), so they follow a restored state at once.
/// The bore-surface temperature is recovered from the thermal state, the flow thickness and the
/// contact heat at the speed of the last solve; with `model.thermal` off it is the supply
/// temperature (as `max_temperature`).
pub fn from_model(model: &Model, out: &mut Profiles) {
    compute(model.grid(), &model_fields(model), out);
}

fn model_fields(model: &Model) -> ModelFields<'_> {
    let p = model.params();
    let st = model.state();
    let thermal = p.thermal_on.then(|| {
        let mu_u = p.contact_mu * st.forces.omega * p.journal_radius();
        (&st.thermal, BoreInterface::new(p, model.grid()), mu_u)
    });
    ModelFields {
        model,
        thermal,
        t_isothermal: p.oil_supply_temperature,
    }
}

/// Resamples the fields of `src` on `grid` into `out`.
pub fn compute(grid: &Grid, src: &impl CellFields, out: &mut Profiles) {
    let (nt, nz) = (grid.n_theta, grid.n_z);
    // Columns of the largest bore temperature and total pressure (first maximum).
    let (mut best_t, mut best_p) = ((f64::NEG_INFINITY, 0), (f64::NEG_INFINITY, 0));
    for c in 0..grid.len() {
        let (t, p) = src.temperature_and_total_pressure(c);
        if t > best_t.0 {
            best_t = (t, c % nt);
        }
        if p > best_p.0 {
            best_p = (p, c % nt);
        }
    }
    out.theta_max_temperature = grid.theta(best_t.1);
    out.theta_max_pressure = grid.theta(best_p.1);
    // Mid-plane rows and weight: z = L/2 lies at fractional row nz/2 − 1/2.
    let (k0, k1, wz) = between(0.5 * nz as f64 - 0.5, nz);
    for d in &FIELDS {
        let f = d.field;
        let row = &mut out.theta[f as usize];
        for (j, r) in row.iter_mut().enumerate() {
            let s = theta_of(j) / grid.d_theta - 0.5;
            let i0 = s.floor();
            let w = snap(s - i0);
            let i0 = (i0 as isize).rem_euclid(nt as isize) as usize;
            let i1 = (i0 + 1) % nt;
            let at = |i: usize, k: usize| src.value(f, grid.idx(i, k));
            let lo = (1.0 - w) * at(i0, k0) + w * at(i1, k0);
            let hi = (1.0 - w) * at(i0, k1) + w * at(i1, k1);
            *r = (1.0 - wz) * lo + wz * hi;
        }
        let col = if d.axial_at_max_temperature {
            best_t.1
        } else {
            best_p.1
        };
        let at = |k: usize| src.value(f, grid.idx(col, k));
        for (k, r) in out.z[f as usize].iter_mut().enumerate() {
            let s = z_fraction_of(k) * nz as f64 - 0.5; // fractional row of z_k
            *r = if s < 0.0 {
                match d.end_value {
                    // linear from the end value at z = 0 (s = −½) to the first centre (s = 0)
                    Some(e) => e + (s + 0.5) / 0.5 * (at(0) - e),
                    None => at(0),
                }
            } else if s > (nz - 1) as f64 {
                let t = s - (nz - 1) as f64;
                match d.end_value {
                    Some(e) => at(nz - 1) + t / 0.5 * (e - at(nz - 1)),
                    None => at(nz - 1),
                }
            } else {
                let (a, b, w) = between(s, nz);
                (1.0 - w) * at(a) + w * at(b)
            };
        }
    }
}

/// A point within this fraction of a cell of a centre takes the centre's value (so that the
/// rounding of θ_j/Δθ does not mix in a neighbour where a point meets a centre).
const SNAP: f64 = 1e-9;

/// Snaps an interpolation weight to 0 or 1 within [`SNAP`].
fn snap(w: f64) -> f64 {
    if w < SNAP {
        0.0
    } else if w > 1.0 - SNAP {
        1.0
    } else {
        w
    }
}

/// Rows a = ⌊s⌋, b = a + 1 (clamped to n − 1) and weight s − a, for 0 ≤ s ≤ n − 1 (as every
/// caller's s is).
fn between(s: f64, n: usize) -> (usize, usize, f64) {
    let a = s.floor().max(0.0) as usize;
    let b = (a + 1).min(n - 1);
    (a, b, if b == a { 0.0 } else { snap(s - a as f64) })
}

/// Header of a profile CSV: `time`, then every profile variable by name.
pub fn csv_header() -> Vec<String> {
    let mut h = vec!["time".to_string()];
    h.extend(variables().iter().map(|v| v.name.clone()));
    h
}

/// One profile CSV record: the time, then every profile variable (in [`variables`] order).
pub fn csv_record(time: f64, p: &Profiles) -> Vec<String> {
    let mut r = vec![format!("{time:.17e}")];
    r.extend(
        variables()
            .iter()
            .map(|v| format!("{:.17e}", p.get(v.slot))),
    );
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fields given as functions of (θ, z) sampled at the cell centres.
    struct Analytic<'a> {
        grid: &'a Grid,
        f: fn(Field, f64, f64) -> f64,
    }
    impl CellFields for Analytic<'_> {
        fn value(&self, field: Field, c: usize) -> f64 {
            let (i, k) = (c % self.grid.n_theta, c / self.grid.n_theta);
            (self.f)(field, self.grid.theta(i), self.grid.z(k))
        }
    }

    fn grid(nt: usize, nz: usize) -> Grid {
        Grid::new(nt, nz, 12e-3, 8e-3)
    }

    /// Where a profile point coincides with cell centres the profile is the cell value; between
    /// two centres it is their mean (36 × 8: θ_j for odd j is a centre, even j halfway; z = L/2
    /// halfway between rows 3 and 4).
    #[test]
    fn profiles_are_the_cell_values_where_the_points_meet_the_centres() {
        let g = grid(36, 8);
        let src = Analytic {
            grid: &g,
            f: |f, th, z| (f as usize as f64 + 1.0) * (1.0 + th.sin() * 3.0 + 100.0 * z),
        };
        let mut out = Profiles::default();
        compute(&g, &src, &mut out);
        for d in &FIELDS {
            for j in 0..N_THETA {
                let mid = |i: usize| {
                    0.5 * (src.value(d.field, g.idx(i, 3)) + src.value(d.field, g.idx(i, 4)))
                };
                let want = if j % 2 == 1 {
                    mid((j - 1) / 2)
                } else {
                    let i1 = j / 2;
                    let i0 = (i1 + 35) % 36;
                    0.5 * (mid(i0) + mid(i1))
                };
                let got = out.theta[d.field as usize][j];
                // Centre points exactly; midpoints to the rounding of their weight (~1e-16) times
                // the field's scale (|1 + 3 sin θ + 100 z| ≤ 5 here).
                let scale = (d.field as usize as f64 + 1.0) * 5.0;
                let tol = if j % 2 == 1 { 0.0 } else { 1e-14 * scale };
                assert!(
                    (got - want).abs() <= tol,
                    "{} j={j}: {got} vs {want}",
                    d.name
                );
            }
        }
    }

    /// A column criterion's ties go to the first column (θ smallest): a uniform temperature
    /// (the isothermal model's) gives column 0, two equal pressure peaks the first of them.
    #[test]
    fn a_tie_of_the_column_criteria_takes_the_first_column() {
        let g = grid(16, 4);
        let src = Analytic {
            grid: &g,
            f: |field, th, _| {
                let col = (th / (std::f64::consts::TAU / 16.0)).floor() as usize;
                match field {
                    Field::Temperature => 320.0,
                    Field::FluidPressure if col == 3 || col == 9 => 1e6,
                    _ => 0.0,
                }
            },
        };
        let mut out = Profiles::default();
        compute(&g, &src, &mut out);
        assert_eq!(out.theta_max_temperature, g.theta(0));
        assert_eq!(out.theta_max_pressure, g.theta(3));
    }

    /// A field linear in z is reproduced exactly between the outermost centres; the fluid
    /// pressure goes to 0 at the ends, the other fields are held at the end cells.
    #[test]
    fn axial_profiles_interpolate_and_treat_the_ends_as_stated() {
        let g = grid(16, 4); // centres at z/L = 1/8, 3/8, 5/8, 7/8
                             // Largest values in column 5 (θ of its centre), linear in z.
        let src = Analytic {
            grid: &g,
            f: |_, th, z| {
                1.0 + z / 8e-3
                    + if (th - (5.5 * std::f64::consts::TAU / 16.0)).abs() < 1e-9 {
                        10.0
                    } else {
                        0.0
                    }
            },
        };
        let mut out = Profiles::default();
        compute(&g, &src, &mut out);
        assert!((out.theta_max_pressure - g.theta(5)).abs() < 1e-15);
        assert!((out.theta_max_temperature - g.theta(5)).abs() < 1e-15);
        for d in &FIELDS {
            let z = &out.z[d.field as usize];
            for k in 0..N_Z {
                let zl = z_fraction_of(k);
                let want = if (0.125..=0.875).contains(&zl) {
                    11.0 + zl
                } else if d.end_value.is_some() {
                    // from 0 at the end to the end-cell value over the last half cell
                    let (edge, val) = if zl < 0.5 {
                        (0.0, 11.125)
                    } else {
                        (1.0, 11.875)
                    };
                    val * (zl - edge).abs() / 0.125
                } else if zl < 0.5 {
                    11.125
                } else {
                    11.875
                };
                assert!(
                    (z[k] - want).abs() < 1e-12,
                    "{} k={k}: {} vs {want}",
                    d.name,
                    z[k]
                );
            }
        }
    }

    #[test]
    fn variable_names_are_unique_and_sized() {
        let v = variables();
        assert_eq!(v.len(), N_FIELDS * (N_THETA + N_Z) + 2);
        let mut names: Vec<&str> = v.iter().map(|x| x.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), v.len());
        assert!(names.contains(&"profile.theta.temperature[12]"));
        assert!(names.contains(&"profile.z.fluid_pressure[16]"));
    }

    /// A source's two column criteria (bore temperature, total pressure p + p_c) are its
    /// single fields' values: the model's own evaluation of both at once (one film evaluation
    /// per cell) exactly, on a rubbing, warmed state with asperity contact and its heat in
    /// some cells; and the default method's sum for a source without one.
    #[test]
    fn the_column_criteria_are_the_fields_values() {
        let m = crate::model::test_support::spun_up(crate::params::Params::default(), 3);
        let src = model_fields(&m);
        let mut rubbing = 0;
        for c in 0..m.grid().len() {
            let pc = src.value(Field::ContactPressure, c);
            let expect = (
                src.value(Field::Temperature, c),
                src.value(Field::FluidPressure, c) + pc,
            );
            assert_eq!(src.temperature_and_total_pressure(c), expect, "cell {c}");
            rubbing += usize::from(pc > 0.0);
        }
        assert!(rubbing > 0 && src.thermal.is_some());
        struct Fixed;
        impl CellFields for Fixed {
            fn value(&self, field: Field, _: usize) -> f64 {
                match field {
                    Field::Temperature => 350.0,
                    Field::FluidPressure => 2e6,
                    Field::ContactPressure => 3e6,
                    _ => 0.0,
                }
            }
        }
        assert_eq!(Fixed.temperature_and_total_pressure(0), (350.0, 5e6));
    }

    /// A profile CSV: the header is `time` and the variables' names in order, a record the
    /// time and each variable's value, written so that they read back exactly.
    #[test]
    fn a_csv_record_reads_back_under_its_header() {
        let mut pr = Profiles::default();
        for (f, row) in pr.theta.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (f as f64 + 1.0) / 3.0 + j as f64 * 1e-7;
            }
        }
        pr.z[5][16] = -2.5e-7;
        pr.theta_max_pressure = std::f64::consts::PI / 7.0;
        let (h, r) = (csv_header(), csv_record(0.1, &pr));
        let v = variables();
        assert_eq!((h.len(), r.len()), (v.len() + 1, v.len() + 1));
        assert_eq!((h[0].as_str(), r[0].parse::<f64>().unwrap()), ("time", 0.1));
        for (i, var) in v.iter().enumerate() {
            assert_eq!(h[i + 1], var.name);
            assert_eq!(
                r[i + 1].parse::<f64>().unwrap(),
                pr.get(var.slot),
                "{}",
                var.name
            );
        }
    }

    /// Each variable reads its own slot    /// Each variable reads its own slot (the FMU's profile outputs go through `get`): a
    /// profile with a distinct value in every slot gives each variable the value its name
    /// says, the field and index parsed back from the name.
    #[test]
    fn each_variable_reads_the_slot_its_name_names() {
        let mut pr = Profiles::default();
        for f in 0..N_FIELDS {
            for j in 0..N_THETA {
                pr.theta[f][j] = (1000 * f + j) as f64;
            }
            for k in 0..N_Z {
                pr.z[f][k] = (1000 * f + 500 + k) as f64;
            }
        }
        pr.theta_max_temperature = 0.25;
        pr.theta_max_pressure = 0.75;
        for v in variables() {
            let expect = match v.name.as_str() {
                "profile.z.theta_max_temperature" => 0.25,
                "profile.z.theta_max_pressure" => 0.75,
                name => {
                    let (head, index) = name.trim_end_matches(']').split_once('[').unwrap();
                    let index: usize = index.parse().unwrap();
                    let (axial, field) = if let Some(f) = head.strip_prefix("profile.z.") {
                        (true, f)
                    } else {
                        (false, head.strip_prefix("profile.theta.").unwrap())
                    };
                    let f = FIELDS.iter().position(|d| d.name == field).unwrap();
                    (1000 * f + if axial { 500 } else { 0 } + index) as f64
                }
            };
            assert_eq!(pr.get(v.slot), expect, "{}", v.name);
        }
    }
}
