//! The project's example models in `examples/`: every one checks cleanly, except the paper's
//! Drug Delivery model, whose deliberate typo must be reported exactly, with its fix.

use std::path::{Path, PathBuf};

use expect_test::expect;
use pursue_semantics::{Analysis, Severity, TextRange, analyze};

fn examples_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// Every `.pml` file of `examples/`, sorted by name, with its text.
fn examples() -> Vec<(String, String)> {
    let folder = examples_folder();
    let entries = std::fs::read_dir(&folder)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", folder.display()));
    let mut files: Vec<(String, String)> = entries
        .map(|entry| entry.expect("a readable directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "pml"))
        .map(|path| {
            let name =
                path.file_name().and_then(|n| n.to_str()).expect("a UTF-8 file name").to_owned();
            let text = std::fs::read_to_string(&path)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
            (name, text)
        })
        .collect();
    files.sort();
    files
}

/// The 1-based line and column of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let line = text[..offset].matches('\n').count() + 1;
    let column = offset - text[..offset].rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

fn slice(text: &str, range: TextRange) -> &str {
    &text[usize::from(range.start())..usize::from(range.end())]
}

/// One line per diagnostic, `file: severity code line:col message`, or `file: ok`.
fn summary(files: &[(String, String)]) -> String {
    let mut out = String::new();
    for (name, text) in files {
        let analysis = analyze(text);
        if analysis.diagnostics.is_empty() {
            out.push_str(&format!("{name}: ok\n"));
        }
        for d in &analysis.diagnostics {
            let (line, column) = line_column(text, usize::from(d.range.start()));
            out.push_str(&format!(
                "{name}: {} {} {line}:{column} {}\n",
                d.severity.as_str(),
                d.code,
                d.message
            ));
        }
    }
    out
}

/// The Appendix declares `bumpIntc` and uses `bumpInto`: each use, and nothing else, is an
/// error, and each offers the change to `bumpIntc`.
fn check_drug_delivery(text: &str, analysis: &Analysis) {
    let errors: Vec<_> =
        analysis.diagnostics.iter().filter(|d| d.severity == Severity::Error).collect();
    let uses = analysis.references.iter().filter(|r| slice(text, r.range) == "bumpInto").count();
    assert_eq!(uses, 3, "the Appendix uses `bumpInto` three times");
    assert_eq!(errors.len(), uses, "{errors:#?}");
    for error in errors {
        assert_eq!(error.code, "unknown-name", "{error:#?}");
        assert_eq!(slice(text, error.range), "bumpInto", "{error:#?}");
        let renames: Vec<_> = error
            .fixes
            .iter()
            .filter(|fix| {
                fix.edits.len() == 1
                    && fix.edits[0].range == error.range
                    && fix.edits[0].new_text == "bumpIntc"
            })
            .collect();
        assert_eq!(renames.len(), 1, "no fix to `bumpIntc`: {error:#?}");
    }
    assert!(analysis.model.is_none());
}

#[test]
fn examples_check_as_expected() {
    let files = examples();
    assert!(
        files.iter().any(|(name, _)| name == "drug-delivery.pml"),
        "examples/drug-delivery.pml is missing"
    );
    for (name, text) in &files {
        let analysis = analyze(text);
        if name == "drug-delivery.pml" {
            check_drug_delivery(text, &analysis);
            continue;
        }
        let problems: Vec<_> = analysis
            .diagnostics
            .iter()
            .filter(|d| matches!(d.severity, Severity::Error | Severity::Warning))
            .collect();
        assert!(problems.is_empty(), "{name}: {problems:#?}");
        assert!(analysis.model.is_some(), "{name} has no model");
    }
    expect![[r#"
        catch-the-thief-baton.pml: ok
        catch-the-thief.pml: ok
        drug-delivery.pml: error unknown-name 72:43 unknown event `bumpInto`; did you mean `bumpIntc`?
        drug-delivery.pml: error unknown-name 75:82 unknown event `bumpInto`; did you mean `bumpIntc`?
        drug-delivery.pml: error unknown-name 78:18 unknown event or state `bumpInto`; did you mean `bumpIntc`?
        ecobot.pml: ok
        patrol.pml: ok
        security-team.pml: ok
        work-cell.pml: ok
    "#]].assert_eq(&summary(&files));
}
