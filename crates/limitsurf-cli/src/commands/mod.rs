//! One module per sub-command.

pub mod demo;
pub mod demo_plots;
pub mod eval;
pub mod info;
pub mod refine;
pub mod render;
pub mod scheme;
pub mod shape;
pub mod tessellate;
pub mod view;
