use springing::beam::DryModes;
use springing::response::condition::ResponseModel;
use springing::sections::coefficients::SectionSolver;
use springing::sections::hull::HullSections;
use springing::ship::{Condition, Ship};
use std::path::Path;

fn main() {
    let ship = Ship::from_file(Path::new(&std::env::args().nth(1).unwrap())).unwrap();
    let hull = ship.hull.as_ref().unwrap();
    let modes = DryModes::new(&ship.structure, &ship.analysis).unwrap();
    let wmax = modes.modes.last().unwrap().omega * 1.1;
    let grid: Vec<f64> = (0..80).map(|i| 0.02 + (wmax - 0.02) * i as f64 / 79.0).collect();
    let t = std::time::Instant::now();
    let sections = HullSections::new(hull, &grid, ship.gravity, ship.water_density, &SectionSolver::default(), &|_, _| {}).unwrap();
    eprintln!("sections {:?}", t.elapsed());
    let model = ResponseModel::new(&ship, hull, &modes, &sections);
    for w in &model.wet {
        println!("wet {} {:.4} rad/s (dry {:.4}) share {:.3} it {} conv {}", w.index, w.omega, modes.modes[w.index].omega, w.dry_share, w.iterations, w.converged);
    }
    let cond = Condition::from_knots_and_degrees(0.0, 180.0);
    let mid = model.cut_near(0.5 * ship.length_pp);
    for &w0 in &[0.05, 0.3, 0.6, 0.9, 1.2] {
        let f = model.frequency(&cond, w0).unwrap();
        let k = w0 * w0 / ship.gravity;
        let pitch = -modes.slope_at(1, 50.0) * f.coordinates[1];
        println!("w0 {w0}: heave {:.4} pitch/k {:.4} Mfs {:.4e} Mmd {:.4e} closure {:.1e}", f.coordinates[0].norm(), pitch.norm() / k, f.loads.moment_summation[mid].norm(), f.loads.moment_modal[mid].norm(), f.loads.closure);
    }
    let t = std::time::Instant::now();
    let base: Vec<f64> = (0..200).map(|i| 0.1 + 2.9 * i as f64 / 199.0).collect();
    let r = model.condition(Condition::from_knots_and_degrees(10.0, 180.0), &base, true);
    eprintln!("condition {:?} refined {}", t.elapsed(), r.refined);
    let x2 = r.coordinate(2);
    let (i, m) = x2.iter().enumerate().max_by(|a, b| a.1.norm().total_cmp(&b.1.norm())).unwrap();
    println!("peak 2-node {:.4e} at we {:.5}", m.norm(), r.frequencies[i].omega_encounter);
}
