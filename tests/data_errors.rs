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

fn load_err(text: &str) -> DataError {
    match F16Data::from_toml_str(text) {
        Ok(_) => panic!("the mutated file was accepted"),
        Err(e) => e,
    }
}

fn assert_mentions(e: &DataError, words: &[&str]) {
    let msg = e.to_string();
    for w in words {
        assert!(msg.contains(w), "`{msg}` does not mention `{w}`");
    }
}

#[test]
fn the_embedded_files_load() {
    let d = F16Data::from_toml_str(EMBEDDED_F16_TOML).unwrap();
    assert_eq!(d, *F16Data::embedded());
    TransportData::from_toml_str(EMBEDDED_TRANSPORT_TOML).unwrap();
}

#[test]
fn a_row_with_a_missing_value_is_a_shape_error() {
    let text = mutate("tables.cx", "[-0.099, -0.081,", "[-0.081,");
    let e = load_err(&text);
    match &e {
        DataError::Shape { table, problem } => {
            assert_eq!(table, "cx");
            assert!(
                problem.contains("row 0") && problem.contains("11"),
                "{problem}"
            );
        }
        other => panic!("expected Shape, got {other:?}"),
    }
    assert_mentions(&e, &["`cx`", "row 0"]);
}

#[test]
fn a_missing_row_is_a_shape_error() {
    let text = mutate(
        "tables.dnda",
        "values = [\n  [",
        "values = [\n  [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0],\n  [",
    );
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Shape { table, .. } if table == "dnda"),
        "{e:?}"
    );
    assert_mentions(&e, &["`dnda`", "8 rows"]);
}

#[test]
fn non_monotonic_breakpoints_are_an_axis_error() {
    let text = mutate("tables.cm", "5.0, 10.0, 15.0", "10.0, 5.0, 15.0");
    let e = load_err(&text);
    match &e {
        DataError::Axis {
            table,
            axis,
            problem,
        } => {
            assert_eq!(table, "cm");
            assert_eq!(axis, "alpha_deg");
            assert!(problem.contains("increasing"), "{problem}");
        }
        other => panic!("expected Axis, got {other:?}"),
    }
    assert_mentions(&e, &["`cm`", "alpha_deg", "increasing"]);
}

#[test]
fn a_repeated_breakpoint_is_an_axis_error() {
    let text = mutate("tables.thrust_mil", "0.4, 0.6", "0.4, 0.4");
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Axis { table, axis, .. } if table == "thrust_mil" && axis == "mach"),
        "{e:?}"
    );
    assert_mentions(&e, &["`thrust_mil`", "mach"]);
}

#[test]
fn nan_in_a_table_is_a_non_finite_error_naming_the_cell() {
    // dndr row 2, column 2 (TOML has `nan`). DataError::NonFinite documents its location as a
    // table cell such as `cx[2][5]`.
    let text = mutate(
        "tables.dndr",
        "[-0.037, -0.041, -0.038,",
        "[-0.037, -0.041, nan,",
    );
    let e = load_err(&text);
    match &e {
        DataError::NonFinite { location, value } => {
            assert!(value.is_nan());
            assert_eq!(location, "dndr[2][2]");
        }
        other => panic!("expected NonFinite naming dndr[2][2], got {other:?}"),
    }
    assert_mentions(&e, &["dndr[2][2]"]);
}

#[test]
fn infinity_in_a_1d_table_is_a_non_finite_error() {
    let text = mutate("tables.cz0", "values = [0.77,", "values = [inf,");
    let e = load_err(&text);
    match &e {
        DataError::NonFinite { location, value } => {
            assert_eq!(*value, f64::INFINITY);
            assert_eq!(location, "cz0[0]");
        }
        other => panic!("expected NonFinite naming cz0[0], got {other:?}"),
    }
    assert_mentions(&e, &["cz0"]);
}

#[test]
fn nan_in_a_breakpoint_is_an_axis_error() {
    let text = mutate("tables.dlda", "-30.0, -20.0", "nan, -20.0");
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Axis { table, axis, .. } if table == "dlda" && axis == "beta_deg"),
        "{e:?}"
    );
    assert_mentions(&e, &["`dlda`", "beta_deg"]);
}

#[test]
fn nan_in_a_constant_is_a_non_finite_error() {
    let text = mutate("constants", "span_ft = 30.0", "span_ft = nan");
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::NonFinite { location, .. } if location == "constants.span_ft"),
        "{e:?}"
    );
    assert_mentions(&e, &["span_ft"]);
}

#[test]
fn a_missing_table_is_named() {
    for key in ["cnr", "cx", "thrust_max", "dldr"] {
        let text = remove_section(&format!("tables.{key}"));
        assert!(!text.contains(&format!("[tables.{key}]")));
        let e = load_err(&text);
        assert_eq!(
            e,
            DataError::MissingTable {
                table: key.to_string()
            }
        );
        assert_mentions(&e, &[&format!("`{key}`"), "missing"]);
    }
}

#[test]
fn an_unknown_table_is_named() {
    let text = format!(
        "{EMBEDDED_F16_TOML}\n[tables.cy_extra]\ncols = {{ name = \"alpha_deg\", breakpoints = [0.0, 1.0] }}\nvalues = [0.0, 1.0]\n"
    );
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Shape { table, .. } if table == "cy_extra"),
        "{e:?}"
    );
    assert_mentions(&e, &["cy_extra"]);
}

#[test]
fn garbage_is_a_parse_error() {
    for text in [
        "this is not toml {{{",
        "",
        "[meta]\nname = 3\n",
        &EMBEDDED_F16_TOML[..EMBEDDED_F16_TOML.len() / 2],
    ] {
        let e = load_err(text);
        assert!(matches!(e, DataError::Parse { .. }), "{e:?}");
        assert_mentions(&e, &["parse"]);
    }
}

#[test]
fn an_unknown_field_is_a_parse_error_naming_it() {
    let text = mutate(
        "constants",
        "span_ft = 30.0",
        "span_ft = 30.0\nspan_m = 9.144",
    );
    let e = load_err(&text);
    assert!(matches!(e, DataError::Parse { .. }), "{e:?}");
    assert_mentions(&e, &["span_m"]);
}

#[test]
fn a_wrong_axis_name_is_an_axis_error() {
    let text = mutate(
        "tables.cx",
        "name = \"elevator_deg\"",
        "name = \"elev_deg\"",
    );
    let e = load_err(&text);
    match &e {
        DataError::Axis {
            table,
            axis,
            problem,
        } => {
            assert_eq!(table, "cx");
            assert_eq!(axis, "elev_deg");
            assert!(problem.contains("elevator_deg"), "{problem}");
        }
        other => panic!("expected Axis, got {other:?}"),
    }
    assert_mentions(&e, &["`cx`", "elev_deg", "elevator_deg"]);
}

#[test]
fn a_2d_table_given_as_1d_is_a_shape_error() {
    let text = remove_section("tables.clr");
    let text = format!(
        "{text}\n[tables.clr]\nrows = {{ name = \"beta_deg\", breakpoints = [0.0, 1.0] }}\ncols = {{ name = \"alpha_deg\", breakpoints = [-10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0] }}\nvalues = [[0.0], [1.0]]\n"
    );
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Shape { table, .. } if table == "clr"),
        "{e:?}"
    );
    assert_mentions(&e, &["`clr`", "1-D"]);
}

#[test]
fn an_axis_that_differs_from_the_shared_one_is_an_axis_error() {
    // The aero tables share cx's alpha axis.
    let text = mutate("tables.cnp", "40.0, 45.0", "40.0, 46.0");
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Axis { table, axis, .. } if table == "cnp" && axis == "alpha_deg"),
        "{e:?}"
    );
    assert_mentions(&e, &["`cnp`", "`cx`"]);
}

#[test]
fn a_negative_span_is_an_invalid_constant() {
    let text = mutate("constants", "span_ft = 30.0", "span_ft = -30.0");
    let e = load_err(&text);
    assert_eq!(
        e,
        DataError::InvalidConstant {
            name: "span_ft".into(),
            value: -30.0,
            problem: "must be positive".into()
        }
    );
    assert_mentions(&e, &["span_ft", "-30"]);
}

#[test]
fn a_non_positive_definite_inertia_is_rejected() {
    let text = mutate(
        "constants",
        "jxz_slug_ft2 = 982.0",
        "jxz_slug_ft2 = 30000.0",
    );
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::InvalidConstant { name, .. } if name == "jxz_slug_ft2"),
        "{e:?}"
    );
}

#[test]
fn an_inverted_envelope_range_is_rejected() {
    let text = mutate(
        "envelope",
        "alpha_deg = [-10.0, 45.0]",
        "alpha_deg = [45.0, -10.0]",
    );
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::InvalidConstant { name, .. } if name == "envelope.alpha_deg"),
        "{e:?}"
    );
    assert_mentions(&e, &["alpha_deg"]);
}

#[test]
fn a_correction_beyond_its_table_is_rejected() {
    let text = mutate("[corrections.nasa_damping]", "index = 11", "index = 12");
    let e = load_err(&text);
    assert!(
        matches!(&e, DataError::Shape { table, .. } if table == "cyp"),
        "{e:?}"
    );
    assert_mentions(&e, &["`cyp`", "12"]);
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
