//! Plane geometry of the object's cross-section in the grasp plane.

mod polygon;

pub(crate) use polygon::point_segment_distance as segment_distance;
pub use polygon::{Polygon, PolygonError};
