//! Print a glyph's outline elements in font units: FONT CHAR [wght].
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let mut f = casteljau::font::Font::from_bytes(&data, 0).unwrap();
    if let Some(w) = a.get(3) {
        f.set_variation("wght", w.parse().unwrap()).unwrap();
    }
    let g = f.glyph_id(a[2].chars().next().unwrap()).unwrap();
    let p = casteljau::font::glyph_path(&f, g).unwrap().unwrap();
    println!("{}", p.to_svg());
}
