//! Rainflow counting of a time series and Palmgren–Miner damage of the
//! counted cycles (docs/theory.md §9.6): the time-domain counterpart of the
//! spectral damage rates of [`crate::seas::fatigue`].
//!
//! **Turning points.** A series is first reduced to its peaks and valleys:
//! runs of equal values (plateaus) are merged into one point, then every
//! point where the slope changes sign is kept, and so are the first and the
//! last point.
//!
//! **Counting** (ASTM E1049-85 (Reapproved 2017), §5.4.4, the three-point
//! method). With S the starting point of the history and, among the points
//! not yet discarded, X the range of the two most recent and Y the range of
//! the two before them (sharing a point):
//!
//! 1. read the next turning point (none left: go to 6);
//! 2. with fewer than three points, go to 1; form X and Y;
//! 3. if |X| < |Y|, go to 1;
//! 4. if Y contains S, go to 5; otherwise count Y as one cycle, discard its
//!    two points and go to 2;
//! 5. count Y as a half cycle, discard its first point (S moves to its
//!    second point) and go to 2;
//! 6. count every range of the points left (the residue) as a half cycle.
//!
//! The points not discarded form a stack whose bottom is S, so step 4 pops
//! two points below the top and step 5 advances the bottom: every point is
//! pushed once and discarded at most once, O(N) in time and memory. A cycle
//! from a to b has range |b − a| and mean (a + b)/2.
//!
//! **Damage** (Miner 1945): D = Σᵢ nᵢ / N(Sᵢ) with nᵢ = 1 or ½ and N(S) the
//! S–N curve of [`crate::seas::fatigue::cycles_to_failure`] (S in MPa; a
//! zero range does no damage).

use crate::seas::fatigue::cycles_to_failure;
use crate::ship::SnCurve;

/// One counted cycle (or half cycle) of a series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycle {
    /// Range |b − a| of the cycle, in the units of the series.
    pub range: f64,
    /// Mean (a + b)/2.
    pub mean: f64,
    /// 1.0 for a full cycle, 0.5 for a half cycle.
    pub count: f64,
}

impl Cycle {
    fn between(a: f64, b: f64, count: f64) -> Cycle {
        Cycle {
            range: (b - a).abs(),
            mean: 0.5 * (a + b),
            count,
        }
    }
}

/// The turning points (peaks and valleys) of `x`: plateaus (equal
/// neighbours) merged into one point, the first and the last point kept.
/// A constant series gives its one value; an empty series nothing.
pub fn turning_points(x: &[f64]) -> Vec<f64> {
    let mut points: Vec<f64> = Vec::new();
    for &v in x {
        match points.len() {
            0 => points.push(v),
            _ if v == points[points.len() - 1] => {} // a plateau
            1 => points.push(v),
            n => {
                let (a, b) = (points[n - 2], points[n - 1]);
                if (b - a) * (v - b) > 0.0 {
                    points[n - 1] = v; // still rising (falling): b was no turn
                } else {
                    points.push(v);
                }
            }
        }
    }
    points
}

/// Rainflow counting of the series `x` (ASTM E1049-85 (2017) §5.4.4, see the
/// module documentation): full cycles in the order they close, then the
/// residue's half cycles from the oldest to the newest.
pub fn rainflow(x: &[f64]) -> Vec<Cycle> {
    let mut stack: Vec<f64> = Vec::new();
    let mut start = 0; // index in `stack` of the starting point S
    let mut cycles = Vec::new();
    for p in turning_points(x) {
        stack.push(p);
        while stack.len() - start >= 3 {
            let n = stack.len();
            let x_range = (stack[n - 1] - stack[n - 2]).abs();
            let y_range = (stack[n - 2] - stack[n - 3]).abs();
            if x_range < y_range {
                break;
            }
            if n - start == 3 {
                // Y contains S: a half cycle, S moves to Y's second point.
                cycles.push(Cycle::between(stack[start], stack[start + 1], 0.5));
                start += 1;
            } else {
                cycles.push(Cycle::between(stack[n - 3], stack[n - 2], 1.0));
                stack[n - 3] = stack[n - 1];
                stack.truncate(n - 2);
            }
        }
    }
    if stack.len() > start {
        cycles.extend(
            stack[start..]
                .windows(2)
                .map(|w| Cycle::between(w[0], w[1], 0.5)),
        );
    }
    cycles
}

/// Palmgren–Miner damage Σ count / N(range) of counted `cycles` (ranges in
/// MPa) on the S–N `curve`.
pub fn miner_damage(curve: &SnCurve, cycles: &[Cycle]) -> f64 {
    cycles
        .iter()
        .map(|c| c.count / cycles_to_failure(curve, c.range))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ranges_and_counts(cycles: &[Cycle]) -> Vec<(f64, f64)> {
        let mut by_range: Vec<(f64, f64)> = Vec::new();
        for c in cycles {
            match by_range.iter_mut().find(|(r, _)| *r == c.range) {
                Some(entry) => entry.1 += c.count,
                None => by_range.push((c.range, c.count)),
            }
        }
        by_range.sort_by(|a, b| a.0.total_cmp(&b.0));
        by_range
    }

    /// ASTM E1049-85 (Reapproved 2017) §5.4.4, Fig. 6 (rainflow counting
    /// example) and its table of counts: the load history A … I = −2, 1, −3,
    /// 5, −1, 3, −4, 4, −2 gives ranges 3 (0.5: A–B), 4 (1.5: B–C, E–F),
    /// 6 (0.5: H–I), 8 (1.0: C–D, G–H), 9 (0.5: D–G), none of 5, 7, 10.
    /// Integers: exact. The events in the order the standard's steps reach
    /// them, with their means, are checked too.
    #[test]
    fn astm_e1049_worked_example() {
        let history = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let cycles = rainflow(&history);
        assert_eq!(
            ranges_and_counts(&cycles),
            vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
        );
        // A–B, B–C half; E–F full; C–D half; residue D–G, G–H, H–I.
        let events: Vec<(f64, f64, f64)> =
            cycles.iter().map(|c| (c.range, c.mean, c.count)).collect();
        assert_eq!(
            events,
            vec![
                (3.0, -0.5, 0.5),
                (4.0, -1.0, 0.5),
                (4.0, 1.0, 1.0),
                (8.0, 1.0, 0.5),
                (9.0, 0.5, 0.5),
                (8.0, 0.0, 0.5),
                (6.0, 1.0, 0.5),
            ]
        );
        // Each point repeated (plateaus) and intermediate points on the
        // slopes change nothing.
        let doubled: Vec<f64> = history.iter().flat_map(|&v| [v, v]).collect();
        assert_eq!(rainflow(&doubled), cycles);
        let sloped: Vec<f64> = history
            .windows(2)
            .flat_map(|w| [w[0], 0.5 * (w[0] + w[1])])
            .chain([history[8]])
            .collect();
        assert_eq!(rainflow(&sloped), cycles);
    }

    /// A cosine of amplitude A over N whole periods (64 samples a period,
    /// starting and ending on a peak) has 2N + 1 turning points, every range
    /// 2A: N cycles of range 2A in all (whatever mix of full and half cycles
    /// the rounding of the sampled peaks gives). Tolerance 1e-12 × A: the
    /// rounding of cos at the sampled peaks.
    #[test]
    fn a_cosine_of_n_periods_gives_n_cycles_of_range_2a() {
        let (amplitude, periods, per) = (3.5, 40usize, 64usize);
        let x: Vec<f64> = (0..=periods * per)
            .map(|i| amplitude * (2.0 * std::f64::consts::PI * i as f64 / per as f64).cos())
            .collect();
        assert_eq!(turning_points(&x).len(), 2 * periods + 1);
        let cycles = rainflow(&x);
        let total: f64 = cycles.iter().map(|c| c.count).sum();
        assert_eq!(total, periods as f64);
        for c in &cycles {
            assert!((c.range - 2.0 * amplitude).abs() < 1e-12 * amplitude);
            assert!(c.mean.abs() < 1e-12 * amplitude);
        }
    }

    /// A small cycle inside a large one is a full cycle; the large one is
    /// a half cycle from S and the residue: 0, 10, 4, 6, −10 gives 4–6 (full),
    /// then 0–10 (half, Y contains S) and the residue 10–(−10) (half).
    #[test]
    fn an_inner_cycle_closes_as_a_full_cycle() {
        let cycles = rainflow(&[0.0, 10.0, 4.0, 6.0, -10.0]);
        assert_eq!(
            cycles,
            vec![
                Cycle::between(4.0, 6.0, 1.0),
                Cycle::between(0.0, 10.0, 0.5),
                Cycle::between(10.0, -10.0, 0.5),
            ]
        );
    }

    /// Plateaus: equal neighbours are one point, at a turn or on a slope;
    /// the first and last points are kept, a slope's interior is not.
    #[test]
    fn turning_points_merge_plateaus() {
        assert_eq!(
            turning_points(&[0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 2.0, 2.0, 3.0, 3.0]),
            vec![0.0, 1.0, 0.0, 3.0]
        );
        assert_eq!(turning_points(&[1.0, 1.0, 2.0, 3.0]), vec![1.0, 3.0]);
        assert_eq!(turning_points(&[5.0, 4.0, 4.0, 5.0]), vec![5.0, 4.0, 5.0]);
    }

    /// Empty and short series: nothing to count below two distinct values;
    /// two values are one half cycle.
    #[test]
    fn empty_and_short_series() {
        assert!(turning_points(&[]).is_empty());
        assert!(rainflow(&[]).is_empty());
        assert_eq!(turning_points(&[2.0]), vec![2.0]);
        assert!(rainflow(&[2.0]).is_empty());
        assert!(rainflow(&[2.0, 2.0, 2.0]).is_empty());
        assert_eq!(rainflow(&[1.0, 3.0]), vec![Cycle::between(1.0, 3.0, 0.5)]);
        assert_eq!(
            rainflow(&[1.0, 3.0, 2.0]),
            vec![Cycle::between(1.0, 3.0, 0.5), Cycle::between(3.0, 2.0, 0.5)]
        );
    }

    /// Miner's sum on a single-slope curve: Σ n S^m / a exactly (to
    /// rounding, 1e-14); zero ranges add nothing.
    #[test]
    fn miner_damage_sums_counts_over_cycles_to_failure() {
        let curve = SnCurve {
            m: 3.0,
            log_a: 12.164,
            knee_cycles: None,
            m_after_knee: 3.0,
        };
        let cycles = rainflow(&[-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]);
        let a = 10f64.powf(curve.log_a);
        let expected = (0.5 * 27.0 + 1.5 * 64.0 + 0.5 * 216.0 + 512.0 + 0.5 * 729.0) / a;
        let got = miner_damage(&curve, &cycles);
        assert!((got / expected - 1.0).abs() < 1e-14, "{got} vs {expected}");
        let zero = [Cycle {
            range: 0.0,
            mean: 1.0,
            count: 1.0,
        }];
        assert_eq!(miner_damage(&curve, &zero), 0.0);
    }
}
