//! `casteljau surface`: render Bézier patches from a .bpt file.

use super::common::{read_file, size, write_png, CliError, CliResult};
use casteljau::surface::parse_bpt;
use casteljau::surface::render::{render, RenderOptions};

#[derive(clap::Args)]
pub struct Args {
    /// A .bpt file of Bézier patches (z up).
    file: String,
    /// Image size WxH.
    #[arg(long, default_value = "512x512")]
    size: String,
    /// Camera "yaw,pitch" in degrees.
    #[arg(long, default_value = "80,20", allow_hyphen_values = true)]
    view: String,
    /// Draw the isoparametric curves instead of shading.
    #[arg(long)]
    wireframe: bool,
    /// Draw the control polygons over the picture.
    #[arg(long)]
    control_net: bool,
    /// Tessellation flatness in projected pixels.
    #[arg(long, default_value_t = 0.25)]
    flatness: f64,
    /// Also write the tessellated mesh, with normals, as Wavefront OBJ.
    #[arg(long)]
    obj: Option<String>,
    /// Output PNG.
    #[arg(short, long)]
    output: String,
}

pub fn run(a: Args) -> CliResult {
    let data = read_file(&a.file)?;
    let text = String::from_utf8(data)
        .map_err(|_| CliError::input(format!("{}: not a text file", a.file)))?;
    let patches = parse_bpt(&text).map_err(|e| CliError::input(format!("{}: {e}", a.file)))?;
    let (width, height) = size(&a.size)?;
    let bad_view = || {
        CliError::input(format!(
            "invalid --view '{}': expected yaw,pitch in degrees",
            a.view
        ))
    };
    let (yaw, pitch) = a.view.split_once(',').ok_or_else(bad_view)?;
    let (yaw, pitch): (f64, f64) = (
        yaw.trim().parse().map_err(|_| bad_view())?,
        pitch.trim().parse().map_err(|_| bad_view())?,
    );
    if !(a.flatness.is_finite() && a.flatness > 0.0) {
        return Err(CliError::input(format!(
            "tolerance must be positive, got {}",
            a.flatness
        )));
    }
    let o = RenderOptions {
        width,
        height,
        yaw,
        pitch,
        tolerance: a.flatness,
        wireframe: a.wireframe,
        control_net: a.control_net,
        ..RenderOptions::default()
    };
    let (img, mesh) = render(&patches, &o).map_err(CliError::input)?;
    if let Some(obj) = &a.obj {
        let mesh = if a.wireframe {
            // The mesh is made for shading; build it for the OBJ when only lines were drawn.
            let (_, m) = render(
                &patches,
                &RenderOptions {
                    wireframe: false,
                    control_net: false,
                    ..o
                },
            )
            .map_err(CliError::input)?;
            m
        } else {
            mesh
        };
        std::fs::write(obj, mesh.to_obj())
            .map_err(|e| CliError::output(format!("cannot write '{obj}': {e}")))?;
        out!(
            "{} triangles, {} vertices",
            mesh.triangles.len(),
            mesh.positions.len()
        );
    }
    write_png(img.encode_png(), &a.output)
}
