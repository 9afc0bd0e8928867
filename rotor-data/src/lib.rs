//! Helicopter data sets for the 9-DOF model (`models/src/helicopter.rs`),
//! the rotor-mode command and the rotor scenario, in SI units, with their
//! sources. Pure data in a crate of its own (no dependencies, `no_std`), so
//! that the model declarations and tests (on the generator's side) and the
//! scenarios and loops (on the generated kernels' side, without the
//! generator) read the same numbers.
//!
//! - **Lynx** (hingeless, Westland): Padfield, *Helicopter Flight
//!   Dynamics*, 2nd ed. (Blackwell/AIAA, 2007), Appendix 4B, Table 4B.1
//!   (configuration data of the Lynx, Bo105 and Puma), rotor as Padfield's
//!   centre-spring equivalent (ε = 0, K_β with λ_β² = 1.193).
//! - **Bo105** (hingeless, MBB): the same table; rotor as Padfield's
//!   centre-spring equivalent (ε = 0, K_β = 113 330 N m/rad, λ_β² = 1.248).
//!   An offset hinge with no spring (ε = 0.142) has the same hover flap
//!   frequency ratio, but not the same flap damping or control phasing: the
//!   aerodynamic moment about an offset hinge acts on the outboard span only,
//!   so its Lock number is effectively lower (flap damping a third lower in
//!   this model: −0.210 against −0.317 per rev) and the control-advance angle
//!   larger (30.6° against 21.4° for the centre spring). Padfield tabulates
//!   the centre-spring form.
//! - **UH-60A** (articulated, Sikorsky): Howlett, *UH-60A Black Hawk
//!   engineering simulation program*, NASA CR-166309 (1981), and Ballin,
//!   NASA TM-88360 (1987): e = 0.381 m, no spring.
//! - **UH-1H-class teetering rotor** (Bell 205 geometry: two blades,
//!   R = 7.32 m, c = 0.533 m, 324 rpm): public specifications; inertia,
//!   blade and tail data are representative estimates, not a validated
//!   aircraft.
//!
//! The values were transcribed from the cited tables as recalled in this
//! work (the books and reports were not at hand to re-check every digit);
//! quantities the sources do not give in Chen's parametrisation (blade first
//! moment M_β and mass m_b, from a uniform blade on (e, R): m_b = 3I_β/(R−e)²,
//! M_β = m_b(R − e)/2; profile drag δ = δ0 + δ2 C_T² at the trim C_T; fuselage
//! flat-plate areas; hub offsets) are estimates, marked `estimate` in
//! `docs/rotor-helicopters.md`. All are flown with the paper's rotation
//! sense (anticlockwise seen from above); for an aircraft whose rotor turns
//! the other way the lateral–directional results are mirror images.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

/// One helicopter: every parameter of the `helicopter` model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Helicopter {
    /// Short name (command line, file names).
    pub name: &'static str,
    /// What it is.
    pub title: &'static str,
    /// Rotor type: "articulated", "hingeless" or "teetering".
    pub rotor: &'static str,
    /// The model's parameters, in [`PARAMETERS`] order.
    pub values: [f64; PARAMETERS.len()],
}

/// The `helicopter` model's parameters: name, unit, description.
#[rustfmt::skip]
pub const PARAMETERS: [(&str, &str, &str); 42] = [
    ("m", "kg", "mass (whole helicopter, rotor included)"),
    ("Ixx", "kg m^2", "roll inertia about the centre of gravity"),
    ("Iyy", "kg m^2", "pitch inertia"),
    ("Izz", "kg m^2", "yaw inertia"),
    ("Ixz", "kg m^2", "product of inertia ∫xz dm"),
    ("g", "m/s^2", "gravity"),
    ("rho", "kg/m^3", "air density"),
    ("Nb", "1", "number of main-rotor blades"),
    ("R", "m", "main-rotor radius"),
    ("Omega", "rad/s", "main-rotor speed"),
    ("a", "1/rad", "blade lift-curve slope"),
    ("chord", "m", "blade chord"),
    ("I_beta", "kg m^2", "blade flap inertia about the hinge"),
    ("epsilon", "1", "hinge offset e/R"),
    ("K_beta", "N m/rad", "hinge spring per blade (teetering: half the teeter spring)"),
    ("K1", "1", "pitch–flap coupling tan δ3"),
    ("M_beta", "kg m", "blade first mass moment about the hinge"),
    ("m_blade", "kg", "blade mass"),
    ("theta_t", "rad", "blade twist (tip with respect to the shaft axis)"),
    ("delta", "1", "blade profile drag coefficient"),
    ("i_s", "rad", "shaft tilt, forward positive"),
    ("x_h", "m", "hub position ahead of the centre of gravity"),
    ("y_h", "m", "hub position to the right"),
    ("z_h", "m", "hub position below the centre of gravity (negative: above)"),
    ("teeter", "1", "1: teetering rotor, coning held at its precone; 0: otherwise"),
    ("R_t", "m", "tail-rotor radius"),
    ("Omega_t", "rad/s", "tail-rotor speed"),
    ("sigma_t", "1", "tail-rotor solidity"),
    ("a_t", "1/rad", "tail-rotor lift-curve slope"),
    ("x_t", "m", "tail-rotor hub ahead of the centre of gravity (negative: behind)"),
    ("z_t", "m", "tail-rotor hub below the centre of gravity"),
    ("S_x", "m^2", "fuselage flat-plate area, longitudinal"),
    ("S_y", "m^2", "fuselage flat-plate area, lateral"),
    ("S_z", "m^2", "fuselage flat-plate area, vertical"),
    ("S_ht", "m^2", "horizontal tailplane area"),
    ("a_ht", "1/rad", "tailplane lift-curve slope"),
    ("x_ht", "m", "tailplane ahead of the centre of gravity"),
    ("alpha_ht", "rad", "tailplane incidence"),
    ("S_vf", "m^2", "vertical fin area"),
    ("a_vf", "1/rad", "fin lift-curve slope"),
    ("x_vf", "m", "fin ahead of the centre of gravity"),
    ("z_vf", "m", "fin below the centre of gravity"),
];

/// The index of a parameter in [`PARAMETERS`].
pub fn index(name: &str) -> Option<usize> {
    PARAMETERS.iter().position(|p| p.0 == name)
}

impl Helicopter {
    /// A parameter's value by name (NaN if there is no such parameter).
    pub fn get(&self, name: &str) -> f64 {
        index(name).map_or(f64::NAN, |i| self.values[i])
    }

    /// γ = ρacR⁴/I_β.
    pub fn lock_number(&self) -> f64 {
        let r2 = self.get("R") * self.get("R");
        self.get("rho") * self.get("a") * self.get("chord") * r2 * r2 / self.get("I_beta")
    }

    /// K_β/(I_βΩ²).
    pub fn kbeta(&self) -> f64 {
        self.get("K_beta") / (self.get("I_beta") * self.get("Omega") * self.get("Omega"))
    }

    /// R M_β/I_β.
    pub fn mbeta(&self) -> f64 {
        self.get("R") * self.get("M_beta") / self.get("I_beta")
    }

    /// R² m_b/I_β.
    pub fn mblade(&self) -> f64 {
        self.get("R") * self.get("R") * self.get("m_blade") / self.get("I_beta")
    }

    /// Rotor solidity Nc/(πR).
    pub fn solidity(&self) -> f64 {
        self.get("Nb") * self.get("chord") / (core::f64::consts::PI * self.get("R"))
    }
}

/// Uniform-blade mass moments on (e, R): (M_β, m_b) from I_β.
const fn uniform(i_beta: f64, r: f64, e: f64) -> (f64, f64) {
    let l = r - e;
    let m = 3.0 * i_beta / (l * l);
    (m * l / 2.0, m)
}

const LYNX_BLADE: (f64, f64) = uniform(678.14, 6.4, 0.0);
const BO105_BLADE: (f64, f64) = uniform(231.7, 4.91, 0.0);
const UH60_BLADE: (f64, f64) = uniform(2050.0, 8.178, 0.381);
const UH1_BLADE: (f64, f64) = uniform(1900.0, 7.315, 0.0);

/// The data sets.
pub const HELICOPTERS: [Helicopter; 4] = [LYNX, BO105, UH60, TEETER];

/// The Westland Lynx.
pub const LYNX: Helicopter = Helicopter {
    name: "lynx",
    title: "Westland Lynx (Padfield 2007, Table 4B.1), centre-spring rotor",
    rotor: "hingeless",
    values: [
        4313.7,
        2767.1,
        13904.5,
        12208.8,
        2034.8,
        9.81,
        1.225, // airframe
        4.0,
        6.4,
        35.63,
        6.0,
        0.391,
        678.14,
        0.0,
        166352.0,
        0.0, // rotor
        LYNX_BLADE.0,
        LYNX_BLADE.1,
        -0.14,
        0.0112,
        0.0698, // blade, shaft
        0.0198,
        0.0,
        -1.274,
        0.0, // hub, teeter
        1.106,
        206.6,
        0.208,
        6.0,
        -7.66,
        -1.146, // tail rotor
        1.6,
        8.0,
        10.0, // fuselage (estimates)
        1.197,
        3.5,
        -7.66,
        0.0, // tailplane
        1.107,
        3.5,
        -7.48,
        -0.9, // fin
    ],
};

/// The MBB Bo105.
pub const BO105: Helicopter = Helicopter {
    name: "bo105",
    title: "MBB Bo105 (Padfield 2007, Table 4B.1), centre-spring rotor",
    rotor: "hingeless",
    values: [
        2200.0,
        1433.0,
        4973.0,
        4099.0,
        660.0,
        9.81,
        1.225, // airframe
        4.0,
        4.91,
        44.4,
        6.113,
        0.27,
        231.7,
        0.0,
        113330.0,
        0.0, // rotor
        BO105_BLADE.0,
        BO105_BLADE.1,
        -0.14,
        0.0089,
        0.0524, // blade, shaft
        -0.0163,
        0.0,
        -1.48,
        0.0, // hub, teeter
        0.95,
        233.1,
        0.12,
        5.7,
        -6.0,
        -1.72, // tail rotor
        1.2,
        6.0,
        7.0, // fuselage (estimates)
        0.803,
        4.55,
        -4.56,
        0.0, // tailplane
        0.805,
        4.2,
        -5.42,
        -0.8, // fin
    ],
};

/// The Sikorsky UH-60A.
pub const UH60: Helicopter = Helicopter {
    name: "uh60",
    title: "Sikorsky UH-60A (Howlett 1981, NASA CR-166309), articulated rotor",
    rotor: "articulated",
    values: [
        7257.0,
        6317.0,
        52213.0,
        49889.0,
        2551.0,
        9.81,
        1.225, // airframe
        4.0,
        8.178,
        27.0,
        5.73,
        0.527,
        2050.0,
        0.0466,
        0.0,
        0.0, // rotor
        UH60_BLADE.0,
        UH60_BLADE.1,
        -0.31,
        0.0100,
        0.0524, // blade, shaft
        0.1,
        0.0,
        -1.7,
        0.0, // hub (estimate), teeter
        1.676,
        124.6,
        0.1875,
        5.73,
        -9.45,
        -1.95, // tail rotor
        3.25,
        20.0,
        25.0, // fuselage (estimates)
        4.18,
        3.5,
        -8.6,
        0.0, // stabilator (fixed)
        3.0,
        3.0,
        -9.0,
        -1.5, // fin
    ],
};

/// The UH-1H-class teetering rotor.
pub const TEETER: Helicopter = Helicopter {
    name: "teeter",
    title: "UH-1H-class two-bladed teetering rotor (Bell 205 geometry; representative data)",
    rotor: "teetering",
    values: [
        4300.0,
        3660.0,
        18575.0,
        16540.0,
        1000.0,
        9.81,
        1.225, // airframe
        2.0,
        7.315,
        33.93,
        5.73,
        0.533,
        1900.0,
        0.0,
        0.0,
        0.0, // rotor
        UH1_BLADE.0,
        UH1_BLADE.1,
        -0.175,
        0.0100,
        0.0873, // blade, shaft (5°)
        0.0,
        0.0,
        -2.0,
        1.0, // hub, teeter
        1.295,
        173.0,
        0.105,
        5.73,
        -8.8,
        -1.5, // tail rotor
        2.0,
        12.0,
        15.0, // fuselage (estimates)
        1.7,
        3.5,
        -4.6,
        0.0, // synchronised elevator (fixed)
        1.5,
        3.0,
        -8.2,
        -1.0, // fin
    ],
};

/// The data set of that name.
pub fn find(name: &str) -> Option<&'static Helicopter> {
    HELICOPTERS.iter().find(|h| h.name == name)
}

/// The teetering rotor's precone (held coning), rad.
pub const TEETER_PRECONE: f64 = 0.048;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn padfield_spring_data_reproduce_the_tabulated_flap_frequencies() {
        // λ_β² = 1 + K_β/(I_βΩ²) (centre spring), 1.193 for the Lynx and
        // 1.248 for the Bo105 (Padfield's Table 4B.1)
        let lynx = find("lynx").expect("lynx");
        assert!(
            (1.0 + lynx.kbeta() - 1.193).abs() < 5e-4,
            "{}",
            lynx.kbeta()
        );
        let bo = find("bo105").expect("bo105");
        assert_eq!(bo.get("epsilon"), 0.0);
        let p2 = 1.0 + bo.kbeta();
        assert!((p2 - 1.248).abs() < 2e-3, "{p2}");
        // Lock numbers near the tabulated 7.12 (Lynx) and 5.09 (Bo105)
        assert!(
            (lynx.lock_number() - 7.12).abs() < 0.05,
            "{}",
            lynx.lock_number()
        );
        assert!(
            (bo.lock_number() - 5.087).abs() < 0.05,
            "{}",
            bo.lock_number()
        );
    }
}
