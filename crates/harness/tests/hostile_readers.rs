//! The readers of user files never panic: arbitrary bytes give a point set
//! or a typed error, and a message never carries a control character.

use loft_harness::{parse_point_bytes, HarnessError};
use proptest::prelude::*;

/// Bytes biased towards what CSV readers trip on.
fn csv_like_bytes() -> impl Strategy<Value = Vec<u8>> {
    let piece = prop_oneof![
        Just(b",".to_vec()),
        Just(b"\n".to_vec()),
        Just(b"\r\n".to_vec()),
        Just(b"\"".to_vec()),
        Just(b";".to_vec()),
        Just(b"\t".to_vec()),
        Just(b"#".to_vec()),
        Just("\u{feff}".as_bytes().to_vec()),
        Just(b"\x00".to_vec()),
        Just(b"\x1b[31m".to_vec()),
        Just(b"nan".to_vec()),
        Just(b"-inf".to_vec()),
        Just(b"1e309".to_vec()),
        Just(b"-0".to_vec()),
        Just(b"4.9e-324".to_vec()),
        (-1e6f64..1e6).prop_map(|v| v.to_string().into_bytes()),
        prop::collection::vec(any::<u8>(), 0..4),
    ];
    prop::collection::vec(piece, 0..40).prop_map(|pieces| pieces.concat())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn csv_reader_never_panics_and_never_echoes_control_characters(bytes in csv_like_bytes()) {
        match parse_point_bytes(&bytes, "fuzz.csv") {
            Ok(set) => {
                prop_assert!(set.objectives >= 1);
                prop_assert_eq!(set.values.len(), set.len() * set.objectives);
                prop_assert!(set.values.iter().all(|v| v.is_finite()));
                prop_assert_eq!(set.rows.len(), set.len());
            }
            Err(e) => {
                prop_assert!(matches!(
                    e,
                    HarnessError::Read { .. }
                        | HarnessError::NotUtf8 { .. }
                        | HarnessError::Cell { .. }
                        | HarnessError::RaggedRow { .. }
                        | HarnessError::EmptyFile { .. }
                ), "{e:?}");
                let text = e.to_string();
                prop_assert!(!text.chars().any(char::is_control), "{text:?}");
                prop_assert!(text.starts_with("fuzz.csv: "), "{text}");
            }
        }
    }

    #[test]
    fn any_bytes_at_all(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let _ = parse_point_bytes(&bytes, "fuzz.csv");
    }
}
