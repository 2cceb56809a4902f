//! Writing model descriptions with quick-xml: elements from attribute lists, and the parts
//! every FMU of the workspace declares alike (units, log categories).

use crate::status::LOG_CATEGORIES;
use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// A unit: name, base-unit exponents, optional display unit (name, factor).
pub type Unit = (&'static str, &'static [(&'static str, &'static str)], Option<(&'static str, &'static str)>);

fn start<'a>(name: &'a str, attrs: &[(&'a str, &'a str)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, *v));
    }
    e
}

/// `<name a="…"/>`
pub fn element(w: &mut Writer<Vec<u8>>, name: &str, attrs: &[(&str, &str)]) {
    w.write_event(Event::Empty(start(name, attrs))).expect("in-memory write");
}

/// `<name a="…">`
pub fn open(w: &mut Writer<Vec<u8>>, name: &str, attrs: &[(&str, &str)]) {
    w.write_event(Event::Start(start(name, attrs))).expect("in-memory write");
}

/// `</name>`
pub fn close(w: &mut Writer<Vec<u8>>, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name))).expect("in-memory write");
}

/// `<UnitDefinitions>` of these units.
pub fn units(w: &mut Writer<Vec<u8>>, units: &[Unit]) {
    open(w, "UnitDefinitions", &[]);
    for (name, base, display) in units {
        open(w, "Unit", &[("name", name)]);
        if !base.is_empty() {
            element(w, "BaseUnit", base);
        }
        if let Some((d, f)) = display {
            element(w, "DisplayUnit", &[("name", d), ("factor", f)]);
        }
        close(w, "Unit");
    }
    close(w, "UnitDefinitions");
}

/// `<LogCategories>` of [`LOG_CATEGORIES`].
pub fn log_categories(w: &mut Writer<Vec<u8>>) {
    open(w, "LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        element(w, "Category", &[("name", name), ("description", description)]);
    }
    close(w, "LogCategories");
}
