//! The layers are visible in the imports: no import cycle between the crate's top-level modules
//! (the physics — airfoil, section, rotor — never imports FMI, and the section knows nothing of
//! the rotor), nor between sibling files of one module (fmi2's attributes → model → variables →
//! instance → exports; the rotor's parameters → kernel → stepping). Read from the source text:
//! every `crate::a::b` and `super::b` path, in `use` items and inline, is an edge. And the rotor's
//! files stay within 600 lines each.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Module path of a source file: src/rotor/kernel.rs → ["rotor", "kernel"], src/rotor/mod.rs →
/// ["rotor"], src/lib.rs → [].
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap();
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod") | Some("lib")) {
        parts.pop();
    }
    parts
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            if p.file_name().unwrap() != "bin" {
                rust_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Paths the file refers to, as absolute module paths (segments after `crate::`, or `super::`
/// resolved against the file's module). Text after `//` and `#[cfg(test)]` modules are
/// ignored (tests may reach across layers).
fn references(text: &str, me: &[String], is_mod_file: bool) -> Vec<Vec<String>> {
    let code: String = match text.find("#[cfg(test)]") {
        Some(i) => text[..i].to_string(),
        None => text.to_string(),
    };
    let mut out = Vec::new();
    for line in code.lines() {
        let line = line.split("//").next().unwrap_or("");
        let bytes: Vec<char> = line.chars().collect();
        let s: String = bytes.iter().collect();
        for (start, kw) in s
            .match_indices("crate::")
            .map(|(i, _)| (i, "crate::"))
            .chain(s.match_indices("super::").map(|(i, _)| (i, "super::")))
        {
            if start > 0 && (bytes[start - 1].is_alphanumeric() || bytes[start - 1] == '_') {
                continue;
            }
            let rest = &s[start + kw.len()..];
            let mut segs: Vec<String> = Vec::new();
            let mut base: Vec<String> = if kw == "crate::" {
                Vec::new()
            } else {
                // `super` of a mod.rs file is its parent's parent only for the file itself:
                // in src/rotor/kernel.rs (module rotor::kernel) super = rotor.
                let mut b = me.to_vec();
                if !is_mod_file || !b.is_empty() {
                    b.pop();
                }
                b
            };
            let mut rest = rest;
            // chained super::super::
            while let Some(r) = rest.strip_prefix("super::") {
                base.pop();
                rest = r;
            }
            for seg in rest.split("::") {
                let ident: String = seg
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if ident.is_empty() {
                    break;
                }
                segs.push(ident);
                if !seg.chars().all(|c| c.is_alphanumeric() || c == '_') {
                    break;
                }
            }
            base.extend(segs);
            out.push(base);
        }
    }
    out
}

fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            match state.get(m.as_str()).copied().unwrap_or(0) {
                1 => {
                    let i = stack.iter().position(|x| x == m).unwrap();
                    let mut c = stack[i..].to_vec();
                    c.push(m.clone());
                    return Some(c);
                }
                0 => {
                    if let Some(c) = visit(m, g, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in graph.keys() {
        if state.get(n.as_str()).copied().unwrap_or(0) == 0 {
            let mut stack = Vec::new();
            if let Some(c) = visit(n, graph, &mut state, &mut stack) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn module_import_graph_has_no_cycles() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(&src, f)).collect();
    // Level 1: top-level modules. Level 2: sibling files under one parent.
    let mut top: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut siblings: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        let me = module_of(&src, f);
        if me.is_empty() {
            continue;
        }
        let is_mod = f.file_name().unwrap() == "mod.rs";
        let text = std::fs::read_to_string(f).unwrap();
        for r in references(&text, &me, is_mod) {
            // The longest existing module prefix of the referenced path.
            let target = (1..=r.len())
                .rev()
                .map(|n| r[..n].to_vec())
                .find(|p| modules.contains(p));
            let Some(t) = target else { continue };
            if t[0] != me[0] {
                top.entry(me[0].clone()).or_default().insert(t[0].clone());
            } else if me.len() >= 2
                && t.len() >= me.len()
                && t[..me.len() - 1] == me[..me.len() - 1]
                && t[me.len() - 1] != me[me.len() - 1]
            {
                // A sibling (or a sibling's child) of the same parent.
                let parent = me[..me.len() - 1].join("::");
                siblings
                    .entry(format!("{parent}::{}", me[me.len() - 1]))
                    .or_default()
                    .insert(format!("{parent}::{}", t[me.len() - 1]));
            }
        }
    }
    for physics in ["airfoil", "section", "rotor"] {
        for shell in ["fmi2", "fmi3"] {
            assert!(
                !top.get(physics).is_some_and(|s| s.contains(shell)),
                "{physics} imports {shell}: {:?}",
                top.get(physics)
            );
        }
    }
    // The core (the FMI 2.0 shell's instance, table and boundary) knows nothing of FMI 3.0;
    // the FMI 3.0 API is built on it.
    assert!(
        !top.get("fmi2").is_some_and(|s| s.contains("fmi3")),
        "fmi2 imports fmi3: {:?}",
        top.get("fmi2")
    );
    assert!(top["fmi3"].contains("fmi2"));
    assert!(
        !top.get("section").is_some_and(|s| s.contains("rotor")),
        "the section imports the rotor: {:?}",
        top.get("section")
    );
    if let Some(c) = find_cycle(&top) {
        panic!("import cycle between top-level modules: {}", c.join(" -> "));
    }
    if let Some(c) = find_cycle(&siblings) {
        panic!("import cycle between sibling files: {}", c.join(" -> "));
    }
    // The test sees the fmi2 layering (so it would see a cycle there).
    assert!(siblings["fmi2::variables"].contains("fmi2::model"));
    assert!(siblings["fmi2::instance"].contains("fmi2::variables"));
}

/// The files under `dir` (at least `min_files` of them), each within 600 lines.
fn assert_files_within_600_lines(dir: &str, min_files: usize) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut files = Vec::new();
    rust_files(&dir, &mut files);
    assert!(
        files.len() >= min_files,
        "{}: {} files",
        dir.display(),
        files.len()
    );
    let long: Vec<String> = files
        .iter()
        .map(|f| (f, std::fs::read_to_string(f).unwrap().lines().count()))
        .filter(|(_, n)| *n > 600)
        .map(|(f, n)| format!("{} ({n} lines)", f.display()))
        .collect();
    assert!(long.is_empty(), "over 600 lines: {long:?}");
}

/// Both shells stay split by responsibility: no source file under src/fmi2/ (the core and the
/// FMI 2.0 API) or src/fmi3/ grows past 600 lines.
#[test]
fn no_shell_source_file_is_over_600_lines() {
    for shell in ["src/fmi2", "src/fmi3"] {
        assert_files_within_600_lines(shell, 5);
    }
}

/// The rotor stays split by responsibility: no source file under src/rotor/ grows
/// past 600 lines, so that a new term lands in the file of its part rather than in one file
/// that holds everything again (src/rotor/mod.rs had reached 1 700 lines).
#[test]
fn no_rotor_source_file_is_over_600_lines() {
    assert_files_within_600_lines("src/rotor", 11);
}

/// The section model stays split by responsibility: no source file under src/section/ (its
/// stall layer included, one file a feature) grows past 600 lines.
#[test]
fn no_section_source_file_is_over_600_lines() {
    assert_files_within_600_lines("src/section", 10);
}
