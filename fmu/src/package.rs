//! Packaging: the `.fmu` archive (a zip with `modelDescription.xml`,
//! `binaries/linux64/<modelIdentifier>.so` and `documentation/index.html`), written with a
//! small stored-zip writer (no compression, fixed timestamps: the same inputs give the same
//! bytes).

use std::io;
use std::path::Path;

use crate::model_description::{Kind, Model};
use crate::serialize::crc32;
use crate::variables::{Causality, Start};

/// One file of an archive.
#[derive(Debug, Clone)]
pub struct Entry<'a> {
    /// Path inside the archive (forward slashes).
    pub name: &'a str,
    /// Contents.
    pub data: &'a [u8],
    /// Unix permission bits.
    pub mode: u32,
}

/// A zip archive of `entries`, uncompressed ("stored").
pub fn zip(entries: &[Entry]) -> io::Result<Vec<u8>> {
    let too_big = || {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            "zip64 is not supported: entry over 4 GiB",
        )
    };
    let mut out = Vec::new();
    let mut central = Vec::new();
    // 1980-01-01 00:00 in MS-DOS format.
    let (time, date) = (0u16, (1 << 5) | 1u16);
    for e in entries {
        let offset = u32::try_from(out.len()).map_err(|_| too_big())?;
        let size = u32::try_from(e.data.len()).map_err(|_| too_big())?;
        let crc = crc32(e.data);
        let name = e.name.as_bytes();
        let common = |v: &mut Vec<u8>| {
            v.extend_from_slice(&20u16.to_le_bytes()); // version needed: 2.0
            v.extend_from_slice(&0u16.to_le_bytes()); // flags
            v.extend_from_slice(&0u16.to_le_bytes()); // method: stored
            v.extend_from_slice(&time.to_le_bytes());
            v.extend_from_slice(&date.to_le_bytes());
            v.extend_from_slice(&crc.to_le_bytes());
            v.extend_from_slice(&size.to_le_bytes());
            v.extend_from_slice(&size.to_le_bytes());
            v.extend_from_slice(&(name.len() as u16).to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes()); // extra length
        };
        out.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        common(&mut out);
        out.extend_from_slice(name);
        out.extend_from_slice(e.data);

        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&0x031eu16.to_le_bytes()); // made by: Unix, spec 3.0
        common(&mut central);
        central.extend_from_slice(&0u16.to_le_bytes()); // comment length
        central.extend_from_slice(&0u16.to_le_bytes()); // disk
        central.extend_from_slice(&0u16.to_le_bytes()); // internal attributes
        central.extend_from_slice(&((0o100000 | e.mode) << 16).to_le_bytes());
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name);
    }
    let cd_offset = u32::try_from(out.len()).map_err(|_| too_big())?;
    let cd_size = central.len() as u32;
    out.extend_from_slice(&central);
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    out.extend_from_slice(&[0; 4]); // disk numbers
    out.extend_from_slice(&(entries.len() as u16).to_le_bytes());
    out.extend_from_slice(&(entries.len() as u16).to_le_bytes());
    out.extend_from_slice(&cd_size.to_le_bytes());
    out.extend_from_slice(&cd_offset.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    Ok(out)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

const AIRCRAFT_ABOUT: &str =
    "Values are in the book's units (declared in modelDescription.xml with their SI \
    factors); angles in rad are displayed in degrees. With <code>initial.trim_at_start</code> \
    on (the default) the aircraft is trimmed wings-level at the initial condition during \
    initialization; inputs the master has not set take the trimmed controls, which are \
    also output as <code>trim.*</code>. The flight ends (fmi2DoStep returns fmi2Discard, \
    fmi2Terminated is true, fmi2LastSuccessfulTime the end time) on ground contact and, if \
    <code>solver.stop_on_envelope_exit</code> is on, on leaving the data envelope.";

const AUTOPILOT_ABOUT: &str = "A discrete controller sampled every <code>sample_time_s</code>. \
    fmi2DoStep(t_k, dt) samples the inputs as set at t_k and computes the commands, which are \
    output from t_k+1 (one sample of computational delay, no direct feedthrough; before the \
    first step the outputs are the trim feed-forward); a step of n samples holds the inputs. The feed-forward is the F-16 trimmed wings-level at <code>trim.*</code>; inputs the \
    master has not set take the trimmed values (measurements) and the trim condition (commands).";

/// `documentation/index.html`: the variable table.
pub fn documentation(m: &Model) -> String {
    let mut rows = String::new();
    for v in &m.variables {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let start = match v.start {
            Start::None => String::new(),
            Start::Real(x) => x.to_string(),
            Start::Integer(x) => x.to_string(),
            Start::Boolean(x) => x.to_string(),
            Start::String(x) => format!("\"{x}\""),
        };
        rows += &format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{causality}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.vr,
            esc(&v.name),
            esc(v.unit.unwrap_or("")),
            esc(&start),
            esc(&v.description)
        );
    }
    let about = match m.kind {
        Kind::Autopilot => AUTOPILOT_ABOUT,
        Kind::F16 | Kind::Transport | Kind::F16Round => AIRCRAFT_ABOUT,
    };
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n\
         <h1>{id} — acsim FMI 2.0 Co-Simulation FMU</h1>\n<p>{desc}</p>\n<p>{about}</p>\n\
         <p>GUID {guid}</p>\n<table border=\"1\">\n<tr><th>vr</th><th>name</th><th>causality</th>\
         <th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        id = m.identifier,
        desc = esc(m.description),
        guid = m.guid,
    )
}

/// Write `<out_dir>/<modelIdentifier>.fmu` for model `m` with the shared library at `lib`.
pub fn write_fmu(m: &Model, lib: &Path, out_dir: &Path) -> io::Result<std::path::PathBuf> {
    let so = std::fs::read(lib)
        .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", lib.display())))?;
    let doc = documentation(m);
    let bin_name = format!("binaries/linux64/{}.so", m.identifier);
    let bytes = zip(&[
        Entry {
            name: "modelDescription.xml",
            data: m.xml.as_bytes(),
            mode: 0o644,
        },
        Entry {
            name: &bin_name,
            data: &so,
            mode: 0o755,
        },
        Entry {
            name: "documentation/index.html",
            data: doc.as_bytes(),
            mode: 0o644,
        },
    ])?;
    std::fs::create_dir_all(out_dir)?;
    let path = out_dir.join(format!("{}.fmu", m.identifier));
    std::fs::write(&path, bytes)?;
    Ok(path)
}
