//! Where each key of a TOML file stands: dotted paths to lines and raw
//! values, so errors can name the file, line, field and value.

use std::ops::Range;

use toml_edit::{Document, Item, Table, Value};

/// One key of the file: its dotted path, the span of the key and of its
/// value, and the value as written.
#[derive(Debug, Clone)]
struct Entry {
    path: String,
    key_span: Range<usize>,
    item_span: Range<usize>,
    raw: String,
}

/// Index of a TOML text's keys by dotted path.
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    text: String,
    line_starts: Vec<usize>,
    entries: Vec<Entry>,
}

impl SourceMap {
    /// Index `text`; a text that does not parse as TOML gives an empty map
    /// (its syntax error carries its own position).
    pub fn new(text: &str) -> Self {
        let line_starts = std::iter::once(0).chain(text.match_indices('\n').map(|(i, _)| i + 1)).collect();
        let mut entries = Vec::new();
        if let Ok(doc) = Document::parse(text.to_string()) {
            collect_table(doc.as_table(), "", text, &mut entries);
        }
        SourceMap { text: text.to_string(), line_starts, entries }
    }

    /// 1-based line of a byte offset.
    pub fn line_of(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&start| start <= offset).max(1)
    }

    /// The deepest key whose key or value span contains `span`.
    pub fn path_at(&self, span: &Range<usize>) -> Option<String> {
        self.entries
            .iter()
            .filter(|e| {
                let in_item = e.item_span.start <= span.start && span.end <= e.item_span.end.max(e.item_span.start + 1);
                let in_key = e.key_span.start <= span.start && span.start < e.key_span.end.max(e.key_span.start + 1);
                in_item || in_key
            })
            .max_by_key(|e| e.path.len())
            .map(|e| e.path.clone())
    }

    /// 1-based line of the key at `path`, or of its nearest ancestor present
    /// in the file.
    pub fn line_of_path(&self, path: &str) -> Option<usize> {
        let mut p = path;
        loop {
            if let Some(e) = self.entries.iter().find(|e| e.path == p) {
                return Some(self.line_of(e.key_span.start));
            }
            // An array element (`rates[1]`) stands on its array's line.
            p = match p.strip_suffix(']').and_then(|q| q.rfind('[')) {
                Some(i) => &p[..i],
                None => &p[..p.rfind('.')?],
            };
        }
    }

    /// The text of 1-based `line`, trimmed (empty past the end).
    pub fn line_text(&self, line: usize) -> &str {
        let Some(&start) = self.line_starts.get(line.saturating_sub(1)) else { return "" };
        let end = self.line_starts.get(line).map_or(self.text.len(), |&e| e);
        self.text[start..end].trim()
    }

    /// The value at `path` as written in the file.
    pub fn raw_value(&self, path: &str) -> Option<&str> {
        self.entries.iter().find(|e| e.path == path).map(|e| e.raw.as_str())
    }
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() { key.to_string() } else { format!("{prefix}.{key}") }
}

fn collect_table(table: &Table, prefix: &str, text: &str, out: &mut Vec<Entry>) {
    for (name, _) in table.iter() {
        let Some((key, item)) = table.get_key_value(name) else { continue };
        let path = join(prefix, name);
        let key_span = key.span().unwrap_or(0..0);
        match item {
            Item::Table(sub) => {
                let span = sub.span().unwrap_or(key_span.clone());
                out.push(Entry { path: path.clone(), key_span, item_span: span, raw: String::new() });
                collect_table(sub, &path, text, out);
            }
            Item::Value(value) => collect_value(value, path, key_span, text, out),
            Item::ArrayOfTables(array) => {
                for (i, sub) in array.iter().enumerate() {
                    collect_table(sub, &format!("{path}[{i}]"), text, out);
                }
            }
            Item::None => {}
        }
    }
}

fn collect_value(value: &Value, path: String, key_span: Range<usize>, text: &str, out: &mut Vec<Entry>) {
    let item_span = value.span().unwrap_or(key_span.clone());
    let raw = text.get(item_span.clone()).unwrap_or("").trim().to_string();
    out.push(Entry { path: path.clone(), key_span, item_span, raw });
    if let Value::InlineTable(inline) = value {
        for (name, _) in inline.iter() {
            if let (Some((key, _)), Some(sub)) = (inline.get_key_value(name), inline.get(name)) {
                let key_span = key.span().unwrap_or(0..0);
                collect_value(sub, join(&path, name), key_span, text, out);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "# comment\n[mass]\ntotal = \"208 kg\"\nunsprung = { total = \"43 kg\", x = 1 }\n\n[front.suspension.corner]\nspring = 20\n";

    #[test]
    fn finds_lines_of_nested_keys() {
        let map = SourceMap::new(TEXT);
        assert_eq!(map.line_of_path("mass.total"), Some(3));
        assert_eq!(map.line_of_path("mass.unsprung.x"), Some(4));
        assert_eq!(map.line_of_path("front.suspension.corner.spring"), Some(7));
        // A key absent from the file falls back to its table.
        assert_eq!(map.line_of_path("front.suspension.corner.damper"), Some(6));
        assert_eq!(map.raw_value("mass.total"), Some("\"208 kg\""));
        // An array element stands on its array's line.
        assert_eq!(map.line_of_path("front.suspension.corner.spring[1]"), Some(7));
    }

    #[test]
    fn maps_a_value_span_back_to_its_path() {
        let map = SourceMap::new(TEXT);
        let at = TEXT.find("\"43 kg\"").unwrap();
        assert_eq!(map.path_at(&(at..at + 7)).as_deref(), Some("mass.unsprung.total"));
    }
}
