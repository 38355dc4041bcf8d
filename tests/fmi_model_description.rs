//! The committed `modelDescription/modelDescription.xml` must equal what the variable table
//! generates (as faer-ffi does for its C header). To regenerate after changing a table:
//! `UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi_model_description`.
use journal_bearing::fmi2;
use sha2::{Digest, Sha256};
use std::path::Path;

const COMMITTED: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/modelDescription/modelDescription.xml"
);

#[test]
fn committed_model_description_is_current() {
    let xml = fmi2::model_description_xml().expect("generate");
    if std::env::var_os("UPDATE_MODEL_DESCRIPTION").is_some() {
        std::fs::write(COMMITTED, xml).unwrap();
    }
    let committed = std::fs::read_to_string(Path::new(COMMITTED)).unwrap_or_default();
    assert!(
        committed == xml,
        "modelDescription/modelDescription.xml is stale: regenerate it with \
         `UPDATE_MODEL_DESCRIPTION=1 cargo test --test fmi_model_description` and commit it"
    );
}

#[test]
fn guid_is_the_hash_of_the_description_without_it() {
    let xml = fmi2::model_description_xml().unwrap();
    let guid = fmi2::guid().unwrap();
    let attr = format!("guid=\"{guid}\"");
    assert_eq!(xml.matches(&attr).count(), 1);
    // The GUID is the first 16 bytes of the SHA-256 of the same description with an empty
    // GUID attribute, written as {8-4-4-4-12} hex digits.
    let digest = Sha256::digest(xml.replace(&attr, "guid=\"\"").as_bytes());
    let hex: String = digest[..16].iter().map(|b| format!("{b:02x}")).collect();
    let expect = format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..]
    );
    assert_eq!(guid, expect);
}

#[test]
fn description_lists_every_variable_once_with_structure() {
    let xml = fmi2::model_description_xml().unwrap();
    let vars = fmi2::vars::variables();
    assert_eq!(xml.matches("<ScalarVariable ").count(), vars.len());
    let outputs = vars
        .iter()
        .filter(|v| v.causality == fmi2::vars::Causality::Output)
        .count();
    assert_eq!(
        xml.matches("dependencies=\"\"").count(),
        outputs,
        "<Outputs> with no feedthrough"
    );
    for (name, value) in [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canInterpolateInputs", "true"),
        ("maxOutputDerivativeOrder", "0"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("needsExecutionTool", "false"),
    ] {
        assert!(xml.contains(&format!("{name}=\"{value}\"")), "{name}");
    }
    for p in journal_bearing::params::PARAMS {
        assert!(xml.contains(&format!("name=\"{}\"", p.name)), "{}", p.name);
    }
}

#[test]
fn documentation_names_every_variable() {
    let html = fmi2::documentation_html().unwrap();
    for v in fmi2::vars::variables() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}

/// The documentation's variable table gives each parameter's default in its unit and, where
/// it has one, in its display unit (Table 5 defaults): a boolean as true/false, an integer as
/// is, a Real with its unit, the display value converted with factor and offset.
#[test]
fn documentation_gives_defaults_in_units_and_display_units() {
    let html = fmi2::documentation_html().unwrap();
    for (name, kind, shown) in [
        ("model.thermal", "Boolean", "true"),
        ("grid.n_theta", "Integer", "144"),
        ("bearing.nu", "Real", "0.37"),
        ("bearing.density", "Real", "2710 kg/m3"),
        ("bearing.clearance", "Real", "4e-5 m (40 um)"),
        ("oil.supply_temperature", "Real", "313.15 K (40 degC)"),
    ] {
        let vr = fmi2::vars::by_name(name).unwrap().vr;
        let cell = format!("<code>{name}</code></td><td>{vr}</td><td>{kind}</td><td>{shown}</td>");
        assert!(html.contains(&cell), "{cell}");
    }
    // The range column: a parameter's accepted interval, an input's condition, none for a
    // switch.
    for (name, range) in [
        (
            "grid.n_theta",
            "<td>144</td><td>[8, 2048]</td><td>&ndash;</td>",
        ),
        (
            "bearing.clearance",
            "<td>4e-5 m (40 um)</td><td>[1e-6, 0.1]</td><td>m (um)</td>",
        ),
        (
            "shaft_speed",
            "<td>0 rad/s (0 rpm)</td><td>&ge; 0, finite</td><td>rad/s (rpm)</td>",
        ),
        ("model.thermal", "<td>true</td><td></td><td>&ndash;</td>"),
    ] {
        let row = format!("<code>{name}</code>");
        let at = html.find(&row).unwrap();
        let line = &html[at..at + html[at..].find('\n').unwrap()];
        assert!(line.contains(range), "{line}");
    }
    // Each section lists exactly its variables.
    let section = |from: &str, to: &str| {
        let a = html.find(from).unwrap();
        let b = a + html[a..].find(to).unwrap();
        html[a..b].matches("<tr><td><code>").count()
    };
    let count = |c: fmi2::vars::Causality| {
        fmi2::vars::variables()
            .iter()
            .filter(|v| v.causality == c)
            .count()
    };
    assert_eq!(
        section("<h2>Inputs", "<h2>Outputs"),
        count(fmi2::vars::Causality::Input)
    );
    assert_eq!(
        section("<h2>Outputs", "<h2>Parameters"),
        count(fmi2::vars::Causality::Output)
    );
    assert_eq!(
        section("<h2>Parameters", "<h2>Interface behaviour"),
        count(fmi2::vars::Causality::Parameter)
    );
}

/// The unit table holds only units that some variable uses, and the description declares each
/// of them once (`<Unit name=…>` in `<UnitDefinitions>`): a unit added to the table without a
/// variable, or a variable's unit missing from it, shows here.
#[test]
fn every_unit_of_the_table_is_used_and_declared_once() {
    let xml = fmi2::model_description_xml().unwrap();
    let vars = fmi2::vars::variables();
    for u in fmi2::vars::UNITS {
        assert!(
            vars.iter().any(|v| v.unit == u.name),
            "unit {} is used by no variable",
            u.name
        );
        assert_eq!(
            xml.matches(&format!("<Unit name=\"{}\"", u.name)).count(),
            1,
            "{}",
            u.name
        );
    }
    assert_eq!(xml.matches("<Unit name=").count(), fmi2::vars::UNITS.len());
}
