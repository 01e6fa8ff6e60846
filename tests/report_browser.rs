//! The report end to end: a tiny real experiment (learner and worker
//! processes for every algorithm), every promised file, and report.html
//! opened in headless Chromium with every figure checked as rendered.
//!
//! Chromium comes from `scripts/setup-chromium`. Without it the browser part
//! is skipped with a message, except under `CI=true`, where it fails.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};

use common::{chromium_or_skip, dump_dom};
use learner::algo::Algo;

const FIGURES: [&str; 4] = ["reward", "delay_change", "gamma", "actor_grad_norm"];
const EPISODES: usize = 6;
const REPEATS: usize = 2;

/// Runs the experiment once for the whole file; its output is the subject of every check.
fn experiment(out: &Path) {
    let algos = Algo::ALL.map(Algo::name).join(",");
    let status = Command::new(env!("CARGO_BIN_EXE_greenwave"))
        .args(["experiment", "--scenario", "network-a", "--algos", &algos])
        .args(["--episodes", &EPISODES.to_string()])
        .args(["--repeats", &REPEATS.to_string()])
        .args(["--workers", "1", "--eval-every", "2", "--out"])
        .arg(out)
        .stdout(Stdio::null())
        .status()
        .expect("starting greenwave experiment");
    assert!(status.success(), "greenwave experiment failed: {status}");
}

/// After load, writes one line per figure into `#gw-check`: its id, whether
/// it decoded, its size, and how many of its pixels are not background.
const CHECK_SCRIPT: &str = r#"<script>
window.addEventListener('load', () => {
  const lines = [];
  for (const img of document.querySelectorAll('figure img')) {
    const id = img.closest('figure').id;
    let ink = -1, colours = -1;
    if (img.complete && img.naturalWidth > 0) {
      const c = document.createElement('canvas');
      c.width = img.naturalWidth; c.height = img.naturalHeight;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, c.width, c.height).data;
      const seen = new Set();
      ink = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) ink++;
        seen.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
      }
      colours = seen.size;
    }
    lines.push(['img', id, img.complete, img.naturalWidth, img.naturalHeight, ink, colours].join(' '));
  }
  for (const svg of document.querySelectorAll('div.svg-check > svg')) {
    const b = svg.getBBox();
    lines.push(['svg', svg.parentElement.id, b.width > 0 && b.height > 0,
                Math.round(b.width), Math.round(b.height),
                svg.querySelectorAll('text').length,
                svg.querySelectorAll('polyline, path, line').length].join(' '));
  }
  const pre = document.createElement('pre');
  pre.id = 'gw-check';
  pre.textContent = lines.join('\n');
  document.body.appendChild(pre);
});
</script>"#;

/// The lines the check script wrote, split into fields.
fn check_lines(dom: &str) -> Vec<Vec<String>> {
    let start = dom
        .find("<pre id=\"gw-check\">")
        .unwrap_or_else(|| panic!("the check script did not run; the DOM was:\n{dom}"));
    let body = &dom[start + "<pre id=\"gw-check\">".len()..];
    let body = &body[..body.find("</pre>").expect("closed pre")];
    body.lines()
        .map(|l| l.split(' ').map(str::to_string).collect())
        .collect()
}

#[test]
fn experiment_writes_every_file_and_every_figure_renders_in_chromium() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("exp");
    experiment(&out);
    let algos: &[&str] = &Algo::ALL.map(Algo::name);

    for name in [
        "results.csv",
        "results.json",
        "summary.csv",
        "summary.md",
        "summary.json",
        "report.html",
    ] {
        let p = out.join(name);
        assert!(
            p.is_file() && std::fs::metadata(&p).unwrap().len() > 0,
            "{} missing or empty",
            p.display()
        );
    }
    for f in FIGURES {
        for ext in ["png", "svg"] {
            let p = out.join(format!("{f}.{ext}"));
            assert!(p.is_file(), "{} missing", p.display());
        }
    }
    for a in algos {
        for r in 0..REPEATS {
            let d = out.join("runs").join(format!("{a}-{r}"));
            assert!(d.join("greenwave.sled").exists(), "{} missing", d.display());
        }
    }

    // One row per episode of every trial, one summary line per algorithm.
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let rows = results.as_array().unwrap();
    assert_eq!(rows.len(), algos.len() * REPEATS * EPISODES);
    for a in algos {
        for r in 0..REPEATS {
            let mine: Vec<_> = rows
                .iter()
                .filter(|row| row["algo"] == *a && row["repeat"] == r)
                .collect();
            assert_eq!(mine.len(), EPISODES, "{a} repeat {r}");
            assert!(mine.iter().all(|row| row["seed"] == r as u64 + 1));
        }
    }
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + rows.len());
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let summary = summary.as_array().unwrap();
    assert_eq!(summary.len(), algos.len());
    for (s, a) in summary.iter().zip(algos) {
        assert_eq!(s["algo"], *a);
        assert_eq!(s["repeats"], REPEATS);
        // Evaluation every 2nd episode: the last half (episodes 3..=5) holds two.
        assert_eq!(s["basis"], "evaluation");
        assert_eq!(s["measured_episodes"], 2 * REPEATS);
    }
    if algos.contains(&Algo::Fixed.name()) {
        let fixed = summary
            .iter()
            .find(|s| s["algo"] == Algo::Fixed.name())
            .unwrap();
        assert_eq!(fixed["best_trial_avg_reward"], 0.0);
        assert_eq!(fixed["delay_change_mean_pct"], 0.0);
    }

    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "report.html must not reach outside itself"
    );
    for f in FIGURES {
        assert!(
            html.contains(&format!("<figure id=\"fig-{f}\">")),
            "{f} not in the page"
        );
    }
    for a in algos {
        assert!(
            html.contains(&format!("<td>{a}</td>")),
            "{a} not in the summary table"
        );
    }

    let Some(chromium) = chromium_or_skip() else {
        return;
    };

    // The report as shipped, plus the check script; and every SVG inlined in a page of its own.
    let page = tmp.path().join("report-check.html");
    std::fs::write(
        &page,
        html.replace("</body>", &format!("{CHECK_SCRIPT}\n</body>")),
    )
    .unwrap();
    let mut svg_page =
        String::from("<!DOCTYPE html><html><head><meta charset=\"utf-8\"></head><body>\n");
    for f in FIGURES {
        let svg = std::fs::read_to_string(out.join(format!("{f}.svg"))).unwrap();
        svg_page.push_str(&format!(
            "<div class=\"svg-check\" id=\"{f}\">{svg}</div>\n"
        ));
    }
    svg_page.push_str(CHECK_SCRIPT);
    svg_page.push_str("</body></html>\n");
    let svg_check = tmp.path().join("svg-check.html");
    std::fs::write(&svg_check, svg_page).unwrap();

    let profile = tmp.path().join("chromium-profile");
    let lines = check_lines(&dump_dom(
        &chromium,
        &format!("file://{}", page.display()),
        &profile,
        None,
    ));
    assert_eq!(lines.len(), FIGURES.len(), "figures in the page: {lines:?}");
    for (l, f) in lines.iter().zip(FIGURES) {
        assert_eq!(l[0], "img");
        assert_eq!(l[1], format!("fig-{f}"));
        assert_eq!(l[2], "true", "{f} did not load: {l:?}");
        assert_eq!((l[3].as_str(), l[4].as_str()), ("960", "540"), "{f}: {l:?}");
        let ink: u64 = l[5].parse().unwrap();
        let colours: u64 = l[6].parse().unwrap();
        // Axes, labels and at least one curve: far more than a blank or a frame.
        assert!(ink > 5_000, "{f} is nearly blank: {l:?}");
        assert!(
            colours >= 4,
            "{f} has too few colours to hold a curve: {l:?}"
        );
    }

    let lines = check_lines(&dump_dom(
        &chromium,
        &format!("file://{}", svg_check.display()),
        &profile,
        None,
    ));
    assert_eq!(lines.len(), FIGURES.len(), "SVG figures: {lines:?}");
    for (l, f) in lines.iter().zip(FIGURES) {
        assert_eq!(l[0], "svg");
        assert_eq!(l[1], f);
        assert_eq!(l[2], "true", "{f}.svg has an empty bounding box: {l:?}");
        let texts: u64 = l[5].parse().unwrap();
        // Title, axis descriptions, tick labels and the legend heading at least.
        assert!(texts >= 5, "{f}.svg has only {texts} texts: {l:?}");
    }
}
