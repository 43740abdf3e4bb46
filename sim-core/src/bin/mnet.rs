//! `mnet`: the command-line front end of the core. Arguments and files are handled in
//! `sim_core::cli`; what the commands do lives in the core.

/// Counts allocations for `mnet profile` (one atomic add each; nothing else changes).
#[global_allocator]
static ALLOC: sim_core::sim::profile::CountingAlloc = sim_core::sim::profile::CountingAlloc;

fn main() {
    // The first argument is the program itself.
    let argv: Vec<String> = std::env::args().collect();
    let argv = argv.get(1..).unwrap_or(&[]);
    let (code, value) = sim_core::cli::dispatch(argv);
    // A command that answers in words (a table) returns a JSON string: print it as text.
    let text = match &value {
        serde_json::Value::String(s) => s.clone(),
        v => serde_json::to_string_pretty(v).unwrap_or_else(|_| "{}".into()),
    };
    // Errors still print their JSON on stdout (for --json consumers) and a line on stderr.
    // A reader that stopped reading (`mnet ... | head`) is not an error of ours: no panic.
    use std::io::Write;
    let _ = writeln!(std::io::stdout(), "{text}");
    if code != 0 {
        if let Some(msg) = value.get("error").and_then(|v| v.as_str()) {
            eprintln!("mnet: {msg}");
        }
    }
    std::process::exit(code);
}
