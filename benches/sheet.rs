//! Building and rendering the setup sheet of the embedded default setup:
//! every analysis (ride report, dampers, three spectral road runs, the
//! 17 x 25 yaw moment diagram), the three SVG plots, and the HTML.

use criterion::{Criterion, criterion_group, criterion_main};

use setupbench::setup::{EMBEDDED_DEFAULT_NAME, SetupOrigin, parse_embedded_default};
use setupbench::sheet::{build_sheet, render_html};

fn bench(c: &mut Criterion) {
    let setup = parse_embedded_default().unwrap();
    c.bench_function("sheet_html_default_setup", |b| {
        b.iter(|| {
            let sheet = build_sheet(
                &setupbench::kinematics::resolve(&setup).unwrap(),
                &SetupOrigin::Embedded,
                EMBEDDED_DEFAULT_NAME,
            )
            .unwrap();
            std::hint::black_box(render_html(&sheet))
        })
    });
    let sheet =
        build_sheet(&setupbench::kinematics::resolve(&setup).unwrap(), &SetupOrigin::Embedded, EMBEDDED_DEFAULT_NAME)
            .unwrap();
    c.bench_function("sheet_html_render_only", |b| b.iter(|| std::hint::black_box(render_html(&sheet))));
}

criterion_group!(benches, bench);
criterion_main!(benches);
