//! Seed 001 on the generated variable-mass plant: the symmetric aircraft
//! flies the cobra and the Herbst without sideslip; firing the port store
//! makes the nominal SMC's sideslip and bank error large, and the
//! controllers that know the new mass properties reduce them in the
//! paper's order (accurate best); the margin estimate finds a finite gain
//! and delay.

use kanegen_flight::smc::SmcVariant;
use kanegen_scenarios::fighter::{fly, margins, runs, summarise, Manoeuvre};

#[test]
fn cobra_and_herbst_with_and_without_the_store() {
    for manoeuvre in [Manoeuvre::Cobra, Manoeuvre::Herbst] {
        let summaries: Vec<_> = runs(manoeuvre)
            .iter()
            .map(|spec| {
                let s = summarise(&fly(spec).expect("flies"));
                println!(
                    "{manoeuvre:?} {:?} ejection {}: {s:?}",
                    spec.variant, spec.ejection
                );
                (spec.variant, spec.ejection, s)
            })
            .collect();
        let symmetric = &summaries[0].2;
        // the Herbst rolls the aircraft: a few degrees of sideslip
        assert!(
            symmetric.max_abs_beta_deg < 8.0,
            "symmetric β {}",
            symmetric.max_abs_beta_deg
        );
        if manoeuvre == Manoeuvre::Cobra {
            assert!(
                symmetric.max_abs_beta_deg < 1e-6,
                "the symmetric cobra has no sideslip"
            );
            assert!(
                symmetric.max_nose_elevation_deg > 90.0,
                "the nose passes vertical"
            );
        }
        let by = |v: SmcVariant| {
            summaries
                .iter()
                .find(|x| x.1 && x.0 == v)
                .map(|x| x.2)
                .expect("run")
        };
        let (nominal, adhoc, accurate) = (
            by(SmcVariant::Nominal),
            by(SmcVariant::AdHoc),
            by(SmcVariant::Accurate),
        );
        assert!(
            nominal.max_abs_beta_deg > 3.0 * symmetric.max_abs_beta_deg.max(1.0),
            "the ejection disturbs the nominal SMC"
        );
        assert!(
            accurate.max_abs_beta_deg < adhoc.max_abs_beta_deg
                && adhoc.max_abs_beta_deg < nominal.max_abs_beta_deg,
            "paper's ordering of β"
        );
        assert!(
            accurate.max_mu_error_deg < nominal.max_mu_error_deg,
            "accurate tracks μ better"
        );
    }
}

#[test]
fn herbst_margins_are_finite() {
    let (k_c, gm, tau, omega, pm) = margins().expect("margins");
    println!("gain margin {gm:.1} dB (k_c {k_c:.2}), τ_c {tau:.3} s, ω {omega:.2} rad/s, phase margin {pm:.0}°");
    assert!(k_c > 1.5 && gm.is_finite());
    assert!(tau > 0.0 && tau < 0.5);
    assert!(omega.is_finite() && pm > 0.0);
}
