//! The US Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562) from
//! 0 to 86 km geometric altitude.
//!
//! Below 86 km the Standard is defined in geopotential altitude
//! `H = r0 z / (r0 + z)` (r0 = 6 356 766 m) by seven layers of linear
//! molecular-scale temperature `T_M(H) = T_M,b + L_M,b (H − H_b)` and the
//! hydrostatic equation with `g0 = 9.806 65 m/s²`:
//!
//! - `L_M,b ≠ 0`: `p = p_b [T_M,b / T_M]^(g0 M0 / (R* L_M,b))`
//! - `L_M,b = 0`: `p = p_b exp(−g0 M0 (H − H_b) / (R* T_M,b))`
//!
//! The layer base pressures `p_b` are the Standard's own Table 4 values (a
//! test recomputes them by integrating up from 101 325 Pa). Density and the
//! speed of sound depend on the molecular-scale temperature only:
//! `ρ = p M0 / (R* T_M)`, `a = √(γ R* T_M / M0)`. The kinetic temperature is
//! `T = T_M · (M/M0)`, where the molecular-weight ratio is 1 below 80 km and
//! falls to 0.999 579 at 86 km (the Standard's Table 8, linearly interpolated
//! between its 0.5 km entries).
//!
//! Constants are the Standard's: `R* = 8314.32 J/(kmol K)`,
//! `M0 = 28.9644 kg/kmol`, `γ = 1.4`.

/// Universal gas constant R* of the 1976 Standard, J/(kmol K).
pub const R_STAR: f64 = 8314.32;
/// Sea-level mean molecular weight M0, kg/kmol.
pub const M0: f64 = 28.9644;
/// Specific gas constant of air, R*/M0, J/(kg K).
pub const R_AIR: f64 = R_STAR / M0;
/// Standard gravity g0, m/s² (also the geopotential unit's gravity).
pub const G0: f64 = 9.806_65;
/// Effective Earth radius r0 for the geopotential conversion, m.
pub const R0: f64 = 6_356_766.0;
/// Ratio of specific heats γ.
pub const GAMMA: f64 = 1.4;
/// Highest geometric altitude covered, m (the Standard's 86 km break).
pub const MAX_ALTITUDE_M: f64 = 86_000.0;

/// One layer: base geopotential altitude (m'), base molecular-scale
/// temperature (K), lapse rate (K/m'), base pressure (Pa).
#[derive(Clone, Copy, Debug)]
struct Layer {
    h_base: f64,
    t_base: f64,
    lapse: f64,
    p_base: f64,
}

/// The seven layers below 84.852 km geopotential (Table 4 of the Standard).
const LAYERS: [Layer; 7] = [
    Layer {
        h_base: 0.0,
        t_base: 288.15,
        lapse: -0.0065,
        p_base: 101_325.0,
    },
    Layer {
        h_base: 11_000.0,
        t_base: 216.65,
        lapse: 0.0,
        p_base: 22_632.06,
    },
    Layer {
        h_base: 20_000.0,
        t_base: 216.65,
        lapse: 0.001,
        p_base: 5_474.889,
    },
    Layer {
        h_base: 32_000.0,
        t_base: 228.65,
        lapse: 0.0028,
        p_base: 868.018_7,
    },
    Layer {
        h_base: 47_000.0,
        t_base: 270.65,
        lapse: 0.0,
        p_base: 110.906_3,
    },
    Layer {
        h_base: 51_000.0,
        t_base: 270.65,
        lapse: -0.0028,
        p_base: 66.938_87,
    },
    Layer {
        h_base: 71_000.0,
        t_base: 214.65,
        lapse: -0.002,
        p_base: 3.956_420,
    },
];

/// Molecular-weight ratio M/M0 from 80 to 86 km geometric (Table 8):
/// (geometric altitude m, ratio).
const MOLECULAR_WEIGHT_RATIO: [(f64, f64); 13] = [
    (80_000.0, 1.000_000),
    (80_500.0, 0.999_996),
    (81_000.0, 0.999_989),
    (81_500.0, 0.999_971),
    (82_000.0, 0.999_941),
    (82_500.0, 0.999_909),
    (83_000.0, 0.999_870),
    (83_500.0, 0.999_829),
    (84_000.0, 0.999_786),
    (84_500.0, 0.999_741),
    (85_000.0, 0.999_694),
    (85_500.0, 0.999_641),
    (86_000.0, 0.999_579),
];

/// The atmosphere's state at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Atmosphere {
    /// Geometric altitude, m.
    pub altitude_m: f64,
    /// Geopotential altitude, m'.
    pub geopotential_altitude_m: f64,
    /// Kinetic temperature T, K.
    pub temperature_k: f64,
    /// Molecular-scale temperature T_M, K (equal to T below 80 km).
    pub molecular_temperature_k: f64,
    /// Pressure, Pa.
    pub pressure_pa: f64,
    /// Density, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound_m_s: f64,
    /// Acceleration of gravity at this altitude, g0 (r0/(r0+z))², m/s².
    pub gravity_m_s2: f64,
}

impl Atmosphere {
    /// Dynamic pressure ½ρV² for an airspeed `v` (m/s), Pa.
    pub fn dynamic_pressure(&self, airspeed_m_s: f64) -> f64 {
        0.5 * self.density_kg_m3 * airspeed_m_s * airspeed_m_s
    }

    /// Mach number V/a for an airspeed `v` (m/s).
    pub fn mach(&self, airspeed_m_s: f64) -> f64 {
        airspeed_m_s / self.speed_of_sound_m_s
    }
}

/// Why [`us1976`] could not give an atmosphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AtmosphereError {
    /// The altitude is NaN or infinite.
    NotFinite,
    /// The altitude is outside 0..=86 000 m geometric.
    OutOfRange {
        /// The altitude asked for, m.
        altitude_m: f64,
    },
}

impl_display! {
    AtmosphereError,
    NotFinite => "altitude is not a finite number",
    OutOfRange { altitude_m } => "altitude {altitude_m} m is outside the US 1976 model's 0..=86000 m",
}

/// Geopotential altitude (m') of a geometric altitude `z` (m).
pub fn geopotential(z_m: f64) -> f64 {
    R0 * z_m / (R0 + z_m)
}

/// The US Standard Atmosphere 1976 at geometric altitude `altitude_m`
/// (0 ≤ z ≤ 86 000 m).
pub fn us1976(altitude_m: f64) -> Result<Atmosphere, AtmosphereError> {
    if !altitude_m.is_finite() {
        return Err(AtmosphereError::NotFinite);
    }
    if !(0.0..=MAX_ALTITUDE_M).contains(&altitude_m) {
        return Err(AtmosphereError::OutOfRange { altitude_m });
    }
    let h = geopotential(altitude_m);
    // The highest layer whose base is at or below H (the first layer's base
    // is 0, so one always matches).
    let mut layer = LAYERS[0];
    for candidate in LAYERS.iter() {
        if h >= candidate.h_base {
            layer = *candidate;
        }
    }
    let (t_m, p) = layer_state(&layer, h);
    let ratio = molecular_weight_ratio(altitude_m);
    let gravity_ratio = R0 / (R0 + altitude_m);
    Ok(Atmosphere {
        altitude_m,
        geopotential_altitude_m: h,
        temperature_k: t_m * ratio,
        molecular_temperature_k: t_m,
        pressure_pa: p,
        density_kg_m3: p * M0 / (R_STAR * t_m),
        speed_of_sound_m_s: libm::sqrt(GAMMA * R_STAR * t_m / M0),
        gravity_m_s2: G0 * gravity_ratio * gravity_ratio,
    })
}

/// Molecular-scale temperature and pressure at geopotential `h` in `layer`.
fn layer_state(layer: &Layer, h: f64) -> (f64, f64) {
    let dh = h - layer.h_base;
    let t_m = layer.t_base + layer.lapse * dh;
    let p = if layer.lapse == 0.0 {
        layer.p_base * libm::exp(-G0 * M0 * dh / (R_STAR * layer.t_base))
    } else {
        layer.p_base * libm::pow(layer.t_base / t_m, G0 * M0 / (R_STAR * layer.lapse))
    };
    (t_m, p)
}

/// M/M0 at geometric altitude `z` (1 below 80 km).
fn molecular_weight_ratio(z: f64) -> f64 {
    for pair in MOLECULAR_WEIGHT_RATIO.windows(2) {
        if let [(z0, m0), (z1, m1)] = pair {
            if z >= *z0 && z <= *z1 {
                return m0 + (m1 - m0) * (z - z0) / (z1 - z0);
            }
        }
    }
    1.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Published table values: (z m, T K, p Pa, ρ kg/m³, a m/s); the
    /// tolerance is half a unit in the table's last printed digit (5
    /// significant figures), as a relative error.
    const TABLE: [(f64, f64, f64, f64, f64); 12] = [
        (0.0, 288.15, 101_325.0, 1.2250, 340.29),
        (5_000.0, 255.68, 54_048.0, 0.736_43, 320.55),
        (10_000.0, 223.25, 26_500.0, 0.413_51, 299.53),
        (11_000.0, 216.77, 22_700.0, 0.364_80, 295.15),
        (20_000.0, 216.65, 5_529.3, 0.088_910, 295.07),
        (30_000.0, 226.51, 1_197.0, 0.018_410, 301.71),
        (40_000.0, 250.35, 287.14, 0.003_995_7, 317.19),
        (50_000.0, 270.65, 79.779, 0.001_026_9, 329.80),
        (60_000.0, 247.02, 21.958, 3.096_8e-4, 315.07),
        (70_000.0, 219.59, 5.220_9, 8.282_9e-5, 297.06),
        (80_000.0, 198.64, 1.052_5, 1.845_8e-5, 282.54),
        (86_000.0, 186.87, 0.373_38, 6.958_0e-6, 274.10),
    ];

    #[test]
    fn matches_the_published_table() {
        for (z, t, p, rho, a) in TABLE {
            let atm = us1976(z).unwrap();
            // 5 significant figures: relative half-unit ≤ 5e-5 (1e-4 for
            // leading digit 1, e.g. 1.0270e-3).
            let tol = 1.0e-4;
            assert_relative_eq!(atm.temperature_k, t, max_relative = tol);
            assert_relative_eq!(atm.pressure_pa, p, max_relative = tol);
            assert_relative_eq!(atm.density_kg_m3, rho, max_relative = tol);
            assert_relative_eq!(atm.speed_of_sound_m_s, a, max_relative = tol);
        }
    }

    #[test]
    fn brief_values_to_table_precision() {
        let a0 = us1976(0.0).unwrap();
        assert_eq!(a0.temperature_k, 288.15);
        assert_eq!(a0.pressure_pa, 101_325.0);
        assert!((a0.density_kg_m3 - 1.225).abs() < 5e-5);
        // 11 km geopotential is the tropopause: 216.65 K, 22632 Pa.
        let z11 = R0 * 11_000.0 / (R0 - 11_000.0);
        let a11 = us1976(z11).unwrap();
        assert!((a11.temperature_k - 216.65).abs() < 1e-9);
        assert!((a11.pressure_pa - 22_632.0).abs() < 0.5);
        // The brief's 20 km values are those of 20 km *geopotential* (the
        // layer base, 20 063 m geometric); at 20 km geometric the table
        // reads 5529.3 Pa, 0.088910 kg/m³ (checked in the table test).
        let z20 = R0 * 20_000.0 / (R0 - 20_000.0);
        let a20 = us1976(z20).unwrap();
        assert!((a20.temperature_k - 216.65).abs() < 5e-3);
        assert!((a20.pressure_pa - 5_474.9).abs() < 0.05);
        assert!((a20.density_kg_m3 - 0.088_035).abs() < 5e-7);
        let a30 = us1976(30_000.0).unwrap();
        assert!((a30.temperature_k - 226.51).abs() < 5e-3);
        assert!((a30.pressure_pa - 1_197.0).abs() < 0.05);
        assert!((a30.density_kg_m3 - 0.018_410).abs() < 5e-7);
        assert!((a30.speed_of_sound_m_s - 301.71).abs() < 5e-3);
        let a50 = us1976(50_000.0).unwrap();
        assert!((a50.temperature_k - 270.65).abs() < 5e-3);
        assert!((a50.pressure_pa - 79.779).abs() < 5e-4);
    }

    #[test]
    fn base_pressures_follow_from_hydrostatics() {
        // Recompute every base pressure from 101325 Pa with the layer
        // formulas; the Standard prints 7 significant figures.
        let mut p = 101_325.0;
        for (lower, upper) in LAYERS.iter().zip(LAYERS.iter().skip(1)) {
            let (_, p_top) = layer_state(
                &Layer {
                    p_base: p,
                    ..*lower
                },
                upper.h_base,
            );
            assert_relative_eq!(p_top, upper.p_base, max_relative = 1e-6);
            p = p_top;
        }
    }

    #[test]
    fn continuous_at_layer_boundaries() {
        for layer in LAYERS.iter().skip(1) {
            let z = R0 * layer.h_base / (R0 - layer.h_base);
            let below = us1976(z - 1e-6).unwrap();
            let above = us1976(z + 1e-6).unwrap();
            // The base pressures are printed to 7 significant figures.
            assert_relative_eq!(below.pressure_pa, above.pressure_pa, max_relative = 1e-6);
            assert_relative_eq!(
                below.temperature_k,
                above.temperature_k,
                max_relative = 1e-9
            );
        }
    }

    #[test]
    fn ideal_gas_and_sound_speed_consistent() {
        let mut z = 0.0;
        while z <= 80_000.0 {
            let atm = us1976(z).unwrap();
            assert_relative_eq!(
                atm.pressure_pa,
                atm.density_kg_m3 * R_AIR * atm.temperature_k,
                max_relative = 1e-12
            );
            assert_relative_eq!(
                atm.speed_of_sound_m_s,
                libm::sqrt(GAMMA * R_AIR * atm.temperature_k),
                max_relative = 1e-12
            );
            z += 2_500.0;
        }
    }

    #[test]
    fn rejects_out_of_range_and_nan() {
        assert_eq!(us1976(f64::NAN), Err(AtmosphereError::NotFinite));
        assert_eq!(us1976(f64::INFINITY), Err(AtmosphereError::NotFinite));
        assert_eq!(
            us1976(-1.0),
            Err(AtmosphereError::OutOfRange { altitude_m: -1.0 })
        );
        assert_eq!(
            us1976(86_000.5),
            Err(AtmosphereError::OutOfRange {
                altitude_m: 86_000.5
            })
        );
        assert!(us1976(86_000.0).is_ok());
    }

    #[test]
    fn derived_quantities() {
        let atm = us1976(30_000.0).unwrap();
        let v = 6.0 * atm.speed_of_sound_m_s;
        assert_relative_eq!(atm.mach(v), 6.0, max_relative = 1e-15);
        // Mach 6 at 30 km: q = ½ρV² ≈ 30.17 kPa.
        assert!((atm.dynamic_pressure(v) - 30_166.0).abs() < 5.0);
        assert!((atm.gravity_m_s2 - 9.7143).abs() < 1e-3);
    }
}
