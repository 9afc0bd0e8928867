//! Dispersion campaigns: a campaign flown as two shards and merged is the
//! campaign flown whole, byte for byte (every file), because each run's
//! random stream depends on (S, i) alone; merging rejects shards that do
//! not make one campaign. (The store is fired, so the lateral figures
//! disperse too.)
//!
//! The campaign is the issue's `montecarlo cobra --runs 64` (with the store
//! fired under the nominal SMC, so that the lateral figures disperse too),
//! through the library calls the command wraps; ≈ 2–3 min in a debug build
//! on 2 loaded cores. `.ci/run` also compares the command's own output with
//! `cmp`.

use kanegen_flight::smc::SmcVariant;
use kanegen_scenarios::montecarlo::{
    fly_campaign, merge, run_seed, shard_range, write_campaign, Campaign, CampaignError, Scenario,
    Shard,
};
use std::path::{Path, PathBuf};

const RUNS: usize = 64;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kanegen-mc-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("dir")
        .map(|e| {
            let e = e.expect("entry");
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).expect("read"),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn shards_merge_into_the_whole_campaign_byte_for_byte() {
    let campaign = |shard| Campaign {
        scenario: Scenario::Cobra,
        runs: RUNS,
        seed: 2026,
        shard,
        store: Some(SmcVariant::Nominal),
    };
    let whole = campaign(Shard::ALL);
    let whole_dir = scratch("whole");
    let records = fly_campaign(&whole, false).expect("campaign");
    assert_eq!(records.len(), RUNS);
    // the draws differ from run to run, and so do the outcomes
    assert!(records.windows(2).all(|w| w[0].seed != w[1].seed));
    assert!(records
        .windows(2)
        .any(|w| w[0].max_beta != w[1].max_beta || w[0].alpha_error != w[1].alpha_error));
    write_campaign(&whole_dir, &whole, &records).expect("write");

    let mut shard_dirs = Vec::new();
    for k in 1..=2 {
        let c = campaign(Shard { index: k, count: 2 });
        let dir = scratch(&format!("shard{k}"));
        let r = fly_campaign(&c, false).expect("shard");
        assert_eq!(
            r.iter().map(|x| x.run).collect::<Vec<_>>(),
            shard_range(RUNS, c.shard).collect::<Vec<_>>()
        );
        write_campaign(&dir, &c, &r).expect("write shard");
        shard_dirs.push(dir);
    }
    let merged_dir = scratch("merged");
    // in either order
    merge(&[shard_dirs[1].clone(), shard_dirs[0].clone()], &merged_dir).expect("merge");
    let (a, b) = (files(&whole_dir), files(&merged_dir));
    assert_eq!(
        a.iter().map(|x| &x.0).collect::<Vec<_>>(),
        b.iter().map(|x| &x.0).collect::<Vec<_>>()
    );
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        assert!(
            x == y,
            "{name} differs between the whole campaign and the merge"
        );
    }

    // one shard alone is not the campaign
    let err = merge(&shard_dirs[..1], &scratch("half")).expect_err("half a campaign");
    assert!(matches!(err, CampaignError::Mismatch(_)), "{err}");
    for d in shard_dirs.iter().chain([&whole_dir, &merged_dir]) {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn shards_partition_the_runs_and_seeds_depend_on_s_and_i_only() {
    for (runs, m) in [(64, 2), (10, 3), (3, 5), (0, 1)] {
        let mut all = Vec::new();
        for k in 1..=m {
            all.extend(shard_range(runs, Shard { index: k, count: m }));
        }
        assert_eq!(all, (0..runs).collect::<Vec<_>>());
    }
    assert_eq!(run_seed(7, 3), run_seed(7, 3));
    assert_ne!(run_seed(7, 3), run_seed(7, 4));
    assert_ne!(run_seed(7, 3), run_seed(8, 3));
    assert!(matches!(
        Shard::parse("3/2"),
        Err(CampaignError::BadShard(_))
    ));
    assert!(matches!(
        Shard::parse("0/2"),
        Err(CampaignError::BadShard(_))
    ));
    assert!(matches!(Shard::parse("x"), Err(CampaignError::BadShard(_))));
    assert_eq!(
        Shard::parse("2/4").expect("shard"),
        Shard { index: 2, count: 4 }
    );
    assert!(matches!(
        Scenario::parse("loop"),
        Err(CampaignError::UnknownScenario(_))
    ));
}
