//! Choices: enums whose values users name (`--model approx`, `model = "approx"`).
//!
//! `choice!` defines the enum, its values' names and help texts once and
//! derives `FromStr`, `Display`, serde (the value's name), a JSON schema, [`Default`] and
//! [`Choice::INFO`].

/// One value of a choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChoiceValue {
    /// The name users write (snake_case).
    pub name: &'static str,
    /// What it means.
    pub help: &'static str,
}

/// Everything a front end needs to offer a choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChoiceInfo {
    /// The enum's name (documentation only).
    pub type_name: &'static str,
    /// The values, in order.
    pub values: &'static [ChoiceValue],
    /// The default value's name.
    pub default: &'static str,
}

impl ChoiceInfo {
    /// The names of the values, comma-separated (for messages).
    pub fn names(&self) -> String {
        self.values
            .iter()
            .map(|v| v.name)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Whether `name` is one of the values.
    pub fn contains(&self, name: &str) -> bool {
        self.values.iter().any(|v| v.name == name)
    }
}

/// A choice enum (made with `choice!`).
pub trait Choice: Sized + Copy + Default + std::str::FromStr + std::fmt::Display + 'static {
    /// The values and their help.
    const INFO: ChoiceInfo;
    /// The value's name.
    fn name(self) -> &'static str;
}

/// Defines a choice enum: `choice! { /// doc  pub enum X { /// doc  A = "a", ... } default A }`.
/// Each variant's doc comment is its help text.
macro_rules! choice {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $( #[doc = $vhelp:literal] $variant:ident = $text:literal, )+
        }
        default $default:ident
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
        $vis enum $name {
            $( #[doc = $vhelp] #[serde(rename = $text)] $variant, )+
        }

        impl Default for $name {
            fn default() -> Self {
                $name::$default
            }
        }

        impl $crate::choice::Choice for $name {
            const INFO: $crate::choice::ChoiceInfo = $crate::choice::ChoiceInfo {
                type_name: stringify!($name),
                values: &[ $( $crate::choice::ChoiceValue { name: $text, help: $vhelp.trim_ascii() }, )+ ],
                default: match $name::$default { $( $name::$variant => $text, )+ },
            };
            fn name(self) -> &'static str {
                match self { $( $name::$variant => $text, )+ }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str($crate::choice::Choice::name(*self))
            }
        }

        impl std::str::FromStr for $name {
            type Err = String;
            /// Parses a value's name; the error lists the values.
            fn from_str(s: &str) -> Result<Self, String> {
                match s {
                    $( $text => Ok($name::$variant), )+
                    _ => Err(format!(
                        "{s:?} is not one of {}",
                        <$name as $crate::choice::Choice>::INFO.names()
                    )),
                }
            }
        }

        impl schemars::JsonSchema for $name {
            fn schema_name() -> std::borrow::Cow<'static, str> {
                stringify!($name).into()
            }
            fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
                schemars::json_schema!({
                    "type": "string",
                    "enum": [ $( $text, )+ ],
                })
            }
        }
    };
}

/// The macro, at its module's path (`crate::choice::choice!`) rather than the crate's root.
pub(crate) use choice;
