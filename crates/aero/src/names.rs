//! Options written as words (`goldstein`, `prandtl-glauert`, `max-efficiency`): one table
//! of names per enum, from which its `name()`, `Display`, `FromStr`, `Serialize` and
//! `Deserialize` all come, so that input files, the command line, the Python package and
//! every output spell an option the same.

/// An enum whose values are written as words.
pub trait Named: Sized + Copy + 'static {
    /// Every value with its name, in the order help texts list them.
    const NAMES: &'static [(Self, &'static str)];

    /// The value's name.
    fn name(self) -> &'static str;

    /// The names, in order.
    fn names() -> Vec<&'static str> {
        Self::NAMES.iter().map(|(_, n)| *n).collect()
    }

    /// The value named `text`, or a message listing the valid names.
    fn from_name(text: &str) -> Result<Self, String> {
        Self::NAMES
            .iter()
            .find(|(_, n)| *n == text)
            .map(|(v, _)| *v)
            .ok_or_else(|| format!("'{text}' is not one of {}", Self::names().join(", ")))
    }
}

/// Implements [`Named`], `Display`, `FromStr`, `Serialize` and `Deserialize` for an enum
/// from its table of names.
#[macro_export]
macro_rules! named {
    ($ty:ty { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $crate::names::Named for $ty {
            const NAMES: &'static [(Self, &'static str)] = &[$((<$ty>::$variant, $name)),+];
            fn name(self) -> &'static str {
                match self {
                    $(<$ty>::$variant => $name),+
                }
            }
        }
        impl $ty {
            /// The option's name as written in input files, on the command line and in
            /// every output.
            pub fn name(self) -> &'static str {
                <Self as $crate::names::Named>::name(self)
            }
        }
        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str($crate::names::Named::name(*self))
            }
        }
        impl std::str::FromStr for $ty {
            type Err = String;
            fn from_str(text: &str) -> Result<Self, String> {
                <$ty as $crate::names::Named>::from_name(text)
            }
        }
        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str($crate::names::Named::name(*self))
            }
        }
        impl<'de> serde::Deserialize<'de> for $ty {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let text = <std::borrow::Cow<'de, str> as serde::Deserialize>::deserialize(d)?;
                <$ty as $crate::names::Named>::from_name(&text).map_err(serde::de::Error::custom)
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::Named;

    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Colour {
        Red,
        DarkBlue,
    }
    crate::named!(Colour { Red => "red", DarkBlue => "dark-blue" });

    #[test]
    fn names_round_trip_and_errors_list_the_valid_ones() {
        for (v, n) in Colour::NAMES {
            assert_eq!(v.name(), *n);
            assert_eq!(n.parse::<Colour>(), Ok(*v));
            assert_eq!(v.to_string(), *n);
        }
        assert_eq!(
            "blue".parse::<Colour>(),
            Err("'blue' is not one of red, dark-blue".to_string())
        );
        assert_eq!(
            serde_json::to_string(&Colour::DarkBlue).unwrap(),
            "\"dark-blue\""
        );
        assert_eq!(
            serde_json::from_str::<Colour>("\"dark-blue\"").unwrap(),
            Colour::DarkBlue
        );
        let bad = serde_json::from_str::<Colour>("\"blue\"").unwrap_err();
        assert!(
            bad.to_string()
                .contains("'blue' is not one of red, dark-blue")
        );
    }
}
