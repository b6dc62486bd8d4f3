//! Load-robust ratios ours/glam and ours/nalgebra: the same kernels as `rotations`, run
//! interleaved (ours, glam, nalgebra, ours, …) many times, keeping each one's fastest round.
//!
//! `cargo bench -p qp-core --bench ratios`
//!
//! On a shared machine criterion's sequential groups drift with the load; taking the
//! minimum of interleaved rounds compares the three libraries under the same conditions.

#![allow(missing_docs)]
// Indexing several arrays in lockstep keeps the three kernels visibly identical; one main keeps
// the interleaving in one place.
#![allow(clippy::needless_range_loop, clippy::too_many_lines)]

use std::hint::black_box;
use std::time::Instant;

use nalgebra as na;
use qp_core::rng::SplitMix64;
use qp_core::{Quat, Vec3};

const N: usize = 1024;
const MANY: usize = 1_000_000;
const ROUNDS: usize = 60;

fn min_time(rounds: usize, reps: usize, fs: &mut [&mut dyn FnMut()]) -> Vec<f64> {
    let mut best = vec![f64::MAX; fs.len()];
    for _ in 0..rounds {
        for (i, f) in fs.iter_mut().enumerate() {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            best[i] = best[i].min(t.elapsed().as_secs_f64() / reps as f64);
        }
    }
    best
}

fn report(name: &str, per: usize, t: &[f64]) {
    let ns = |x: f64| x * 1e9 / per as f64;
    println!(
        "{name:<22} ours {:>7.2} ns  glam {:>7.2} ns  nalgebra {:>7.2} ns   ours/glam {:.2}  ours/nalgebra {:.2}",
        ns(t[0]),
        ns(t[1]),
        ns(t[2]),
        t[0] / t[1],
        t[0] / t[2]
    );
}

fn main() {
    let mut rng = SplitMix64::new(99);
    let q: Vec<Quat<f32>> = (0..N).map(|_| rng.unit_quat().cast()).collect();
    let r: Vec<Quat<f32>> = (0..N).map(|_| rng.unit_quat().cast()).collect();
    let v: Vec<Vec3<f32>> = (0..MANY)
        .map(|_| {
            Vec3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            )
            .cast()
        })
        .collect();
    let t: Vec<f32> = (0..N).map(|_| rng.next_f64() as f32).collect();
    let gq: Vec<glam::Quat> = q
        .iter()
        .map(|q| glam::Quat::from_xyzw(q.x, q.y, q.z, q.w))
        .collect();
    let gr: Vec<glam::Quat> = r
        .iter()
        .map(|q| glam::Quat::from_xyzw(q.x, q.y, q.z, q.w))
        .collect();
    let gv: Vec<glam::Vec3> = v.iter().map(|v| glam::Vec3::new(v.x, v.y, v.z)).collect();
    let nq: Vec<_> = q
        .iter()
        .map(|q| na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z)))
        .collect();
    let nr: Vec<_> = r
        .iter()
        .map(|q| na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z)))
        .collect();
    let nv: Vec<_> = v.iter().map(|v| na::Vector3::new(v.x, v.y, v.z)).collect();

    let (mut oq, mut og, mut on) = (q.clone(), gq.clone(), nq.clone());
    let times = min_time(
        ROUNDS,
        50,
        &mut [
            &mut || {
                for i in 0..N {
                    oq[i] = black_box(&q)[i] * r[i];
                }
                black_box(&oq);
            },
            &mut || {
                for i in 0..N {
                    og[i] = black_box(&gq)[i] * gr[i];
                }
                black_box(&og);
            },
            &mut || {
                for i in 0..N {
                    on[i] = black_box(&nq)[i] * nr[i];
                }
                black_box(&on);
            },
        ],
    );
    report("compose", N, &times);

    let (mut ov, mut ogv, mut onv) = (v[..N].to_vec(), gv[..N].to_vec(), nv[..N].to_vec());
    let times = min_time(
        ROUNDS,
        50,
        &mut [
            &mut || {
                for i in 0..N {
                    ov[i] = black_box(&q)[i].mul_vec3(v[i]);
                }
                black_box(&ov);
            },
            &mut || {
                for i in 0..N {
                    ogv[i] = black_box(&gq)[i] * gv[i];
                }
                black_box(&ogv);
            },
            &mut || {
                for i in 0..N {
                    onv[i] = black_box(&nq)[i] * nv[i];
                }
                black_box(&onv);
            },
        ],
    );
    report("rotate one vector", N, &times);

    let (mut bv, mut bgv, mut bnv) = (v.clone(), gv.clone(), nv.clone());
    let times = min_time(
        ROUNDS / 4,
        2,
        &mut [
            &mut || {
                black_box(q[0]).rotate_vectors(&mut bv);
                black_box(&bv);
            },
            &mut || {
                let m = glam::Mat3::from_quat(black_box(gq[0]));
                for x in &mut bgv {
                    *x = m * *x;
                }
                black_box(&bgv);
            },
            &mut || {
                let m = black_box(nq[0]).to_rotation_matrix();
                for x in &mut bnv {
                    *x = m * *x;
                }
                black_box(&bnv);
            },
        ],
    );
    report("rotate 10^6 vectors", MANY, &times);

    let times = min_time(
        ROUNDS,
        20,
        &mut [
            &mut || {
                for i in 0..N {
                    oq[i] = black_box(&q)[i].slerp(r[i], t[i]);
                }
                black_box(&oq);
            },
            &mut || {
                for i in 0..N {
                    og[i] = black_box(&gq)[i].slerp(gr[i], t[i]);
                }
                black_box(&og);
            },
            &mut || {
                for i in 0..N {
                    on[i] = black_box(&nq)[i].slerp(&nr[i], t[i]);
                }
                black_box(&on);
            },
        ],
    );
    report("slerp", N, &times);

    let times = min_time(
        ROUNDS,
        20,
        &mut [
            &mut || {
                for i in 0..N {
                    oq[i] = black_box(black_box(&q)[i].to_mat3()).to_quat();
                }
                black_box(&oq);
            },
            &mut || {
                for i in 0..N {
                    og[i] =
                        glam::Quat::from_mat3(&black_box(glam::Mat3::from_quat(black_box(&gq)[i])));
                }
                black_box(&og);
            },
            &mut || {
                for i in 0..N {
                    on[i] = na::UnitQuaternion::from_rotation_matrix(&black_box(
                        black_box(&nq)[i].to_rotation_matrix(),
                    ));
                }
                black_box(&on);
            },
        ],
    );
    report("quat→matrix→quat", N, &times);
}
