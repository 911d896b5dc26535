//! Pieces of a host's communication step for a model that cuts it itself: on a grid laid from
//! the run's start, so that any host whose communication points are on the grid gets the same
//! pieces (one doStep, or one a second), and no piece is shorter than the shortest.

/// The shortest piece a step is cut into, s: a cut at a threshold's predicted crossing takes
/// the decision within a millisecond of it, as a 1 ms step takes it, and a grid point or a
/// step's end closer than this is passed rather than leave a sliver.
pub const SHORTEST_PIECE: f64 = 1e-3;

/// The length of the next piece from `since` (s from the run's start) on the grid of spacing
/// `grid`, at most `rest` (what is left of the host's step): to the grid's next point after
/// `since` (a point within a nanosecond of `since` is its own); a point closer than the
/// shortest piece to `since` (after a cut at a threshold) is passed, and so is the end of the
/// host's step closer than that beyond the point.
pub fn on_grid(since: f64, grid: f64, rest: f64) -> f64 {
    let next = (((since + 1e-9) / grid).floor() + 1.0) * grid;
    let piece = if next - since < SHORTEST_PIECE { next - since + grid } else { next - since };
    if piece >= rest - SHORTEST_PIECE {
        rest
    } else {
        piece
    }
}

/// The internal step a car asks its host's layer for: `internal_step` when one is given (the
/// layer cuts each communication step into equal steps), else none (infinite: the car cuts the
/// whole communication step into pieces of its own).
#[inline]
pub fn host_step(internal_step: f64) -> f64 {
    if internal_step > 0.0 {
        internal_step
    } else {
        f64::INFINITY
    }
}

/// A host's step from t over dt, walked in pieces whose lengths the car chooses as it goes: a
/// piece that reaches the step's end (or would pass it) ends exactly there.
pub struct Walk {
    t0: f64,
    end: f64,
}

impl Walk {
    pub fn new(t: f64, dt: f64) -> Self {
        Walk { t0: t, end: t + dt }
    }

    /// Where the next piece starts and how much of the host's step is left; None once walked.
    #[inline]
    pub fn rest(&self) -> Option<(f64, f64)> {
        (self.t0 < self.end).then_some((self.t0, self.end - self.t0))
    }

    /// Takes the next piece, of `length` or the rest if that is shorter: its start and length.
    #[inline]
    pub fn take(&mut self, length: f64) -> (f64, f64) {
        let t0 = self.t0;
        let t1 = if length >= self.end - t0 { self.end } else { t0 + length };
        self.t0 = t1;
        (t0, t1 - t0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_walk_takes_its_pieces_and_ends_on_the_hosts_step_end() {
        let mut w = Walk::new(10.0, 0.25);
        let mut taken = Vec::new();
        while let Some((t0, rest)) = w.rest() {
            taken.push(w.take(on_grid(t0, 0.1, rest)));
        }
        assert_eq!(taken.len(), 3);
        assert_eq!(taken[2].0 + taken[2].1, 10.25);
        assert!((taken[0].1 - 0.1).abs() < 1e-12 && (taken[2].1 - 0.05).abs() < 1e-12, "{taken:?}");
        // a piece longer than the rest ends at the end itself
        let mut w = Walk::new(1.0, 0.1);
        assert_eq!(w.take(5.0), (1.0, 0.1 + 1.0 - 1.0));
        assert!(w.rest().is_none());
    }

    #[test]
    fn the_pieces_end_on_the_grid_from_the_runs_start_and_none_is_a_sliver() {
        // from a grid point, and from just past one (a nanosecond of rounding is the point)
        assert_eq!(on_grid(0.0, 0.1, 1.0), 0.1);
        assert!((on_grid(0.3 + 1e-12, 0.1, 1.0) - 0.1).abs() < 1e-9);
        // after a cut between points: to the next point, or past it when it is closer than 1 ms
        assert!((on_grid(0.25, 0.1, 1.0) - 0.05).abs() < 1e-12);
        assert!((on_grid(0.2995, 0.1, 1.0) - 0.1005).abs() < 1e-12);
        // the host's step's end: taken when the grid's point is beyond it or within 1 ms of it
        assert_eq!(on_grid(0.0, 0.1, 0.07), 0.07);
        assert_eq!(on_grid(0.0, 0.1, 0.1005), 0.1005);
        assert!((on_grid(0.0, 0.1, 0.102) - 0.1).abs() < 1e-12);
    }
}
