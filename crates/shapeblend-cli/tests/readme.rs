//! The README's examples run as written in the folder `shapeblend demo` writes (its keys,
//! `a.json`, `b.json`, `a.svg`, `b.svg`, `walk.svg`, `run.svg`, are there for them). The font
//! example names `Inter.var.ttf`, which the README says to bring (the repository's copy is put
//! beside the keys); `bench` lines run at the smallest size only (a test is not a benchmark).

use std::path::Path;

mod common;
use common::bin;

/// The `shapeblend …` lines of the `sh` blocks of the README's sections `## Use` and
/// `## Measure`, without their trailing comments.
fn examples(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let (mut section, mut in_sh) = (String::new(), false);
    for line in readme.lines() {
        if let Some(h) = line.strip_prefix("## ") {
            section = h.trim().to_string();
        } else if line.starts_with("```") {
            in_sh = !in_sh && line.trim() == "```sh";
        } else if in_sh && (section == "Use" || section == "Measure") {
            if let Some(cmd) = line.strip_prefix("shapeblend ") {
                let cmd = cmd.split(" # ").next().unwrap_or(cmd).trim();
                out.push(cmd.to_string());
            }
        }
    }
    out
}

#[test]
fn readme_examples_run_after_the_demo() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README.md");
    let lines = examples(&readme);
    assert!(
        lines.len() >= 9,
        "only {} examples found: {lines:?}",
        lines.len()
    );
    let d = tempfile::tempdir().expect("a folder");
    let demo = bin()
        .current_dir(d.path())
        .args(["demo", "--frames", "6"])
        .output()
        .expect("spawn");
    assert!(
        demo.status.success(),
        "{}",
        String::from_utf8_lossy(&demo.stderr)
    );
    let dir = d.path().join("shapeblend-demo");
    std::fs::copy(
        root.join("crates/shapeblend-io/tests/data/Inter.var.ttf"),
        dir.join("Inter.var.ttf"),
    )
    .expect("copy the font");
    for line in &lines {
        let mut args: Vec<String> = line.split_whitespace().map(str::to_string).collect();
        if args[0] == "bench" {
            if let Some(k) = args.iter().position(|a| a == "--sizes") {
                args[k + 1] = "230".into();
            }
        }
        let o = bin().current_dir(&dir).args(&args).output().expect("spawn");
        assert!(
            o.status.success(),
            "shapeblend {line}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        if let Some(k) = args.iter().position(|a| a == "-o") {
            let out = dir.join(&args[k + 1]);
            let size = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
            assert!(
                size > 0,
                "shapeblend {line}: {} is missing or empty",
                out.display()
            );
        } else {
            assert!(!o.stdout.is_empty(), "shapeblend {line} printed nothing");
        }
    }
}
