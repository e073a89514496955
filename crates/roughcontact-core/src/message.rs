//! Messages that name parameters, phrased by each front end.
//!
//! A [`Message`] is text with references to parameters ([`Name`]) and settings (a choice
//! key with a value). The library builds messages once; [`Message::render`] writes the
//! references as the front end spells them: `vickers_c2` in TOML and Python,
//! `--vickers-c2` on the command line; `model = "approx"`, `--model approx`,
//! `model="approx"`.

use std::borrow::Cow;
use std::fmt;

use crate::params::{FrontEnd, Key, Name};

/// One piece of a [`Message`].
#[derive(Debug, Clone, PartialEq)]
pub enum Piece {
    /// Plain text.
    Text(Cow<'static, str>),
    /// A parameter's name.
    Name(Name),
    /// A choice key set to a value: `model = "approx"`, `--model approx`.
    Setting(Key, &'static str),
}

/// Text with parameter references; see the module docs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Message(pub Vec<Piece>);

impl Message {
    /// A message of plain text.
    pub fn text(text: impl Into<Cow<'static, str>>) -> Self {
        Self(vec![Piece::Text(text.into())])
    }

    /// Appends text.
    pub fn t(mut self, text: impl Into<Cow<'static, str>>) -> Self {
        self.0.push(Piece::Text(text.into()));
        self
    }

    /// Appends another message's pieces.
    pub fn then(mut self, other: Message) -> Self {
        self.0.extend(other.0);
        self
    }

    /// Appends a parameter name.
    pub fn n(mut self, name: impl Into<Name>) -> Self {
        self.0.push(Piece::Name(name.into()));
        self
    }

    /// Appends a setting.
    pub fn set(mut self, key: impl Into<Key>, value: &'static str) -> Self {
        self.0.push(Piece::Setting(key.into(), value));
        self
    }

    /// The names this message refers to.
    pub fn names(&self) -> impl Iterator<Item = Name> + '_ {
        self.0.iter().filter_map(|p| match p {
            Piece::Name(n) => Some(*n),
            Piece::Setting(k, _) => Some(Name::Key(*k)),
            Piece::Text(_) => None,
        })
    }

    /// The message as `front_end` phrases it.
    pub fn render(&self, front_end: FrontEnd) -> String {
        let mut out = String::new();
        for piece in &self.0 {
            match piece {
                Piece::Text(t) => out.push_str(t),
                Piece::Name(n) => out.push_str(&n.spelled(front_end)),
                Piece::Setting(k, v) => out.push_str(&match front_end {
                    FrontEnd::Cli => format!("{} {v}", k.spelled(front_end)),
                    FrontEnd::Toml => format!("{} = \"{v}\"", k.spelled(front_end)),
                    FrontEnd::Python => format!("{}=\"{v}\"", k.spelled(front_end)),
                }),
            }
        }
        out
    }
}

impl From<crate::params::Param> for Key {
    fn from(p: crate::params::Param) -> Self {
        Key::effective(p)
    }
}

impl From<&'static str> for Message {
    fn from(s: &'static str) -> Self {
        Message::text(s)
    }
}

impl From<String> for Message {
    fn from(s: String) -> Self {
        Message::text(s)
    }
}

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(FrontEnd::Toml))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Body, Param};

    #[test]
    fn rendered_per_front_end() {
        let m = Message::text("use ")
            .n(Param::Hardness)
            .t(" or ")
            .set(Param::Model, "approx")
            .t(" and ")
            .n(Key::body(Param::Modulus, Body::Two));
        assert_eq!(
            m.render(FrontEnd::Toml),
            "use hardness or model = \"approx\" and body2.modulus"
        );
        assert_eq!(
            m.render(FrontEnd::Cli),
            "use --hardness or --model approx and --modulus2"
        );
        assert_eq!(
            m.render(FrontEnd::Python),
            "use hardness or model=\"approx\" and modulus2"
        );
    }
}
