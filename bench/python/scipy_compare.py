#!/usr/bin/env python3
"""rigidbatch against scipy.spatial.transform.Rotation on 1 M float64 elements.

Each case is checked against scipy before it is timed; each timing is the median of --repeats
runs of time.perf_counter around the whole call (allocation of the result included). Rows:
scipy, rigidbatch.Rotation (the same calls), the plain function doing the same conversion (no
Rotation object in between), and that function writing into an array given with out= (no new
array: what is left is the kernel; a new array's first touch costs about as much here). Run:
    PYTHONPATH=<build>/python /usr/bin/python3 bench/python/scipy_compare.py [--n N] [--threads T]
"""

import argparse
import statistics
import sys
import time

import numpy as np
from scipy.spatial.transform import Rotation as SR

import rigidbatch as rb


def median_ms(f, repeats):
    f()  # warm: first-touch page faults of the result, dispatch
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times) * 1e3


def agree(a, b, tol, what):
    err = float(np.max(np.abs(np.asarray(a) - np.asarray(b))))
    if not err <= tol:
        raise SystemExit(f"{what}: rigidbatch and scipy differ by {err:.3g} (> {tol:g}); nothing timed")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--threads", type=int, default=0, help="rigidbatch threads (0: OpenMP's default)")
    args = parser.parse_args(argv)
    rb.set_num_threads(args.threads)
    rng = np.random.default_rng(1)
    n = args.n
    rotvec = rng.normal(size=(n, 3))
    rotvec *= (rng.uniform(0, np.pi, size=(n, 1)) / np.linalg.norm(rotvec, axis=1, keepdims=True))
    matrix = SR.from_rotvec(rotvec).as_matrix()
    points = rng.normal(size=(n, 3)) * 10
    s_rot, r_rot = SR.from_rotvec(rotvec), rb.Rotation.from_rotvec(rotvec)
    one_s, one_r = s_rot[0], r_rot[0]
    quats, one_matrix = r_rot.as_quat(), one_s.as_matrix()

    def same_quat(a, b):
        return a * np.where(np.sum(a * b, axis=1, keepdims=True) < 0, -1, 1)

    cases = [
        ("from_rotvec -> as_matrix",
         lambda: SR.from_rotvec(rotvec).as_matrix(),
         lambda: rb.Rotation.from_rotvec(rotvec).as_matrix(),
         ("so3_exp", lambda: rb.so3_exp(rotvec)), 1e-14),
        ("from_matrix -> as_quat",
         lambda: SR.from_matrix(matrix).as_quat(),
         lambda: rb.Rotation.from_matrix(matrix).as_quat(),
         ("rot3_to_quat", lambda: rb.rot3_to_quat(matrix)), 1e-14),
        ("as_euler('ZYX')",
         lambda: s_rot.as_euler("ZYX"),
         lambda: r_rot.as_euler("ZYX"),
         ("rot3_to_euler_zyx", lambda: rb.rot3_to_euler_zyx(matrix)), 1e-12),
        ("apply (N rotations, N points)",
         lambda: s_rot.apply(points),
         lambda: r_rot.apply(points),
         ("quat_rotate", lambda: rb.quat_rotate(quats, points)), 1e-12),
        ("apply (1 rotation, N points)",
         lambda: one_s.apply(points),
         lambda: one_r.apply(points),
         ("so3_apply", lambda: rb.so3_apply(one_matrix, points)), 1e-12),
    ]
    print(f"n = {n}, float64, median of {args.repeats}; rigidbatch isa {rb.active_isa()}, "
          f"threads {rb.num_threads() or 'OpenMP default'}")
    print("| case | scipy ms | rigidbatch.Rotation ms | x scipy | function | ms | x scipy | with out= ms | x scipy |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, scipy_call, rot_call, (fname, f_call), tol in cases:
        expected, got = scipy_call(), rot_call()
        if "quat" in name:
            got = same_quat(got, expected)
            agree(same_quat(f_call()[:, [0, 1, 2, 3]], expected), expected, tol, fname)
        else:
            agree(f_call(), expected, tol * 10, fname)
        agree(got, expected, tol, name)
        ts = median_ms(scipy_call, args.repeats)
        tr = median_ms(rot_call, args.repeats)
        tf = median_ms(f_call, args.repeats)
        buffer = f_call()
        fn = getattr(rb, fname)
        f_args = {"so3_exp": (rotvec,), "rot3_to_quat": (matrix,), "rot3_to_euler_zyx": (matrix,),
                  "quat_rotate": (quats, points), "so3_apply": (one_matrix, points)}[fname]
        to = median_ms(lambda: fn(*f_args, out=buffer), args.repeats)
        print(f"| {name} | {ts:.1f} | {tr:.2f} | {ts / tr:.1f} | `{fname}` | {tf:.2f} | {ts / tf:.1f} | {to:.2f} | "
              f"{ts / to:.1f} |")
    # What the layouts cost: the same kernels on Fortran-ordered arrays, whose columns are the
    # library's contiguous planes, against the C-ordered (N, 3) and (N, 3, 3) arrays above.
    soa_in, soa_out = np.asfortranarray(rotvec), np.empty((n, 3, 3), order="F")
    c_out = np.empty((n, 3, 3))
    t_soa = median_ms(lambda: rb.so3_exp(soa_in, out=soa_out), args.repeats)
    t_aos = median_ms(lambda: rb.so3_exp(rotvec, out=c_out), args.repeats)
    print(f"\nso3_exp with out=: {t_aos:.2f} ms on C-ordered arrays, {t_soa:.2f} ms on Fortran-ordered ones (SoA planes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
