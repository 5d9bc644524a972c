//! The contact-network report (issue 19): one typed value built from the
//! analysis (`data`), rendered as a self-contained HTML page, the matrix
//! as SVG, a Graphviz graph or Markdown. An edge renderer above
//! `diagnostics/`, used by the command line and the language server.

pub mod data;
pub mod dot;
pub mod escape;
pub mod explain;
pub mod html;
pub mod markdown;
pub mod mathml;
pub mod roles;
pub mod svg;
pub mod witness;

pub use data::{build, Report};

/// The report's output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Html,
    Svg,
    Dot,
    Markdown,
}

/// The report in `format`.
pub fn render(report: &Report, format: Format) -> String {
    match format {
        Format::Html => html::render(report),
        Format::Svg => svg::render(report),
        Format::Dot => dot::render(report),
        Format::Markdown => markdown::render(report),
    }
}
