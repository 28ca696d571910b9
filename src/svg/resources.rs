//! What a document refers to: images in its own folder (and nowhere else, unless asked),
//! data URLs, nested SVG documents, and svgz inflated under a limit.

use super::{SvgError, Warning, MAX_SVG_BYTES};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use usvg::{ImageHrefResolver, ImageKind, Options, Resolvers};

/// The largest image file read, in bytes.
pub const MAX_IMAGE_FILE_BYTES: u64 = 64 << 20;

/// Inflate gzip data (svgz) to at most `limit` bytes; more is an error, found before more
/// than `limit + 1` bytes are held.
pub(super) fn inflate(data: &[u8], limit: usize) -> Result<Vec<u8>, SvgError> {
    let mut out = Vec::new();
    flate2::read::GzDecoder::new(data)
        .take(limit as u64 + 1)
        .read_to_end(&mut out)
        .map_err(|e| SvgError::Gzip(e.to_string()))?;
    if out.len() > limit {
        return Err(SvgError::TooLargeInflated { limit });
    }
    Ok(out)
}

/// Whether bytes are gzip data.
pub(super) fn is_gzip(data: &[u8]) -> bool {
    data.starts_with(&[0x1f, 0x8b])
}

/// The raster formats usvg hands on, by their magic numbers.
fn raster_kind(data: Arc<Vec<u8>>) -> Result<ImageKind, Arc<Vec<u8>>> {
    let d = &data[..];
    if d.starts_with(b"\x89PNG\r\n\x1a\n") {
        Ok(ImageKind::PNG(data))
    } else if d.starts_with(&[0xff, 0xd8, 0xff]) {
        Ok(ImageKind::JPEG(data))
    } else if d.starts_with(b"GIF87a") || d.starts_with(b"GIF89a") {
        Ok(ImageKind::GIF(data))
    } else if d.len() >= 12 && &d[..4] == b"RIFF" && &d[8..12] == b"WEBP" {
        Ok(ImageKind::WEBP(data))
    } else {
        Err(data)
    }
}

/// The policy for one document's references, and what it reports.
pub(super) struct Sandbox {
    /// The folder files may be read from (canonical), if any.
    root: Option<PathBuf>,
    /// Whether files outside `root` may be read too.
    allow_external: bool,
    /// Bytes left to inflate, for all nested svgz together.
    inflate_budget: AtomicUsize,
    /// Warnings, in the order the parser met them.
    pub warnings: Mutex<Vec<Warning>>,
}

impl Sandbox {
    pub(super) fn new(root: Option<&Path>, allow_external: bool) -> Sandbox {
        Sandbox {
            root: root.and_then(|r| r.canonicalize().ok()),
            allow_external,
            inflate_budget: AtomicUsize::new(MAX_SVG_BYTES),
            warnings: Mutex::new(Vec::new()),
        }
    }

    fn warn(&self, message: String) {
        if let Ok(mut w) = self.warnings.lock() {
            w.push(Warning { message });
        }
    }

    /// A nested SVG document (an image), inflated within the budget if it is svgz; its own
    /// references to files are ignored, as SVG says.
    fn nested(&self, data: &[u8], opts: &Options, resolvers: &Resolvers) -> Option<ImageKind> {
        let inflated;
        let data = if is_gzip(data) {
            let left = self.inflate_budget.load(Ordering::Relaxed);
            match inflate(data, left) {
                Ok(d) => {
                    self.inflate_budget
                        .fetch_sub(d.len().min(left), Ordering::Relaxed);
                    inflated = d;
                    &inflated[..]
                }
                Err(e) => {
                    self.warn(format!("nested SVG image not drawn: {e}"));
                    return None;
                }
            }
        } else {
            data
        };
        match usvg::Tree::from_data_nested(data, opts, resolvers) {
            Ok(t) => Some(ImageKind::SVG(t)),
            Err(e) => {
                self.warn(format!("nested SVG image not drawn: {e}"));
                None
            }
        }
    }

    /// The file an `href` names, if the policy lets it be read.
    fn file(&self, href: &str, opts: &Options) -> Result<PathBuf, String> {
        let lower = href.to_ascii_lowercase();
        if lower.contains("://") || lower.starts_with("file:") {
            return Err(format!("'{href}' is a URL: nothing is fetched"));
        }
        let Some(dir) = opts.resources_dir.as_ref() else {
            return Err(format!("'{href}' not read: the document has no folder"));
        };
        let path = dir.join(href);
        let real = path
            .canonicalize()
            .map_err(|e| format!("'{href}' not read: {e}"))?;
        if !self.allow_external {
            match &self.root {
                Some(root) if real.starts_with(root) => {}
                _ => {
                    return Err(format!(
                        "'{href}' not read: it is outside the SVG's folder (allow with --allow-external-files)"
                    ))
                }
            }
        }
        Ok(real)
    }

    /// usvg's image resolvers under this policy.
    pub(super) fn resolvers<'a>(&'a self, font: &'a dyn usvg::FontResolver) -> Resolvers<'a> {
        let data =
            move |mime: &str, data: Arc<Vec<u8>>, o: &Options, r: &Resolvers| match raster_kind(
                data,
            ) {
                Ok(kind) => Some(kind),
                Err(data) => match mime {
                    "image/svg+xml" | "text/plain" => self.nested(&data, o, r),
                    _ => {
                        self.warn(format!("an image of type '{mime}' is not supported"));
                        None
                    }
                },
            };
        let string = move |href: &str, o: &Options, r: &Resolvers| {
            let path = match self.file(href, o) {
                Ok(p) => p,
                Err(e) => {
                    self.warn(e);
                    return None;
                }
            };
            let mut bytes = Vec::new();
            let read = std::fs::File::open(&path)
                .and_then(|f| f.take(MAX_IMAGE_FILE_BYTES + 1).read_to_end(&mut bytes));
            if let Err(e) = read {
                self.warn(format!("'{href}' not read: {e}"));
                return None;
            }
            if bytes.len() as u64 > MAX_IMAGE_FILE_BYTES {
                self.warn(format!(
                    "'{href}' not read: larger than {MAX_IMAGE_FILE_BYTES} bytes"
                ));
                return None;
            }
            match raster_kind(Arc::new(bytes)) {
                Ok(kind) => Some(kind),
                Err(data) => {
                    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
                    if ext.eq_ignore_ascii_case("svg") || ext.eq_ignore_ascii_case("svgz") {
                        self.nested(&data, o, r)
                    } else {
                        self.warn(format!(
                            "'{href}' is not a PNG, JPEG, GIF, WebP or SVG image"
                        ));
                        None
                    }
                }
            }
        };
        Resolvers {
            image_href: ImageHrefResolver {
                resolve_data: Box::new(data),
                resolve_string: Box::new(string),
            },
            font,
        }
    }
}
