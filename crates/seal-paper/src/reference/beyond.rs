//! The reference figures beyond the paper: N-fin labyrinths (docs/theory.md
//! §8), the cavity swirl (§9) and stepped seals (§14).

use super::{PlotError, Series, linspace, table};
use seal_plot::{Chart, line_chart};

/// N-fin labyrinths: the least stable ND (0..20) against the torsion centre
/// for several fin counts (docs/theory.md §8), the Fig. 10 seal extended.
pub(super) fn fin_count_figure(push: &mut impl FnMut(&str, String)) -> Result<(), PlotError> {
    let fins = [2usize, 3, 4, 6, 10];
    let rls = linspace(-6.0, 6.0, 97);
    let worst = fin_count_worst(&fins, &rls);
    let rows: Vec<Vec<f64>> = rls
        .iter()
        .enumerate()
        .map(|(i, &rl)| std::iter::once(rl).chain(worst.iter().map(|w| w[i])).collect())
        .collect();
    push(
        "tables/fin_count_torsion_centre.csv",
        table(&["r_over_l", "w_max_j_n2", "w_max_j_n3", "w_max_j_n4", "w_max_j_n6", "w_max_j_n10"], &rows),
    );
    let lo = rows.iter().flat_map(|r| r[1..].iter().copied()).fold(0.0f64, f64::min);
    let hi = rows.iter().flat_map(|r| r[1..].iter().copied()).fold(0.0f64, f64::max);
    let series: Vec<Series> = fins
        .iter()
        .enumerate()
        .map(|(k, &n)| Series::solid(format!("N = {n} fins"), rows.iter().map(|r| (r[0], r[k + 1])).collect()))
        .collect();
    push(
        "figures/fin_count_torsion_centre.svg",
        line_chart(
            &Chart {
                legend_low: true,
                ..Chart::new(
                    "Least stable ND (0-20): max W per cycle, Fig. 10 seal with N fins (W > 0 unstable)",
                    "torsion centre r/L from the seal midpoint (+ low-pressure side) (-)",
                    "max over ND of W (J per cycle)",
                    (-6.0, 6.0),
                    (lo * 1.05, hi * 1.05),
                )
            },
            &series,
        )?,
    );
    Ok(())
}

/// Beyond the paper (docs/theory.md §14): W of a rotation about (−2L, r_c)
/// against the centre's radius r_c, for the stepped reference seal (tip
/// radii 0.120–0.126 m) and the straight seal at R = 0.12 m, ND 0 and 4.
pub(super) fn stepped_figure(push: &mut impl FnMut(&str, String)) -> Result<(), PlotError> {
    use seal_linear::{Barotropy, Labyrinth, Land, Mode, Motion, MultiGeometry, Options};
    let pitch = 7.9e-3;
    let gas = seal_flow::Gas::new(1.4, 287.05).expect("valid");
    let op = seal_flow::OperatingPoint::new(3e5, 300.0, 1e5).expect("valid");
    let seal = |radii: Vec<f64>| {
        let geo =
            MultiGeometry::stepped(radii, pitch, vec![5e-3; 3], vec![1e-4; 4], Land::Outside, None).expect("valid");
        Labyrinth::new(gas, op, geo).expect("valid")
    };
    let seals = [seal(vec![0.120, 0.122, 0.124, 0.126]), seal(vec![0.12; 4])];
    let rcs = linspace(0.05, 0.20, 151);
    let w = |s: &Labyrinth, rc: f64, nd: i32| {
        let shape = s.geometry().rigid_shape(&Motion::rotation_about(-2.0 * pitch, rc)).expect("valid");
        let mode = Mode::general(2450.0, nd, shape, 1.0, None).expect("valid");
        s.evaluate(&mode, Barotropy::HigherOrder, Options::default()).expect("regular").work_per_cycle
    };
    let cols = [(0, 0), (0, 4), (1, 0), (1, 4)];
    let rows: Vec<Vec<f64>> = rcs
        .iter()
        .map(|&rc| std::iter::once(rc).chain(cols.iter().map(|&(k, nd)| w(&seals[k], rc, nd))).collect())
        .collect();
    push(
        "tables/stepped_centre_radius.csv",
        table(&["r_c_m", "w_j_stepped_nd0", "w_j_stepped_nd4", "w_j_straight_nd0", "w_j_straight_nd4"], &rows),
    );
    let lo = rows.iter().flat_map(|r| r[1..].iter().copied()).fold(0.0f64, f64::min) * 1.05;
    let hi = rows.iter().flat_map(|r| r[1..].iter().copied()).fold(0.0f64, f64::max) * 1.05;
    let names = ["stepped, ND 0", "stepped, ND 4", "straight, ND 0", "straight, ND 4"];
    let series: Vec<Series> = names
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let pts = rows.iter().map(|r| (r[0], r[k + 1])).collect();
            let s = if k < 2 { Series::solid(*name, pts) } else { Series::dashed(*name, pts) };
            s.colored(k % 2 + 1)
        })
        .collect();
    push(
        "figures/stepped_centre_radius.svg",
        line_chart(
            &Chart::new(
                "Rotation about (z_c = -2L, r_c): W per rad^2 (HO, 2450 Hz), stepped 0.120-0.126 m vs straight 0.12 m",
                "radius r_c of the torsion centre (m, absolute)",
                "W (J per cycle per rad^2, > 0 unstable)",
                (0.05, 0.20),
                (lo, hi),
            ),
            &series,
        )?,
    );
    Ok(())
}

/// Beyond the paper (docs/theory.md §9): W against a uniform cavity swirl
/// for the Fig. 10 seal, forward and backward waves, with every critical
/// swirl (where W changes sign) marked by a dashed vertical line.
pub(super) fn swirl_figure(push: &mut impl FnMut(&str, String)) -> Result<(), PlotError> {
    use crate::paper_seal as ps;
    use seal_linear::{Barotropy, Mode, Options};
    let seal = ps::seal();
    let nds = [2, -2, 6, -6];
    let us = linspace(-500.0, 500.0, 801);
    let modes: Vec<Mode> = nds
        .iter()
        .map(|&nd| Mode::new(ps::FREQUENCY, nd, ps::TORSION_CENTRE, ps::AMPLITUDE, None).expect("valid"))
        .collect();
    let w = |u: f64, m: &Mode| {
        seal.clone()
            .with_uniform_swirl(u)
            .expect("finite")
            .evaluate(m, Barotropy::HigherOrder, Options::default())
            .expect("regular")
            .work_per_cycle
    };
    let rows: Vec<Vec<f64>> =
        us.iter().map(|&u| std::iter::once(u).chain(modes.iter().map(|m| w(u, m))).collect()).collect();
    push("tables/swirl_work.csv", table(&["swirl_m_s", "w_j_nd+2", "w_j_nd-2", "w_j_nd+6", "w_j_nd-6"], &rows));
    let crit: Vec<Vec<f64>> = modes
        .iter()
        .map(|m| seal.critical_swirl(m, Barotropy::HigherOrder, Options::default()).expect("regular"))
        .collect();
    let crit_rows: Vec<Vec<f64>> =
        nds.iter().zip(&crit).flat_map(|(&nd, us)| us.iter().map(move |&u| vec![f64::from(nd), u])).collect();
    push("tables/swirl_critical.csv", table(&["nd", "critical_swirl_m_s"], &crit_rows));
    let lo = rows.iter().flat_map(|r| r[1..].iter().copied()).fold(0.0f64, f64::min) * 1.05;
    let hi = rows.iter().flat_map(|r| r[1..].iter().copied()).fold(0.0f64, f64::max) * 1.05;
    let mut series: Vec<Series> = nds
        .iter()
        .enumerate()
        .map(|(k, &nd)| {
            let name = format!("ND {nd:+} ({})", if nd > 0 { "forward" } else { "backward" });
            Series::solid(name, rows.iter().map(|r| (r[0], r[k + 1])).collect()).colored(k + 1)
        })
        .collect();
    for (k, us) in crit.iter().enumerate() {
        for &u in us.iter().filter(|u| u.abs() <= 500.0) {
            series.push(Series::dashed("", vec![(u, lo), (u, hi)]).colored(k + 1));
        }
    }
    push(
        "figures/swirl_work.svg",
        line_chart(
            &Chart {
                legend_low: true,
                ..Chart::new(
                    "Fig. 10 seal with cavity swirl: W per cycle (HO); dashed: critical swirl (W = 0)",
                    "uniform cavity swirl U relative to the vibrating part (m/s, + toward +z)",
                    "W (J per cycle, > 0 unstable)",
                    (-500.0, 500.0),
                    (lo, hi),
                )
            },
            &series,
        )?,
    );
    Ok(())
}

/// For each fin count, the largest work per cycle over ND 0..20 (J, HO) at
/// each torsion centre r/L of the Fig. 10 seal extended to N fins.
fn fin_count_worst(fins: &[usize], rls: &[f64]) -> Vec<Vec<f64>> {
    use crate::paper_seal as ps;
    use seal_linear::{Barotropy, Labyrinth, Mode, MultiGeometry, MultiWorkspace, Options};
    let gas = seal_flow::Gas::new(ps::GAMMA, ps::R_GAS).expect("valid");
    let op = seal_flow::OperatingPoint::new(ps::P0, ps::T0, ps::PE).expect("valid");
    let mut ws = MultiWorkspace::new();
    fins.iter()
        .map(|&n| {
            let geo =
                MultiGeometry::new(ps::RADIUS, ps::PITCH, vec![ps::HEIGHT; n - 1], vec![ps::GAP; n]).expect("valid");
            let seal = Labyrinth::new(gas, op, geo).expect("valid");
            rls.iter()
                .map(|&rl| {
                    (0..=20)
                        .map(|nd| {
                            let mode =
                                Mode::new(ps::FREQUENCY, nd, rl * ps::PITCH, ps::AMPLITUDE, None).expect("valid");
                            seal.evaluate_in(&mut ws, &mode, Barotropy::HigherOrder, Options::default())
                                .expect("regular")
                                .work_per_cycle
                        })
                        .fold(f64::NEG_INFINITY, f64::max)
                })
                .collect()
        })
        .collect()
}
