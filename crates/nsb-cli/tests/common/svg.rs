//! What every SVG that `nsb run` writes must be: a whole document whose
//! geometric attributes are finite numbers on the canvas, with short texts.
//! Shared by the tests that include it (`#[path = "common/svg.rs"] mod svg;`).

/// The texts of `svg` (tick labels, legend, notes), trimmed.
pub fn texts(svg: &str) -> Vec<&str> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim())
        })
        .collect()
}

/// `Ok` if `svg` is a whole document, every number of every geometric
/// attribute (coordinates, sizes, rotations, stroke widths, opacities)
/// parses as a finite number within a few canvases of the origin
/// (the canvas is 960 px wide), there is at least one, and no text runs
/// past 200 characters; else what is wrong, naming `name`.
pub fn check_on_canvas(name: &str, svg: &str) -> Result<(), String> {
    if !(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>")) {
        return Err(format!("{name}: not a whole SVG document"));
    }
    if svg.contains("NaN") {
        return Err(format!("{name}: NaN"));
    }
    let attrs = [
        "x",
        "y",
        "x1",
        "y1",
        "x2",
        "y2",
        "cx",
        "cy",
        "r",
        "width",
        "height",
        "points",
        "viewBox",
        "transform",
        "font-size",
        "stroke-width",
        "opacity",
    ];
    let mut count = 0;
    for attr in attrs {
        let key = format!(" {attr}=\"");
        for (i, _) in svg.match_indices(&key) {
            let rest = &svg[i + key.len()..];
            let value = &rest[..rest.find('"').unwrap_or(rest.len())];
            // `transform="rotate(270, 12, 863)"`: the numbers of the call.
            let numbers = value.strip_prefix("rotate(").unwrap_or(value);
            let numbers = numbers.strip_suffix(')').unwrap_or(numbers);
            for token in numbers.split([' ', ',']).filter(|t| !t.is_empty()) {
                match token.parse::<f64>() {
                    Ok(v) if v.is_finite() && v.abs() <= 1e4 => count += 1,
                    _ => return Err(format!("{name}: {attr}={value:?}")),
                }
            }
        }
    }
    if count == 0 {
        return Err(format!("{name}: no coordinates"));
    }
    match texts(svg).into_iter().find(|t| t.chars().count() >= 200) {
        Some(t) => Err(format!("{name}: a text of {} chars", t.chars().count())),
        None => Ok(()),
    }
}
