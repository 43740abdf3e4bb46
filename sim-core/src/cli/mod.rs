//! The `mnet` command line, as functions the binary calls. Each command returns its exit code
//! and prints one JSON object (with `--json`).
