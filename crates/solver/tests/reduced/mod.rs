//! What the tests of a reduction (symmetry, dead processes) share: the run with the reduction
//! must be a run of the network itself.

use pursue_solver::simulate::{LoadedStrategy, replay, simulate};
use pursue_solver::{Query, Solution, Verdict};
use pursue_tga::Network;

/// What one seed showed.
pub struct Compared {
    pub verdict: Verdict,
    pub reduced_states: usize,
    pub full_states: usize,
}

/// The reduced run's counterexample, which an unfeasible game must have, replays on the
/// network, and its strategy never loses there in 40 random plays. `describe` names the game.
pub fn plays_on_the_network(
    network: &Network,
    query: &Query,
    reduced: &Solution,
    seed: u64,
    describe: &dyn Fn() -> String,
) -> Result<(), String> {
    if let Some(play) = &reduced.counterexample {
        replay(network, query, play)
            .map_err(|e| format!("{e}\n{}\n{}", play.to_text(network), describe()))?;
    } else if reduced.verdict == Verdict::Unfeasible {
        return Err(format!("no counterexample\n{}", describe()));
    }
    if let Some(strategy) = &reduced.strategy {
        let loaded = LoadedStrategy::from_json(network, &strategy.to_json(network))?;
        let report = simulate(network, query, &loaded, 40, 60, seed | 1);
        if let Some(loss) = report.losses.first() {
            return Err(format!(
                "the strategy lost: {loss}\n{}\n{}",
                strategy.to_text(network),
                describe()
            ));
        }
    }
    Ok(())
}
