//! Print a glyph's outline elements in font units.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let f = casteljau::font::Font::from_bytes(&data, 0).unwrap();
    let g = f.glyph_id(a[2].chars().next().unwrap()).unwrap();
    let p = casteljau::font::glyph_path(&f, g).unwrap().unwrap();
    println!("{}", p.to_svg());
}
