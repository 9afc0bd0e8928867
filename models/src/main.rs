//! The `kanegen` command-line tool: `generate`, `generate --check`, `list`.

fn main() {
    let code = kanegen::cli::main(kanegen_models::REGISTRY, &kanegen_models::workspace_root());
    std::process::exit(code);
}
