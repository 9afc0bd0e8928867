//! The `eval` subcommand, short of the kernels themselves: a model's
//! manifest gives the names and order of its kernel arguments; a JSON file
//! gives a value for each name; an [`Evaluator`] (injected by the binary,
//! which may depend on the generated crate while this one may not) runs the
//! compiled kernels; the result prints as JSON.
//!
//! Keys of the values file are manifest names: `t`, and every member of
//! the groups the kernels `mass_matrix`, `forcing`, `qdot` and `udot` take
//! (`q`, `u`, `params`, `specified`, `inputs`). A member can always be
//! written `group.name` too (`u.q`), which is required where a name is in
//! more than one group. Every name is required; unknown keys are an error.
//!
//! A model declared in a file has no compiled kernels: [`run_lowered`]
//! evaluates it through its lowered programs ([`interpret`],
//! `lower::Program::eval`) with the manifest it would be generated with, and
//! prints the same report; [`describe`] lists what its values file must hold.

use crate::files::Layout;
use crate::lowered::LoweredModel;
use crate::registry::{REGISTRY_ARRAYS, REGISTRY_KERNELS};
use crate::Error;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// One evaluation: the kernel arguments, each in its manifest order.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    /// The model.
    pub model: &'a str,
    /// The declaration fingerprint its manifest records (the evaluator
    /// compares it with the compiled kernels').
    pub declaration_hash: &'a str,
    /// Time (0 if no kernel takes it).
    pub t: f64,
    /// Generalized coordinates.
    pub q: &'a [f64],
    /// Generalized speeds.
    pub u: &'a [f64],
    /// Runtime parameters.
    pub params: &'a [f64],
    /// Specified functions of time.
    pub specified: &'a [f64],
    /// Inputs.
    pub inputs: &'a [f64],
}

/// What an evaluator returns.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    /// Mass matrix, row-major (`udot.len()` squared entries).
    pub mass_matrix: Vec<f64>,
    /// Forcing f of M u̇ = f.
    pub forcing: Vec<f64>,
    /// q̇.
    pub qdot: Vec<f64>,
    /// u̇.
    pub udot: Vec<f64>,
}

/// Runs a model's compiled kernels.
pub type Evaluator = fn(&Request<'_>) -> Result<Output, Error>;

#[derive(Deserialize)]
struct Member {
    name: String,
    #[serde(default)]
    unit: Option<String>,
}

#[derive(Deserialize)]
struct GroupIn {
    name: String,
    #[serde(default)]
    description: String,
    members: Vec<Member>,
}

#[derive(Deserialize)]
struct KernelIn {
    name: String,
    arguments: Vec<String>,
}

/// The parts of a manifest `eval` reads.
#[derive(Deserialize)]
pub struct Manifest {
    model: String,
    declaration_hash: String,
    groups: Vec<GroupIn>,
    kernels: Vec<KernelIn>,
}

/// Reads `generated/manifests/<model>.json` under `root`.
pub fn read_manifest(root: &Path, model: &str) -> Result<Manifest, Error> {
    let path = root
        .join("generated/manifests")
        .join(format!("{model}.json"));
    let err = |message: String| Error::Manifest {
        path: path.display().to_string(),
        message,
    };
    let text = std::fs::read_to_string(&path).map_err(|e| err(e.to_string()))?;
    let m: Manifest = serde_json::from_str(&text).map_err(|e| err(e.to_string()))?;
    if m.model != model {
        return Err(err(format!("it describes model `{}`", m.model)));
    }
    Ok(m)
}

/// The manifest `lowered` would be generated with (the same backend that
/// writes `manifests/<model>.json`), read back as `eval` reads it.
pub fn manifest_of(lowered: &LoweredModel<'_>) -> Result<Manifest, Error> {
    let file = crate::manifest::file(&Layout::standalone("kernels"), lowered);
    serde_json::from_str(&file.contents).map_err(|e| Error::Manifest {
        path: file.path,
        message: e.to_string(),
    })
}

/// A kernel argument: a scalar (`t`) or one of [`REGISTRY_ARRAYS`] with
/// its members' names.
struct Argument {
    name: String,
    members: Option<Vec<String>>,
}

/// The arguments of the registry kernels: `t`, then those of
/// [`REGISTRY_ARRAYS`] the kernels take, in that order.
fn arguments(m: &Manifest) -> Result<Vec<Argument>, Error> {
    let not_evaluable = |reason: String| Error::NotEvaluable {
        model: m.model.clone(),
        reason,
    };
    let lacks: Vec<&str> = REGISTRY_KERNELS
        .iter()
        .filter(|k| !m.kernels.iter().any(|x| x.name == **k))
        .copied()
        .collect();
    if !lacks.is_empty() {
        let has: Vec<&str> = m.kernels.iter().map(|k| k.name.as_str()).collect();
        return Err(not_evaluable(format!(
            "it lacks the kernels {} (it has {})",
            lacks.join(", "),
            if has.is_empty() {
                "none".to_string()
            } else {
                has.join(", ")
            }
        )));
    }
    let mut args: Vec<Argument> = Vec::new();
    for k in m
        .kernels
        .iter()
        .filter(|k| REGISTRY_KERNELS.contains(&k.name.as_str()))
    {
        for a in &k.arguments {
            if args.iter().any(|x| &x.name == a) {
                continue;
            }
            let group = m.groups.iter().find(|g| &g.name == a);
            let members = match (a.as_str(), group) {
                ("t", None) => None,
                (name, Some(g)) if REGISTRY_ARRAYS.contains(&name) => {
                    Some(g.members.iter().map(|s| s.name.clone()).collect())
                }
                _ => {
                    return Err(not_evaluable(format!(
                        "kernel `{}` takes `{a}`, which is not one of t, {}",
                        k.name,
                        REGISTRY_ARRAYS.join(", ")
                    )))
                }
            };
            args.push(Argument {
                name: a.clone(),
                members,
            });
        }
    }
    // the registry's order: t, q, u, params, specified, inputs
    args.sort_by_key(|a| REGISTRY_ARRAYS.iter().position(|n| *n == a.name));
    Ok(args)
}

/// Where a value goes: argument, index in it.
type Slot = (usize, usize);

/// The keys of a values file: bare names (possibly ambiguous) and
/// `group.name`, each to the slots it may fill; and each slot's name as
/// errors print it (bare where unambiguous).
struct Keys {
    bare: BTreeMap<String, Vec<Slot>>,
    qualified: BTreeMap<String, Vec<Slot>>,
    order: Vec<Slot>,
}

impl Keys {
    fn new(args: &[Argument]) -> Keys {
        let mut keys = Keys {
            bare: BTreeMap::new(),
            qualified: BTreeMap::new(),
            order: Vec::new(),
        };
        for (i, a) in args.iter().enumerate() {
            match &a.members {
                None => {
                    keys.bare.entry(a.name.clone()).or_default().push((i, 0));
                    keys.order.push((i, 0));
                }
                Some(ms) => {
                    for (j, n) in ms.iter().enumerate() {
                        keys.bare.entry(n.clone()).or_default().push((i, j));
                        keys.qualified
                            .entry(format!("{}.{n}", a.name))
                            .or_default()
                            .push((i, j));
                        keys.order.push((i, j));
                    }
                }
            }
        }
        keys
    }

    fn display(&self, args: &[Argument], (i, j): Slot) -> String {
        let a = &args[i];
        match &a.members {
            None => a.name.clone(),
            Some(ms) => {
                let n = &ms[j];
                if self.bare.get(n).map_or(0, Vec::len) == 1 {
                    n.clone()
                } else {
                    format!("{}.{n}", a.name)
                }
            }
        }
    }
}

/// Reads the values file and assigns every value to its argument; every
/// name must be present exactly once and nothing else.
/// The keys of a JSON object in file order, duplicates kept (values are
/// skipped); `serde_json::Value` would keep only the last of a duplicate.
struct Keyed(Vec<String>);

impl<'de> Deserialize<'de> for Keyed {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl<'de> serde::de::Visitor<'de> for Visitor {
            type Value = Keyed;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<Keyed, A::Error> {
                let mut keys = Vec::new();
                while let Some(key) = map.next_key::<String>()? {
                    map.next_value::<serde::de::IgnoredAny>()?;
                    keys.push(key);
                }
                Ok(Keyed(keys))
            }
        }
        d.deserialize_map(Visitor)
    }
}

fn resolve(model: &str, args: &[Argument], path: &Path) -> Result<Vec<Vec<f64>>, Error> {
    let shown = path.display().to_string();
    let file_err = |message: String| Error::ValuesFile {
        path: shown.clone(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| file_err(e.to_string()))?;
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| file_err(format!("not valid JSON: {e}")))?;
    let serde_json::Value::Object(object) = value else {
        return Err(file_err(
            "expected a JSON object of name: number pairs".to_string(),
        ));
    };
    // serde_json's map keeps the last of duplicate keys: read the keys again
    // in order, and refuse any given twice
    let Keyed(keys_in_order) =
        serde_json::from_str(&text).map_err(|e| file_err(format!("not valid JSON: {e}")))?;
    let mut seen = std::collections::BTreeSet::new();
    let repeated: Vec<String> = keys_in_order
        .into_iter()
        .filter(|k| !seen.insert(k.clone()))
        .collect();
    if !repeated.is_empty() {
        return Err(file_err(format!(
            "key{} given twice: {} (each name once)",
            if repeated.len() > 1 { "s" } else { "" },
            crate::print::code_list(&repeated)
        )));
    }
    let keys = Keys::new(args);
    let unique = |slots: Option<&Vec<Slot>>| match slots.map(Vec::as_slice) {
        Some([s]) => Some(*s),
        _ => None,
    };
    if let Some(dup) = keys.qualified.values().find(|s| s.len() > 1) {
        return Err(Error::NotEvaluable {
            model: model.to_string(),
            reason: format!(
                "its manifest lists `{}` twice in one group",
                keys.display(args, dup[0])
            ),
        });
    }
    let mut values: Vec<Vec<Option<f64>>> = args
        .iter()
        .map(|a| vec![None; a.members.as_ref().map_or(1, Vec::len)])
        .collect();
    let (mut not_numbers, mut ambiguous, mut twice, mut unexpected) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (key, v) in &object {
        let slot = match keys.bare.get(key) {
            Some(s) if s.len() > 1 => {
                let alternatives: Vec<String> = s
                    .iter()
                    .map(|&(i, _)| match args[i].members {
                        Some(_) => format!("{}.{key}", args[i].name),
                        None => key.clone(),
                    })
                    .collect();
                ambiguous.push(format!("`{key}` ({})", alternatives.join(" or ")));
                continue;
            }
            Some(s) => unique(Some(s)),
            None => unique(keys.qualified.get(key)),
        };
        let Some((i, j)) = slot else {
            unexpected.push(key.clone());
            continue;
        };
        let Some(x) = v.as_f64() else {
            not_numbers.push(format!("{key} ({v})"));
            continue;
        };
        if values[i][j].replace(x).is_some() {
            twice.push(keys.display(args, (i, j)));
        }
    }
    if !not_numbers.is_empty() {
        return Err(Error::NotNumbers {
            path: shown,
            names: not_numbers,
        });
    }
    if !ambiguous.is_empty() {
        return Err(Error::AmbiguousNames {
            model: model.to_string(),
            path: shown,
            names: ambiguous,
        });
    }
    if !twice.is_empty() {
        return Err(Error::DuplicateNames {
            path: shown,
            names: twice,
        });
    }
    let missing: Vec<String> = keys
        .order
        .iter()
        .filter(|&&(i, j)| values[i][j].is_none())
        .map(|&s| keys.display(args, s))
        .collect();
    if !missing.is_empty() {
        return Err(Error::MissingNames {
            model: model.to_string(),
            path: shown,
            names: missing,
            unexpected,
        });
    }
    if !unexpected.is_empty() {
        let expected: Vec<String> = keys.order.iter().map(|&s| keys.display(args, s)).collect();
        return Err(Error::UnexpectedNames {
            model: model.to_string(),
            path: shown,
            names: unexpected,
            expected,
        });
    }
    Ok(values
        .into_iter()
        .map(|v| v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
        .collect())
}

/// `[a, b, …]` on one line (non-finite numbers as `null`).
fn line<T: Serialize>(items: &[T]) -> Result<String, Error> {
    let items: Vec<String> = items
        .iter()
        .map(serde_json::to_string)
        .collect::<Result<_, _>>()
        .map_err(|e| Error::Io(e.to_string()))?;
    Ok(format!("[{}]", items.join(", ")))
}

/// The report: an object with one key a line, vectors on one line, the
/// mass matrix one row a line.
fn report(
    model: &str,
    q_names: &[&str],
    u_names: &[&str],
    out: &Output,
    n: usize,
) -> Result<String, Error> {
    let rows: Vec<String> = out
        .mass_matrix
        .chunks(n.max(1))
        .map(line)
        .collect::<Result<_, _>>()?;
    let matrix = if rows.is_empty() {
        "[]".to_string()
    } else {
        format!("[\n    {}\n  ]", rows.join(",\n    "))
    };
    let model = serde_json::to_string(model).map_err(|e| Error::Io(e.to_string()))?;
    Ok(format!(
        "{{\n  \"model\": {model},\n  \"q_names\": {},\n  \"u_names\": {},\n  \
         \"mass_matrix\": {matrix},\n  \"forcing\": {},\n  \"udot\": {},\n  \"qdot\": {}\n}}",
        line(q_names)?,
        line(u_names)?,
        line(&out.forcing)?,
        line(&out.udot)?,
        line(&out.qdot)?,
    ))
}

/// `kanegen eval MODEL --json FILE`: the JSON report `{"model", "q_names",
/// "u_names", "mass_matrix", "forcing", "udot", "qdot"}` (the mass matrix
/// row-major, as an array of rows); a non-finite output is an
/// [`Error::Kernel`] naming the kernel and the entry.
pub fn run(root: &Path, model: &str, values: &Path, evaluator: Evaluator) -> Result<String, Error> {
    let manifest = read_manifest(root, model)?;
    report_for(&manifest, values, &evaluator)
}

/// `kanegen eval --model FILE.kane --json FILE`: [`run`]'s report for a
/// model that is not compiled, its kernels run through their lowered
/// programs ([`interpret`]).
pub fn run_lowered(lowered: &LoweredModel<'_>, values: &Path) -> Result<String, Error> {
    let manifest = manifest_of(lowered)?;
    report_for(&manifest, values, &|req: &Request<'_>| {
        interpret(lowered, req)
    })
}

/// Evaluates `mass_matrix`, `forcing`, `qdot` and `udot` of a lowered model
/// by running their programs (`lower::Program::eval`): what the compiled
/// kernels compute, with nothing compiled. A non-positive pivot is the
/// compiled kernels' error.
pub fn interpret(lowered: &LoweredModel<'_>, req: &Request<'_>) -> Result<Output, Error> {
    let model = &lowered.model.name;
    let kernel_err = |message: String| Error::Kernel {
        model: model.clone(),
        message,
    };
    let mut results: Vec<Vec<f64>> = Vec::new();
    for name in REGISTRY_KERNELS {
        let k = lowered
            .kernels
            .iter()
            .find(|k| k.spec.name == name)
            .ok_or_else(|| Error::NotEvaluable {
                model: model.clone(),
                reason: format!("it lacks the kernel {name}"),
            })?;
        let mut inputs = Vec::new();
        for a in &k.spec.args {
            let values: &[f64] = match a.name.as_str() {
                "t" => std::slice::from_ref(&req.t),
                "q" => req.q,
                "u" => req.u,
                "params" => req.params,
                "specified" => req.specified,
                "inputs" => req.inputs,
                other => {
                    return Err(Error::NotEvaluable {
                        model: model.clone(),
                        reason: format!("kernel `{name}` takes `{other}`"),
                    })
                }
            };
            if values.len() != a.symbols.len() {
                return Err(kernel_err(format!(
                    "kernel `{name}`: `{}` has {} values, the kernel takes {}",
                    a.name,
                    values.len(),
                    a.symbols.len()
                )));
            }
            inputs.extend_from_slice(values);
        }
        let out = k.eval(&inputs).map_err(|index| {
            kernel_err(format!(
                "mass matrix is not positive definite (pivot {index} is not > 0)"
            ))
        })?;
        results.push(out);
    }
    let mut results = results.into_iter();
    let mut next = || results.next().unwrap_or_default();
    Ok(Output {
        mass_matrix: next(),
        forcing: next(),
        qdot: next(),
        udot: next(),
    })
}

/// `kanegen describe`: what a values file for `eval` must hold — every key
/// in order (qualified as `group.name` where a bare name is ambiguous),
/// grouped by kernel argument, with its unit.
pub fn describe(manifest: &Manifest) -> Result<String, Error> {
    let args = arguments(manifest)?;
    let keys = Keys::new(&args);
    let mut out = format!(
        "model `{}`: a values file for `kanegen eval` is a JSON object holding every key below\n",
        manifest.model
    );
    for (i, a) in args.iter().enumerate() {
        let group = manifest.groups.iter().find(|g| g.name == a.name);
        match &a.members {
            None => out.push_str(&format!("\n{} (scalar): time\n  t\n", a.name)),
            Some(ms) => {
                let what = group.map_or("", |g| g.description.as_str());
                out.push_str(&format!("\n{} ({} values): {what}\n", a.name, ms.len()));
                for (j, _) in ms.iter().enumerate() {
                    let unit = group
                        .and_then(|g| g.members.get(j))
                        .and_then(|m| m.unit.as_deref())
                        .map_or(String::new(), |u| format!(" [{u}]"));
                    out.push_str(&format!(
                        "  {j:>3}  {}{unit}\n",
                        keys.display(&args, (i, j))
                    ));
                }
            }
        }
    }
    Ok(out)
}

/// The report of one evaluation through `evaluate`, its arguments read
/// from `values` with the manifest's names.
fn report_for(
    manifest: &Manifest,
    values: &Path,
    evaluate: &dyn Fn(&Request<'_>) -> Result<Output, Error>,
) -> Result<String, Error> {
    let model = manifest.model.as_str();
    let args = arguments(manifest)?;
    let resolved = resolve(model, &args, values)?;
    let get = |name: &str| -> &[f64] {
        args.iter()
            .position(|a| a.name == name)
            .map_or(&[], |i| resolved[i].as_slice())
    };
    let t = get("t").first().copied().unwrap_or(0.0);
    let request = Request {
        model,
        declaration_hash: &manifest.declaration_hash,
        t,
        q: get("q"),
        u: get("u"),
        params: get("params"),
        specified: get("specified"),
        inputs: get("inputs"),
    };
    let out = evaluate(&request)?;
    let n = out.udot.len();
    if out.mass_matrix.len() != n * n || out.forcing.len() != n {
        return Err(Error::Kernel {
            model: model.to_string(),
            message: format!(
                "the evaluator returned a mass matrix of {} entries and a forcing of {} for {n} speeds",
                out.mass_matrix.len(),
                out.forcing.len()
            ),
        });
    }
    let names = |g: &str| -> Vec<&str> {
        manifest
            .groups
            .iter()
            .find(|x| x.name == g)
            .map(|x| x.members.iter().map(|m| m.name.as_str()).collect())
            .unwrap_or_default()
    };
    let (q_names, u_names) = (names("q"), names("u"));
    // a NaN or infinite output is an error naming the kernel and the entry,
    // never a `null` in a report that exits 0
    let entry = |names: &[&str], i: usize| {
        names
            .get(i)
            .map_or(format!("[{i}]"), |s| format!("[{i}] ({s})"))
    };
    let outputs: [(&str, &[f64]); 4] = [
        ("mass_matrix", &out.mass_matrix),
        ("forcing", &out.forcing),
        ("udot", &out.udot),
        ("qdot", &out.qdot),
    ];
    for (kernel, values) in outputs {
        if let Some(i) = values.iter().position(|x| !x.is_finite()) {
            let place = match kernel {
                "mass_matrix" => format!("[{}][{}]", i / n.max(1), i % n.max(1)),
                "qdot" => entry(&q_names, i),
                _ => entry(&u_names, i),
            };
            return Err(Error::Kernel {
                model: model.to_string(),
                message: format!(
                    "kernel `{kernel}` output {place} is not finite ({})",
                    values[i]
                ),
            });
        }
    }
    report(model, &q_names, &u_names, &out, n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A manifest where `x` is both a coordinate and a parameter.
    const MANIFEST: &str = r#"{
        "model": "toy", "declaration_hash": "00",
        "groups": [
            {"name": "q", "members": [{"name": "x"}]},
            {"name": "u", "members": [{"name": "v"}]},
            {"name": "params", "members": [{"name": "x"}, {"name": "k"}]},
            {"name": "outputs", "members": [{"name": "y"}]}
        ],
        "kernels": [
            {"name": "mass_matrix", "arguments": ["t", "q", "params"]},
            {"name": "forcing", "arguments": ["t", "q", "u", "params"]},
            {"name": "qdot", "arguments": ["u"]},
            {"name": "udot", "arguments": ["t", "q", "u", "params"]},
            {"name": "rhs", "arguments": ["t", "q", "u", "params"]}
        ]
    }"#;

    /// A root with `generated/manifests/toy.json`, and a values file.
    fn setup(test: &str, manifest: &str, values: &str) -> (PathBuf, PathBuf) {
        let root =
            std::env::temp_dir().join(format!("kanegen-evaluate-{}-{test}", std::process::id()));
        let dir = root.join("generated/manifests");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("toy.json"), manifest).unwrap();
        let file = root.join("values.json");
        std::fs::write(&file, values).unwrap();
        (root, file)
    }

    /// Echoes its arguments: M = [t], f = q ++ params, q̇ = u, u̇ = [k].
    fn echo(r: &Request<'_>) -> Result<Output, Error> {
        Ok(Output {
            mass_matrix: vec![r.t],
            forcing: vec![r.q[0] + r.params[0]],
            qdot: r.u.to_vec(),
            udot: vec![r.params[1]],
        })
    }

    fn run_toy(test: &str, values: &str) -> Result<serde_json::Value, Error> {
        let (root, file) = setup(test, MANIFEST, values);
        let out = run(&root, "toy", &file, echo);
        let _ = std::fs::remove_dir_all(&root);
        out.map(|s| serde_json::from_str(&s).unwrap())
    }

    /// Runs the toy model on `values`, which must fail with an error that
    /// `expected` accepts.
    fn assert_rejected(test: &str, values: &str, expected: impl Fn(&Error) -> bool) {
        let e = run_toy(test, values).unwrap_err();
        assert!(expected(&e), "{e}");
    }

    #[test]
    fn qualified_names_resolve_ambiguity() {
        let v = run_toy(
            "ok",
            r#"{"t": 1, "q.x": 2, "v": 3, "params.x": 4, "params.k": 5}"#,
        )
        .unwrap();
        assert_eq!(v["mass_matrix"], serde_json::json!([[1.0]]));
        assert_eq!(v["forcing"], serde_json::json!([6.0]));
        assert_eq!(v["qdot"], serde_json::json!([3.0]));
        assert_eq!(v["udot"], serde_json::json!([5.0]));
        assert_eq!(v["q_names"], serde_json::json!(["x"]));
    }

    #[test]
    fn ambiguous_bare_names_are_errors() {
        let e = run_toy("ambiguous", r#"{"t": 1, "x": 2, "v": 3, "k": 5}"#).unwrap_err();
        assert!(matches!(e, Error::AmbiguousNames { .. }), "{e}");
        assert!(e.to_string().contains("`x` (q.x or params.x)"), "{e}");
    }

    #[test]
    fn missing_names_are_qualified_where_ambiguous() {
        let e = run_toy("missing", r#"{"k": 5}"#).unwrap_err();
        let Error::MissingNames { names, .. } = &e else {
            panic!("{e}")
        };
        assert_eq!(names, &["t", "q.x", "v", "params.x"]);
    }

    /// Fuzzing the values-file reader: arbitrary bytes and JSON-like soups
    /// of the manifest's names, numbers and punctuation; each case must end
    /// in a report or an error with a message, without panicking, within
    /// a bound. `KANEGEN_FUZZ_CASES` sets the count (default 512); the
    /// executions are printed.
    #[test]
    fn fuzz_values_files_never_panic() {
        let cases: u64 = match std::env::var("KANEGEN_FUZZ_CASES") {
            Ok(count) => count.parse().unwrap_or(512),
            Err(_) => 512,
        };
        const WORDS: &[&str] = &[
            "{",
            "}",
            "[",
            "]",
            ":",
            ",",
            "\"t\"",
            "\"q.x\"",
            "\"v\"",
            "\"u.v\"",
            "\"params.x\"",
            "\"k\"",
            "\"x\"",
            "\"y\"",
            "1",
            "-2.5e3",
            "1e999",
            "null",
            "true",
            "\"s\"",
            "0",
            "\"\\u0000\"",
            "\"",
        ];
        let (root, file) = setup("fuzz", MANIFEST, "{}");
        let mut state: u64 = 0x0f0f_1234_5678_9abc;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut executions = 0u64;
        for case in 0..cases {
            let text: Vec<u8> = if case % 2 == 0 {
                let len = next() % 300;
                (0..len).map(|_| next() as u8).collect()
            } else {
                let len = next() % 40;
                let words: Vec<&str> = (0..len)
                    .map(|_| WORDS[(next() % WORDS.len() as u64) as usize])
                    .collect();
                words.join(" ").into_bytes()
            };
            std::fs::write(&file, &text).unwrap();
            let start = std::time::Instant::now();
            let out = run(&root, "toy", &file, echo);
            let took = start.elapsed();
            assert!(
                took < std::time::Duration::from_secs(2),
                "{took:?} for {text:?}"
            );
            if let Err(e) = out {
                assert!(
                    !e.to_string().trim().is_empty(),
                    "an empty error for {text:?}"
                );
            }
            executions += 1;
        }
        let _ = std::fs::remove_dir_all(&root);
        println!("fuzz: {executions} values-file executions");
        assert_eq!(executions, cases);
    }

    #[test]
    fn non_finite_outputs_are_errors() {
        // the echo's forcing is q.x + params.x: 1e308 + 1e308 overflows
        assert_rejected(
            "overflow",
            r#"{"t": 1, "q.x": 1e308, "v": 3, "params.x": 1e308, "k": 5}"#,
            |e| matches!(e, Error::Kernel { message, .. } if message.contains("`forcing`") && message.contains("[0] (v)") && message.contains("inf")),
        );
        run_toy(
            "finite",
            r#"{"t": 1, "q.x": 1e307, "v": 3, "params.x": 1e307, "k": 5}"#,
        )
        .unwrap();
    }

    #[test]
    fn duplicate_keys_are_errors() {
        // serde_json's map would keep the last `q.x` silently
        assert_rejected(
            "dupkey",
            r#"{"t": 1, "q.x": 2, "q.x": 7, "v": 3, "params.x": 4, "k": 5}"#,
            |e| matches!(e, Error::ValuesFile { message, .. } if message.contains("`q.x`") && message.contains("twice")),
        );
        // the same file without the repetition is evaluated
        run_toy(
            "dupkey-ok",
            r#"{"t": 1, "q.x": 7, "v": 3, "params.x": 4, "k": 5}"#,
        )
        .unwrap();
    }

    #[test]
    fn values_given_twice_are_errors() {
        assert_rejected(
            "twice",
            r#"{"t": 1, "q.x": 2, "v": 3, "u.v": 3, "params.x": 4, "k": 5}"#,
            |e| matches!(e, Error::DuplicateNames { names, .. } if names == &["v"]),
        );
    }

    #[test]
    fn output_groups_are_not_inputs() {
        assert_rejected(
            "outputs",
            r#"{"t": 1, "q.x": 2, "v": 3, "params.x": 4, "k": 5, "y": 0}"#,
            |e| matches!(e, Error::UnexpectedNames { names, .. } if names == &["y"]),
        );
    }

    #[test]
    fn models_without_the_kernels_are_not_evaluable() {
        let manifest = r#"{"model": "toy", "declaration_hash": "00", "groups": [],
            "kernels": [{"name": "rhs", "arguments": ["x"]}]}"#;
        let (root, file) = setup("lacks", manifest, "{}");
        let e = run(&root, "toy", &file, echo).unwrap_err();
        let _ = std::fs::remove_dir_all(&root);
        assert!(
            e.to_string()
                .contains("lacks the kernels mass_matrix, forcing, qdot, udot (it has rhs)"),
            "{e}"
        );
    }

    #[test]
    fn unknown_kernel_arguments_are_not_evaluable() {
        let manifest = MANIFEST.replace(r#"["u"]"#, r#"["u", "aux"]"#);
        let (root, file) = setup("aux", &manifest, "{}");
        let e = run(&root, "toy", &file, echo).unwrap_err();
        let _ = std::fs::remove_dir_all(&root);
        assert!(e.to_string().contains("kernel `qdot` takes `aux`"), "{e}");
    }

    #[test]
    fn a_missing_manifest_is_an_error() {
        let root = std::env::temp_dir().join("kanegen-evaluate-no-such-root");
        let e = run(&root, "toy", Path::new("values.json"), echo).unwrap_err();
        assert!(matches!(e, Error::Manifest { .. }), "{e}");
    }
}
