//! Malformed aircraft files give typed `DataError`s that name the table and the problem:
//! the embedded F-16 file (`EMBEDDED_F16_TOML`) mutated textually, one defect at a time, and
//! a missing file.

use acsim::f16_model::data::EMBEDDED_F16_TOML;
use acsim::transport::data::{TransportData, EMBEDDED_TRANSPORT_TOML};
use acsim::{DataError, F16Data};

/// Replace the first occurrence of `from` inside the `[section]` (before the next section
/// header) with `to`. Panics if it is not there, so a stale mutation cannot pass silently.
fn mutate(section: &str, from: &str, to: &str) -> String {
    let header = format!("[{section}]");
    let start = EMBEDDED_F16_TOML
        .find(&header)
        .unwrap_or_else(|| panic!("no {header}"))
        + header.len();
    let end = EMBEDDED_F16_TOML[start..]
        .find("\n[")
        .map_or(EMBEDDED_F16_TOML.len(), |e| start + e);
    let body = &EMBEDDED_F16_TOML[start..end];
    let at = body
        .find(from)
        .unwrap_or_else(|| panic!("`{from}` not in {header}"));
    let mut s = String::with_capacity(EMBEDDED_F16_TOML.len());
    s.push_str(&EMBEDDED_F16_TOML[..start + at]);
    s.push_str(to);
    s.push_str(&EMBEDDED_F16_TOML[start + at + from.len()..]);
    s
}

/// The file without the `[section]` (header to the next section header).
fn remove_section(section: &str) -> String {
    let header = format!("\n[{section}]");
    let start = EMBEDDED_F16_TOML
        .find(&header)
        .unwrap_or_else(|| panic!("no {header}"));
    let end = EMBEDDED_F16_TOML[start + 1..]
        .find("\n[")
        .map_or(EMBEDDED_F16_TOML.len(), |e| start + 1 + e);
    format!(
        "{}{}",
        &EMBEDDED_F16_TOML[..start],
        &EMBEDDED_F16_TOML[end..]
    )
}

fn assert_mentions(e: &DataError, words: &[&str]) {
    let msg = e.to_string();
    for w in words {
        assert!(msg.contains(w), "`{msg}` does not mention `{w}`");
    }
}

/// What a malformed file must be rejected with.
#[derive(Debug)]
enum Want {
    /// `Shape` naming `table`, its problem mentioning each word.
    Shape(&'static str, &'static [&'static str]),
    /// `Axis` naming `table` and `axis`, its problem mentioning each word.
    Axis(&'static str, &'static str, &'static [&'static str]),
    /// `NonFinite` at `location` holding `value` (NaN matches NaN).
    NonFinite(&'static str, f64),
    /// `InvalidConstant` naming the constant.
    InvalidConstant(&'static str),
    /// `Parse`.
    Parse,
    /// Exactly this error.
    Exactly(DataError),
}

/// One defect: what it is, the mutated file, the error it must give and the words its
/// message must contain.
struct Case<'a> {
    what: &'static str,
    text: String,
    want: Want,
    mentions: &'a [&'a str],
}

fn case<'a>(what: &'static str, text: String, want: Want, mentions: &'a [&'a str]) -> Case<'a> {
    Case {
        what,
        text,
        want,
        mentions,
    }
}

fn has_all(what: &str, text: &str, words: &[&str]) {
    for w in words {
        assert!(text.contains(w), "{what}: `{text}` does not mention `{w}`");
    }
}

/// Load the case's file and check the error against [`Want`] and the message's words.
fn check(c: &Case) {
    let e = match F16Data::from_toml_str(&c.text) {
        Ok(_) => panic!("{}: the mutated file was accepted", c.what),
        Err(e) => e,
    };
    let ok = match (&c.want, &e) {
        (Want::Shape(t, words), DataError::Shape { table, problem }) => {
            has_all(c.what, problem, words);
            table == t
        }
        (
            Want::Axis(t, a, words),
            DataError::Axis {
                table,
                axis,
                problem,
            },
        ) => {
            has_all(c.what, problem, words);
            table == t && axis == a
        }
        (Want::NonFinite(l, v), DataError::NonFinite { location, value }) => {
            location == l && (value == v || (v.is_nan() && value.is_nan()))
        }
        (Want::InvalidConstant(n), DataError::InvalidConstant { name, .. }) => name == n,
        (Want::Parse, DataError::Parse { .. }) => true,
        (Want::Exactly(want), got) => want == got,
        _ => false,
    };
    assert!(ok, "{}: expected {:?}, got {e:?}", c.what, c.want);
    assert_mentions(&e, c.mentions);
}

#[test]
fn the_embedded_files_load() {
    let d = F16Data::from_toml_str(EMBEDDED_F16_TOML).unwrap();
    assert_eq!(d, *F16Data::embedded());
    TransportData::from_toml_str(EMBEDDED_TRANSPORT_TOML).unwrap();
}

#[test]
fn each_defect_is_its_own_typed_error_naming_the_table_and_problem() {
    let cases = [
        case(
            "a row with a missing value is a shape error",
            mutate("tables.cx", "[-0.099, -0.081,", "[-0.081,"),
            Want::Shape("cx", &["row 0", "11"]),
            &["`cx`", "row 0"],
        ),
        case(
            "a missing row is a shape error",
            mutate(
                "tables.dnda",
                "values = [\n  [",
                "values = [\n  [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0],\n  [",
            ),
            Want::Shape("dnda", &[]),
            &["`dnda`", "8 rows"],
        ),
        case(
            "non-monotonic breakpoints are an axis error",
            mutate("tables.cm", "5.0, 10.0, 15.0", "10.0, 5.0, 15.0"),
            Want::Axis("cm", "alpha_deg", &["increasing"]),
            &["`cm`", "alpha_deg", "increasing"],
        ),
        case(
            "a repeated breakpoint is an axis error",
            mutate("tables.thrust_mil", "0.4, 0.6", "0.4, 0.4"),
            Want::Axis("thrust_mil", "mach", &[]),
            &["`thrust_mil`", "mach"],
        ),
        case(
            // DataError::NonFinite documents its location as a table cell such as `cx[2][5]`.
            "NaN in a table is a non-finite error naming the cell (dndr row 2, column 2)",
            mutate(
                "tables.dndr",
                "[-0.037, -0.041, -0.038,",
                "[-0.037, -0.041, nan,",
            ),
            Want::NonFinite("dndr[2][2]", f64::NAN),
            &["dndr[2][2]"],
        ),
        case(
            "infinity in a 1-D table is a non-finite error",
            mutate("tables.cz0", "values = [0.77,", "values = [inf,"),
            Want::NonFinite("cz0[0]", f64::INFINITY),
            &["cz0"],
        ),
        case(
            "NaN in a breakpoint is an axis error",
            mutate("tables.dlda", "-30.0, -20.0", "nan, -20.0"),
            Want::Axis("dlda", "beta_deg", &[]),
            &["`dlda`", "beta_deg"],
        ),
        case(
            "NaN in a constant is a non-finite error",
            mutate("constants", "span_ft = 30.0", "span_ft = nan"),
            Want::NonFinite("constants.span_ft", f64::NAN),
            &["span_ft"],
        ),
        case(
            "an unknown table is named",
            format!(
                "{EMBEDDED_F16_TOML}\n[tables.cy_extra]\ncols = {{ name = \"alpha_deg\", breakpoints = [0.0, 1.0] }}\nvalues = [0.0, 1.0]\n"
            ),
            Want::Shape("cy_extra", &[]),
            &["cy_extra"],
        ),
        case(
            "an unknown field is a parse error naming it",
            mutate(
                "constants",
                "span_ft = 30.0",
                "span_ft = 30.0\nspan_m = 9.144",
            ),
            Want::Parse,
            &["span_m"],
        ),
        case(
            "a wrong axis name is an axis error",
            mutate(
                "tables.cx",
                "name = \"elevator_deg\"",
                "name = \"elev_deg\"",
            ),
            Want::Axis("cx", "elev_deg", &["elevator_deg"]),
            &["`cx`", "elev_deg", "elevator_deg"],
        ),
        case(
            "a 2-D table given as 1-D is a shape error",
            format!(
                "{}\n[tables.clr]\nrows = {{ name = \"beta_deg\", breakpoints = [0.0, 1.0] }}\ncols = {{ name = \"alpha_deg\", breakpoints = [-10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0] }}\nvalues = [[0.0], [1.0]]\n",
                remove_section("tables.clr")
            ),
            Want::Shape("clr", &[]),
            &["`clr`", "1-D"],
        ),
        case(
            // The aero tables share cx's alpha axis.
            "an axis that differs from the shared one is an axis error",
            mutate("tables.cnp", "40.0, 45.0", "40.0, 46.0"),
            Want::Axis("cnp", "alpha_deg", &[]),
            &["`cnp`", "`cx`"],
        ),
        case(
            "a negative span is an invalid constant",
            mutate("constants", "span_ft = 30.0", "span_ft = -30.0"),
            Want::Exactly(DataError::InvalidConstant {
                name: "span_ft".into(),
                value: -30.0,
                problem: "must be positive".into(),
            }),
            &["span_ft", "-30"],
        ),
        case(
            "a non-positive-definite inertia is rejected",
            mutate(
                "constants",
                "jxz_slug_ft2 = 982.0",
                "jxz_slug_ft2 = 30000.0",
            ),
            Want::InvalidConstant("jxz_slug_ft2"),
            &[],
        ),
        case(
            "an inverted envelope range is rejected",
            mutate(
                "envelope",
                "alpha_deg = [-10.0, 45.0]",
                "alpha_deg = [45.0, -10.0]",
            ),
            Want::InvalidConstant("envelope.alpha_deg"),
            &["alpha_deg"],
        ),
        case(
            "a servo without bandwidth is rejected, named",
            mutate("actuators.aileron_deg", "bandwidth_rps = 20.2", "bandwidth_rps = 0.0"),
            Want::InvalidConstant("actuators.aileron_deg.tau_s"),
            &["actuators.aileron_deg"],
        ),
        case(
            "inverted servo limits are rejected, named",
            mutate("actuators.rudder_deg", "[-30.0, 30.0]", "[30.0, -30.0]"),
            Want::InvalidConstant("actuators.rudder_deg.min"),
            &["actuators.rudder_deg"],
        ),
        case(
            "a servo on an unknown control is a parse error naming it",
            format!("{EMBEDDED_F16_TOML}\n[actuators.flaps_deg]\nbandwidth_rps = 1.0\nrate_limit_dps = 1.0\nlimits_deg = [0.0, 1.0]\n"),
            Want::Parse,
            &["flaps_deg", "elevator_deg"],
        ),
        case(
            "a correction beyond its table is rejected",
            mutate("[corrections.nasa_damping]", "index = 11", "index = 12"),
            Want::Shape("cyp", &[]),
            &["`cyp`", "12"],
        ),
    ];
    for c in &cases {
        check(c);
    }
}

#[test]
fn a_missing_table_is_named() {
    for key in ["cnr", "cx", "thrust_max", "dldr"] {
        let text = remove_section(&format!("tables.{key}"));
        assert!(!text.contains(&format!("[tables.{key}]")));
        let missing = DataError::MissingTable {
            table: key.to_string(),
        };
        let mention = format!("`{key}`");
        let words = [mention.as_str(), "missing"];
        check(&case(
            "a missing table",
            text,
            Want::Exactly(missing),
            &words,
        ));
    }
}

#[test]
fn garbage_is_a_parse_error() {
    for text in [
        "this is not toml {{{",
        "",
        "[meta]\nname = 3\n",
        &EMBEDDED_F16_TOML[..EMBEDDED_F16_TOML.len() / 2],
    ] {
        check(&case("garbage", text.to_string(), Want::Parse, &["parse"]));
    }
}

/// The servos come from the file: `--aircraft-file` can change them, and a file without
/// `[actuators]` has none (asking to fly them is then a typed error, `FlightError::NoActuators`).
#[test]
fn the_servos_are_the_files() {
    use acsim::Aircraft;
    let faster = mutate(
        "actuators.rudder_deg",
        "rate_limit_dps = 120.0",
        "rate_limit_dps = 150.0",
    );
    let f16 = acsim::F16::from_data(std::sync::Arc::new(
        F16Data::from_toml_str(&faster).unwrap(),
    ));
    let rudder = f16.default_actuators()[3].unwrap();
    assert_eq!(rudder.rate_limit_per_s, 150.0);
    assert_eq!(rudder.tau_s, 1.0 / 20.2);
    let none = remove_section("actuators.elevator_deg");
    let none = F16Data::from_toml_str(&none).unwrap();
    assert_eq!(none.actuators[1], None, "no elevator servo");
    assert!(none.actuators[2].is_some());
    let mut text = EMBEDDED_F16_TOML.to_string();
    for c in ["elevator_deg", "aileron_deg", "rudder_deg"] {
        let start = text.find(&format!("\n[actuators.{c}]")).unwrap();
        let end = text[start + 1..]
            .find("\n[")
            .map_or(text.len(), |e| start + 1 + e);
        text.replace_range(start..end, "");
    }
    assert!(F16Data::from_toml_str(&text).unwrap().actuators.is_empty());
}

#[test]
fn a_missing_file_is_an_io_error_naming_the_path() {
    let path = std::path::Path::new("/nonexistent/acsim-test/no-such-aircraft.toml");
    match F16Data::from_file(path) {
        Err(ref e @ DataError::Io { path: ref p, .. }) => {
            assert_eq!(p, &path.display().to_string());
            assert_mentions(e, &["no-such-aircraft.toml"]);
        }
        other => panic!("expected Io, got {other:?}"),
    }
}

#[test]
fn a_file_on_disk_loads_like_the_string() {
    let dir = std::env::temp_dir().join(format!("acsim-data-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("f16.toml");
    std::fs::write(&good, EMBEDDED_F16_TOML).unwrap();
    assert_eq!(F16Data::from_file(&good).unwrap(), *F16Data::embedded());
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        mutate("constants", "span_ft = 30.0", "span_ft = -1.0"),
    )
    .unwrap();
    assert!(matches!(
        F16Data::from_file(&bad),
        Err(DataError::InvalidConstant { .. })
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}
