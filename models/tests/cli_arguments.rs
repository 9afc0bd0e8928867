//! The CLI's numeric arguments are validated: a non-finite or out-of-range
//! value is refused with a message naming the argument and a non-zero exit,
//! before anything is computed (`rotor-modes --gamma 1e308` printed
//! infinities and NaN with exit 0).

use std::process::Command;

fn rotor_modes(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .arg("rotor-modes")
        .args(args)
        .output()
        .expect("runs")
}

#[test]
fn out_of_range_and_non_finite_numbers_are_refused() {
    let cases: [&[&str]; 8] = [
        &["--gamma", "1e308"],
        &["--gamma", "nan"],
        &["--gamma=-1"],
        &["--p2", "inf"],
        &["--epsilon", "1"],
        &["--k1", "1e200"],
        &["--mbeta", "0"],
        &["--mu", "0,0.1,nan"],
    ];
    for bad in cases {
        let out = rotor_modes(bad);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success(),
            "{bad:?} accepted:\n{}",
            String::from_utf8_lossy(&out.stdout)
        );
        assert!(
            stderr.contains(bad[0].split('=').next().unwrap()) && stderr.contains("range"),
            "{bad:?}: {stderr}"
        );
        assert!(out.stdout.is_empty(), "{bad:?} printed results");
    }
    // in range: the default rotor's table
    let out = rotor_modes(&["--gamma", "6.5", "--mu", "0,0.2"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !stdout.contains("NaN") && !stdout.contains("inf"),
        "{stdout}"
    );
}
