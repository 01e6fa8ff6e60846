//! report.html: one self-contained page (figures inlined as base64 PNG,
//! styles inline, no script, no external URL), readable offline or mailed.

use anyhow::{Context, Result};
use base64::Engine;

use super::figures::Drawn;
use super::summary::{table_cells, AlgoSummary, MEASURES};
use super::{ReportOptions, Run};

/// Escapes text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

const STYLE: &str = "
body { font-family: sans-serif; margin: 2em auto; max-width: 1000px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 2em; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
figure { margin: 1.5em 0; } figure img { width: 100%; max-width: 960px; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; margin-top: 0.4em; }
p.note { font-size: 0.85em; color: #555; }
";

pub fn page(
    runs: &[Run],
    summaries: &[AlgoSummary],
    figures: &[Drawn],
    opts: &ReportOptions,
) -> Result<String> {
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str(&format!("<title>{}</title>\n", escape(&opts.title)));
    h.push_str(&format!("<style>{STYLE}</style>\n</head>\n<body>\n"));
    h.push_str(&format!("<h1>{}</h1>\n", escape(&opts.title)));
    let episodes: usize = runs.iter().map(|r| r.episodes.len()).sum();
    h.push_str(&format!(
        "<p>{} trials of {} algorithms, {} episodes in all.</p>\n",
        runs.len(),
        summaries.len(),
        episodes
    ));

    h.push_str("<h2>Summary</h2>\n<table id=\"summary\">\n<tr>");
    let (head, rows) = table_cells(summaries);
    for c in head {
        h.push_str(&format!("<th>{}</th>", escape(c)));
    }
    h.push_str("</tr>\n");
    for r in rows {
        h.push_str("<tr>");
        for c in r {
            h.push_str(&format!("<td>{}</td>", escape(&c)));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
    h.push_str(&format!(
        "<p class=\"note\">Window: the last {:.0} % of each trial's episodes. {}</p>\n",
        opts.last_fraction * 100.0,
        escape(MEASURES)
    ));

    h.push_str("<h2>Figures</h2>\n");
    for f in figures {
        let png = std::fs::read(&f.png).with_context(|| format!("reading {}", f.png.display()))?;
        let data = base64::engine::general_purpose::STANDARD.encode(png);
        let svg_name = f
            .svg
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        h.push_str(&format!(
            "<figure id=\"fig-{id}\">\n<img class=\"figure\" alt=\"{title}\" src=\"data:image/png;base64,{data}\">\n\
             <figcaption><b>{title}.</b> {caption} (Vector version: {svg} beside this page.)</figcaption>\n</figure>\n",
            id = f.id,
            title = escape(&f.title),
            caption = escape(&f.caption),
            svg = escape(&svg_name),
        ));
    }

    h.push_str("<h2>Trials</h2>\n<table id=\"runs\">\n<tr><th>algorithm</th><th>repeat</th><th>seed</th><th>episodes</th><th>evaluations</th><th>state directory</th></tr>\n");
    for r in runs {
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&r.algo),
            r.repeat,
            r.seed.map(|s| s.to_string()).unwrap_or_else(|| "?".into()),
            r.episodes.len(),
            r.episodes.iter().filter(|e| !e.explore).count(),
            escape(&r.dir.display().to_string())
        ));
    }
    h.push_str("</table>\n</body>\n</html>\n");
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escape_neutralises_markup() {
        assert_eq!(
            escape("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;"
        );
    }
}
