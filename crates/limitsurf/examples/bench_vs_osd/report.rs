//! Rows and tables, printed as Markdown or gathered into one JSON object.
//!
//! Every comparison is one [`Row`] with the same JSON shape in every section:
//! `phase`, `limitsurf_seconds`, `opensubdiv_seconds`, `ratio_limitsurf_over_osd_time`
//! (null where a side has no figure), `measures`, an optional `note` (e.g. which
//! OpenSubdiv method stands in where it has no counterpart), and the section's own
//! fields. In Markdown each [`Table`] is one table; notes become numbered footnotes so
//! a long note shared by many rows is printed once.

use super::args::Section;
use serde_json::{json, Map, Value};

pub struct Row {
    pub phase: String,
    /// What each side times, "limitsurf | OpenSubdiv".
    pub measures: String,
    pub ours: Option<f64>,
    pub theirs: Option<f64>,
    pub note: Option<String>,
    /// Markdown cells of the table's extra columns, in order.
    pub cells: Vec<String>,
    /// JSON fields beyond the common ones.
    pub fields: Map<String, Value>,
}

impl Row {
    pub fn new(phase: impl Into<String>, ours: Option<f64>, theirs: Option<f64>) -> Row {
        Row {
            phase: phase.into(),
            measures: String::new(),
            ours,
            theirs,
            note: None,
            cells: Vec::new(),
            fields: Map::new(),
        }
    }

    pub fn measures(mut self, s: impl Into<String>) -> Row {
        self.measures = s.into();
        self
    }

    pub fn note(mut self, s: impl Into<String>) -> Row {
        self.note = Some(s.into());
        self
    }

    pub fn cell(mut self, s: impl Into<String>) -> Row {
        self.cells.push(s.into());
        self
    }

    pub fn field(mut self, key: &str, value: impl Into<Value>) -> Row {
        self.fields.insert(key.to_string(), value.into());
        self
    }

    pub fn ratio(&self) -> Option<f64> {
        self.ours.zip(self.theirs).map(|(a, b)| a / b)
    }

    fn json(&self, section: Section) -> Value {
        let mut o = Map::new();
        o.insert("section".into(), section.name().into());
        o.insert("phase".into(), self.phase.clone().into());
        o.insert("measures".into(), self.measures.clone().into());
        o.insert("limitsurf_seconds".into(), json!(self.ours));
        o.insert("opensubdiv_seconds".into(), json!(self.theirs));
        o.insert("ratio_limitsurf_over_osd_time".into(), json!(self.ratio()));
        if let Some(n) = &self.note {
            o.insert("note".into(), n.clone().into());
        }
        o.extend(self.fields.clone());
        Value::Object(o)
    }
}

pub struct Table {
    pub section: Section,
    pub title: String,
    /// Paragraphs printed before the table.
    pub intro: Vec<String>,
    /// Headers of the extra columns (after phase, seconds and ratio).
    pub columns: Vec<String>,
    pub rows: Vec<Row>,
    /// Lines printed after the table (and kept in the JSON).
    pub notes: Vec<String>,
}

impl Table {
    pub fn new(section: Section, title: impl Into<String>) -> Table {
        Table {
            section,
            title: title.into(),
            intro: Vec::new(),
            columns: Vec::new(),
            rows: Vec::new(),
            notes: Vec::new(),
        }
    }
}

/// Seconds, or a dash.
pub fn secs(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |s| format!("{s:.4}"))
}

pub fn fixed(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "—".to_string(), |v| format!("{v:.digits$}"))
}

pub fn print_markdown(t: &Table) {
    println!("## {}", t.title);
    println!();
    for p in &t.intro {
        println!("{p}");
        println!();
    }
    let mut footnotes: Vec<&str> = Vec::new();
    for r in &t.rows {
        if let Some(n) = &r.note {
            if !footnotes.contains(&n.as_str()) {
                footnotes.push(n);
            }
        }
    }
    let mut head = vec![
        "phase".to_string(),
        "limitsurf s".to_string(),
        "OpenSubdiv s".to_string(),
        "ratio (limitsurf/OSD time)".to_string(),
    ];
    head.extend(t.columns.iter().cloned());
    if !footnotes.is_empty() {
        head.push("note".to_string());
    }
    println!("| {} |", head.join(" | "));
    let align: Vec<&str> = head
        .iter()
        .enumerate()
        .map(|(i, h)| if i == 0 || h == "note" { "---" } else { "---:" })
        .collect();
    println!("|{}|", align.join("|"));
    for r in &t.rows {
        let mut cells = vec![
            r.phase.clone(),
            secs(r.ours),
            secs(r.theirs),
            fixed(r.ratio(), 2),
        ];
        cells.extend(r.cells.iter().cloned());
        cells.resize(4 + t.columns.len(), String::new());
        if !footnotes.is_empty() {
            let mark = r.note.as_ref().map_or(String::new(), |n| {
                let k = footnotes.iter().position(|f| f == n).unwrap_or(0);
                format!("[{}]", k + 1)
            });
            cells.push(mark);
        }
        println!("| {} |", cells.join(" | "));
    }
    println!();
    for (k, n) in footnotes.iter().enumerate() {
        println!("[{}] {n}", k + 1);
        println!();
    }
    for n in &t.notes {
        println!("{n}");
    }
    if !t.notes.is_empty() {
        println!();
    }
}

/// Every row of every table, and each table's title and notes, in one object with the
/// machine facts in `header`.
pub fn json(header: Map<String, Value>, tables: &[Table]) -> Value {
    let rows: Vec<Value> = tables
        .iter()
        .flat_map(|t| t.rows.iter().map(|r| r.json(t.section)))
        .collect();
    let sections: Vec<Value> = tables
        .iter()
        .map(|t| {
            json!({
                "section": t.section.name(),
                "title": t.title,
                "intro": t.intro,
                "notes": t.notes,
            })
        })
        .collect();
    let mut o = header;
    o.insert("sections".into(), Value::Array(sections));
    o.insert("rows".into(), Value::Array(rows));
    Value::Object(o)
}
