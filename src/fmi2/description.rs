//! `modelDescription.xml` and `documentation/index.html`, generated from the variable table
//! ([`super::vars`]) with quick-xml + serde.
//!
//! The GUID is a SHA-256 of the description generated with an empty GUID, so it changes exactly
//! when the description does. The committed `modelDescription/modelDescription.xml` is checked
//! against [`model_description_xml`] by `tests/fmi_model_description.rs`.
#![forbid(unsafe_code)]

use super::vars::{self, Causality, Initial, Var, Variability, BASE_UNITS};
use crate::params::Kind;
use serde::Serialize;
use sha2::{Digest, Sha256};
use std::sync::OnceLock;

/// `modelIdentifier` (and the shared object's file name).
pub const MODEL_IDENTIFIER: &str = "JournalBearing";
/// DefaultExperiment of the paper's start-up (docs/model.md §12: 0 → 1000 rpm in 0.1 s).
pub const DEFAULT_START_TIME: f64 = 0.0;
pub const DEFAULT_STOP_TIME: f64 = 0.1;
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

/// The log categories (FMI 2.0 §2.2.4 names where the standard has one).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages with status fmi2Warning"),
    (
        "logStatusDiscard",
        "Messages with status fmi2Discard (a communication step that failed)",
    ),
    (
        "logStatusError",
        "Messages with status fmi2Error (refused calls, bad values, illegal call sequences)",
    ),
    (
        "logStatusFatal",
        "Messages with status fmi2Fatal (internal errors)",
    ),
    ("logSolver", "Communication steps: time, step size, inputs; solver statistics of each step (internal and thermal steps accepted/rejected, Reynolds solves, coupling passes)"),
    ("logCalls", "Every FMI function call"),
    ("logAll", "All of the above"),
];

/// Formats a real so that it reads back to the same f64 (shortest round-trip representation).
pub fn fmt_real(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-4..1e7).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@license")]
    license: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    units: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display: Vec<DisplayUnit>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    ty: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real(RealAttrs),
    Integer(IntAttrs),
    Boolean(BoolAttrs),
}

#[derive(Serialize)]
struct RealAttrs {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct IntAttrs {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i64>,
}

#[derive(Serialize)]
struct BoolAttrs {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: String,
}

fn scalar_variable(v: &Var) -> ScalarVariable {
    let causality = match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    };
    let variability = match v.variability {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    };
    let initial = v.initial.map(|i| match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    });
    let ty = match v.kind {
        Kind::Real => TypeElement::Real(RealAttrs {
            unit: (!v.unit.is_empty()).then_some(v.unit),
            display_unit: v.display_unit,
            min: v.min.map(fmt_real),
            max: v.max.map(fmt_real),
            start: v.start.map(fmt_real),
        }),
        Kind::Integer => TypeElement::Integer(IntAttrs {
            min: v.min.map(|x| x as i64),
            max: v.max.map(|x| x as i64),
            start: v.start.map(|x| x as i64),
        }),
        Kind::Boolean => TypeElement::Boolean(BoolAttrs {
            start: v.start.map(|x| x != 0.0),
        }),
    };
    ScalarVariable {
        name: v.name,
        vr: v.vr,
        description: v.description,
        causality,
        variability,
        initial,
        ty,
    }
}

/// Model-description index (1-based) of a variable.
fn index(v: &Var) -> usize {
    v.vr as usize + 1
}

fn join(ix: impl Iterator<Item = usize>) -> String {
    ix.map(|i| i.to_string()).collect::<Vec<_>>().join(" ")
}

fn build(guid: &str) -> Result<String, String> {
    let vars = vars::variables();
    // Units: those used, in the order of the unit table.
    let mut units = Vec::new();
    for v in vars {
        if !v.unit.is_empty() && vars::unit(v.unit).is_none() {
            return Err(format!(
                "unit '{}' of '{}' is not in fmi2::vars::UNITS",
                v.unit, v.name
            ));
        }
    }
    for u in vars::UNITS {
        if !vars.iter().any(|v| v.unit == u.name) {
            continue;
        }
        let e = |i: usize| (u.base[i] != 0).then_some(u.base[i]);
        debug_assert_eq!(BASE_UNITS.len(), 8);
        let used: Vec<_> = vars
            .iter()
            .filter_map(|v| (v.unit == u.name).then_some(v.display_unit))
            .flatten()
            .collect();
        for d in &used {
            if !u.display.iter().any(|x| x.name == *d) {
                return Err(format!(
                    "display unit '{d}' of unit '{}' is not declared",
                    u.name
                ));
            }
        }
        units.push(Unit {
            name: u.name,
            base: BaseUnit {
                kg: e(0),
                m: e(1),
                s: e(2),
                a: e(3),
                k: e(4),
                mol: e(5),
                cd: e(6),
                rad: e(7),
            },
            display: u
                .display
                .iter()
                .map(|d| DisplayUnit {
                    name: d.name,
                    factor: fmt_real(d.factor),
                    offset: (d.offset != 0.0).then(|| fmt_real(d.offset)),
                })
                .collect(),
        });
    }
    // Outputs come from the state reached by the last fmi2DoStep (or the initial equilibrium):
    // setting an input changes no output until the next step, so dependencies="" (no direct
    // feedthrough, no algebraic loop through this FMU). In Initialization Mode the initial
    // equilibrium depends on external_load and on the parameters, not on shaft_speed (it is
    // found at near-zero speed, docs/model.md §10).
    let outputs: Vec<_> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let init_deps = join(
        vars.iter()
            .filter(|v| {
                v.causality == Causality::Parameter
                    || matches!(v.source, vars::Source::Input(vars::Input::ExternalLoad))
            })
            .map(index),
    );
    let md = ModelDescription {
        fmi_version: "2.0",
        model_name: MODEL_IDENTIFIER,
        guid: guid.to_owned(),
        description: "Plain journal bearing during start-up: transient tribo-dynamic mixed-TEHD \
                      model (Xiang et al., Tribology International 2020, doi \
                      10.1016/j.triboint.2019.106123)",
        version: env!("CARGO_PKG_VERSION"),
        license: env!("CARGO_PKG_LICENSE"),
        generation_tool: format!("journal-bearing {}", env!("CARGO_PKG_VERSION")),
        naming: "structured",
        event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: MODEL_IDENTIFIER,
            needs_execution_tool: false,
            variable_step: true,
            interpolate_inputs: true,
            max_output_derivative_order: 0,
            asynchronous: false,
            once_per_process: false,
            no_memory_management: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        units: UnitDefinitions { units },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|&(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start: fmt_real(DEFAULT_START_TIME),
            stop: fmt_real(DEFAULT_STOP_TIME),
            step: fmt_real(DEFAULT_STEP_SIZE),
        },
        variables: ModelVariables {
            variables: vars.iter().map(scalar_variable).collect(),
        },
        structure: ModelStructure {
            outputs: Unknowns {
                unknowns: outputs
                    .iter()
                    .map(|v| Unknown {
                        index: index(v),
                        dependencies: String::new(),
                    })
                    .collect(),
            },
            initial_unknowns: Unknowns {
                unknowns: outputs
                    .iter()
                    .map(|v| Unknown {
                        index: index(v),
                        dependencies: init_deps.clone(),
                    })
                    .collect(),
            },
        },
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    md.serialize(ser)
        .map_err(|e| format!("serialising the model description: {e}"))?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}

/// Formats the first 16 bytes of a SHA-256 as a braced GUID.
fn guid_of(text: &str) -> String {
    let h = Sha256::digest(text.as_bytes());
    let x: String = h[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &x[0..8],
        &x[8..12],
        &x[12..16],
        &x[16..20],
        &x[20..32]
    )
}

struct Generated {
    guid: String,
    xml: String,
}

fn generated() -> &'static Result<Generated, String> {
    static G: OnceLock<Result<Generated, String>> = OnceLock::new();
    G.get_or_init(|| {
        let guid = guid_of(&build("")?);
        let xml = build(&guid)?;
        Ok(Generated { guid, xml })
    })
}

/// The model description (the exact bytes of the committed file).
pub fn model_description_xml() -> Result<&'static str, String> {
    generated()
        .as_ref()
        .map(|g| g.xml.as_str())
        .map_err(Clone::clone)
}

/// The GUID: SHA-256 of the description generated without it.
pub fn guid() -> Result<&'static str, String> {
    generated()
        .as_ref()
        .map(|g| g.guid.as_str())
        .map_err(Clone::clone)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Value in display units, for the documentation.
fn display_value(v: &Var, x: f64) -> String {
    match v.kind {
        Kind::Boolean => (if x != 0.0 { "true" } else { "false" }).into(),
        Kind::Integer => format!("{}", x as i64),
        Kind::Real => {
            let si = if v.unit.is_empty() {
                fmt_real(x)
            } else {
                format!("{} {}", fmt_real(x), v.unit)
            };
            match v.display_unit.and_then(|d| {
                vars::unit(v.unit).and_then(|u| u.display.iter().find(|x| x.name == d))
            }) {
                Some(d) => {
                    let y = d.factor * x + d.offset;
                    format!("{si} ({} {})", fmt_real((y * 1e9).round() / 1e9), d.name)
                }
                None => si,
            }
        }
    }
}

/// `documentation/index.html`: inputs, outputs, parameters with defaults, units and
/// descriptions, and the modelling assumptions.
pub fn documentation_html() -> Result<String, String> {
    let guid = guid()?;
    let vars = vars::variables();
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str("<title>JournalBearing FMU</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:auto}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}code{white-space:nowrap}</style>\n</head>\n<body>\n");
    h.push_str("<h1>JournalBearing: FMI 2.0 co-simulation FMU of a plain journal bearing</h1>\n");
    h.push_str(&format!(
        "<p>Version {} &middot; GUID <code>{}</code> &middot; modelIdentifier <code>{}</code> &middot; \
         platform linux64.</p>\n",
        env!("CARGO_PKG_VERSION"),
        esc(guid),
        MODEL_IDENTIFIER
    ));
    h.push_str("<p>Transient tribo-dynamic mixed thermo-elasto-hydrodynamic (mixed-TEHD) model of Xiang et al., \
        <i>Transient tribo-dynamic model for journal bearings during start-up considering 3D thermal characteristic</i>, \
        Tribology International (2020), doi 10.1016/j.triboint.2019.106123. Every <code>fmi2DoStep</code> performs the whole \
        coupled solve: average Reynolds equation with Patir&ndash;Cheng flow factors and Reynolds cavitation, asperity contact, \
        elastic deformation of the shell, 3D transient heat transfer, thermal deformation and journal motion, sub-stepped at \
        <code>solver.internal_step</code>.</p>\n");
    h.push_str(&format!(
        "<p>Default experiment: the paper's start-up, {}&nbsp;s to {}&nbsp;s, communication step {}&nbsp;s \
         (shaft speed ramped 0&rarr;1000&nbsp;rpm in 0.1&nbsp;s by the master, load 1&nbsp;kN).</p>\n",
        fmt_real(DEFAULT_START_TIME),
        fmt_real(DEFAULT_STOP_TIME),
        fmt_real(DEFAULT_STEP_SIZE)
    ));
    let section = |h: &mut String, title: &str, c: Causality, with_default: bool| {
        h.push_str(&format!(
            "<h2>{title}</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th>"
        ));
        if with_default {
            h.push_str("<th>start</th><th>range</th>");
        }
        h.push_str("<th>unit (display)</th><th>description</th></tr>\n");
        for v in vars.iter().filter(|v| v.causality == c) {
            let ty = match v.kind {
                Kind::Real => "Real",
                Kind::Integer => "Integer",
                Kind::Boolean => "Boolean",
            };
            h.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{ty}</td>",
                esc(v.name),
                v.vr
            ));
            if with_default {
                let start = v.start.map(|x| display_value(v, x)).unwrap_or_default();
                let range = match (v.source, v.kind) {
                    (vars::Source::Param(p), Kind::Real | Kind::Integer) => {
                        format!("[{}, {}]", fmt_real(p.min), fmt_real(p.max))
                    }
                    (vars::Source::Input(_), _) => "&ge; 0, finite".into(),
                    _ => String::new(),
                };
                h.push_str(&format!("<td>{}</td><td>{}</td>", esc(&start), range));
            }
            let unit = match (v.unit, v.display_unit) {
                ("", _) => "&ndash;".to_string(),
                (u, Some(d)) => format!("{} ({})", esc(u), esc(d)),
                (u, None) => esc(u),
            };
            h.push_str(&format!(
                "<td>{unit}</td><td>{}</td></tr>\n",
                esc(v.description)
            ));
        }
        h.push_str("</table>\n");
    };
    section(&mut h, "Inputs", Causality::Input, true);
    section(&mut h, "Outputs", Causality::Output, false);
    section(
        &mut h,
        "Parameters (variability fixed: set them before fmi2ExitInitializationMode)",
        Causality::Parameter,
        true,
    );
    h.push_str(ASSUMPTIONS);
    h.push_str("</body>\n</html>\n");
    Ok(h)
}

const ASSUMPTIONS: &str = "<h2>Interface behaviour and assumptions</h2>\n<ul>\n\
<li>SI units at the interface (K, Pa, m, rad/s, N, N&middot;m); display units only in the model description.</li>\n\
<li>Bearing-fixed frame: x horizontal, y vertical up; &theta; counter-clockwise from +x; the journal spins counter-clockwise, \
<code>shaft_speed</code> &ge; 0.</li>\n\
<li><code>external_load</code> is a magnitude &ge; 0 acting along the parameter <code>load_angle</code> (default &minus;&pi;/2, down). \
A negative, NaN or infinite input is refused by <code>fmi2SetReal</code> with <code>fmi2Error</code> and a logged message; the value is left unchanged.</li>\n\
<li>Parameters are <code>fixed</code>: settable after <code>fmi2Instantiate</code> and in Initialization Mode; out-of-range values are refused \
with the admissible range in the message. The model (grid, influence coefficients) is built and the initial equilibrium found \
(load carried by asperity contact at near-zero speed, temperatures at ambient) when Initialization Mode is left.</li>\n\
<li>Outputs are computed by <code>fmi2DoStep</code> (or by the initial equilibrium): they have no direct feedthrough from the inputs, \
hence <code>dependencies=\"\"</code> in <code>&lt;Outputs&gt;</code>.</li>\n\
<li>Field profiles (outputs <code>profile.theta.FIELD[j]</code>, <code>profile.z.FIELD[k]</code>): the grid fields resampled to points that do not depend on <code>grid.*</code>: 72 points on the mid-plane z = L/2 at &theta; = 5&deg;&middot;j (counter-clockwise from +x) and 17 points z = k&middot;L/16 along the cell column of the largest bore-surface temperature (temperature, thermal expansion) or of the largest total pressure (the other fields), whose angles are <code>profile.z.theta_max_temperature</code> and <code>profile.z.theta_max_pressure</code>. Linear interpolation between cell centres; over the last half cell at each end the fluid pressure runs to its boundary value 0, the other fields are held at the end-cell value. They are computed from the model's fields when an <code>fmi2GetReal</code> reads one.</li>\n\
<li><code>canInterpolateInputs</code>: a first-order derivative set by <code>fmi2SetRealInputDerivatives</code> ramps the input \
linearly over the next communication step only (u(t) = u(t<sub>i</sub>) + u&prime;(t<sub>i</sub>)(t &minus; t<sub>i</sub>)); it is reset to zero \
after each successful step. For <code>shaft_speed</code> the ramp is resolved inside the step; <code>external_load</code> is held at its \
mid-step value. Derivative orders other than 1 are refused.</li>\n\
<li><code>fmi2DoStep</code> checks that <code>currentCommunicationPoint</code> equals the FMU's time (relative tolerance 1e-9) and that the \
step size is positive. A step whose coupled solve fails even at <code>solver.min_internal_step</code> returns <code>fmi2Discard</code> \
with the reason logged; the state stays at the last successful time, <code>fmi2GetRealStatus(fmi2LastSuccessfulTime)</code> gives \
that time and <code>fmi2GetBooleanStatus(fmi2Terminated)</code> answers true, so masters such as FMPy stop.</li>\n\
<li>FMU states (<code>fmi2GetFMUstate</code> etc.) hold the whole evolving state; serialized states carry a format version, the crate \
version, the GUID and the grid sizes, and a state of another build or model is refused. Restoring a state and stepping again gives \
bit-identical outputs.</li>\n\
<li>Instances share nothing (several per process, each on its own thread if wanted). The FMU never calls the memory callbacks.</li>\n\
<li>Status messages (warning, discard, error, fatal) always reach the logger; <code>fmi2SetDebugLogging</code> switches the categories \
<code>logCalls</code> and <code>logSolver</code> (and, if named explicitly, the status categories).</li>\n\
</ul>\n";
