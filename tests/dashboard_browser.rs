//! The learner's HTTP side end to end: a real learner with
//! `--metrics-listen` and a real worker; `/metrics` and `/api/*` checked
//! against `greenwave status --json`, and the dashboard loaded in headless
//! Chromium with every chart and the worker table checked as drawn.
//!
//! Chromium comes from `scripts/setup-chromium`. Without it the browser part
//! is skipped with a message, except under `CI=true`, where it fails.

mod common;

use std::collections::HashMap;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use common::*;

const T: Duration = Duration::from_secs(180);
const CHARTS: [&str; 4] = ["reward", "delay_change", "gamma", "actor_grad_norm"];
const TOKEN: &str = "dashboard-test-token-5f1e0c";

/// Starts a learner with an HTTP server on a free port; returns it with the HTTP address.
fn start_learner_with_metrics(state: &Path) -> (Learner, String) {
    let log = std::fs::File::create(state.with_extension("learner.log")).unwrap();
    let mut child = Command::new(exe())
        .args([
            "learner",
            "--scenario",
            "network-a",
            "--listen",
            "127.0.0.1:0",
        ])
        .args(["--metrics-listen", "127.0.0.1:0", "--eval-every", "2"])
        .arg("--state-dir")
        .arg(state)
        .env("RUST_LOG", "info")
        .stdout(Stdio::piped())
        .stderr(log)
        .spawn()
        .expect("start learner");
    let mut reader = BufReader::new(child.stdout.take().unwrap());
    let (mut grpc, mut http) = (None, None);
    let mut line = String::new();
    while grpc.is_none() {
        line.clear();
        assert!(
            reader.read_line(&mut line).unwrap() > 0,
            "learner exited before listening; see {}",
            state.with_extension("learner.log").display()
        );
        let l = line.trim();
        if let Some(a) = l.strip_prefix("greenwave metrics listening on ") {
            http = Some(a.to_string());
        } else if let Some(a) = l.strip_prefix("greenwave learner listening on ") {
            grpc = Some(a.to_string());
        }
    }
    std::thread::spawn(move || for _ in reader.lines() {});
    let http = http.expect("the metrics address is printed before the gRPC one");
    (
        Learner {
            proc: Proc { child },
            addr: grpc.unwrap(),
        },
        http,
    )
}

/// A plain HTTP/1.1 GET; returns (status code, content type, body).
fn get(addr: &str, path: &str) -> (u16, String, String) {
    let mut s = TcpStream::connect(addr).unwrap_or_else(|e| panic!("connecting to {addr}: {e}"));
    s.set_read_timeout(Some(Duration::from_secs(30))).unwrap();
    write!(
        s,
        "GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n"
    )
    .unwrap();
    let mut raw = String::new();
    s.read_to_string(&mut raw).unwrap();
    let (head, body) = raw
        .split_once("\r\n\r\n")
        .unwrap_or_else(|| panic!("no header end in the answer to GET {path}: {raw}"));
    let code = head
        .split(' ')
        .nth(1)
        .and_then(|c| c.parse().ok())
        .unwrap_or_else(|| panic!("bad status line: {head}"));
    let ctype = head
        .lines()
        .find_map(|l| {
            let (k, v) = l.split_once(':')?;
            k.eq_ignore_ascii_case("content-type")
                .then(|| v.trim().to_string())
        })
        .unwrap_or_default();
    (code, ctype, body.to_string())
}

/// Sample lines of a Prometheus text exposition: "name{labels}" → value.
fn parse_metrics(text: &str) -> HashMap<String, f64> {
    let mut out = HashMap::new();
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let (key, v) = line
            .rsplit_once(' ')
            .unwrap_or_else(|| panic!("metric line without a value: {line}"));
        let v: f64 = match v {
            "NaN" => f64::NAN,
            "+Inf" => f64::INFINITY,
            "-Inf" => f64::NEG_INFINITY,
            v => v
                .parse()
                .unwrap_or_else(|_| panic!("metric value not a number: {line}")),
        };
        out.insert(key.to_string(), v);
    }
    out
}

fn metric(m: &HashMap<String, f64>, name: &str) -> f64 {
    let key = format!("{name}{{algo=\"ddpg\",scenario=\"network-a\"}}");
    *m.get(&key)
        .unwrap_or_else(|| panic!("no sample {key} in /metrics: {m:?}"))
}

/// The element with `id="ID"`: its opening tag and everything up to its closing `</tag>`.
fn element<'a>(dom: &'a str, tag: &str, id: &str) -> &'a str {
    let start = dom
        .find(&format!("id=\"{id}\""))
        .and_then(|i| dom[..i].rfind(&format!("<{tag}")))
        .unwrap_or_else(|| panic!("no <{tag} id=\"{id}\"> in the dashboard's DOM:\n{dom}"));
    let end = dom[start..]
        .find(&format!("</{tag}>"))
        .map(|e| start + e)
        .unwrap_or(dom.len());
    &dom[start..end]
}

fn rendered(el: &str) -> u64 {
    let open = &el[..el.find('>').unwrap_or(el.len())];
    open.split("data-rendered=\"")
        .nth(1)
        .and_then(|r| r.split('"').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no data-rendered count on {open}"))
}

#[test]
fn metrics_match_the_status_and_the_dashboard_draws_every_chart() {
    // The token protects gRPC; the HTTP side must work without it and never show it.
    std::env::set_var("GREENWAVE_TOKEN", TOKEN);
    let dir = tempfile::tempdir().unwrap();
    let state = dir.path().join("state");
    let (learner, http) = start_learner_with_metrics(&state);
    let url = learner.url();
    let mut worker = start_worker(&url, "w1", dir.path().join("w1.log"));
    wait_for(&url, T, "four episodes, two of them evaluations", |s| {
        u(s, "episodes_completed") >= 4
            && u(s, "evaluations_completed") >= 2
            && u(s, "learner_steps") > 0
    });
    // Without a worker the counters settle (updates stop at their bound),
    // so /metrics and the status can be compared value for value.
    worker.kill9();
    let mut prev = status(&url).expect("status");
    let settled = loop {
        std::thread::sleep(Duration::from_millis(700));
        let s = status(&url).expect("status");
        if s["learner_steps"] == prev["learner_steps"]
            && s["policy_version"] == prev["policy_version"]
        {
            break s;
        }
        prev = s;
    };

    let (code, ctype, text) = get(&http, "/metrics");
    assert_eq!(code, 200, "{text}");
    assert!(ctype.starts_with("text/plain"), "{ctype}");
    assert!(!text.contains(TOKEN), "/metrics shows the token");
    for name in [
        "greenwave_episodes_completed_total",
        "greenwave_learner_updates_total",
        "greenwave_transitions_received_total",
        "greenwave_replay_size",
        "greenwave_worker_policy_lag",
        "greenwave_transitions_per_second",
    ] {
        assert!(
            text.contains(&format!("# HELP {name} ")),
            "no HELP for {name}"
        );
        assert!(
            text.contains(&format!("# TYPE {name} ")),
            "no TYPE for {name}"
        );
    }
    let m = parse_metrics(&text);
    for (name, key) in [
        ("greenwave_episodes_completed_total", "episodes_completed"),
        (
            "greenwave_evaluations_completed_total",
            "evaluations_completed",
        ),
        ("greenwave_learner_updates_total", "learner_steps"),
        (
            "greenwave_transitions_received_total",
            "transitions_received",
        ),
        (
            "greenwave_transitions_rejected_total",
            "transitions_rejected",
        ),
        ("greenwave_requests_rejected_total", "requests_rejected"),
        ("greenwave_unauthenticated_total", "unauthenticated"),
        ("greenwave_replay_size", "replay_size"),
        ("greenwave_policy_version", "policy_version"),
    ] {
        assert_eq!(
            metric(&m, name),
            u(&settled, key) as f64,
            "{name} against status {key}: {settled}"
        );
    }
    for (name, key) in [
        ("greenwave_gamma", "gamma"),
        ("greenwave_actor_grad_norm", "actor_grad_norm"),
        (
            "greenwave_recent_delay_change_pct",
            "recent_delay_change_pct",
        ),
        ("greenwave_recent_avg_reward", "recent_avg_reward"),
    ] {
        let want = settled[key].as_f64().unwrap();
        let got = metric(&m, name);
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{name} {got} against status {key} {want}"
        );
    }
    assert!(
        metric(&m, "greenwave_actor_grad_norm") > 0.0,
        "DDPG has updated"
    );
    let w = worker_named(&settled, "w1").expect("w1 in the status");
    let labels = format!("{{worker=\"{}\",name=\"w1\"}}", w["id"]);
    assert_eq!(
        m[&format!("greenwave_worker_policy_lag{labels}")],
        w["policy_lag"].as_u64().unwrap() as f64
    );
    assert!(m[&format!("greenwave_worker_last_seen_seconds{labels}")] >= 0.0);
    assert_eq!(
        m[&format!("greenwave_worker_episodes_total{labels}")],
        w["episodes"].as_u64().unwrap() as f64
    );
    let rate = metric(&m, "greenwave_transitions_per_second");
    assert!(rate.is_finite() && rate >= 0.0, "{rate}");

    let (code, ctype, body) = get(&http, "/api/status");
    assert_eq!(code, 200);
    assert!(ctype.starts_with("application/json"), "{ctype}");
    let api: serde_json::Value = serde_json::from_str(&body).unwrap();
    for key in [
        "episodes_completed",
        "transitions_received",
        "learner_steps",
        "policy_version",
    ] {
        assert_eq!(api[key], settled[key], "/api/status {key}: {api}");
    }
    assert_eq!(api["workers"][0]["name"], "w1");

    let (code, _, body) = get(&http, "/api/episodes");
    assert_eq!(code, 200);
    let eps: serde_json::Value = serde_json::from_str(&body).unwrap();
    let n = u(&settled, "episodes_completed");
    assert_eq!(eps["total"], n, "{eps}");
    assert_eq!(eps["episodes"].as_array().unwrap().len() as u64, n);
    let (_, _, body) = get(&http, &format!("/api/episodes?from={}", n - 1));
    let tail: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert_eq!(tail["first"], n - 1);
    assert_eq!(tail["episodes"].as_array().unwrap().len(), 1);
    let (code, _, body) = get(&http, "/api/episodes?from=x");
    assert_eq!(code, 400, "{body}");
    assert!(body.contains("from=x"), "{body}");
    let (code, _, page) = get(&http, "/");
    assert_eq!(code, 200);
    // The SVG namespace is a name, not a fetch.
    let page = page.replace("http://www.w3.org/2000/svg", "");
    assert!(
        !page.contains("http://") && !page.contains("https://") && !page.contains("src=\"//"),
        "the dashboard is self-contained"
    );

    let Some(chromium) = chromium_or_skip() else {
        return;
    };
    // Five virtual seconds let the page's script poll and draw.
    let dom = dump_dom(
        &chromium,
        &format!("http://{http}/"),
        &dir.path().join("chromium-profile"),
        Some(5000),
    );
    for chart in CHARTS {
        let svg = element(&dom, "svg", &format!("chart-{chart}"));
        assert!(rendered(svg) > 0, "chart {chart} drew no points: {svg}");
        let paths = svg.matches("<path").count();
        // The axis is one path; every series drawn is another.
        assert!(paths >= 2, "chart {chart} has {paths} paths: {svg}");
    }
    let reward = element(&dom, "svg", "chart-reward");
    assert!(
        reward.contains("class=\"evaluation\"") && reward.contains("class=\"explore\""),
        "the reward chart shows both kinds of episode: {reward}"
    );
    assert_eq!(
        rendered(element(&dom, "svg", "chart-gamma")),
        n,
        "one gamma point per episode"
    );
    let table = element(&dom, "table", "workers");
    assert_eq!(rendered(table), 1, "{table}");
    assert!(
        table.contains(&format!("data-worker-id=\"{}\"", w["id"])) && table.contains(">w1<"),
        "the worker table has w1's row: {table}"
    );
    assert!(!dom.contains(TOKEN));
}
