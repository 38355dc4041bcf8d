//! Model parameters (docs/model.md §12) and the one table that names them.
//!
//! Every parameter has one name, used alike by the CLI (`--set NAME=VALUE`) and by the FMU
//! (the FMI variable of the same name). The table [`PARAMS`] carries name, unit, display unit,
//! description, kind, validity range and accessors; the FMI variable table and the CLI are driven
//! from it, so they cannot drift apart.
//!
//! All values are SI (m, Pa, K, kg, s, W, J). Defaults are the paper's Table 5 case
//! (Xiang et al. 2020) unless marked *assumed* in the description.
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};
use std::fmt;

/// Smallest combined RMS roughness σ of rough surfaces [m]: below it the surfaces are smooth
/// for this model (set `model.roughness` false instead).
pub const MIN_SIGMA: f64 = 1e-9;

/// Largest memory the shell's influence coefficients may take [bytes] (1 GiB).
pub const MAX_KERNEL_BYTES: f64 = 1073741824.0;
/// Largest number of bore cells n_θ·n_z (the Reynolds system; memory and time grow beyond it).
pub const MAX_CELLS: usize = 1 << 18;
/// Largest number of unknowns of the thermal system.
pub const MAX_THERMAL_UNKNOWNS: usize = 1 << 22;

/// Standard gravity used for the paper's equivalent journal mass W0/g.
pub const G_STANDARD: f64 = 9.80665;

/// Which integrator advances the journal's equations of motion (docs/model.md §10).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// Classical explicit RK4 (paper eq. 24–26) at the fixed internal step.
    Rk4 = 0,
    /// Linearly implicit (Rosenbrock) Euler with the exact squeeze-film damping matrix and a
    /// lagged stiffness at the fixed internal step: stable at steps far above RK4's limit near
    /// contact.
    LinearlyImplicit = 1,
    /// Error-controlled ROS2 (two-stage, second-order, L-stable Rosenbrock W-method with an
    /// embedded first-order solution): the internal step follows `solver.rtol`/`solver.atol`.
    Ros2 = 2,
    /// Error-controlled ROS34PW2 (four-stage, third-order, L-stable Rosenbrock W-method with
    /// an embedded second-order solution), the default: as ROS2, with two more film solves a
    /// step and far fewer steps for a given accuracy (docs/model.md §10).
    Ros34pw2 = 3,
}

impl Integrator {
    /// The error-controlled W-method, None for the fixed-step integrators.
    pub fn adaptive(self) -> Option<crate::dynamics::Method> {
        match self {
            Integrator::Ros2 => Some(crate::dynamics::Method::Ros2),
            Integrator::Ros34pw2 => Some(crate::dynamics::Method::Ros34pw2),
            Integrator::Rk4 | Integrator::LinearlyImplicit => None,
        }
    }
}

/// All parameters of the bearing model, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    // --- geometry
    /// Bore radius R_B [m].
    pub bearing_radius: f64,
    /// Bearing width L [m].
    pub bearing_width: f64,
    /// Radial clearance C [m] (cold).
    pub clearance: f64,
    /// Shell thickness t_shell [m].
    pub shell_thickness: f64,
    // --- bearing (shell) material
    pub bearing_e: f64,
    pub bearing_nu: f64,
    pub bearing_density: f64,
    pub bearing_cp: f64,
    pub bearing_k: f64,
    pub bearing_alpha: f64,
    /// Hardness H_B [Pa]: cap of the asperity contact pressure.
    pub bearing_hardness: f64,
    /// RMS roughness of the bore σ_B [m].
    pub bearing_roughness: f64,
    // --- journal
    pub journal_e: f64,
    pub journal_nu: f64,
    pub journal_density: f64,
    pub journal_cp: f64,
    pub journal_k: f64,
    pub journal_alpha: f64,
    /// Axial length of the journal in the thermal model [m].
    pub journal_length: f64,
    /// Journal (equivalent) mass m [kg].
    pub journal_mass: f64,
    /// RMS roughness of the journal σ_J [m].
    pub journal_roughness: f64,
    // --- oil
    /// η_0 at the reference temperature [Pa s].
    pub oil_viscosity: f64,
    /// Viscosity–temperature coefficient β [1/K] (eq. 23).
    pub oil_beta: f64,
    /// Reference temperature T_0 of η_0 [K].
    pub oil_reference_temperature: f64,
    pub oil_k: f64,
    pub oil_cp: f64,
    pub oil_density: f64,
    /// Supply temperature T_s [K].
    pub oil_supply_temperature: f64,
    /// Supply pressure [Pa gauge] over the oil-hole patch.
    pub oil_supply_pressure: f64,
    /// Angular position of the oil hole [rad], counter-clockwise from +x.
    pub oil_hole_angle: f64,
    /// Oil hole diameter [m].
    pub oil_hole_diameter: f64,
    // --- roughness / contact
    /// Peklenik number γ (roughness orientation).
    pub roughness_gamma: f64,
    /// Asperity friction coefficient μ_c.
    pub contact_mu: f64,
    /// Greenwood–Tripp η_a β_a σ [-].
    pub contact_eta_beta_sigma: f64,
    /// Greenwood–Tripp σ/β_a [-].
    pub contact_sigma_over_beta: f64,
    // --- ambient
    pub ambient_temperature: f64,
    /// Convective heat transfer coefficient h_h [W/(m² K)] of the outer faces.
    pub heat_transfer_coefficient: f64,
    // --- load
    /// Direction of the external load [rad] (default −π/2: straight down).
    pub load_angle: f64,
    // --- grid
    pub n_theta: usize,
    pub n_z: usize,
    /// Layers across the shell thickness (thermal and elastic FE models).
    pub n_r_shell: usize,
    /// Layers across the oil film (thermal model).
    pub n_film: usize,
    /// Radial layers in the journal (thermal model).
    pub n_r_journal: usize,
    // --- solver
    /// Internal (mechanical) time step [s]: the fixed step of RK4 and the linearly implicit
    /// Euler, the first step of the error-controlled integrator.
    pub internal_step: f64,
    /// Thermal time step [s]: the fixed step of the heat model, the first step of the
    /// error-controlled one; the temperature field is also advanced at the end of every
    /// communication step.
    pub thermal_step: f64,
    /// Smallest internal (and thermal) step tried before a step is given up [s].
    pub min_internal_step: f64,
    /// Largest internal and thermal step of the error-controlled integrators [s].
    pub max_internal_step: f64,
    /// Relative tolerance of the journal's error-controlled integrator [-].
    pub rtol: f64,
    /// Absolute tolerance on the journal position [m].
    pub atol: f64,
    /// Absolute tolerance on the journal velocity [m/s].
    pub atol_velocity: f64,
    /// Thermal step chosen from its error estimate (true) or fixed at `thermal_step`.
    pub thermal_adaptive: bool,
    /// Absolute tolerance of the thermal step's local error estimate [K].
    pub thermal_atol: f64,
    /// Relative pressure change that ends the load–deformation iteration (paper eq. 27).
    pub elastic_tolerance: f64,
    /// Relative change of T_max that ends the thermal coupling iteration (paper eq. 28).
    pub thermal_tolerance: f64,
    /// Cap on coupling iterations per internal step.
    pub max_coupling_iterations: usize,
    /// Integrator of the journal motion.
    pub integrator: Integrator,
    // --- model switches
    pub roughness_on: bool,
    pub elastic_on: bool,
    pub thermal_on: bool,
}

impl Default for Params {
    fn default() -> Self {
        let w0 = 1000.0;
        Params {
            bearing_radius: 12e-3,
            bearing_width: 8e-3,
            clearance: 0.04e-3,
            shell_thickness: 2e-3,
            bearing_e: 73e9,
            bearing_nu: 0.37,
            bearing_density: 2710.0,
            bearing_cp: 963.0,
            bearing_k: 117.0,
            bearing_alpha: 19e-6,
            bearing_hardness: 1.05e9,
            bearing_roughness: 0.512e-6,
            journal_e: 210e9,
            journal_nu: 0.3,
            journal_density: 8700.0,
            journal_cp: 515.0,
            journal_k: 51.9,
            journal_alpha: 11.9e-6,
            journal_length: 8e-3,
            journal_mass: w0 / G_STANDARD,
            journal_roughness: 0.2e-6,
            oil_viscosity: 0.0599,
            oil_beta: -0.0298,
            oil_reference_temperature: 313.15,
            oil_k: 0.13,
            oil_cp: 2000.0,
            oil_density: 870.0,
            oil_supply_temperature: 313.15,
            oil_supply_pressure: 0.0,
            oil_hole_angle: std::f64::consts::FRAC_PI_2,
            oil_hole_diameter: 2e-3,
            roughness_gamma: 1.0,
            contact_mu: 0.1,
            contact_eta_beta_sigma: 0.04,
            contact_sigma_over_beta: 1e-3,
            ambient_temperature: 313.15,
            heat_transfer_coefficient: 80.0,
            load_angle: -std::f64::consts::FRAC_PI_2,
            n_theta: 144,
            n_z: 24,
            n_r_shell: 4,
            n_film: 5,
            n_r_journal: 6,
            internal_step: 5e-5,
            thermal_step: 1e-4,
            min_internal_step: 1e-8,
            max_internal_step: 1e9,
            rtol: 1e-5,
            atol: 1e-9,
            atol_velocity: 1e-7,
            thermal_adaptive: true,
            thermal_atol: 2e-3,
            elastic_tolerance: 1e-6,
            thermal_tolerance: 1e-6,
            max_coupling_iterations: 200,
            integrator: Integrator::Ros34pw2,
            roughness_on: true,
            elastic_on: true,
            thermal_on: true,
        }
    }
}

/// The kind of an FMI variable / CLI value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

/// One row of the parameter table.
pub struct ParamDef {
    /// FMI variable name and CLI `--set` name.
    pub name: &'static str,
    pub description: &'static str,
    /// SI unit ("" for dimensionless).
    pub unit: &'static str,
    /// Display unit for modelDescription.xml, if any (e.g. "degC", "um", "MPa").
    pub display_unit: Option<&'static str>,
    pub kind: Kind,
    /// Smallest admissible value (inclusive: FMI's `min` is, so an exclusive bound could not
    /// be declared in modelDescription.xml).
    pub min: f64,
    /// Largest admissible value (inclusive).
    pub max: f64,
    pub get: fn(&Params) -> f64,
    pub set: fn(&mut Params, f64),
}

macro_rules! real {
    ($name:expr, $field:ident, $unit:expr, $disp:expr, $min:expr, $max:expr, $desc:expr) => {
        ParamDef {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $disp,
            kind: Kind::Real,
            min: $min,
            max: $max,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}
macro_rules! int {
    ($name:expr, $field:ident, $min:expr, $max:expr, $desc:expr) => {
        ParamDef {
            name: $name,
            description: $desc,
            unit: "",
            display_unit: None,
            kind: Kind::Integer,
            min: $min as f64,
            max: $max as f64,
            get: |p| p.$field as f64,
            set: |p, v| p.$field = v as usize,
        }
    };
}
macro_rules! boolean {
    ($name:expr, $field:ident, $desc:expr) => {
        ParamDef {
            name: $name,
            description: $desc,
            unit: "",
            display_unit: None,
            kind: Kind::Boolean,
            min: 0.0,
            max: 1.0,
            get: |p| if p.$field { 1.0 } else { 0.0 },
            set: |p, v| p.$field = v != 0.0,
        }
    };
}

/// The parameter table: every tunable of the model (docs/model.md §12 and §13).
pub static PARAMS: &[ParamDef] = &[
    real!("bearing.radius", bearing_radius, "m", Some("mm"), 1e-4, 10.0, "Bore radius R_B"),
    real!("bearing.width", bearing_width, "m", Some("mm"), 1e-4, 10.0, "Bearing width L"),
    real!("bearing.clearance", clearance, "m", Some("um"), 1e-6, 0.1, "Radial clearance C (cold)"),
    real!("bearing.shell_thickness", shell_thickness, "m", Some("mm"), 1e-4, 1.0, "Shell thickness (outer surface held by the housing)"),
    real!("bearing.E", bearing_e, "Pa", Some("GPa"), 1e8, 1e13, "Young's modulus of the shell"),
    real!("bearing.nu", bearing_nu, "", None, 0.0, 0.499, "Poisson's ratio of the shell"),
    real!("bearing.density", bearing_density, "kg/m3", None, 100.0, 1e5, "Density of the shell"),
    real!("bearing.cp", bearing_cp, "J/(kg.K)", None, 10.0, 1e5, "Specific heat of the shell"),
    real!("bearing.k", bearing_k, "W/(m.K)", None, 1e-2, 1e4, "Thermal conductivity of the shell"),
    real!("bearing.alpha", bearing_alpha, "1/K", None, 0.0, 1e-3, "Thermal expansion coefficient of the shell"),
    real!("bearing.hardness", bearing_hardness, "Pa", Some("MPa"), 1e6, 1e12, "Hardness of the shell: cap of the asperity contact pressure"),
    real!("bearing.roughness", bearing_roughness, "m", Some("um"), 0.0, 1e-4, "RMS roughness of the bore sigma_B (assumed split of the combined 0.55 um)"),
    real!("journal.E", journal_e, "Pa", Some("GPa"), 1e8, 1e13, "Young's modulus of the journal"),
    real!("journal.nu", journal_nu, "", None, 0.0, 0.499, "Poisson's ratio of the journal"),
    real!("journal.density", journal_density, "kg/m3", None, 100.0, 1e5, "Density of the journal"),
    real!("journal.cp", journal_cp, "J/(kg.K)", None, 10.0, 1e5, "Specific heat of the journal"),
    real!("journal.k", journal_k, "W/(m.K)", None, 1e-2, 1e4, "Thermal conductivity of the journal"),
    real!("journal.alpha", journal_alpha, "1/K", None, 0.0, 1e-3, "Thermal expansion coefficient of the journal"),
    real!("journal.length", journal_length, "m", Some("mm"), 1e-4, 10.0, "Axial length of the journal in the thermal model (assumed equal to the bearing width)"),
    real!("journal.mass", journal_mass, "kg", None, 1e-3, 1e7, "Journal (equivalent) mass; default W0/g for the 1 kN case"),
    real!("journal.roughness", journal_roughness, "m", Some("um"), 0.0, 1e-4, "RMS roughness of the journal sigma_J (assumed split of the combined 0.55 um)"),
    real!("oil.viscosity", oil_viscosity, "Pa.s", None, 1e-4, 1e3, "Oil dynamic viscosity eta_0 at oil.reference_temperature"),
    real!("oil.beta", oil_beta, "1/K", None, -1.0, 0.0, "Viscosity-temperature coefficient beta of eta = eta_0 exp(beta (T - T_0))"),
    real!("oil.reference_temperature", oil_reference_temperature, "K", Some("degC"), 100.0, 1000.0, "Reference temperature T_0 of eta_0"),
    real!("oil.k", oil_k, "W/(m.K)", None, 1e-3, 100.0, "Thermal conductivity of the oil"),
    real!("oil.cp", oil_cp, "J/(kg.K)", None, 10.0, 1e5, "Specific heat of the oil"),
    real!("oil.density", oil_density, "kg/m3", None, 100.0, 1e5, "Oil density (assumed, paper Table 3)"),
    real!("oil.supply_temperature", oil_supply_temperature, "K", Some("degC"), 100.0, 1000.0, "Oil supply temperature T_s"),
    real!("oil.supply_pressure", oil_supply_pressure, "Pa", Some("MPa"), 0.0, 1e9, "Supply pressure (gauge) over the oil-hole patch (assumed 0)"),
    real!("oil.hole_angle", oil_hole_angle, "rad", Some("deg"), -10.0, 10.0, "Angular position of the oil hole, counter-clockwise from +x (assumed top)"),
    real!("oil.hole_diameter", oil_hole_diameter, "m", Some("mm"), 0.0, 1.0, "Oil hole diameter (assumed 2 mm)"),
    real!("roughness.gamma", roughness_gamma, "", None, crate::roughness::GAMMA_MIN - 1e-12, crate::roughness::GAMMA_MAX, "Peklenik number gamma of both surfaces (1: isotropic; 1/9..9, the range of the Patir-Cheng tables)"),
    real!("contact.mu", contact_mu, "", None, 0.0, 10.0, "Asperity friction coefficient mu_c"),
    real!("contact.eta_beta_sigma", contact_eta_beta_sigma, "", None, 1e-3, 10.0, "Greenwood-Tripp roughness parameter eta_a*beta_a*sigma"),
    real!("contact.sigma_over_beta", contact_sigma_over_beta, "", None, 1e-5, 1.0, "Greenwood-Tripp asperity slope parameter sigma/beta_a"),
    real!("ambient.temperature", ambient_temperature, "K", Some("degC"), 100.0, 1000.0, "Ambient temperature T_inf (also the initial temperature)"),
    real!("ambient.heat_transfer_coefficient", heat_transfer_coefficient, "W/(m2.K)", None, 0.0, 1e6, "Convective heat transfer coefficient of the outer faces"),
    real!("load_angle", load_angle, "rad", Some("deg"), -10.0, 10.0, "Direction of the external load, counter-clockwise from +x (-pi/2: down)"),
    int!("grid.n_theta", n_theta, 8, 2048, "Cells around the circumference"),
    int!("grid.n_z", n_z, 2, 512, "Cells across the width"),
    int!("grid.n_r_shell", n_r_shell, 1, 64, "Layers across the shell (thermal and elastic models)"),
    int!("grid.n_film", n_film, 1, 64, "Layers across the oil film (thermal model)"),
    int!("grid.n_r_journal", n_r_journal, 1, 64, "Radial layers in the journal (thermal model)"),
    real!("solver.internal_step", internal_step, "s", None, 1e-7, 1.0, "Internal (mechanical) time step: fixed for solver.integrator 0 and 1, the first step for 2 and 3"),
    real!("solver.thermal_step", thermal_step, "s", None, 1e-6, 1.0, "Thermal time step: fixed when solver.thermal_adaptive is false, else the first step (the temperature field is also advanced at the end of every communication step)"),
    real!("solver.min_internal_step", min_internal_step, "s", None, 1e-12, 1.0, "Smallest internal or thermal step tried before a communication step is discarded"),
    real!("solver.max_internal_step", max_internal_step, "s", None, 1e-9, 1e12, "Largest internal and thermal step of the error-controlled integrators (steps grow at most 4x per accepted step)"),
    real!("solver.rtol", rtol, "", None, 1e-12, 1.0, "Relative tolerance of the journal's error-controlled integrator (solver.integrator = 2 or 3)"),
    real!("solver.atol", atol, "m", Some("um"), 1e-15, 1e-3, "Absolute tolerance on the journal position (solver.integrator = 2 or 3)"),
    real!("solver.atol_velocity", atol_velocity, "m/s", None, 1e-15, 1.0, "Absolute tolerance on the journal velocity (solver.integrator = 2 or 3)"),
    boolean!("solver.thermal_adaptive", thermal_adaptive, "Thermal step chosen from its local error estimate (true) or fixed at solver.thermal_step (false)"),
    real!("solver.thermal_atol", thermal_atol, "K", None, 1e-9, 100.0, "Tolerance on the local error estimate of a thermal step (largest over the temperature field)"),
    real!("solver.elastic_tolerance", elastic_tolerance, "", None, 1e-14, 0.1, "Relative pressure change ending the load-deformation iteration (paper eq. 27)"),
    real!("solver.thermal_tolerance", thermal_tolerance, "", None, 1e-14, 0.1, "Relative change of T_max ending the thermal coupling iteration (paper eq. 28)"),
    int!("solver.max_coupling_iterations", max_coupling_iterations, 2, 100000, "Cap on coupling iterations per internal step"),
    ParamDef {
        name: "solver.integrator",
        description: "Journal integrator: 0 = classical RK4 (fixed step), 1 = linearly implicit Euler (fixed step, stiff squeeze film), 2 = error-controlled ROS2 Rosenbrock W-method (2nd order), 3 = error-controlled ROS34PW2 Rosenbrock W-method (3rd order)",
        unit: "",
        display_unit: None,
        kind: Kind::Integer,
        min: 0.0,
        max: 3.0,
        get: |p| p.integrator as i32 as f64,
        set: |p, v| {
            p.integrator = match v as i32 {
                0 => Integrator::Rk4,
                1 => Integrator::LinearlyImplicit,
                2 => Integrator::Ros2,
                _ => Integrator::Ros34pw2,
            }
        },
    },
    boolean!("model.roughness", roughness_on, "Rough surfaces (flow factors, asperity contact); false: smooth surfaces"),
    boolean!("model.elastic", elastic_on, "Elastic deformation of the shell (influence coefficients)"),
    boolean!("model.thermal", thermal_on, "Transient 3D heat transfer, thermal deformation and viscosity-temperature coupling"),
];

/// A parameter value refused, with the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError(pub String);

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ParamError {}

/// Looks a parameter up by name.
pub fn find(name: &str) -> Option<&'static ParamDef> {
    PARAMS.iter().find(|d| d.name == name)
}

/// A bound as the messages print it (plain in [1e-4, 1e7), else in exponent form).
fn bound(v: f64) -> String {
    if v == 0.0 || (1e-4..1e7).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

impl ParamDef {
    /// The admissible values as the refusal messages state them: `[min, max]` (with the unit)
    /// or, for booleans, the two values.
    pub fn range_text(&self) -> String {
        match self.kind {
            Kind::Boolean => "1 (true, fmi2True) or 0 (false, fmi2False)".to_string(),
            _ => {
                let unit = if self.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", self.unit)
                };
                format!("[{}, {}]{unit}", bound(self.min), bound(self.max))
            }
        }
    }

    /// Checks one value against this row's kind and range; the message names the parameter and
    /// its admissible range.
    pub fn check(&self, v: f64) -> Result<(), ParamError> {
        let refuse = |why: String| {
            Err(ParamError(format!(
                "{}: {why}; admissible: {}",
                self.name,
                self.range_text()
            )))
        };
        if !v.is_finite() {
            return refuse(format!("value {v} is not finite"));
        }
        match self.kind {
            Kind::Integer if v.fract() != 0.0 => {
                return refuse(format!("{v} is not a whole number"))
            }
            Kind::Boolean if v != 0.0 && v != 1.0 => {
                return refuse(format!("{v} is not a boolean"))
            }
            _ => {}
        }
        if v < self.min || v > self.max {
            return refuse(format!("{v} is outside the admissible range"));
        }
        Ok(())
    }
}

impl Params {
    /// Sets one parameter by name after checking kind and range; nothing changes on error.
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), ParamError> {
        let d = find(name).ok_or_else(|| ParamError(format!("unknown parameter '{name}'")))?;
        d.check(v)?;
        (d.set)(self, v);
        Ok(())
    }

    /// Reads one parameter by name.
    pub fn get(&self, name: &str) -> Option<f64> {
        find(name).map(|d| (d.get)(self))
    }

    /// Parses `NAME=VALUE` (booleans also as true/false) and sets it.
    pub fn set_from_str(&mut self, assignment: &str) -> Result<(), ParamError> {
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| ParamError(format!("'{assignment}' is not NAME=VALUE")))?;
        let (name, value) = (name.trim(), value.trim());
        let d = find(name).ok_or_else(|| ParamError(format!("unknown parameter '{name}'")))?;
        let v = match (d.kind, value) {
            (Kind::Boolean, "true") => 1.0,
            (Kind::Boolean, "false") => 0.0,
            _ => value
                .parse::<f64>()
                .map_err(|_| ParamError(format!("{name}: '{value}' is not a number")))?,
        };
        self.set(name, v)
    }

    /// Journal radius R_J = R_B − C [m].
    pub fn journal_radius(&self) -> f64 {
        self.bearing_radius - self.clearance
    }

    /// Combined RMS roughness σ = √(σ_J² + σ_B²) [m].
    pub fn sigma(&self) -> f64 {
        (self.journal_roughness.powi(2) + self.bearing_roughness.powi(2)).sqrt()
    }

    /// Composite modulus E' = [(1−ν_J²)/E_J + (1−ν_B²)/E_B]⁻¹ [Pa]
    /// (the convention of Greenwood–Tripp as written in docs/model.md §5; the paper's E* is 2E').
    pub fn e_prime(&self) -> f64 {
        1.0 / ((1.0 - self.journal_nu.powi(2)) / self.journal_e
            + (1.0 - self.bearing_nu.powi(2)) / self.bearing_e)
    }

    /// Memory of the shell's influence coefficients [bytes] (`src/elastic.rs`): the real kernel
    /// (n_θ·n_z² values), its spectra ((n_θ/2 + 1)·n_z² complex) and, with the thermal model,
    /// the thermal transfer ((n_θ/2 + 1)·n_z²·n_r complex).
    pub fn shell_kernel_bytes(&self) -> f64 {
        let (nt, nz) = (self.n_theta as f64, self.n_z as f64);
        let modes = (nt / 2.0).floor() + 1.0;
        let thermal = if self.thermal_on {
            16.0 * modes * nz * nz * self.n_r_shell as f64
        } else {
            0.0
        };
        8.0 * nt * nz * nz + 16.0 * modes * nz * nz + thermal
    }

    /// Checks every value and the relations between them.
    pub fn validate(&self) -> Result<(), ParamError> {
        for d in PARAMS {
            d.check((d.get)(self))?;
        }
        if self.clearance >= 0.1 * self.bearing_radius {
            return Err(ParamError(format!(
                "bearing.clearance {} m is not small against bearing.radius {} m (thin-film theory \
                 needs C << R); admissible: bearing.clearance < 0.1 x bearing.radius = {} m",
                self.clearance,
                self.bearing_radius,
                0.1 * self.bearing_radius
            )));
        }
        if self.roughness_on && self.sigma() < MIN_SIGMA {
            return Err(ParamError(format!(
                "model.roughness is on but the combined roughness of bearing.roughness and \
                 journal.roughness is {} m; admissible: sqrt(sigma_B^2 + sigma_J^2) >= {MIN_SIGMA:e} m \
                 (or model.roughness = false)",
                self.sigma()
            )));
        }
        if self.journal_length < self.bearing_width * (1.0 - 1e-9) {
            return Err(ParamError(format!(
                "journal.length {} m is shorter than bearing.width {} m; admissible: journal.length >= \
                 bearing.width",
                self.journal_length, self.bearing_width
            )));
        }
        if self.min_internal_step > self.internal_step {
            return Err(ParamError(format!(
                "solver.min_internal_step {} s exceeds solver.internal_step {} s; admissible: \
                 solver.min_internal_step <= solver.internal_step",
                self.min_internal_step, self.internal_step
            )));
        }
        if self.min_internal_step > self.thermal_step {
            return Err(ParamError(format!(
                "solver.min_internal_step {} s exceeds solver.thermal_step {} s",
                self.min_internal_step, self.thermal_step
            )));
        }
        if self.max_internal_step < self.internal_step.max(self.thermal_step) {
            return Err(ParamError(format!(
                "solver.max_internal_step {} s is below solver.internal_step or solver.thermal_step",
                self.max_internal_step
            )));
        }
        if self.oil_hole_diameter >= self.bearing_width {
            return Err(ParamError(format!(
                "oil.hole_diameter {} m is not smaller than bearing.width {} m; admissible: \
                 oil.hole_diameter < bearing.width",
                self.oil_hole_diameter, self.bearing_width
            )));
        }
        // Memory the grid needs, refused before anything is allocated: a master that sets a
        // huge grid gets an error, not a host process that runs out of memory.
        if self.elastic_on || self.thermal_on {
            let bytes = self.shell_kernel_bytes();
            if bytes > MAX_KERNEL_BYTES {
                return Err(ParamError(format!(
                    "grid.n_theta = {}, grid.n_z = {}, grid.n_r_shell = {}: the shell's influence \
                     coefficients would take {:.2} GB; admissible: at most {:.2} GB (a coarser grid, \
                     or model.elastic and model.thermal off)",
                    self.n_theta,
                    self.n_z,
                    self.n_r_shell,
                    bytes / 1e9,
                    MAX_KERNEL_BYTES / 1e9
                )));
            }
        }
        if self.thermal_on {
            let n = self.n_theta * self.n_z;
            let unknowns = (self.n_r_shell + self.n_film) * n + self.n_r_journal * (self.n_z + 2);
            if unknowns > MAX_THERMAL_UNKNOWNS {
                return Err(ParamError(format!(
                    "grid.n_theta = {}, grid.n_z = {}, grid.n_r_shell = {}, grid.n_film = {}: the \
                     thermal model would have {unknowns} unknowns; admissible: at most \
                     {MAX_THERMAL_UNKNOWNS}",
                    self.n_theta, self.n_z, self.n_r_shell, self.n_film
                )));
            }
        }
        let cells = self.n_theta * self.n_z;
        if cells > MAX_CELLS {
            return Err(ParamError(format!(
                "grid.n_theta x grid.n_z = {cells} cells is too large; admissible: at most {}",
                MAX_CELLS
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An admissible value different from `v` for row `d`.
    fn other_value(d: &ParamDef, v: f64) -> f64 {
        let w = match d.kind {
            Kind::Boolean => 1.0 - v,
            Kind::Integer => {
                if v + 1.0 <= d.max {
                    v + 1.0
                } else {
                    v - 1.0
                }
            }
            Kind::Real => {
                if v != 0.0 && 1.25 * v <= d.max && 1.25 * v > d.min {
                    1.25 * v
                } else if v != 0.0 && 0.8 * v > d.min {
                    0.8 * v
                } else {
                    0.5 * (d.min + d.max.min(d.min.abs() + 1.0))
                }
            }
        };
        assert_ne!(w, v, "{}", d.name);
        w
    }

    /// Each row's setter writes its own field and its getter reads it: a different admissible
    /// value set by name is read back, changes the parameter set, and setting the old value
    /// again restores it exactly (so no other field was touched).
    #[test]
    fn defaults_are_valid_and_every_row_round_trips() {
        let p = Params::default();
        p.validate().unwrap();
        for d in PARAMS {
            let mut q = p.clone();
            let v = (d.get)(&p);
            let w = other_value(d, v);
            q.set(d.name, w).unwrap();
            assert_eq!(q.get(d.name), Some(w), "{}", d.name);
            assert_ne!(q, p, "{}: the setter changed nothing", d.name);
            q.set(d.name, v).unwrap();
            assert_eq!(q, p, "{}", d.name);
        }
    }

    #[test]
    fn bad_values_are_refused_and_leave_params_unchanged() {
        let mut p = Params::default();
        let before = p.clone();
        assert!(p.set("bearing.clearance", -1e-5).is_err());
        assert!(p.set("bearing.width", 0.0).is_err());
        assert!(p.set("oil.viscosity", f64::NAN).is_err());
        assert!(p.set("grid.n_theta", 10.5).is_err());
        assert!(p.set("no.such", 1.0).is_err());
        assert!(p.set_from_str("model.thermal=maybe").is_err());
        assert_eq!(p, before);
        p.set_from_str("model.thermal=false").unwrap();
        assert!(!p.thermal_on);
    }

    /// The relations `validate` checks beyond each row's range, each refused with its reason.
    #[test]
    fn relations_between_parameters_are_checked() {
        let refused = |f: &dyn Fn(&mut Params), needle: &str| {
            let mut p = Params::default();
            f(&mut p);
            let e = p.validate().unwrap_err().0;
            assert!(e.contains(needle), "{e} should name {needle}");
        };
        refused(
            &|p| p.clearance = 0.1 * p.bearing_radius,
            "not small against",
        );
        refused(
            &|p| {
                p.journal_roughness = 0.0;
                p.bearing_roughness = 0.0
            },
            "combined roughness",
        );
        refused(
            &|p| p.journal_length = 0.5 * p.bearing_width,
            "shorter than",
        );
        refused(
            &|p| {
                p.n_theta = 2048;
                p.n_z = 512
            },
            "influence",
        );
        refused(
            &|p| {
                p.n_theta = 2048;
                p.n_z = 512;
                p.elastic_on = false;
                p.thermal_on = false
            },
            "cells is too large",
        );
        refused(&|p| p.min_internal_step = 2.0 * p.internal_step, "exceeds");
        refused(
            &|p| p.oil_hole_diameter = p.bearing_width,
            "not smaller than",
        );
        refused(&|p| p.oil_viscosity = f64::INFINITY, "not finite");
        refused(
            &|p| p.clearance = 0.0,
            "outside the admissible range; admissible: [1e-6",
        );
        // The edges that are admissible.
        let mut p = Params::default();
        p.roughness_on = false;
        p.journal_roughness = 0.0;
        p.bearing_roughness = 0.0;
        p.min_internal_step = p.internal_step;
        // The largest grid (n_θ at its maximum, n_θ n_z at the cell bound): admissible for the
        // film alone (the shell kernel and the thermal system of such a grid are refused by
        // their memory bounds).
        p.n_theta = 2048;
        p.n_z = 128;
        p.elastic_on = false;
        p.thermal_on = false;
        p.validate().unwrap();
    }

    /// Kinds and ranges of single values, and `NAME=VALUE` parsing.
    #[test]
    fn values_are_checked_against_kind_and_range() {
        let d = |n: &str| find(n).unwrap();
        assert!(d("grid.n_theta").check(8.0).is_ok());
        assert!(d("grid.n_theta").check(7.0).is_err());
        assert!(d("grid.n_theta").check(2048.0).is_ok());
        assert!(d("grid.n_theta").check(2049.0).is_err());
        assert!(d("model.thermal")
            .check(0.5)
            .unwrap_err()
            .0
            .contains("not a boolean"));
        assert!(d("grid.n_z")
            .check(3.5)
            .unwrap_err()
            .0
            .contains("not a whole number"));
        // Exclusive and inclusive lower bounds: clearance > 0, oil.supply_pressure ≥ 0.
        assert!(d("bearing.clearance").check(0.0).is_err());
        assert!(d("oil.supply_pressure").check(0.0).is_ok());
        assert!(d("oil.supply_pressure").check(-1e-9).is_err());
        let mut p = Params::default();
        p.set_from_str(" model.elastic = false ").unwrap();
        assert!(!p.elastic_on);
        p.set_from_str("model.elastic=true").unwrap();
        assert!(p.elastic_on);
        p.set_from_str("bearing.width=0.01").unwrap();
        assert_eq!(p.bearing_width, 0.01);
        assert!(p
            .set_from_str("bearing.width")
            .unwrap_err()
            .0
            .contains("not NAME=VALUE"));
        assert!(p
            .set_from_str("bearing.width=wide")
            .unwrap_err()
            .0
            .contains("not a number"));
        assert!(p
            .set_from_str("no.such=1")
            .unwrap_err()
            .0
            .contains("unknown parameter"));
        assert_eq!(p.get("no.such"), None);
        assert_eq!(p.get("bearing.width"), Some(0.01));
    }

    /// Derived quantities: R_J = R_B − C, σ = √(σ_J² + σ_B²), E' = [(1−ν_J²)/E_J + (1−ν_B²)/E_B]⁻¹.
    #[test]
    fn derived_quantities() {
        let p = Params::default();
        assert_eq!(p.journal_radius(), p.bearing_radius - p.clearance);
        let s = (p.journal_roughness.powi(2) + p.bearing_roughness.powi(2)).sqrt();
        assert!((p.sigma() / s - 1.0).abs() < 1e-15);
        // Steel on aluminium (Table 5): 210 GPa / 0.3 and 73 GPa / 0.37.
        let e = 1.0 / ((1.0 - 0.3f64.powi(2)) / 210e9 + (1.0 - 0.37f64.powi(2)) / 73e9);
        assert_eq!(
            (p.journal_e, p.journal_nu, p.bearing_e, p.bearing_nu),
            (210e9, 0.3, 73e9, 0.37)
        );
        assert!((p.e_prime() / e - 1.0).abs() < 1e-15);
        // The integrator setter maps 0 to 3, and only 2 and 3 (the default) are adaptive.
        let mut q = p.clone();
        assert_eq!(q.integrator, Integrator::Ros34pw2);
        for (v, i) in [
            (0.0, Integrator::Rk4),
            (1.0, Integrator::LinearlyImplicit),
            (2.0, Integrator::Ros2),
            (3.0, Integrator::Ros34pw2),
        ] {
            q.set("solver.integrator", v).unwrap();
            assert_eq!(q.integrator, i);
            assert_eq!(q.get("solver.integrator"), Some(v));
            assert_eq!(i.adaptive().is_some(), v >= 2.0);
        }
        assert!(q.set("solver.integrator", 4.0).is_err());
    }

    #[test]
    fn names_are_unique() {
        for (i, a) in PARAMS.iter().enumerate() {
            for b in &PARAMS[i + 1..] {
                assert_ne!(a.name, b.name);
            }
        }
    }

    /// Each relation between parameters at its boundary: the boundary value is admissible
    /// (or, for the strict ones, refused) and the value a step beyond it is not.
    #[test]
    fn relations_hold_at_their_boundaries() {
        let ok = |f: &dyn Fn(&mut Params)| {
            let mut p = Params::default();
            f(&mut p);
            p.validate().is_ok()
        };
        // Combined roughness ≥ MIN_SIGMA (σ_J = 0: σ = σ_B exactly).
        assert!(ok(
            &|p| (p.bearing_roughness, p.journal_roughness) = (MIN_SIGMA, 0.0)
        ));
        assert!(!ok(
            &|p| (p.bearing_roughness, p.journal_roughness) = (0.99 * MIN_SIGMA, 0.0)
        ));
        // journal.length ≥ bearing.width within 1e-9 relative.
        assert!(ok(&|p| p.journal_length = p.bearing_width * (1.0 - 1e-9)));
        assert!(!ok(&|p| p.journal_length = p.bearing_width * (1.0 - 1e-8)));
        // min_internal_step ≤ internal_step and ≤ thermal_step.
        for (internal, thermal) in [(1e-5, 1e-4), (1e-4, 1e-5)] {
            for (min, admissible) in [(1e-5, true), (2e-5, false)] {
                let steps = |p: &mut Params| {
                    (p.internal_step, p.thermal_step, p.min_internal_step) =
                        (internal, thermal, min)
                };
                assert_eq!(ok(&steps), admissible, "{internal} {thermal} {min}");
            }
        }
        // max_internal_step ≥ both steps.
        assert!(ok(
            &|p| p.max_internal_step = p.internal_step.max(p.thermal_step)
        ));
        assert!(!ok(
            &|p| p.max_internal_step = 0.5 * p.internal_step.max(p.thermal_step)
        ));
        // The oil hole strictly narrower than the bearing.
        assert!(!ok(&|p| p.oil_hole_diameter = p.bearing_width));
        assert!(ok(&|p| p.oil_hole_diameter = 0.999 * p.bearing_width));
        // At most MAX_CELLS = 2048 × 128 film cells (shell and heat models off).
        let grid = |nt, nz| {
            move |p: &mut Params| {
                (p.n_theta, p.n_z) = (nt, nz);
                (p.elastic_on, p.thermal_on) = (false, false);
            }
        };
        assert!(ok(&grid(2048, 128)));
        assert!(!ok(&grid(2048, 129)));
        // At most MAX_THERMAL_UNKNOWNS = 2^22: 128 × 510 cells, 1 + 63 layers and 32 journal
        // layers over 512 rings (n_z + 2 at most: an overhanging journal has two end rings) give
        // (1 + 63)·65 280 + 32·512 = 4 194 304 exactly. 128 × 511 cells with 16 journal layers
        // over 513 rings are 16 over (4 194 320), but would be 48 under with n_z − 2 rings.
        let heat = |nz, nrj| {
            move |p: &mut Params| {
                (p.n_theta, p.n_z, p.n_r_shell, p.n_film, p.n_r_journal) = (128, nz, 1, 63, nrj);
                p.elastic_on = false;
            }
        };
        assert!(ok(&heat(510, 32)));
        assert!(!ok(&heat(510, 33)));
        assert!(!ok(&heat(511, 16)));
        // At most MAX_KERNEL_BYTES = 2^30 of shell kernels: 480 × 128 with 15 shell layers and
        // the heat model is exactly 2^30 (8·480·128² + 16·241·128²·16), 16 layers more.
        let shell = |nrs| {
            move |p: &mut Params| {
                (p.n_theta, p.n_z, p.n_r_shell, p.n_film) = (480, 128, nrs, 5);
            }
        };
        assert!(ok(&shell(15)));
        assert!(!ok(&shell(16)));
        // The kernels count with the elastic shell alone too: 512 × 512 cells, heat model off,
        // need 2.15e9 bytes.
        assert!(!ok(&|p| {
            (p.n_theta, p.n_z) = (512, 512);
            (p.elastic_on, p.thermal_on) = (true, false);
        }));
    }

    /// The kernel memory by its documented parts, at 144 × 24 with 4 shell layers (73 modes):
    /// 8·144·24² = 663 552 bytes of real kernel, 16·73·24² = 672 768 of spectra, and with the
    /// thermal model 16·73·24²·4 = 2 691 072 of thermal transfer.
    #[test]
    fn shell_kernel_bytes_counts_its_parts() {
        let mut p = Params {
            n_theta: 144,
            n_z: 24,
            n_r_shell: 4,
            ..Params::default()
        };
        p.thermal_on = false;
        assert_eq!(p.shell_kernel_bytes(), 663_552.0 + 672_768.0);
        p.thermal_on = true;
        assert_eq!(p.shell_kernel_bytes(), 663_552.0 + 672_768.0 + 2_691_072.0);
        // Odd n_θ: ⌊n_θ/2⌋ + 1 modes (145 → 73).
        p.n_theta = 145;
        assert_eq!(
            p.shell_kernel_bytes(),
            8.0 * 145.0 * 576.0 + 672_768.0 + 2_691_072.0
        );
    }

    /// The bounds as the refusal messages print them: plain in [1e-4, 1e7) and for 0, in
    /// exponent form outside; the ranges with their brackets and unit, booleans by their two
    /// values.
    #[test]
    fn ranges_read_as_the_messages_print_them() {
        assert_eq!(bound(0.0), "0");
        assert_eq!(bound(2.5), "2.5");
        assert_eq!(bound(-300.0), "-300");
        assert_eq!(bound(1e-4), "0.0001");
        assert_eq!(bound(5e-5), "5e-5");
        assert_eq!(bound(1e7), "1e7");
        assert_eq!(bound(-2e9), "-2e9");
        let d = |n| find(n).unwrap().range_text();
        assert_eq!(
            d("model.thermal"),
            "1 (true, fmi2True) or 0 (false, fmi2False)"
        );
        assert_eq!(d("solver.rtol"), "[1e-12, 1]");
        assert_eq!(d("bearing.clearance"), "[1e-6, 0.1] m");
    }
}
