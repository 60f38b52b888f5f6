//! Sorting up to 64 items: an interpolation bucket pass, then insertion sort.
//!
//! Used by the small two-objective paths (points by objectives, a front's
//! points by crowding distance), where the standard library's sort costs two
//! to three times as many instructions on random inputs. The buffers have a
//! fixed size, so every index is masked instead of bounds-checked and
//! nothing is resized per call.

/// The most items [`sort_small`] sorts.
pub(crate) const MAX_ITEMS: usize = 64;
/// Masks an index into a buffer of [`MAX_ITEMS`] entries.
pub(crate) const MASK: usize = MAX_ITEMS - 1;

/// Buckets per item: two halve the expected number of items sharing a
/// bucket (the inversions left to the insertion sort, each a mispredicted
/// branch there) at the cost of a longer prefix sum.
const BUCKETS_PER_ITEM: usize = 2;
/// The most buckets (a power of two, for the index mask).
const BUCKETS_MAX: usize = BUCKETS_PER_ITEM * MAX_ITEMS;
const BUCKET_MASK: usize = BUCKETS_MAX - 1;

/// Below this many items the bucket pass costs more than it saves.
const BUCKET_MIN: usize = 12;

/// `2^52`: adding it to a value in `[0, 2^51]` rounds the value to the
/// nearest integer, which then sits in the low bits of the mantissa (cheaper
/// than a saturating float-to-integer conversion).
const ROUND: f64 = 4_503_599_627_370_496.0;
const MANTISSA: u64 = (1 << 52) - 1;

/// Scratch space of [`sort_small`]'s bucket pass.
#[derive(Debug, Clone)]
pub(crate) struct Buckets {
    /// Bucket of each item.
    bucket: [u8; MAX_ITEMS],
    /// Items per bucket, then each bucket's next slot.
    counts: [u8; BUCKETS_MAX + 1],
}

impl Default for Buckets {
    fn default() -> Self {
        Self {
            bucket: [0; MAX_ITEMS],
            counts: [0; BUCKETS_MAX + 1],
        }
    }
}

impl Buckets {
    /// The bucket pass's first half for `n <= 64` items (`value(j)`: item
    /// `j`'s value, between `low` and `high`): assigns each item to one of
    /// `2n` buckets ([`BUCKETS_PER_ITEM`] per item) by interpolating its
    /// value between `low` (bucket 0) and `high` (bucket `2n - 1`), and sets
    /// each bucket's first slot. Then
    /// [`Self::slot`] gives each item its place. `false` (nothing done) if
    /// there are fewer than [`BUCKET_MIN`] items (the pass costs more than
    /// it saves) or the values do not spread over a finite, positive range.
    ///
    /// Subtracting a constant, multiplying by a positive one and rounding
    /// are monotone, so items in ascending order of value leave inversions
    /// only inside buckets; items of equal value (`==`) share a bucket.
    #[inline]
    pub(crate) fn assign(
        &mut self,
        n: usize,
        (low, high): (f64, f64),
        value: impl Fn(usize) -> f64,
    ) -> bool {
        assert!(n <= MAX_ITEMS, "at most {MAX_ITEMS} items");
        if n < BUCKET_MIN {
            return false;
        }
        let buckets = BUCKETS_PER_ITEM * n;
        let scale = (buckets - 1) as f64 / (high - low);
        if !(scale.is_finite() && scale > 0.0) {
            return false;
        }
        let Self { bucket, counts } = self;
        counts.fill(0);
        for (j, b) in bucket[..n].iter_mut().enumerate() {
            // `(v - low) * scale` lies in `[0, 2n - 1]` up to rounding, `-0.0`
            // included; the mask only spares the bounds check.
            let k =
                (((value(j) - low) * scale + ROUND).to_bits() & MANTISSA) as usize & BUCKET_MASK;
            *b = k as u8;
            counts[k + 1] += 1;
        }
        // `counts[b]` becomes the first slot of bucket `b`.
        for b in 1..buckets {
            counts[b] += counts[b - 1];
        }
        true
    }

    /// After [`Self::assign`]: the slot of item `j` (asked once per item, in
    /// item order, which makes the distribution stable).
    #[inline]
    pub(crate) fn slot(&mut self, j: usize) -> usize {
        let slot = &mut self.counts[usize::from(self.bucket[j & MASK]) & BUCKET_MASK];
        let s = usize::from(*slot) & MASK;
        *slot += 1;
        s
    }
}

/// Insertion sort of `items[..n]` so that no item is `after` a later one
/// (stable: items of which neither is `after` the other keep their order).
/// Each item is first compared with the one before it: after a bucket pass
/// most items are in place.
#[inline]
pub(crate) fn insertion_sort<T: Copy>(
    items: &mut [T; MAX_ITEMS],
    n: usize,
    after: impl Fn(&T, &T) -> bool,
) {
    for i in 1..n.min(MAX_ITEMS) {
        if !after(&items[(i - 1) & MASK], &items[i & MASK]) {
            continue;
        }
        let item = items[i & MASK];
        let mut j = i;
        loop {
            items[j & MASK] = items[(j - 1) & MASK];
            j -= 1;
            if j == 0 || !after(&items[(j - 1) & MASK], &item) {
                break;
            }
        }
        items[j & MASK] = item;
    }
}

/// Sorts `items[..n]` (`n <= 64`) so that no item is `after` a later one,
/// into `items` or `scratch`: returns whether the sorted items are in
/// `scratch`. `low` and `high` are the smallest and largest `value` of the
/// items. Two steps: a stable distribution (into `scratch`) by
/// [`Buckets::assign`], then insertion sort over the whole. Both steps are
/// stable: items of which neither is `after` the other keep their input
/// order if their values are equal. Under a strict total order `after` the
/// result does not depend on `value` at all (nor on `low` and `high`). Only
/// the cost does: if `value` never decreases along the order, the insertion
/// sort only has the inversions inside buckets left to undo, few for
/// spread-out values. The worst case is that of plain insertion sort,
/// O(N²).
#[inline]
pub(crate) fn sort_small<T: Copy>(
    items: &mut [T; MAX_ITEMS],
    scratch: &mut [T; MAX_ITEMS],
    buckets: &mut Buckets,
    n: usize,
    range: (f64, f64),
    value: impl Fn(&T) -> f64,
    after: impl Fn(&T, &T) -> bool,
) -> bool {
    let in_scratch = buckets.assign(n, range, |j| value(&items[j & MASK]));
    let sorted = if in_scratch {
        for j in 0..n {
            scratch[buckets.slot(j)] = items[j & MASK];
        }
        scratch
    } else {
        items
    };
    insertion_sort(sorted, n, after);
    in_scratch
}

/// The smallest and largest of `values` (`(+inf, -inf)` if there are none).
#[inline]
pub(crate) fn range_of(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| {
        (
            if v < low { v } else { low },
            if v > high { v } else { high },
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    type Value = dyn Fn(&(u32, u32)) -> f64;

    #[test]
    fn sorts_like_a_stable_comparison_sort_whatever_the_values() {
        let mut buckets = Buckets::default();
        for n in [0usize, 1, 2, 11, 12, 13, 40, 63, 64] {
            let mut items = [(0u32, 0u32); MAX_ITEMS];
            for (i, item) in items[..n].iter_mut().enumerate() {
                *item = ((i as u32).wrapping_mul(2_654_435_761) % 17, i as u32);
            }
            let mut expected = items[..n].to_vec();
            expected.sort_by_key(|item| item.0);
            // Only the first field orders: equal ones must keep their input order.
            let after = |a: &(u32, u32), b: &(u32, u32)| a.0 > b.0;
            // A monotone value, a constant one, a decreasing one, huge ones.
            let values: [&Value; 4] = [&|x| f64::from(x.0), &|_| 1.0, &|x| -f64::from(x.0), &|x| {
                if x.0 % 2 == 0 {
                    f64::MAX
                } else {
                    -f64::MAX
                }
            }];
            for value in values {
                let (mut input, mut scratch) = (items, [(0, 0); MAX_ITEMS]);
                let range = range_of(input[..n].iter().map(value));
                let in_scratch = sort_small(
                    &mut input,
                    &mut scratch,
                    &mut buckets,
                    n,
                    range,
                    value,
                    after,
                );
                let sorted = if in_scratch { &scratch } else { &input };
                assert_eq!(&sorted[..n], &expected[..], "n = {n}");
            }
        }
    }
}
