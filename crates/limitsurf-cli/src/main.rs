//! `limitsurf`: the command-line face of the library. Thin: parsing, I/O and messages;
//! no math of its own.
//!
//! Exit codes: 0 success, 2 bad input or unsupported request (one line on stderr),
//! 1 internal error, 130 interrupted (Ctrl-C), 141 when standard output was closed by
//! its reader. Outputs are written atomically (`outputs.rs`).

mod budget;
mod cage_arg;
mod commands;
mod exit;
mod outputs;
mod progress;
mod scheme_arg;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Tuned Catmull-Clark subdivision surfaces: refinement, limit surfaces and
/// polar-artifact-free polygonization (TR-689).
#[derive(Debug, Parser)]
#[command(name = "limitsurf", version, about, long_about = None)]
struct Cli {
    /// Allow an output file to replace one of the command's inputs.
    #[arg(long, global = true)]
    force: bool,
    /// Memory budget (bytes, or with K, M or G): a request whose estimated peak is
    /// larger is refused. Default: half the available memory.
    #[arg(long, global = true, value_name = "SIZE")]
    max_memory: Option<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Print counts, valences, face sizes and boundary information of a mesh.
    Info(commands::info::InfoArgs),
    /// Refine a mesh uniformly, optionally pushing the result to the limit surface.
    Refine(commands::refine::RefineArgs),
    /// Evaluate the exact limit surface (position, derivatives, normal) at (face, u, v).
    Eval(commands::eval::EvalArgs),
    /// Polygonize the limit surface with one of TR-689's methods.
    Tessellate(commands::tessellate::TessellateArgs),
    /// Run every polygonization method and print their fidelity.
    Compare(commands::tessellate::CompareArgs),
    /// Reproduce TR-689's Figure 1: pictures, fidelity tables and plots.
    Demo(commands::demo::DemoArgs),
    /// Render a mesh or one of its polygonizations to PNG.
    Render(commands::render::RenderArgs),
    /// Write one of the built-in procedural test meshes.
    Shape(commands::shape::ShapeArgs),
    /// Write an interactive viewer page (one self-contained HTML file) of every
    /// polygonization of the limit surface.
    View(commands::view::ViewArgs),
    /// Analyse a subdivision scheme at an extraordinary vertex.
    Scheme(commands::scheme::SchemeArgs),
}

fn main() -> ExitCode {
    exit::install_panic_hook();
    outputs::install_interrupt_handler();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return exit::usage_error(e),
    };
    outputs::set_force(cli.force);
    if let Err(e) = budget::set(cli.max_memory.as_deref()) {
        return exit::report(Err(e));
    }
    let result = match cli.command {
        Command::Info(args) => commands::info::run(&args),
        Command::Refine(args) => commands::refine::run(&args),
        Command::Eval(args) => commands::eval::run(&args),
        Command::Shape(args) => commands::shape::run(&args),
        Command::View(args) => commands::view::run(&args),
        Command::Render(args) => commands::render::run(&args),
        Command::Demo(args) => commands::demo::run(&args),
        Command::Tessellate(args) => commands::tessellate::run_tessellate(&args),
        Command::Compare(args) => commands::tessellate::run_compare(&args),
        Command::Scheme(args) => commands::scheme::run(&args),
    };
    // Every file appears together, and only when the command succeeded.
    progress::finish();
    let result = match result {
        Ok(()) => outputs::commit(),
        Err(e) => {
            outputs::abandon();
            Err(e)
        }
    };
    exit::report(result)
}
