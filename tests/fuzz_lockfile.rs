//! fuzz/Cargo.lock is current, so that `fuzz/run.sh` (which builds `--locked`) works from a
//! clean clone without rewriting a tracked file: every package that the crate pulls in through
//! the fuzz lockfile (the closure of its entry there) has a version that the crate's own
//! Cargo.lock has too, and the crate's entry lists every dependency of Cargo.toml's
//! [dependencies]. (A dependency added or bumped in the crate without updating fuzz/Cargo.lock
//! fails here.) Read from the files, offline.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// name -> (version, dependency entries — "name" or "name version" —) of a Cargo.lock.
fn packages(text: &str) -> BTreeMap<String, Vec<(String, BTreeSet<String>)>> {
    let mut out: BTreeMap<String, Vec<(String, BTreeSet<String>)>> = BTreeMap::new();
    for block in text.split("[[package]]").skip(1) {
        let field = |key: &str| {
            block
                .lines()
                .find_map(|l| l.strip_prefix(&format!("{key} = \"")))
                .map(|v| v.trim_end_matches('"').to_string())
        };
        let (Some(name), Some(version)) = (field("name"), field("version")) else {
            continue;
        };
        let deps: BTreeSet<String> = match block.find("dependencies = [") {
            Some(i) => block[i..]
                .lines()
                .skip(1)
                .take_while(|l| !l.starts_with(']'))
                .map(|l| l.trim().trim_matches(|c| c == '"' || c == ',').to_string())
                .collect(),
            None => BTreeSet::new(),
        };
        out.entry(name).or_default().push((version, deps));
    }
    out
}

/// The names in Cargo.toml's [dependencies] table.
fn normal_dependencies(manifest: &str) -> BTreeSet<String> {
    let start = manifest.find("\n[dependencies]\n").expect("[dependencies]");
    manifest[start + 16..]
        .lines()
        .take_while(|l| !l.starts_with('['))
        .filter_map(|l| l.split_once('=').map(|(k, _)| k.trim().to_string()))
        .filter(|k| !k.is_empty() && !k.starts_with('#'))
        .collect()
}

#[test]
fn the_fuzz_lockfile_matches_the_crate() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
    let main = packages(&read("Cargo.lock"));
    let fuzz = packages(&read("fuzz/Cargo.lock"));
    let fix = "regenerate it: cargo metadata --manifest-path fuzz/Cargo.toml --format-version 1 > /dev/null, and commit fuzz/Cargo.lock";
    // The closure of the crate's entry in the fuzz lockfile.
    let mut todo = vec![("rotor-airloads".to_string(), None::<String>)];
    let mut seen = BTreeSet::new();
    let mut stale = Vec::new();
    while let Some((name, version)) = todo.pop() {
        let Some(versions) = fuzz.get(&name) else {
            continue;
        };
        let Some((v, deps)) = versions
            .iter()
            .find(|(v, _)| version.as_ref().is_none_or(|w| w == v))
        else {
            continue;
        };
        if !seen.insert((name.clone(), v.clone())) {
            continue;
        }
        if !main
            .get(&name)
            .is_some_and(|m| m.iter().any(|(w, _)| w == v))
        {
            stale.push(format!("{name} {v}"));
        }
        for d in deps {
            let mut it = d.split(' ');
            let n = it.next().unwrap_or_default().to_string();
            todo.push((n, it.next().map(str::to_string)));
        }
    }
    assert!(seen.len() > 20, "{} packages in the closure", seen.len());
    assert!(
        stale.is_empty(),
        "fuzz/Cargo.lock is stale: {stale:?}; {fix}"
    );
    let ours: BTreeSet<&str> = fuzz
        .get("rotor-airloads")
        .expect("rotor-airloads in fuzz/Cargo.lock")[0]
        .1
        .iter()
        .map(|d| d.split(' ').next().unwrap_or_default())
        .collect();
    let missing: Vec<String> = normal_dependencies(&read("Cargo.toml"))
        .into_iter()
        .filter(|d| !ours.contains(d.as_str()))
        .collect();
    assert!(
        missing.is_empty(),
        "fuzz/Cargo.lock lacks dependencies of the crate: {missing:?}; {fix}"
    );
    assert!(fuzz.contains_key("afl"), "the fuzz lockfile pins afl");
}
