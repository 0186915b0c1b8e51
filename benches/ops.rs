//! Counted operations per side per frame for every variant, by running the
//! real solver under the counting number type, with the estimated SNES cost.
//!
//! `cargo bench --bench ops`

fn main() {
    let mut rows = umirope_harness::opcount::count_all();
    rows.push(umirope_harness::opcount::source_material_row());
    println!("Per side per frame, taut (the solve runs every frame); SNES cost model in umirope_harness::cost.\n");
    print!("{}", umirope_harness::opcount::markdown(&rows));
}
