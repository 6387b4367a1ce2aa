//! A tile's light list and the previous tile's ([`Lists`]), whose plans the next tile copies.

use super::size::MAX_TILE_LIGHTS;
use crate::model::prepare::{LightPlan, Prepared};
use crate::types::Light;

/// A tile's light list (its lights' indices in the scene and their plans, `LightPlan::new`),
/// and the previous tile's (its last pass's). Neighboring tiles share most of their lights, and
/// both lists are in scene order: one walk through the previous list finds the plans it has,
/// which are copied rather than made again (on `examples/deferred.rs`'s frame, a plan costs
/// about 130 instructions to make and a tile has about 23 lights).
pub(crate) struct Lists {
    plans: [[LightPlan; MAX_TILE_LIGHTS]; 2],
    index: [[usize; MAX_TILE_LIGHTS]; 2],
    /// How many of each list are its tile's.
    len: [usize; 2],
    /// The list being filled (the other is the previous tile's).
    cur: usize,
    /// How far the walk through the previous list has come.
    seen: usize,
}

impl Lists {
    /// The lists, the one being filled first, then the previous one.
    fn split(&mut self) -> (Half<'_>, Half<'_>) {
        let [p0, p1] = &mut self.plans;
        let [i0, i1] = &mut self.index;
        let [l0, l1] = &mut self.len;
        if self.cur == 0 {
            ((p0, i0, l0), (p1, i1, l1))
        } else {
            ((p1, i1, l1), (p0, i0, l0))
        }
    }

    /// Starts a tile's list.
    pub(super) fn begin(&mut self) {
        self.seen = 0;
    }

    /// Light `i` of the scene (`light`) at place `k` of the tile's list: its plan copied from the
    /// previous tile's list where that has it, made for `pre` otherwise. The lights come in
    /// scene order.
    pub(super) fn put(&mut self, k: usize, i: usize, light: &Light, pre: &Prepared) {
        let mut seen = self.seen;
        let ((plans, index, _), (old_plans, old_index, old_len)) = self.split();
        let old = old_index.get(..*old_len).unwrap_or(&[]);
        while old.get(seen).is_some_and(|&j| j < i) {
            seen += 1;
        }
        let plan = match (old.get(seen), old_plans.get(seen)) {
            (Some(&j), Some(p)) if j == i => *p,
            _ => LightPlan::new(light, pre),
        };
        if let (Some(p), Some(x)) = (plans.get_mut(k), index.get_mut(k)) {
            *p = plan;
            *x = i;
        }
        self.seen = seen;
    }

    /// Ends the tile's list, its last pass's `k` lights: the next tile's previous list.
    pub(super) fn end(&mut self, k: usize) {
        let ((_, _, len), _) = self.split();
        *len = k;
        self.cur ^= 1;
    }

    /// The first `k` plans and indices of the tile's list.
    pub(super) fn current(&self, k: usize) -> (&[LightPlan], &[usize]) {
        let c = usize::from(self.cur != 0);
        let plans = self.plans.get(c).and_then(|p| p.get(..k));
        let index = self.index.get(c).and_then(|x| x.get(..k));
        (plans.unwrap_or(&[]), index.unwrap_or(&[]))
    }
}

/// One of [`Lists`]' lists: its plans, indices and length.
type Half<'l> = (
    &'l mut [LightPlan; MAX_TILE_LIGHTS],
    &'l mut [usize; MAX_TILE_LIGHTS],
    &'l mut usize,
);

impl Lists {
    /// Empty lists.
    pub(super) fn new() -> Self {
        Lists {
            plans: [[LightPlan::OFF; MAX_TILE_LIGHTS]; 2],
            index: [[0; MAX_TILE_LIGHTS]; 2],
            len: [0; 2],
            cur: 0,
            seen: 0,
        }
    }
}
