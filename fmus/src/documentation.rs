//! documentation/index.html of an FMU, generated from its variable table.

use fmi2::{Access, Causality, Slave};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The page: `intro` (HTML), then every variable with its causality, unit, default and description.
pub fn index_html<S: Slave>(intro: &str) -> String {
    let defaults = S::new();
    let mut rows = String::new();
    for (vr, v) in S::variables().iter().enumerate() {
        let start = match (&v.causality, &v.access) {
            (Causality::Output, _) => String::new(),
            (_, Access::Real { get, .. }) => format!("{}", get(&defaults, v.index)),
            (_, Access::Integer { get, .. }) => format!("{}", get(&defaults, v.index)),
            (_, Access::Boolean { get, .. }) => format!("{}", get(&defaults, v.index)),
        };
        rows += &format!(
            "<tr><td>{vr}</td><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.causality,
            v.unit.unwrap_or(""),
            start,
            escape(v.description)
        );
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}</title>\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}td,th{{padding:2px 8px;text-align:left}}\
         tr:nth-child(even){{background:#f4f4f4}}</style></head><body>\n<h1>{id}</h1>\n<p>{desc}</p>\n{intro}\n\
         <h2>Variables</h2>\n<table>\n<tr><th>VR</th><th>name</th><th>causality</th><th>unit</th><th>default</th><th>description</th></tr>\n\
         {rows}</table>\n</body></html>\n",
        id = S::MODEL_IDENTIFIER,
        desc = escape(S::DESCRIPTION),
    )
}
