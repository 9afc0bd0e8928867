//! The random-system oracle: random tree-structured multibody systems
//! (2–6 bodies; revolute, prismatic and six-DOF joints about random axes;
//! random masses, inertias, offsets, gravity, forces at points and torques)
//! are declared as `.kane` text, read and derived through the front end
//! (`kanegen_lang::load_str`), and their `mass_matrix` and `forcing`
//! kernels, evaluated by the model's interpreter (no compilation), are
//! compared at random states with the hand-written composite-rigid-body and
//! recursive Newton–Euler formulation of
//! `kanegen_tests::reference::tree_dynamics` (which knows nothing of the
//! kanegen engine).
//!
//! The speeds are the joint rates (`dot(q) = u`), the six-DOF joint being a
//! translation `[x, y, z]` in a fixed frame followed by a body-fixed z-y-x
//! `sequence`, so the two formulations have the same M and f exactly.
//! Seeds are reproducible (`KANEGEN_ORACLE_SEED` picks the first, printed);
//! a failing system is printed as a declaration to paste into a `.kane`
//! file.

use kanegen::Symbol;
use kanegen_compare::{rel_err, Worst};
use kanegen_tests::reference::tree_dynamics::{
    axis_rotation, Joint, Link, Load, Tree, IDENTITY, M3,
};
use kanegen_tests::reference::TestRng;
use std::collections::HashMap;
use std::fmt::Write;

/// Systems per run.
const SYSTEMS: usize = 200;
/// States per system.
const STATES: usize = 2;
/// Relative tolerance (to the largest entry of M, of f).
const TOL: f64 = 1e-10;

/// A number with six decimals, as written in the declaration and used by
/// the reference (the printed text parses back to exactly that value).
fn num(rng: &mut TestRng, lo: f64, hi: f64) -> (String, f64) {
    let s = format!("{:.6}", rng.uniform(lo, hi));
    let v: f64 = s.parse().expect("a number");
    (s, v)
}

fn vec3(rng: &mut TestRng, lo: f64, hi: f64) -> ([String; 3], [f64; 3]) {
    let (a, b, c) = (num(rng, lo, hi), num(rng, lo, hi), num(rng, lo, hi));
    ([a.0, b.0, c.0], [a.1, b.1, c.1])
}

fn list(s: &[String; 3]) -> String {
    format!("[{}, {}, {}]", s[0], s[1], s[2])
}

/// A random symmetric positive-definite inertia satisfying the triangle
/// inequality: R diag(a, b, c) Rᵀ with a, b, c principal moments of a
/// real body (each below the sum of the others), as text (entries
/// symmetric by construction, printed once and mirrored) and values.
fn inertia(rng: &mut TestRng) -> (String, M3) {
    let (a, b) = (rng.uniform(0.05, 1.0), rng.uniform(0.05, 1.0));
    let c = rng.uniform((a - b).abs() + 0.02, a + b - 0.02);
    let r = {
        let r1 = axis_rotation(2, rng.uniform(-3.0, 3.0));
        let r2 = axis_rotation(1, rng.uniform(-1.5, 1.5));
        mul(&r1, &r2)
    };
    let d = [a, b, c];
    let mut text = [
        [String::new(), String::new(), String::new()],
        Default::default(),
        Default::default(),
    ];
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in i..3 {
            let v: f64 = (0..3).map(|k| r[i][k] * d[k] * r[j][k]).sum();
            let s = format!("{v:.6}");
            let v: f64 = s.parse().expect("a number");
            text[i][j] = s.clone();
            text[j][i] = s;
            m[i][j] = v;
            m[j][i] = v;
        }
    }
    let rows: Vec<String> = text
        .iter()
        .map(|r| format!("[{}, {}, {}]", r[0], r[1], r[2]))
        .collect();
    (format!("[{}]", rows.join(", ")), m)
}

fn mul(a: &M3, b: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// A random system: its declaration and the reference tree.
struct System {
    declaration: String,
    tree: Tree,
}

fn random_system(seed: u64) -> System {
    let mut rng = TestRng::new(seed);
    let bodies = 2 + (rng.uniform(0.0, 5.0) as usize).min(4);
    let mut geometry = String::new();
    let (mut coords, mut speeds, mut kin, mut loads) = (vec![], vec![], vec![], String::new());
    let mut links: Vec<Link> = vec![];
    // per body: its frame's name and its last link (where children attach)
    let mut body_link: Vec<usize> = vec![];
    let mut six_dof = 0;
    for b in 1..=bodies {
        let parent = if b == 1 {
            0
        } else {
            rng.uniform(0.0, b as f64) as usize
        };
        let (pframe, ppoint, plink) = if parent == 0 {
            ("N".to_string(), "O".to_string(), None)
        } else {
            (
                format!("B{parent}"),
                format!("O{parent}"),
                Some(body_link[parent - 1]),
            )
        };
        // the joint frame F: a fixed rotation of the parent's frame
        let (za, zv) = num(&mut rng, -3.0, 3.0);
        let (ya, yv) = num(&mut rng, -1.5, 1.5);
        let rotation = mul(&axis_rotation(2, zv), &axis_rotation(1, yv));
        writeln!(geometry, "frame E{b} = rotate({pframe}, z, {za});").unwrap();
        writeln!(geometry, "frame F{b} = rotate(E{b}, y, {ya});").unwrap();
        let (ot, ov) = vec3(&mut rng, -0.5, 0.5);
        let pick = rng.uniform(0.0, 1.0);
        // at most one six-DOF joint keeps the derivation short in debug
        let kind = if pick < 0.15 && six_dof < 1 {
            2
        } else if pick < 0.6 {
            1
        } else {
            0
        };
        let blank = |parent, rotation, offset, axis, joint| Link {
            parent,
            rotation,
            offset,
            axis,
            joint,
            mass: 0.0,
            com: [0.0; 3],
            inertia: [[0.0; 3]; 3],
            loads: vec![],
        };
        match kind {
            0 | 1 => {
                // a hinge about F.x (angle q), or a slide along it (s)
                let (q, angle, slide, joint) = if kind == 0 {
                    let q = format!("q{b}");
                    (q.clone(), q, String::new(), Joint::Revolute)
                } else {
                    let q = format!("s{b}");
                    let slide = format!(" + {q} * F{b}.x");
                    (q, "0".to_string(), slide, Joint::Prismatic)
                };
                writeln!(geometry, "frame B{b} = rotate(F{b}, x, {angle});").unwrap();
                writeln!(
                    geometry,
                    "point O{b} = {ppoint} + {} in {pframe}{slide};",
                    list(&ot)
                )
                .unwrap();
                links.push(blank(plink, rotation, ov, 0, joint));
                coords.push(q);
            }
            _ => {
                six_dof += 1;
                let names = ["x", "y", "z", "psi", "theta", "phi"].map(|n| format!("{n}{b}"));
                writeln!(
                    geometry,
                    "point O{b} = {ppoint} + {} in {pframe} + [{}, {}, {}] in F{b};",
                    list(&ot),
                    names[0],
                    names[1],
                    names[2]
                )
                .unwrap();
                writeln!(
                    geometry,
                    "frame B{b} = sequence(F{b}, z {}, y {}, x {});",
                    names[3], names[4], names[5]
                )
                .unwrap();
                links.push(blank(plink, rotation, ov, 0, Joint::Prismatic));
                for axis in [1, 2] {
                    let p = links.len() - 1;
                    links.push(blank(Some(p), IDENTITY, [0.0; 3], axis, Joint::Prismatic));
                }
                for axis in [2, 1, 0] {
                    let p = links.len() - 1;
                    links.push(blank(Some(p), IDENTITY, [0.0; 3], axis, Joint::Revolute));
                }
                coords.extend(names);
            }
        }
        let last = links.len() - 1;
        body_link.push(last);
        // the body
        let (mt, mv) = num(&mut rng, 0.2, 5.0);
        let (ct, cv) = vec3(&mut rng, -0.5, 0.5);
        let (it, iv) = inertia(&mut rng);
        writeln!(geometry, "point G{b} = O{b} + {} in B{b};", list(&ct)).unwrap();
        writeln!(
            geometry,
            "body b{b} {{ mass: {mt}, centre: G{b}, frame: B{b}, inertia: {it} in B{b} }}"
        )
        .unwrap();
        let link = &mut links[last];
        link.mass = mv;
        link.com = cv;
        link.inertia = iv;
        // loads
        if rng.uniform(0.0, 1.0) < 0.6 {
            let (at, av) = vec3(&mut rng, -0.5, 0.5);
            let (ft, fv) = vec3(&mut rng, -5.0, 5.0);
            let body_axes = rng.uniform(0.0, 1.0) < 0.5;
            writeln!(geometry, "point A{b} = O{b} + {} in B{b};", list(&at)).unwrap();
            let frame = load_frame(body_axes, b);
            writeln!(loads, "force on A{b}: {} in {frame};", list(&ft)).unwrap();
            link.loads.push(Load::Force {
                at: av,
                force: fv,
                body_axes,
            });
        }
        if rng.uniform(0.0, 1.0) < 0.5 {
            let (tt, tv) = vec3(&mut rng, -2.0, 2.0);
            let body_axes = rng.uniform(0.0, 1.0) < 0.5;
            let frame = load_frame(body_axes, b);
            writeln!(loads, "torque on B{b}: {} in {frame};", list(&tt)).unwrap();
            link.loads.push(Load::Torque {
                torque: tv,
                body_axes,
            });
        }
    }
    for c in &coords {
        let u = format!("u_{c}");
        kin.push(format!("    dot({c}) = {u};"));
        speeds.push(u);
    }
    let (gt, gv) = vec3(&mut rng, -10.0, 10.0);
    let declaration = format!(
        "name random_tree;\ntitle \"random tree, seed {seed:#x}\";\ninertial N, origin O;\n\
         coordinates {};\nspeeds {};\n{geometry}kinematics {{\n{}\n}}\n\
         gravity {} in N;\n{loads}",
        coords.join(", "),
        speeds.join(", "),
        kin.join("\n"),
        list(&gt)
    );
    System {
        declaration,
        tree: Tree { links, gravity: gv },
    }
}

/// A kernel of `model` evaluated by the interpreter at (q, u), t = 0.
fn interpret(model: &kanegen::model::Model, name: &str, q: &[f64], u: &[f64]) -> Vec<f64> {
    let kernel = model
        .kernels
        .iter()
        .find(|k| k.name == name)
        .unwrap_or_else(|| panic!("no `{name}` kernel"));
    let mut env: HashMap<Symbol, f64> = HashMap::new();
    for a in &kernel.args {
        let values: &[f64] = match a.name.as_str() {
            "q" => q,
            "u" => u,
            "t" => &[0.0],
            _ => &[],
        };
        assert_eq!(a.symbols.len(), values.len(), "argument {}", a.name);
        env.extend(a.symbols.iter().copied().zip(values.iter().copied()));
    }
    model.ctx.eval_many(&kernel.outputs, &|s| {
        env.get(&s).copied().unwrap_or(f64::NAN)
    })
}

/// The worst relative error of `got` against `want`, relative to `want`'s
/// largest entry (NaN-propagating), and the entry.
fn compare(got: &[f64], want: &[f64]) -> Worst<usize> {
    let floor = want
        .iter()
        .fold(1e-300, |acc, w| kanegen_compare::nan_max(acc, w.abs()));
    let mut worst = Worst::located();
    assert_eq!(got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        worst.record_at(rel_err(*g, *w, floor), i);
    }
    worst
}

/// Checks the systems of `seeds`: the worst errors of M and f, the total
/// and largest number of degrees of freedom.
fn check_systems(seeds: impl Iterator<Item = u64>) -> (Worst, Worst, usize, usize) {
    let (mut worst_m, mut worst_f) = (Worst::new(), Worst::new());
    let (mut dofs, mut max_dof) = (0, 0);
    for seed in seeds {
        let system = random_system(seed);
        let model =
            kanegen_lang::load_str("random_tree.kane", &system.declaration).unwrap_or_else(|e| {
                panic!(
                    "seed {seed:#x}: the declaration is rejected:\n{e}\n{}",
                    system.declaration
                )
            });
        let n = system.tree.dof();
        dofs += n;
        max_dof = max_dof.max(n);
        let mut rng = TestRng::new(seed ^ 0x9e37_79b9_7f4a_7c15);
        for _ in 0..STATES {
            let q: Vec<f64> = (0..n).map(|_| rng.uniform(-1.5, 1.5)).collect();
            let u: Vec<f64> = (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect();
            let (m, f) = (
                interpret(&model, "mass_matrix", &q, &u),
                interpret(&model, "forcing", &q, &u),
            );
            let (em, ef) = (
                compare(&m, &system.tree.mass_matrix(&q)),
                compare(&f, &system.tree.forcing(&q, &u)),
            );
            let (vm, vf) = (em.value(), ef.value());
            assert!(
                em.is_within(TOL) && ef.is_within(TOL),
                "seed {seed:#x}: kanegen and Newton–Euler differ (M: {vm:.3e} at entry {:?}, f: {vf:.3e} at entry {:?}) \
                 at q = {q:?}, u = {u:?}; the system, to paste into a .kane file:\n\n{}",
                em.at(),
                ef.at(),
                system.declaration
            );
            worst_m.record(vm);
            worst_f.record(vf);
        }
    }
    (worst_m, worst_f, dofs, max_dof)
}

/// The frame a random load is given in: body `b`'s axes or `N`.
fn load_frame(body_axes: bool, b: usize) -> String {
    if body_axes {
        format!("B{b}")
    } else {
        "N".into()
    }
}

#[test]
fn random_trees_agree_with_newton_euler() {
    let first: u64 = std::env::var("KANEGEN_ORACLE_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_0000);
    println!(
        "random-system oracle: seeds {first:#x} .. {:#x} (KANEGEN_ORACLE_SEED)",
        first + SYSTEMS as u64
    );
    let start = std::time::Instant::now();
    // the systems are independent: spread them over the available cores
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(4) as u64;
    let results: Vec<(Worst, Worst, usize, usize)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    check_systems(
                        (0..SYSTEMS as u64)
                            .filter(|k| k % threads == t)
                            .map(|k| first + k),
                    )
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    });
    let (mut worst_m, mut worst_f, mut dofs, mut max_dof) = (Worst::new(), Worst::new(), 0, 0);
    for (m, f, d, x) in results {
        worst_m.merge(m);
        worst_f.merge(f);
        dofs += d;
        max_dof = max_dof.max(x);
    }
    println!(
        "random-system oracle: {SYSTEMS} systems ({dofs} DOF in all, up to {max_dof}), {STATES} states each: \
         worst relative error M {:.3e}, f {:.3e} (tolerance {TOL:e}), {:.1} s",
        worst_m.value(),
        worst_f.value(),
        start.elapsed().as_secs_f64()
    );
}

/// The oracle can fail: a reference whose heaviest link is 1 ppm heavier,
/// or a NaN from the kernel side, is caught at the oracle's tolerance.
#[test]
fn the_oracle_detects_a_wrong_mass_and_nan() {
    let system = random_system(0x5eed_0000);
    let model = kanegen_lang::load_str("random_tree.kane", &system.declaration).expect("derives");
    let n = system.tree.dof();
    let (q, u) = (vec![0.3; n], vec![-0.7; n]);
    let m = interpret(&model, "mass_matrix", &q, &u);
    assert!(compare(&m, &system.tree.mass_matrix(&q)).is_within(TOL));
    let mut wrong = system.tree.clone();
    let heaviest = (0..n)
        .max_by(|&a, &b| wrong.links[a].mass.total_cmp(&wrong.links[b].mass))
        .expect("links");
    wrong.links[heaviest].mass *= 1.0 + 1e-6;
    assert!(!compare(&m, &wrong.mass_matrix(&q)).is_within(TOL));
    let mut nan = m.clone();
    nan[0] = f64::NAN;
    assert!(!compare(&nan, &system.tree.mass_matrix(&q)).is_within(TOL));
}
