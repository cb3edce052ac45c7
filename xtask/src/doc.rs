//! A minimal document model rendered both as Markdown and as self-contained HTML (SVG
//! plots inlined), so the two report files always say the same thing.

/// One block of the report.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A heading of level 1–3.
    Heading(u8, String),
    /// A paragraph (inline `code` in backticks is kept as is in Markdown, `<code>` in HTML).
    Paragraph(String),
    /// A bulleted list.
    List(Vec<String>),
    /// A table: header cells, then rows.
    Table(Vec<String>, Vec<Vec<String>>),
    /// A plot: SVG file name (in the report folder) and its caption.
    Plot(String, String),
}

/// Markdown of the blocks.
pub fn to_markdown(blocks: &[Block]) -> String {
    let mut out = String::new();
    for b in blocks {
        match b {
            Block::Heading(level, text) => {
                out.push_str(&"#".repeat(usize::from(*level)));
                out.push(' ');
                out.push_str(text);
                out.push_str("\n\n");
            }
            Block::Paragraph(text) => {
                out.push_str(text);
                out.push_str("\n\n");
            }
            Block::List(items) => {
                for item in items {
                    out.push_str("- ");
                    out.push_str(item);
                    out.push('\n');
                }
                out.push('\n');
            }
            Block::Table(header, rows) => {
                // A `|` inside a cell would end it: escape it (GFM also inside code spans).
                let line = |cells: &[String]| {
                    let cells: Vec<String> = cells.iter().map(|c| c.replace('|', "\\|")).collect();
                    format!("| {} |\n", cells.join(" | "))
                };
                out.push_str(&line(header));
                out.push_str(&format!("|{}\n", "---|".repeat(header.len())));
                for row in rows {
                    out.push_str(&line(row));
                }
                out.push('\n');
            }
            Block::Plot(file, caption) => {
                out.push_str(&format!("![{caption}]({file})\n\n*{caption}*\n\n"));
            }
        }
    }
    out
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Escapes HTML and turns `code` spans and **bold** into their tags.
fn inline(text: &str) -> String {
    let escaped = escape(text);
    let mut out = String::new();
    let mut code = false;
    for (k, part) in escaped.split('`').enumerate() {
        if k > 0 {
            out.push_str(if code { "</code>" } else { "<code>" });
            code = !code;
        }
        out.push_str(part);
    }
    let mut bolded = String::new();
    for (k, part) in out.split("**").enumerate() {
        if k > 0 {
            bolded.push_str(if k % 2 == 1 { "<strong>" } else { "</strong>" });
        }
        bolded.push_str(part);
    }
    bolded
}

/// A self-contained HTML page of the blocks; `svg(file)` returns the SVG text of a plot
/// (inlined), or `None` to link it with `<img>` instead.
pub fn to_html(title: &str, blocks: &[Block], svg: impl Fn(&str) -> Option<String>) -> String {
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}}\
         table{{border-collapse:collapse;margin:1em 0}}td,th{{border:1px solid #999;padding:.2em .5em;text-align:right}}\
         th{{background:#eee}}td:first-child,th:first-child{{text-align:left}}figure{{margin:1em 0}}\
         code{{background:#f4f4f4}}</style>\n</head>\n<body>\n",
        escape(title)
    );
    for b in blocks {
        match b {
            Block::Heading(level, text) => {
                out.push_str(&format!("<h{level}>{}</h{level}>\n", inline(text)));
            }
            Block::Paragraph(text) => out.push_str(&format!("<p>{}</p>\n", inline(text))),
            Block::List(items) => {
                out.push_str("<ul>\n");
                for item in items {
                    out.push_str(&format!("<li>{}</li>\n", inline(item)));
                }
                out.push_str("</ul>\n");
            }
            Block::Table(header, rows) => {
                out.push_str("<table>\n<tr>");
                for h in header {
                    out.push_str(&format!("<th>{}</th>", inline(h)));
                }
                out.push_str("</tr>\n");
                for row in rows {
                    out.push_str("<tr>");
                    for c in row {
                        out.push_str(&format!("<td>{}</td>", inline(c)));
                    }
                    out.push_str("</tr>\n");
                }
                out.push_str("</table>\n");
            }
            Block::Plot(file, caption) => {
                out.push_str("<figure>\n");
                match svg(file) {
                    Some(text) => {
                        // Drop an XML declaration, which is not allowed inside HTML.
                        let body = text.find("<svg").map_or(text.as_str(), |i| &text[i..]);
                        out.push_str(body);
                    }
                    None => out.push_str(&format!(
                        "<img src=\"{}\" alt=\"{}\">",
                        escape(file),
                        escape(caption)
                    )),
                }
                out.push_str(&format!(
                    "\n<figcaption>{}</figcaption>\n</figure>\n",
                    inline(caption)
                ));
            }
        }
    }
    out.push_str("</body>\n</html>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_renderings_carry_every_block() {
        let blocks = vec![
            Block::Heading(1, "Title".into()),
            Block::Paragraph("ratio `dq` : **2 < 3**".into()),
            Block::Table(
                vec!["a".into(), "b".into()],
                vec![
                    vec!["1".into(), "2".into()],
                    vec!["|x|".into(), "`[R | t]`".into()],
                ],
            ),
            Block::Plot("p.svg".into(), "a plot".into()),
        ];
        let md = to_markdown(&blocks);
        assert!(md.contains("# Title") && md.contains("| 1 | 2 |") && md.contains("](p.svg)"));
        assert!(md.contains("| \\|x\\| | `[R \\| t]` |"), "{md}");
        let html = to_html("t", &blocks, |_| {
            Some("<?xml version=\"1.0\"?>\n<svg></svg>".into())
        });
        assert!(html.contains("<code>dq</code>") && html.contains("<strong>2 &lt; 3</strong>"));
        assert!(html.contains("<svg></svg>") && !html.contains("<?xml"));
        let linked = to_html("t", &blocks, |_| None);
        assert!(linked.contains("<img src=\"p.svg\""));
    }
}
