//! `documentation/index.html` of an FMU: its identity, overview and variable table.

use crate::model_description::Model;
use crate::variables::Start;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `documentation/index.html`: the variable table.
pub fn index_html<B>(m: &Model<B>) -> String {
    let mut rows = String::new();
    for v in &m.variables {
        let causality = v.causality.name();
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
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n\
         <h1>{id} — acsim FMI 2.0 Co-Simulation FMU</h1>\n<p>{desc}</p>\n<p>{about}</p>\n\
         <p>GUID {guid}</p>\n<table border=\"1\">\n<tr><th>vr</th><th>name</th><th>causality</th>\
         <th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        id = m.identifier,
        desc = esc(m.description),
        guid = m.guid,
        about = m.about,
    )
}
