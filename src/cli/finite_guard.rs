//! The last line of defence against silent nonsense: every byte a
//! subcommand writes to stdout passes through [`FiniteGuard`], which
//! refuses a line holding a NaN or an infinite number (`NaN`, `inf`,
//! `-inf`, `infinity` as a word of its own) instead of printing it.
//!
//! Inputs that would make such a number are refused where they are read,
//! with their bound (docs/cli.md, "Bounds"); a value that cannot be
//! computed for a valid input is printed as `-` (tables) or `null` (JSON).
//! A non-finite number reaching the output is therefore a bug in that
//! validation: the command stops with an internal error (exit 1) that
//! quotes the line, so the quantity is named, rather than print it.
//! Lines before it were already written (output streams).

use std::io::{self, Write};

/// A writer that passes whole lines through to `inner` after checking them.
pub struct FiniteGuard<'a> {
    inner: &'a mut dyn Write,
    /// Bytes of the line not yet ended.
    pending: Vec<u8>,
    /// Lines passed through so far.
    lines: usize,
}

impl<'a> FiniteGuard<'a> {
    /// Guard `inner`.
    pub fn new(inner: &'a mut dyn Write) -> Self {
        FiniteGuard { inner, pending: Vec::new(), lines: 0 }
    }

    fn check(&self, line: &[u8]) -> io::Result<()> {
        if has_non_finite_word(line) {
            let text = String::from_utf8_lossy(line);
            let text: String = text.trim().chars().take(200).collect();
            return Err(io::Error::other(format!(
                "output line {} holds a number that is not finite (NaN or infinite), which is not printed: `{text}`; \
                 its input should have been refused with its bound (please report this setup or file)",
                self.lines + 1
            )));
        }
        Ok(())
    }
}

/// True when `line` holds `nan`, `inf` or `infinity` (any case) as a word:
/// delimited by anything but letters, digits and `_` (so `info` and
/// `infinite` are words of their own, not matches), outside double quotes
/// and backticks (quoted text is text: a refusal quoting what the user
/// typed, `"nan" is not a number`, or a name in a JSON string).
pub fn has_non_finite_word(line: &[u8]) -> bool {
    let mut quote = None;
    let mut unquoted = Vec::with_capacity(line.len());
    for &b in line {
        match quote {
            Some(q) if b == q => quote = None,
            Some(_) => {}
            None if b == b'"' || b == b'`' => {
                quote = Some(b);
                unquoted.push(b' ');
            }
            None => unquoted.push(b),
        }
    }
    unquoted.split(|b| !(b.is_ascii_alphanumeric() || *b == b'_')).any(|w| {
        w.eq_ignore_ascii_case(b"nan") || w.eq_ignore_ascii_case(b"inf") || w.eq_ignore_ascii_case(b"infinity")
    })
}

impl Write for FiniteGuard<'_> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let Some(last_newline) = buf.iter().rposition(|b| *b == b'\n') else {
            self.pending.extend_from_slice(buf);
            return Ok(buf.len());
        };
        let (complete, rest) = buf.split_at(last_newline + 1);
        let mut first = true;
        for line in complete[..complete.len() - 1].split(|b| *b == b'\n') {
            if first && !self.pending.is_empty() {
                let mut joined = std::mem::take(&mut self.pending);
                joined.extend_from_slice(line);
                self.check(&joined)?;
                self.inner.write_all(&joined)?;
                self.inner.write_all(b"\n")?;
                self.lines += 1;
                first = false;
                continue;
            }
            first = false;
            self.check(line)?;
            self.inner.write_all(line)?;
            self.inner.write_all(b"\n")?;
            self.lines += 1;
        }
        self.pending.extend_from_slice(rest);
        Ok(buf.len())
    }

    /// Passes the unfinished line through too (checked), then flushes.
    fn flush(&mut self) -> io::Result<()> {
        if !self.pending.is_empty() {
            let line = std::mem::take(&mut self.pending);
            self.check(&line)?;
            self.inner.write_all(&line)?;
        }
        self.inner.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn through(chunks: &[&str]) -> (String, io::Result<()>) {
        let mut out = Vec::new();
        let result = {
            let mut guard = FiniteGuard::new(&mut out);
            chunks.iter().try_for_each(|c| guard.write_all(c.as_bytes())).and_then(|()| guard.flush())
        };
        (String::from_utf8(out).unwrap(), result)
    }

    /// Finite output passes byte for byte, however it is split into writes.
    #[test]
    fn finite_lines_pass_unchanged() {
        let (out, r) = through(&["a,b\n1.5,", "2\ninfo: infinite", " x\nlast"]);
        assert!(r.is_ok());
        assert_eq!(out, "a,b\n1.5,2\ninfo: infinite x\nlast");
    }

    /// A NaN or infinite number stops the output at its line, which the
    /// error quotes; the lines before it were written.
    #[test]
    fn a_non_finite_number_is_refused_naming_its_line() {
        for (chunks, word) in [
            (&["q [Hz]  1.0\nsprung frequency [Hz]  Na", "N\n"][..], "NaN"),
            (&["x,y\n1,-inf\n"][..], "-inf"),
            (&["1,2\n", "3,inf"][..], "inf"),
            (&["Infinity\n"][..], "Infinity"),
        ] {
            let (out, r) = through(chunks);
            let e = r.unwrap_err().to_string();
            assert!(e.contains("not finite") && e.contains(word), "{e}");
            assert!(!out.to_lowercase().contains("nan") && !out.contains("inf"), "{out}");
        }
        assert!(!has_non_finite_word(b"tyre info, finance, NaNo, inf_x"));
        // Quoted text is not a number: the TUI quoting what was typed.
        assert!(!has_non_finite_word(b"refused: \"nan\" is not a number with a unit (kept 100 N/mm)"));
        assert!(!has_non_finite_word(b"  \"name\": \"Inf racing\", `-inf` typed"));
        assert!(has_non_finite_word(b"\"fy\": NaN, \"name\": \"x\""));
    }
}
