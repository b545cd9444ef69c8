//! Template placeholders: `{name}` and `{name:04}` (zero-padded to width 4) in node paths,
//! input references and string params; `{{` and `}}` are literal braces. A string param that
//! is exactly one placeholder takes the variable's own type (`"{d}"` becomes the integer d).
use crate::engine::params::ParamValue;
use std::collections::BTreeMap;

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

/// Glob match where `*` matches any run of characters except `/` and `**` matches anything.
pub fn glob_match(pattern: &str, text: &str) -> bool {
    fn go(p: &[u8], t: &[u8]) -> bool {
        match p.first() {
            None => t.is_empty(),
            Some(b'*') if p.get(1) == Some(&b'*') => (0..=t.len()).any(|i| go(&p[2..], &t[i..])),
            Some(b'*') => {
                let mut i = 0;
                loop {
                    if go(&p[1..], &t[i..]) {
                        return true;
                    }
                    if i == t.len() || t[i] == b'/' {
                        return false;
                    }
                    i += 1;
                }
            }
            Some(c) => t.first() == Some(c) && go(&p[1..], &t[1..]),
        }
    }
    go(pattern.as_bytes(), text.as_bytes())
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
}
