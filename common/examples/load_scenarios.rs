//! Times `scenario::load` on every scenario folder under a directory (default:
//! the RESCO cache), against the time to merely read the same files' bytes.
//!
//! cargo run --release -p greenwave-common --example load_scenarios -- [DIR] [REPEATS]

use std::path::PathBuf;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let root = args.next().map(PathBuf::from).unwrap_or_else(|| {
        std::env::var_os("GREENWAVE_CACHE")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache/greenwave")))
            .unwrap_or_default()
            .join("resco")
    });
    let repeats: u32 = args.next().and_then(|r| r.parse().ok()).unwrap_or(5);
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("{}: {e}", root.display()))
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    println!(
        "{:<14} {:>9} {:>11} {:>10} {:>7}",
        "scenario", "MB", "load ms", "read ms", "ratio"
    );
    for dir in dirs {
        let s = common::scenario::load(&dir).unwrap_or_else(|e| panic!("{e}"));
        let files: Vec<PathBuf> = s.files().iter().map(|f| dir.join(f)).collect();
        let bytes: u64 = files
            .iter()
            .map(|f| std::fs::metadata(f).map_or(0, |m| m.len()))
            .sum();
        let t = Instant::now();
        for _ in 0..repeats {
            std::hint::black_box(common::scenario::load(&dir).unwrap());
        }
        let load = t.elapsed().as_secs_f64() * 1e3 / repeats as f64;
        let t = Instant::now();
        for _ in 0..repeats {
            for f in &files {
                std::hint::black_box(std::fs::read_to_string(f).unwrap());
            }
        }
        let read = t.elapsed().as_secs_f64() * 1e3 / repeats as f64;
        println!(
            "{:<14} {:>9.2} {:>11.1} {:>10.2} {:>7.0}",
            s.config.name,
            bytes as f64 / 1e6,
            load,
            read,
            load / read
        );
    }
}
