//! Pictures of tasks and plans, as files that open anywhere with no network:
//! the paper's Figs. 4–6 as SVG ([`plan_svg`]), its Fig. 3 as SVG
//! ([`cone_svg`]), an animated, self-contained HTML page ([`plan_html`]),
//! and the regrasp atlas as SVG ([`atlas_svg`]) and as a page
//! ([`atlas_html`]).

mod atlas_figure;
mod atlas_page;
mod cone_figure;
mod page;
mod plan_features;
mod plan_figure;
pub mod svg;

pub use atlas_figure::{atlas_svg, switch_colour, SWITCH_CLASSES, SWITCH_COLOURS};
pub use atlas_page::atlas_html;
pub use cone_figure::cone_svg;
pub use page::{plan_html, TreeView};
pub use plan_figure::plan_svg;
