//! Hostile inputs through the real `mnet` binary: every case of `tests/hostile/cases.json`
//! (files of that folder) and a few generated here (too large to keep in the repository).
//! Each runs under a memory cap (`ulimit -v`, 1 GiB) and a wall-clock limit, and must end
//! as its manifest says: a failure exits non-zero with no panic and no signal, prints a
//! JSON object with an `"error"` for `--json`, and names the place (`expect`, a substring
//! of stdout, stderr or that error); a case marked `ok` must succeed.
//!
//! `MNET_HOSTILE_BIN=/path/to/mnet` runs the corpus against another build (an older one
//! shows which cases it fails).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{json, Value};

/// Virtual memory of one run, KiB.
const MEMORY_KIB: u64 = 1 << 20;
/// Wall-clock limit of one run.
const TIMEOUT: Duration = Duration::from_secs(30);

struct Case {
    name: String,
    file: Option<PathBuf>,
    args: Vec<String>,
    expect: String,
    ok: bool,
}

struct Outcome {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    timed_out: bool,
}

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/hostile")
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mnet-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

fn mnet() -> String {
    std::env::var("MNET_HOSTILE_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_mnet").to_string())
}

/// Run `mnet args` under the memory cap, killed after [`TIMEOUT`].
fn run(args: &[String], dir: &Path, tag: usize) -> Outcome {
    let (out_path, err_path) = (
        dir.join(format!("{tag}.stdout")),
        dir.join(format!("{tag}.stderr")),
    );
    let file = |p: &Path| Stdio::from(std::fs::File::create(p).expect("capture file"));
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {MEMORY_KIB}; exec \"$0\" \"$@\""))
        .arg(mnet())
        .args(args)
        .stdin(Stdio::null())
        .stdout(file(&out_path))
        .stderr(file(&err_path))
        .spawn()
        .expect("start mnet");
    let start = Instant::now();
    let (status, timed_out) = loop {
        if let Some(s) = child.try_wait().expect("wait for mnet") {
            break (Some(s), false);
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            break (None, true);
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let read =
        |p: &Path| String::from_utf8_lossy(&std::fs::read(p).unwrap_or_default()).into_owned();
    Outcome {
        code: status.and_then(|s| s.code()),
        stdout: read(&out_path),
        stderr: read(&err_path),
        timed_out,
    }
}

/// What is wrong with the outcome of `case`, if anything.
fn judge(case: &Case, o: &Outcome) -> Option<String> {
    if o.timed_out {
        return Some(format!("still running after {} s", TIMEOUT.as_secs()));
    }
    let Some(code) = o.code else {
        return Some(format!("killed by a signal; stderr: {}", tail(&o.stderr)));
    };
    if o.stderr.contains("panicked") {
        return Some(format!("panicked: {}", tail(&o.stderr)));
    }
    if case.ok != (code == 0) {
        let want = if case.ok { "success" } else { "a failure" };
        return Some(format!(
            "exit {code}, expected {want}; stdout: {}",
            tail(&o.stdout)
        ));
    }
    let parsed: Option<Value> = serde_json::from_str(&o.stdout).ok();
    let error = parsed
        .as_ref()
        .and_then(|v| v.get("error"))
        .and_then(Value::as_str)
        .unwrap_or_default();
    if !case.ok && case.args.iter().any(|a| a == "--json") {
        if !parsed.as_ref().is_some_and(Value::is_object) || error.is_empty() {
            return Some(format!(
                "stdout is not a JSON object with an \"error\": {}",
                tail(&o.stdout)
            ));
        }
    }
    let found = [o.stdout.as_str(), o.stderr.as_str(), error]
        .iter()
        .any(|s| s.contains(&case.expect));
    if !found {
        return Some(format!(
            "expected \"{}\"; error: {}; stderr: {}",
            case.expect,
            tail(error),
            tail(&o.stderr)
        ));
    }
    None
}

fn tail(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let start = chars.len().saturating_sub(400);
    chars[start..].iter().collect()
}

fn manifest() -> Vec<Case> {
    let text = std::fs::read_to_string(corpus_dir().join("cases.json")).expect("cases.json");
    let v: Value = serde_json::from_str(&text).expect("cases.json is JSON");
    v["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .map(|c| Case {
            name: c["name"].as_str().expect("name").to_string(),
            file: c["file"].as_str().map(|f| corpus_dir().join(f)),
            args: c["args"]
                .as_array()
                .expect("args")
                .iter()
                .map(|a| a.as_str().expect("arg").to_string())
                .collect(),
            expect: c["expect"].as_str().expect("expect").to_string(),
            ok: c["ok"].as_bool().unwrap_or(false),
        })
        .collect()
}

fn constant_node(id: &str) -> Value {
    json!({"id": id, "type": "constant", "params": {"value": 0.1}})
}

fn output_node() -> Value {
    json!({"id": "o", "type": "output", "params": {"channels": ["stiffness"]}})
}

fn graph(nodes: Vec<Value>, edges: Vec<Value>) -> String {
    json!({"format": "mnet-graph/1", "nodes": nodes, "edges": edges}).to_string()
}

/// A BVH of `joints` joints, each a child of the root with `channels` rotation channels.
fn flat_bvh(joints: usize, channels: usize, frames: usize, declared: usize) -> String {
    let names = [
        "Zrotation",
        "Xrotation",
        "Yrotation",
        "Xposition",
        "Yposition",
        "Zposition",
    ];
    let ch = format!("CHANNELS {channels} {}\n", names[..channels].join(" "));
    let mut s = format!("HIERARCHY\nROOT r\n{{\nOFFSET 0 0 0\n{ch}");
    for j in 1..joints {
        s.push_str(&format!("JOINT j{j}\n{{\nOFFSET 0 1 0\n{ch}}}\n"));
    }
    s.push_str(&format!(
        "}}\nMOTION\nFrames: {declared}\nFrame Time: 0.001\n"
    ));
    let line = format!("{}\n", vec!["0"; joints * channels].join(" "));
    s.push_str(&line.repeat(frames));
    s
}

/// Cases too large to keep as files: written into `dir` now.
fn generated(dir: &Path) -> Vec<Case> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut cases = Vec::new();
    let mut add = |name: &str, text: Option<Vec<u8>>, args: &[&str], expect: &str, ok: bool| {
        let file = text.map(|t| {
            let p = dir.join(name);
            std::fs::write(&p, t).expect("write generated case");
            p
        });
        cases.push(Case {
            name: format!("generated {name}"),
            file,
            args: args.iter().map(|a| a.to_string()).collect(),
            expect: expect.to_string(),
            ok,
        });
    };
    let validate = ["validate", "{file}", "--json"];
    // One key more than an inputs file may hold (3.4 MB, under its byte limit).
    let key = r#"{"t":0,"name":"elbow","value":-0.5}"#;
    let keys = vec![key; 100_001].join(",");
    add(
        "inputs-100001-keys.json",
        Some(format!(r#"{{"format":"mnet-inputs/1","keys":[{keys}]}}"#).into_bytes()),
        &[
            "run",
            "tests/fixtures/stand-elbow-input.json",
            "--inputs",
            "{file}",
            "--json",
        ],
        "keys: 100001 keys is more than the limit of 100000",
        false,
    );
    let mut labelled = constant_node("k");
    labelled["label"] = json!("x".repeat(10 << 20));
    let edge = json!({"from": "k.out", "to": "o.in"});
    add(
        "label-10MB.json",
        Some(graph(vec![labelled, output_node()], vec![edge.clone()]).into_bytes()),
        &validate,
        "nodes[0].label: a string of 10485760 bytes is longer than the limit of 65536",
        false,
    );
    let mut big = graph(vec![constant_node("k"), output_node()], vec![edge.clone()]);
    big.insert_str(
        big.len() - 1,
        &format!(",\"editor\":[{}0]", "0,".repeat(9 << 20)),
    );
    add(
        "file-18MB.json",
        Some(big.into_bytes()),
        &validate,
        "the file is larger than the limit of 16777216 bytes",
        false,
    );
    let values = vec![0.0; 100_001];
    add(
        "samples-100001.json",
        Some(
            graph(
                vec![
                    json!({"id": "d", "type": "samples", "params": {"values": values}}),
                    output_node(),
                ],
                vec![json!({"from": "d.out", "to": "o.in"})],
            )
            .into_bytes(),
        ),
        &validate,
        "node \"d\" port \"values\": 100001 entries are more than the limit of 100000 per node",
        false,
    );
    let nodes: Vec<Value> = (0..20_000)
        .map(|i| constant_node(&format!("k{i}")))
        .collect();
    add(
        "nodes-20000.json",
        Some(graph(nodes, vec![]).into_bytes()),
        &validate,
        "the graph expands to 20000 nodes (limit 10000)",
        false,
    );
    let mut nodes = vec![constant_node("k")];
    nodes.push(json!({"id": "a", "type": "add"}));
    let edges = vec![json!({"from": "k.out", "to": "a.in"}); 100_001];
    add(
        "edges-100001.json",
        Some(graph(nodes, edges).into_bytes()),
        &validate,
        "edges: the graph expands to 100001 edges (limit 100000)",
        false,
    );
    let import = ["import-bvh", "{file}", "--out", "{out}", "--json"];
    add(
        "joints-1001.bvh",
        Some(flat_bvh(1001, 1, 2, 2).into_bytes()),
        &import,
        "more than 1000 joints",
        false,
    );
    add(
        "channels-2004.bvh",
        Some(flat_bvh(334, 6, 2, 2).into_bytes()),
        &import,
        "more than the limit of 2000 channels",
        false,
    );
    add(
        "values-20M.bvh",
        Some(flat_bvh(34, 6, 2, 100_000).into_bytes()),
        &import,
        "100000 frames of 204 channels are more than the limit of 20000000 values",
        false,
    );
    let cmu = std::fs::read(root.join("public/mocap/cmu-131_01-start-walk-stop.bvh"))
        .expect("the shipped CMU clip");
    let mut bom = "\u{feff}".as_bytes().to_vec();
    bom.extend_from_slice(&cmu);
    add("bom-cmu.bvh", Some(bom), &import, "\"joints_mapped\"", true);
    add(
        "swing-peak-1e39.bvh",
        Some(cmu),
        &[
            "import-bvh",
            "{file}",
            "--out",
            "{out}",
            "--feet-ik",
            "--swing-peak",
            "1e39",
            "--json",
        ],
        "imported graph: the graph made from this clip does not validate",
        false,
    );
    let archive = std::fs::read(root.join("graphs/crouch.archive.json")).expect("crouch archive");
    let mut bom = "\u{feff}".as_bytes().to_vec();
    bom.extend_from_slice(&archive);
    add(
        "bom-crouch.archive.json",
        Some(bom),
        &["merge-archives", "{file}", "--out", "{out}", "--json"],
        "\"samples\"",
        true,
    );
    let in_world = [
        "run",
        "../graphs/stand.json",
        "--world",
        "{file}",
        "--seconds",
        "0.1",
        "--json",
    ];
    let one_box = json!({"size": [0.1, 0.1, 0.1], "position": [0, 0.05, 3]});
    let world = |field: &str, items: Value| {
        json!({"format": "mnet-world/1", field: items})
            .to_string()
            .into_bytes()
    };
    add(
        "boxes-10001.json",
        Some(world("boxes", json!(vec![one_box; 10_001]))),
        &in_world,
        "boxes: 10001 items is more than the limit of 10000",
        false,
    );
    let field =
        json!({"size": [10, 10], "position": [0, 0, 0], "heights": vec![vec![0; 1024]; 1024]});
    add(
        "heightfields-2M-heights.json",
        Some(world("heightfields", json!([field.clone(), field]))),
        &in_world,
        "heightfields[1].heights: the heightfields have 2097152 heights, more than the limit of 1048576",
        false,
    );
    cases
}

#[test]
fn hostile_corpus_through_the_binary() {
    let dir = scratch();
    let manifest = manifest();
    assert!(
        manifest.len() >= 60,
        "the corpus has {} cases",
        manifest.len()
    );
    let files = manifest.iter().filter_map(|c| c.file.as_ref()).count();
    assert!(files >= 60, "the corpus has {files} input files");
    let mut failures = Vec::new();
    for (i, case) in manifest.into_iter().chain(generated(&dir)).enumerate() {
        let out = dir.join(format!("{i}.out.json"));
        let args: Vec<String> = case
            .args
            .iter()
            .map(|a| match a.as_str() {
                "{file}" => case
                    .file
                    .as_ref()
                    .expect("a case with {file} names its file")
                    .display()
                    .to_string(),
                "{out}" => out.display().to_string(),
                _ => a.clone(),
            })
            .collect();
        let outcome = run(&args, &dir, i);
        if let Some(why) = judge(&case, &outcome) {
            failures.push(format!("{}: {why}", case.name));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        failures.is_empty(),
        "{} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
