//! The camera: a perspective projection from the z-up world to y-down pixels.

use crate::geom::{AffineSpace, Point, Point3, Vec3, VectorSpace};

/// A perspective camera looking at a target, z-up world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    eye: Point3,
    /// The camera's axes in the world: right, up and the viewing direction, unit vectors.
    pub(super) right: Vec3,
    pub(super) up: Vec3,
    pub(super) forward: Vec3,
    /// The focal length in pixels, and the image centre.
    focal: f64,
    center: Point,
}

impl Camera {
    /// A camera at `eye` looking at `target`, with a vertical field of view in radians, for an
    /// image of `width × height` pixels.
    pub fn look_at(eye: Point3, target: Point3, fov_y: f64, width: u32, height: u32) -> Camera {
        let forward = (target - eye)
            .normalize()
            .unwrap_or(Vec3::new(0.0, 1.0, 0.0));
        let world_up = Vec3::new(0.0, 0.0, 1.0);
        let right = forward
            .cross(world_up)
            .normalize()
            .unwrap_or(Vec3::new(1.0, 0.0, 0.0));
        let up = right.cross(forward);
        let focal = 0.5 * height as f64 / (0.5 * fov_y).tan();
        Camera {
            eye,
            right,
            up,
            forward,
            focal,
            center: Point::new(0.5 * width as f64, 0.5 * height as f64),
        }
    }

    /// Orbit a bounding box: `yaw` around z and `pitch` above the horizon, in degrees, at a
    /// distance that fits the box's bounding sphere.
    pub fn orbit(
        lo: Point3,
        hi: Point3,
        yaw_deg: f64,
        pitch_deg: f64,
        width: u32,
        height: u32,
    ) -> Camera {
        let c = lo.lerp(hi, 0.5);
        let r = (hi - lo).length() * 0.5;
        let fov = 35f64.to_radians();
        let aspect = (width as f64 / height as f64).min(1.0);
        // The control points' sphere is larger than the surface's: 0.8 of its fitting distance.
        let d = r.max(1e-9) / (0.5 * fov).sin() / aspect * 0.8;
        let (y, p) = (yaw_deg.to_radians(), pitch_deg.to_radians());
        let dir = Vec3::new(p.cos() * y.cos(), p.cos() * y.sin(), p.sin());
        Camera::look_at(c + dir * d, c, fov, width, height)
    }

    /// Screen position (pixels, y down) and depth along the view direction.
    pub fn project(&self, p: Point3) -> (Point, f64) {
        let d = p - self.eye;
        let z = d.dot(self.forward).max(1e-9);
        let (x, y) = (d.dot(self.right), d.dot(self.up));
        (
            Point::new(
                self.center.x + self.focal * x / z,
                self.center.y - self.focal * y / z,
            ),
            z,
        )
    }

    /// The eye position.
    pub fn eye(&self) -> Point3 {
        self.eye
    }
}
