//! Loader for the NASA NESC 6-DOF atmospheric check-case data.
//!
//! # Source
//!
//! NASA Engineering and Safety Center, "Check-Cases for Verification of
//! 6-Degree-of-Freedom Flight Vehicle Simulations", NASA TM-2015-218675
//! (NESC-RP-12-00770), as republished in nasa/simupy-flight `NESC_data/`
//! (NASA Open Source Agreement 1.3). The files are committed in
//! `tests/data/nesc/` (its `README.md` gives their provenance and licence):
//!
//! - `Atmos_02_sim_0N.csv`: case 2, the tumbling brick without damping, as
//!   computed by participating simulation tool `N`; `Atmos_03_sim_0N.csv`:
//!   case 3, with aerodynamic damping. One header line of column names, then
//!   one row of numbers every 0.1 s from 0 to 30 s. US customary units; the
//!   unit is part of each column name (e.g. `bodyAngularRateWrtEi_deg_s_Roll`
//!   is the body roll rate relative to the Earth-centred inertial frame, in
//!   deg/s). The two tools do not write the same set of columns.
//! - `brick_inertia.dml`: the brick's mass and inertia in DAVE-ML (AIAA
//!   S-119), one `variableDef` per quantity with its value in the
//!   `initialValue` attribute (`XMASS` slug; `XIXX`, `XIYY`, `XIZZ`, `XIZX`,
//!   `XIXY`, `XIYZ` slug·ft²).
//!
//! Case 2 has no aerodynamic forces or moments and the CG at the reference
//! point, so its body rates relative to the inertial frame follow torque-free
//! rigid-body dynamics alone (Euler's equations), which the tests check
//! against [`crate::reference::rigid_body::torque_free_omega_dot`].

use crate::reference::rigid_body::RigidBody;
use std::path::{Path, PathBuf};

/// Why a check-case file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum NescError {
    /// The text has no header line.
    #[error("empty file: no header line")]
    Empty,
    /// A field of a data row is not a number (lines numbered from 1).
    #[error("line {line}: field {field:?} is not a number: {source}")]
    NotANumber {
        /// the line
        line: usize,
        /// the field as written
        field: String,
        /// why it does not parse
        source: std::num::ParseFloatError,
    },
    /// A data row has another number of fields than the header.
    #[error("line {line}: {fields} fields, header has {header}")]
    FieldCount {
        /// the line
        line: usize,
        /// fields in the row
        fields: usize,
        /// fields in the header
        header: usize,
    },
    /// A file could not be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// the file
        path: PathBuf,
        /// why
        source: std::io::Error,
    },
    /// A file's contents are malformed.
    #[error("{}: {source}", path.display())]
    InFile {
        /// the file
        path: PathBuf,
        /// what is wrong
        source: Box<NescError>,
    },
    /// A DAVE-ML file has no numeric `initialValue` for a `varID`.
    #[error("{}: no numeric initialValue for varID {var_id}", path.display())]
    NoValue {
        /// the file
        path: PathBuf,
        /// the variable
        var_id: String,
    },
}

fn read_text(path: &Path) -> Result<String, NescError> {
    std::fs::read_to_string(path).map_err(|source| NescError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// A numeric CSV table: column names from the header line and one `Vec` of
/// values per data row (every row has `columns.len()` values).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names, in file order.
    pub columns: Vec<String>,
    /// Data rows, in file order.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// The values of the column called `name` (exact match), one per row, or
    /// `None` if there is no such column.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// Parses CSV text with a header line of column names followed by rows of
/// numbers (as in the NESC check-case files). Blank lines are ignored; a row
/// with the wrong number of fields or a field that is not a number is an
/// error naming the line.
pub fn parse(text: &str) -> Result<Table, NescError> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or(NescError::Empty)?;
    let columns: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    let mut rows = Vec::new();
    for (n, line) in lines {
        let row = line
            .split(',')
            .map(|f| {
                f.trim()
                    .parse::<f64>()
                    .map_err(|source| NescError::NotANumber {
                        line: n + 1,
                        field: f.to_string(),
                        source,
                    })
            })
            .collect::<Result<Vec<f64>, NescError>>()?;
        if row.len() != columns.len() {
            return Err(NescError::FieldCount {
                line: n + 1,
                fields: row.len(),
                header: columns.len(),
            });
        }
        rows.push(row);
    }
    Ok(Table { columns, rows })
}

/// Loads a check-case CSV file (see [`parse`]); errors name the file.
pub fn load(path: &Path) -> Result<Table, NescError> {
    parse(&read_text(path)?).map_err(|e| NescError::InFile {
        path: path.to_path_buf(),
        source: Box::new(e),
    })
}

/// The directory holding the NESC check-case files, `tests/data/nesc/` of
/// this repository.
pub fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join("nesc")
}

/// The number in the `initialValue` attribute of the DAVE-ML `variableDef`
/// whose `varID` is `var_id`, found by plain string search (no XML parser):
/// the first element containing `varID="<var_id>"`, up to its closing `>`.
pub fn dml_initial_value(dml: &str, var_id: &str) -> Option<f64> {
    let key = format!("varID=\"{var_id}\"");
    let at = dml.find(&key)?;
    let start = dml[..at].rfind('<')?;
    let end = at + dml[at..].find('>')?;
    let element = &dml[start..end];
    let attr = "initialValue=\"";
    let v0 = element.find(attr)? + attr.len();
    let v1 = v0 + element[v0..].find('"')?;
    element[v0..v1].trim().parse().ok()
}

/// The brick's mass properties from `brick_inertia.dml` in [`data_dir`]:
/// mass `XMASS`, moments `XIXX`, `XIYY`, `XIZZ` and products `XIXY`, `XIYZ`,
/// `XIZX` (slug, slug·ft²).
///
/// The products are taken as the positive integrals `∫x y dm` etc. of the
/// [`RigidBody`] convention (AIAA S-119 lists them that way); for the brick
/// they are all zero, so the sign convention has no effect here.
pub fn brick_inertia() -> Result<RigidBody, NescError> {
    let path = data_dir().join("brick_inertia.dml");
    let dml = read_text(&path)?;
    let get = |id: &str| {
        dml_initial_value(&dml, id).ok_or_else(|| NescError::NoValue {
            path: path.clone(),
            var_id: id.to_string(),
        })
    };
    Ok(RigidBody {
        m: get("XMASS")?,
        ixx: get("XIXX")?,
        iyy: get("XIYY")?,
        izz: get("XIZZ")?,
        ixy: get("XIXY")?,
        iyz: get("XIYZ")?,
        ixz: get("XIZX")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::rigid_body::torque_free_omega_dot;
    use crate::reference::rk4_step;
    use kanegen_compare::nan_max;

    const RATES: [&str; 3] = [
        "bodyAngularRateWrtEi_deg_s_Roll",
        "bodyAngularRateWrtEi_deg_s_Pitch",
        "bodyAngularRateWrtEi_deg_s_Yaw",
    ];

    fn case(name: &str) -> Table {
        load(&data_dir().join(name)).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn parse_rejects_malformed_rows() {
        let message = |text: &str| parse(text).unwrap_err().to_string();
        assert!(message("a,b\n1,2\n3\n").contains("line 3"));
        assert!(message("a,b\n1,x\n").contains("line 2"));
        assert!(parse("").is_err());
        let t = parse("a, b\n1,-0.0\n\n2.5E1,3e-2\n").unwrap();
        assert_eq!(t.columns, ["a", "b"]);
        assert_eq!(t.column("a"), Some(vec![1.0, 25.0]));
        assert_eq!(t.column("b"), Some(vec![-0.0, 0.03]));
        assert_eq!(t.column("c"), None);
    }

    #[test]
    fn dml_search_finds_the_right_element() {
        let dml =
            r#"<a varID="X" initialValue="1.5"/><b varID="XX" units="u" initialValue="-2e-3">"#;
        assert_eq!(dml_initial_value(dml, "X"), Some(1.5));
        assert_eq!(dml_initial_value(dml, "XX"), Some(-2e-3));
        assert_eq!(dml_initial_value(dml, "Y"), None);
    }

    #[test]
    fn brick_inertia_matches_readme() {
        let b = brick_inertia().unwrap();
        assert_eq!(b.m, 0.155404754);
        assert_eq!(
            (b.ixx, b.iyy, b.izz),
            (0.00189422, 0.006211019, 0.007194665)
        );
        assert_eq!((b.ixy, b.iyz, b.ixz), (0.0, 0.0, 0.0));
    }

    #[test]
    fn check_case_files_have_the_expected_shape() {
        for name in [
            "Atmos_02_sim_01.csv",
            "Atmos_02_sim_02.csv",
            "Atmos_03_sim_01.csv",
            "Atmos_03_sim_02.csv",
        ] {
            let t = case(name);
            assert_eq!(t.rows.len(), 301, "{name}");
            let time = t.column("time").unwrap();
            for (i, &ti) in time.iter().enumerate() {
                assert!(
                    (ti - 0.1 * i as f64).abs() < 1e-9,
                    "{name}: time[{i}] = {ti}"
                );
            }
            for (col, expect) in RATES.iter().zip([10.0, 20.0, 30.0]) {
                let c = t
                    .column(col)
                    .unwrap_or_else(|| panic!("{name}: no column {col}"));
                assert!((c[0] - expect).abs() < 1e-6, "{name}: {col}[0] = {}", c[0]);
            }
        }
    }

    /// Integrates Euler's torque-free equations with the DAVE-ML brick
    /// inertia from the case-2 initial rates (10, 20, 30) deg/s with RK4 at
    /// 1 ms and returns the rates (deg/s) at every 0.1 s from 0 to 30 s.
    fn torque_free_rates() -> Vec<[f64; 3]> {
        let b = brick_inertia().unwrap();
        let mut w = [10.0f64, 20.0, 30.0].map(f64::to_radians);
        let mut out = vec![w.map(f64::to_degrees)];
        for _ in 0..300 {
            for _ in 0..100 {
                w = rk4_step(|x| torque_free_omega_dot(&b, *x), &w, 1e-3);
            }
            out.push(w.map(f64::to_degrees));
        }
        out
    }

    /// Largest |difference| (deg/s) between our rates and a file's rates,
    /// over all 301 samples and the three axes.
    fn max_rate_error(ours: &[[f64; 3]], t: &Table) -> f64 {
        let cols: Vec<Vec<f64>> = RATES.iter().map(|c| t.column(c).unwrap()).collect();
        let mut worst: f64 = 0.0;
        for (i, w) in ours.iter().enumerate() {
            for k in 0..3 {
                worst = nan_max(worst, (w[k] - cols[k][i]).abs());
            }
        }
        worst
    }

    /// The body rates of case 2 are pure torque-free motion, compared with
    /// an independent RK4 integration at every 0.1 s sample for 30 s.
    ///
    /// Tool 1 (`sim_01`) agrees with exact torque-free motion to the
    /// precision of its printed values (observed 3.6e-10 deg/s), so it is
    /// held to 1e-8 deg/s. Tool 2 (`sim_02`) is a less accurate solution:
    /// propagating each of its samples exactly over 0.1 s misses the next
    /// sample by 4.7e-6 deg/s on average (1.4e-4 deg/s on the first
    /// interval), its kinetic energy and |H| wander by up to 7.1e-6 and
    /// 3.3e-6 (relative; sim_01: 4.8e-12 and 2.4e-12), and it differs from
    /// sim_01 by up to 1.24e-3 deg/s at 30 s. It is therefore checked
    /// against that measured inter-tool spread: our solution must be no
    /// further from sim_02 than sim_01 is (plus 1e-6 deg/s). A real error in
    /// the equations (e.g. the sign of the gyroscopic term) still fails both
    /// checks by orders of magnitude.
    #[test]
    fn case_2_body_rates_are_torque_free_motion() {
        let ours = torque_free_rates();
        let t1 = case("Atmos_02_sim_01.csv");
        let t2 = case("Atmos_02_sim_02.csv");
        let e1 = max_rate_error(&ours, &t1);
        let e2 = max_rate_error(&ours, &t2);
        let mut spread: f64 = 0.0;
        for c in RATES {
            let (a, b) = (t1.column(c).unwrap(), t2.column(c).unwrap());
            spread = nan_max(
                spread,
                a.iter()
                    .zip(&b)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, nan_max),
            );
        }
        println!(
            "case 2: max |ours - sim_01| = {e1:e} deg/s, max |ours - sim_02| = {e2:e} deg/s, \
             max |sim_01 - sim_02| = {spread:e} deg/s"
        );
        assert!(e1 < 1e-8, "sim_01: {e1:e} deg/s");
        assert!(
            spread < 2e-3,
            "the two reference tools disagree by {spread:e} deg/s"
        );
        assert!(
            e2 <= spread + 1e-6,
            "sim_02: {e2:e} deg/s, inter-tool spread {spread:e} deg/s"
        );
        // The rates really do change (the brick tumbles), so agreement is
        // not trivial.
        let swing = ours.iter().map(|w| (w[0] - 10.0).abs()).fold(0.0, nan_max);
        assert!(swing > 5.0, "roll rate swing {swing} deg/s");
    }
}
