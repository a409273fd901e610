//! No two modules of src/ import each other, directly or around a loop: every crate's modules
//! (the library's and each binary's) form a graph by the paths their code names (`use` trees and
//! `crate::`/`super::`/`self::` paths, names a `use` bound, child modules), and the test fails
//! on any strongly connected part of more than one module, naming its modules and the lines
//! that import. What both sides of a would-be circle need goes into a leaf module instead.
//!
//! A module naming its own descendants is not an import (children are parts of their parent, and
//! a facade's `pub use child::…` is how Rust presents them); a child naming its parent's items is.
//!
//! The reading is lexical (comments, strings and character literals removed; inline `mod x { … }`
//! blocks are modules of their own), which is all that Rust's module paths need: a path names a
//! module where a prefix of it is one; the deepest such module is what it depends on.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A module: its crate ("lib", or a binary's name) and its path in the crate (empty: the root).
type Module = (String, Vec<String>);

/// Import circles that another branch removes; each listed exactly, so that any other circle,
/// or a larger one through these modules, still fails.
const KNOWN: &[&[&str]] = &[
    // src/core's plant ↔ integrator/exponential: the stick-slip branch moves what both need into
    // a leaf module (issue 25, "core plant ↔ integrator is another helper's").
    &["lib::core::exponential", "lib::core::integrator", "lib::core::plant"],
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module a file of src/ is, by the crate layout cargo uses (no `#[path]` here).
fn module_of(src: &Path, file: &Path) -> Module {
    let relative: Vec<String> =
        file.strip_prefix(src).unwrap().iter().map(|c| c.to_string_lossy().into_owned()).collect();
    let (krate, rest) = match relative.as_slice() {
        [bin, name, rest @ ..] if bin == "bin" && !rest.is_empty() => (name.clone(), rest.to_vec()),
        [bin, file] if bin == "bin" => (file.trim_end_matches(".rs").to_string(), vec!["main.rs".to_string()]),
        _ => ("lib".to_string(), relative),
    };
    let mut path: Vec<String> = rest.iter().map(|s| s.trim_end_matches(".rs").to_string()).collect();
    if matches!(path.last().map(String::as_str), Some("mod" | "lib" | "main")) {
        path.pop();
    }
    (krate, path)
}

/// The code without comments, strings and character literals (each replaced by a space, line
/// breaks kept so that line numbers still count).
fn code_only(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        out.push('\n');
                    }
                    i += 1;
                }
            }
            out.push(' ');
        } else if (c[i] == 'r' || (c[i] == 'b' && next == Some('r')))
            && (i == 0 || !ident(c[i - 1]))
            && matches!(c.get(i + if c[i] == 'b' { 2 } else { 1 }), Some('"' | '#'))
        {
            // A raw string: r"…", r#"…"#, br"…".
            let mut j = i + if c[i] == 'b' { 2 } else { 1 };
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            j += 1;
            loop {
                if j >= c.len() {
                    break;
                }
                if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                if c[j] == '\n' {
                    out.push('\n');
                }
                j += 1;
            }
            out.push(' ');
            i = j;
        } else if c[i] == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                if c.get(i) == Some(&'\n') {
                    out.push('\n');
                }
                i += 1;
            }
            i += 1;
            out.push(' ');
        } else if c[i] == '\'' {
            // A character literal ('x', '\n', '\u{2026}'), or a lifetime ('a), which stays.
            if next == Some('\\') {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
                out.push(' ');
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push(' ');
            } else {
                i += 1;
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// One token: an identifier, `::`, or a single punctuation character, with its line.
#[derive(Debug, Clone, PartialEq)]
struct Token {
    text: String,
    line: usize,
}

fn tokens(code: &str) -> Vec<Token> {
    let c: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let (mut i, mut line) = (0, 1);
    while i < c.len() {
        let ch = c[i];
        if ch == '\n' {
            line += 1;
            i += 1;
        } else if ch.is_whitespace() {
            i += 1;
        } else if ch.is_alphanumeric() || ch == '_' || ch == '$' {
            let start = i;
            i += 1;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Token { text: c[start..i].iter().collect(), line });
        } else if ch == ':' && c.get(i + 1) == Some(&':') {
            out.push(Token { text: "::".into(), line });
            i += 2;
        } else {
            out.push(Token { text: ch.to_string(), line });
            i += 1;
        }
    }
    out
}

/// A path some module's code names, with the line it is on.
#[derive(Debug, Clone)]
struct Named {
    path: Vec<String>,
    /// Named in a `use`: its last segment is bound in the module (or a glob).
    bound_as: Option<String>,
    glob: bool,
    line: usize,
}

/// The paths of a `use` tree starting at `tokens[*at]` (after `use`), up to its `;`.
fn use_tree(t: &[Token], at: &mut usize, prefix: Vec<String>, line: usize, out: &mut Vec<Named>) {
    let mut path = prefix;
    loop {
        let Some(tok) = t.get(*at) else { return };
        match tok.text.as_str() {
            "::" => *at += 1,
            "{" => {
                *at += 1;
                loop {
                    use_tree(t, at, path.clone(), line, out);
                    match t.get(*at).map(|t| t.text.as_str()) {
                        Some(",") => *at += 1,
                        Some("}") => {
                            *at += 1;
                            return;
                        }
                        _ => return,
                    }
                    if t.get(*at).map(|t| t.text.as_str()) == Some("}") {
                        *at += 1;
                        return;
                    }
                }
            }
            "*" => {
                *at += 1;
                out.push(Named { path: path.clone(), bound_as: None, glob: true, line });
                return;
            }
            "," | "}" | ";" => {
                if let Some(last) = path.last().cloned() {
                    // `self` in a tree binds the module it follows.
                    let (path, name) = if last == "self" {
                        let p = path[..path.len() - 1].to_vec();
                        let n = p.last().cloned().unwrap_or_default();
                        (p, n)
                    } else {
                        (path.clone(), last)
                    };
                    out.push(Named { path, bound_as: Some(name), glob: false, line });
                }
                return;
            }
            "as" => {
                let alias = t.get(*at + 1).map(|t| t.text.clone()).unwrap_or_default();
                *at += 2;
                if path.last().is_some_and(|s| s == "self") {
                    path.pop();
                }
                out.push(Named { path: path.clone(), bound_as: Some(alias), glob: false, line });
                return;
            }
            text => {
                path.push(text.to_string());
                *at += 1;
            }
        }
    }
}

/// What one module's code names: its `use` trees and its multi-segment paths; inline modules
/// are modules of their own.
fn scan(krate: &str, module: &[String], t: &[Token], out: &mut BTreeMap<Module, Vec<Named>>) {
    let mut stack: Vec<(Vec<String>, usize)> = vec![(module.to_vec(), 0)];
    let mut depth = 0usize;
    let mut i = 0;
    while i < t.len() {
        let current = stack.last().unwrap().0.clone();
        let key = (krate.to_string(), current.clone());
        let text = t[i].text.as_str();
        match text {
            "{" => {
                depth += 1;
                i += 1;
            }
            "}" => {
                if stack.len() > 1 && stack.last().unwrap().1 == depth {
                    stack.pop();
                }
                depth = depth.saturating_sub(1);
                i += 1;
            }
            "mod" if t.get(i + 2).is_some_and(|t| t.text == "{") => {
                let mut inner = current.clone();
                inner.push(t[i + 1].text.clone());
                depth += 1;
                stack.push((inner.clone(), depth));
                out.entry((krate.to_string(), inner)).or_default();
                i += 3;
            }
            "use" => {
                let line = t[i].line;
                i += 1;
                let mut named = Vec::new();
                use_tree(t, &mut i, Vec::new(), line, &mut named);
                out.entry(key).or_default().extend(named);
            }
            _ if t.get(i + 1).is_some_and(|n| n.text == "::") && t[i].text.chars().next().unwrap().is_alphabetic()
                || text == "$crate" =>
            {
                // Not the tail of a longer path (`a::b::c` is read once, from `a`).
                let tail = i > 0 && t[i - 1].text == "::";
                let line = t[i].line;
                let mut path = vec![text.to_string()];
                let mut j = i + 1;
                while t.get(j).is_some_and(|n| n.text == "::")
                    && t.get(j + 1).is_some_and(|n| n.text.chars().next().unwrap().is_alphanumeric())
                {
                    path.push(t[j + 1].text.clone());
                    j += 2;
                }
                if !tail {
                    out.entry(key).or_default().push(Named { path, bound_as: None, glob: false, line });
                }
                i = j;
            }
            _ => i += 1,
        }
    }
}

#[test]
fn no_module_imports_another_that_imports_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut named: BTreeMap<Module, Vec<Named>> = BTreeMap::new();
    let mut file_of: BTreeMap<Module, PathBuf> = BTreeMap::new();
    for file in &files {
        let (krate, module) = module_of(&src, file);
        let text = std::fs::read_to_string(file).unwrap();
        named.entry((krate.clone(), module.clone())).or_default();
        file_of.insert((krate.clone(), module.clone()), file.clone());
        scan(&krate, &module, &tokens(&code_only(&text)), &mut named);
    }
    let modules: BTreeSet<Module> = named.keys().cloned().collect();
    // A prefix resolved against the modules that exist: the deepest module it reaches.
    let deepest = |krate: &str, start: Vec<String>, rest: &[String]| -> Option<Vec<String>> {
        let mut at = start;
        if !modules.contains(&(krate.to_string(), at.clone())) {
            return None;
        }
        for segment in rest {
            let mut next = at.clone();
            next.push(segment.clone());
            if !modules.contains(&(krate.to_string(), next.clone())) {
                break;
            }
            at = next;
        }
        Some(at)
    };
    let mut edges: BTreeMap<Module, BTreeMap<Module, BTreeSet<usize>>> = BTreeMap::new();
    for ((krate, module), paths) in &named {
        // The modules the `use`s of this module bind, by the name they bind.
        let mut bound: BTreeMap<String, Vec<String>> = BTreeMap::new();
        let resolve = |path: &[String], bound: &BTreeMap<String, Vec<String>>| -> Option<Vec<String>> {
            let first = path.first()?;
            let (start, rest): (Vec<String>, &[String]) = match first.as_str() {
                "crate" | "$crate" => (Vec::new(), &path[1..]),
                "self" => (module.clone(), &path[1..]),
                "super" => {
                    let mut at = module.clone();
                    let mut k = 0;
                    while path.get(k).is_some_and(|s| s == "super") {
                        at.pop();
                        k += 1;
                    }
                    (at, &path[k..])
                }
                name => {
                    let mut child = module.clone();
                    child.push(name.to_string());
                    if let Some(target) = bound.get(name) {
                        (target.clone(), &path[1..])
                    } else if modules.contains(&(krate.clone(), child.clone())) {
                        (child, &path[1..])
                    } else {
                        return None; // another crate, or an item in scope
                    }
                }
            };
            deepest(krate, start, rest)
        };
        // Bindings first (a name may be used above its `use` inside a function); a `use` binds a
        // module where its whole path is one.
        for n in paths.iter().filter(|n| n.bound_as.is_some()) {
            if let Some(target) = resolve(&n.path, &bound) {
                if target.last() == n.path.last() && !target.is_empty() {
                    bound.insert(n.bound_as.clone().unwrap(), target);
                }
            }
        }
        for n in paths {
            let Some(target) = resolve(&n.path, &bound) else { continue };
            // A module's own items and its descendants (a facade's `pub use child::…`: children
            // are parts of their parent) are not imports, nor an inline test module's glob of
            // the module around it; everything else is, a child's use of its parent's items too.
            let own = target.starts_with(module);
            if own || (n.glob && target.len() < module.len() && module.starts_with(&target)) {
                continue;
            }
            edges
                .entry((krate.clone(), module.clone()))
                .or_default()
                .entry((krate.clone(), target))
                .or_default()
                .insert(n.line);
        }
    }
    let name = |m: &Module| format!("{}::{}", m.0, m.1.join("::")).trim_end_matches("::").to_string();
    // Tarjan's strongly connected components, iteratively.
    let index_of: BTreeMap<&Module, usize> = modules.iter().enumerate().map(|(k, m)| (m, k)).collect();
    let list: Vec<&Module> = modules.iter().collect();
    let next: Vec<Vec<usize>> = list
        .iter()
        .map(|m| edges.get(*m).map(|e| e.keys().map(|t| index_of[t]).collect()).unwrap_or_default())
        .collect();
    let n = list.len();
    let (mut index, mut low, mut on) = (vec![usize::MAX; n], vec![0; n], vec![false; n]);
    let (mut stack, mut counter, mut components) = (Vec::new(), 0, Vec::<Vec<usize>>::new());
    for root in 0..n {
        if index[root] != usize::MAX {
            continue;
        }
        let mut work = vec![(root, 0usize)];
        while let Some(&mut (v, ref mut child)) = work.last_mut() {
            if *child == 0 && index[v] == usize::MAX {
                index[v] = counter;
                low[v] = counter;
                counter += 1;
                stack.push(v);
                on[v] = true;
            }
            if *child < next[v].len() {
                let w = next[v][*child];
                *child += 1;
                if index[w] == usize::MAX {
                    work.push((w, 0));
                } else if on[w] {
                    low[v] = low[v].min(index[w]);
                }
                continue;
            }
            work.pop();
            if let Some(&(parent, _)) = work.last() {
                low[parent] = low[parent].min(low[v]);
            }
            if low[v] == index[v] {
                let mut component = Vec::new();
                loop {
                    let w = stack.pop().unwrap();
                    on[w] = false;
                    component.push(w);
                    if w == v {
                        break;
                    }
                }
                if component.len() > 1 {
                    components.push(component);
                }
            }
        }
    }
    let mut complaints = Vec::new();
    for component in components {
        let mut members: Vec<String> = component.iter().map(|&k| name(list[k])).collect();
        members.sort();
        if KNOWN.iter().any(|known| known.iter().map(|s| s.to_string()).collect::<Vec<_>>() == members) {
            eprintln!("known import circle, removed on another branch: {}", members.join(", "));
            continue;
        }
        let mut lines = Vec::new();
        for &a in &component {
            for &b in &component {
                if let Some(at) = edges.get(list[a]).and_then(|e| e.get(list[b])) {
                    let file = file_of.get(list[a]).map(|f| f.display().to_string()).unwrap_or_default();
                    lines.push(format!("  {} imports {} ({file}, lines {:?})", name(list[a]), name(list[b]), at));
                }
            }
        }
        complaints.push(format!("{} import each other:\n{}", members.join(", "), lines.join("\n")));
    }
    assert!(
        complaints.is_empty(),
        "import circles (move what both sides need into a leaf module):\n{}",
        complaints.join("\n")
    );
}

#[test]
fn the_reader_sees_the_imports_that_make_a_circle() {
    // The reader itself: a use tree, a path through a bound name, comments and strings ignored.
    let code = code_only(
        "use super::registry::{self, ModelEntry}; // use crate::x::y;\n\
         fn f() { let s = \"crate::fake::path\"; let c = '\\''; registry::instantiate(); crate::fmu::shell::call(); }",
    );
    let t = tokens(&code);
    let mut out = BTreeMap::new();
    scan("lib", &["models".into(), "controller".into()], &t, &mut out);
    let paths: Vec<Vec<String>> = out.values().flatten().map(|n| n.path.clone()).collect();
    let strings = |p: &[&str]| p.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert!(paths.contains(&strings(&["super", "registry"])), "{paths:?}");
    assert!(paths.contains(&strings(&["super", "registry", "ModelEntry"])), "{paths:?}");
    assert!(paths.contains(&strings(&["registry", "instantiate"])), "{paths:?}");
    assert!(paths.contains(&strings(&["crate", "fmu", "shell", "call"])), "{paths:?}");
    assert!(!paths.iter().any(|p| p.contains(&"fake".to_string()) || p.contains(&"x".to_string())), "{paths:?}");
}
