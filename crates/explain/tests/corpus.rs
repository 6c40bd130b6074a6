//! Explanations of the upstream corpus (`../shared/corpus/upstream/*.pml`, read in place, never
//! copied): the human explanation of the models that are unfeasible and small enough to decide
//! in a test, and, for every model decided unfeasible within a short budget, a counterexample
//! that names an objective. The test prints a note and passes when the corpus is absent.

mod common;

use std::path::{Path, PathBuf};
use std::time::Duration;

use expect_test::expect;
use pursue_explain::{ExplainOptions, Explanation, explain};
use pursue_semantics::model::Model;
use pursue_solver::Verdict;
use pursue_translation::Profile;

fn corpus() -> Option<PathBuf> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/corpus/upstream");
    if folder.exists() {
        Some(folder)
    } else {
        println!("note: the upstream corpus is absent; the corpus explanations are skipped");
        None
    }
}

fn load(path: &Path) -> Option<(String, Model)> {
    let text = std::fs::read_to_string(path).ok()?;
    let model = pursue_semantics::analyze(&text).model?;
    Some((text, model))
}

fn explained(model: &Model, profile: Profile, limit: Duration) -> Explanation {
    let options = ExplainOptions {
        time_limit: Some(limit),
        subset_budget: Some(limit),
        ..ExplainOptions::default()
    };
    match explain(model, profile, &options) {
        Ok(explanation) => explanation,
        Err(error) => panic!("the corpus model does not solve: {error}"),
    }
}

/// Checks what every explained counterexample must satisfy.
fn check_play(name: &str, explanation: &Explanation) {
    common::check_counterexample(name, explanation);
    let Some(play) = &explanation.counterexample else { return };
    assert!(
        play.steps.windows(2).all(|pair| pair[0].time <= pair[1].time),
        "{name}: time goes back"
    );
}

/// The models of the corpus that are unfeasible and decided in well under a second (release;
/// docs/verdicts.md): their explanations in full.
#[test]
fn unfeasible_corpus_models_are_explained() {
    let Some(folder) = corpus() else { return };
    let cases = [
        ("wc2a", Profile::Paper),
        ("wc1", Profile::Original),
        ("wc2a", Profile::Original),
        ("wc2b", Profile::Original),
        ("eb2-experimental", Profile::Original),
    ];
    let mut out = String::new();
    for (name, profile) in cases {
        let Some((text, model)) = load(&folder.join(format!("{name}.pml"))) else {
            panic!("{name} does not check");
        };
        let explanation = explained(&model, profile, Duration::from_secs(60));
        let label = format!("{name} ({})", profile.name());
        assert_eq!(explanation.verdict(), Verdict::Unfeasible, "{label}");
        check_play(&label, &explanation);
        out.push_str(&format!("=== {label}\n{}", explanation.render_human(&model, &text)));
    }
    expect![[r#"
        === wc2a (paper)
        counterexample (the environment wins whatever the controller does):
          1. at 1.5: human (environment) does newBox at station [5:7]
               and the deadline of `if newBox then done within 30` starts
          2. at 29: human (environment) starts pickUpBoxH at station [7:7]
          3. at 95/3: the deadline of `if newBox then done within 30` passes [29:12]
          so the deadline of `if newBox then done within 30` passed: done did not follow newBox (at 1.5) by 31.5 (the play ends at 95/3) [29:12]
        === wc1 (original)
        counterexample (the environment wins whatever the controller does):
          1. at 1.5: human (environment) does newBox at station [6:7]
               and the deadline of `if newBox then putDownBox within 30` starts
          2. at 3: human (environment) starts pickUpBox at station [7:7]
          3. at 6: the controller gives up `if newBox then putDownBox within 30` (the original encoding's unguarded edge into lose) [19:12]
          so `if newBox then putDownBox within 30` is violated at 6: putDownBox had not followed newBox (at 1.5), and the controller had no better move than into lose [19:12]
        === wc2a (original)
        counterexample (the environment wins whatever the controller does):
          1. at 1.5: human (environment) does newBox at station [5:7]
               and the deadline of `if newBox then done within 30` starts
          2. at 3: human (environment) starts pickUpBoxH at station [7:7]
               and busyH becomes true
          3. at 6: the controller gives up `if newBox then done within 30` (the original encoding's unguarded edge into lose) [29:12]
          so `if newBox then done within 30` is violated at 6: done had not followed newBox (at 1.5), and the controller had no better move than into lose [29:12]
        === wc2b (original)
        counterexample (the environment wins whatever the controller does):
          1. at 1.5: human (environment) does newBox at station [5:7]
               and the deadline of `if newBox then done within 30` starts
          2. at 3: human (environment) starts pickUpBoxH at station [8:7]
               and busyH becomes true
          3. at 6: the controller gives up `if newBox then done within 30` (the original encoding's unguarded edge into lose) [35:12]
          so `if newBox then done within 30` is violated at 6: done had not followed newBox (at 1.5), and the controller had no better move than into lose [35:12]
        === eb2-experimental (original)
        counterexample (the environment wins whatever the controller does):
          1. at 1.5: bin (environment) moves from trashRoom to hallway [11:1]
          2. at 5.5: human (environment) does callBot at office [20:7]
               and the deadline of `if callBot then officeClean within 40` starts
          3. at 18.5: the controller gives up `if callBot then officeClean within 40` (the original encoding's unguarded edge into lose) [47:12]
          so `if callBot then officeClean within 40` is violated at 18.5: officeClean had not followed callBot (at 5.5), and the controller had no better move than into lose [47:12]
    "#]].assert_eq(&out);
}

/// Every corpus model, in both profiles, with a short budget: the ones found unfeasible have a
/// counterexample that names the objective it breaks.
#[test]
fn every_unfeasible_corpus_verdict_has_a_named_counterexample() {
    let Some(folder) = corpus() else { return };
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&folder)
        .expect("the corpus folder reads")
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "pml"))
        .collect();
    paths.sort();
    let mut unfeasible = 0;
    for path in &paths {
        let Some((_, model)) = load(path) else { continue };
        for profile in [Profile::Paper, Profile::Original] {
            let explanation = explained(&model, profile, Duration::from_secs(1));
            if explanation.verdict() == Verdict::Unfeasible {
                check_play(&format!("{} ({})", path.display(), profile.name()), &explanation);
                unfeasible += 1;
            }
        }
    }
    assert!(unfeasible >= 5, "only {unfeasible} unfeasible corpus games decided");
}
