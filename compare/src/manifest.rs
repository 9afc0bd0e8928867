//! A kernel manifest (`generated/manifests/<model>.json`): the names, units
//! and order of every input group, so that a comparison samples by name.

use crate::Error;
use serde::Deserialize;
use std::path::Path;

/// One input of a group: its name and unit.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Member {
    /// The input's name (`theta`, `Ixx`).
    pub name: String,
    /// Its unit (`rad`, `kg m^2`).
    #[serde(default)]
    pub unit: String,
}

/// An input group of a kernel (`q`, `u`, `params`, …), in kernel order.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Group {
    /// The group's name.
    pub name: String,
    /// What it holds.
    #[serde(default)]
    pub description: String,
    /// Its members, in the order the kernel's array takes them.
    pub members: Vec<Member>,
}

/// The part of a kernel manifest a comparison needs: the model's name and
/// its input groups (other fields of the file are ignored).
///
/// ```
/// use kanegen_compare::Manifest;
/// let m = Manifest::from_json(r#"{
///     "model": "pendulum",
///     "groups": [{ "name": "q", "members": [{ "name": "theta", "unit": "rad" }] }]
/// }"#).unwrap();
/// assert_eq!(m.names(&["q"]).unwrap(), ["theta"]);
/// assert!(m.names(&["u"]).is_err());
/// ```
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Manifest {
    /// The model's name.
    pub model: String,
    /// Its input groups.
    pub groups: Vec<Group>,
}

impl Manifest {
    /// Parses a manifest's JSON text.
    pub fn from_json(text: &str) -> Result<Self, Error> {
        serde_json::from_str(text).map_err(|e| Error::Manifest {
            path: "<text>".into(),
            message: e.to_string(),
        })
    }

    /// Reads and parses a manifest file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, Error> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Manifest {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        serde_json::from_str(&text).map_err(|e| Error::Manifest {
            path: path.display().to_string(),
            message: e.to_string(),
        })
    }

    /// The group named `name`.
    pub fn group(&self, name: &str) -> Result<&Group, Error> {
        self.groups
            .iter()
            .find(|g| g.name == name)
            .ok_or_else(|| Error::UnknownGroup {
                model: self.model.clone(),
                group: name.into(),
                groups: self
                    .groups
                    .iter()
                    .map(|g| g.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// The member names of the groups named, concatenated in that order
    /// (`&["q", "u"]` is the state of a Kane kernel).
    pub fn names(&self, groups: &[&str]) -> Result<Vec<String>, Error> {
        let mut out = Vec::new();
        for g in groups {
            out.extend(self.group(g)?.members.iter().map(|m| m.name.clone()));
        }
        Ok(out)
    }
}
