//! The command-line grammar (clap derive).

use crate::analysis::Options;
use crate::diagnostics::{config, Rule};
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

#[derive(Debug, Parser)]
#[command(
    name = "contact-lint",
    version,
    about = "Lints .contact models: exact identifiability and distinguishability of robot contact states",
    after_help = "With a path as the first argument, `check` is implied: `contact-lint examples/`."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Lint files and directories (every `*.contact` below); `-` reads stdin.
    Check(CheckArgs),
    /// The full analysis report of each file.
    Analyze(AnalyzeArgs),
    /// Design studies: the verdicts under other sensor roles (`roles`),
    /// with inputs held constant (`excitation`), with parameters calibrated
    /// (`calibration`).
    Study(StudyArgs),
    /// The contact-network report: the distinguishability matrix, the
    /// groups of indistinguishable states and a card per state, as one
    /// self-contained HTML page (or the matrix as SVG, a Graphviz graph,
    /// Markdown).
    Report(ReportArgs),
    /// Format files in place, or check that they are formatted.
    ///
    /// The language server's formatter; a file is written only when it
    /// changes; `-` reads stdin and writes the formatted text to stdout.
    Format(FormatArgs),
    /// What a rule means, with an example.
    Explain {
        /// A rule name, e.g. `local-identifiability`.
        rule: String,
    },
    /// Write a state's identifiability ideal as a script for another
    /// computer algebra system.
    Export(ExportArgs),
    /// Run the language server on stdin/stdout.
    Lsp {
        /// Accepted and ignored: stdio is the only transport, but LSP client
        /// libraries (vscode-languageclient) append this flag.
        #[arg(long)]
        stdio: bool,
    },
    /// Print a completion script for a shell, e.g.
    /// `contact-lint completions bash > ~/.local/share/bash-completion/completions/contact-lint`.
    Completions {
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
}

#[derive(Debug, Args)]
pub struct AnalysisArgs {
    /// Seed of the generator of generic points (the default is fixed).
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Time limit for each state and each pair, in seconds [default: 10].
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub timeout: Option<std::time::Duration>,
    /// Time limit for the whole analysis of one file, in seconds; states
    /// and pairs left when it runs out are inconclusive [default: 60].
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub file_timeout: Option<std::time::Duration>,
    /// Memory limit of the analysis of one file, e.g. `512M`, `2G` (bytes
    /// without a suffix) [default: 1G].
    #[arg(long, value_name = "SIZE", value_parser = parse_bytes)]
    pub max_memory: Option<u64>,
}

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Files or directories; `-` for stdin.
    #[arg(required = true, value_name = "PATH")]
    pub paths: Vec<PathBuf>,
    /// The name of the file read from `-`: shown in diagnostics, and where
    /// the search for `contact-lint.toml` starts.
    #[arg(long, value_name = "PATH")]
    pub stdin_filename: Option<PathBuf>,
    /// A configuration file for every input, instead of the nearest
    /// `contact-lint.toml` above each.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// `human`: miette reports and a summary; `json`; `sarif` (SARIF 2.1.0,
    /// for code scanning); `github` (workflow commands: annotations).
    #[arg(long, value_enum, default_value_t = CheckFormat::Human)]
    pub format: CheckFormat,
    /// Colour in human output: `auto` colours a terminal unless `NO_COLOR`
    /// is set, `CLICOLOR_FORCE`/`FORCE_COLOR` force it, `TERM=dumb` turns
    /// it off.
    #[arg(long, value_enum, value_name = "WHEN", default_value_t = ColorChoice::Auto)]
    pub color: ColorChoice,
    /// Exit 0 even with error diagnostics (usage, I/O and internal failures
    /// still exit 2).
    #[arg(long)]
    pub exit_zero: bool,
    /// No summary line (`--format human`); the diagnostics are still printed.
    #[arg(short, long)]
    pub quiet: bool,
    /// After the diagnostics, the number of each rule's diagnostics (on
    /// stderr with `--format json|sarif`, which must stay one document).
    #[arg(long)]
    pub statistics: bool,
    /// Write the report to FILE instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output_file: Option<PathBuf>,
    /// Report only these rules (names as in `contact-lint explain`,
    /// comma-separated) [default: all].
    #[arg(long, value_name = "RULE,...", value_delimiter = ',', value_parser = config::parse_rule)]
    pub select: Vec<Rule>,
    /// Do not report these rules (comma-separated); applied after `--select`
    /// [default: none].
    #[arg(long, value_name = "RULE,...", value_delimiter = ',', value_parser = config::parse_rule)]
    pub ignore: Vec<Rule>,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
}

#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Files or directories; `-` for stdin.
    #[arg(required = true, value_name = "FILE")]
    pub paths: Vec<PathBuf>,
    /// The name of the file read from `-`: shown in diagnostics, and where
    /// the search for `contact-lint.toml` starts.
    #[arg(long, value_name = "PATH")]
    pub stdin_filename: Option<PathBuf>,
    /// A configuration file for every input, instead of the nearest
    /// `contact-lint.toml` above each.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// `text`: the report for people; `json`: the stable
    /// `contact-lint/analysis/v1` document.
    #[arg(long, value_enum, default_value_t = AnalyzeFormat::Text)]
    pub format: AnalyzeFormat,
    /// Colour in human output: `auto` colours a terminal unless `NO_COLOR`
    /// is set, `CLICOLOR_FORCE`/`FORCE_COLOR` force it, `TERM=dumb` turns
    /// it off.
    #[arg(long, value_enum, value_name = "WHEN", default_value_t = ColorChoice::Auto)]
    pub color: ColorChoice,
    /// Each verification's argument in full (the text report gives one
    /// line per check, and what "verified generic" means once per file).
    #[arg(short, long)]
    pub verbose: bool,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
}

#[derive(Debug, Args)]
pub struct StudyArgs {
    /// `roles`: every split of the sensors into inputs and outputs;
    /// `excitation`: which inputs must vary; `calibration`: which
    /// parameters to calibrate, and which role changes separate pairs.
    #[arg(value_enum)]
    pub study: StudyKind,
    /// The model file.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// `text`: tables for people; `json`: the `contact-lint/study/v1`
    /// document.
    #[arg(long, value_enum, default_value_t = AnalyzeFormat::Text)]
    pub format: AnalyzeFormat,
    /// Also the cache's hits and misses, and every reason in full.
    #[arg(short, long)]
    pub verbose: bool,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
}

#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Files or directories; `-` for stdin.
    #[arg(required = true, value_name = "PATH")]
    pub paths: Vec<PathBuf>,
    /// Write the report to FILE instead of stdout.
    #[arg(short, long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// `html`: one self-contained page; `svg`: the matrix alone; `dot`:
    /// the states and the pairs they cannot be told apart by, for
    /// Graphviz; `md`: Markdown for a pull-request comment.
    #[arg(long, value_enum, default_value_t = ReportFormat::Html)]
    pub format: ReportFormat,
    /// Add the design studies: the roles table of each file (every split
    /// of its sensors into inputs and outputs, each state's class and each
    /// pair's verdict, as `study roles`), in `html` and `md`.
    #[arg(long)]
    pub studies: bool,
    /// The name of the file read from `-`: shown in the report, and where
    /// the search for `contact-lint.toml` starts.
    #[arg(long, value_name = "PATH")]
    pub stdin_filename: Option<PathBuf>,
    /// A configuration file for every input, instead of the nearest
    /// `contact-lint.toml` above each.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum StudyKind {
    Roles,
    Excitation,
    Calibration,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    Html,
    Svg,
    Dot,
    Md,
}

#[derive(Debug, Args)]
pub struct FormatArgs {
    /// Files or directories (every `*.contact` below); `-` for stdin.
    #[arg(required = true, value_name = "PATH")]
    pub paths: Vec<PathBuf>,
    /// Write nothing; print `Would reformat: PATH` for each file that would
    /// change and exit 1 if any would.
    #[arg(long)]
    pub check: bool,
    /// Write nothing; print a unified diff of each file that would change
    /// and exit 1 if any would (with `--check`, the diff replaces the
    /// `Would reformat` lines).
    #[arg(long)]
    pub diff: bool,
}

#[derive(Debug, Args)]
pub struct ExportArgs {
    pub file: PathBuf,
    /// The state to export.
    #[arg(long, value_name = "NAME")]
    pub state: String,
    #[arg(long, value_enum)]
    pub to: ExportTo,
    #[command(flatten)]
    pub analysis: AnalysisArgs,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CheckFormat {
    Human,
    Json,
    Sarif,
    Github,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AnalyzeFormat {
    Text,
    Json,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ColorChoice {
    Auto,
    Always,
    Never,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ExportTo {
    Singular,
    Macaulay2,
}

fn parse_seconds(text: &str) -> Result<std::time::Duration, String> {
    let seconds: f64 = text
        .parse()
        .map_err(|_| format!("`{text}` is not a number of seconds"))?;
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= 86_400.0) {
        return Err(format!(
            "{text}: the timeout must be positive and at most one day"
        ));
    }
    Ok(std::time::Duration::from_secs_f64(seconds))
}

fn parse_bytes(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let (digits, unit) = match t.char_indices().find(|(_, c)| !c.is_ascii_digit()) {
        Some((i, _)) => t.split_at(i),
        None => (t, ""),
    };
    let unit: u64 = match unit
        .to_ascii_uppercase()
        .trim_end_matches("IB")
        .trim_end_matches('B')
    {
        "" => 1,
        "K" => 1 << 10,
        "M" => 1 << 20,
        "G" => 1 << 30,
        _ => {
            return Err(format!(
                "`{text}`: use a number of bytes with K, M or G (e.g. `512M`)"
            ))
        }
    };
    let n: u64 = digits
        .parse()
        .map_err(|_| format!("`{text}` is not a size (e.g. `512M`, `2G`)"))?;
    match n.checked_mul(unit) {
        Some(b) if b >= 1 << 20 => Ok(b),
        _ => Err(format!("{text}: the memory limit must be at least 1M")),
    }
}

/// The subcommand names, for the implied `check`.
pub const SUBCOMMANDS: &[&str] = &[
    "check",
    "analyze",
    "study",
    "report",
    "format",
    "explain",
    "export",
    "lsp",
    "completions",
    "help",
];

/// Inserts `check` when the first argument is a path (or a `check` option).
/// The subcommand a mistyped first argument was meant to be: one that is
/// no path, no flag and within two edits of a subcommand (`anlyze`).
pub fn mistyped_subcommand(args: &[std::ffi::OsString]) -> Option<&'static str> {
    let first = args.get(1)?.to_str()?;
    if first.starts_with('-')
        || SUBCOMMANDS.contains(&first)
        || std::path::Path::new(first).exists()
    {
        return None;
    }
    SUBCOMMANDS
        .iter()
        .map(|c| (crate::diagnostics::config::edit_distance(first, c), *c))
        .filter(|&(d, _)| d <= 2)
        .min()
        .map(|(_, c)| c)
}

pub fn with_default_command(mut args: Vec<std::ffi::OsString>) -> Vec<std::ffi::OsString> {
    if let Some(first) = args.get(1).and_then(|a| a.to_str().map(str::to_string)) {
        let is_global_flag = matches!(first.as_str(), "-h" | "--help" | "-V" | "--version");
        if !SUBCOMMANDS.contains(&first.as_str()) && !is_global_flag {
            args.insert(1, "check".into());
        }
    } else if args.len() > 1 {
        // A non-UTF-8 first argument can only be a path.
        args.insert(1, "check".into());
    }
    args
}

impl AnalysisArgs {
    /// The analysis options these arguments ask for.
    pub fn options(&self) -> Options {
        let a = self;
        let mut options = Options::default();
        if let Some(seed) = a.seed {
            options.seed = seed;
        }
        let b = &mut options.budget;
        if let Some(limit) = a.timeout {
            b.time_limit = Some(limit);
        }
        if let Some(limit) = a.file_timeout {
            b.file_time_limit = Some(limit);
        }
        if let Some(bytes) = a.max_memory {
            b.max_memory = bytes;
        }
        // The clocks start per file and per task (`collect::fresh`).
        *b = b.restart_file();
        options
    }
}
