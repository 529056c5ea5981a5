//! Transient decay (docs/theory.md §10.5, §10.7): a short vertical force
//! pulse at the bow excites the hull; the free decay of q_2, analysed by
//! the matrix pencil, gives the wet 2-node frequency of the frequency
//! domain (an eigenvalue problem of §8.2, solved without the time domain)
//! within 0.5 % and the damping ratio expected from the structural and the
//! hydrodynamic damping at that frequency, ζ = vᵀ(B_s + B(ω))v /
//! (2ω vᵀ(a + A(ω))v) with v the wet shape, within 10 %. The strip
//! damping is frequency dependent, so the decay, which samples a band
//! around ω, is not a single exponential; 10 % is the acceptance.

use super::{simulate, AT_REST, AT_SPEED};
use springing::assessment::simulation::Excitation;

fn check(condition: usize) {
    let sim = simulate(
        condition,
        Excitation::Impulse {
            x: 280.0,
            impulse: 1e7,
            duration: 0.2,
        },
        Some(120.0),
        1,
    );
    let d = sim
        .decay
        .as_ref()
        .expect("an impulse gives a decay analysis");
    let frequency = d.mode.omega / d.wet_omega - 1.0;
    let damping = d.mode.damping_ratio / d.expected_damping_ratio - 1.0;
    assert!(
        frequency.abs() < 5e-3,
        "condition {condition}: frequency {:+.3} %",
        100.0 * frequency
    );
    assert!(
        damping.abs() < 0.1,
        "condition {condition}: damping ratio {:+.1} %",
        100.0 * damping
    );
}

#[test]
fn the_two_node_decay_at_rest() {
    check(AT_REST);
}

#[test]
fn the_two_node_decay_at_speed() {
    check(AT_SPEED);
}
