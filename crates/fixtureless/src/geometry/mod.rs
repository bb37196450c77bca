//! Plane geometry of the object's cross-section in the grasp plane.

mod distance;
mod edge_index;
mod faces;
mod holes;
mod hull;
mod polygon;
pub(crate) mod raster;
mod segment;
mod simple;

pub use faces::{corners, faces};
pub(crate) use polygon::point_segment_distance as segment_distance;
pub use polygon::{Polygon, PolygonError};
