//! End-to-end tests of `pursue bench`: which files are solved or skipped, and the columns that
//! do not depend on the machine (verdict, explored states, strategy size). Times and memory are
//! masked once their shape is checked.

mod common;

use std::path::PathBuf;

use expect_test::{Expect, expect};

const FEASIBLE: &str =
    "poi a\nevent e\nagent bot controllable location a can_do e\nobjective: do e\n";
const UNFEASIBLE: &str = "poi a\nevent e\nagent bot location a can_do e\nobjective: do e\n";
const BROKEN: &str = "poi a\nevent e\nagent bot location b can_do e\nobjective: do e\n";

/// A folder `models` with two models that check clean, one that does not and a file that is no
/// model, in a scratch folder of the test's own (`tag`).
fn models(tag: &str) -> PathBuf {
    let folder = common::scratch_folder(&format!("bench-{tag}")).join("models");
    std::fs::create_dir_all(&folder).expect("models folder");
    common::model_file(&folder, "won.pml", FEASIBLE);
    common::model_file(&folder, "lost.pml", UNFEASIBLE);
    common::model_file(&folder, "broken.pml", BROKEN);
    common::model_file(&folder, "notes.txt", "not a model");
    folder
}

/// Runs `pursue bench` beside the folder `models`.
fn bench(tag: &str, args: &[&str]) -> std::process::Output {
    let folder = models(tag);
    let mut all = vec!["bench"];
    all.extend_from_slice(args);
    common::run(folder.parent().expect("scratch folder"), &all)
}

/// The JSON lines, with times and memory checked to be numbers and masked.
fn check_json(tag: &str, args: &[&str], expect: Expect) {
    let output = bench(tag, args);
    let has_rss = std::path::Path::new("/proc/self/status").exists();
    let mut lines = String::new();
    for line in String::from_utf8_lossy(&output.stdout).lines() {
        let mut value: serde_json::Value = serde_json::from_str(line).expect("a JSON line");
        if let Some(object) = value.as_object_mut() {
            for key in ["median_ms", "peak_memory_bytes", "bytes_per_state"] {
                if let Some(field) = object.get_mut(key) {
                    assert!(field.is_number(), "{key} is a number: {line}");
                    *field = "<masked>".into();
                }
            }
            for key in ["peak_rss_bytes", "rss_bytes_per_state"] {
                if let Some(field) = object.get_mut(key) {
                    assert_eq!(field.is_number(), has_rss, "{key} is known on Linux: {line}");
                    *field = "<masked>".into();
                }
            }
            if let Some(times) = object.get_mut("times_ms").and_then(|t| t.as_array_mut()) {
                for time in times {
                    assert!(time.is_number(), "a time is a number: {line}");
                    *time = "<masked>".into();
                }
            }
        }
        lines.push_str(&value.to_string());
        lines.push('\n');
    }
    expect.assert_eq(&common::transcript(&output, &lines));
}

#[test]
fn a_folder_in_json() {
    check_json(
        "folder",
        &["--runs", "1", "--format", "json", "--semantics", "paper", "models"],
        expect![[r#"
            status: Some(0)
            stdout:
            {"model":"models/broken.pml","skipped":"1 error (first, line 3: [unknown-name] unknown point of interest `b`)"}
            {"bytes_per_state":"<masked>","evaluations":1,"explored_states":2,"median_ms":"<masked>","model":"models/lost.pml","peak_memory_bytes":"<masked>","peak_rss_bytes":"<masked>","profile":"paper","reason":null,"rss_bytes_per_state":"<masked>","strategy":null,"times_ms":["<masked>"],"verdict":"unfeasible"}
            {"bytes_per_state":"<masked>","evaluations":1,"explored_states":2,"median_ms":"<masked>","model":"models/won.pml","peak_memory_bytes":"<masked>","peak_rss_bytes":"<masked>","profile":"paper","reason":null,"rss_bytes_per_state":"<masked>","strategy":{"rules":2,"states":1},"times_ms":["<masked>"],"verdict":"feasible"}
            stderr:
        "#]],
    );
}

#[test]
fn runs_are_repeated_for_the_median() {
    check_json(
        "runs",
        &["--runs", "3", "--format", "json", "--semantics", "original", "models/won.pml"],
        expect![[r#"
            status: Some(0)
            stdout:
            {"bytes_per_state":"<masked>","evaluations":4,"explored_states":4,"median_ms":"<masked>","model":"models/won.pml","peak_memory_bytes":"<masked>","peak_rss_bytes":"<masked>","profile":"original","reason":null,"rss_bytes_per_state":"<masked>","strategy":{"rules":4,"states":2},"times_ms":["<masked>","<masked>","<masked>"],"verdict":"feasible"}
            stderr:
        "#]],
    );
}

#[test]
fn the_table_is_aligned() {
    let output =
        bench("table", &["--runs", "1", "models/won.pml", "models/broken.pml", "models/lost.pml"]);
    assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
    let stdout = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    let header = lines[0];
    // Every solved row ends where the header does, and each column starts where its name does.
    let rows: Vec<&str> = lines.iter().copied().filter(|line| !line.contains("skipped")).collect();
    for row in &rows {
        assert_eq!(row.len(), header.len(), "{row:?} is as long as {header:?}");
    }
    let column = |name: &str| header.find(name).expect("a column");
    for row in &rows[1..] {
        assert_eq!(&row[column("profile") - 2..column("profile")], "  ", "{row:?}");
        assert_ne!(&row[column("profile")..column("profile") + 1], " ", "{row:?}");
        assert_ne!(&row[column("verdict")..column("verdict") + 1], " ", "{row:?}");
    }
    // The deterministic columns; times and memory are masked.
    let shown: Vec<String> = lines
        .iter()
        .map(|line| {
            let words: Vec<&str> = line.split_whitespace().collect();
            if line.contains("skipped") || line.starts_with("model ") {
                line.to_string()
            } else {
                format!("{} <times and memory>", words[..5].join(" "))
            }
        })
        .collect();
    expect![[r#"
        model              profile   verdict               states       strategy   median ms   est. peak    peak RSS   B/state  RSS B/state
        models/won.pml paper feasible 2 1+2 <times and memory>
        models/won.pml original feasible 4 2+4 <times and memory>
        models/broken.pml  skipped: 1 error (first, line 3: [unknown-name] unknown point of interest `b`)
        models/lost.pml paper unfeasible 2 - <times and memory>
        models/lost.pml original unfeasible 4 - <times and memory>
    "#]]
    .assert_eq(&(shown.join("\n") + "\n"));
}

#[test]
fn paths_that_are_not_models_are_usage_errors() {
    for args in [&["missing.pml"][..], &["--timeout", "0", "models/won.pml"], &["models/.."]] {
        let output = bench("usage", args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(output.stdout.is_empty(), "{args:?}: {}", String::from_utf8_lossy(&output.stdout));
    }
}

#[test]
fn an_undecided_run_is_not_repeated() {
    let example = common::repository_file("examples/catch-the-thief.pml");
    let output = bench(
        "undecided",
        &["--runs", "3", "--max-memory", "0", "--format", "json", "--semantics", "paper", &example],
    );
    assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
    let row: serde_json::Value = serde_json::from_slice(&output.stdout).expect("one JSON row");
    let shown = (
        &row["verdict"],
        &row["reason"],
        &row["strategy"],
        &row["times_ms"].as_array().map(Vec::len),
    );
    expect![[r#"(String("unknown"), String("memory"), Null, Some(1))"#]]
        .assert_eq(&format!("{shown:?}"));
}
