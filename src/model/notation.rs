//! The paper's text notation for assemblies (Sec. III-B), with chainsight's extensions.
//!
//! ```text
//! chain    := module ( "-" chain | branch+ )?
//! branch   := "[" ( port ":" )? chain "]"
//! module   := code "'"? angle? serial?
//! code     := letters and "_"            e.g. T, t, A, Hub
//! angle    := digits | "(" "-"? digits ")"  degrees; absent means 0 (the base has none)
//! serial   := "{" any characters but "}" "}"
//! ```
//!
//! `I-T0-T0-A-i0-t180-g90` is the paper's manipulator; `T'` is an inverted install;
//! `L'(-90)` a negative angle. Extensions: `T0{T-002}` names the serial of a module, and a
//! module with several children lists each as a branch, `H0[a:T0-g0][b:t90-g0]`, where the
//! optional `a:` names the parent's output port (by default the next free one).
//!
//! Written by hand rather than with a parser crate: the grammar is tiny and the errors must
//! point at the character where the string goes wrong.

use serde::{Deserialize, Serialize};

use crate::catalog::normalize_degrees;

/// How a module hangs off its parent.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mount {
    /// Index of the parent in `Assembly::modules`; always earlier than the child.
    pub parent: usize,
    /// The parent's output port; `None` takes the parent's next free port.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub port: Option<String>,
    /// Connection angle in degrees, canonical in (−180, 180].
    #[serde(default)]
    pub angle: i32,
}

/// One module of an assembly, as written.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssemblyModule {
    #[serde(rename = "type")]
    pub code: String,
    #[serde(default)]
    pub inverted: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub serial: Option<String>,
    /// `None` for the base module only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mount: Option<Mount>,
}

/// A tree of modules, base first, in the order the notation writes them (depth first,
/// branches before the `-` continuation).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Assembly {
    pub modules: Vec<AssemblyModule>,
}

/// A string that is not in the notation, and where it goes wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("at character {position}: {message}")]
pub struct ParseError {
    /// Character offset, counted from 0.
    pub position: usize,
    pub message: String,
}

/// A parsed string: the assembly and the character offset where each module starts.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Parsed {
    pub assembly: Assembly,
    pub offsets: Vec<usize>,
}

/// The most modules any assembly may have, whatever the service's setting: the parser and
/// the printer recurse once per module, and this keeps them far inside a thread's stack.
pub const MAX_MODULES: usize = 1000;

/// The quote marks accepted for an inverted install: ASCII and the typographic one the paper
/// prints.
fn is_quote(c: char) -> bool {
    matches!(c, '\'' | '’' | '′')
}

struct Parser {
    chars: Vec<char>,
    pos: usize,
    modules: Vec<AssemblyModule>,
    offsets: Vec<usize>,
    max_modules: usize,
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn error<T>(&self, message: impl Into<String>) -> Result<T, ParseError> {
        Err(ParseError {
            position: self.pos,
            message: message.into(),
        })
    }

    fn expect(&mut self, c: char) -> Result<(), ParseError> {
        match self.peek() {
            Some(found) if found == c => {
                self.pos += 1;
                Ok(())
            }
            Some(found) => self.error(format!("expected `{c}`, found `{found}`")),
            None => self.error(format!("expected `{c}`, found the end")),
        }
    }

    fn digits(&mut self) -> Result<i32, ParseError> {
        let start = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.pos += 1;
        }
        if start == self.pos {
            return self.error("expected the connection angle's digits");
        }
        let text: String = self.chars[start..self.pos].iter().collect();
        text.parse::<i32>().or_else(|_| {
            self.pos = start;
            self.error(format!("angle {text} is out of range"))
        })
    }

    /// Parses one module and everything that hangs below it.
    fn chain(&mut self, mount: Option<(usize, Option<String>)>) -> Result<(), ParseError> {
        let start = self.pos;
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        {
            self.pos += 1;
        }
        if start == self.pos {
            return match self.peek() {
                Some(c) => self.error(format!("expected a module type code, found `{c}`")),
                None => self.error("expected a module type code, found the end"),
            };
        }
        if self.modules.len() == self.max_modules {
            self.pos = start;
            return self.error(format!(
                "more than {} modules; the limit is {} modules per robot",
                self.max_modules, self.max_modules
            ));
        }
        let code: String = self.chars[start..self.pos].iter().collect();
        let inverted = self.peek().is_some_and(is_quote);
        if inverted {
            self.pos += 1;
        }
        let angle_at = self.pos;
        let angle = match self.peek() {
            Some(c) if c.is_ascii_digit() => Some(self.digits()?),
            Some('(') => {
                self.pos += 1;
                let negative = self.peek() == Some('-');
                if negative {
                    self.pos += 1;
                }
                let value = self.digits()?;
                self.expect(')')?;
                Some(if negative { -value } else { value })
            }
            _ => None,
        };
        let serial = if self.peek() == Some('{') {
            self.pos += 1;
            let from = self.pos;
            while self.peek().is_some_and(|c| c != '}') {
                self.pos += 1;
            }
            let serial: String = self.chars[from..self.pos].iter().collect();
            self.expect('}')?;
            if serial.trim().is_empty() {
                self.pos = from;
                return self.error("an empty serial");
            }
            Some(serial)
        } else {
            None
        };
        let mount = match mount {
            Some((parent, port)) => Some(Mount {
                parent,
                port,
                angle: normalize_degrees(angle.unwrap_or(0)),
            }),
            None => {
                if angle.is_some() {
                    self.pos = angle_at;
                    return self.error("the base module has no connection angle");
                }
                None
            }
        };
        let index = self.modules.len();
        self.modules.push(AssemblyModule {
            code,
            inverted,
            serial,
            mount,
        });
        self.offsets.push(start);

        let mut branched = false;
        while self.peek() == Some('[') {
            self.pos += 1;
            branched = true;
            let port = self.port();
            self.chain(Some((index, port)))?;
            self.expect(']')?;
        }
        match self.peek() {
            Some('-') if !branched => {
                self.pos += 1;
                self.chain(Some((index, None)))
            }
            Some('-') => {
                self.error("after branches `[...]`, write every further child as a branch too")
            }
            _ => Ok(()),
        }
    }

    /// An optional `port:` prefix inside a branch.
    fn port(&mut self) -> Option<String> {
        let mut end = self.pos;
        while self
            .chars
            .get(end)
            .is_some_and(|c| c.is_ascii_alphanumeric() || *c == '_')
        {
            end += 1;
        }
        if end > self.pos && self.chars.get(end) == Some(&':') {
            let port: String = self.chars[self.pos..end].iter().collect();
            self.pos = end + 1;
            Some(port)
        } else {
            None
        }
    }
}

/// Parses a chain string of at most [`MAX_MODULES`] modules.
pub fn parse(text: &str) -> Result<Parsed, ParseError> {
    parse_at_most(text, MAX_MODULES)
}

/// Parses a chain string of at most `max_modules` modules (and never more than
/// [`MAX_MODULES`]); a longer one is an error at the first module past the limit.
pub fn parse_at_most(text: &str, max_modules: usize) -> Result<Parsed, ParseError> {
    let mut parser = Parser {
        chars: text.trim().chars().collect(),
        pos: 0,
        modules: Vec::new(),
        offsets: Vec::new(),
        max_modules: max_modules.min(MAX_MODULES),
    };
    parser.chain(None)?;
    if let Some(c) = parser.peek() {
        return parser.error(format!("unexpected `{c}`"));
    }
    Ok(Parsed {
        assembly: Assembly {
            modules: parser.modules,
        },
        offsets: parser.offsets,
    })
}

impl Assembly {
    /// The indices of the children of `parent`, in order.
    pub fn children(&self, parent: usize) -> Vec<usize> {
        self.modules
            .iter()
            .enumerate()
            .filter(|(_, m)| m.mount.as_ref().is_some_and(|mount| mount.parent == parent))
            .map(|(i, _)| i)
            .collect()
    }

    /// Writes the assembly in the notation. An only child on the default port follows a `-`;
    /// otherwise every child is a branch.
    pub fn to_notation(&self) -> String {
        let mut out = String::new();
        if !self.modules.is_empty() {
            self.write(0, &mut out);
        }
        out
    }

    fn write(&self, index: usize, out: &mut String) {
        let module = &self.modules[index];
        out.push_str(&module.code);
        if module.inverted {
            out.push('\'');
        }
        if let Some(mount) = &module.mount {
            let angle = normalize_degrees(mount.angle);
            if angle < 0 {
                out.push_str(&format!("({angle})"));
            } else {
                out.push_str(&angle.to_string());
            }
        }
        if let Some(serial) = &module.serial {
            out.push('{');
            out.push_str(serial);
            out.push('}');
        }
        let children = self.children(index);
        match children.as_slice() {
            [] => {}
            [only]
                if self.modules[*only]
                    .mount
                    .as_ref()
                    .is_some_and(|m| m.port.is_none()) =>
            {
                out.push('-');
                self.write(*only, out);
            }
            many => {
                for child in many {
                    out.push('[');
                    if let Some(port) = self.modules[*child]
                        .mount
                        .as_ref()
                        .and_then(|m| m.port.as_ref())
                    {
                        out.push_str(port);
                        out.push(':');
                    }
                    self.write(*child, out);
                    out.push(']');
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_strings_parse() {
        for s in [
            "I-T0-T0-A-i0-t180-g90",
            "G'-I0-T'0-L0-T'90-T180-I'0-G0",
            "G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0",
            "I-T'0-T'0-A0-t0-i0-g0",
            "I-T'0-T0-A0-i0-t0-g0",
            "G’-I0-T’0-L0-T’0-T0-I’0-G0",
        ] {
            let parsed = parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
            assert!(parsed.assembly.modules.len() >= 7, "{s}");
        }
        let p = parse("G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0").unwrap().assembly;
        assert!(p.modules[0].inverted && p.modules[0].mount.is_none());
        assert_eq!(p.modules[4].code, "L");
        assert_eq!(
            p.modules[4].mount,
            Some(Mount {
                parent: 3,
                port: None,
                angle: -90
            })
        );
    }

    #[test]
    fn printing_is_canonical() {
        let cases = [
            ("I-T0-T0-A-i0-t180-g90", "I-T0-T0-A0-i0-t180-g90"),
            (
                "G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0",
                "G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0",
            ),
            ("I-T270-T(-180)-T360-T(-270)", "I-T(-90)-T180-T0-T90"),
            ("G’-I0", "G'-I0"),
            (
                "I{I-001}-T'90{T-002}[a:g0][b:T0{x}-g0]",
                "I{I-001}-T'90{T-002}[a:g0][b:T0{x}-g0]",
            ),
            ("I-H0[g0]", "I-H0-g0"),
        ];
        for (input, canonical) in cases {
            let printed = parse(input).unwrap().assembly.to_notation();
            assert_eq!(printed, canonical, "{input}");
            assert_eq!(parse(&printed).unwrap().assembly.to_notation(), canonical);
        }
    }

    #[test]
    fn errors_say_where() {
        let cases = [
            ("", 0, "module type code"),
            ("I-", 2, "module type code"),
            ("I90-T0", 1, "base module"),
            ("I-T(-90", 7, "expected `)`"),
            ("I-T0x", 4, "unexpected `x`"),
            ("I-T0--T0", 5, "module type code"),
            ("I-T0{}", 5, "empty serial"),
            ("I-H0[g0]-T0", 8, "as a branch"),
            ("I-T0[g0", 7, "expected `]`"),
            ("I-T99999999999", 3, "out of range"),
        ];
        for (input, position, words) in cases {
            let err = parse(input).unwrap_err();
            assert_eq!(err.position, position, "{input}: {err}");
            assert!(err.message.contains(words), "{input}: {err}");
        }
    }
}
