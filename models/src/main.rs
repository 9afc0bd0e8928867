//! The `kanegen` command-line tool: `generate`, `generate --check`,
//! `generate --out DIR`, `list`, `describe`, `explain`, `rotor-modes`,
//! `eval` (feature `eval`), `simulate`, `montecarlo` and `tune` (feature
//! `simulate`); see [`kanegen_models::cli`].

fn main() {
    let code = kanegen_models::cli::main(
        kanegen_models::REGISTRY,
        &kanegen_models::workspace_root(),
        kanegen_models::EVALUATOR,
        kanegen_models::SCENARIOS,
    );
    std::process::exit(code);
}
