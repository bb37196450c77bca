//! The pictures parse as XML and contain what a user looks for.

use fixtureless::examples::EXAMPLES;
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::model::{Plan, Segment, Task};
use fixtureless::planner::TrrtStar;
use fixtureless::render::{cone_svg, plan_html, plan_svg, TreeView};

fn plan(k: usize) -> (Task, Plan, Vec<fixtureless::planner::TreeNode>) {
    let loaded = EXAMPLES[k].load().unwrap();
    let task = loaded.task;
    let out = TrrtStar::new(task.clone(), loaded.settings)
        .unwrap()
        .solve();
    (task, out.plan, out.tree)
}

/// Pushes grouped by pusher.
fn segments(plan: &Plan) -> Vec<Segment> {
    plan.segments()
}

fn count(doc: &roxmltree::Document, tag: &str, class: &str) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name(tag) && n.attribute("class") == Some(class))
        .count()
}

#[test]
fn plan_svg_has_a_panel_per_push_segment_with_pad_pusher_gravity_and_caption() {
    for k in 0..3 {
        let (task, file, _) = plan(k);
        let svg = plan_svg(&task, &file).unwrap();
        let doc = roxmltree::Document::parse(&svg).expect("valid XML");
        assert!(doc.root_element().has_tag_name("svg"));
        let panels = segments(&file).len();
        assert_eq!(panels, file.pusher_switches() + 1);
        assert_eq!(count(&doc, "g", "panel"), panels);
        assert_eq!(count(&doc, "circle", "pad"), panels);
        assert!(count(&doc, "polygon", "snapshot") >= 2 * panels);
        assert!(count(&doc, "line", "pusher") >= 2 * panels);
        assert_eq!(count(&doc, "line", "gravity"), panels);
        for pad in doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("pad"))
        {
            assert_eq!(pad.attribute("fill"), Some("#2ca02c"));
        }
        for p in doc
            .descendants()
            .filter(|n| n.attribute("class") == Some("pusher"))
        {
            assert_eq!(p.attribute("stroke"), Some("#d000d0"));
        }
        let caption = doc
            .descendants()
            .find(|n| n.attribute("class") == Some("caption"))
            .and_then(|n| n.text())
            .unwrap();
        assert!(caption.contains(&task.name) && caption.contains("goal"));
        assert!(caption.contains(&format!("{} pusher switch", file.pusher_switches())));
        // Axes in mm.
        assert!(svg.contains("x (mm)") && svg.contains("z (mm)"));
    }
}

#[test]
fn snapshots_move_across_the_panel() {
    let (task, file, _) = plan(0);
    let svg = plan_svg(&task, &file).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let shots: Vec<&str> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("snapshot"))
        .map(|n| n.attribute("points").unwrap())
        .collect();
    assert!(shots.len() >= 2);
    assert_ne!(shots.first(), shots.last());
}

#[test]
fn cone_svg_draws_every_usable_pusher_with_axes_and_the_desired_twist() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let svg = cone_svg(&task, [3.0, -1.0, 5.0]);
        let doc = roxmltree::Document::parse(&svg).expect("valid XML");
        let n = task.usable_pushers().len();
        assert_eq!(count(&doc, "g", "cone-panel"), n);
        assert_eq!(count(&doc, "line", "generator"), 4 * n);
        assert_eq!(count(&doc, "polygon", "cone-face"), 4 * n);
        assert_eq!(count(&doc, "line", "desired-twist"), n);
        for label in ["v_x", "v_z", "L·ω"] {
            let found = doc
                .descendants()
                .filter(|t| t.is_element() && t.text() == Some(label))
                .count();
            assert_eq!(found, n, "{label}");
        }
    }
}

#[test]
fn page_is_self_contained_and_carries_the_motion() {
    let (task, file, tree) = plan(2);
    let verified = fixtureless::verify::verified(&task, file.clone()).unwrap();
    let motion = execute(&verified, &ExecuteSettings::default()).unwrap();
    let html = plan_html(&verified, &motion, TreeView::Nodes(&tree));
    assert!(html.starts_with("<!DOCTYPE html>"));
    // No external requests: no src/href attributes, no stylesheets, no
    // URLs other than the SVG namespace name.
    for bad in [" src=", " href=", "<link", "@import", "https://"] {
        assert!(!html.contains(bad), "{bad}");
    }
    let urls = html.matches("http://").count();
    assert_eq!(urls, html.matches("http://www.w3.org/2000/svg").count());
    assert_eq!(html.matches("</script>").count(), 1);
    // The data is valid JSON with one frame per waypoint.
    let start = html.find("const DATA = ").unwrap() + "const DATA = ".len();
    let end = start + html[start..].find(";\nconst NS").unwrap();
    let data: serde_json::Value = serde_json::from_str(&html[start..end]).unwrap();
    assert_eq!(
        data["frames"].as_array().unwrap().len(),
        motion.waypoints.len()
    );
    assert_eq!(data["tree"]["nodes"].as_array().unwrap().len(), tree.len());
    assert_eq!(
        data["cones"].as_array().unwrap().len(),
        segments(&file).len()
    );
    for k in ["play", "slider", "show-tree", "grasp", "world"] {
        assert!(html.contains(&format!("id=\"{k}\"")), "{k}");
    }
}

/// The cone figure and the plan figure explain themselves: at the T's start
/// the desired twist is outside every cone, and the figure names the
/// closest pusher and the angle (each panel its own); axis labels sit apart
/// in one shared view; the plan figure draws a ledge, the goal's outline
/// and the pad's start and goal in every panel, on one axis range.
#[test]
fn figures_name_the_closest_cone_and_draw_ledge_goal_and_pad_positions() {
    let task = EXAMPLES[2].task().unwrap();
    let svg = cone_svg(&task, [0.0, 0.0, 0.0]);
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let closest = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("closest"))
        .and_then(|n| n.text())
        .expect("a closest-pusher line");
    assert!(
        closest.contains("\"bar-left\"") && closest.contains("22.7° away"),
        "{closest}"
    );
    // Labels of one panel are at least a label's width apart.
    let labels: Vec<(f64, f64)> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("axis-label"))
        .take(3)
        .map(|n| {
            (
                n.attribute("x").unwrap().parse().unwrap(),
                n.attribute("y").unwrap().parse().unwrap(),
            )
        })
        .collect();
    for i in 0..3 {
        for k in (i + 1)..3 {
            let (a, b) = (labels[i], labels[k]);
            assert!(
                (a.0 - b.0).abs() > 24.0 || (a.1 - b.1).abs() > 12.0,
                "{labels:?}"
            );
        }
    }

    let (task, file, _) = plan(2);
    let svg = plan_svg(&task, &file).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let panels = count(&doc, "g", "panel");
    for class in ["ledge", "goal-outline"] {
        assert_eq!(count(&doc, "polygon", class), panels, "{class}");
    }
    for class in ["pad-start", "pad-goal"] {
        assert_eq!(count(&doc, "circle", class), panels, "{class}");
    }
    // One axis range: every panel's tick labels read the same.
    let ticks: Vec<Vec<String>> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("panel"))
        .map(|g| {
            g.descendants()
                .filter(|t| t.is_element() && t.tag_name().name() == "text")
                .filter_map(|t| t.text())
                .filter(|t| t.parse::<f64>().is_ok())
                .map(str::to_string)
                .collect()
        })
        .collect();
    assert!(ticks.windows(2).all(|w| w[0] == w[1]), "{ticks:?}");
}
