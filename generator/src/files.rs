//! Generated files, the leaf of the generator's output layers: what a
//! generated file is ([`GeneratedFile`]), where the files of a kernels crate
//! go and what their do-not-edit headers say ([`Layout`]), how a generated
//! file is recognised on disk ([`is_generated`]), the freshness check
//! ([`check`]) and the all-or-nothing writer ([`write()`]).
//!
//! Nothing here knows about models or backends; every backend builds its
//! files through a [`Layout`], and the orchestration (`codegen`) hands the
//! whole [`FileSet`] to [`check`] or [`write()`].
//!
//! [`write()`] changes nothing until every file is written: each changed file
//! goes to a temporary file beside its target, and only once all of them are
//! written are they renamed into place and the orphans removed. On a failure
//! the temporaries (and directories the writer created) are removed and the
//! targets already replaced are restored, so the tree is left as it was;
//! every error names its path.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The generator's version, written into headers and manifests.
pub const GENERATOR_VERSION: &str = env!("CARGO_PKG_VERSION");

/// A file to write, relative to the output root.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// Path relative to the output root, with `/` separators.
    pub path: String,
    /// Full contents.
    pub contents: String,
}

/// Where the files of a kernels crate go and how their headers read: the
/// committed crate of this repository (`generated/` under the workspace
/// root) or a self-contained crate in a directory of its own.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Prefix of every path of the crate (`generated/`, or empty).
    pub root: String,
    /// What the do-not-edit line tells the reader to do.
    pub regenerate: String,
    /// What the crate-level files are generated from.
    pub from: String,
    /// The crate's name, as the C headers cite it.
    pub crate_name: String,
    /// How to link the C ABI, as the umbrella header says.
    pub link: String,
    /// Directory of the equations reports (`docs/equations/` in this
    /// repository, `equations/` in a crate of its own).
    pub equations: String,
}

/// The directories of a kernels crate whose files are all generated,
/// relative to [`Layout::root`].
const DIRS: [&str; 9] = [
    "src",
    "src/c_abi",
    "src/nalgebra",
    "src/batch",
    "manifests",
    "include",
    "include/kanegen",
    "casadi",
    "sympy",
];

/// Accessors of one model's backend files, `name => "dir/", ".ext"` under
/// the generated crate's root (see [`Layout`]).
macro_rules! model_paths {
    ($($(#[$doc:meta])* $name:ident => $dir:literal, $ext:literal;)*) => {
        $(
            $(#[$doc])*
            pub fn $name(&self, model: &str) -> String {
                self.path(&format!("{}{model}{}", $dir, $ext))
            }
        )*
    };
}

impl Layout {
    /// The committed `kanegen-kernels` crate, `generated/` in this workspace.
    pub fn workspace() -> Layout {
        Layout {
            root: "generated/".into(),
            regenerate: "run `cargo run --release -- generate`".into(),
            from: "every model in `models/`".into(),
            crate_name: "kanegen-kernels".into(),
            link: "link the static library of the kanegen-c-abi crate".into(),
            equations: "docs/equations/".into(),
        }
    }

    /// A self-contained crate named `crate_name`, at the root of its directory.
    pub fn standalone(crate_name: &str) -> Layout {
        Layout {
            root: String::new(),
            regenerate: "regenerate with `kanegen generate MODEL... --out DIR`".into(),
            from: format!("the models of crate `{crate_name}`"),
            crate_name: crate_name.into(),
            link: format!("build {crate_name} as a staticlib with this feature"),
            equations: "equations/".into(),
        }
    }

    /// A path of the crate: `rel` under [`Layout::root`].
    pub fn path(&self, rel: &str) -> String {
        format!("{}{rel}", self.root)
    }

    /// The directories whose every file is generator output.
    pub fn dirs(&self) -> Vec<String> {
        let mut dirs: Vec<String> = DIRS.iter().map(|d| self.path(d)).collect();
        dirs.push(self.equations.trim_end_matches('/').to_string());
        dirs
    }

    model_paths! {
        /// A model's Rust module.
        module_rs => "src/", ".rs";
        /// A model's JSON manifest.
        manifest => "manifests/", ".json";
        /// A model's CasADi module.
        casadi => "casadi/", ".py";
        /// A model's C entry points (Rust).
        c_abi_rs => "src/c_abi/", ".rs";
        /// A model's C header.
        header_h => "include/kanegen/", ".h";
        /// A model's SymPy module.
        sympy => "sympy/", ".py";
        /// A model's nalgebra views (Rust, feature `nalgebra`).
        nalgebra_rs => "src/nalgebra/", ".rs";
        /// A model's batched kernels (Rust, feature `batch`).
        batch_rs => "src/batch/", ".rs";
    }

    /// A model's equations report.
    pub fn equations_md(&self, model: &str) -> String {
        format!("{}{model}.md", self.equations)
    }

    /// Every file one model produces, whatever the backends: the paths no
    /// run may treat as orphans while the model is registered.
    pub fn model_paths(&self, model: &str) -> [String; 9] {
        [
            self.module_rs(model),
            self.manifest(model),
            self.casadi(model),
            self.c_abi_rs(model),
            self.header_h(model),
            self.sympy(model),
            self.nalgebra_rs(model),
            self.batch_rs(model),
            self.equations_md(model),
        ]
    }

    /// The header of a model's files (before each backend's comment syntax).
    pub fn model_header(&self, source: &str, model: &str) -> String {
        format!(
            "@generated by kanegen {GENERATOR_VERSION} from `{source}` (model `{model}`).\n\
             Do not edit: change the declaration and {}.",
            self.regenerate
        )
    }

    /// The header of the crate-level files.
    pub fn crate_header(&self) -> String {
        format!(
            "@generated by kanegen from {}.\nDo not edit: {}.",
            self.from, self.regenerate
        )
    }

    /// The header of a support file (`what`: e.g. "support module").
    pub fn support_header(&self, what: &str) -> String {
        format!(
            "@generated by kanegen ({what}).\nDo not edit: {}.",
            self.regenerate
        )
    }
}

/// Whether a file's text is generator output: a `@generated by` header with
/// "Do not edit" near its start, or a kanegen manifest (JSON has no comments;
/// a manifest carries `"generator_version"` in its first lines).
pub fn is_generated(text: &[u8]) -> bool {
    let head = &text[..text.len().min(1024)];
    let head = String::from_utf8_lossy(head);
    (head.contains("@generated by") && head.contains("Do not edit"))
        || (head.trim_start().starts_with('{') && head.contains("\"generator_version\""))
}

/// Every file of one generation, and what [`check`] and [`write()`] need to
/// judge the files on disk.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FileSet {
    /// The files, relative to the output root.
    pub files: Vec<GeneratedFile>,
    /// The directories whose generated files must all be produced by some
    /// model (orphans are looked for there).
    pub dirs: Vec<String>,
    /// Paths that models not generated in this run produce: never orphans.
    pub reserved: BTreeSet<String>,
}

impl FileSet {
    /// Generated files on disk under `root` that nothing produces: files in
    /// [`FileSet::dirs`] that carry the do-not-edit header, are not among the
    /// files and not reserved. Sorted per directory.
    pub fn orphans(&self, root: &Path) -> Vec<String> {
        let mut orphans = Vec::new();
        for dir in &self.dirs {
            let Ok(entries) = std::fs::read_dir(root.join(dir)) else {
                continue;
            };
            let mut found: Vec<String> = entries
                .filter_map(|e| e.ok())
                .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
                .map(|e| format!("{dir}/{}", e.file_name().to_string_lossy()))
                .filter(|p| !self.files.iter().any(|f| &f.path == p))
                .filter(|p| !self.reserved.contains(p))
                .filter(|p| std::fs::read(root.join(p)).is_ok_and(|t| is_generated(&t)))
                .collect();
            found.sort();
            orphans.extend(found);
        }
        orphans
    }
}

/// A file on disk that does not match the generation.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Problem {
    /// It differs from what the generator produces.
    #[error("{0}")]
    Stale(String),
    /// It does not exist (or is not a readable file).
    #[error("{0} (missing)")]
    Missing(String),
    /// A generated file no model produces.
    #[error("{0} (no longer generated)")]
    Orphan(String),
}

/// Every stale, missing and orphaned file under `root`; empty if the tree is
/// fresh. Writes nothing.
pub fn check(root: &Path, set: &FileSet) -> Vec<Problem> {
    let mut problems = Vec::new();
    for f in &set.files {
        match std::fs::read(root.join(&f.path)) {
            Ok(bytes) if bytes == f.contents.as_bytes() => {}
            Ok(_) => problems.push(Problem::Stale(f.path.clone())),
            Err(_) => problems.push(Problem::Missing(f.path.clone())),
        }
    }
    problems.extend(set.orphans(root).into_iter().map(Problem::Orphan));
    problems
}

/// A file-system operation that failed, with the path it failed on.
#[derive(Debug, thiserror::Error)]
#[error("cannot {action} {}: {source}", .path.display())]
pub struct Error {
    /// What was being done ("write", "create directory", "replace", …).
    pub action: &'static str,
    /// The path.
    pub path: PathBuf,
    /// The cause.
    #[source]
    pub source: std::io::Error,
}

impl Error {
    /// An error of `action` on `path`.
    pub fn new(action: &'static str, path: &Path, source: std::io::Error) -> Error {
        Error {
            action,
            path: path.to_path_buf(),
            source,
        }
    }
}

/// What [`write()`] did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Written {
    /// Files written (new or changed), relative to the root.
    pub written: Vec<String>,
    /// Files already up to date.
    pub unchanged: usize,
    /// Orphans removed.
    pub removed: Vec<String>,
}

/// One change that has been applied, and how to undo it.
struct Applied {
    target: PathBuf,
    before: Option<Vec<u8>>,
}

/// Writes the file set under `root`, all or nothing: changed files through
/// temporary files renamed into place once every one is written, then the
/// orphans removed. On any failure the tree is left as it was (temporaries
/// and created directories removed, replaced files restored) and the error
/// names the path that failed.
pub fn write(root: &Path, set: &FileSet) -> Result<Written, Error> {
    let mut report = Written::default();
    // 1. in memory: what changes, and what each target holds now
    let mut changes: Vec<(&GeneratedFile, PathBuf, Option<Vec<u8>>)> = Vec::new();
    for f in &set.files {
        let target = root.join(&f.path);
        match std::fs::symlink_metadata(&target) {
            // a directory in the way: the rename into place will fail, and
            // undo what was renamed before it
            Ok(m) if m.is_dir() => changes.push((f, target, None)),
            Ok(_) => {
                let before = std::fs::read(&target).map_err(|e| Error::new("read", &target, e))?;
                if before == f.contents.as_bytes() {
                    report.unchanged += 1;
                } else {
                    changes.push((f, target, Some(before)));
                }
            }
            Err(_) => changes.push((f, target, None)),
        }
    }
    let orphans = set.orphans(root);
    // 2. every changed file to a temporary beside its target
    let mut created_dirs: Vec<PathBuf> = Vec::new();
    let mut temps: Vec<PathBuf> = Vec::new();
    let staged = (|| {
        for (f, target, _) in &changes {
            if let Some(dir) = target.parent() {
                create_dirs(dir, &mut created_dirs)?;
            }
            let temp = temporary(target);
            std::fs::write(&temp, &f.contents).map_err(|e| Error::new("write", &temp, e))?;
            temps.push(temp);
        }
        Ok(())
    })();
    if let Err(e) = staged {
        discard(&temps, &created_dirs);
        return Err(e);
    }
    // 3. rename into place, then remove the orphans; undo on failure
    let mut applied: Vec<Applied> = Vec::new();
    let done = (|| {
        for ((_, target, before), temp) in changes.iter().zip(&temps) {
            std::fs::rename(temp, target).map_err(|e| Error::new("replace", target, e))?;
            applied.push(Applied {
                target: target.clone(),
                before: before.clone(),
            });
        }
        for o in &orphans {
            let p = root.join(o);
            let before = std::fs::read(&p).map_err(|e| Error::new("read", &p, e))?;
            std::fs::remove_file(&p).map_err(|e| Error::new("remove", &p, e))?;
            applied.push(Applied {
                target: p,
                before: Some(before),
            });
        }
        Ok(())
    })();
    if let Err(e) = done {
        for a in applied.iter().rev() {
            match &a.before {
                Some(bytes) => {
                    let _ = std::fs::write(&a.target, bytes);
                }
                None => {
                    let _ = std::fs::remove_file(&a.target);
                }
            }
        }
        discard(&temps, &created_dirs);
        return Err(e);
    }
    report.written = changes.iter().map(|(f, _, _)| f.path.clone()).collect();
    report.removed = orphans;
    Ok(report)
}

/// The temporary file beside `target`.
fn temporary(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.kanegen-{}.tmp", std::process::id()))
}

/// Creates `dir` and its missing ancestors, recording each one created.
fn create_dirs(dir: &Path, created: &mut Vec<PathBuf>) -> Result<(), Error> {
    let mut missing = Vec::new();
    let mut d = Some(dir);
    while let Some(p) = d {
        if p.as_os_str().is_empty() || std::fs::symlink_metadata(p).is_ok() {
            break;
        }
        missing.push(p.to_path_buf());
        d = p.parent();
    }
    for p in missing.into_iter().rev() {
        std::fs::create_dir(&p).map_err(|e| Error::new("create directory", &p, e))?;
        created.push(p);
    }
    if !dir.as_os_str().is_empty() && !dir.is_dir() {
        return Err(Error::new(
            "create directory",
            dir,
            std::io::Error::other("a file is in the way"),
        ));
    }
    Ok(())
}

/// Removes the temporaries still present and the directories created.
fn discard(temps: &[PathBuf], created_dirs: &[PathBuf]) {
    for t in temps {
        let _ = std::fs::remove_file(t);
    }
    for d in created_dirs.iter().rev() {
        let _ = std::fs::remove_dir(d);
    }
}
