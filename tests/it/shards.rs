//! Sharded sweeps (issue 14): four parts merged give the unsharded sweep byte for byte;
//! `merge` refuses missing, duplicate and foreign parts; `--shard auto` reads a Slurm job
//! array; `--format csv` and the summary of a sweep written to files.

use crate::common::*;
use std::path::Path;
use std::process::Command;

const VARY: [&str; 4] = [
    "--vary",
    "dash.speed=250kt..310kt:4",
    "--vary",
    "loiter.duration=1h..4h:3",
];

fn sweep_into(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["sweep".to_string(), tbm_mission()];
    args.extend(VARY.iter().map(|s| s.to_string()));
    args.extend(extra.iter().map(|s| s.to_string()));
    args.extend(["--out".to_string(), out.to_str().unwrap().to_string()]);
    run(&args)
}

#[test]
fn four_shards_merged_are_the_unsharded_sweep_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = sweep_into(&d.join("full"), &[]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // With --out the terminal gets a summary, not every row.
    let summary = String::from_utf8_lossy(&o.stdout);
    assert!(
        summary.contains("Sweep of 12 points") && summary.contains("Largest saving"),
        "{summary}"
    );
    // Six lines of figures and one per kind of warning (two here).
    assert!(summary.lines().count() <= 10, "{summary}");
    let parts: Vec<String> = (1..=4)
        .map(|i| {
            let p = d.join(format!("part{i}"));
            let o = sweep_into(&p, &["--shard", &format!("{i}/4")]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            assert!(p.join("part.json").is_file());
            p.to_str().unwrap().to_string()
        })
        .collect();
    // Given in another order: the merge sorts by point.
    let merged = d.join("merged");
    let mut args = vec!["merge".to_string(), merged.to_str().unwrap().to_string()];
    args.extend(parts.iter().rev().cloned());
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["sweep.csv", "sweep.md", "saving.svg", "sweep.parquet"] {
        let a = std::fs::read(d.join("full").join(f)).unwrap();
        let b = std::fs::read(merged.join(f)).unwrap();
        assert!(a == b, "{f} differs");
    }
    // Refused: a missing part, a part given twice, a part of another sweep.
    let refuse = |extra: Vec<String>, says: &str| {
        let mut args = vec![
            "merge".to_string(),
            d.join("x").to_str().unwrap().to_string(),
        ];
        args.extend(extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2));
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(says), "{e}");
        assert!(!d.join("x").exists());
    };
    refuse(parts[..3].to_vec(), "shards 4/4");
    refuse([parts.clone(), vec![parts[0].clone()]].concat(), "in both");
    let other = d.join("other");
    let mut args = vec!["sweep".to_string(), tbm_mission()];
    args.extend(
        [
            "--vary",
            "dash.speed=250kt..310kt:4",
            "--vary",
            "loiter.duration=1h..5h:3",
        ]
        .map(String::from),
    );
    args.extend(["--shard", "4/4", "--out", other.to_str().unwrap()].map(String::from));
    assert!(run(&args).status.success());
    refuse(
        [
            parts[..3].to_vec(),
            vec![other.to_str().unwrap().to_string()],
        ]
        .concat(),
        "different sweeps",
    );
    refuse(
        vec![d.join("full").to_str().unwrap().to_string()],
        "not a part",
    );
    // The output one of the parts (issue 22, case 6): refused before anything is written,
    // the part left as it was.
    let before = std::fs::read(Path::new(&parts[0]).join("part.json")).unwrap();
    let mut args = vec!["merge".to_string(), parts[0].clone()];
    args.extend(parts.iter().cloned());
    let o = run(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("also one of the parts"));
    assert_eq!(
        std::fs::read(Path::new(&parts[0]).join("part.json")).unwrap(),
        before
    );
}

#[test]
fn shard_auto_reads_a_slurm_job_array() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    assert!(
        sweep_into(&d.join("part3"), &["--shard", "3/4"])
            .status
            .success()
    );
    let mut args = vec!["sweep".to_string(), tbm_mission()];
    args.extend(VARY.iter().map(|s| s.to_string()));
    args.extend(["--shard", "auto", "--out"].map(String::from));
    args.push(d.join("auto").to_str().unwrap().to_string());
    // Task 12 of an array 10-13: shard 3/4.
    let o = Command::new(env!("CARGO_BIN_EXE_proptrade"))
        .args(&args)
        .env("SLURM_ARRAY_TASK_ID", "12")
        .env("SLURM_ARRAY_TASK_MIN", "10")
        .env("SLURM_ARRAY_TASK_MAX", "13")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let a = std::fs::read(d.join("part3/sweep.csv")).unwrap();
    let b = std::fs::read(d.join("auto/sweep.csv")).unwrap();
    assert!(a == b);
    // Outside a job array: a clear error.
    let o = Command::new(env!("CARGO_BIN_EXE_proptrade"))
        .args(&args[..args.len() - 2])
        .env_remove("SLURM_ARRAY_TASK_ID")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("SLURM_ARRAY_TASK_ID"));
    // A stepped array (--array=1-7:2) and a COUNT that disagrees with MIN..MAX (issue 22,
    // case 7): refused by every task alike, before any work.
    for (id, vars, says) in [
        (
            "1",
            [
                ("SLURM_ARRAY_TASK_STEP", "2"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            "steps by 2",
        ),
        (
            "3",
            [
                ("SLURM_ARRAY_TASK_STEP", "2"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            "steps by 2",
        ),
        (
            "1",
            [
                ("SLURM_ARRAY_TASK_COUNT", "3"),
                ("SLURM_ARRAY_TASK_STEP", "1"),
            ],
            "disagrees",
        ),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_proptrade"))
            .args(&args)
            .env("SLURM_ARRAY_TASK_ID", id)
            .env("SLURM_ARRAY_TASK_MIN", "1")
            .env("SLURM_ARRAY_TASK_MAX", "7")
            .envs(vars)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "task {id}");
        assert!(
            String::from_utf8_lossy(&o.stderr).contains(says),
            "task {id}"
        );
    }
}

#[test]
fn sweep_prints_csv_and_notes_a_rederived_cd0() {
    let mut args = vec!["sweep".to_string(), tbm_mission()];
    args.extend(VARY.iter().map(|s| s.to_string()));
    args.extend(["--format".to_string(), "csv".to_string()]);
    let o = run(&args);
    assert!(o.status.success());
    let csv = String::from_utf8_lossy(&o.stdout);
    assert!(
        csv.starts_with("point,dash.speed_kt,loiter.duration_h,"),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), 13);
    // The terminal table: the varied values in words with units, the saving and the status,
    // narrow; every column in the CSV.
    let mut args = vec!["sweep".to_string(), tbm_mission()];
    args.extend(VARY.iter().map(|s| s.to_string()));
    let table = String::from_utf8_lossy(&run(&args).stdout).to_string();
    assert!(
        table.starts_with("point  dash speed [kt]  loiter duration [h]  shaft energy saving"),
        "{table}"
    );
    // The table narrow (the warnings' texts after it are prose, one per kind).
    assert!(
        table
            .lines()
            .take_while(|l| !l.starts_with("(every column"))
            .all(|l| l.chars().count() <= 120),
        "{table}"
    );
    // Issue 40, item 3: each point's warnings counted in the table, their texts once after
    // it, none printed before the answer on stderr.
    assert!(table.contains("warnings  status"), "{table}");
    let after = table.split("(every column").nth(1).unwrap_or_default();
    assert!(
        after.contains("Warnings (the codes") && after.contains(" at "),
        "{table}"
    );
    let err = String::from_utf8_lossy(&run(&args).stderr).to_string();
    assert!(!err.contains("warning:"), "{err}");
    assert!(
        // The durations 1, 2.5, 4 h read so (not 1, 2, 4: rounded to the fewest digits).
        table.contains("\n    0              250                  1.0"),
        "{table}"
    );
    // Varying the dash that derives CD0 makes every point another airframe: said on stderr.
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("different airframe"), "{e}");
}

/// More shards than points (issue 22, case 6): the empty part of a fuel sweep has the same
/// columns as the others, and the parts merge into the unsharded sweep.
#[test]
fn an_empty_part_of_a_fuel_sweep_merges() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let isr = root().join("missions/tbm850-isr-patrol.toml");
    let sweep = |out: &Path, shard: Option<&str>| {
        let mut args = vec![
            "sweep".to_string(),
            isr.to_str().unwrap().to_string(),
            "--vary".into(),
            "loiter.duration=2h..3h:2".into(),
            "--out".into(),
            out.to_str().unwrap().to_string(),
        ];
        if let Some(s) = shard {
            args.extend(["--shard".to_string(), s.to_string()]);
        }
        let o = run(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    sweep(&d.join("full"), None);
    let parts: Vec<String> = (1..=3)
        .map(|i| {
            let p = d.join(format!("p{i}"));
            sweep(&p, Some(&format!("{i}/3")));
            p.to_str().unwrap().to_string()
        })
        .collect();
    let empty = std::fs::read_to_string(Path::new(&parts[2]).join("sweep.csv")).unwrap();
    let full = std::fs::read_to_string(d.join("full").join("sweep.csv")).unwrap();
    assert_eq!(
        empty.lines().next(),
        full.lines().next(),
        "the empty part's header"
    );
    assert!(empty.lines().next().unwrap().contains("fuel_saving_kg"));
    let merged = d.join("merged");
    let mut args = vec!["merge".to_string(), merged.to_str().unwrap().to_string()];
    args.extend(parts.iter().cloned());
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "sweep.csv",
        "sweep.md",
        "saving.svg",
        "lost_energy_saving.svg",
    ] {
        let a = std::fs::read(d.join("full").join(f)).unwrap();
        let b = std::fs::read(merged.join(f)).unwrap();
        assert!(a == b, "{f} differs");
    }
}
