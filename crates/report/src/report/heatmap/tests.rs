//! Tests of the heat map: what a reader sees in the SVG.
use super::*;

/// The text elements of an SVG: (x, y, font size, text).
fn texts(svg: &str) -> Vec<(f64, f64, f64, String)> {
    let attr = |tag: &str, name: &str| -> f64 {
        let key = format!(" {name}=\"");
        tag.find(&key)
            .and_then(|i| {
                let rest = &tag[i + key.len()..];
                rest[..rest.find('"')?].parse().ok()
            })
            .unwrap_or(f64::NAN)
    };
    svg.split("<text")
        .skip(1)
        .map(|part| {
            let (tag, rest) = part.split_once('>').unwrap();
            let body = rest.split("</text>").next().unwrap().trim().to_string();
            (attr(tag, "x"), attr(tag, "y"), attr(tag, "font-size"), body)
        })
        .collect()
}

fn grid(nr: usize, nc: usize) -> (Vec<String>, Vec<String>, Vec<Vec<f64>>) {
    let rows = (0..nr).map(|i| format!("{}", 220 + 2 * i)).collect();
    let cols = (0..nc)
        .map(|j| format!("{:.1}", 1.0 + 0.2 * j as f64))
        .collect();
    let values = (0..nr)
        .map(|i| {
            (0..nc)
                .map(|j| 0.3 + 0.01 * i as f64 + 0.001 * j as f64)
                .collect()
        })
        .collect();
    (rows, cols, values)
}

fn draw_grid(nr: usize, nc: usize) -> String {
    let (rows, cols, values) = grid(nr, nc);
    draw(&HeatMap {
        title: "A saving",
        row_axis: "dash speed [kt]",
        column_axis: "loiter duration [h]",
        rows: &rows,
        columns: &cols,
        values: &values,
        digits: 3,
        quantity: "saving [%]",
        rows_rise: true,
        empty: "no verdict",
    })
    .unwrap()
}

#[test]
fn a_large_map_thins_its_ticks_and_prints_no_cells() {
    let svg = draw_grid(40, 25);
    let t = texts(&svg);
    assert!(t.iter().any(|x| x.3 == "saving [%]"), "colour-bar label");
    assert!(t.iter().any(|x| x.3 == "dash speed [kt]"));
    // No cell value (they read 0.xxx) among the texts left of the colour bar.
    let cells: Vec<_> = t
        .iter()
        .filter(|x| x.3.starts_with("0.") && x.0 < 780.0)
        .collect();
    assert!(cells.is_empty(), "cell text drawn: {cells:?}");
    // Tick labels along x (the column names) sit on one line and do not overlap:
    // each is at most 0.6 em per character wide.
    let (_, cols, _) = grid(40, 25);
    let mut xs: Vec<&(f64, f64, f64, String)> = t.iter().filter(|x| cols.contains(&x.3)).collect();
    xs.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert!(
        xs.len() >= 5 && xs.len() <= MAX_TICKS + 1,
        "{} x ticks",
        xs.len()
    );
    for w in xs.windows(2) {
        let width = 0.6 * w[0].2 * w[0].3.len() as f64;
        assert!(w[1].0 - w[0].0 > width, "{:?} overlaps {:?}", w[0], w[1]);
    }
    // And along y, no two row labels closer than a line.
    let (rows, _, _) = grid(40, 25);
    let mut ys: Vec<f64> = t
        .iter()
        .filter(|x| rows.contains(&x.3))
        .map(|x| x.1)
        .collect();
    ys.sort_by(f64::total_cmp);
    assert!(ys.len() <= MAX_TICKS + 1);
    for w in ys.windows(2) {
        assert!(w[1] - w[0] > 12.0, "{ys:?}");
    }
}

#[test]
fn a_small_map_prints_its_values_and_its_scale() {
    let svg = draw_grid(4, 4);
    let t = texts(&svg);
    for i in 0..4 {
        for j in 0..4 {
            let v = format!("{:.3}", 0.3 + 0.01 * i as f64 + 0.001 * j as f64);
            assert!(t.iter().any(|x| x.3 == v), "{v} missing");
        }
    }
    // The bar's ends are the extreme values.
    assert!(t.iter().any(|x| x.3 == "0.333") && t.iter().any(|x| x.3 == "0.3"));
}

#[test]
fn long_titles_shrink() {
    let (rows, cols, values) = grid(3, 3);
    let title = "A".repeat(150);
    let svg = draw(&HeatMap {
        title: &title,
        row_axis: "r",
        column_axis: "c",
        rows: &rows,
        columns: &cols,
        values: &values,
        digits: 4,
        quantity: "efficiency",
        rows_rise: false,
        empty: "cannot fly",
    })
    .unwrap();
    let t = texts(&svg);
    assert!(t.iter().any(|x| x.3 == "efficiency"));
    // Cut to fit at the smallest size: about 141 characters at 11 px in 860 px.
    let caption = t.iter().find(|x| x.3.starts_with("AAAA")).unwrap();
    assert!(
        caption.3.ends_with('…') && caption.3.chars().count() < 150,
        "{caption:?}"
    );
}

/// Issue 22, item 13: one scale with labelled ticks (43.74 against 43.84 reads as a
/// difference of 0.1, not as full contrast of two rows), an outlier marked and not
/// stretching the scale, a rising numeric row axis, and the empty cell's meaning.
#[test]
fn one_robust_scale_with_ticks_marks_and_a_rising_axis() {
    let rows: Vec<String> = (0..4).map(|i| format!("{}", 220 + 20 * i)).collect();
    let cols: Vec<String> = (0..5).map(|j| format!("{j}")).collect();
    let mut values: Vec<Vec<f64>> = (0..4)
        .map(|i| (0..5).map(|j| 43.74 + 0.005 * (i * 5 + j) as f64).collect())
        .collect();
    values[2][3] = 80.0;
    values[0][0] = f64::NAN;
    let svg = draw(&HeatMap {
        title: "t",
        row_axis: "dash speed [kt]",
        column_axis: "c",
        rows: &rows,
        columns: &cols,
        values: &values,
        digits: 4,
        quantity: "beta [deg]",
        rows_rise: true,
        empty: "no verdict",
    })
    .unwrap();
    let t = texts(&svg);
    // The bar's ticks: round numbers within the bulk of the values, not up to 80.
    let ticks: Vec<f64> = t
        .iter()
        .filter(|x| x.0 > 780.0)
        .filter_map(|x| x.3.parse::<f64>().ok())
        .collect();
    assert!(ticks.len() >= 3, "{t:?}");
    assert!(
        ticks.iter().all(|&v| (43.7..=43.9).contains(&v)),
        "{ticks:?}"
    );
    assert!(
        t.iter().any(|x| x.3 == "beyond"),
        "the outlier's mark is explained"
    );
    assert!(svg.contains("<polygon"), "the outlier is marked");
    assert!(t.iter().any(|x| x.3 == "no verdict"));
    // Rising: the label of the first row (220) is below the last one's (280).
    let y_of = |name: &str| t.iter().find(|x| x.3 == name).unwrap().1;
    assert!(y_of("220") > y_of("280"), "row 0 at the bottom");
}
