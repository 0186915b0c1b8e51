//! Counted operations per side per frame for every row of the core's
//! variant table, by running the real solver under the counting number
//! type, with the estimated SNES cost — for the Rigid and the Arc solve.
//!
//! `cargo bench --bench ops`

use umirope_harness::measure::opcount;
use umirope_harness::spec::SolveSpec;

fn main() {
    for solve in [SolveSpec::Rigid, SolveSpec::Arc] {
        let mut rows = opcount::count_all(solve);
        rows.push(opcount::source_material_row());
        println!(
            "Solve {solve}: per side per frame, taut (the solve runs every frame); SNES cost model in \
             umirope_harness::counts.\n"
        );
        println!("{}", opcount::markdown(&rows));
    }
}
