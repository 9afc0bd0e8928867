//! The planar n-link pendulum on a cart: a cart of mass m0 on a horizontal
//! rail (coordinate x, pushed by the input force F) carrying a chain of n
//! massless links of length l with a particle of mass m at each joint end.
//! Link angles qᵢ are absolute, measured from the downward vertical; the
//! speeds are the coordinate rates. Gravity g acts downward. A model family
//! for benchmarks (derivation time and operation count against n), declared
//! once with `const n` and a `for` over the links; [`build`] instantiates it
//! with any n.

/// The declaration (its macro-made `build()` is the three-link member).
mod declaration {
    kanegen_derive::model! {
        const n = 3;
        name nlink_cart_[n];
        title "Planar {n}-link pendulum on a cart (particle bobs), by Kane's method";
        inertial N, origin O;
        parameter m0 "kg", m "kg", l "m", g "m/s^2";
        input F "N";
        coordinates x;
        speeds ux;
        point P[0] = O + [x, 0, 0] in N;
        particle cart { mass: m0, at: P[0] }
        for i in 1..=n {
            coordinates q[i];
            speeds u[i];
            frame A[i] = rotate(N, z, q[i]);
            point P[i] = P[i - 1] - l * A[i].y;
            particle bob[i] { mass: m, at: P[i] }
        }
        kinematics {
            dot(x) = ux;
            for i in 1..=n {
                dot(q[i]) = u[i];
            }
        }
        gravity [0, -g, 0] in N;
        force on P[0]: [F, 0, 0] in N;
    }
}

/// Derives the model with `n` links; `jacobians` adds the linearisation
/// kernels (their size grows as n³: the benchmark times both). An `n`
/// beyond the front end's family bound is an error, not a panic.
pub fn build(n: usize, jacobians: bool) -> Result<kanegen::model::Model, kanegen::Error> {
    let count = i64::try_from(n).map_err(|_| kanegen::Error::Model {
        model: "nlink_cart".into(),
        message: format!("{n} links is too many"),
    })?;
    declaration::build_with(&kanegen_lang::Instance {
        constants: &[("n", count)],
        jacobians,
    })
}

/// The registered member of the family (three links: the declaration's
/// own `const n = 3`, with the Jacobians).
pub fn build_3() -> Result<kanegen::model::Model, kanegen::Error> {
    declaration::build()
}
