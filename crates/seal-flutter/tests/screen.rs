//! `seal-flutter screen`: many seals in parallel, one row per seal.

mod common;

use common::*;

#[test]
fn screening_an_engine_gives_one_row_per_seal_with_its_least_stable_mode() {
    let v = json(&["screen", "examples/engine", "--json"]);
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for r in rows {
        for key in ["case", "nd", "frequency", "work_per_cycle", "damping_ratio", "verdict", "error"] {
            assert!(r.get(key).is_some(), "{key} in {r}");
        }
        assert!(r["error"].is_null());
        // The row is the case's least stable mode: the largest W of `run`.
        let case = r["case"].as_str().unwrap();
        let run = json(&["run", case, "--json"]);
        let worst = worst_work(&run);
        assert_eq!(r["work_per_cycle"].as_f64().unwrap(), worst, "{case}");
        assert_eq!(r["margin"].as_f64().unwrap(), -worst);
        // The same mode's ND, frequency and damping ratio, and the count of unstable modes.
        let modes = run["modes"].as_array().unwrap();
        let m = modes.iter().find(|m| m["work_per_cycle"].as_f64().unwrap() == worst).unwrap();
        for (row_key, mode_key) in
            [("nd", "nd"), ("frequency", "frequency"), ("damping_ratio", "damping_ratio"), ("verdict", "verdict")]
        {
            assert_eq!(r[row_key], m[mode_key], "{case}: {row_key}");
        }
        let unstable = modes.iter().filter(|m| m["verdict"] == "unstable").count();
        assert_eq!(r["unstable_modes"].as_u64().unwrap() as usize, unstable, "{case}");
    }
    // Two of the four engine seals are stable net of the structure's
    // damping (the HPT cover plate and the stepped HPC drum), two not.
    let verdict =
        |name: &str| rows.iter().find(|r| r["case"].as_str().unwrap().ends_with(name)).unwrap()["verdict"].clone();
    assert_eq!(verdict("hpt-cover-plate.toml"), "stable");
    assert_eq!(verdict("hpc-stepped-drum.toml"), "stable");
    assert_eq!(verdict("lpt-interstage.toml"), "unstable");
    assert_eq!(verdict("fan-shaft.toml"), "unstable");
    // A design-review pipeline: exit 1 when any seal is unstable.
    assert_eq!(run(&["screen", "examples/engine"]).status.code(), Some(0));
    assert_eq!(run(&["screen", "examples/engine", "--fail-on-unstable"]).status.code(), Some(1));
    assert_eq!(run(&["screen", "examples/engine/hpt-cover-plate.toml", "--fail-on-unstable"]).status.code(), Some(0));
    let csv = String::from_utf8(run(&["screen", "examples/engine", "--csv"]).stdout).unwrap();
    assert!(csv.starts_with("case,nd,frequency_hz,work_per_cycle_j,damping_ratio,verdict,margin_j"));
    assert_eq!(csv.lines().count(), 5);
}

#[test]
fn a_broken_case_is_reported_in_its_row_and_does_not_stop_the_others() {
    let dir = tmp("engine");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy("../../examples/four-fin.toml", dir.join("a-good.toml")).unwrap();
    std::fs::write(dir.join("b-bad.toml"), "[operating]\np0 = 1e5\n").unwrap();
    let o = run(&["screen", &dir.display().to_string(), "--json"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("1 of 2 cases failed"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v[0]["error"].is_null() && v[0]["verdict"].is_string());
    assert!(v[1]["error"].as_str().unwrap().contains("b-bad.toml"), "{v}");
    // An empty folder is an error, not an empty success.
    let empty = tmp("empty");
    std::fs::create_dir_all(&empty).unwrap();
    rejected(&["screen", &empty.display().to_string()], &["no case files"]);
    rejected(&["screen", "no/such/path"], &["neither a case file nor a folder"]);
}

#[test]
fn screen_walks_subfolders_any_case_dedups_and_names_dangling_links_and_skipped_sections() {
    let dir = tmp("walk");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("hpt")).unwrap();
    let fig10 = std::fs::read_to_string("../../examples/paper-fig10.toml").unwrap();
    let sweep = std::fs::read_to_string("../../examples/sweep.toml").unwrap();
    std::fs::write(dir.join("a.toml"), &fig10).unwrap();
    std::fs::write(dir.join("hpt").join("UPPER.TOML"), &fig10).unwrap();
    std::fs::write(dir.join("sweep.toml"), &sweep).unwrap();
    std::os::unix::fs::symlink(dir.join("gone.toml"), dir.join("dangling.toml")).unwrap();
    let a = dir.join("a.toml").display().to_string();
    // The dangling link fails its row: exit 2 after every row, as any failed case.
    let o = run(&["screen", &dir.display().to_string(), &a, "--json"]);
    assert_eq!(o.status.code(), Some(2));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rows = v.as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["case"].as_str().unwrap()).collect();
    assert_eq!(names.len(), 4, "a.toml once, the subfolder's UPPER.TOML, sweep.toml, the link: {names:?}");
    assert!(names[0].ends_with("a.toml") && names[1].ends_with("dangling.toml"));
    assert!(names[2].ends_with("hpt/UPPER.TOML") && names[3].ends_with("sweep.toml"), "{names:?}");
    assert!(rows[1]["error"].as_str().unwrap().contains("dangling"), "{}", rows[1]);
    assert!(rows[3]["note"].as_str().unwrap().contains("[sweep] not evaluated"), "{}", rows[3]);
    assert!(rows[0]["note"].is_null());
    assert_eq!(rows[2]["work_per_cycle"], rows[0]["work_per_cycle"]);
}
