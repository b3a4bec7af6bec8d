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

pub use crate::number_text::has_non_finite_word;

impl Write for FiniteGuard<'_> {
    /// Checks every line the write completes and passes them on in one
    /// write (a line-buffered stdout then makes one system call, not one a
    /// line); the unfinished rest waits for its newline.
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let Some(last_newline) = memchr::memrchr(b'\n', buf) else {
            self.pending.extend_from_slice(buf);
            return Ok(buf.len());
        };
        let (mut complete, rest) = buf.split_at(last_newline + 1);
        if !self.pending.is_empty() {
            // The first line ends what an earlier write began.
            let end = memchr::memchr(b'\n', complete).expect("complete ends in a newline");
            let mut joined = std::mem::take(&mut self.pending);
            joined.extend_from_slice(&complete[..=end]);
            self.check(&joined[..joined.len() - 1])?;
            self.inner.write_all(&joined)?;
            self.lines += 1;
            joined.clear();
            self.pending = joined;
            complete = &complete[end + 1..];
        }
        if memchr::memchr2(b'n', b'N', complete).is_none() {
            // No line of the block can hold one (see `has_non_finite_word`).
            self.lines += memchr::memchr_iter(b'\n', complete).count();
            self.inner.write_all(complete)?;
            self.pending.extend_from_slice(rest);
            return Ok(buf.len());
        }
        let mut start = 0;
        while start < complete.len() {
            let end = start + memchr::memchr(b'\n', &complete[start..]).expect("ends in a newline");
            if let Err(e) = self.check(&complete[start..end]) {
                // The lines before it are written; this one is not.
                self.inner.write_all(&complete[..start])?;
                return Err(e);
            }
            self.lines += 1;
            start = end + 1;
        }
        self.inner.write_all(complete)?;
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

    /// The one-pass scan against the plain definition (quoted spans
    /// blanked, split into words, each word compared), on random lines of
    /// the letters, quotes and delimiters that matter.
    #[test]
    fn the_scan_agrees_with_the_definition() {
        fn by_definition(line: &[u8]) -> bool {
            let mut quote = None;
            let mut unquoted = Vec::new();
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
            unquoted
                .split(|b| !(b.is_ascii_alphanumeric() || *b == b'_'))
                .any(|w| [&b"nan"[..], b"inf", b"infinity"].iter().any(|word| w.eq_ignore_ascii_case(word)))
        }
        use proptest::prelude::*;
        let alphabet = proptest::sample::select(b"nNaAiIfFtTyY\"`_1 ,.-e".to_vec());
        proptest!(ProptestConfig::with_cases(20_000), |(line in proptest::collection::vec(alphabet, 0..24))| {
            prop_assert_eq!(has_non_finite_word(&line), by_definition(&line), "{:?}", String::from_utf8_lossy(&line));
        });
    }

    /// A block of finite lines reaches the inner writer in one write (a
    /// line-buffered stdout: one system call), the unfinished line after it
    /// with the next newline.
    #[test]
    fn complete_lines_pass_in_one_write() {
        struct Counting(Vec<Vec<u8>>);
        impl Write for Counting {
            fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
                self.0.push(buf.to_vec());
                Ok(buf.len())
            }
            fn flush(&mut self) -> io::Result<()> {
                Ok(())
            }
        }
        let mut inner = Counting(Vec::new());
        {
            let mut guard = FiniteGuard::new(&mut inner);
            let block: String = (0..1000).map(|i| format!("{i},0.5,{}\n", i as f64 * 1.5)).collect();
            guard.write_all(format!("{block}12,3").as_bytes()).unwrap();
            guard.write_all(b"4\nlast").unwrap();
            guard.flush().unwrap();
        }
        assert_eq!(inner.0.len(), 3, "the block, the joined line, the last");
        assert_eq!(inner.0[1], b"12,34\n");
        assert_eq!(inner.0[2], b"last");
    }
}
