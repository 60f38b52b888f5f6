//! The result of a non-dominated sort.

use crate::error::ParetoError;

/// Fronts of a sorted point set: the front index of every point (0 = the
/// non-dominated front, the paper's `S1`) and each front as an ascending list
/// of point indices. The fronts partition `0..n`.
///
/// A `Fronts` can be refilled by [`ParetoSorter::sort_into`](crate::ParetoSorter::sort_into)
/// without allocating: the vectors of fronts no longer used are kept aside
/// for the next sort (they are not part of the value: equality, cloning and
/// debug output see only the ranks and the fronts).
///
/// ```
/// use loft_pareto::Fronts;
/// let f = Fronts::from_ranks(vec![1, 0, 0, 2])?;
/// assert_eq!(f.fronts(), &[vec![1, 2], vec![0], vec![3]]);
/// assert_eq!((f.len(), f.points(), f.first()), (3, 4, &[1, 2][..]));
/// assert_eq!(f.front(2), &[3]);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
#[derive(Default)]
pub struct Fronts {
    rank: Vec<usize>,
    fronts: Vec<Vec<usize>>,
    /// Emptied front vectors kept for reuse.
    spare: Vec<Vec<usize>>,
}

impl Fronts {
    /// Fronts from a front index per point. Every index below the largest
    /// should be used; an unused one gives an empty front at that position
    /// (the sorting functions never produce one). Front indices must be
    /// below the number of points (`n` points fill at most `n` fronts), so
    /// the fronts take O(n) memory whatever the ranks.
    ///
    /// ```
    /// use loft_pareto::{Fronts, ParetoError};
    /// assert_eq!(Fronts::from_ranks(vec![0, 2, 2])?.fronts(), &[vec![0], vec![], vec![1, 2]]);
    /// assert_eq!(
    ///     Fronts::from_ranks(vec![0, usize::MAX]).unwrap_err(),
    ///     ParetoError::IndexOutOfRange { what: "front", index: usize::MAX, len: 2 }
    /// );
    /// # Ok::<(), ParetoError>(())
    /// ```
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] (`"front"`, naming the largest rank)
    /// if a rank is not below `rank.len()`.
    pub fn from_ranks(rank: Vec<usize>) -> Result<Self, ParetoError> {
        let n = rank.len();
        let count = match rank.iter().copied().max() {
            None => 0,
            Some(largest) if largest < n => largest + 1,
            Some(largest) => {
                return Err(ParetoError::IndexOutOfRange {
                    what: "front",
                    index: largest,
                    len: n,
                })
            }
        };
        let mut fronts = Self {
            rank,
            fronts: Vec::new(),
            spare: Vec::new(),
        };
        fronts.rebuild_fronts(count);
        Ok(fronts)
    }

    /// Mutable access to the rank vector, to be followed by [`Self::rebuild_fronts`].
    pub(crate) fn rank_buffer(&mut self) -> &mut Vec<usize> {
        &mut self.rank
    }

    /// Rebuilds the front lists from the rank vector.
    pub(crate) fn rebuild_fronts(&mut self, count: usize) {
        self.empty_fronts(count);
        for (i, &r) in self.rank.iter().enumerate() {
            self.fronts[r].push(i);
        }
    }

    /// Makes `count` empty front lists, reusing the vectors of the last sort.
    fn empty_fronts(&mut self, count: usize) {
        while self.fronts.len() > count {
            let mut front = self.fronts.pop().expect("length checked");
            front.clear();
            self.spare.push(front);
        }
        for front in &mut self.fronts {
            front.clear();
        }
        while self.fronts.len() < count {
            self.fronts.push(self.spare.pop().unwrap_or_default());
        }
    }

    /// Front index of every point (0-based).
    pub fn rank(&self) -> &[usize] {
        &self.rank
    }

    /// The fronts, best first; each ascending.
    pub fn fronts(&self) -> &[Vec<usize>] {
        &self.fronts
    }

    /// Front `k` (0-based).
    ///
    /// # Panics
    /// If `k >= self.len()`, like slice indexing; [`Self::try_front`]
    /// returns an error instead.
    pub fn front(&self, k: usize) -> &[usize] {
        &self.fronts[k]
    }

    /// Front `k` (0-based), checked.
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] (`"front"`) if `k >= self.len()`.
    pub fn try_front(&self, k: usize) -> Result<&[usize], ParetoError> {
        self.fronts
            .get(k)
            .map(Vec::as_slice)
            .ok_or(ParetoError::IndexOutOfRange {
                what: "front",
                index: k,
                len: self.fronts.len(),
            })
    }

    /// The first front (empty for an empty input).
    pub fn first(&self) -> &[usize] {
        self.fronts.first().map_or(&[], |f| f.as_slice())
    }

    /// Number of fronts.
    pub fn len(&self) -> usize {
        self.fronts.len()
    }

    /// Whether the input was empty.
    pub fn is_empty(&self) -> bool {
        self.fronts.is_empty()
    }

    /// Number of points sorted.
    pub fn points(&self) -> usize {
        self.rank.len()
    }
}

impl Clone for Fronts {
    fn clone(&self) -> Self {
        Self {
            rank: self.rank.clone(),
            fronts: self.fronts.clone(),
            spare: Vec::new(),
        }
    }
}

impl PartialEq for Fronts {
    fn eq(&self, other: &Self) -> bool {
        self.rank == other.rank && self.fronts == other.fronts
    }
}

impl Eq for Fronts {}

impl std::fmt::Debug for Fronts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fronts")
            .field("rank", &self.rank)
            .field("fronts", &self.fronts)
            .finish()
    }
}
