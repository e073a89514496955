//! Every computation ends: a work budget per solve and cooperative cancellation.
//!
//! **Work.** The full model's cost is counted in multiply-adds as its two dominant
//! operations have them: an evaluation of the discrete equations on `n` rings costs `n^2`
//! (the influence matrix applied to the pressures) and a factorisation of the Jacobian of
//! `m` contact rings `m^3 / 3`. A solve that spends more than its limit
//! (`crate::SolverConfig::work_limit`, default [`default_work_limit`]) stops with
//! [`crate::SolveError::WorkLimit`]: the count is deterministic (the same inputs stop at
//! the same point on any machine), unlike a time limit.
//!
//! **Cancellation.** A [`Cancel`] token, cloned into a `crate::Solver`
//! (`crate::Solver::with_cancel`), into the boundary-element iterations and into an
//! uncertainty run, is checked where work is counted, so a cancelled computation ends
//! within one Newton iteration (or one boundary-element iteration, or one sample) of the
//! cancellation: a server frees the worker of a timed-out request.
//!
//! The meter is per thread: a solve installs it ([`Meter::install`]) on the thread that
//! computes it (a batch's cases each on their own rayon thread), and the numerics charge
//! it with [`spend`] without passing it through every signature.

use std::cell::Cell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// The default work limit of one solve on the graded grids, multiply-adds: 2e10, 20 to
/// 30 s of one core of this project's 2-core Xeon at the rates the solver reaches there
/// (0.7 to 1e9 a second on its small matrices). Measured: Table 1 spends 1.3e5 (4.2e8 at
/// accuracy 1e-8), the parametric study's cases at most 3e7, hardness-limited cases near
/// the Hertz limit (alpha 1e-9 to 1e-12, E'/H_mic = 1000) up to 7.9e8: 25 times below it.
/// What exceeds it is a case the solver cannot answer in bounded time.
pub const DEFAULT_WORK_LIMIT: u64 = 20_000_000_000;

/// With a fixed grid of `n` rings the default limit is at least this many factorisations
/// of it (`n^3 / 3` each): a 4000-ring reference solve spends 2 to 4 factorisations
/// (2.1e10 to 3.4e10, 1.5 to 3 s), its default limit is 6.4e11 (about 90 s).
pub const FIXED_GRID_FACTORISATIONS: u64 = 30;

/// The default work limit of a solve: [`DEFAULT_WORK_LIMIT`], or with a fixed grid of
/// `rings` rings [`FIXED_GRID_FACTORISATIONS`] factorisations of it if that is more.
pub fn default_work_limit(rings: Option<usize>) -> u64 {
    let fixed = rings.map_or(0, |n| {
        let n = n as u64;
        FIXED_GRID_FACTORISATIONS.saturating_mul(n.saturating_pow(3) / 3)
    });
    DEFAULT_WORK_LIMIT.max(fixed)
}

/// A cancellation flag shared between the one who may cancel (a server's timeout) and the
/// computation; cheap to clone. Optionally with a deadline, after which it counts as
/// cancelled.
#[derive(Debug, Clone, Default)]
pub struct Cancel {
    flag: Arc<AtomicBool>,
    deadline: Option<Instant>,
}

impl Cancel {
    /// A token not cancelled yet, without a deadline.
    pub fn new() -> Self {
        Self::default()
    }

    /// A token that also counts as cancelled from `deadline` on.
    pub fn with_deadline(deadline: Instant) -> Self {
        Self {
            flag: Arc::default(),
            deadline: Some(deadline),
        }
    }

    /// Cancels the computations holding this token (or a clone of it).
    pub fn cancel(&self) {
        self.flag.store(true, Ordering::Relaxed);
    }

    /// Whether it was cancelled or its deadline has passed.
    pub fn is_cancelled(&self) -> bool {
        self.flag.load(Ordering::Relaxed) || self.deadline.is_some_and(|d| Instant::now() >= d)
    }
}

impl PartialEq for Cancel {
    /// The same token (or a clone of it).
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.flag, &other.flag) && self.deadline == other.deadline
    }
}

/// Why a metered computation stopped early.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// It spent more than its limit (the work spent, the limit).
    Exhausted {
        /// Work spent, multiply-adds.
        spent: u64,
        /// The limit.
        limit: u64,
    },
    /// Its token was cancelled.
    Cancelled,
}

#[derive(Debug, Clone)]
struct State {
    spent: u64,
    limit: u64,
    cancel: Option<Cancel>,
    /// Set once it stopped (later checks answer at once).
    stopped: Option<Stop>,
}

thread_local! {
    static METER: Cell<Option<Box<State>>> = const { Cell::new(None) };
}

/// The meter of the computation on this thread, while it is installed; the previous one
/// (a solve inside a metered computation) is restored when this is dropped.
#[derive(Debug)]
pub struct Meter {
    previous: Option<Box<State>>,
    spent_before: u64,
}

impl Meter {
    /// Installs a meter with `limit` and `cancel` on this thread. A meter already
    /// installed (an enclosing solve) keeps its own count: this one's spending is added
    /// to it when this is dropped, and the tighter of the two limits holds.
    pub fn install(limit: u64, cancel: Option<&Cancel>) -> Self {
        let previous = METER.with(Cell::take);
        let (limit, cancel, spent_before) = match &previous {
            Some(p) => (
                limit.min(p.limit.saturating_sub(p.spent)),
                cancel.cloned().or_else(|| p.cancel.clone()),
                p.spent,
            ),
            None => (limit, cancel.cloned(), 0),
        };
        METER.with(|m| {
            m.set(Some(Box::new(State {
                spent: 0,
                limit,
                cancel,
                stopped: None,
            })))
        });
        Self {
            previous,
            spent_before,
        }
    }

    /// Work spent under this meter so far.
    pub fn spent(&self) -> u64 {
        spent()
    }
}

impl Drop for Meter {
    fn drop(&mut self) {
        let mine = METER.with(Cell::take);
        if let Some(mut p) = self.previous.take() {
            p.spent = self
                .spent_before
                .saturating_add(mine.map_or(0, |m| m.spent));
            METER.with(|m| m.set(Some(p)));
        }
    }
}

/// Charges `work` multiply-adds to this thread's meter (nothing without one) and checks
/// its limit and its token: `Err` once either stops the computation.
#[inline]
pub fn spend(work: u64) -> Result<(), Stop> {
    METER.with(|m| {
        let Some(mut s) = m.take() else {
            return Ok(());
        };
        let out = match s.stopped {
            Some(stop) => Err(stop),
            None => {
                s.spent = s.spent.saturating_add(work);
                let stop = if s.spent > s.limit {
                    Some(Stop::Exhausted {
                        spent: s.spent,
                        limit: s.limit,
                    })
                } else if s.cancel.as_ref().is_some_and(Cancel::is_cancelled) {
                    Some(Stop::Cancelled)
                } else {
                    None
                };
                s.stopped = stop;
                stop.map_or(Ok(()), Err)
            }
        };
        m.set(Some(s));
        out
    })
}

/// Work spent under this thread's meter so far (0 without one).
pub fn spent() -> u64 {
    METER.with(|m| {
        let s = m.take();
        let spent = s.as_ref().map_or(0, |s| s.spent);
        m.set(s);
        spent
    })
}

/// Whether this thread's computation has been stopped (without charging anything).
pub fn stopped() -> Option<Stop> {
    spend(0).err()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_meter_stops_at_its_limit_and_nests() {
        assert_eq!(spend(u64::MAX), Ok(()), "no meter: nothing is counted");
        let outer = Meter::install(100, None);
        assert_eq!(spend(60), Ok(()));
        {
            let inner = Meter::install(1000, None);
            // the enclosing meter's remaining 40 hold
            assert_eq!(spend(30), Ok(()));
            assert_eq!(inner.spent(), 30);
            assert_eq!(
                spend(20),
                Err(Stop::Exhausted {
                    spent: 50,
                    limit: 40
                })
            );
            // stopped stays stopped
            assert!(stopped().is_some());
        }
        assert_eq!(outer.spent(), 110);
        assert!(
            spend(0).is_err(),
            "the enclosing meter is over its limit too"
        );
        drop(outer);
        assert_eq!(spend(1), Ok(()));
    }

    #[test]
    fn a_cancelled_token_stops_the_next_charge() {
        let token = Cancel::new();
        let _m = Meter::install(u64::MAX, Some(&token));
        assert_eq!(spend(1), Ok(()));
        token.clone().cancel();
        assert_eq!(spend(1), Err(Stop::Cancelled));
        let late = Cancel::with_deadline(Instant::now());
        assert!(late.is_cancelled());
    }
}
