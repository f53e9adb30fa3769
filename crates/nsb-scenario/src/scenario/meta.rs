//! `[scenario]`: the scenario's name, description and the schemes to run;
//! and the rule for names (scenario and task names end up in file names
//! and CSV headers).

use std::path::Path;

use nsb_core::Scheme;
use nsb_core::error::UnknownName;
use toml::Spanned;

use super::error::ScenarioError;
use super::raw::RawMeta;
use super::source::Source;

/// What `[scenario]` gives, with its defaults filled in.
pub(super) struct Meta {
    pub name: String,
    pub description: String,
    pub schemes: Vec<Scheme>,
}

/// Reads `[scenario]`, if given.
pub(super) fn meta(
    src: &Source<'_>,
    raw: Option<&Spanned<RawMeta>>,
) -> Result<Meta, ScenarioError> {
    let Some(meta) = raw else {
        return Ok(Meta {
            name: default_name(src.origin),
            description: String::new(),
            schemes: default_schemes(),
        });
    };
    let meta = meta.get_ref();
    let name = match &meta.name {
        Some(n) => scenario_name(src, n)?,
        None => default_name(src.origin),
    };
    let description = meta
        .description
        .as_ref()
        .map(|d| d.get_ref().clone())
        .unwrap_or_default();
    let schemes = match &meta.schemes {
        Some(s) => parse_schemes(src, s)?,
        None => default_schemes(),
    };
    Ok(Meta {
        name,
        description,
        schemes,
    })
}

fn default_schemes() -> Vec<Scheme> {
    vec![Scheme::Lcs, Scheme::Msc, Scheme::Nsb]
}

/// The file stem of `origin`, or `scenario` when it is not a path.
fn default_name(origin: &str) -> String {
    if origin.starts_with('<') {
        return "scenario".into();
    }
    Path::new(origin)
        .file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| valid_name(s))
        .unwrap_or("scenario")
        .to_owned()
}

/// Names end up in file names and CSV headers: keep them plain.
pub(super) fn valid_name(s: &str) -> bool {
    !s.is_empty()
        && s.len() <= 64
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// Why `s` is not a [`valid_name`].
pub(super) fn name_problem(s: &str) -> String {
    format!("invalid name `{s}`; use 1 to 64 ASCII letters, digits, `_` or `-`")
}

fn scenario_name(src: &Source<'_>, n: &Spanned<String>) -> Result<String, ScenarioError> {
    if valid_name(n.get_ref()) {
        Ok(n.get_ref().clone())
    } else {
        Err(src.invalid(Some(n.span()), "scenario.name", name_problem(n.get_ref())))
    }
}

fn parse_schemes(
    src: &Source<'_>,
    list: &Spanned<Vec<Spanned<String>>>,
) -> Result<Vec<Scheme>, ScenarioError> {
    if list.get_ref().is_empty() {
        let names: Vec<&str> = Scheme::ALL.iter().map(|s| s.name()).collect();
        return Err(src.invalid(
            Some(list.span()),
            "scenario.schemes",
            format!(
                "the list is empty; give one or more of {}",
                names.join(", ")
            ),
        ));
    }
    let mut out = Vec::new();
    for (i, s) in list.get_ref().iter().enumerate() {
        let field = format!("scenario.schemes[{i}]");
        let scheme: Scheme = s.get_ref().parse().map_err(|e: UnknownName| {
            src.invalid(Some(s.span()), &field, e.given(s.get_ref()).to_string())
        })?;
        if out.contains(&scheme) {
            return Err(src.invalid(
                Some(s.span()),
                &field,
                format!("scheme `{scheme}` is listed twice"),
            ));
        }
        out.push(scheme);
    }
    Ok(out)
}
