//! `run --json` and `run --csv` alone are written in blocks of modes
//! (`run::stream`); with a chart or the report they are formed whole. Both
//! give the same bytes.

mod common;

use common::*;

/// `run CASE FLAG` streamed, and formed whole (a `--svg` chart asks for
/// every row at once).
fn both(case: &str, flag: &str, tag: &str) -> (Vec<u8>, Vec<u8>) {
    let streamed = run(&["run", case, flag]);
    assert!(streamed.status.success(), "{}", String::from_utf8_lossy(&streamed.stderr));
    let svg = tmp(&format!("stream-{tag}.svg"));
    let whole = run(&["run", case, flag, "--svg", svg.to_str().unwrap()]);
    assert!(whole.status.success(), "{}", String::from_utf8_lossy(&whole.stderr));
    (streamed.stdout, whole.stdout)
}

#[test]
fn streamed_json_and_csv_equal_the_whole_documents() {
    // Eleven fins over 2500 NDs: three blocks, the last one short.
    let nds: Vec<String> = (0..2500).map(|n| (n - 1200).to_string()).collect();
    let big = format!(
        "[operating]\np0 = 6.0e5\nt0 = 300.0\npe = 1.0e5\n[geometry]\nradius = 0.12\npitch = 7.9e-3\nheight = 5.0e-3\ngaps = [{}]\n[mode]\nfrequency = 2450.0\ntorsion_centre = 3.95e-3\namplitude = 1.0e-4\nmodal_inertia = 0.05\nnodal_diameters = [{}]\n",
        ["1.0e-4"; 11].join(", "),
        nds.join(", ")
    );
    let big = case_with("stream-big.toml", &big);
    let cases = [
        big.as_str(),
        "examples/stepped.toml",
        "examples/sweep.toml",
        "examples/from-drawing.toml",
        "examples/paper-fig10.toml",
    ];
    for (i, case) in cases.iter().enumerate() {
        for flag in ["--json", "--csv"] {
            if flag == "--csv" && case.ends_with("sweep.toml") {
                continue; // CSV refuses a [sweep]
            }
            let (streamed, whole) = both(case, flag, &format!("{i}{flag}"));
            assert!(streamed == whole, "{case} {flag}: the streamed output differs from the whole document");
        }
    }
    // The big case's JSON holds every mode, in order.
    let doc: serde_json::Value = serde_json::from_slice(&run(&["run", &big, "--json"]).stdout).unwrap();
    let modes = doc["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2500);
    assert_eq!((modes[0]["nd"].as_i64(), modes[2499]["nd"].as_i64()), (Some(-1200), Some(1299)));
}
