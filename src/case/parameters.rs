//! A case's parameters: declared with their defaults and rules (so that `sph run CASE
//! --help` lists them and bad values are one-line errors), and the values a run was given.

use std::fmt;

/// What a parameter may be.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    /// A whole number of at least `min`; `what` says why, in the error
    /// ("the resolution must be at least 2 particles per side").
    AtLeast {
        /// The smallest value allowed.
        min: i64,
        /// The error's explanation.
        what: &'static str,
    },
    /// A positive, finite number.
    Positive,
    /// A number in `[lo, hi)`; `what` says what it is ("the displacement is a fraction of Δx").
    Within {
        /// The lower bound, included.
        lo: f64,
        /// The upper bound, excluded.
        hi: f64,
        /// The error's explanation.
        what: &'static str,
    },
    /// Any whole number of at least 0 (a seed).
    Natural,
    /// One of the names.
    OneOf(&'static [&'static str]),
    /// The path of a file that exists.
    File,
}

/// One parameter of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The name: `--NAME` on the command line, the key in the summary.
    pub name: &'static str,
    /// One line of help.
    pub help: &'static str,
    /// The default, as it would be written on the command line; `None` when the case
    /// derives the value from others (the help says how).
    pub default: Option<&'static str>,
    /// What it may be.
    pub rule: Rule,
}

impl Parameter {
    /// `--hdx`, the smoothing length h / Δx, with its default: the neighbours of a particle
    /// grow as its D-th power, so it is held to what SPH uses.
    pub const fn smoothing_ratio(default: &'static str) -> Self {
        Parameter::new(
            "hdx",
            "h / Δx",
            default,
            Rule::Within { lo: 0.5, hi: 4.0, what: "the smoothing length h / Δx must be" },
        )
    }

    /// A parameter with a default.
    pub const fn new(name: &'static str, help: &'static str, default: &'static str, rule: Rule) -> Self {
        Parameter { name, help, default: Some(default), rule }
    }

    /// A parameter without a default: the case derives it when it is not given.
    pub const fn optional(name: &'static str, help: &'static str, rule: Rule) -> Self {
        Parameter { name, help, default: None, rule }
    }

    /// The option on the command line: the name with `-` for `_` (`--re-tau` for `re_tau`,
    /// whose summary key stays `re_tau`).
    pub fn flag(&self) -> String {
        self.name.replace('_', "-")
    }

    /// The value `text` given for the parameter, checked against its rule; the error is one
    /// line naming the option and its value.
    pub fn parse(&self, text: &str) -> Result<Value, String> {
        let name = self.flag();
        let number =
            || -> Result<f64, String> { text.parse::<f64>().map_err(|_| format!("--{name} {text}: not a number")) };
        match self.rule {
            Rule::AtLeast { min, what } => match text.parse::<i64>() {
                Ok(n) if n >= min => Ok(Value::Integer(n)),
                Ok(_) => Err(format!("--{name} {text}: {what}")),
                Err(_) => Err(format!("--{name} {text}: not a whole number")),
            },
            Rule::Natural => {
                text.parse::<u64>().map(Value::Natural).map_err(|_| format!("--{name} {text}: not a whole number ≥ 0"))
            }
            Rule::Positive => match number()? {
                x if x.is_finite() && x > 0.0 => Ok(Value::Real(x)),
                _ => Err(format!("--{name} {text}: must be a positive number")),
            },
            Rule::Within { lo, hi, what } => match number()? {
                x if (lo..hi).contains(&x) => Ok(Value::Real(x)),
                _ => Err(format!("--{name} {text}: {what} in [{lo}, {hi})")),
            },
            Rule::File => {
                if std::path::Path::new(text).is_file() {
                    Ok(Value::Text(text.into()))
                } else {
                    Err(format!("--{name} {text}: no such file"))
                }
            }
            Rule::OneOf(names) => {
                if names.contains(&text) {
                    Ok(Value::Text(text.into()))
                } else {
                    Err(format!("--{name} {text}: must be one of {}", names.join(", ")))
                }
            }
        }
    }
}

/// The value of a parameter.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A whole number.
    Integer(i64),
    /// A whole number of at least 0.
    Natural(u64),
    /// A real number.
    Real(f64),
    /// A name.
    Text(String),
}

impl Value {
    /// The value as a number (names are not numbers).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Integer(n) => Some(*n as f64),
            Value::Natural(n) => Some(*n as f64),
            Value::Real(x) => Some(*x),
            Value::Text(_) => None,
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Integer(n) => write!(f, "{n}"),
            Value::Natural(n) => write!(f, "{n}"),
            Value::Real(x) => write!(f, "{x}"),
            Value::Text(s) => f.write_str(s),
        }
    }
}

impl serde::Serialize for Value {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Value::Integer(n) => s.serialize_i64(*n),
            Value::Natural(n) => s.serialize_u64(*n),
            Value::Real(x) => s.serialize_f64(*x),
            Value::Text(t) => s.serialize_str(t),
        }
    }
}

/// The values a run gives a case's parameters, checked: every parameter with a default has
/// a value, the others one when given.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Values {
    values: Vec<(&'static str, Value)>,
}

impl Values {
    /// The defaults of `parameters`, with `given` (name, text) in their place; an unknown
    /// name or a value against its rule is a one-line error.
    pub fn parse<'a>(
        parameters: &[Parameter],
        given: impl IntoIterator<Item = (&'a str, &'a str)>,
    ) -> Result<Values, String> {
        let given: Vec<(&str, &str)> = given.into_iter().collect();
        if let Some((name, _)) = given.iter().find(|(name, _)| !parameters.iter().any(|p| p.name == *name)) {
            let names: Vec<&str> = parameters.iter().map(|p| p.name).collect();
            return Err(format!("unknown parameter `{name}`: the parameters are {}", names.join(", ")));
        }
        let mut values = Vec::new();
        for parameter in parameters {
            let text = given.iter().rev().find(|(name, _)| *name == parameter.name).map(|(_, text)| *text);
            if let Some(text) = text.or(parameter.default) {
                values.push((parameter.name, parameter.parse(text)?));
            }
        }
        Ok(Values { values })
    }

    /// Values as they are, unchecked: a case's own record of its settings.
    pub fn of(values: impl IntoIterator<Item = (&'static str, Value)>) -> Values {
        Values { values: values.into_iter().collect() }
    }

    /// The value of `name`, if set.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.values.iter().find(|(n, _)| *n == name).map(|(_, v)| v)
    }

    /// A real parameter (any number).
    ///
    /// # Panics
    /// When the case did not declare `name` with a default: a bug of the case.
    pub fn real(&self, name: &str) -> f64 {
        self.optional_real(name).unwrap_or_else(|| panic!("parameter `{name}` has no value"))
    }

    /// A real parameter, `None` when not given and without a default.
    pub fn optional_real(&self, name: &str) -> Option<f64> {
        self.get(name).and_then(Value::as_f64)
    }

    /// A whole-number parameter.
    ///
    /// # Panics
    /// As [`Values::real`], or when the value is not a whole number.
    pub fn integer(&self, name: &str) -> i64 {
        match self.get(name) {
            Some(Value::Integer(n)) => *n,
            Some(Value::Natural(n)) => *n as i64,
            other => panic!("parameter `{name}` is not a whole number: {other:?}"),
        }
    }

    /// A name parameter.
    ///
    /// # Panics
    /// As [`Values::real`].
    pub fn text(&self, name: &str) -> &str {
        match self.get(name) {
            Some(Value::Text(t)) => t,
            other => panic!("parameter `{name}` is not a name: {other:?}"),
        }
    }

    /// Every value set, in the order of the declaration.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &Value)> {
        self.values.iter().map(|(n, v)| (*n, v))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PARAMETERS: [Parameter; 4] = [
        Parameter::new("nx", "particles per side", "50", Rule::AtLeast { min: 2, what: "at least 2 per side" }),
        Parameter::new("re", "Reynolds number", "100", Rule::Positive),
        Parameter::optional("c0", "sound speed (default 10 U)", Rule::Positive),
        Parameter::new("wall", "the wall", "no-slip", Rule::OneOf(&["no-slip", "free-slip"])),
    ];

    #[test]
    fn defaults_and_given_values() {
        let values = Values::parse(&PARAMETERS, [("re", "1000")]).unwrap();
        assert_eq!(values.integer("nx"), 50);
        assert_eq!(values.real("re"), 1000.0);
        assert_eq!(values.optional_real("c0"), None);
        assert_eq!(values.text("wall"), "no-slip");
        let names: Vec<&str> = values.iter().map(|(n, _)| n).collect();
        assert_eq!(names, ["nx", "re", "wall"]);
    }

    #[test]
    fn bad_values_are_one_line_errors() {
        for (given, expected) in [
            (("nx", "1"), "--nx 1: at least 2 per side"),
            (("nx", "2.5"), "--nx 2.5: not a whole number"),
            (("re", "-3"), "--re -3: must be a positive number"),
            (("re", "inf"), "--re inf: must be a positive number"),
            (("re", "fast"), "--re fast: not a number"),
            (("wall", "sticky"), "--wall sticky: must be one of no-slip, free-slip"),
            (("mach", "0.1"), "unknown parameter `mach`: the parameters are nx, re, c0, wall"),
        ] {
            assert_eq!(Values::parse(&PARAMETERS, [given]).unwrap_err(), expected);
        }
        let within = Parameter::new("perturb", "", "0", Rule::Within { lo: 0.0, hi: 1.0, what: "a fraction of Δx" });
        assert_eq!(within.parse("1").unwrap_err(), "--perturb 1: a fraction of Δx in [0, 1)");
    }
}
