//! modelDescription.xml: well-formed, in XSD order, consistent with the table; and the
//! `.fmu` package.
// The unsafe blocks here are calls of the FMI functions with the arguments the test means to
// pass (valid or deliberately bad): the test is the contract.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use std::collections::BTreeSet;

use common::*;
use fmi2::{
    Access, Causality, Dependencies, Experiment, Log, Slave, StepError, Unit, Variability, Variable,
};

/// Just enough XML: elements, attributes, comments, the declaration. Panics on anything
/// malformed (unbalanced tags, bad attribute syntax, raw `<` or bad `&` in values).
#[derive(Debug, Clone)]
struct Element {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Element>,
}

impl Element {
    fn attr(&self, k: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.as_str())
    }
    fn child(&self, name: &str) -> &Element {
        self.children
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("no <{name}>"))
    }
}

fn unescape(v: &str) -> String {
    let mut out = String::new();
    let mut rest = v;
    while let Some(i) = rest.find('&') {
        out.push_str(&rest[..i]);
        let end = rest[i..].find(';').expect("unterminated entity") + i;
        let ent = &rest[i + 1..end];
        out.push(match ent {
            "amp" => '&',
            "lt" => '<',
            "gt" => '>',
            "quot" => '"',
            "apos" => '\'',
            e if e.starts_with('#') => char::from_u32(e[1..].parse().unwrap()).unwrap(),
            e => panic!("unknown entity &{e};"),
        });
        rest = &rest[end + 1..];
    }
    out.push_str(rest);
    out
}

fn parse(xml: &str) -> Element {
    let xml = xml
        .strip_prefix("<?xml version=\"1.0\" encoding=\"UTF-8\"?>")
        .expect("declaration");
    let mut stack: Vec<Element> = vec![Element {
        name: "#doc".into(),
        attrs: vec![],
        children: vec![],
    }];
    let mut rest = xml;
    loop {
        let Some(lt) = rest.find('<') else {
            assert!(rest.trim().is_empty(), "text after the root: {rest:?}");
            break;
        };
        assert!(
            rest[..lt].trim().is_empty(),
            "unexpected text {:?}",
            &rest[..lt]
        );
        rest = &rest[lt..];
        if let Some(r) = rest.strip_prefix("<!--") {
            let end = r.find("-->").expect("unterminated comment");
            rest = &r[end + 3..];
            continue;
        }
        let gt = rest.find('>').expect("unterminated tag");
        let tag = &rest[1..gt];
        rest = &rest[gt + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            let done = stack.pop().unwrap();
            assert_eq!(done.name, name.trim(), "mismatched end tag");
            stack.last_mut().unwrap().children.push(done);
            continue;
        }
        let (tag, empty) = match tag.strip_suffix('/') {
            Some(t) => (t, true),
            None => (tag, false),
        };
        let mut parts = tag.trim_start();
        let name_end = parts
            .find(|c: char| c.is_whitespace())
            .unwrap_or(parts.len());
        let name = parts[..name_end].to_string();
        assert!(
            !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric()),
            "bad name {name:?}"
        );
        parts = parts[name_end..].trim_start();
        let mut attrs = Vec::new();
        while !parts.is_empty() {
            let eq = parts.find("=\"").expect("attribute without =\"");
            let key = parts[..eq].trim().to_string();
            assert!(
                key.chars().all(|c| c.is_ascii_alphanumeric()),
                "bad attribute {key:?}"
            );
            let after = &parts[eq + 2..];
            let close = after.find('"').expect("unterminated value");
            let raw = &after[..close];
            assert!(!raw.contains('<'), "raw < in {key}");
            assert!(
                attrs.iter().all(|(k, _)| k != &key),
                "duplicate attribute {key}"
            );
            attrs.push((key, unescape(raw)));
            parts = after[close + 1..].trim_start();
        }
        let el = Element {
            name,
            attrs,
            children: vec![],
        };
        if empty {
            stack.last_mut().unwrap().children.push(el);
        } else {
            stack.push(el);
        }
    }
    assert_eq!(stack.len(), 1, "unclosed elements");
    let mut doc = stack.pop().unwrap();
    assert_eq!(doc.children.len(), 1, "exactly one root");
    doc.children.pop().unwrap()
}

#[test]
fn xml_is_well_formed_ordered_and_matches_the_table() {
    let xml = fmi2::model_description::<Probe>();
    assert_eq!(xml, fmi2::model_description::<Probe>(), "deterministic");
    assert!(!xml.contains("generationDateAndTime"));
    let root = parse(&xml);
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("modelName"), Some("Probe"));
    assert_eq!(root.attr("guid"), Some(GUID));
    assert_eq!(root.attr("description"), Some(Probe::DESCRIPTION));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    assert_eq!(root.attr("numberOfEventIndicators"), Some("0"));
    let order: Vec<&str> = root.children.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        order,
        [
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    let cs = root.child("CoSimulation");
    for (k, v) in [
        ("modelIdentifier", "Probe"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("providesDirectionalDerivative", "false"),
    ] {
        assert_eq!(cs.attr(k), Some(v), "{k}");
    }
    let units: BTreeSet<&str> = root
        .child("UnitDefinitions")
        .children
        .iter()
        .map(|u| u.attr("name").unwrap())
        .collect();
    assert_eq!(units, BTreeSet::from(["m"]));
    assert_eq!(
        root.child("UnitDefinitions").children[0]
            .child("BaseUnit")
            .attr("m"),
        Some("1")
    );
    let cats: Vec<&str> = root
        .child("LogCategories")
        .children
        .iter()
        .map(|c| c.attr("name").unwrap())
        .collect();
    assert_eq!(
        cats,
        [
            "logStatusError",
            "logStatusWarning",
            "logStatusDiscard",
            "logAll"
        ]
    );
    let de = root.child("DefaultExperiment");
    assert_eq!(
        (
            de.attr("startTime"),
            de.attr("stopTime"),
            de.attr("stepSize"),
            de.attr("tolerance")
        ),
        (Some("0.0"), Some("1.0"), Some("0.1"), Some("1e-6"))
    );

    let vars = root.child("ModelVariables");
    let table = Probe::variables();
    assert_eq!(vars.children.len(), table.len());
    let defaults = Probe::new();
    for (i, (sv, v)) in vars.children.iter().zip(table).enumerate() {
        assert_eq!(sv.name, "ScalarVariable");
        assert_eq!(sv.attr("name"), Some(v.name));
        assert_eq!(sv.attr("valueReference"), Some(i.to_string().as_str()));
        assert_eq!(sv.attr("description"), Some(v.description));
        assert_eq!(sv.attr("causality"), Some(v.causality.as_str()));
        assert_eq!(sv.attr("variability"), Some(v.variability.as_str()));
        assert_eq!(sv.children.len(), 1);
        let ty = &sv.children[0];
        assert_eq!(ty.name, v.access.type_name());
        if let Some(u) = ty.attr("unit") {
            assert!(units.contains(u), "unit {u} of {} not declared", v.name);
        }
        match v.causality {
            Causality::Parameter => {
                assert_eq!(sv.attr("initial"), Some("exact"));
                assert!(ty.attr("start").is_some());
            }
            Causality::Input => {
                assert_eq!(sv.attr("initial"), None);
                assert!(ty.attr("start").is_some());
            }
            Causality::Output | Causality::Local => {
                assert_eq!(sv.attr("initial"), Some("calculated"));
                assert_eq!(ty.attr("start"), None);
            }
        }
        if let (Some(start), Access::Real { get, .. }) = (ty.attr("start"), &v.access) {
            assert_eq!(
                start.parse::<f64>().unwrap().to_bits(),
                get(&defaults, v.index).to_bits()
            );
        }
    }
    assert_eq!(
        vars.children[U as usize].child("Real").attr("min"),
        Some("-5.0")
    );
    assert_eq!(
        vars.children[MODE as usize].child("Integer").attr("max"),
        Some("4")
    );
    assert_eq!(
        vars.children[BPAR as usize].child("Boolean").attr("start"),
        Some("true")
    );
    assert_eq!(
        vars.children[U as usize].attr("description"),
        Some("An input in [-5, 5] <&>")
    );

    let ms = root.child("ModelStructure");
    let outputs: Vec<String> = table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let listed = |name: &str| -> Vec<String> {
        ms.child(name)
            .children
            .iter()
            .map(|u| u.attr("index").unwrap().to_string())
            .collect()
    };
    assert_eq!(listed("Outputs"), outputs);
    assert_eq!(
        listed("InitialUnknowns"),
        outputs,
        "exactly the calculated outputs"
    );
    let deps: Vec<(Option<&str>, Option<&str>)> = ms
        .child("Outputs")
        .children
        .iter()
        .map(|u| (u.attr("dependencies"), u.attr("dependenciesKind")))
        .collect();
    // y depends on u (index 3), acc on nothing, count on all knowns.
    assert_eq!(
        deps,
        [
            (Some("3"), Some("dependent")),
            (Some(""), None),
            (None, None)
        ]
    );
    assert!(ms
        .child("InitialUnknowns")
        .children
        .iter()
        .all(|u| u.attrs.len() == 1));
}

#[test]
fn reals_are_written_round_trip() {
    for x in [0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0, 123456789.0] {
        let s = fmi2::model_description::real(x);
        assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
    }
    assert_eq!(
        fmi2::model_description::escape("a<b&\"c'>\n"),
        "a&lt;b&amp;&quot;c&apos;&gt;&#10;"
    );
}

#[derive(Clone)]
struct Bad;
static BAD_VARS: [Variable<Bad>; 4] = [
    Variable::new(
        "p",
        "",
        Causality::Parameter,
        Variability::Continuous,
        Access::Real {
            get: |_: &Bad, _| 1.0,
            set: None,
        },
    )
    .unit("furlong"),
    Variable::new(
        "p",
        "",
        Causality::Input,
        Variability::Continuous,
        Access::Real {
            get: |_: &Bad, _| f64::NAN,
            set: Some(|_: &mut Bad, _, _| {}),
        },
    ),
    Variable::new(
        "y",
        "",
        Causality::Output,
        Variability::Continuous,
        Access::Real {
            get: |_: &Bad, _| 0.0,
            set: None,
        },
    )
    .depends_on(Dependencies::On(&["q"])),
    Variable::new(
        "i",
        "",
        Causality::Input,
        Variability::Discrete,
        Access::Integer {
            get: |_: &Bad, _| 7,
            set: Some(|_: &mut Bad, _, _| {}),
        },
    )
    .min(0.0)
    .max(5.0),
];
impl Slave for Bad {
    const MODEL_IDENTIFIER: &'static str = "bad-id";
    const GUID: &'static str = "{bad}";
    const DESCRIPTION: &'static str = "";
    const DEFAULT_EXPERIMENT: Experiment = Experiment {
        start: 0.0,
        stop: -1.0,
        step: 0.1,
        tolerance: None,
    };
    const UNITS: &'static [Unit] = &[];
    fn variables() -> &'static [Variable<Self>] {
        &BAD_VARS
    }
    fn new() -> Self {
        Bad
    }
    fn exit_initialization(
        &mut self,
        _: f64,
        _: Option<f64>,
        _: &mut dyn Log,
    ) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn Log) -> Result<(), StepError> {
        Ok(())
    }
    fn serialize(&self, _: &mut Vec<u8>) {}
    fn deserialize(_: &[u8]) -> Result<Self, String> {
        Ok(Bad)
    }
}

#[test]
fn validate_reports_every_problem_of_a_bad_table() {
    assert_eq!(fmi2::validate::<Probe>(), Ok(()));
    let e = fmi2::validate::<Bad>().unwrap_err();
    for needle in [
        "MODEL_IDENTIFIER \"bad-id\"",
        "DEFAULT_EXPERIMENT",
        "\"p\" (value reference 0): a parameter must be fixed or tunable",
        "\"p\" (value reference 0): parameters and inputs need a setter",
        "unit \"furlong\" is not declared",
        "\"p\" (value reference 1): name used twice",
        "(value reference 1): start value NaN is not finite",
        "dependency \"q\" is not an input",
        "\"i\" (value reference 3): start value 7 outside [min, max]",
    ] {
        assert!(e.contains(needle), "missing {needle:?} in:\n{e}");
    }
    // fmi2Instantiate refuses such a table with the same list.
    let journal = Box::new(std::sync::Mutex::new(Vec::new()));
    let cb = callbacks(&journal);
    let name = std::ffi::CString::new("bad").unwrap();
    let guid = std::ffi::CString::new(Bad::GUID).unwrap();
    let c = unsafe {
        fmi2::api::instantiate::<Bad>(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0)
    };
    assert!(c.is_null());
    let j = journal.lock().unwrap();
    assert!(
        j[0].text.contains("variable table is invalid") && j[0].text.contains("furlong"),
        "{j:?}"
    );
    let dir = std::env::temp_dir().join(format!("fmi2-bad-{}", std::process::id()));
    let err =
        fmi2::write_fmu::<Bad>(std::path::Path::new("/nonexistent.so"), &dir, &[]).unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidInput);
}

#[test]
#[should_panic(expected = "variable table of bad-id is invalid")]
fn model_description_panics_on_a_bad_table() {
    fmi2::model_description::<Bad>();
}

#[test]
fn write_fmu_packages_description_library_and_documentation() {
    use std::io::Read;
    let dir = std::env::temp_dir().join(format!("fmi2-pkg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let so = dir.join("libprobe.so");
    std::fs::write(&so, b"\x7fELF not really").unwrap();
    let docs: &[(&str, &[u8])] = &[("index.html", b"<html>probe</html>")];
    let out = dir.join("out");
    let path = fmi2::write_fmu::<Probe>(&so, &out, docs).unwrap();
    assert_eq!(path, out.join("Probe.fmu"));
    let first = std::fs::read(&path).unwrap();
    fmi2::write_fmu::<Probe>(&so, &out, docs).unwrap();
    assert_eq!(
        std::fs::read(&path).unwrap(),
        first,
        "same inputs, same bytes"
    );

    let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let mut names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/Probe.so",
            "documentation/index.html",
            "modelDescription.xml"
        ]
    );
    let mut read = |n: &str| {
        let mut v = Vec::new();
        zip.by_name(n).unwrap().read_to_end(&mut v).unwrap();
        v
    };
    assert_eq!(
        read("modelDescription.xml"),
        fmi2::model_description::<Probe>().into_bytes()
    );
    assert_eq!(read("binaries/linux64/Probe.so"), b"\x7fELF not really");
    assert_eq!(read("documentation/index.html"), b"<html>probe</html>");

    let bad: &[(&str, &[u8])] = &[("../evil", b"")];
    assert!(fmi2::write_fmu::<Probe>(&so, &out, bad).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A fake 64-bit Mach-O of CPU type `cpu`: its header and a tail.
fn macho(cpu: u32, tail: &[u8]) -> Vec<u8> {
    let mut m = 0xfeed_facf_u32.to_le_bytes().to_vec();
    m.extend(cpu.to_le_bytes());
    m.extend(0u32.to_le_bytes());
    m.extend(tail);
    m
}

#[test]
fn universal_puts_each_slice_at_a_16_kib_boundary_behind_a_big_endian_fat_header() {
    let (x86, arm) = (macho(0x0100_0007, b"x86_64"), macho(0x0100_000c, b"arm64!"));
    let fat = fmi2::package::universal(&[x86.clone(), arm.clone()]).unwrap();
    let be = |at: usize| u32::from_be_bytes(fat[at..at + 4].try_into().unwrap());
    assert_eq!((be(0), be(4)), (0xcafe_babe, 2));
    for (k, slice) in [x86, arm].iter().enumerate() {
        let arch = 8 + 20 * k;
        let (offset, size) = (be(arch + 8) as usize, be(arch + 12) as usize);
        assert_eq!(
            be(arch),
            u32::from_le_bytes(slice[4..8].try_into().unwrap())
        );
        assert_eq!((offset % (1 << 14), be(arch + 16)), (0, 14));
        assert_eq!(&fat[offset..offset + size], slice.as_slice());
    }
    let err = |s: &[Vec<u8>]| fmi2::package::universal(s).unwrap_err().to_string();
    assert!(err(&[macho(7, b""), macho(7, b"")]).contains("two Mach-O slices of one CPU type"));
    assert!(err(&[b"\x7fELF not really".to_vec()]).contains("no 64-bit Mach-O"));
}

#[test]
fn write_fmu_with_joins_darwin64_slices_and_refuses_two_libraries_elsewhere() {
    use fmi2::package::Platform;
    let dir = std::env::temp_dir().join(format!("fmi2-fat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.dylib"), dir.join("b.dylib"));
    std::fs::write(&a, macho(0x0100_0007, b"a")).unwrap();
    std::fs::write(&b, macho(0x0100_000c, b"b")).unwrap();
    let libs = [(Platform::Darwin64, a.as_path()), (Platform::Darwin64, &b)];
    let path = fmi2::package::write_fmu_with::<Probe>(&libs, &dir, &[]).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let mut fat = Vec::new();
    std::io::Read::read_to_end(
        &mut zip.by_name("binaries/darwin64/Probe.dylib").unwrap(),
        &mut fat,
    )
    .unwrap();
    let slices = [std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap()];
    assert_eq!(fat, fmi2::package::universal(&slices).unwrap());
    let two = [(Platform::Win64, a.as_path()), (Platform::Win64, &b)];
    let err = fmi2::package::write_fmu_with::<Probe>(&two, &dir, &[]).unwrap_err();
    assert!(err.to_string().contains("two libraries for win64"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
