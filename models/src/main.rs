//! The `kanegen` command-line tool: `generate`, `generate --check`,
//! `generate --out DIR`, `list`,
//! `eval` (feature `eval`), `simulate` (feature `simulate`); `montecarlo` (feature `simulate`,
//! in `kanegen-scenarios`).

fn main() {
    // subcommands that live in kanegen-scenarios (`montecarlo`, `tune`)
    #[cfg(feature = "simulate")]
    if let Some(code) = kanegen_scenarios::dispatch(
        &std::env::args().skip(1).collect::<Vec<_>>(),
        &kanegen_models::workspace_root(),
    ) {
        std::process::exit(code);
    }
    let code = kanegen_models::cli::main(
        kanegen_models::REGISTRY,
        &kanegen_models::workspace_root(),
        kanegen_models::EVALUATOR,
        kanegen_models::SCENARIOS,
    );
    std::process::exit(code);
}
