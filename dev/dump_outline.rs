//! Print a glyph's outline elements in font units: FONT CHAR [wght].
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (Some(file), Some(c)) = (a.get(1), a.get(2).and_then(|s| s.chars().next())) else {
        eprintln!("usage: dump_outline FONT CHAR [wght]");
        std::process::exit(2);
    };
    let data = std::fs::read(file).unwrap();
    let mut f = casteljau::font::Font::from_bytes(&data, 0).unwrap();
    if let Some(w) = a.get(3) {
        f.set_variation("wght", w.parse().unwrap()).unwrap();
    }
    let g = f.glyph_id(c).unwrap();
    let p = casteljau::font::glyph_path(&f, g).unwrap().unwrap();
    println!("{}", p.to_svg());
}
