//! The distinguishability matrix as SVG: one cell per ordered pair of
//! distinct states, coloured by verdict and marked with a glyph (so it
//! reads without colour), the diagonal showing each state's own class, a
//! legend. Sized so that 2 and 40 states both stay legible.

use super::data::{CellVerdict, FileData, Report};
use super::escape::xml;
use crate::analysis::Identifiability;

/// Fill, glyph and legend text of each verdict.
pub fn verdict_style(v: CellVerdict) -> (&'static str, &'static str, &'static str) {
    match v {
        CellVerdict::Distinguishable => ("#9ed79b", "≠", "distinguishable"),
        CellVerdict::Indistinguishable => ("#f2a3a3", "≡", "indistinguishable"),
        CellVerdict::Special => (
            "#ffd978",
            "→",
            "nested, row → column: the row is special, the column general (reproduces it)",
        ),
        CellVerdict::General => (
            "#ffd978",
            "←",
            "nested, row ← column: the row is general, the column special",
        ),
        CellVerdict::Inconclusive => ("#d0d0d0", "?", "inconclusive"),
        CellVerdict::Missing => ("#ffffff", "–", "no verdict"),
    }
}

/// The diagonal's letter and colour for a state's own class.
pub fn class_style(c: Identifiability) -> (&'static str, &'static str) {
    match c {
        Identifiability::Global => ("G", "#1b5e20"),
        Identifiability::Local => ("L", "#8a5a00"),
        Identifiability::Unidentifiable => ("U", "#b71c1c"),
        Identifiability::Inconsistent => ("∅", "#4a148c"),
        Identifiability::Inconclusive => ("?", "#424242"),
    }
}

/// How links and ids are made: inside the HTML page each cell links to its
/// evidence; the standalone SVG has none to link to.
#[derive(Clone, Copy)]
pub struct Target<'a> {
    /// Id prefix of this file's anchors in the page (`f0`), or `None`.
    pub anchors: Option<&'a str>,
}

struct Layout {
    cell: f64,
    font: f64,
    label: f64,
    n: usize,
}

impl Layout {
    fn of(file: &FileData) -> Layout {
        let n = file.states.len();
        let cell: f64 = match n {
            0..=4 => 44.0,
            5..=8 => 36.0,
            9..=16 => 26.0,
            _ => (640.0 / n as f64).clamp(15.0, 26.0),
        };
        let font = (cell * 0.5).clamp(9.0, 14.0);
        let longest = file
            .states
            .iter()
            .map(|s| label(&s.name).chars().count())
            .max()
            .unwrap_or(1);
        // A label's width: about 0.62 em per character of a sans-serif font.
        let label = (longest as f64 * font * 0.62 + 10.0).max(40.0);
        Layout {
            cell,
            font,
            label,
            n,
        }
    }
    fn grid(&self) -> f64 {
        self.cell * self.n as f64
    }
}

const LEGEND_ROW: f64 = 18.0;

fn label(name: &str) -> String {
    const MAX: usize = 24;
    if name.chars().count() <= MAX {
        name.to_string()
    } else {
        let mut s: String = name.chars().take(MAX - 1).collect();
        s.push('…');
        s
    }
}

fn legend_rows() -> Vec<(&'static str, &'static str, String)> {
    let mut rows: Vec<(&'static str, &'static str, String)> = [
        CellVerdict::Distinguishable,
        CellVerdict::Indistinguishable,
        CellVerdict::Special,
        CellVerdict::General,
        CellVerdict::Inconclusive,
    ]
    .iter()
    .map(|v| {
        let (fill, glyph, text) = verdict_style(*v);
        (fill, glyph, text.to_string())
    })
    .collect();
    rows.push((
        "#ffffff",
        "G",
        "diagonal: the state's own class (G global, L local, U unidentifiable, ∅ inconsistent, ? inconclusive)".into(),
    ));
    rows
}

/// The matrix of one file as the inside of an `<svg>`, with its size.
pub fn matrix_body(file: &FileData, target: Target<'_>) -> (String, f64, f64) {
    let l = Layout::of(file);
    let mut out = String::new();
    let origin = l.label + 8.0;
    let font = l.font;
    // Row labels on the left, column labels rotated above.
    for (i, s) in file.states.iter().enumerate() {
        let y = origin + l.cell * i as f64 + l.cell / 2.0;
        let x = origin + l.cell * i as f64 + l.cell / 2.0;
        let name = xml(&s.name);
        let shown = xml(&label(&s.name));
        out.push_str(&format!(
            "<text class=\"row-label\" x=\"{:.1}\" y=\"{y:.1}\" font-size=\"{font:.1}\" text-anchor=\"end\" dominant-baseline=\"central\"><title>{name}</title>{shown}</text>",
            origin - 6.0
        ));
        out.push_str(&format!(
            "<text class=\"col-label\" transform=\"translate({x:.1},{:.1}) rotate(-60)\" font-size=\"{font:.1}\" dominant-baseline=\"central\"><title>{name}</title>{shown}</text>",
            origin - 6.0
        ));
    }
    for (i, s) in file.states.iter().enumerate() {
        for j in 0..file.states.len() {
            let x = origin + l.cell * j as f64;
            let y = origin + l.cell * i as f64;
            if i == j {
                let (letter, colour) = class_style(s.identifiability);
                out.push_str(&format!(
                    "<g class=\"diag\" data-state=\"{}\" data-class=\"{}\"><rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{c:.1}\" height=\"{c:.1}\" fill=\"#ffffff\" stroke=\"#555555\" stroke-width=\"1\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{font:.1}\" font-weight=\"bold\" fill=\"{colour}\" text-anchor=\"middle\" dominant-baseline=\"central\">{letter}</text><title>{}: {}</title></g>",
                    xml(&s.name),
                    s.identifiability.as_str(),
                    x + l.cell / 2.0,
                    y + l.cell / 2.0,
                    xml(&s.name),
                    s.identifiability.as_str(),
                    c = l.cell,
                ));
                continue;
            }
            let Some(cell) = file.cell(i, j) else {
                continue;
            };
            let (fill, glyph, _) = verdict_style(cell.verdict);
            let col = &file.states[j].name;
            let mut title = format!("{} / {}: {}", s.name, col, cell.verdict.as_str());
            match cell.verdict {
                CellVerdict::Special => {
                    title.push_str(&format!(" ({} special, {col} general)", s.name))
                }
                CellVerdict::General => {
                    title.push_str(&format!(" ({col} special, {} general)", s.name))
                }
                _ => {}
            }
            if let Some(w) = &cell.witness {
                title.push_str(&format!("; {w}"));
            }
            let inner = format!(
                "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{c:.1}\" height=\"{c:.1}\" fill=\"{fill}\" stroke=\"#ffffff\" stroke-width=\"1\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{:.1}\" text-anchor=\"middle\" dominant-baseline=\"central\">{glyph}</text><title>{}</title>",
                x + l.cell / 2.0,
                y + l.cell / 2.0,
                font * 1.15,
                xml(&title),
                c = l.cell,
            );
            let inner = match target.anchors {
                Some(prefix) => format!(
                    "<a href=\"#{prefix}-pair-{}-{}\">{inner}</a>",
                    i.min(j),
                    i.max(j)
                ),
                None => inner,
            };
            out.push_str(&format!(
                "<g class=\"cell v-{}\" data-verdict=\"{}\" data-row=\"{}\" data-col=\"{}\"{}>{inner}</g>",
                cell.verdict.as_str(),
                cell.verdict.as_str(),
                xml(&s.name),
                xml(col),
                match cell.verdict {
                    CellVerdict::Special => " data-role=\"special\"",
                    CellVerdict::General => " data-role=\"general\"",
                    _ => "",
                }
            ));
        }
    }
    // The legend below the grid.
    let mut y = origin + l.grid() + 14.0;
    // The rotated column labels reach past the last column by half their length.
    let mut width = origin + l.grid() + l.label * 0.5 + 8.0;
    out.push_str("<g class=\"legend\">");
    for (fill, glyph, text) in legend_rows() {
        out.push_str(&format!(
            "<rect x=\"8\" y=\"{y:.1}\" width=\"14\" height=\"14\" fill=\"{fill}\" stroke=\"#555555\" stroke-width=\"0.5\"/><text x=\"15\" y=\"{:.1}\" font-size=\"11\" text-anchor=\"middle\" dominant-baseline=\"central\">{glyph}</text><text x=\"28\" y=\"{:.1}\" font-size=\"12\" dominant-baseline=\"central\">{}</text>",
            y + 7.0,
            y + 7.0,
            xml(&text)
        ));
        width = width.max(36.0 + text.chars().count() as f64 * 6.6);
        y += LEGEND_ROW;
    }
    out.push_str("</g>");
    (out, width.ceil(), (y + 6.0).ceil())
}

/// One `<svg>` element of this file's matrix (for the page).
pub fn matrix_element(file: &FileData, target: Target<'_>) -> String {
    let (body, w, h) = matrix_body(file, target);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"matrix\" role=\"img\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\"><title>distinguishability of the states of {}</title>{body}</svg>",
        xml(&file.path)
    )
}

/// `--format svg`: the matrices alone, one XML document, the files one
/// under another with their names.
pub fn render(report: &Report) -> String {
    let mut parts = String::new();
    let mut y = 0.0;
    let mut width: f64 = 200.0;
    for file in &report.files {
        parts.push_str(&format!(
            "<text x=\"8\" y=\"{:.1}\" font-size=\"14\" font-weight=\"bold\">{}</text>",
            y + 18.0,
            xml(&file.path)
        ));
        y += 28.0;
        if file.states.is_empty() {
            parts.push_str(&format!(
                "<text x=\"8\" y=\"{:.1}\" font-size=\"12\">no analysed state</text>",
                y + 10.0,
            ));
            y += 24.0;
            continue;
        }
        let (body, w, h) = matrix_body(file, Target { anchors: None });
        parts.push_str(&format!("<g transform=\"translate(0,{y:.1})\">{body}</g>"));
        y += h + 12.0;
        width = width.max(w);
    }
    let h = y.ceil();
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{h}\" viewBox=\"0 0 {width} {h}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n{parts}\n</svg>\n"
    )
}
