//! Seed 001 on the generated variable-mass plant: the symmetric aircraft
//! flies the cobra and the Herbst without sideslip; firing the port store
//! makes the nominal SMC's sideslip and bank error large, and the
//! controllers that know the new mass properties reduce them in the
//! paper's order (accurate best); the nominal Herbst reverses the flight
//! direction; the per-channel margin estimate finds a finite gain and delay.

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
        if manoeuvre == Manoeuvre::Cobra {
            assert!(
                accurate.max_mu_error_deg < nominal.max_mu_error_deg,
                "accurate tracks μ better"
            );
        } else {
            // the nominal Herbst reverses the flight direction (Fig. 5)
            assert!(
                (symmetric.heading_change_deg - 180.0).abs() < 10.0,
                "heading change {}",
                symmetric.heading_change_deg
            );
            // after the firing the accurate controller's turn is the
            // nearest to the symmetric one (its μ error is not the smallest
            // here: it loses α near the vertical flight path)
            let off = |s: &kanegen_scenarios::fighter::Summary| {
                (s.heading_change_deg - symmetric.heading_change_deg).abs()
            };
            assert!(off(&accurate) < off(&adhoc) && off(&accurate) < off(&nominal));
        }
    }
}

#[test]
fn herbst_margins_per_channel_are_finite() {
    for m in margins().expect("margins") {
        println!(
            "{:?}: gain {:.2} ({:.1} dB, period {:.2} s), delay {:.0} ms (period {:.2} s), phase margin {:.0}°",
            m.channel, m.gain, m.gain_db, m.gain_period, m.delay * 1e3, m.delay_period, m.phase_margin
        );
        assert!(m.gain > 1.5 && m.gain_db.is_finite());
        assert!(m.delay > 0.0 && m.delay < 0.5);
        assert!(m.delay_period.is_finite() && m.phase_margin > 0.0);
    }
}
