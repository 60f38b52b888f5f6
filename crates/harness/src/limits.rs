//! Sizes checked before any work starts.
//!
//! An experiment keeps every run's results in memory until its report is
//! written, and each worker thread holds one optimizer's population. A count
//! given on the command line (`--seeds`, `--evaluations`, `--front-points`,
//! ...) is therefore turned into an estimate of the bytes it asks for, in
//! 128-bit arithmetic so that no count can overflow, and refused with an
//! error naming the flag when the estimate exceeds the memory the machine has
//! available. The estimates are deliberately rough (within a small factor):
//! their job is to turn "allocation of 93.6 GB aborted the process an hour
//! in" into a one-line error in the first millisecond, not to ration memory.

use crate::error::{HarnessError, Result};

/// Bytes of memory available to this process: `MemAvailable` of
/// `/proc/meminfo` on Linux, 8 GiB where that cannot be read. The variable
/// `LOFT_MEMORY_LIMIT` (bytes) overrides it, for tests and for batch systems
/// that give a job less than the machine has.
pub fn available_memory() -> u128 {
    if let Some(limit) = std::env::var("LOFT_MEMORY_LIMIT")
        .ok()
        .and_then(|v| v.trim().parse::<u128>().ok())
    {
        return limit;
    }
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|text| {
            text.lines()
                .find_map(|line| line.strip_prefix("MemAvailable:"))
                .and_then(|rest| {
                    rest.trim()
                        .trim_end_matches("kB")
                        .trim()
                        .parse::<u128>()
                        .ok()
                })
        })
        .map_or(8 << 30, |kib| kib * 1024)
}

/// Bytes in a human unit, for messages.
pub(crate) fn format_bytes(bytes: u128) -> String {
    const UNITS: [&str; 6] = ["B", "KB", "MB", "GB", "TB", "PB"];
    let mut value = bytes as f64;
    let mut unit = 0;
    while value >= 1000.0 && unit < UNITS.len() - 1 {
        value /= 1000.0;
        unit += 1;
    }
    if unit == UNITS.len() - 1 && value >= 1000.0 {
        format!("{value:.1e} {}", UNITS[unit])
    } else {
        format!("{value:.1} {}", UNITS[unit])
    }
}

/// Refuses `bytes` (what `what` would hold) if it exceeds the available
/// memory, blaming `option = value`.
///
/// # Errors
/// [`HarnessError::InvalidOption`] naming `option`, the estimate and the
/// memory available.
pub(crate) fn check_memory(option: &str, value: &str, what: &str, bytes: u128) -> Result<()> {
    let available = available_memory();
    if bytes <= available {
        return Ok(());
    }
    Err(HarnessError::InvalidOption {
        option: option.into(),
        value: value.into(),
        reason: format!(
            "{what} would need about {} of memory, more than the {} available; use a smaller value",
            format_bytes(bytes),
            format_bytes(available)
        ),
    })
}

/// Bytes of an `f64` matrix of `rows × columns`, with a factor for the
/// copies an algorithm keeps (e.g. 2 for a sample and its sorted copy).
pub(crate) fn matrix_bytes(rows: u128, columns: u128, copies: u128) -> u128 {
    rows.saturating_mul(columns)
        .saturating_mul(8)
        .saturating_mul(copies)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_are_printed_in_human_units() {
        assert_eq!(format_bytes(0), "0.0 B");
        assert_eq!(format_bytes(93_600_000_000), "93.6 GB");
        assert_eq!(format_bytes(1_500), "1.5 KB");
        assert!(format_bytes(u128::MAX).ends_with("PB"));
    }

    #[test]
    fn memory_checks_name_the_option_and_never_overflow() {
        assert!(check_memory("--seeds", "1", "x", 1).is_ok());
        let huge = matrix_bytes(u128::MAX, u128::MAX, 3);
        let e = check_memory("--seeds", "18446744073709551615", "the runs", huge).unwrap_err();
        let text = e.to_string();
        assert!(
            text.starts_with("invalid --seeds `18446744073709551615`: the runs would need about"),
            "{text}"
        );
        assert!(text.contains("available"), "{text}");
        assert!(available_memory() > 0);
    }
}
