//! Where things are in a scene's RON text: a small walker that finds the
//! field at an offset (for syntax errors) and where each field was written
//! (for range errors).

use std::collections::HashMap;

use ron::error::Position;

/// The byte offset of a 1-based (line, column-in-chars) position, clamped
/// to the text.
pub(super) fn offset_of(src: &str, p: Position) -> usize {
    let (mut line, mut col) = (1, 1);
    for (i, c) in src.char_indices() {
        if line > p.line || (line == p.line && col >= p.col) {
            return i;
        }
        if c == '\n' {
            line += 1;
            col = 1;
        } else {
            col += 1;
        }
    }
    src.len()
}

/// The 1-based (line, column-in-chars) just after `bytes` (lossy UTF-8).
pub(super) fn line_col(bytes: &[u8]) -> (usize, usize) {
    let text = String::from_utf8_lossy(bytes);
    let line = 1 + text.matches('\n').count();
    let col = 1 + text.rsplit('\n').next().map_or(0, |l| l.chars().count());
    (line, col)
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Bracket {
    Paren,
    Seq,
    Map,
}

/// An open bracket while walking the text.
struct Frame {
    bracket: Bracket,
    /// The identifier before `(` (a struct name or an enum variant).
    name: Option<String>,
    /// The last `name:` seen at this level since the last comma.
    field: Option<String>,
    /// Commas seen at this level.
    index: usize,
    /// Whether a `name:` key was seen at this level (a struct, not a tuple).
    keyed: bool,
}

impl Frame {
    /// This frame's part of a path to the value being read in it.
    fn segment(&self) -> String {
        match (self.bracket, &self.field, self.name.as_deref()) {
            (Bracket::Seq, ..) => format!("[{}]", self.index),
            (Bracket::Map, ..) => String::new(),
            (Bracket::Paren, Some(field), _) => format!(".{field}"),
            // between a struct's fields
            (Bracket::Paren, None, _) if self.keyed => String::new(),
            // `Some(x)` is x
            (Bracket::Paren, None, Some("Some")) => String::new(),
            (Bracket::Paren, None, Some(name)) if self.index == 0 => format!(".{name}"),
            (Bracket::Paren, None, Some(name)) => format!(".{name}[{}]", self.index),
            (Bracket::Paren, None, None) if self.index == 0 => String::new(),
            (Bracket::Paren, None, None) => format!("[{}]", self.index),
        }
    }
}

/// A light walk over RON text that tracks the path of the value being read
/// (`ropes[1].a.pos[0]`): brackets, `name:`, commas, strings, comments. It
/// does not check the syntax (the parser did or will), and never panics.
pub(super) struct Walk {
    /// The path of the value at the stopping place.
    pub(super) value: String,
    /// The path of the innermost open bracket at the stopping place.
    pub(super) container: String,
    /// Where each value's path first starts, as (line, column).
    pub(super) places: HashMap<String, (usize, usize)>,
}

impl Walk {
    pub(super) fn run(src: &str, stop: Option<usize>) -> Self {
        let chars: Vec<(usize, char)> = src.char_indices().collect();
        let mut frames: Vec<Frame> = Vec::new();
        let mut places = HashMap::new();
        let mut pending = true;
        let mut pending_name: Option<String> = None;
        let (mut line, mut col) = (1usize, 1usize);
        let mut i = 0;
        let path = |frames: &[Frame]| -> String {
            let p: String = frames.iter().map(Frame::segment).collect();
            p.strip_prefix('.').map(str::to_string).unwrap_or(p)
        };
        // advance one char, keeping line and column
        let step = |i: &mut usize, line: &mut usize, col: &mut usize| {
            if chars[*i].1 == '\n' {
                *line += 1;
                *col = 1;
            } else {
                *col += 1;
            }
            *i += 1;
        };
        while i < chars.len() {
            let (at, c) = chars[i];
            if stop.is_some_and(|s| at >= s) {
                break;
            }
            let next = chars.get(i + 1).map(|x| x.1);
            // whitespace and comments
            if c.is_whitespace() {
                step(&mut i, &mut line, &mut col);
                continue;
            }
            if c == '/' && next == Some('/') {
                while i < chars.len() && chars[i].1 != '\n' {
                    step(&mut i, &mut line, &mut col);
                }
                continue;
            }
            if c == '/' && next == Some('*') {
                skip_block_comment(&chars, &mut i, &mut line, &mut col, step);
                continue;
            }
            // a value starts here: remember where its path first appears
            let starts_value = !matches!(c, ',' | ':' | ')' | ']' | '}');
            if starts_value && pending && !is_key(&chars, i) {
                let p = path(&frames);
                if !p.is_empty() {
                    places.entry(p).or_insert((line, col));
                }
                pending = false;
            }
            match c {
                '(' | '[' | '{' => {
                    let bracket = match c {
                        '(' => Bracket::Paren,
                        '[' => Bracket::Seq,
                        _ => Bracket::Map,
                    };
                    frames.push(Frame { bracket, name: pending_name.take(), field: None, index: 0, keyed: false });
                    pending = true;
                    step(&mut i, &mut line, &mut col);
                }
                ')' | ']' | '}' => {
                    frames.pop();
                    pending_name = None;
                    step(&mut i, &mut line, &mut col);
                }
                ',' => {
                    if let Some(f) = frames.last_mut() {
                        f.index += 1;
                        f.field = None;
                    }
                    pending = true;
                    step(&mut i, &mut line, &mut col);
                }
                ':' => {
                    pending = true;
                    step(&mut i, &mut line, &mut col);
                }
                '"' | '\'' => {
                    skip_quoted(&chars, &mut i, &mut line, &mut col, step);
                    pending_name = None;
                }
                c if c.is_alphanumeric() || c == '_' || c == '#' || c == '-' || c == '+' || c == '.' => {
                    let start = i;
                    while i < chars.len() && is_word(chars[i].1) {
                        step(&mut i, &mut line, &mut col);
                    }
                    let word: String = chars[start..i].iter().map(|x| x.1).collect();
                    // raw and byte strings: r"…", r#"…"#, b"…", br"…"
                    let raw =
                        matches!(word.as_str(), "r" | "b" | "br") || word.starts_with("r#") || word.starts_with("br#");
                    if raw && chars.get(i).is_some_and(|x| x.1 == '"' || x.1 == '\'') {
                        let hashes = word.chars().filter(|&h| h == '#').count();
                        skip_raw(&chars, &mut i, &mut line, &mut col, hashes, step);
                        continue;
                    }
                    let word = word.strip_prefix("r#").map(str::to_string).unwrap_or(word);
                    match next_significant(&chars, i) {
                        Some(':') => {
                            if let Some(f) = frames.last_mut() {
                                f.field = Some(word);
                                f.keyed = true;
                            }
                        }
                        Some('(') => pending_name = Some(word),
                        _ => pending_name = None,
                    }
                }
                _ => step(&mut i, &mut line, &mut col),
            }
        }
        let value = path(&frames);
        let container = path(&frames[..frames.len().saturating_sub(1)]);
        Self { value, container, places }
    }
}

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '#' | '-' | '+' | '.')
}

/// Whether the word at `i` is a `name:` key.
fn is_key(chars: &[(usize, char)], i: usize) -> bool {
    let mut j = i;
    if !chars.get(j).is_some_and(|x| x.1.is_alphabetic() || x.1 == '_') {
        return false;
    }
    while j < chars.len() && is_word(chars[j].1) {
        j += 1;
    }
    next_significant(chars, j) == Some(':')
}

/// The next char from `i` that is not whitespace or inside a comment.
fn next_significant(chars: &[(usize, char)], mut i: usize) -> Option<char> {
    while let Some(&(_, c)) = chars.get(i) {
        let next = chars.get(i + 1).map(|x| x.1);
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && next == Some('/') {
            while chars.get(i).is_some_and(|x| x.1 != '\n') {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let (mut l, mut k) = (0, 0);
            skip_block_comment(chars, &mut i, &mut l, &mut k, |i, _, _| *i += 1);
        } else {
            return Some(c);
        }
    }
    None
}

fn skip_block_comment(
    chars: &[(usize, char)],
    i: &mut usize,
    line: &mut usize,
    col: &mut usize,
    step: impl Fn(&mut usize, &mut usize, &mut usize),
) {
    // RON block comments nest
    let mut depth = 0usize;
    while *i < chars.len() {
        let c = chars[*i].1;
        let next = chars.get(*i + 1).map(|x| x.1);
        if c == '/' && next == Some('*') {
            depth += 1;
            step(i, line, col);
            step(i, line, col);
        } else if c == '*' && next == Some('/') {
            step(i, line, col);
            step(i, line, col);
            depth = depth.saturating_sub(1);
            if depth == 0 {
                return;
            }
        } else {
            step(i, line, col);
        }
    }
}

fn skip_quoted(
    chars: &[(usize, char)],
    i: &mut usize,
    line: &mut usize,
    col: &mut usize,
    step: impl Fn(&mut usize, &mut usize, &mut usize),
) {
    let quote = chars[*i].1;
    step(i, line, col);
    while *i < chars.len() {
        let c = chars[*i].1;
        step(i, line, col);
        if c == '\\' {
            if *i < chars.len() {
                step(i, line, col);
            }
        } else if c == quote {
            return;
        }
    }
}

fn skip_raw(
    chars: &[(usize, char)],
    i: &mut usize,
    line: &mut usize,
    col: &mut usize,
    hashes: usize,
    step: impl Fn(&mut usize, &mut usize, &mut usize),
) {
    if hashes == 0 {
        // b"…" / b'…' take escapes like a plain string; r"…" has none, but
        // skipping an escape there only matters for a backslash right
        // before the closing quote
        skip_quoted(chars, i, line, col, step);
        return;
    }
    step(i, line, col);
    while *i < chars.len() {
        let c = chars[*i].1;
        step(i, line, col);
        if c == '"' && (0..hashes).all(|k| chars.get(*i + k).is_some_and(|x| x.1 == '#')) {
            for _ in 0..hashes {
                step(i, line, col);
            }
            return;
        }
    }
}
