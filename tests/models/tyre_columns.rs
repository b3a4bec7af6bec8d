//! An evaluator output by the column name of the reference CSVs and the
//! fixture (`tests/data/`), for the tyre tests.

use setupbench::tyre::TyreOutput;

/// The output `column` of `o` (SI; the CSV header's names).
pub fn value(o: &TyreOutput, column: &str) -> f64 {
    match column {
        "Fx" => o.fx,
        "Fy" => o.fy,
        "Mz" => o.mz,
        "Mx" => o.mx,
        "My" => o.my,
        "t" => o.trail,
        "Mzr" => o.mzr,
        "mux" => o.mux,
        "muy" => o.muy,
        "Kya" => o.kya,
        "Kxk" => o.kxk,
        "Re" => o.re,
        "omega" => o.omega,
        "Fx0" => o.fx0,
        "Fy0" => o.fy0,
        "Mz0" => o.mz0,
        _ => unreachable!("unknown column {column}"),
    }
}
