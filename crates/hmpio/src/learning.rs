//! Hierarchical learning: general leaders and ordinary followers (seed §4
//! Step 4, Eq. 21; spec §3.5–3.6, \[A6\], \[A7\]).

use loft_mpio::engine::{FollowerView, Hierarchy};
use loft_mpio::UniformSource;

use serde::{Deserialize, Serialize};

/// The distribution of `rand` in the learning error term `e · rand` of Eq. 21 (\[A6\]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum LearningNoise {
    /// `rand ~ U[0, 1]`, the paper's only definition of `rand` (default).
    #[default]
    Positive,
    /// `rand ~ U[-1, 1]`: unbiased, but not what the paper says.
    Symmetric,
}

/// Number of general leaders `L = ceil(p1 · N)` among `population` pigeons
/// (seed Step 4, \[A7\]), between 1 and `population`.
///
/// The ceiling forgives a product that misses an integer by floating-point
/// rounding only (`0.7 · 10` is `7.000000000000001` in binary; it gives 7, not 8).
///
/// ```
/// use loft_hmpio::leader_count;
/// assert_eq!(leader_count(0.9, 58), 53); // ceil(52.2)
/// assert_eq!(leader_count(0.7, 10), 7);
/// assert_eq!(leader_count(0.01, 20), 1);
/// assert_eq!(leader_count(1.0, 20), 20);
/// ```
pub fn leader_count(leader_fraction: f64, population: usize) -> usize {
    let exact = leader_fraction * population as f64;
    let nearest = exact.round();
    let leaders = if (exact - nearest).abs() <= 1e-9 * exact.abs().max(1.0) {
        nearest
    } else {
        exact.ceil()
    };
    (leaders as usize).clamp(1, population.max(1))
}

/// One repetition of Eq. 21, as drawn: learn dimension `dimension` (0-based;
/// the paper's `d* = ceil(rand · D)` minus 1) from the pigeon of rank
/// `teacher_rank` (`N_0^j = ceil(rand · (N_0^i - 1))`), with learning-error
/// draw `noise` (`U[0, 1]` or `U[-1, 1]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lesson {
    /// 0-based index of the learned dimension.
    pub dimension: usize,
    /// Rank `N_0^j` of the pigeon learned from, in `1..N_0^i`.
    pub teacher_rank: usize,
    /// The `rand` of `e · rand`.
    pub noise: f64,
}

/// `ceil(u · count)` guarded into `1..=count` (the seed's `[·]`, \[A7\]).
///
/// The ceiling is taken on the integer side: `t as usize` truncates (and
/// saturates: NaN and negatives give 0), one more if that is below `t`.
/// For every `t` this is `t.ceil() as usize` (above 2^52 every `f64` is an
/// integer, so nothing is added), without the call `f64::ceil` compiles to
/// on baseline x86-64.
#[inline]
fn ceiling_index(u: f64, count: usize) -> usize {
    let t = u * count as f64;
    let truncated = t as usize;
    let ceiling = if (truncated as f64) < t {
        truncated.saturating_add(1)
    } else {
        truncated
    };
    ceiling.clamp(1, count)
}

/// Draws one lesson for a follower of rank `rank >= 2` in `dimension`
/// variables: three draws, in the order `d*`, `j`, noise.
///
/// ```
/// use loft_hmpio::{draw_lesson, LearningNoise};
/// use loft_mpio::ScriptedUniforms;
/// // D = 5: ceil(0.5 * 5) = 3 -> dimension index 2; rank 7: ceil(0.1 * 6) = 1.
/// let lesson = draw_lesson(7, 5, LearningNoise::Symmetric, &mut ScriptedUniforms::new([0.5, 0.1, 0.25]));
/// assert_eq!((lesson.dimension, lesson.teacher_rank, lesson.noise), (2, 1, -0.5));
/// ```
#[inline]
pub fn draw_lesson<U: UniformSource + ?Sized>(
    rank: usize,
    dimension: usize,
    noise: LearningNoise,
    uniforms: &mut U,
) -> Lesson {
    debug_assert!(rank >= 2 && dimension >= 1);
    let d_star = ceiling_index(uniforms.next_uniform(), dimension);
    let teacher_rank = ceiling_index(uniforms.next_uniform(), rank - 1);
    let u = uniforms.next_uniform();
    let noise = match noise {
        LearningNoise::Positive => u,
        LearningNoise::Symmetric => 2.0 * u - 1.0,
    };
    Lesson {
        dimension: d_star - 1,
        teacher_rank,
        noise,
    }
}

/// The hierarchy of the modified MPIO: the pigeons of rank `<= ceil(p1 N)`
/// are general leaders; the others learn from upper ranks by Eq. 21.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HierarchicalLearning {
    /// `p1` in `(0, 1]`.
    pub leader_fraction: f64,
    /// `e` of Eq. 21.
    pub learning_error: f64,
    /// `s_l`: lessons per follower and round.
    pub learning_strength: usize,
    /// Distribution of the `rand` of `e · rand`.
    pub learning_noise: LearningNoise,
}

impl HierarchicalLearning {
    /// Applies one lesson (Eq. 21, resolved \[A6\]):
    /// `X_i(d*) = clamp(X_j^{Nc-1}(d*) + e · rand, X_L(d*), X_U(d*))`,
    /// reading the teacher's position from `X^{Nc-1}` (synchronous update).
    #[inline]
    pub fn apply(&self, lesson: &Lesson, view: &FollowerView<'_>, position: &mut [f64]) {
        let d = lesson.dimension;
        let teacher = view.position_of_rank(lesson.teacher_rank);
        position[d] = view
            .bounds
            .clamp(d, teacher[d] + self.learning_error * lesson.noise);
    }
}

impl Hierarchy for HierarchicalLearning {
    fn leaders(&self, population: usize) -> usize {
        leader_count(self.leader_fraction, population)
    }

    /// `s_l` lessons, each with a fresh `d*` and teacher `j` (\[A6\]); the
    /// dimensions not learned keep `X_i^{Nc-1}`; the velocity is unchanged.
    ///
    /// ```
    /// use loft_core::Bounds;
    /// use loft_hmpio::{HierarchicalLearning, LearningNoise};
    /// use loft_mpio::engine::{FollowerView, Hierarchy};
    /// use loft_mpio::ScriptedUniforms;
    /// // Three pigeons in 2-D; pigeon 2 has rank 3 and learns from ranks 1..=2.
    /// let previous = [0.1, 0.2,   0.7, 0.8,   0.4, 0.4];
    /// let order = [1, 0, 2]; // rank 1 = pigeon 1, rank 2 = pigeon 0
    /// let bounds = Bounds::unit(2)?;
    /// let view = FollowerView { rank: 3, order: &order, previous: &previous, dimension: 2, bounds: &bounds };
    /// let learning = HierarchicalLearning {
    ///     leader_fraction: 0.5, learning_error: 0.01, learning_strength: 1,
    ///     learning_noise: LearningNoise::Positive,
    /// };
    /// let mut x = [0.4, 0.4];
    /// // d* = ceil(0.9 * 2) = 2, j: ceil(0.4 * 2) = rank 1 (pigeon 1), noise 0.5.
    /// learning.follow(&view, &mut x, &mut ScriptedUniforms::new([0.9, 0.4, 0.5]));
    /// assert_eq!(x, [0.4, 0.8 + 0.005]);
    /// # Ok::<(), loft_core::ProblemError>(())
    /// ```
    fn follow(
        &self,
        view: &FollowerView<'_>,
        position: &mut [f64],
        uniforms: &mut dyn UniformSource,
    ) {
        for _ in 0..self.learning_strength {
            let lesson = draw_lesson(view.rank, view.dimension, self.learning_noise, uniforms);
            self.apply(&lesson, view, position);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ceiling_index_by_hand() {
        assert_eq!(ceiling_index(0.5, 5), 3); // ceil(2.5)
        assert_eq!(ceiling_index(0.4, 5), 2); // ceil(2.0) = 2: no step on an integer
        assert_eq!(ceiling_index(0.0, 5), 1); // ceil(0) = 0, guarded to 1
        assert_eq!(ceiling_index(0.999_999, 5), 5);
        assert_eq!(ceiling_index(1.0, 5), 5);
        assert_eq!(ceiling_index(f64::NAN, 5), 1);
        assert_eq!(ceiling_index(-3.0, 5), 1);
        assert_eq!(ceiling_index(f64::INFINITY, 5), 5);
    }

    proptest::proptest! {
        /// The integer-side ceiling equals `f64::ceil` for every draw (any
        /// `f64`, including NaN, infinities and values far beyond `[0, 1)`).
        #[test]
        fn ceiling_index_equals_the_float_ceiling(
            bits in proptest::num::u64::ANY,
            u in 0.0f64..1.0,
            count in 1usize..100_000,
        ) {
            let reference = |u: f64| ((u * count as f64).ceil() as usize).clamp(1, count);
            let any = f64::from_bits(bits);
            proptest::prop_assert_eq!(ceiling_index(any, count), reference(any));
            proptest::prop_assert_eq!(ceiling_index(u, count), reference(u));
        }
    }
}
