//! Problems by name, for the command line and the harness.

use crate::benchmark::BenchmarkProblem;
use crate::constrained::{Bnh, Osy, Srn, Tnk};
use crate::dtlz::{Dtlz1, Dtlz2, Dtlz3, Dtlz4, Dtlz7};
use crate::error::ProblemsError;
use crate::zdt::{Zdt1, Zdt2, Zdt3, Zdt4, Zdt6};

/// One entry of the catalogue: a registry name and what it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProblemInfo {
    /// The registry name (DTLZ names also accept `:M`, e.g. `dtlz2:5`).
    pub name: &'static str,
    /// Number of objectives: `"2"`, or `"M >= 2 (default 3)"`.
    pub objectives: &'static str,
    /// A one-line description.
    pub description: &'static str,
}

/// The number of objectives of `dtlzN` without a `:M` suffix.
pub const DEFAULT_DTLZ_OBJECTIVES: usize = 3;

const SCALABLE: &str = "M >= 2 (default 3)";

const CATALOGUE: &[ProblemInfo] = &[
    ProblemInfo {
        name: "zdt1",
        objectives: "2",
        description: "ZDT1: 30 variables, convex front",
    },
    ProblemInfo {
        name: "zdt2",
        objectives: "2",
        description: "ZDT2: 30 variables, concave front",
    },
    ProblemInfo {
        name: "zdt3",
        objectives: "2",
        description: "ZDT3: 30 variables, disconnected front (5 pieces)",
    },
    ProblemInfo {
        name: "zdt4",
        objectives: "2",
        description: "ZDT4: 10 variables, convex front, multimodal (21^9 local fronts)",
    },
    ProblemInfo {
        name: "zdt6",
        objectives: "2",
        description: "ZDT6: 10 variables, concave front, biased density",
    },
    ProblemInfo {
        name: "dtlz1",
        objectives: SCALABLE,
        description: "DTLZ1: M + 4 variables, linear front, multimodal",
    },
    ProblemInfo {
        name: "dtlz2",
        objectives: SCALABLE,
        description: "DTLZ2: M + 9 variables, spherical front",
    },
    ProblemInfo {
        name: "dtlz3",
        objectives: SCALABLE,
        description: "DTLZ3: M + 9 variables, spherical front, multimodal",
    },
    ProblemInfo {
        name: "dtlz4",
        objectives: SCALABLE,
        description: "DTLZ4: M + 9 variables, spherical front, biased density",
    },
    ProblemInfo {
        name: "dtlz7",
        objectives: SCALABLE,
        description: "DTLZ7: M + 19 variables, disconnected front (2^(M-1) regions)",
    },
    ProblemInfo {
        name: "bnh",
        objectives: "2",
        description: "BNH (Binh & Korn): 2 variables, 2 constraints",
    },
    ProblemInfo {
        name: "srn",
        objectives: "2",
        description: "SRN (Srinivas & Deb): 2 variables, 2 constraints",
    },
    ProblemInfo {
        name: "tnk",
        objectives: "2",
        description: "TNK (Tanaka): 2 variables, 2 constraints, disconnected front",
    },
    ProblemInfo {
        name: "osy",
        objectives: "2",
        description: "OSY (Osyczka & Kundu): 6 variables, 6 constraints",
    },
];

/// Every problem of the registry with its description (for `loft list`).
///
/// ```
/// let names: Vec<&str> = loft_problems::catalogue().iter().map(|p| p.name).collect();
/// assert!(names.contains(&"zdt1") && names.contains(&"dtlz2") && names.contains(&"osy"));
/// ```
pub fn catalogue() -> &'static [ProblemInfo] {
    CATALOGUE
}

/// The registry names (DTLZ names also accept `:M`).
pub fn names() -> Vec<String> {
    CATALOGUE.iter().map(|p| p.name.to_string()).collect()
}

/// The problem called `name`: `zdt1`…`zdt4`, `zdt6`, `dtlz1`…`dtlz4`, `dtlz7`
/// (3 objectives) or `dtlzN:M` (M objectives), `bnh`, `srn`, `tnk`, `osy`.
/// Case and surrounding whitespace are ignored. Every problem has its
/// standard number of variables.
///
/// ```
/// use loft_problems::{by_name, ProblemsError};
/// let p = by_name("dtlz2:5")?;
/// assert_eq!((p.name(), p.objective_count(), p.dimension()), ("dtlz2:5", 5, 14));
/// assert_eq!(by_name("DTLZ2")?.name(), "dtlz2:3");
/// let err = by_name("zdt5").err().unwrap();
/// assert!(matches!(err, ProblemsError::UnknownProblem { .. }));
/// assert!(err.to_string().contains("zdt1"));
/// # Ok::<(), ProblemsError>(())
/// ```
///
/// # Errors
/// [`ProblemsError::UnknownProblem`] (listing the valid names),
/// [`ProblemsError::BadObjectiveSuffix`], [`ProblemsError::FixedObjectives`]
/// (`zdt1:3`) or [`ProblemsError::TooFewObjectives`] (`dtlz2:1`).
pub fn by_name(name: &str) -> Result<Box<dyn BenchmarkProblem>, ProblemsError> {
    let lowered = name.trim().to_ascii_lowercase();
    let (base, suffix) = match lowered.split_once(':') {
        Some((b, s)) => (b.trim(), Some(s.trim())),
        None => (lowered.as_str(), None),
    };
    let objectives = match suffix {
        None => None,
        Some(s) => Some(
            s.parse::<usize>()
                .map_err(|_| ProblemsError::BadObjectiveSuffix {
                    name: name.to_string(),
                    suffix: s.to_string(),
                })?,
        ),
    };
    let m = objectives.unwrap_or(DEFAULT_DTLZ_OBJECTIVES);
    let fixed = |problem: &'static str| -> Result<(), ProblemsError> {
        match objectives {
            Some(k) if k != 2 => Err(ProblemsError::FixedObjectives {
                problem,
                objectives: 2,
                name: name.to_string(),
            }),
            _ => Ok(()),
        }
    };
    Ok(match base {
        "zdt1" => fixed("zdt1").map(|_| Box::new(Zdt1::new()) as Box<dyn BenchmarkProblem>)?,
        "zdt2" => fixed("zdt2").map(|_| Box::new(Zdt2::new()) as _)?,
        "zdt3" => fixed("zdt3").map(|_| Box::new(Zdt3::new()) as _)?,
        "zdt4" => fixed("zdt4").map(|_| Box::new(Zdt4::new()) as _)?,
        "zdt6" => fixed("zdt6").map(|_| Box::new(Zdt6::new()) as _)?,
        "bnh" => fixed("bnh").map(|_| Box::new(Bnh::new()) as _)?,
        "srn" => fixed("srn").map(|_| Box::new(Srn::new()) as _)?,
        "tnk" => fixed("tnk").map(|_| Box::new(Tnk::new()) as _)?,
        "osy" => fixed("osy").map(|_| Box::new(Osy::new()) as _)?,
        "dtlz1" => Box::new(Dtlz1::new(m)?),
        "dtlz2" => Box::new(Dtlz2::new(m)?),
        "dtlz3" => Box::new(Dtlz3::new(m)?),
        "dtlz4" => Box::new(Dtlz4::new(m)?),
        "dtlz7" => Box::new(Dtlz7::new(m)?),
        _ => {
            return Err(ProblemsError::UnknownProblem {
                name: name.to_string(),
                valid: format!(
                    "{} (dtlz names also take :M, e.g. dtlz2:5)",
                    names().join(", ")
                ),
            })
        }
    })
}
