//! Render the Utah teapot (32 bicubic patches, `data/teapot.bpt`), shaded, and write its mesh.
//!
//! `cargo run --release --example teapot -- teapot.png [teapot.obj]`

use casteljau::surface::parse_bpt;
use casteljau::surface::render::{render, RenderOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "teapot.png".into());
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/teapot.bpt"))?;
    let patches = parse_bpt(&text)?;
    let options = RenderOptions {
        width: 480,
        height: 360,
        yaw: 60.0,
        pitch: 25.0,
        ..RenderOptions::default()
    };
    let (pixmap, mesh) = render(&patches, &options)?;
    pixmap.save_png(&out)?;
    println!(
        "wrote {out}: {} patches, {} triangles",
        patches.len(),
        mesh.triangles.len()
    );
    if let Some(obj) = args.next() {
        std::fs::write(&obj, mesh.to_obj())?;
        println!("wrote {obj}");
    }
    Ok(())
}
