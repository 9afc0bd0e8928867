//! Factoring a sum of products by its symbolic common factors: a bounded
//! search over the term × factor table (`a·b·c + a·b·d + a·e →
//! a·(b·(c + d) + e)`), after wrenfold's `factorizer.cc` (its table of
//! bitsets and the step "factor out of every term holding a factor the
//! factors all those terms share", ranked by multiplications saved), but
//! scored by the whole nested result: each step's inner sum and the rest
//! are factored again, and a step is taken only if it lowers the count.
//!
//! Terms are bitsets over the sum's distinct factors (a factor occurring
//! twice in a term is two factors, its first and its second occurrence),
//! so a table has at most 128 terms and 128 factors ([`MAX`]).

use std::collections::HashMap;

/// The largest number of terms, or of distinct factors, a table may have.
pub(super) const MAX: usize = 128;

/// One term of a factored sum: an original term less the factors taken out
/// of it on the way, or a product of factors times a factored sum.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Item {
    /// Term `index` of the sum, with only the factors `rest` left.
    Term(usize, u128),
    /// The product of the factors `common` times the sum of the items.
    Factored(u128, Vec<Item>),
}

/// How many evaluated steps one sum's search may take before it goes on
/// greedily (the best-ranked step only).
const BUDGET: usize = 256;

/// The factoring of the sum whose terms have the factors `terms` that uses
/// the fewest multiplications, if it uses fewer than the sum as it is
/// (`None` otherwise).
pub(super) fn factor(terms: &[u128]) -> Option<Vec<Item>> {
    let indexed: Vec<(usize, u128)> = terms.iter().copied().enumerate().collect();
    let mut search = Search {
        memo: HashMap::new(),
        budget: BUDGET,
    };
    let (cost, items) = search.solve(&indexed, 0);
    (cost < unfactored_cost(&indexed)).then_some(items)
}

/// The multiplications of a sum of products as they stand.
fn unfactored_cost(terms: &[(usize, u128)]) -> usize {
    terms
        .iter()
        .map(|&(_, f)| (f.count_ones() as usize).saturating_sub(1))
        .sum()
}

/// A (sub)sum's terms: (index in the sum, factors left).
type Terms = Vec<(usize, u128)>;

struct Search {
    memo: HashMap<Terms, (usize, Vec<Item>)>,
    budget: usize,
}

impl Search {
    /// The cheapest factoring found (multiplications, items).
    fn solve(&mut self, terms: &[(usize, u128)], depth: usize) -> (usize, Vec<Item>) {
        let base = unfactored_cost(terms);
        let as_is = || terms.iter().map(|&(i, f)| Item::Term(i, f)).collect();
        if terms.len() < 2 {
            return (base, as_is());
        }
        if let Some(found) = self.memo.get(terms) {
            return found.clone();
        }
        let width = match (self.budget, depth) {
            (0, _) => 1,
            (_, 0 | 1) => 4,
            (_, 2 | 3) => 2,
            _ => 1,
        };
        let mut best: (usize, Vec<Item>) = (base, as_is());
        for (common, taken) in ranked_steps(terms, width) {
            self.budget = self.budget.saturating_sub(1);
            let mut inner = Vec::new();
            let mut rest = Vec::new();
            for (k, &(i, f)) in terms.iter().enumerate() {
                if taken >> k & 1 == 1 {
                    inner.push((i, f & !common));
                } else {
                    rest.push((i, f));
                }
            }
            let (ci, ii) = self.solve(&inner, depth + 1);
            let (cr, ir) = self.solve(&rest, depth + 1);
            // the common factors' product times the inner sum
            let cost = common.count_ones() as usize + ci + cr;
            if cost < best.0 {
                let mut items = vec![Item::Factored(common, ii)];
                items.extend(ir);
                best = (cost, items);
            }
        }
        self.memo.insert(terms.to_vec(), best.clone());
        best
    }
}

/// The `width` steps saving the most multiplications: for each factor, the
/// terms holding it (positions, as bits) and the factors all of them share,
/// scored `|shared| · (|terms| − 1)`; a step found twice is kept once.
fn ranked_steps(terms: &[(usize, u128)], width: usize) -> Vec<(u128, u128)> {
    let all = terms.iter().fold(0u128, |a, &(_, f)| a | f);
    let mut ranked: Vec<(usize, u128, u128)> = Vec::new();
    let mut bits = all;
    while bits != 0 {
        let v = bits.trailing_zeros();
        bits &= bits - 1;
        let mut taken = 0u128;
        let mut common = u128::MAX;
        for (k, &(_, f)) in terms.iter().enumerate() {
            if f >> v & 1 == 1 {
                taken |= 1 << k;
                common &= f;
            }
        }
        let n = taken.count_ones() as usize;
        if n < 2 || ranked.iter().any(|&(_, c, t)| c == common && t == taken) {
            continue;
        }
        let score = common.count_ones() as usize * (n - 1);
        let at = ranked.partition_point(|&(s, _, _)| s >= score);
        if at < width {
            ranked.insert(at, (score, common, taken));
            ranked.truncate(width);
        }
    }
    ranked.into_iter().map(|(_, c, t)| (c, t)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_common_factors() {
        // a·b·c + a·b·d + a·e over factors a = 0, b = 1, c = 2, d = 3, e = 4:
        // a·(b·(c + d) + e), two multiplications instead of five
        let terms = [0b00111, 0b01011, 0b10001];
        let items = factor(&terms).expect("factors");
        assert_eq!(
            items,
            vec![Item::Factored(
                0b00001,
                vec![
                    Item::Factored(0b00010, vec![Item::Term(0, 0b100), Item::Term(1, 0b1000)]),
                    Item::Term(2, 0b10000),
                ]
            )]
        );
    }

    #[test]
    fn nothing_shared_nothing_done() {
        assert_eq!(factor(&[0b0011, 0b1100]), None);
        // a·b + a: a·(b + 1) saves nothing
        assert_eq!(factor(&[0b11, 0b01]), None);
    }
}
