//! Every figure in `figures/` reads cleanly: text of 12 px or more, none
//! of it outside the canvas, no two labels over each other
//! (`seal_plot::layout`, which estimates each text's box from its font
//! size, anchor and rotation).

use std::path::Path;

#[test]
fn every_reference_figure_passes_the_layout_check() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../figures");
    let mut checked = 0;
    let mut problems = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "svg") {
            let svg = std::fs::read_to_string(&path).unwrap();
            for p in seal_plot::layout::layout_problems(&svg) {
                problems.push(format!("{}: {p}", path.file_name().unwrap().to_string_lossy()));
            }
            checked += 1;
        }
    }
    assert!(checked >= 13, "{checked} figures");
    assert!(problems.is_empty(), "{} problems:\n{}", problems.len(), problems.join("\n"));
}
