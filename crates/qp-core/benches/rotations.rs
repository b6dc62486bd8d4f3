//! qp-core against glam and nalgebra on the same inputs (f32).
//!
//! `cargo bench -p qp-core --bench rotations -- --warm-up-time 1 --measurement-time 2`
//!
//! Each group has `ours`, `glam` and `nalgebra` variants doing the same work on the same
//! data: a batch of `N` independent operations per iteration (so the loop, not the call
//! overhead, is measured), or 10⁶ vectors for the batch rotation.

#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra as na;
use qp_core::rng::SplitMix64;
use qp_core::{Mat3, Quat, Vec3};

const N: usize = 1024;
const MANY: usize = 1_000_000;

struct Data {
    q: Vec<Quat<f32>>,
    r: Vec<Quat<f32>>,
    v: Vec<Vec3<f32>>,
    t: Vec<f32>,
}

fn data(n: usize) -> Data {
    let mut rng = SplitMix64::new(99);
    let mut q = Vec::with_capacity(n);
    let mut r = Vec::with_capacity(n);
    let mut v = Vec::with_capacity(n);
    let mut t = Vec::with_capacity(n);
    for _ in 0..n {
        q.push(rng.unit_quat().cast::<f32>());
        r.push(rng.unit_quat().cast::<f32>());
        v.push(
            Vec3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            )
            .cast::<f32>(),
        );
        t.push(rng.next_f64() as f32);
    }
    Data { q, r, v, t }
}

fn g_q(q: Quat<f32>) -> glam::Quat {
    glam::Quat::from_xyzw(q.x, q.y, q.z, q.w)
}
fn g_v(v: Vec3<f32>) -> glam::Vec3 {
    glam::Vec3::new(v.x, v.y, v.z)
}
fn n_q(q: Quat<f32>) -> na::UnitQuaternion<f32> {
    na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z))
}
fn n_v(v: Vec3<f32>) -> na::Vector3<f32> {
    na::Vector3::new(v.x, v.y, v.z)
}

fn compose(c: &mut Criterion) {
    let d = data(N);
    let (gq, gr): (Vec<_>, Vec<_>) = (
        d.q.iter().map(|&q| g_q(q)).collect(),
        d.r.iter().map(|&q| g_q(q)).collect(),
    );
    let (nq, nr): (Vec<_>, Vec<_>) = (
        d.q.iter().map(|&q| n_q(q)).collect(),
        d.r.iter().map(|&q| n_q(q)).collect(),
    );
    let mut g = c.benchmark_group("compose");
    g.throughput(Throughput::Elements(N as u64));
    let mut out = vec![Quat::IDENTITY; N];
    g.bench_function("ours", |b| {
        b.iter(|| {
            for ((o, a), r) in out.iter_mut().zip(black_box(&d.q)).zip(black_box(&d.r)) {
                *o = *a * *r;
            }
            black_box(&out);
        });
    });
    let mut gout = vec![glam::Quat::IDENTITY; N];
    g.bench_function("glam", |b| {
        b.iter(|| {
            for ((o, a), r) in gout.iter_mut().zip(black_box(&gq)).zip(black_box(&gr)) {
                *o = *a * *r;
            }
            black_box(&gout);
        });
    });
    let mut nout = vec![na::UnitQuaternion::identity(); N];
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            for ((o, a), r) in nout.iter_mut().zip(black_box(&nq)).zip(black_box(&nr)) {
                *o = *a * *r;
            }
            black_box(&nout);
        });
    });
    g.finish();
}

fn rotate_one(c: &mut Criterion) {
    let d = data(N);
    let gq: Vec<_> = d.q.iter().map(|&q| g_q(q)).collect();
    let gv: Vec<_> = d.v.iter().map(|&v| g_v(v)).collect();
    let nq: Vec<_> = d.q.iter().map(|&q| n_q(q)).collect();
    let nv: Vec<_> = d.v.iter().map(|&v| n_v(v)).collect();
    let mut g = c.benchmark_group("rotate_one");
    g.throughput(Throughput::Elements(N as u64));
    let mut out = vec![Vec3::ZERO; N];
    g.bench_function("ours", |b| {
        b.iter(|| {
            for ((o, q), v) in out.iter_mut().zip(black_box(&d.q)).zip(black_box(&d.v)) {
                *o = q.mul_vec3(*v);
            }
            black_box(&out);
        });
    });
    let mut gout = vec![glam::Vec3::ZERO; N];
    g.bench_function("glam", |b| {
        b.iter(|| {
            for ((o, q), v) in gout.iter_mut().zip(black_box(&gq)).zip(black_box(&gv)) {
                *o = *q * *v;
            }
            black_box(&gout);
        });
    });
    let mut nout = vec![na::Vector3::zeros(); N];
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            for ((o, q), v) in nout.iter_mut().zip(black_box(&nq)).zip(black_box(&nv)) {
                *o = *q * *v;
            }
            black_box(&nout);
        });
    });
    g.finish();
}

fn rotate_many(c: &mut Criterion) {
    let d = data(MANY);
    let q = d.q[0];
    let mut g = c.benchmark_group("rotate_1e6");
    g.throughput(Throughput::Elements(MANY as u64));
    g.sample_size(20);
    let mut vs = d.v.clone();
    g.bench_function("ours", |b| {
        b.iter(|| {
            black_box(q).rotate_vectors(&mut vs);
            black_box(&vs);
        });
    });
    let mut gv: Vec<_> = d.v.iter().map(|&v| g_v(v)).collect();
    let gq = g_q(q);
    g.bench_function("glam", |b| {
        b.iter(|| {
            // glam's fastest idiom: one matrix, then a matrix–vector product per vector.
            let m = glam::Mat3::from_quat(black_box(gq));
            for v in &mut gv {
                *v = m * *v;
            }
            black_box(&gv);
        });
    });
    g.bench_function("glam_quat", |b| {
        b.iter(|| {
            let q = black_box(gq);
            for v in &mut gv {
                *v = q * *v;
            }
            black_box(&gv);
        });
    });
    let mut nv: Vec<_> = d.v.iter().map(|&v| n_v(v)).collect();
    let nq = n_q(q);
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            let m = black_box(nq).to_rotation_matrix();
            for v in &mut nv {
                *v = m * *v;
            }
            black_box(&nv);
        });
    });
    g.finish();
}

fn slerp(c: &mut Criterion) {
    let d = data(N);
    let (gq, gr): (Vec<_>, Vec<_>) = (
        d.q.iter().map(|&q| g_q(q)).collect(),
        d.r.iter().map(|&q| g_q(q)).collect(),
    );
    let (nq, nr): (Vec<_>, Vec<_>) = (
        d.q.iter().map(|&q| n_q(q)).collect(),
        d.r.iter().map(|&q| n_q(q)).collect(),
    );
    let mut g = c.benchmark_group("slerp");
    g.throughput(Throughput::Elements(N as u64));
    let mut out = vec![Quat::IDENTITY; N];
    g.bench_function("ours", |b| {
        b.iter(|| {
            for (i, o) in out.iter_mut().enumerate() {
                *o = black_box(&d.q)[i].slerp(d.r[i], d.t[i]);
            }
            black_box(&out);
        });
    });
    let mut gout = vec![glam::Quat::IDENTITY; N];
    g.bench_function("glam", |b| {
        b.iter(|| {
            for (i, o) in gout.iter_mut().enumerate() {
                *o = black_box(&gq)[i].slerp(gr[i], d.t[i]);
            }
            black_box(&gout);
        });
    });
    let mut nout = vec![na::UnitQuaternion::identity(); N];
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            for (i, o) in nout.iter_mut().enumerate() {
                // nalgebra panics on exactly opposite endpoints; random inputs never are.
                *o = black_box(&nq)[i].slerp(&nr[i], d.t[i]);
            }
            black_box(&nout);
        });
    });
    g.finish();
}

fn quat_matrix_round_trip(c: &mut Criterion) {
    let d = data(N);
    let gq: Vec<_> = d.q.iter().map(|&q| g_q(q)).collect();
    let nq: Vec<_> = d.q.iter().map(|&q| n_q(q)).collect();
    let mut g = c.benchmark_group("quat_to_mat_and_back");
    g.throughput(Throughput::Elements(N as u64));
    let mut out = vec![Quat::IDENTITY; N];
    g.bench_function("ours", |b| {
        b.iter(|| {
            for (o, q) in out.iter_mut().zip(black_box(&d.q)) {
                let m: Mat3<f32> = q.to_mat3();
                *o = black_box(m).to_quat();
            }
            black_box(&out);
        });
    });
    let mut gout = vec![glam::Quat::IDENTITY; N];
    g.bench_function("glam", |b| {
        b.iter(|| {
            for (o, q) in gout.iter_mut().zip(black_box(&gq)) {
                let m = glam::Mat3::from_quat(*q);
                *o = glam::Quat::from_mat3(&black_box(m));
            }
            black_box(&gout);
        });
    });
    let mut nout = vec![na::UnitQuaternion::identity(); N];
    g.bench_function("nalgebra", |b| {
        b.iter(|| {
            for (o, q) in nout.iter_mut().zip(black_box(&nq)) {
                let m = q.to_rotation_matrix();
                *o = na::UnitQuaternion::from_rotation_matrix(&black_box(m));
            }
            black_box(&nout);
        });
    });
    g.finish();
}

criterion_group!(
    benches,
    compose,
    rotate_one,
    rotate_many,
    slerp,
    quat_matrix_round_trip
);
criterion_main!(benches);
