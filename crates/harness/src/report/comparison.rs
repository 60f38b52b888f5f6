//! Side-by-side comparison of algorithms on one metric: summaries, the
//! Mann-Whitney U test of every algorithm against a reference algorithm
//! (the modified MPIO), Holm-corrected within the metric, and A12.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::stats::{holm, mann_whitney_u, summarize, vargha_delaney_a12, EffectMagnitude, Summary};

/// Which way a metric is better.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Better {
    /// Smaller is better (times, errors, costs, IGD).
    Lower,
    /// Larger is better (hypervolume, polarisation).
    Higher,
    /// Descriptive only (no best, no marks), e.g. evaluations per decision.
    Neither,
}

/// Significance level of the marks.
pub const ALPHA: f64 = 0.05;

/// The verdict of the test of an algorithm against the reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Mark {
    /// Significantly better than the reference (Holm-corrected p < [`ALPHA`]).
    Better,
    /// Significantly worse.
    Worse,
    /// No significant difference.
    Same,
}

impl Mark {
    /// `+`, `-` or `≈`, the conventional marks of EMO comparison tables.
    pub fn symbol(&self) -> &'static str {
        match self {
            Self::Better => "+",
            Self::Worse => "−",
            Self::Same => "≈",
        }
    }
}

/// The test of one algorithm against the reference on one metric.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pairwise {
    /// Two-sided Mann-Whitney p-value.
    pub p_value: f64,
    /// Holm-adjusted over the metric's family (every algorithm vs the reference).
    pub p_holm: f64,
    /// `A12(algorithm, reference)`: probability that a run of the algorithm
    /// has the larger value.
    pub a12: f64,
    /// Vargha-Delaney magnitude of `a12`.
    pub magnitude: EffectMagnitude,
    /// The verdict (for metrics with a direction).
    pub mark: Option<Mark>,
}

/// One algorithm's column entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmEntry {
    /// Algorithm name.
    pub algorithm: String,
    /// Its summary over the runs.
    pub summary: Summary,
    /// Whether its median is the best (ties share it).
    pub best: bool,
    /// The test against the reference (`None` for the reference itself, or
    /// when the reference is absent).
    pub versus_reference: Option<Pairwise>,
}

/// A metric across algorithms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetricComparison {
    /// Metric name.
    pub metric: String,
    /// Direction.
    pub better: Better,
    /// The reference algorithm of the tests.
    pub reference: String,
    /// One entry per algorithm, in the order given.
    pub entries: Vec<AlgorithmEntry>,
}

/// Compares the samples (one per algorithm, `+∞` = "never") of one metric.
/// Algorithms with an empty sample are left out.
///
/// # Errors
/// [`crate::StatsError::NaN`] for NaN values.
///
/// ```
/// use loft_harness::report::{compare_metric, Better, Mark};
/// let samples = vec![
///     ("hmpio".to_string(), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]),
///     ("nsga2".to_string(), vec![11.0, 12.0, 13.0, 14.0, 15.0, 16.0]),
/// ];
/// let c = compare_metric("time", Better::Lower, &samples, "hmpio")?;
/// assert!(c.entries[0].best);
/// assert_eq!(c.entries[1].versus_reference.unwrap().mark, Some(Mark::Worse));
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn compare_metric(
    metric: &str,
    better: Better,
    samples: &[(String, Vec<f64>)],
    reference: &str,
) -> Result<MetricComparison> {
    let samples: Vec<&(String, Vec<f64>)> = samples.iter().filter(|(_, v)| !v.is_empty()).collect();
    let mut entries = Vec::with_capacity(samples.len());
    for (name, values) in &samples {
        entries.push(AlgorithmEntry {
            algorithm: name.clone(),
            summary: summarize(values)?,
            best: false,
            versus_reference: None,
        });
    }
    mark_best(&mut entries, better);
    if let Some(reference_values) = samples
        .iter()
        .find(|(name, _)| name == reference)
        .map(|(_, v)| v)
    {
        let mut tested = Vec::new();
        for (k, (name, values)) in samples.iter().enumerate() {
            if name == reference {
                continue;
            }
            let test = mann_whitney_u(values, reference_values)?;
            let a12 = vargha_delaney_a12(values, reference_values)?;
            tested.push((k, test.p_value, a12));
        }
        let adjusted = holm(&tested.iter().map(|t| t.1).collect::<Vec<_>>());
        for ((k, p_value, a12), p_holm) in tested.into_iter().zip(adjusted) {
            let mark = match better {
                Better::Neither => None,
                _ if p_holm >= ALPHA => Some(Mark::Same),
                Better::Lower if a12 < 0.5 => Some(Mark::Better),
                Better::Higher if a12 > 0.5 => Some(Mark::Better),
                _ if a12 == 0.5 => Some(Mark::Same),
                _ => Some(Mark::Worse),
            };
            entries[k].versus_reference = Some(Pairwise {
                p_value,
                p_holm,
                a12,
                magnitude: EffectMagnitude::of(a12),
                mark,
            });
        }
    }
    Ok(MetricComparison {
        metric: metric.into(),
        better,
        reference: reference.into(),
        entries,
    })
}

fn mark_best(entries: &mut [AlgorithmEntry], better: Better) {
    let key = |e: &AlgorithmEntry| match better {
        Better::Lower => Some(e.summary.median),
        Better::Higher => Some(-e.summary.median),
        Better::Neither => None,
    };
    let best = entries.iter().filter_map(key).min_by(f64::total_cmp);
    if let Some(best) = best {
        for e in entries.iter_mut() {
            // "never" everywhere is nobody's best.
            e.best = key(e) == Some(best) && best.is_finite();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(name: &str, v: &[f64]) -> (String, Vec<f64>) {
        (name.to_string(), v.to_vec())
    }

    #[test]
    fn marks_follow_direction_and_holm() {
        let ref_values: Vec<f64> = (0..20).map(f64::from).collect();
        let higher: Vec<f64> = ref_values.iter().map(|v| v + 30.0).collect();
        let similar: Vec<f64> = ref_values.iter().map(|v| v + 0.5).collect();
        let samples = vec![s("hmpio", &ref_values), s("a", &higher), s("b", &similar)];
        let lower = compare_metric("m", Better::Lower, &samples, "hmpio").unwrap();
        let a = lower.entries[1].versus_reference.unwrap();
        assert_eq!(a.mark, Some(Mark::Worse));
        assert_eq!(a.a12, 1.0);
        assert!(a.p_holm >= a.p_value);
        assert_eq!(
            lower.entries[2].versus_reference.unwrap().mark,
            Some(Mark::Same)
        );
        assert!(lower.entries[0].best && !lower.entries[1].best);
        let up = compare_metric("m", Better::Higher, &samples, "hmpio").unwrap();
        assert_eq!(
            up.entries[1].versus_reference.unwrap().mark,
            Some(Mark::Better)
        );
        assert!(up.entries[1].best);
        let neither = compare_metric("m", Better::Neither, &samples, "hmpio").unwrap();
        assert!(neither.entries.iter().all(|e| !e.best));
        assert_eq!(neither.entries[1].versus_reference.unwrap().mark, None);
        assert!(lower.entries[0].versus_reference.is_none());
    }

    #[test]
    fn never_is_worse_than_any_time_and_no_reference_means_no_tests() {
        let inf = f64::INFINITY;
        let samples = vec![s("hmpio", &[1.0; 8]), s("mpio", &[inf; 8])];
        let c = compare_metric("t", Better::Lower, &samples, "hmpio").unwrap();
        assert_eq!(
            c.entries[1].versus_reference.unwrap().mark,
            Some(Mark::Worse)
        );
        let c = compare_metric("t", Better::Lower, &samples, "absent").unwrap();
        assert!(c.entries.iter().all(|e| e.versus_reference.is_none()));
    }
}
