//! The answer of a subproblem: a few solutions in a fixed-capacity list (no allocation), and
//! whether they solve the equation exactly or are its least-squares answer.
//!
//! ```
//! use subproblem::sp::{sp3, Fit};
//! // No point of the unit circle about z is 3 away from (1, 0, 0): the farthest, (−1, 0, 0),
//! // is 2 away, one short.
//! let s = sp3([1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 3.0).unwrap();
//! assert_eq!(s.len(), 1);
//! assert!(matches!(s.fit(), Fit::LeastSquares { error } if (error - 1.0).abs() < 1e-15));
//! ```

/// How the returned solutions relate to the subproblem's equation.
///
/// ```
/// use subproblem::sp::{sp1, Fit};
/// let z = [0.0, 0.0, 1.0];
/// assert_eq!(sp1([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], z).unwrap().fit(), Fit::Exact);
/// let lifted = sp1([1.0, 0.0, 0.0], [0.0, 1.0, 0.5], z).unwrap();
/// assert!(matches!(lifted.fit(), Fit::LeastSquares { error } if (error - 0.5).abs() < 1e-15));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fit {
    /// Every solution satisfies the equation (to rounding: its residual is at most
    /// [`EXACT_TOLERANCE`] times the instance's size).
    Exact,
    /// The equation has no solution; the returned ones minimise its residual, and `error`
    /// is that minimal residual (the same for every returned solution).
    LeastSquares {
        /// The residual the least-squares solutions leave (a distance, in the inputs' units).
        error: f64,
    },
}

/// Relative residual below which a solution counts as exact: the residual divided by the
/// instance's size (the largest length among its inputs). Rounding in double precision
/// leaves about 1e-16; this leaves room for the few dozen operations of a subproblem.
///
/// ```
/// assert!(subproblem::sp::EXACT_TOLERANCE < 1e-12);
/// ```
pub const EXACT_TOLERANCE: f64 = 1e-13;

/// Up to `N` solutions of type `T` (an angle, or a tuple of angles as an array), with their
/// [`Fit`].
///
/// ```
/// use subproblem::sp::{sp4, Fit};
/// // hᵀ R(z, θ) x = 0 with h = y: the x-axis turned to be perpendicular to y.
/// let s = sp4([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.0).unwrap();
/// assert_eq!(s.fit(), Fit::Exact);
/// assert_eq!(s.len(), 2);
/// for &theta in s.iter() {
///     assert!(theta.sin().abs() < 1e-15);
/// }
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solutions<T: Copy, const N: usize> {
    values: [T; N],
    len: usize,
    fit: Fit,
}

impl<T: Copy + Default, const N: usize> Solutions<T, N> {
    /// An empty list that will hold exact solutions.
    ///
    /// ```
    /// use subproblem::sp::Solutions;
    /// let s: Solutions<f64, 2> = Solutions::new();
    /// assert!(s.is_empty());
    /// ```
    pub fn new() -> Self {
        Self {
            values: [T::default(); N],
            len: 0,
            fit: Fit::Exact,
        }
    }

    /// A list holding the one least-squares solution `value`, which leaves residual `error`.
    ///
    /// ```
    /// use subproblem::sp::{Fit, Solutions};
    /// let s: Solutions<f64, 2> = Solutions::least_squares(0.5, 1e-3);
    /// assert_eq!(s.fit(), Fit::LeastSquares { error: 1e-3 });
    /// assert_eq!(s.as_slice(), &[0.5]);
    /// ```
    pub fn least_squares(value: T, error: f64) -> Self {
        let mut s = Self::new();
        s.push(value);
        s.fit = Fit::LeastSquares { error };
        s
    }
}

impl<T: Copy + Default, const N: usize> Default for Solutions<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Copy, const N: usize> Solutions<T, N> {
    /// Appends a solution; returns `false` (and keeps the list) when it is full, which the
    /// subproblems never let happen because `N` is their largest count.
    ///
    /// ```
    /// use subproblem::sp::Solutions;
    /// let mut s: Solutions<f64, 1> = Solutions::new();
    /// assert!(s.push(1.0));
    /// assert!(!s.push(2.0));
    /// assert_eq!(s.as_slice(), &[1.0]);
    /// ```
    pub fn push(&mut self, value: T) -> bool {
        if self.len == N {
            return false;
        }
        self.values[self.len] = value;
        self.len += 1;
        true
    }

    /// Marks every solution as least-squares, with the residual `error` they leave.
    ///
    /// ```
    /// use subproblem::sp::{Fit, Solutions};
    /// let mut s: Solutions<f64, 2> = Solutions::new();
    /// s.push(0.0);
    /// s.set_fit(Fit::LeastSquares { error: 0.25 });
    /// assert!(!s.is_exact());
    /// ```
    pub fn set_fit(&mut self, fit: Fit) {
        self.fit = fit;
    }

    /// Marks the solutions as least-squares with residual `error` unless it is within
    /// [`EXACT_TOLERANCE`] of the instance's `size` (then they stay exact: an answer that
    /// rounding alone keeps from being exact).
    pub(crate) fn settle_fit(&mut self, error: f64, size: f64) {
        if error > EXACT_TOLERANCE * size {
            self.fit = Fit::LeastSquares { error };
        }
    }

    /// How the solutions relate to the equation.
    ///
    /// ```
    /// use subproblem::sp::{sp1, Fit};
    /// let s = sp1([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
    /// assert_eq!(s.fit(), Fit::Exact);
    /// ```
    pub fn fit(&self) -> Fit {
        self.fit
    }

    /// Whether the solutions are exact (not least-squares).
    ///
    /// ```
    /// use subproblem::sp::sp1;
    /// let s = sp1([1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
    /// assert!(!s.is_exact()); // a rotation cannot change the length
    /// ```
    pub fn is_exact(&self) -> bool {
        self.fit == Fit::Exact
    }

    /// The residual of the least-squares answer, or `None` when the solutions are exact.
    ///
    /// ```
    /// use subproblem::sp::sp1;
    /// let s = sp1([1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
    /// assert!((s.least_squares_error().unwrap() - 1.0).abs() < 1e-15);
    /// ```
    pub fn least_squares_error(&self) -> Option<f64> {
        match self.fit {
            Fit::Exact => None,
            Fit::LeastSquares { error } => Some(error),
        }
    }

    /// The number of solutions.
    ///
    /// ```
    /// use subproblem::sp::sp1;
    /// assert_eq!(sp1([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]).unwrap().len(), 1);
    /// ```
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no solution.
    ///
    /// ```
    /// use subproblem::sp::Solutions;
    /// assert!(Solutions::<f64, 4>::new().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The solutions as a slice.
    ///
    /// ```
    /// use subproblem::sp::sp1;
    /// let s = sp1([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
    /// assert!((s.as_slice()[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn as_slice(&self) -> &[T] {
        &self.values[..self.len]
    }

    /// The solutions one by one.
    ///
    /// ```
    /// use subproblem::sp::sp4;
    /// let s = sp4([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.5).unwrap();
    /// assert_eq!(s.iter().count(), 2);
    /// ```
    pub fn iter(&self) -> std::slice::Iter<'_, T> {
        self.as_slice().iter()
    }

    /// The first solution, if any (the only one for a least-squares answer).
    ///
    /// ```
    /// use subproblem::sp::sp1;
    /// let s = sp1([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
    /// assert!((s.first().unwrap().abs() - std::f64::consts::PI).abs() < 1e-15);
    /// ```
    pub fn first(&self) -> Option<T> {
        self.as_slice().first().copied()
    }
}

impl<'a, T: Copy, const N: usize> IntoIterator for &'a Solutions<T, N> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}
