//! A model lowered once for every backend: each kernel's lowered program and
//! emitted Rust function, each composite with its parts, and one
//! [`Signature`] per kernel (name, arguments with their lengths, result,
//! operations, fallibility), which the manifest, the C ABI and the CasADi
//! module all read. The backends (`rust`, `manifest`, `registry`, `c_abi`,
//! `casadi`) turn a [`LoweredModel`] into files; none lowers again.

use crate::emit::{
    emit_composite, emit_kernel, CompositeSpec, EmitError, KernelForm, KernelSpec, Shape,
};
use crate::lower::Program;
use crate::model::Model;

/// Names a generated model module defines besides its kernels and groups
/// (the registry adapter, the right-hand side over slices, the descriptor).
pub const RESERVED: [&str; 3] = ["evaluate", "rhs_slices", "KERNELS"];

/// One argument of a kernel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Arg {
    /// Its name (`t`, `q`, …: the manifest's group).
    pub name: String,
    /// Number of values (1 for a scalar).
    pub len: usize,
    /// A scalar, passed by value (else an array).
    pub scalar: bool,
}

/// What every backend needs to know of a kernel (or composite) from outside.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Signature {
    /// The kernel's name.
    pub name: String,
    /// Its doc comment.
    pub doc: String,
    /// Its arguments, in order.
    pub args: Vec<Arg>,
    /// Its result.
    pub shape: Shape,
    /// Whether it can fail (pivot guards).
    pub fallible: bool,
    /// Operations after CSE (a composite: the sum of its parts').
    pub operations: usize,
}

/// A kernel, lowered and emitted.
pub struct LoweredKernel<'m> {
    /// Its specification.
    pub spec: &'m KernelSpec,
    /// The straight-line program.
    pub program: Program,
    /// The Rust function emitted from it.
    pub item: syn::ItemFn,
    /// Its signature.
    pub signature: Signature,
}

/// A composite kernel with its parts.
pub struct LoweredComposite<'m> {
    /// Its specification.
    pub spec: &'m CompositeSpec,
    /// The kernels it calls, in order.
    pub parts: Vec<&'m KernelSpec>,
    /// The Rust function calling them.
    pub item: syn::ItemFn,
    /// Its signature.
    pub signature: Signature,
}

impl LoweredKernel<'_> {
    /// Runs the kernel on input values (in its arguments' order) as the
    /// compiled kernel computes it: its program, then for a looped solve
    /// [`crate::looped::solve_f64`]. `Err(k)`: guard k of the program, or
    /// pivot k of the solve, failed.
    pub fn eval(&self, inputs: &[f64]) -> Result<Vec<f64>, usize> {
        let out = self.program.eval(inputs)?;
        match self.spec.form {
            KernelForm::Straight => Ok(out),
            KernelForm::LoopedSolve => {
                let n = self.spec.shape.len();
                let (mut m, mut f) = (out[..n * n].to_vec(), out[n * n..].to_vec());
                crate::looped::solve_f64(&mut m, &mut f)?;
                Ok(f)
            }
        }
    }
}

/// A model with every kernel lowered, built once per model.
pub struct LoweredModel<'m> {
    /// The model.
    pub model: &'m Model,
    /// Its kernels, in the model's order.
    pub kernels: Vec<LoweredKernel<'m>>,
    /// Its composites, in the model's order.
    pub composites: Vec<LoweredComposite<'m>>,
}

fn args(spec: &KernelSpec) -> Vec<Arg> {
    spec.args
        .iter()
        .map(|a| Arg {
            name: a.name.clone(),
            len: if a.scalar { 1 } else { a.symbols.len() },
            scalar: a.scalar,
        })
        .collect()
}

impl<'m> LoweredModel<'m> {
    /// Lowers every kernel of `model` and resolves its composites.
    pub fn new(model: &'m Model) -> Result<LoweredModel<'m>, EmitError> {
        let mut kernels = Vec::new();
        for spec in &model.kernels {
            let k = emit_kernel(&model.ctx, spec)?;
            let signature = Signature {
                name: spec.name.clone(),
                doc: spec.doc.clone(),
                args: args(spec),
                shape: spec.shape,
                fallible: spec.fallible(),
                operations: k.program.op_count()
                    + match spec.form {
                        KernelForm::Straight => 0,
                        KernelForm::LoopedSolve => crate::looped::solve_ops(spec.shape.len()),
                    },
            };
            kernels.push(LoweredKernel {
                spec,
                program: k.program,
                item: k.item,
                signature,
            });
        }
        let mut composites = Vec::new();
        for comp in &model.composites {
            let parts: Vec<&KernelSpec> = comp
                .parts
                .iter()
                .map(|p| {
                    model
                        .kernels
                        .iter()
                        .find(|k| &k.name == p)
                        .ok_or_else(|| EmitError::Part {
                            kernel: comp.name.clone(),
                            part: p.clone(),
                        })
                })
                .collect::<Result<_, _>>()?;
            let item = emit_composite(comp, &parts)?;
            // a composite computes what its parts compute, and nothing else
            let operations = comp
                .parts
                .iter()
                .filter_map(|p| kernels.iter().find(|k| &k.signature.name == p))
                .map(|k| k.signature.operations)
                .sum();
            let signature = Signature {
                name: comp.name.clone(),
                doc: comp.doc.clone(),
                args: args(parts[0]),
                shape: Shape::Vector(parts.iter().map(|p| p.shape.len()).sum()),
                fallible: parts.iter().any(|p| p.fallible()),
                operations,
            };
            composites.push(LoweredComposite {
                spec: comp,
                parts,
                item,
                signature,
            });
        }
        let lowered = LoweredModel {
            model,
            kernels,
            composites,
        };
        if let Some(s) = lowered
            .signatures()
            .find(|s| RESERVED.contains(&s.name.as_str()))
        {
            return Err(EmitError::Reserved {
                kernel: s.name.clone(),
            });
        }
        Ok(lowered)
    }

    /// Every kernel's signature, then every composite's.
    pub fn signatures(&self) -> impl Iterator<Item = &Signature> {
        self.kernels
            .iter()
            .map(|k| &k.signature)
            .chain(self.composites.iter().map(|c| &c.signature))
    }

    /// Operations after CSE of each kernel (not the composites), in order.
    pub fn kernel_ops(&self) -> Vec<(String, usize)> {
        self.kernels
            .iter()
            .map(|k| (k.signature.name.clone(), k.signature.operations))
            .collect()
    }

    /// Operations after CSE summed over the kernels.
    pub fn operations(&self) -> usize {
        self.kernels.iter().map(|k| k.signature.operations).sum()
    }
}
