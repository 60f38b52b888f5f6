//! Order-preserving integer keys for finite `f64` values, and the sorts built on them.
//!
//! Every fast algorithm of the crate works on `u64` keys instead of `f64`:
//! `key(a) < key(b)` iff `a < b` and `key(a) == key(b)` iff `a == b` for finite
//! values. `-0.0` and `0.0` get the same key, so the integer order agrees with
//! the `<`/`<=` that dominance uses (a `total_cmp` sort would put `-0.0` first
//! and let a later row dominate an earlier one, which breaks the sweeps).
//! Integer keys also make radix sorting possible.

const SIGN: u64 = 1 << 63;

/// The order-preserving key of a finite value (`-0.0` and `0.0` share one).
#[inline]
pub(crate) fn key(x: f64) -> u64 {
    // `x + 0.0` maps -0.0 to +0.0 and leaves every other value unchanged.
    let bits = (x + 0.0).to_bits();
    if bits & SIGN != 0 {
        !bits
    } else {
        bits | SIGN
    }
}

/// The value of a key (inverse of [`key`], `-0.0` comes back as `0.0`).
#[inline]
pub(crate) fn value(key: u64) -> f64 {
    let bits = if key & SIGN != 0 { key ^ SIGN } else { !key };
    f64::from_bits(bits)
}

/// Below this length comparison sorting beats the radix sort.
pub(crate) const RADIX_THRESHOLD: usize = 512;

/// Up to this length insertion sort beats the standard library's sort (the
/// fronts of an optimizer's population are mostly this small).
const INSERTION_THRESHOLD: usize = 16;

/// Insertion sort of `items` so that no item is `after` a later one
/// (stable). The sort of choice for the few dozen items of a population or
/// a front, where it beats the standard library's sort, and for inputs that
/// are nearly sorted already.
#[inline]
pub(crate) fn insertion_sort_by<T: Copy>(items: &mut [T], after: impl Fn(&T, &T) -> bool) {
    for i in 1..items.len() {
        let item = items[i];
        let mut j = i;
        while j > 0 && after(&items[j - 1], &item) {
            items[j] = items[j - 1];
            j -= 1;
        }
        items[j] = item;
    }
}

/// [`insertion_sort_by`] in tuple order.
#[inline]
pub(crate) fn insertion_sort(pairs: &mut [(u64, usize)]) {
    insertion_sort_by(pairs, |a, b| a > b);
}

const DIGIT_BITS: u32 = 11;
const BUCKETS: usize = 1 << DIGIT_BITS;
const PASSES: usize = 64usize.div_ceil(DIGIT_BITS as usize);

/// Scratch space of [`sort_pairs`].
#[derive(Debug, Default, Clone)]
pub(crate) struct RadixScratch {
    scratch: Vec<(u64, usize)>,
    histogram: Vec<[usize; BUCKETS]>,
    packed: Vec<u128>,
}

/// Sorts `(key, tag)` pairs by key, **stably** (equal keys keep their input
/// order). Callers pass tags ascending in input order, so stability is the
/// tuple order. Below [`RADIX_THRESHOLD`] pairs: a comparison sort of the
/// pairs packed into `u128` (cheaper to compare than tuples); above: LSD
/// radix sort with 11-bit digits, skipping passes whose digit is the same for
/// every pair (keys confined to a small range, e.g. values in `[0, 1]`, cost
/// fewer passes).
pub(crate) fn sort_pairs(pairs: &mut Vec<(u64, usize)>, radix: &mut RadixScratch) {
    let n = pairs.len();
    debug_assert!(pairs.windows(2).all(|w| w[0].1 < w[1].1));
    if n <= INSERTION_THRESHOLD {
        insertion_sort(pairs);
        return;
    }
    if n < RADIX_THRESHOLD {
        let packed = &mut radix.packed;
        packed.clear();
        packed.extend(
            pairs
                .iter()
                .map(|&(k, tag)| (u128::from(k) << 64) | tag as u128),
        );
        packed.sort_unstable();
        for (pair, &p) in pairs.iter_mut().zip(packed.iter()) {
            *pair = ((p >> 64) as u64, p as u64 as usize);
        }
        return;
    }
    let (scratch, histogram) = (&mut radix.scratch, &mut radix.histogram);
    histogram.clear();
    histogram.resize(PASSES, [0; BUCKETS]);
    for &(k, _) in pairs.iter() {
        for (pass, h) in histogram.iter_mut().enumerate() {
            h[((k >> (pass as u32 * DIGIT_BITS)) as usize) & (BUCKETS - 1)] += 1;
        }
    }
    scratch.clear();
    scratch.resize(n, (0, 0));
    let mut in_pairs = true;
    for (pass, h) in histogram.iter_mut().enumerate() {
        let shift = pass as u32 * DIGIT_BITS;
        // A digit shared by every pair does not reorder anything.
        let any_key = if in_pairs { pairs[0].0 } else { scratch[0].0 };
        if h[((any_key >> shift) as usize) & (BUCKETS - 1)] == n {
            continue;
        }
        let mut offset = 0;
        for count in h.iter_mut() {
            let c = *count;
            *count = offset;
            offset += c;
        }
        let (source, target) = if in_pairs {
            (&pairs[..], &mut scratch[..])
        } else {
            (&scratch[..], &mut pairs[..])
        };
        for &item in source {
            let digit = ((item.0 >> shift) as usize) & (BUCKETS - 1);
            target[h[digit]] = item;
            h[digit] += 1;
        }
        in_pairs = !in_pairs;
    }
    if !in_pairs {
        std::mem::swap(pairs, scratch);
    }
}

/// Reusable buffers of [`lexicographic_order`] and of the crowding sorts.
#[derive(Debug, Default, Clone)]
pub(crate) struct SortBuffers {
    pub(crate) pairs: Vec<(u64, usize)>,
    pub(crate) radix: RadixScratch,
}

/// Writes into `order` the rows `0..n` of the row-major key matrix `keys`
/// (`m` columns) sorted lexicographically (ties, i.e. identical rows, by row
/// index): [`sort_pairs`] on `(first key, row)`, then comparison sorts of the
/// runs that tie on the first key.
pub(crate) fn lexicographic_order(
    keys: &[u64],
    m: usize,
    order: &mut Vec<usize>,
    buffers: &mut SortBuffers,
) {
    let n = keys.len() / m;
    order.clear();
    if n < RADIX_THRESHOLD {
        // Small inputs (an optimizer's population): sort `(first key, row)`
        // packed into `u128` directly, without the pair buffer.
        let packed = &mut buffers.radix.packed;
        packed.clear();
        packed.extend(
            keys.chunks_exact(m)
                .zip(0..n)
                .map(|(row, i)| (u128::from(row[0]) << 64) | i as u128),
        );
        packed.sort_unstable();
        order.extend(packed.iter().map(|&p| p as u64 as usize));
    } else {
        let pairs = &mut buffers.pairs;
        pairs.clear();
        pairs.extend(keys.chunks_exact(m).map(|row| row[0]).zip(0..n));
        sort_pairs(pairs, &mut buffers.radix);
        order.extend(pairs.iter().map(|&(_, i)| i));
    }
    if m == 1 {
        return;
    }
    // Rows that tie on the first key: by their other keys, then by row.
    let tail = |r: usize| &keys[r * m + 1..(r + 1) * m];
    let mut start = 0;
    while start < n {
        let first = keys[order[start] * m];
        let mut end = start + 1;
        while end < n && keys[order[end] * m] == first {
            end += 1;
        }
        if end - start > 1 {
            let run = &mut order[start..end];
            if run.len() <= INSERTION_THRESHOLD {
                // Runs of ties are short on most inputs.
                insertion_sort_by(run, |&a, &b| (tail(a), a) > (tail(b), b));
            } else {
                run.sort_unstable_by(|&a, &b| tail(a).cmp(tail(b)).then(a.cmp(&b)));
            }
        }
        start = end;
    }
}

/// Whether two rows of keys are identical (a plain loop: rows are short).
#[inline]
pub(crate) fn rows_equal(a: &[u64], b: &[u64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x == y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_preserve_order_and_merge_signed_zeros() {
        let values = [
            -f64::MAX,
            -1.5,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            1e-300,
            0.5,
            1.0,
            f64::MAX,
        ];
        for a in values {
            assert_eq!(value(key(a)), a);
            for b in values {
                assert_eq!(key(a) < key(b), a < b, "{a} vs {b}");
                assert_eq!(key(a) == key(b), a == b, "{a} vs {b}");
            }
        }
        assert_eq!(value(key(-0.0)).to_bits(), 0.0f64.to_bits());
    }

    #[test]
    fn pair_sorts_are_stable_and_sorted() {
        for n in [0, 1, 100, 511, 512, 5000] {
            let mut pairs: Vec<(u64, usize)> = (0..n)
                .map(|i| (key(((i * 7919) % 613) as f64 - 300.0), i))
                .collect();
            let mut expected = pairs.clone();
            expected.sort_by_key(|p| p.0);
            sort_pairs(&mut pairs, &mut RadixScratch::default());
            assert_eq!(pairs, expected);
        }
    }

    #[test]
    fn lexicographic_order_matches_a_comparison_sort() {
        for n in [0usize, 1, 7, 600, 3000] {
            let m = 3;
            let keys: Vec<u64> = (0..n * m).map(|i| ((i * 2654435761) % 5) as u64).collect();
            let mut order = Vec::new();
            lexicographic_order(&keys, m, &mut order, &mut SortBuffers::default());
            let mut expected: Vec<usize> = (0..n).collect();
            expected.sort_by(|&a, &b| keys[a * m..a * m + m].cmp(&keys[b * m..b * m + m]));
            assert_eq!(order, expected, "n = {n}");
        }
    }
}
