//! Coverage recorded as a rasterizer gives it, to be given to another sink later: how a fill
//! is rasterized on one thread and composited on another, in document order
//! (`svg::draw` rasterizes the paths ahead of the compositing on every core).

use super::{RowSink, RUN_MIN};

/// One call the rasterizer made: a span of coverage values (kept in [`Recorded::bytes`]
/// from `at`), or a run of one value.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Call {
    Span { y: u32, x0: u32, at: u32, len: u32 },
    Run { y: u32, x0: u32, len: u32, cov: u8 },
}

impl Call {
    #[inline]
    fn y(self) -> u32 {
        match self {
            Call::Span { y, .. } | Call::Run { y, .. } => y,
        }
    }
}

/// The spans and runs of one fill's coverage, in the order the rasterizer gave them.
/// [`Recorded::replay`] gives them to another sink in the same order, so that it composites
/// the same pixels as if it had been given them by the rasterizer (a sink that asks for
/// runs of [`RUN_MIN`] pixels, the default, is given exactly the calls it would have been;
/// one that asks for longer runs is given the same coverage, with some runs shorter than it
/// asked for).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Recorded {
    calls: Vec<Call>,
    bytes: Vec<u8>,
    /// The rows given coverage, `y0 .. y1`.
    rows: Option<(u32, u32)>,
    /// Whether the calls came in order of their rows.
    ordered: bool,
}

impl Recorded {
    /// Nothing recorded yet.
    pub(crate) fn new() -> Recorded {
        Recorded {
            calls: Vec::new(),
            bytes: Vec::new(),
            rows: None,
            ordered: true,
        }
    }

    /// Give the calls for rows `rows` to `sink`, in order: for rows shared among threads
    /// (the calls of one row keep their order, and rows do not touch each other's pixels).
    pub(crate) fn replay_rows(&self, rows: core::ops::Range<u32>, sink: &mut impl RowSink) {
        let Some((y0, y1)) = self.rows else {
            return;
        };
        if rows.end <= y0 || rows.start >= y1 {
            return;
        }
        // In row order (as the rasterizers give them), the rows' calls are one stretch.
        let calls = if self.ordered {
            let a = self.calls.partition_point(|c| c.y() < rows.start);
            let b = self.calls.partition_point(|c| c.y() < rows.end);
            &self.calls[a..b]
        } else {
            &self.calls[..]
        };
        for &c in calls {
            if rows.contains(&c.y()) {
                self.give(c, sink);
            }
        }
    }

    /// The rows given coverage, `y0 .. y1` (`None` when there are none).
    pub(crate) fn rows(&self) -> Option<(u32, u32)> {
        self.rows
    }

    #[inline]
    fn give(&self, c: Call, sink: &mut impl RowSink) {
        match c {
            Call::Span { y, x0, at, len } => {
                sink.span(y, x0, &self.bytes[at as usize..(at + len) as usize])
            }
            Call::Run { y, x0, len, cov } => sink.run(y, x0, len, cov),
        }
    }

    /// Note a call for row `y`, before it is pushed.
    fn grow(&mut self, y: u32) {
        if self.calls.last().is_some_and(|c| c.y() > y) {
            self.ordered = false;
        }
        self.rows = Some(
            self.rows
                .map_or((y, y + 1), |(a, b)| (a.min(y), b.max(y + 1))),
        );
    }
}

impl RowSink for Recorded {
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        let len = cov.len() as u32;
        self.grow(y);
        let at = self.bytes.len() as u32;
        self.bytes.extend_from_slice(cov);
        self.calls.push(Call::Span { y, x0, at, len });
    }

    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        self.grow(y);
        self.calls.push(Call::Run { y, x0, len, cov });
    }

    #[inline]
    fn run_min(&self) -> usize {
        RUN_MIN
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sink that writes what it is given into a grid, runs and spans alike.
    struct Grid(Vec<u8>, Vec<(bool, u32)>);

    impl RowSink for Grid {
        fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
            for (i, &c) in cov.iter().enumerate() {
                self.0[y as usize * 8 + x0 as usize + i] = c;
            }
            self.1.push((false, y));
        }
        fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
            for i in 0..len {
                self.0[y as usize * 8 + (x0 + i) as usize] = cov;
            }
            self.1.push((true, y));
        }
    }

    #[test]
    fn rows_replayed_get_their_calls_in_the_order_they_came() {
        for ordered in [true, false] {
            let mut r = Recorded::new();
            if !ordered {
                r.span(5, 0, &[7]);
            }
            r.span(1, 2, &[9]);
            r.run(1, 0, 8, 255);
            r.span(1, 2, &[4]);
            r.span(3, 1, &[1, 2, 3]);
            assert_eq!(r.ordered, ordered);
            let mut all = Grid(vec![0; 64], Vec::new());
            r.replay_rows(0..8, &mut all);
            // Row 1: the span, then the run over it, then the span over that.
            assert_eq!(&all.0[8..16], &[255, 255, 4, 255, 255, 255, 255, 255]);
            assert_eq!(&all.0[24..28], &[0, 1, 2, 3]);
            // Rows in parts give the same pixels, each part only its own rows.
            let mut parts = Grid(vec![0; 64], Vec::new());
            for rows in [0..2, 2..3, 3..4, 4..8] {
                let before = parts.1.len();
                r.replay_rows(rows.clone(), &mut parts);
                assert!(parts.1[before..].iter().all(|&(_, y)| rows.contains(&y)));
            }
            assert_eq!(parts.0, all.0);
            assert_eq!(parts.1.len(), all.1.len());
        }
    }
}
