//! Plane geometry of the object's cross-section in the grasp plane.

mod hull;
mod polygon;
pub(crate) mod raster;
mod simple;

pub(crate) use polygon::point_segment_distance as segment_distance;
pub use polygon::{Polygon, PolygonError};
