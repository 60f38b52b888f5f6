//! The modules of loft-flock can be read in one order: `src/lib.rs` declares them
//! so that each uses (`crate::name` in its code, doc comments aside) only modules
//! declared before it. No import cycle can come back unnoticed.

use std::fs;
use std::path::Path;

/// The modules `lib.rs` declares, in order.
fn declared_modules(src: &Path) -> Vec<String> {
    fs::read_to_string(src.join("lib.rs"))
        .unwrap()
        .lines()
        .filter_map(|line| {
            let line = line.trim();
            let rest = line
                .strip_prefix("pub mod ")
                .or_else(|| line.strip_prefix("mod "))?;
            rest.strip_suffix(';').map(str::to_string)
        })
        .collect()
}

/// The modules among `modules` that `text` names as `crate::name` (or inside
/// `crate::{...}`) outside comments.
fn used_modules(text: &str, modules: &[String]) -> Vec<String> {
    let mut used = Vec::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        for (at, _) in code.match_indices("crate::") {
            let rest = &code[at + "crate::".len()..];
            let names: Vec<&str> = match rest.strip_prefix('{') {
                Some(group) => group
                    .split('}')
                    .next()
                    .unwrap_or("")
                    .split(',')
                    .map(|item| item.trim().split("::").next().unwrap_or(""))
                    .collect(),
                None => vec![rest
                    .split(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .next()
                    .unwrap_or("")],
            };
            for name in names {
                if modules.iter().any(|m| m == name) && !used.iter().any(|u| u == name) {
                    used.push(name.to_string());
                }
            }
        }
    }
    used
}

#[test]
fn every_module_uses_only_modules_declared_before_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let modules = declared_modules(&src);
    assert!(modules.len() >= 15, "lib.rs declares {modules:?}");
    let mut later_uses = Vec::new();
    for (k, module) in modules.iter().enumerate() {
        let text = fs::read_to_string(src.join(format!("{module}.rs"))).unwrap();
        for used in used_modules(&text, &modules) {
            let position = modules.iter().position(|m| *m == used).unwrap();
            if position >= k && used != *module {
                later_uses.push(format!("{module} uses {used}"));
            }
        }
    }
    assert!(
        later_uses.is_empty(),
        "modules that use a module declared after them in lib.rs: {later_uses:?}"
    );
}

#[test]
fn the_scanner_sees_both_forms_of_a_use() {
    let modules: Vec<String> = ["model", "settings", "flight"].map(String::from).to_vec();
    let text = "use crate::model::UavState;\n\
                use crate::{flight::Flight, settings::WeightLayout};\n\
                /// [`crate::limits`] in a doc comment is not a use\n\
                let x = crate::model::f(); // crate::flight in a comment";
    assert_eq!(
        used_modules(text, &modules),
        ["model", "flight", "settings"]
    );
}
