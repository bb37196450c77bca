//! The animated page in a real headless browser (Debian's chromium, which
//! `.ci/run` installs): no console errors, the slider moves the object
//! (two screenshots differ), and a screenshot is not blank.
//!
//! Without chromium the tests are ignored, with the reason, on a developer
//! machine (`build.rs` looks for it) and run under CI (`CI` set), where a
//! missing chromium fails them.

mod common;

use common::run_ok as fixtureless;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn chromium() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("FIXTURELESS_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        let found = std::env::var_os("PATH").and_then(|paths| {
            std::env::split_paths(&paths)
                .map(|d| d.join(name))
                .find(|p| p.is_file())
        });
        if found.is_some() {
            return found;
        }
    }
    None
}

/// The browser, or `None` on a machine without one (the tests are then
/// ignored by `build.rs`, and only run by hand with `--include-ignored`);
/// under CI a missing browser is a failure.
fn chromium_or_skip() -> Option<PathBuf> {
    let found = chromium();
    if found.is_none() {
        assert!(
            std::env::var_os("CI").is_none(),
            "chromium is required under CI (.ci/run installs Debian's chromium)"
        );
        eprintln!(
            "skipped: no chromium on this machine (set FIXTURELESS_CHROMIUM or install chromium)"
        );
    }
    found
}

/// Runs headless chromium on `url` with a fresh profile.
fn browse(chrome: &Path, url: &str, extra: &[&str]) -> Output {
    let profile = tempfile::tempdir().unwrap();
    Command::new(chrome)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-quic",
            "--hide-scrollbars",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=4000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .args(extra)
        .arg(url)
        .output()
        .unwrap()
}

fn attr<'a>(dom: &'a str, id: &str, name: &str) -> &'a str {
    let at = dom
        .find(&format!("id=\"{id}\""))
        .unwrap_or_else(|| panic!("no #{id}"));
    let tag_start = dom[..at].rfind('<').unwrap();
    let tag_end = at + dom[at..].find('>').unwrap();
    let tag = &dom[tag_start..tag_end];
    let key = format!(" {name}=\"");
    let s = tag
        .find(&key)
        .unwrap_or_else(|| panic!("#{id} has no {name}: {tag}"))
        + key.len();
    &tag[s..s + tag[s..].find('"').unwrap()]
}

fn pixels(png_path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::fs::File::open(png_path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

#[test]
#[cfg_attr(
    not(have_chromium),
    ignore = "needs a headless chromium (Debian's chromium, or FIXTURELESS_CHROMIUM); .ci/run installs it"
)]
fn page_runs_in_a_real_browser() {
    let Some(chrome) = chromium_or_skip() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let plan = dir.path().join("t.json");
    let page = dir.path().join("t.html");
    fixtureless(&[
        "plan",
        "examples/tasks/t-shape.toml",
        "-o",
        plan.to_str().unwrap(),
    ]);
    fixtureless(&[
        "render",
        "examples/tasks/t-shape.toml",
        plan.to_str().unwrap(),
        "-o",
        page.to_str().unwrap(),
    ]);
    let url = format!("file://{}", page.display());

    // The DOM after the scripts ran, at the first and the last frame.
    let mut doms = Vec::new();
    for frame in ["0", "end"] {
        let o = browse(
            &chrome,
            &format!("{url}#frame={frame}&tree"),
            &["--dump-dom"],
        );
        let dom = String::from_utf8_lossy(&o.stdout).into_owned();
        let log = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(
            dom.contains("data-ready=\"1\""),
            "the page's script did not finish:\n{log}"
        );
        assert!(
            !dom.contains("data-errors="),
            "errors on the page: {}",
            attr(&dom, "errors", "id")
        );
        for line in log.lines() {
            assert!(
                !line.contains("Uncaught") && !line.contains(":CONSOLE"),
                "console message: {line}"
            );
        }
        doms.push(dom);
    }
    // The slider moved the object in the grasp and the gripper in the world.
    assert_ne!(
        attr(&doms[0], "grasp-object", "points"),
        attr(&doms[1], "grasp-object", "points")
    );
    assert_ne!(
        attr(&doms[0], "world-pad", "cx"),
        attr(&doms[1], "world-pad", "cx")
    );
    assert_eq!(attr(&doms[1], "tree", "visibility"), "visible");

    // The play button advances the animation.
    let o = browse(&chrome, &format!("{url}#play"), &["--dump-dom"]);
    let dom = String::from_utf8_lossy(&o.stdout);
    let frame: usize = dom
        .split("data-frame=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .and_then(|v| v.parse().ok())
        .expect("a frame index on the body");
    assert!(frame > 0, "playing did not advance the slider");

    // Screenshots: not blank, and different for two slider positions.
    let mut shots = Vec::new();
    for frame in ["0", "end"] {
        let png = dir.path().join(format!("shot-{frame}.png"));
        let o = browse(
            &chrome,
            &format!("{url}#frame={frame}"),
            &[
                "--window-size=1000,1100",
                &format!("--screenshot={}", png.display()),
            ],
        );
        assert!(
            png.is_file(),
            "no screenshot: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        shots.push(pixels(&png));
    }
    let (w, h, a) = &shots[0];
    assert!(*w >= 900 && *h >= 1000);
    let non_white = a
        .chunks(4)
        .filter(|p| p[0] < 240 || p[1] < 240 || p[2] < 240)
        .count();
    let share = non_white as f64 / (*w as f64 * *h as f64);
    assert!(
        share > 0.02,
        "the screenshot is nearly blank ({share:.4} non-white)"
    );
    let differing = a
        .chunks(4)
        .zip(shots[1].2.chunks(4))
        .filter(|(p, q)| p != q)
        .count();
    assert!(
        differing > 500,
        "the two screenshots barely differ ({differing} pixels)"
    );
}

#[test]
#[cfg_attr(
    not(have_chromium),
    ignore = "needs a headless chromium (Debian's chromium, or FIXTURELESS_CHROMIUM); .ci/run installs it"
)]
fn atlas_page_hovers_and_plays_in_a_real_browser() {
    let Some(chrome) = chromium_or_skip() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("a.json");
    let page = dir.path().join("a.html");
    fixtureless(&[
        "map",
        "examples/tasks/t-shape.toml",
        "--x",
        "0:25:6",
        "--z",
        "0:17.5:3",
        "-o",
        json.to_str().unwrap(),
        "--html",
        page.to_str().unwrap(),
    ]);
    let atlas: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    // A goal that needs a switch: its plan has two pushes to play.
    let k = atlas["cells"]
        .as_array()
        .unwrap()
        .iter()
        .position(|c| c["pusher_switches"] == 1)
        .expect("a one-switch cell");
    let url = format!("file://{}", page.display());
    let dom_of = |hash: &str| {
        let o = browse(&chrome, &format!("{url}#{hash}"), &["--dump-dom"]);
        let dom = String::from_utf8_lossy(&o.stdout).into_owned();
        let log = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(
            dom.contains("data-ready=\"1\""),
            "the page's script did not finish:\n{log}"
        );
        assert!(!dom.contains("data-errors="), "errors on the page");
        for line in log.lines() {
            assert!(
                !line.contains("Uncaught") && !line.contains(":CONSOLE"),
                "console message: {line}"
            );
        }
        dom
    };
    let idle = dom_of("");
    assert!(idle.contains("no goal selected") && !idle.contains("id=\"object\""));
    // Hovering shows the cell's numbers.
    let hover = dom_of(&format!("hover={k}"));
    assert!(
        hover.contains("status solved"),
        "hover did not show the cell"
    );
    assert!(hover.contains("1 pusher switch, "));
    // Clicking plays its plan: the object moves between frames.
    let first = dom_of(&format!("click={k}&frame=0"));
    let last = dom_of(&format!("click={k}&frame=end"));
    assert_ne!(
        attr(&first, "object", "points"),
        attr(&last, "object", "points")
    );
    assert!(first.contains("class=\"cell selected\""));
}

/// The world view of a square turned on a ledge deeper than the square is
/// thick: the whole finger stays in the view at every frame shown, the
/// page says the fingers must stay out of the ledge, and the search tree
/// is drawn over the object's fill (after it in the document).
#[test]
#[cfg_attr(
    not(have_chromium),
    ignore = "needs a headless chromium (Debian's chromium, or FIXTURELESS_CHROMIUM); .ci/run installs it"
)]
fn world_view_frames_the_fingers_and_says_how_they_meet_the_ledge() {
    let Some(chrome) = chromium_or_skip() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let task = dir.path().join("deep.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/tasks/hard/square-turn-180.toml"
    ))
    .unwrap()
    .replace("[task]", "[feature]\ndepth = 30\n\n[task]");
    std::fs::write(&task, text).unwrap();
    let (plan, page) = (dir.path().join("p.json"), dir.path().join("p.html"));
    let task = task.to_str().unwrap();
    fixtureless(&["plan", task, "-o", plan.to_str().unwrap()]);
    fixtureless(&[
        "render",
        task,
        plan.to_str().unwrap(),
        "-o",
        page.to_str().unwrap(),
    ]);
    let url = format!("file://{}", page.display());
    for frame in ["0", "40", "90", "end"] {
        let o = browse(
            &chrome,
            &format!("{url}#frame={frame}&tree"),
            &["--dump-dom"],
        );
        let dom = String::from_utf8_lossy(&o.stdout).into_owned();
        assert!(dom.contains("data-ready=\"1\"") && !dom.contains("data-errors="));
        for p in attr(&dom, "world-finger", "points").split(' ') {
            let (x, y) = p.split_once(',').unwrap();
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!(
                (0.0..=460.0).contains(&x) && (0.0..=420.0).contains(&y),
                "frame {frame}: {p}"
            );
        }
        assert!(
            dom.contains("fingers stay out of it"),
            "no end-view caption"
        );
        assert!(dom.find("id=\"grasp-object\"").unwrap() < dom.find("id=\"tree\"").unwrap());
        assert!(dom.contains("marker-end=\"url(#g-head-grasp)\""));
    }
}
