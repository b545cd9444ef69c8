//! Template placeholders: `{name}` and `{name:04}` (zero-padded to width 4) in node paths,
//! input references and string params; `{{` and `}}` are literal braces. A string param that
//! is exactly one placeholder takes the variable's own type (`"{d}"` becomes the integer d).
//! A width is at most [`MAX_WIDTH`].
//!
//! Globs ([`Glob`], [`glob_match`]) select nodes by path in `[[override]] match`, input
//! references and `dag run --force`: the whole path must match; `*` matches any run of
//! characters within one path component (it never crosses a `/`), `**` matches any run,
//! `/` included; every other character matches itself (no `?`, `[...]` or escapes).
//! Matching is linear in the path's length for a given pattern.
use crate::engine::params::ParamValue;
use std::collections::BTreeMap;

/// Largest `{name:WIDTH}` padding (a width in the millions or more is a typo, and Rust's
/// formatter panics past 65,535).
pub const MAX_WIDTH: usize = 255;

/// One fan-out instance: variable name -> value.
pub type Binding = BTreeMap<String, toml::Value>;

/// Substitutes placeholders; `Err` names the unknown variable or the bad spec.
pub fn interpolate(s: &str, b: &Binding) -> Result<String, String> {
    if !s.contains('{') && !s.contains('}') {
        return Ok(s.to_string());
    }
    let mut out = String::with_capacity(s.len() + 8);
    let mut chars = s.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        match c {
            '{' if matches!(chars.peek(), Some((_, '{'))) => {
                chars.next();
                out.push('{');
            }
            '}' if matches!(chars.peek(), Some((_, '}'))) => {
                chars.next();
                out.push('}');
            }
            '{' => {
                let rest = &s[i + 1..];
                let end = rest
                    .find('}')
                    .ok_or_else(|| format!("unclosed `{{` in `{s}`"))?;
                let spec = &rest[..end];
                for _ in 0..spec.chars().count() + 1 {
                    chars.next();
                }
                out.push_str(&render(spec, b, s)?);
            }
            '}' => return Err(format!("unmatched `}}` in `{s}`")),
            c => out.push(c),
        }
    }
    Ok(out)
}

fn render(spec: &str, b: &Binding, whole: &str) -> Result<String, String> {
    let (name, width) = match spec.split_once(':') {
        Some((n, w)) => {
            let w: usize = w
                .parse()
                .map_err(|_| format!("bad width `{w}` in `{{{spec}}}` of `{whole}`"))?;
            if w > MAX_WIDTH {
                return Err(format!(
                    "width {w} in `{{{spec}}}` of `{whole}` is too large (at most {MAX_WIDTH})"
                ));
            }
            (n, Some(w))
        }
        None => (spec, None),
    };
    let v = b.get(name).ok_or_else(|| {
        let known: Vec<&str> = b.keys().map(|k| k.as_str()).collect();
        format!(
            "unknown variable `{name}` in `{whole}` (this node fans out over: {})",
            if known.is_empty() {
                "nothing".to_string()
            } else {
                known.join(", ")
            }
        )
    })?;
    let text = match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Integer(i) => match width {
            Some(w) => format!("{i:0w$}"),
            None => i.to_string(),
        },
        other => other.to_string(),
    };
    Ok(match (width, v) {
        (Some(w), toml::Value::String(_)) => format!("{text:>w$}"),
        _ => text,
    })
}

/// Interpolates every string inside a TOML value; a lone placeholder keeps the var's type.
pub fn interpolate_value(v: &toml::Value, b: &Binding) -> Result<toml::Value, String> {
    Ok(match v {
        toml::Value::String(s) => {
            if let Some(name) = lone_placeholder(s) {
                match b.get(name) {
                    Some(val) => val.clone(),
                    None => toml::Value::String(interpolate(s, b)?),
                }
            } else {
                toml::Value::String(interpolate(s, b)?)
            }
        }
        toml::Value::Array(a) => toml::Value::Array(
            a.iter()
                .map(|x| interpolate_value(x, b))
                .collect::<Result<_, _>>()?,
        ),
        toml::Value::Table(t) => toml::Value::Table(
            t.iter()
                .map(|(k, x)| Ok((k.clone(), interpolate_value(x, b)?)))
                .collect::<Result<_, String>>()?,
        ),
        other => other.clone(),
    })
}

/// [`interpolate_value`] straight into a [`ParamValue`] (no intermediate TOML value).
pub fn interpolate_param(v: &toml::Value, b: &Binding) -> Result<ParamValue, String> {
    Ok(match v {
        toml::Value::String(s) => match lone_placeholder(s).and_then(|name| b.get(name)) {
            Some(val) => ParamValue::from_toml(val),
            None => ParamValue::Str(interpolate(s, b)?),
        },
        toml::Value::Array(a) => ParamValue::List(
            a.iter()
                .map(|x| interpolate_param(x, b))
                .collect::<Result<_, _>>()?,
        ),
        toml::Value::Table(t) => ParamValue::Table(
            t.iter()
                .map(|(k, x)| Ok((k.clone(), interpolate_param(x, b)?)))
                .collect::<Result<_, String>>()?,
        ),
        other => ParamValue::from_toml(other),
    })
}

fn lone_placeholder(s: &str) -> Option<&str> {
    let inner = s.strip_prefix('{')?.strip_suffix('}')?;
    (!inner.is_empty() && !inner.contains(['{', '}', ':'])).then_some(inner)
}

/// Glob match where `*` matches any run of characters except `/` and `**` matches anything
/// (see [`Glob`]).
pub fn glob_match(pattern: &str, text: &str) -> bool {
    Glob::new(pattern).matches(text)
}

/// A compiled glob over node paths, as `[[override]] match`, input references and
/// `dag run --force` use it:
///
/// - `*` matches any run of characters (the empty run too) **within one path component**:
///   it never crosses a `/` (`design-*/s1` matches `design-0007/s1`, not `design-0007/x/s1`);
/// - `**` matches any run of characters, `/` included (`design-**/s1` matches both);
///   a third `*` right after `**` is a `*` of its own (so `***` behaves like `**`);
/// - every other character matches itself; there is no `?`, `[...]` or escaping.
///
/// The whole path must match. Matching runs the pattern's automaton over the text once,
/// keeping the set of pattern positions reached: time O(pattern x text) whatever the stars
/// (a backtracking matcher takes exponential time on `**a**a...**b`).
#[derive(Debug, Clone)]
pub struct Glob {
    tokens: Vec<Tok>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Tok {
    Byte(u8),
    /// `*`: a run without `/`.
    Star,
    /// `**`: any run.
    AnyStar,
}

impl Glob {
    pub fn new(pattern: &str) -> Glob {
        let p = pattern.as_bytes();
        let mut tokens = Vec::with_capacity(p.len());
        let mut i = 0;
        while i < p.len() {
            if p[i] == b'*' && p.get(i + 1) == Some(&b'*') {
                tokens.push(Tok::AnyStar);
                i += 2;
            } else if p[i] == b'*' {
                tokens.push(Tok::Star);
                i += 1;
            } else {
                tokens.push(Tok::Byte(p[i]));
                i += 1;
            }
        }
        Glob { tokens }
    }

    /// Whether the whole of `text` matches.
    pub fn matches(&self, text: &str) -> bool {
        let n = self.tokens.len() + 1;
        if n <= 64 {
            let (mut a, mut b) = ([false; 64], [false; 64]);
            self.run(text.as_bytes(), &mut a[..n], &mut b[..n])
        } else {
            self.run(text.as_bytes(), &mut vec![false; n], &mut vec![false; n])
        }
    }

    /// `cur[j]`: the text read so far can leave the pattern at token `j`.
    fn run<'s>(&self, text: &[u8], mut cur: &'s mut [bool], mut next: &'s mut [bool]) -> bool {
        let t = &self.tokens;
        cur[0] = true;
        self.close(cur);
        for &c in text {
            next.fill(false);
            let mut any = false;
            for j in 0..t.len() {
                if !cur[j] {
                    continue;
                }
                match t[j] {
                    Tok::Byte(b) if b == c => {
                        next[j + 1] = true;
                        any = true;
                    }
                    Tok::Star if c != b'/' => {
                        next[j] = true;
                        any = true;
                    }
                    Tok::AnyStar => {
                        next[j] = true;
                        any = true;
                    }
                    _ => {}
                }
            }
            if !any {
                return false;
            }
            self.close(next);
            std::mem::swap(&mut cur, &mut next);
        }
        cur[t.len()]
    }

    /// A star may match the empty run: reaching it reaches the token after it.
    fn close(&self, s: &mut [bool]) {
        for (j, tok) in self.tokens.iter().enumerate() {
            if s[j] && matches!(tok, Tok::Star | Tok::AnyStar) {
                s[j + 1] = true;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_and_globs() {
        let mut b = Binding::new();
        b.insert("d".into(), toml::Value::Integer(7));
        b.insert("a".into(), toml::Value::String("aft".into()));
        assert_eq!(
            interpolate("design-{d:04}/{a}", &b).unwrap(),
            "design-0007/aft"
        );
        assert_eq!(interpolate("{{x}}", &b).unwrap(), "{x}");
        assert!(
            interpolate("{zz}", &b)
                .unwrap_err()
                .contains("unknown variable `zz`")
        );
        assert_eq!(
            interpolate_value(&toml::Value::String("{d}".into()), &b).unwrap(),
            toml::Value::Integer(7)
        );
        let t: toml::Table = toml::from_str("x = ['{d}', 'a{d:03}', { y = '{a}' }]").unwrap();
        let v = toml::Value::Table(t);
        assert_eq!(
            interpolate_param(&v, &b).unwrap(),
            ParamValue::from_toml(&interpolate_value(&v, &b).unwrap())
        );
        assert!(glob_match("seed-*", "seed-r1-e2"));
        assert!(!glob_match("design-*/booster", "design-0001/x/booster"));
        assert!(glob_match("design-**/booster", "design-0001/x/booster"));
        assert!(glob_match("design-0001/*", "design-0001/booster"));
        assert!(!glob_match("seed-*", "seeds"));
    }

    /// The backtracking matcher the automaton replaced: the reference semantics.
    fn reference(p: &[u8], t: &[u8]) -> bool {
        match p.first() {
            None => t.is_empty(),
            Some(b'*') if p.get(1) == Some(&b'*') => {
                (0..=t.len()).any(|i| reference(&p[2..], &t[i..]))
            }
            Some(b'*') => {
                let mut i = 0;
                loop {
                    if reference(&p[1..], &t[i..]) {
                        return true;
                    }
                    if i == t.len() || t[i] == b'/' {
                        return false;
                    }
                    i += 1;
                }
            }
            Some(c) => t.first() == Some(c) && reference(&p[1..], &t[1..]),
        }
    }

    proptest::proptest! {
        #[test]
        fn glob_agrees_with_the_backtracking_reference(
            p in "[ab/*]{0,10}",
            t in "[ab/]{0,12}",
        ) {
            proptest::prop_assert_eq!(glob_match(&p, &t), reference(p.as_bytes(), t.as_bytes()));
        }
    }

    #[test]
    fn glob_is_linear_on_many_double_stars() {
        let p = format!("{}**b", "**a".repeat(14));
        let t = "a".repeat(40);
        let start = std::time::Instant::now();
        assert!(!glob_match(&p, &t));
        assert!(glob_match(&p, &format!("{t}b")));
        assert!(start.elapsed() < std::time::Duration::from_secs(1));
    }

    #[test]
    fn huge_width_is_an_error_not_a_panic() {
        let mut b = Binding::new();
        b.insert("d".into(), toml::Value::Integer(7));
        let e = interpolate("n{d:1000000000}", &b).unwrap_err();
        assert!(e.contains("is too large (at most 255)"), "{e}");
        assert_eq!(interpolate("n{d:255}", &b).unwrap().len(), 256);
    }
}
