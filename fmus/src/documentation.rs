//! documentation/index.html of an FMU, generated from its variable table.

use fmi2::{Access, Causality, Num, Slave, Variable};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The interfaces the FMU offers, as its modelDescription.xml declares them.
fn interfaces<S: Slave>() -> &'static str {
    if S::MODEL_EXCHANGE.is_some() {
        "Co-Simulation and Model Exchange"
    } else {
        "Co-Simulation only (its Model Exchange functions exist and answer with an error)"
    }
}

/// What a settable row may be set to, as the XML declares it: `[min, max]` (a side without a
/// bound is open), or an enumeration's items one per line.
fn allowed<S>(v: &Variable<S>) -> String {
    if let Some(e) = v.enumeration {
        let items: Vec<String> = e
            .items
            .iter()
            .map(|i| {
                format!(
                    "{} = <code>{}</code>: {}",
                    i.value,
                    escape(i.name),
                    escape(i.description)
                )
            })
            .collect();
        return items.join("<br>");
    }
    let bound = |b: Option<f64>, none: &str| b.map_or(none.to_string(), |x| Num(x).to_string());
    match (v.causality, v.min, v.max) {
        (Causality::Output | Causality::Local, ..) | (_, None, None) => String::new(),
        (_, lo, hi) => format!("[{}, {}]", bound(lo, "−∞"), bound(hi, "∞")),
    }
}

/// The page: the interfaces, `intro` (HTML), then every variable with its causality, unit,
/// default, the values it may be set to and description.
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
            "<tr><td>{vr}</td><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.causality,
            v.unit.unwrap_or(""),
            start,
            allowed(v),
            escape(v.description)
        );
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}</title>\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}td,th{{padding:2px 8px;text-align:left}}\
         tr:nth-child(even){{background:#f4f4f4}}</style></head><body>\n<h1>{id}</h1>\n<p>{desc}</p>\n<p><b>Interfaces:</b> {interfaces}.</p>\n{intro}\n\
         <h2>Variables</h2>\n<table>\n<tr><th>VR</th><th>name</th><th>causality</th><th>unit</th><th>default</th><th>allowed</th><th>description</th></tr>\n\
         {rows}</table>\n</body></html>\n",
        id = S::MODEL_IDENTIFIER,
        desc = escape(S::DESCRIPTION),
        interfaces = interfaces::<S>(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{StewartPlatform, StewartPlatformController, StewartPlatformPlant};

    /// The page says what modelDescription.xml declares: ME beside CS for the closed loop and the
    /// plant, CS alone for the controller; and no intro contradicts it.
    #[test]
    fn the_page_names_the_interfaces_the_model_description_declares() {
        for (page, xml, intro) in [
            (
                index_html::<StewartPlatform>(include_str!("stewart_platform.html")),
                fmi2::model_description::<StewartPlatform>(),
                include_str!("stewart_platform.html"),
            ),
            (
                index_html::<StewartPlatformPlant>(include_str!("plant.html")),
                fmi2::model_description::<StewartPlatformPlant>(),
                include_str!("plant.html"),
            ),
            (
                index_html::<StewartPlatformController>(include_str!("controller.html")),
                fmi2::model_description::<StewartPlatformController>(),
                include_str!("controller.html"),
            ),
        ] {
            let me = xml.contains("<ModelExchange");
            assert!(xml.contains("<CoSimulation"));
            let line = if me {
                "<b>Interfaces:</b> Co-Simulation and Model Exchange."
            } else {
                "<b>Interfaces:</b> Co-Simulation only"
            };
            assert!(page.contains(line), "{line} missing");
            assert!(!intro.contains("Co-Simulation only") && !intro.contains("only Co-Simulation"));
            assert_eq!(intro.contains("Model Exchange"), me);
        }
    }

    /// Each settable row shows what it may be set to: its range, or its enumeration's items.
    #[test]
    fn the_page_shows_every_range_and_every_item() {
        let page = index_html::<StewartPlatform>("");
        for v in StewartPlatform::variables() {
            let row = page
                .lines()
                .find(|l| l.contains(&format!("<code>{}</code>", escape(v.name))))
                .unwrap_or_else(|| panic!("{} is not on the page", v.name));
            match (v.enumeration, v.min, v.max) {
                (Some(e), ..) => {
                    for i in e.items {
                        assert!(row.contains(&format!("{} = <code>{}</code>", i.value, i.name)));
                    }
                }
                (None, Some(lo), Some(hi)) if v.causality != Causality::Output => {
                    assert!(
                        row.contains(&format!("[{}, {}]", Num(lo), Num(hi))),
                        "{row}"
                    );
                }
                _ => {}
            }
        }
        assert!(page.contains("<td>[1e-12, 1e6]</td><td>Platform mass</td>"));
    }
}
