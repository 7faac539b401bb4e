//! Every `cargo run -- ...` command in the README runs and succeeds (outputs redirected to
//! a temporary folder), so that a new user's first commands work.

use crate::common::{root, run};

/// Splits a command line into words, honouring double quotes.
fn words(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut quoted = false;
    let mut any = false;
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                any = true;
            }
            c if c.is_whitespace() && !quoted => {
                if any {
                    out.push(std::mem::take(&mut word));
                    any = false;
                }
            }
            c => {
                word.push(c);
                any = true;
            }
        }
    }
    if any {
        out.push(word);
    }
    out
}

#[test]
fn readme_commands_run() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let joined = text.replace("\\\n", " ");
    let commands: Vec<&str> = joined
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("cargo run -- "))
        .collect();
    assert!(
        commands.len() >= 6,
        "README lists {} commands",
        commands.len()
    );
    let dir = tempfile::tempdir().unwrap();
    for (k, c) in commands.iter().enumerate() {
        let mut args = words(c.trim_start_matches("cargo run -- "));
        for i in 0..args.len() {
            if i > 0 && (args[i - 1] == "--out" || args[i - 1] == "--write-blade") {
                args[i] = dir
                    .path()
                    .join(format!("out{k}"))
                    .to_string_lossy()
                    .to_string();
            }
        }
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = run(&refs);
        assert!(
            o.status.success(),
            "README command failed: {c}\n{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

/// The README's mechanism table is what the bundled TBM mission prints now.
#[test]
fn readme_mechanism_table_is_current() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let m = root().join("missions/tbm850-loiter-dash.toml");
    let o = run(&["mission", m.to_str().unwrap()]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout).to_string();
    let lines: Vec<&str> = out.lines().collect();
    let start = lines
        .iter()
        .position(|l| l.starts_with("Mechanisms,"))
        .expect("the mission prints its mechanisms");
    let block = lines[start..start + 8].join("\n");
    assert!(
        text.contains(&block),
        "README's mechanism table is stale; the mission prints:\n{block}"
    );
}

/// The README's answer of the ISR patrol is what the bundled mission prints now: its first
/// lines, to the letter (issue 40: no figure in the README that is not the program's).
#[test]
fn readme_isr_answer_is_current() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let m = root().join("missions/tbm850-isr-patrol.toml");
    let o = run(&["mission", m.to_str().unwrap()]);
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout).to_string();
    let block: Vec<&str> = out
        .lines()
        .take_while(|l| !l.starts_with("warning"))
        .collect();
    let block = block.join("\n");
    let block = block.trim_end();
    assert!(block.lines().count() >= 5, "{block}");
    assert!(
        text.contains(&format!("```\n{block}\n```")),
        "README's ISR patrol answer is stale; the mission prints:\n{block}"
    );
}
