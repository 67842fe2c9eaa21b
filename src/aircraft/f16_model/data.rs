//! F-16 data: the aircraft file format (TOML, serde), its validation, and the embedded
//! Stevens & Lewis data set (`data/f16.toml`).

use std::collections::BTreeMap;
use std::sync::{Arc, OnceLock};

use serde::Deserialize;

use crate::error::DataError;
use crate::math::table::{table_error, Axis, Table};
use crate::model::actuator::Actuator;

/// The embedded data file: the book's tables and constants, with provenance comments.
pub const EMBEDDED_F16_TOML: &str = include_str!("../../../data/f16.toml");

/// Documented alternatives to the book's data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum DataVariant {
    /// The book's values (default): reproduce the published check case and trims.
    Book,
    /// NASA's later corrections of two damping cells (Cmq at α = −5°, CYp at α = 45°;
    /// Garza & Morelli, NASA TM-2003-212145), listed in the file's `corrections.nasa_damping`.
    NasaDampingCorrections,
}

// ----- file format (serde) -----

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileMeta {
    name: String,
    #[allow(dead_code)]
    source: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileConstants {
    wing_area_ft2: f64,
    span_ft: f64,
    mean_chord_ft: f64,
    xcg_ref: f64,
    engine_momentum_slug_ft2_ps: f64,
    g_fps2: f64,
    inv_mass_per_slug: f64,
    jx_slug_ft2: f64,
    jy_slug_ft2: f64,
    jz_slug_ft2: f64,
    jxz_slug_ft2: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileRounded {
    c1: f64,
    c2: f64,
    c3: f64,
    c4: f64,
    c5: f64,
    c6: f64,
    c7: f64,
    c8: f64,
    c9: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileAtmosphere {
    rho0_slug_per_ft3: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileEnvelope {
    alpha_deg: [f64; 2],
    beta_deg: [f64; 2],
    throttle: [f64; 2],
    elevator_deg: [f64; 2],
    aileron_deg: [f64; 2],
    rudder_deg: [f64; 2],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileAxis {
    name: String,
    breakpoints: Vec<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum FileValues {
    OneD(Vec<f64>),
    TwoD(Vec<Vec<f64>>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileTable {
    #[allow(dead_code)]
    description: Option<String>,
    rows: Option<FileAxis>,
    cols: FileAxis,
    values: FileValues,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileCorrection {
    table: String,
    index: usize,
    value: f64,
    #[allow(dead_code)]
    note: Option<String>,
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct FileCorrections {
    #[serde(default)]
    nasa_damping: Vec<FileCorrection>,
}

/// One surface servo: the lag `bandwidth/(s + bandwidth)` with rate and position limits.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileActuator {
    bandwidth_rps: f64,
    rate_limit_dps: f64,
    limits_deg: [f64; 2],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct F16File {
    meta: FileMeta,
    constants: FileConstants,
    inertia_published_rounded: FileRounded,
    atmosphere: FileAtmosphere,
    envelope: FileEnvelope,
    tables: BTreeMap<String, FileTable>,
    #[serde(default)]
    corrections: FileCorrections,
    #[serde(default)]
    actuators: BTreeMap<String, FileActuator>,
}

// ----- validated data -----

/// Geometry, mass and inertia constants of the F-16 (book units).
#[derive(Debug, Clone, PartialEq)]
pub struct F16Constants {
    /// Wing area S, ft².
    pub wing_area_ft2: f64,
    /// Span b, ft.
    pub span_ft: f64,
    /// Mean aerodynamic chord c̄, ft.
    pub mean_chord_ft: f64,
    /// Reference c.g. position of the moment data, fraction of c̄.
    pub xcg_ref: f64,
    /// Engine angular momentum HX along body x, slug·ft²/s.
    pub engine_momentum_slug_ft2_ps: f64,
    /// Gravity, ft/s².
    pub g_fps2: f64,
    /// 1/mass, 1/slug.
    pub inv_mass_per_slug: f64,
    /// Roll inertia Jx, slug·ft².
    pub jx_slug_ft2: f64,
    /// Pitch inertia Jy, slug·ft².
    pub jy_slug_ft2: f64,
    /// Yaw inertia Jz, slug·ft².
    pub jz_slug_ft2: f64,
    /// Product of inertia Jxz (book sign convention), slug·ft².
    pub jxz_slug_ft2: f64,
    /// The listing's rounded moment constants c1..c9.
    pub c_published_rounded: [f64; 9],
    /// Sea-level air density, slug/ft³.
    pub rho0_slug_per_ft3: f64,
    /// c̄ / b, derived (the yawing-moment c.g. transfer uses it on every evaluation).
    pub(crate) chord_over_span: f64,
}

/// The data envelope limits `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct F16EnvelopeData {
    /// Angle of attack, deg.
    pub alpha_deg: [f64; 2],
    /// Sideslip, deg.
    pub beta_deg: [f64; 2],
    /// Throttle, 0..1.
    pub throttle: [f64; 2],
    /// Elevator, deg.
    pub elevator_deg: [f64; 2],
    /// Aileron, deg.
    pub aileron_deg: [f64; 2],
    /// Rudder, deg.
    pub rudder_deg: [f64; 2],
}

/// The complete, validated F-16 data set: constants and all lookup tables.
///
/// Construct with [`F16Data::embedded`] (the book's data), [`F16Data::from_toml_str`] or
/// [`F16Data::from_file`].
#[derive(Debug, Clone, PartialEq)]
pub struct F16Data {
    /// Display name from the file.
    pub name: String,
    /// Constants.
    pub constants: F16Constants,
    /// Data envelope.
    pub envelope: F16EnvelopeData,
    /// CX(elevator, α).
    pub cx: Table,
    /// CZ0(α).
    pub cz0: Table,
    /// CM(elevator, α).
    pub cm: Table,
    /// CL(|β|, α).
    pub cl: Table,
    /// CN(|β|, α).
    pub cn: Table,
    /// DLDA(β, α).
    pub dlda: Table,
    /// DLDR(β, α).
    pub dldr: Table,
    /// DNDA(β, α).
    pub dnda: Table,
    /// DNDR(β, α).
    pub dndr: Table,
    /// Damping derivatives (α) in the book's order [`DAMPING_NAMES`].
    pub damping: [Table; 9],
    /// Idle thrust (Mach, altitude), lbf.
    pub thrust_idle: Table,
    /// Military thrust (Mach, altitude), lbf.
    pub thrust_mil: Table,
    /// Maximum thrust (Mach, altitude), lbf.
    pub thrust_max: Table,
    corrections: Vec<(usize, usize, f64)>,
    /// The surface servos in control order (throttle, elevator, aileron, rudder; `None`:
    /// no servo on that channel, the throttle never has one), from the file's `[actuators]`;
    /// empty when the file has none.
    pub actuators: Vec<Option<Actuator>>,
}

/// The controls that can have a servo, in control order after the throttle.
pub const SERVO_CONTROLS: [&str; 3] = ["elevator_deg", "aileron_deg", "rudder_deg"];

/// Keys of the nine damping tables, in the book's `DAMP` order D(1)..D(9).
pub const DAMPING_NAMES: [&str; 9] = [
    "cxq", "cyr", "cyp", "czq", "clr", "clp", "cmq", "cnr", "cnp",
];

impl F16Data {
    /// The embedded Stevens & Lewis data (parsed once per process, then shared).
    pub fn embedded() -> Arc<F16Data> {
        static DATA: OnceLock<Arc<F16Data>> = OnceLock::new();
        DATA.get_or_init(|| {
            Arc::new(
                F16Data::from_toml_str(EMBEDDED_F16_TOML)
                    .expect("the embedded F-16 data is validated by the test suite"),
            )
        })
        .clone()
    }

    /// Read and validate an aircraft file.
    pub fn from_file(path: &std::path::Path) -> Result<F16Data, DataError> {
        let text = std::fs::read_to_string(path).map_err(|e| DataError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        F16Data::from_toml_str(&text)
    }

    /// Parse and validate aircraft data in the TOML format of `data/f16.toml`.
    pub fn from_toml_str(text: &str) -> Result<F16Data, DataError> {
        let file: F16File = crate::error::parse_toml(text)?;
        build(file)
    }

    /// A copy with a documented data variant applied.
    pub fn with_variant(&self, variant: DataVariant) -> F16Data {
        let mut d = self.clone();
        if variant == DataVariant::NasaDampingCorrections {
            for &(table, index, value) in &self.corrections {
                if let Some(v) = d.damping[table].value_mut(0, index) {
                    *v = value;
                }
            }
        }
        d
    }

    /// The tables by key, in file order (for tests and documentation).
    pub fn tables(&self) -> Vec<(&'static str, &Table)> {
        let mut v: Vec<(&'static str, &Table)> = vec![
            ("cx", &self.cx),
            ("cz0", &self.cz0),
            ("cm", &self.cm),
            ("cl", &self.cl),
            ("cn", &self.cn),
            ("dlda", &self.dlda),
            ("dldr", &self.dldr),
            ("dnda", &self.dnda),
            ("dndr", &self.dndr),
        ];
        v.extend(DAMPING_NAMES.iter().copied().zip(self.damping.iter()));
        v.push(("thrust_idle", &self.thrust_idle));
        v.push(("thrust_mil", &self.thrust_mil));
        v.push(("thrust_max", &self.thrust_max));
        v
    }
}

fn finite(location: &str, value: f64) -> Result<f64, DataError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DataError::NonFinite {
            location: location.to_string(),
            value,
        })
    }
}

fn positive(name: &str, value: f64) -> Result<f64, DataError> {
    finite(&format!("constants.{name}"), value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(DataError::InvalidConstant {
            name: name.to_string(),
            value,
            problem: "must be positive".into(),
        })
    }
}

fn range(name: &str, r: [f64; 2]) -> Result<[f64; 2], DataError> {
    finite(&format!("envelope.{name}[0]"), r[0])?;
    finite(&format!("envelope.{name}[1]"), r[1])?;
    if r[0] < r[1] {
        Ok(r)
    } else {
        Err(DataError::InvalidConstant {
            name: format!("envelope.{name}"),
            value: r[0],
            problem: format!("lower limit must be below the upper limit {}", r[1]),
        })
    }
}

fn axis(table: &str, a: FileAxis) -> Result<Axis, DataError> {
    Axis::new(a.breakpoints).map_err(|problem| DataError::Axis {
        table: table.to_string(),
        axis: a.name,
        problem,
    })
}

/// Take table `key`, check its dimension and axis names, build it.
fn take_table(
    tables: &mut BTreeMap<String, FileTable>,
    key: &str,
    row_axis: Option<&str>,
    col_axis: &str,
) -> Result<Table, DataError> {
    let t = tables.remove(key).ok_or_else(|| DataError::MissingTable {
        table: key.to_string(),
    })?;
    let axis_name_err = |which: &str, want: &str, got: &str| DataError::Axis {
        table: key.to_string(),
        axis: got.to_string(),
        problem: format!("the {which} axis must be `{want}`"),
    };
    if t.cols.name != col_axis {
        return Err(axis_name_err("column", col_axis, &t.cols.name));
    }
    // Non-finite cells are reported with their location, before any shape check.
    let bad_cell = match &t.values {
        FileValues::OneD(v) => v
            .iter()
            .position(|x| !x.is_finite())
            .map(|j| (format!("{key}[{j}]"), v[j])),
        FileValues::TwoD(rows) => rows.iter().enumerate().find_map(|(i, r)| {
            r.iter()
                .position(|x| !x.is_finite())
                .map(|j| (format!("{key}[{i}][{j}]"), r[j]))
        }),
    };
    if let Some((location, value)) = bad_cell {
        return Err(DataError::NonFinite { location, value });
    }
    match (row_axis, t.rows, t.values) {
        (None, None, FileValues::OneD(v)) => {
            let cols = axis(key, t.cols)?;
            Table::new_1d(cols, v).map_err(|p| table_error(key, p))
        }
        (Some(want), Some(rows), FileValues::TwoD(v)) => {
            if rows.name != want {
                return Err(axis_name_err("row", want, &rows.name));
            }
            let rows = axis(key, rows)?;
            let cols = axis(key, t.cols)?;
            Table::new_2d(rows, cols, &v).map_err(|p| table_error(key, p))
        }
        (None, _, _) => Err(table_error(
            key,
            "must be 1-D: a `cols` axis and a flat list of values".into(),
        )),
        (Some(_), _, _) => Err(table_error(
            key,
            "must be 2-D: `rows` and `cols` axes and a list of rows".into(),
        )),
    }
}

/// Require `t`'s axis to equal the reference axis, so the model can locate the argument once.
fn same_axis(
    key: &str,
    which: &str,
    a: &Axis,
    reference: &Axis,
    ref_key: &str,
) -> Result<(), DataError> {
    if a == reference {
        Ok(())
    } else {
        Err(DataError::Axis {
            table: key.to_string(),
            axis: which.to_string(),
            problem: format!("breakpoints must equal those of table `{ref_key}` (shared axis)"),
        })
    }
}

fn build(f: F16File) -> Result<F16Data, DataError> {
    let c = &f.constants;
    let r = &f.inertia_published_rounded;
    let rounded = [r.c1, r.c2, r.c3, r.c4, r.c5, r.c6, r.c7, r.c8, r.c9];
    for (i, v) in rounded.iter().enumerate() {
        finite(&format!("inertia_published_rounded.c{}", i + 1), *v)?;
    }
    let constants = F16Constants {
        wing_area_ft2: positive("wing_area_ft2", c.wing_area_ft2)?,
        span_ft: positive("span_ft", c.span_ft)?,
        mean_chord_ft: positive("mean_chord_ft", c.mean_chord_ft)?,
        xcg_ref: finite("constants.xcg_ref", c.xcg_ref)?,
        engine_momentum_slug_ft2_ps: finite(
            "constants.engine_momentum_slug_ft2_ps",
            c.engine_momentum_slug_ft2_ps,
        )?,
        g_fps2: positive("g_fps2", c.g_fps2)?,
        inv_mass_per_slug: positive("inv_mass_per_slug", c.inv_mass_per_slug)?,
        jx_slug_ft2: positive("jx_slug_ft2", c.jx_slug_ft2)?,
        jy_slug_ft2: positive("jy_slug_ft2", c.jy_slug_ft2)?,
        jz_slug_ft2: positive("jz_slug_ft2", c.jz_slug_ft2)?,
        jxz_slug_ft2: finite("constants.jxz_slug_ft2", c.jxz_slug_ft2)?,
        c_published_rounded: rounded,
        rho0_slug_per_ft3: positive("rho0_slug_per_ft3", f.atmosphere.rho0_slug_per_ft3)?,
        chord_over_span: c.mean_chord_ft / c.span_ft,
    };
    if c.jx_slug_ft2 * c.jz_slug_ft2 <= c.jxz_slug_ft2 * c.jxz_slug_ft2 {
        return Err(DataError::InvalidConstant {
            name: "jxz_slug_ft2".into(),
            value: c.jxz_slug_ft2,
            problem: "the inertia matrix must be positive definite (Jx Jz > Jxz²)".into(),
        });
    }
    let e = &f.envelope;
    let envelope = F16EnvelopeData {
        alpha_deg: range("alpha_deg", e.alpha_deg)?,
        beta_deg: range("beta_deg", e.beta_deg)?,
        throttle: range("throttle", e.throttle)?,
        elevator_deg: range("elevator_deg", e.elevator_deg)?,
        aileron_deg: range("aileron_deg", e.aileron_deg)?,
        rudder_deg: range("rudder_deg", e.rudder_deg)?,
    };

    let mut t = f.tables;
    let cx = take_table(&mut t, "cx", Some("elevator_deg"), "alpha_deg")?;
    let cz0 = take_table(&mut t, "cz0", None, "alpha_deg")?;
    let cm = take_table(&mut t, "cm", Some("elevator_deg"), "alpha_deg")?;
    let cl = take_table(&mut t, "cl", Some("abs_beta_deg"), "alpha_deg")?;
    let cn = take_table(&mut t, "cn", Some("abs_beta_deg"), "alpha_deg")?;
    let dlda = take_table(&mut t, "dlda", Some("beta_deg"), "alpha_deg")?;
    let dldr = take_table(&mut t, "dldr", Some("beta_deg"), "alpha_deg")?;
    let dnda = take_table(&mut t, "dnda", Some("beta_deg"), "alpha_deg")?;
    let dndr = take_table(&mut t, "dndr", Some("beta_deg"), "alpha_deg")?;
    let mut damping = Vec::with_capacity(9);
    for key in DAMPING_NAMES {
        damping.push(take_table(&mut t, key, None, "alpha_deg")?);
    }
    let damping: [Table; 9] = damping.try_into().expect("nine damping tables");
    let thrust_idle = take_table(&mut t, "thrust_idle", Some("mach"), "alt_ft")?;
    let thrust_mil = take_table(&mut t, "thrust_mil", Some("mach"), "alt_ft")?;
    let thrust_max = take_table(&mut t, "thrust_max", Some("mach"), "alt_ft")?;
    if let Some(extra) = t.keys().next() {
        return Err(DataError::Shape {
            table: extra.clone(),
            problem: "unknown table for the F-16 model".into(),
        });
    }

    // Shared axes: α is located once for all aerodynamic tables, and so on.
    let alpha = cx.cols();
    for (key, tab) in [
        ("cz0", &cz0),
        ("cm", &cm),
        ("cl", &cl),
        ("cn", &cn),
        ("dlda", &dlda),
    ]
    .into_iter()
    .chain([("dldr", &dldr), ("dnda", &dnda), ("dndr", &dndr)])
    .chain(DAMPING_NAMES.iter().copied().zip(damping.iter()))
    {
        same_axis(key, "alpha_deg", tab.cols(), alpha, "cx")?;
    }
    let rows = |t: &Table| t.rows().expect("2-D table").clone();
    same_axis("cm", "elevator_deg", &rows(&cm), &rows(&cx), "cx")?;
    same_axis("cn", "abs_beta_deg", &rows(&cn), &rows(&cl), "cl")?;
    for (key, tab) in [("dldr", &dldr), ("dnda", &dnda), ("dndr", &dndr)] {
        same_axis(key, "beta_deg", &rows(tab), &rows(&dlda), "dlda")?;
    }
    for (key, tab) in [("thrust_mil", &thrust_mil), ("thrust_max", &thrust_max)] {
        same_axis(key, "mach", &rows(tab), &rows(&thrust_idle), "thrust_idle")?;
        same_axis(key, "alt_ft", tab.cols(), thrust_idle.cols(), "thrust_idle")?;
    }

    let mut corrections = Vec::new();
    for corr in f.corrections.nasa_damping {
        let table = DAMPING_NAMES
            .iter()
            .position(|n| *n == corr.table)
            .ok_or_else(|| DataError::MissingTable {
                table: format!("{} (named by corrections.nasa_damping)", corr.table),
            })?;
        if corr.index >= damping[table].cols().len() {
            return Err(table_error(
                &corr.table,
                format!("correction index {} is beyond the table", corr.index),
            ));
        }
        finite(
            &format!("corrections.nasa_damping.{}", corr.table),
            corr.value,
        )?;
        corrections.push((table, corr.index, corr.value));
    }

    Ok(F16Data {
        name: f.meta.name,
        constants,
        envelope,
        cx,
        cz0,
        cm,
        cl,
        cn,
        dlda,
        dldr,
        dnda,
        dndr,
        damping,
        thrust_idle,
        thrust_mil,
        thrust_max,
        corrections,
        actuators: servos(f.actuators)?,
    })
}

/// The `[actuators]` section in control order (Sec. 4.5's servos: τ = 1/bandwidth).
fn servos(mut file: BTreeMap<String, FileActuator>) -> Result<Vec<Option<Actuator>>, DataError> {
    if file.is_empty() {
        return Ok(Vec::new());
    }
    let mut out = vec![None];
    for control in SERVO_CONTROLS {
        let Some(a) = file.remove(control) else {
            out.push(None);
            continue;
        };
        let named = |e: DataError| match e {
            DataError::InvalidConstant {
                name,
                value,
                problem,
            } => DataError::InvalidConstant {
                name: format!("actuators.{control}.{name}"),
                value,
                problem,
            },
            other => other,
        };
        let bw = finite(
            &format!("actuators.{control}.bandwidth_rps"),
            a.bandwidth_rps,
        )?;
        let servo = Actuator::new(1.0 / bw, a.rate_limit_dps, a.limits_deg[0], a.limits_deg[1])
            .map_err(named)?;
        out.push(Some(servo));
    }
    if let Some(extra) = file.keys().next() {
        return Err(DataError::Parse {
            message: format!(
                "actuators: unknown control `{extra}` (expected {})",
                SERVO_CONTROLS.join(", ")
            ),
        });
    }
    Ok(out)
}
