//! `casteljau text` (placeholder until the text stage lands).
use super::common::CliResult;

#[derive(clap::Args)]
pub struct Args {}

pub fn run(_a: Args) -> CliResult {
    Ok(())
}
