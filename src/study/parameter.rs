//! A study parameter: a setup quantity by the name the optimiser gives it
//! (`front_heave_spring`, see `optimise::problem::variable_names`) or by the
//! dotted field path the Setup tab shows (`front.tyre_rate`,
//! `mass.total`), with its dimension, so ranges are read in its units.
//!
//! Setting a design variable writes the element directly
//! (`optimise::Variable::set`); setting a field path rewrites that leaf of
//! the serialized setup tree as the SI value with its SI unit (`"9e4 N/m"`,
//! exact: the SI unit's factor is 1; a bare number for a ratio or fraction)
//! and deserializes it again. Either way the result passes
//! `setup::validate` or the point is infeasible, with the violation as its
//! reason.

use super::StudyError;
use crate::optimise::Variable;
use crate::optimise::problem::variable_names;
use crate::setup::Setup;
use crate::setup::validate::validate;
use crate::units::{Dimension, parse_display};

/// How a parameter reaches the setup.
#[derive(Debug, Clone, PartialEq)]
enum Target {
    /// A design variable of the optimiser.
    Variable(Variable),
    /// A numeric leaf of the serialized setup at this dotted path.
    Field(String),
}

/// One varied quantity of the setup.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The name as the user gave it (column name in the output).
    pub name: String,
    /// Dimension of its values (SI inside).
    pub dimension: Dimension,
    target: Target,
}

/// The setup as the serialized tree that field-path parameters edit.
pub(crate) fn setup_tree(setup: &Setup) -> Result<toml::Value, StudyError> {
    toml::Value::try_from(setup).map_err(|e| StudyError::Internal(format!("serialize setup: {e}")))
}

fn leaf<'a>(tree: &'a toml::Value, path: &str) -> Option<&'a toml::Value> {
    path.split('.').try_fold(tree, |node, key| node.get(key))
}

fn leaf_mut<'a>(tree: &'a mut toml::Value, path: &str) -> Option<&'a mut toml::Value> {
    path.split('.').try_fold(tree, |node, key| node.get_mut(key))
}

/// SI value and dimension of a serialized leaf: `"20 N/mm"` or a bare ratio.
fn leaf_quantity(value: &toml::Value) -> Option<(f64, Dimension)> {
    match value {
        toml::Value::Float(f) => Some((*f, Dimension::Ratio)),
        toml::Value::Integer(i) => Some((*i as f64, Dimension::Ratio)),
        toml::Value::String(s) => parse_display(s),
        _ => None,
    }
}

impl Parameter {
    /// The parameter `name` of `setup` (`tree` is [`setup_tree`] of it).
    pub(crate) fn new(name: &str, setup: &Setup, tree: &toml::Value) -> Result<Parameter, StudyError> {
        if let Ok(v) = Variable::new(name, None, None) {
            v.get(setup).map_err(|e| StudyError::UnknownParameter { name: name.into(), reason: e.to_string() })?;
            return Ok(Parameter { name: name.into(), dimension: v.element.dimension(), target: Target::Variable(v) });
        }
        match leaf(tree, name).map(leaf_quantity) {
            Some(Some((_, dimension))) => {
                Ok(Parameter { name: name.into(), dimension, target: Target::Field(name.into()) })
            }
            Some(None) => Err(StudyError::UnknownParameter {
                name: name.into(),
                reason: "the field is not a number (give a quantity such as front.tyre_rate or mass.total)".into(),
            }),
            None => Err(StudyError::UnknownParameter {
                name: name.into(),
                reason: format!(
                    "give a design variable ({}) or the dotted path of a numeric field of the setup, \
                     as the Setup tab lists it (front.tyre_rate, mass.total, ...)",
                    variable_names().join(", ")
                ),
            }),
        }
    }

    /// The parameter's value in `setup` [SI] (`tree` is [`setup_tree`] of it).
    pub(crate) fn get(&self, setup: &Setup, tree: &toml::Value) -> Option<f64> {
        match &self.target {
            Target::Variable(v) => v.get(setup).ok(),
            Target::Field(path) => leaf(tree, path).and_then(leaf_quantity).map(|(si, _)| si),
        }
    }
}

/// `base` with `parameters` set to `values` [SI]; `Err` is the reason the
/// point is infeasible (a value the setup refuses, such as a negative
/// spring). `tree` is [`setup_tree`] of `base`.
pub(crate) fn apply(
    base: &Setup,
    tree: &toml::Value,
    parameters: &[Parameter],
    values: &[f64],
) -> Result<Setup, String> {
    let fields: Vec<(&str, Dimension, f64)> = parameters
        .iter()
        .zip(values)
        .filter_map(|(p, &x)| match &p.target {
            Target::Field(path) => Some((path.as_str(), p.dimension, x)),
            Target::Variable(_) => None,
        })
        .collect();
    let mut setup = if fields.is_empty() {
        base.clone()
    } else {
        let mut edited = tree.clone();
        for (path, dimension, x) in fields {
            if !x.is_finite() {
                return Err(format!("{path} = {x}: must be finite"));
            }
            if let Some(node) = leaf_mut(&mut edited, path) {
                *node = if dimension.accepts_bare_number() {
                    toml::Value::Float(x)
                } else {
                    toml::Value::String(format!("{x:e} {}", dimension.si_unit()))
                };
            }
        }
        let mut setup: Setup = edited.try_into().map_err(|e: toml::de::Error| e.message().to_string())?;
        // `tyre_rate_source` is not serialized: keep where an unchanged rate came from.
        for (new, old) in [(&mut setup.front, &base.front), (&mut setup.rear, &base.rear)] {
            if new.tyre_rate == old.tyre_rate {
                new.tyre_rate_source = old.tyre_rate_source;
            }
        }
        setup
    };
    for (p, &x) in parameters.iter().zip(values) {
        if let Target::Variable(v) = &p.target {
            v.set(&mut setup, x);
        }
    }
    let violations = validate(&setup);
    if let Some(v) = violations.first() {
        return Err(format!("{} = {}: {}", v.field, v.value, v.reason));
    }
    Ok(setup)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::parse_embedded_default;

    #[test]
    fn variables_and_field_paths_read_the_same_element() {
        let setup = parse_embedded_default().unwrap();
        let tree = setup_tree(&setup).unwrap();
        let by_name = Parameter::new("front_heave_spring", &setup, &tree).unwrap();
        let by_path = Parameter::new("front.suspension.decoupled.heave_spring", &setup, &tree).unwrap();
        assert_eq!(by_name.dimension, Dimension::Stiffness);
        assert_eq!(by_path.dimension, Dimension::Stiffness);
        // The file writes 20 N/mm (setups/fsae_2022.toml).
        assert_eq!(by_name.get(&setup, &tree), Some(20_000.0));
        assert_eq!(by_path.get(&setup, &tree), Some(20_000.0));
        let a = apply(&setup, &tree, std::slice::from_ref(&by_name), &[90_000.0]).unwrap();
        let b = apply(&setup, &tree, std::slice::from_ref(&by_path), &[90_000.0]).unwrap();
        // The same element moves, to the value given; the field path
        // rebuilds the setup from its text, whose other values carry 10
        // significant digits, so the two setups are not compared whole.
        assert_eq!(by_name.get(&a, &setup_tree(&a).unwrap()), Some(90_000.0));
        assert_eq!(by_path.get(&b, &setup_tree(&b).unwrap()), Some(90_000.0));
        assert_eq!(by_name.get(&b, &setup_tree(&b).unwrap()), Some(90_000.0));
    }

    #[test]
    fn a_refused_value_is_a_reason_not_an_error() {
        let setup = parse_embedded_default().unwrap();
        let tree = setup_tree(&setup).unwrap();
        let p = Parameter::new("front.tyre_rate", &setup, &tree).unwrap();
        let reason = apply(&setup, &tree, &[p], &[-1.0]).unwrap_err();
        assert!(reason.contains("front.tyre_rate") && reason.contains("greater than zero"), "{reason}");
    }

    #[test]
    fn unknown_names_are_refused_with_what_is_allowed() {
        let setup = parse_embedded_default().unwrap();
        let tree = setup_tree(&setup).unwrap();
        let e = Parameter::new("front_sprnig", &setup, &tree).unwrap_err().to_string();
        assert!(e.contains("front_heave_spring") && e.contains("dotted path"), "{e}");
        let e = Parameter::new("car.name", &setup, &tree).unwrap_err().to_string();
        assert!(e.contains("not a number"), "{e}");
        // A corner-layout variable on the decoupled car.
        assert!(Parameter::new("front_spring", &setup, &tree).is_err());
    }
}
