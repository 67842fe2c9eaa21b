//! Packaging: the `.fmu` archive (a zip with `modelDescription.xml`,
//! `binaries/linux64/<modelIdentifier>.so` and `documentation/index.html`), written with a
//! small stored-zip writer (no compression, fixed timestamps: the same inputs give the same
//! bytes).

use std::io;
use std::path::Path;

use crate::documentation::index_html;
use crate::model_description::Model;
use crate::serialize::crc32;

/// What goes into an `.fmu`, whatever the model's binding type.
pub trait Packaged: Sync {
    /// `modelIdentifier` (the archive's and the library's stem).
    fn identifier(&self) -> &'static str;
    /// The GUID.
    fn guid(&self) -> &str;
    /// `modelDescription.xml`.
    fn xml(&self) -> &str;
    /// `documentation/index.html`.
    fn documentation(&self) -> String;
}

impl<B: Sync> Packaged for Model<B> {
    fn identifier(&self) -> &'static str {
        self.identifier
    }
    fn guid(&self) -> &str {
        &self.guid
    }
    fn xml(&self) -> &str {
        &self.xml
    }
    fn documentation(&self) -> String {
        index_html(self)
    }
}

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

/// Write `<out_dir>/<modelIdentifier>.fmu` for model `m` with the shared library at `lib`.
pub fn write_fmu(m: &dyn Packaged, lib: &Path, out_dir: &Path) -> io::Result<std::path::PathBuf> {
    let so = std::fs::read(lib)
        .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", lib.display())))?;
    let doc = m.documentation();
    let bin_name = format!("binaries/linux64/{}.so", m.identifier());
    let bytes = zip(&[
        Entry {
            name: "modelDescription.xml",
            data: m.xml().as_bytes(),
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
    let path = out_dir.join(format!("{}.fmu", m.identifier()));
    std::fs::write(&path, bytes)?;
    Ok(path)
}
