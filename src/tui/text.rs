//! Fitting text into a width: long paths are shortened from the left (the
//! file name is what matters), other text from the right, both marked `…`.

/// `text` in at most `width` characters, its start replaced by `…` when
/// it is longer: `…/setups/fsae_2022.toml`.
pub fn shorten_left(text: &str, width: usize) -> String {
    let len = text.chars().count();
    if len <= width {
        return text.to_string();
    }
    if width == 0 {
        return String::new();
    }
    let keep: String = text.chars().skip(len - (width - 1)).collect();
    format!("…{keep}")
}

/// `text` in at most `width` characters, its end replaced by `…` when it
/// is longer.
pub fn shorten_right(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        return text.to_string();
    }
    if width == 0 {
        return String::new();
    }
    let keep: String = text.chars().take(width - 1).collect();
    format!("{keep}…")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_keep_their_file_name() {
        let path = "/home/user/cars/2026/setups/fsae_2022.toml";
        assert_eq!(shorten_left(path, 100), path);
        let short = shorten_left(path, 20);
        assert_eq!(short.chars().count(), 20);
        assert!(short.starts_with('…') && short.ends_with("/fsae_2022.toml"), "{short}");
        assert_eq!(shorten_right("abcdef", 4), "abc…");
        assert_eq!(shorten_right("abc", 3), "abc");
        assert_eq!(shorten_left("abc", 0), "");
    }
}

/// `text` broken at spaces into lines of at most `width` characters (a
/// word longer than `width` is cut into pieces).
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let mut word: Vec<char> = word.chars().collect();
        while word.len() > width {
            if !line.is_empty() {
                lines.push(std::mem::take(&mut line));
            }
            lines.push(word.drain(..width).collect());
        }
        let word: String = word.into_iter().collect();
        let need = if line.is_empty() { word.chars().count() } else { line.chars().count() + 1 + word.chars().count() };
        if need > width && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(&word);
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod wrap_tests {
    use super::wrap;

    #[test]
    fn wraps_at_spaces_and_keeps_every_word() {
        let text = "increase the selected value by one step (~2 %); plot tabs: step the selected parameter";
        let lines = wrap(text, 30);
        assert!(lines.iter().all(|l| l.chars().count() <= 30), "{lines:?}");
        assert_eq!(lines.join(" "), text, "nothing is lost");
        assert_eq!(wrap("abcdefgh", 3), ["abc", "def", "gh"]);
        assert_eq!(wrap("", 5), [""]);
    }
}
