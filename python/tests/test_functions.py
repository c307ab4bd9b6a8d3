"""Every generated function against scipy where scipy has it, else against numpy formulas
(reference.py) or identities of the library's own operations; float and double, random and edge
inputs. test_every_function_is_tested fails for a new operation without a test here."""

import re

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR

import rigidbatch as rb
import reference as ref
from conftest import close, edge_rotvecs, random_quats, random_rotvecs

TESTED = set()


def covers(*names):
    def mark(f):
        TESTED.update(names)
        return f
    return mark


EULER = re.compile(r"(euler_([xyz]{3})_to_(rot3|quat)|(rot3|quat)_to_euler_([xyz]{3}))")


def test_every_function_is_tested():
    functions = {op["function"] for op in rb.operations() if op["function"]}
    untested = sorted(f for f in functions if f not in TESTED and not EULER.fullmatch(f))
    assert not untested, f"functions without a test in test_functions.py: {untested}"


def f64(a):
    return np.asarray(a, dtype=np.float64)


def rotations(rng, dtype, n=200):
    r = np.concatenate([random_rotvecs(rng, n, np.float64), f64(edge_rotvecs(np.float64))])
    return SR.from_rotvec(r)


# SO(3).
@covers("so3_exp", "so3_log")
def test_so3_exp_log(rng, dtype):
    phi = np.concatenate([random_rotvecs(rng, 300, dtype), edge_rotvecs(dtype)])
    close(rb.so3_exp(phi), SR.from_rotvec(f64(phi)).as_matrix(), dtype)
    m = SR.from_rotvec(f64(random_rotvecs(rng, 300, np.float64))).as_matrix()
    close(rb.so3_log(m.astype(dtype)), SR.from_matrix(m).as_rotvec(), dtype, scale=8)
    # Near pi, phi and -phi are both logarithms: compare exp(log R) with R.
    edge = SR.from_rotvec(f64(edge_rotvecs(np.float64))).as_matrix().astype(dtype)
    close(rb.so3_exp(rb.so3_log(edge)), edge, dtype, scale=4)


@covers("so3_compose", "so3_inverse", "so3_apply")
def test_so3_products(rng, dtype):
    A = rotations(rng, dtype).as_matrix()
    B = rotations(rng, dtype).as_matrix()
    p = rng.normal(size=(len(A), 3)) * 10
    Ad, Bd, pd = A.astype(dtype), B.astype(dtype), p.astype(dtype)
    close(rb.so3_compose(Ad, Bd), f64(Ad) @ f64(Bd), dtype, scale=2)
    close(rb.so3_inverse(Ad), np.swapaxes(f64(Ad), 1, 2), dtype, scale=0)
    close(rb.so3_apply(Ad, pd), ref.mv(f64(Ad), f64(pd)), dtype, scale=4)
    close(rb.so3_apply(Ad[0], pd), f64(pd) @ f64(Ad[0]).T, dtype, scale=4)


# Quaternions (x y z w by default).
@covers("quat_mul", "quat_conjugate", "quat_normalize")
def test_quat_algebra(rng, dtype):
    p, q = random_quats(rng, 300, dtype), random_quats(rng, 300, dtype)
    close(rb.quat_mul(p, q), ref.quat_mul(f64(p), f64(q)), dtype, scale=2)
    close(rb.quat_conjugate(p), f64(p) * [-1, -1, -1, 1], dtype, scale=0)
    s = (p * rng.uniform(1e-3, 1e3, size=(300, 1))).astype(dtype)
    close(rb.quat_normalize(s), f64(s) / np.linalg.norm(f64(s), axis=1, keepdims=True), dtype, scale=2)
    assert np.isnan(rb.quat_normalize(np.zeros((1, 4), dtype))).all()  # documented: no direction


@covers("quat_rotate", "quat_to_rot3", "rot3_to_quat")
def test_quat_rotation(rng, dtype):
    q = random_quats(rng, 300, dtype)
    p = (rng.normal(size=(300, 3)) * 10).astype(dtype)
    close(rb.quat_rotate(q, p), SR.from_quat(f64(q)).apply(f64(p)), dtype, scale=4)
    close(rb.quat_rotate(q[0], p), SR.from_quat(f64(q[0])).apply(f64(p)), dtype, scale=4)
    close(rb.quat_to_rot3(q * dtype.type(2)), SR.from_quat(f64(q)).as_matrix(), dtype, scale=2)
    m = rotations(rng, dtype).as_matrix()
    ours = rb.quat_to_rot3(rb.rot3_to_quat(m.astype(dtype)))
    close(ours, m, dtype, scale=4)
    qs = rb.rot3_to_quat(m.astype(dtype))
    assert (qs[:, 3] >= 0).all()
    expected = SR.from_matrix(m).as_quat()
    expected *= np.where(expected[:, 3:] < 0, -1, 1)
    # At w = 0 (half turns) q and -q both have w >= 0: compare those through the matrix above.
    far = np.abs(expected[:, 3]) > 1e-3
    close(qs[far], expected[far], dtype, scale=2)


@covers("quat_from_rotvec", "quat_to_rotvec")
def test_quat_rotvec(rng, dtype):
    phi = np.concatenate([random_rotvecs(rng, 300, dtype), edge_rotvecs(dtype)])
    close(rb.quat_from_rotvec(phi), SR.from_rotvec(f64(phi)).as_quat(), dtype)
    q = random_quats(rng, 300, dtype)
    close(rb.quat_to_rotvec(q), SR.from_quat(f64(q)).as_rotvec(), dtype, scale=4)


@covers("quat_slerp")
def test_quat_slerp(rng, dtype):
    q0, q1 = random_quats(rng, 300, np.float64), random_quats(rng, 300, np.float64)
    t = rng.uniform(0, 1, 300)
    # The shorter arc: q1 flipped to the hemisphere of q0.
    q1s = q1 * np.where(np.sum(q0 * q1, axis=1, keepdims=True) < 0, -1, 1)
    omega = np.arccos(np.clip(np.sum(q0 * q1s, axis=1), -1, 1))[:, None]
    expected = (np.sin((1 - t[:, None]) * omega) * q0 + np.sin(t[:, None] * omega) * q1s) / np.sin(omega)
    ours = rb.quat_slerp(q0.astype(dtype), q1.astype(dtype), t.astype(dtype))
    sign = np.where(np.sum(f64(ours) * expected, axis=1, keepdims=True) < 0, -1, 1)
    close(f64(ours) * sign, expected, dtype, scale=4)
    half = rb.quat_slerp(q0.astype(dtype), q1.astype(dtype), 0.5)
    close(half, rb.quat_slerp(q0.astype(dtype), q1.astype(dtype), np.full(300, 0.5, dtype)), dtype, scale=0)


# Euler angles: every compiled sequence, through its scipy name ('XYZ' for "xyz").
def euler_ops(pattern):
    return sorted(op["function"] for op in rb.operations() if re.fullmatch(pattern, op["function"]))


def euler_angles(rng, axes, n=300):
    a = rng.uniform(-np.pi + 1e-3, np.pi - 1e-3, size=(n, 3))
    proper = axes[0] == axes[2]
    a[:, 1] = rng.uniform(0.05, np.pi - 0.05, n) if proper else rng.uniform(-np.pi / 2 + 0.05, np.pi / 2 - 0.05, n)
    return a


@pytest.mark.parametrize("function", euler_ops(r"euler_[xyz]{3}_to_(rot3|quat)"))
def test_euler_to(rng, dtype, function):
    axes, target = re.fullmatch(r"euler_([xyz]{3})_to_(rot3|quat)", function).groups()
    a = euler_angles(rng, axes)
    out = getattr(rb, function)(a.astype(dtype))
    expected = SR.from_euler(axes.upper(), a)
    if target == "rot3":
        close(out, expected.as_matrix(), dtype, scale=2)
    else:
        e = expected.as_quat()
        sign = np.where(np.sum(f64(out) * e, axis=1, keepdims=True) < 0, -1, 1)
        close(f64(out) * sign, e, dtype, scale=2)


@pytest.mark.parametrize("function", euler_ops(r"(rot3|quat)_to_euler_[xyz]{3}"))
def test_euler_from(rng, dtype, function):
    source, axes = re.fullmatch(r"(rot3|quat)_to_euler_([xyz]{3})", function).groups()
    r = SR.from_euler(axes.upper(), euler_angles(rng, axes))
    x = (r.as_matrix() if source == "rot3" else r.as_quat()).astype(dtype)
    close(getattr(rb, function)(x), r.as_euler(axes.upper()), dtype, scale=40)


# SE(3).
@covers("se3_exp", "se3_log")
def test_se3_exp_log(rng, dtype):
    xi = np.concatenate([rng.normal(size=(40, 3)) * 5, random_rotvecs(rng, 40, np.float64)], axis=1)
    xi[:3, 3:] = 0  # pure translations
    g = rb.se3_exp(xi.astype(dtype))
    close(g, ref.se3_exp(f64(xi.astype(dtype))), dtype, scale=8)
    close(rb.se3_log(g), ref.se3_log(f64(g)), dtype, scale=40)


@covers("se3_compose", "se3_inverse", "se3_relative", "se3_transform_points")
def test_se3_products(rng, dtype):
    a, b = ref.random_poses(rng, 200, dtype), ref.random_poses(rng, 200, dtype)
    close(rb.se3_compose(a, b), f64(a) @ f64(b), dtype, scale=8)
    close(rb.se3_inverse(a), np.linalg.inv(f64(a)), dtype, scale=8)
    close(rb.se3_relative(a, b), np.linalg.inv(f64(a)) @ f64(b), dtype, scale=16)
    # (N, 3, 4) poses: the same planes.
    close(rb.se3_compose(a[:, :3], b[:, :3]), rb.se3_compose(a, b), dtype, scale=0)
    p = (rng.normal(size=(200, 3)) * 10).astype(dtype)
    Rm, t = ref.split(f64(a))
    close(rb.se3_transform_points(a, p), ref.mv(Rm, f64(p)) + t, dtype, scale=4)
    close(rb.se3_transform_points(a[0], p), f64(p) @ Rm[0].T + t[0], dtype, scale=4)
    close(rb.se3_transform_points(a[0, :3], p), f64(p) @ Rm[0].T + t[0], dtype, scale=4)


@covers("se3_interpolate")
def test_se3_interpolate(rng, dtype):
    a, b = ref.random_poses(rng, 50, np.float64, 2), ref.random_poses(rng, 50, np.float64, 2)
    t = rng.uniform(-0.5, 1.5, 50)
    rel = ref.se3_log(np.linalg.inv(a) @ b)
    expected = a @ ref.se3_exp(rel * t[:, None])
    close(rb.se3_interpolate(a.astype(dtype), b.astype(dtype), t.astype(dtype)), expected, dtype, scale=40)
    one = rb.se3_interpolate(a.astype(dtype), b.astype(dtype), 0.25)
    close(one, rb.se3_interpolate(a.astype(dtype), b.astype(dtype), np.full(50, 0.25, dtype)), dtype, scale=0)


@covers("se3_adjoint", "se3_adjoint_apply", "se3_adjoint_inverse_apply", "se3_coadjoint_apply")
def test_adjoints(rng, dtype):
    g = ref.random_poses(rng, 100, dtype)
    xi = rng.normal(size=(100, 6)).astype(dtype)
    A = ref.adjoint(g)
    close(rb.se3_adjoint(g), A, dtype, scale=8)
    close(rb.se3_adjoint_apply(g, xi), ref.mv(A, f64(xi)), dtype, scale=16)
    close(rb.se3_adjoint_inverse_apply(g, xi), ref.mv(np.linalg.inv(A), f64(xi)), dtype, scale=16)
    close(rb.se3_coadjoint_apply(g, xi), ref.mv(np.swapaxes(A, 1, 2), f64(xi)), dtype, scale=16)


@covers("grasp_wrench")
@pytest.mark.parametrize("k", [1, 3, 8])
def test_grasp_wrench(rng, dtype, k):
    # F_o = sum_i Ad_{g_i^-1}^T F_i, with numpy's inverse of each 4x4 contact pose.
    n = 60
    g = ref.random_poses(rng, n * k, dtype, scale=1.0).reshape(n, k, 4, 4)
    g[0] = np.eye(4)  # every contact at the identity: the sum of the wrenches
    F = rng.uniform(-10, 10, size=(n, k, 6)).astype(dtype)
    coadjoints = np.swapaxes(ref.adjoint(np.linalg.inv(f64(g))), -1, -2)
    expected = ref.mv(coadjoints, f64(F)).sum(axis=1)
    close(rb.grasp_wrench(g, F), expected, dtype, scale=32 * k)
    close(rb.grasp_wrench(g[0], F), f64(F).sum(axis=1), dtype, scale=4 * k)
    # (N, k, 3, 4) contact poses and fixed ones: the same bits as per-element poses.
    np.testing.assert_array_equal(rb.grasp_wrench(np.ascontiguousarray(g[:, :, :3, :]), F), rb.grasp_wrench(g, F))
    fixed = rb.grasp_wrench(g[5], F)
    np.testing.assert_array_equal(fixed, rb.grasp_wrench(np.broadcast_to(g[5], g.shape).copy(), F))
    with pytest.raises(ValueError, match="'g_oc'"):
        rb.grasp_wrench(g[:, :, :2, :], F)


@covers("pose_from_translation_quat", "pose_to_translation_quat")
def test_pose_translation_quat(rng, dtype):
    t = (rng.normal(size=(100, 3)) * 10).astype(dtype)
    q = random_quats(rng, 100, dtype)
    g = rb.pose_from_translation_quat(t, q)
    close(g, ref.pose(ref.quat_matrix(f64(q)), f64(t)), dtype, scale=2)
    t2, q2 = rb.pose_to_translation_quat(g)
    close(t2, t, dtype, scale=0)
    close(f64(q2) * np.where(f64(q2)[:, 3:] * f64(q)[:, 3:] < 0, -1, 1), q, dtype, scale=4)
    assert (q2[:, 3] >= 0).all()
    gs = rb.pose_from_translation_quat(t, np.ascontiguousarray(q[:, [3, 0, 1, 2]]), scalar_first=True)
    close(gs, g, dtype, scale=0)


# Translation + quaternion poses: (N, 7) rows tx ty tz qx qy qz qw.
def tq_rows(rng, n, dtype):
    return np.concatenate([rng.normal(size=(n, 3)) * 10, random_quats(rng, n, np.float64)], axis=1).astype(dtype)


def tq_pose(tq):
    return ref.pose(ref.quat_matrix(f64(tq[:, 3:])), f64(tq[:, :3]))


@covers("tq_compose", "tq_inverse", "tq_relative", "tq_transform_points")
def test_tq(rng, dtype):
    a, b = tq_rows(rng, 100, dtype), tq_rows(rng, 100, dtype)
    close(tq_pose(rb.tq_compose(a, b)), tq_pose(a) @ tq_pose(b), dtype, scale=8)
    close(tq_pose(rb.tq_inverse(a)), np.linalg.inv(tq_pose(a)), dtype, scale=8)
    close(tq_pose(rb.tq_relative(a, b)), np.linalg.inv(tq_pose(a)) @ tq_pose(b), dtype, scale=16)
    p = (rng.normal(size=(100, 3)) * 10).astype(dtype)
    g = tq_pose(a)
    close(rb.tq_transform_points(a, p), ref.mv(g[:, :3, :3], f64(p)) + g[:, :3, 3], dtype, scale=8)
    sf = np.ascontiguousarray(a[:, [0, 1, 2, 6, 3, 4, 5]])
    close(rb.tq_compose(sf, sf, scalar_first=True)[:, [0, 1, 2, 4, 5, 6, 3]], rb.tq_compose(a, a), dtype, scale=0)


@covers("tq_interpolate")
def test_tq_interpolate(rng, dtype):
    # The screw geodesic a expm(t logm(a^-1 b)) of the 4x4 poses, and the same poses as se3_interpolate.
    a, b = tq_rows(rng, 50, dtype), tq_rows(rng, 50, dtype)
    a[:, :3] /= 5
    b[:, :3] /= 5
    t = rng.uniform(-0.5, 1.5, 50)
    A, B = tq_pose(a), tq_pose(b)
    expected = A @ ref.se3_exp(ref.se3_log(np.linalg.inv(A) @ B) * t[:, None])
    c = rb.tq_interpolate(a, b, t.astype(dtype))
    close(tq_pose(c), expected, dtype, scale=40)
    close(tq_pose(c), rb.se3_interpolate(A.astype(dtype), B.astype(dtype), t.astype(dtype)), dtype, scale=40)
    close(rb.tq_interpolate(a, b, 0.0), a, dtype, scale=4)
    # t = 1 gives b, its quaternion up to sign (the shorter way from qa reaches -qb where qa . qb < 0).
    end = f64(rb.tq_interpolate(a, b, 1.0))
    sign = np.where(np.sum(end[:, 3:] * f64(b)[:, 3:], axis=1, keepdims=True) < 0, -1.0, 1.0)
    close(np.concatenate([end[:, :3], end[:, 3:] * sign], axis=1), b, dtype, scale=16)
    one = rb.tq_interpolate(a, b, 0.25)
    close(one, rb.tq_interpolate(a, b, np.full(50, 0.25, dtype)), dtype, scale=0)


# Screws, wrenches, velocities.
def twists(rng, n, dtype):
    xi = rng.normal(size=(n, 6))
    return xi.astype(dtype)


@covers("twist_to_screw", "screw_to_twist", "screw_to_pose")
def test_screws_of_twists(rng, dtype):
    xi = f64(twists(rng, 100, dtype))
    v, w = xi[:, :3], xi[:, 3:]
    n2 = np.sum(w * w, axis=1, keepdims=True)
    expected = np.concatenate([np.sum(w * v, axis=1, keepdims=True) / n2, np.cross(w, v) / n2, w / np.sqrt(n2),
                               np.sqrt(n2)], axis=1)
    s = rb.twist_to_screw(xi.astype(dtype))
    close(s, expected, dtype, scale=16)
    h, q, u, M = expected[:, :1], expected[:, 1:4], expected[:, 4:7], expected[:, 7:]
    close(rb.screw_to_twist(expected.astype(dtype)), M * np.concatenate([-np.cross(u, q) + h * u, u], axis=1), dtype,
          scale=16)
    close(rb.screw_to_pose(expected.astype(dtype)), ref.se3_exp(xi), dtype, scale=40)
    # Pure translation: h = +inf, documented.
    pure = np.array([[1.0, 2.0, 2.0, 0, 0, 0]], dtype)
    sp = rb.twist_to_screw(pure)
    assert sp[0, 0] == np.inf and np.allclose(f64(sp[0, 4:7]), [1 / 3, 2 / 3, 2 / 3]) and sp[0, 7] == 3


@covers("wrench_to_screw", "screw_to_wrench")
def test_screws_of_wrenches(rng, dtype):
    F = f64(twists(rng, 100, dtype))
    f, tau = F[:, :3], F[:, 3:]
    n2 = np.sum(f * f, axis=1, keepdims=True)
    expected = np.concatenate([np.sum(f * tau, axis=1, keepdims=True) / n2, np.cross(f, tau) / n2, f / np.sqrt(n2),
                               np.sqrt(n2)], axis=1)
    close(rb.wrench_to_screw(F.astype(dtype)), expected, dtype, scale=16)
    close(rb.screw_to_wrench(rb.wrench_to_screw(F.astype(dtype))), F, dtype, scale=16)


@covers("reciprocal_product", "are_reciprocal")
def test_reciprocity(rng, dtype):
    V, F = twists(rng, 100, dtype), twists(rng, 100, dtype)
    work = np.sum(f64(V[:, :3]) * f64(F[:, :3]) + f64(V[:, 3:]) * f64(F[:, 3:]), axis=1)
    close(rb.reciprocal_product(V, F), work, dtype, scale=8)
    # F orthogonal to V in the pairing: the torque part made to cancel the work exactly.
    F2 = f64(F).copy()
    F2[:, 3:] -= (work[:, None] / np.sum(f64(V[:, 3:]) ** 2, axis=1, keepdims=True)) * f64(V[:, 3:])
    r = rb.are_reciprocal(V, F2.astype(dtype), 1e-4)
    assert r.shape == (100,) and (r == 1).all()
    assert (rb.are_reciprocal(V, F, 1e-4)[np.abs(work) > 1e-2] == 0).all()


@covers("body_to_spatial_velocity", "spatial_to_body_velocity", "spatial_velocity_compose", "body_velocity_compose")
def test_velocities(rng, dtype):
    g = ref.random_poses(rng, 100, dtype)
    V1, V2 = twists(rng, 100, dtype), twists(rng, 100, dtype)
    A = ref.adjoint(g)
    close(rb.body_to_spatial_velocity(g, V1), ref.mv(A, f64(V1)), dtype, scale=16)
    close(rb.spatial_to_body_velocity(g, V1), ref.mv(np.linalg.inv(A), f64(V1)), dtype, scale=16)
    close(rb.spatial_velocity_compose(g, V1, V2), f64(V1) + ref.mv(A, f64(V2)), dtype, scale=16)
    close(rb.body_velocity_compose(g, V1, V2), ref.mv(np.linalg.inv(A), f64(V1)) + f64(V2), dtype, scale=16)


def test_stream_velocities(rng, dtype):
    g = ref.random_poses(rng, 30, np.float64, 1)
    t = np.cumsum(rng.uniform(0.1, 1, 30))
    dt = np.diff(t)[:, None]
    body = ref.se3_log(np.linalg.inv(g[:-1]) @ g[1:]) / dt
    spatial = ref.se3_log(g[1:] @ np.linalg.inv(g[:-1])) / dt
    close(rb.stream_body_velocity(g.astype(dtype), t.astype(dtype)), body, dtype, scale=400)
    close(rb.stream_spatial_velocity(g.astype(dtype), t.astype(dtype)), spatial, dtype, scale=400)
    t[5] = t[4]
    with pytest.raises(ValueError, match="'t' is not increasing at index 4"):
        rb.stream_body_velocity(g, t)


def test_chains(rng, dtype):
    # A planar two-link arm (links 1 and 0.5 along x) and a prismatic joint along z.
    joints = [rb.revolute_joint([0, 0, 1], [0, 0, 0]), rb.revolute_joint([0, 0, 1], [1, 0, 0]),
              rb.prismatic_joint([0, 0, 1])]
    home = [1, 0, 0, 0, 1, 0, 0, 0, 1, 1.5, 0, 0]
    c = rb.Chain(joints, home)
    assert len(c) == 3
    theta = rng.uniform(-2, 2, size=(50, 3))
    xis = np.array([j[1] for j in joints])
    g0 = ref.pose(np.eye(3)[None], np.array([[1.5, 0, 0]]))[0]
    expected = np.array([ref.se3_exp(xis[0:1] * th[0])[0] @ ref.se3_exp(xis[1:2] * th[1])[0] @
                         ref.se3_exp(xis[2:3] * th[2])[0] @ g0 for th in theta])
    close(rb.chain_forward_kinematics(c, theta.astype(dtype)), expected, dtype, scale=8)
    Js = rb.chain_spatial_jacobian(c, theta.astype(dtype))
    assert Js.shape == (50, 6, 3)
    close(Js[:, :, 0], np.repeat(xis[:1], 50, axis=0), dtype, scale=4)
    prefix = np.array([ref.se3_exp(xis[0:1] * th[0])[0] for th in theta])
    close(Js[:, :, 1], ref.mv(ref.adjoint(prefix), np.repeat(xis[1:2], 50, axis=0)), dtype, scale=8)
    Jb = rb.chain_body_jacobian(c, theta.astype(dtype))
    close(Jb, np.linalg.inv(ref.adjoint(f64(expected))) @ f64(Js), dtype, scale=16)
    P = rb.chain_joint_frames(c, theta.astype(dtype))
    assert P.shape == (50, 3, 4, 4)
    close(P[:, 0], prefix, dtype, scale=8)
    close(P[:, 2] @ g0, expected, dtype, scale=8)
    np.testing.assert_array_equal(P[:, :, 3], np.tile([0, 0, 0, 1], (50, 3, 1)))
    with pytest.raises(ValueError, match="joint"):
        rb.Chain([("revolute", [0, 0, 0, 0, 0, 2])], home)


# Tangent-space calculus (right perturbations: X (+) tau = X exp(tau), Y (-) X = log(X^-1 Y)).
def so3_jr(phi):
    """Jr(phi) = I - (1 - cos t)/t^2 [phi]x + (t - sin t)/t^3 [phi]x^2 (t > 0 here)."""
    t = np.linalg.norm(phi, axis=1)[:, None, None]
    K = np.zeros((len(phi), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -phi[:, 2], phi[:, 1], -phi[:, 0]
    K -= np.swapaxes(K, 1, 2)
    return np.eye(3) - (1 - np.cos(t)) / t**2 * K + (t - np.sin(t)) / t**3 * (K @ K)


@covers("so3_right_jacobian", "so3_left_jacobian", "so3_right_jacobian_inv", "so3_left_jacobian_inv")
def test_so3_jacobians(rng, dtype):
    phi = random_rotvecs(rng, 200, np.float64, max_angle=3.0)
    Jr = so3_jr(phi)
    p = phi.astype(dtype)
    close(rb.so3_right_jacobian(p), Jr, dtype, scale=8)
    close(rb.so3_left_jacobian(p), so3_jr(-phi), dtype, scale=8)
    close(rb.so3_right_jacobian_inv(p), np.linalg.inv(Jr), dtype, scale=64)
    close(rb.so3_left_jacobian_inv(p), np.linalg.inv(so3_jr(-phi)), dtype, scale=64)
    # At phi = 0 every one is the identity.
    zero = np.zeros((1, 3), dtype)
    for f in (rb.so3_right_jacobian, rb.so3_left_jacobian, rb.so3_right_jacobian_inv, rb.so3_left_jacobian_inv):
        close(f(zero), np.eye(3)[None], dtype, scale=1)


def tangent_twists(rng, n):
    return np.concatenate([rng.normal(size=(n, 3)) * 3, random_rotvecs(rng, n, np.float64, max_angle=3.0)], axis=1)


@covers("se3_right_jacobian", "se3_left_jacobian", "se3_right_jacobian_inv", "se3_left_jacobian_inv")
def test_se3_jacobians(rng, dtype):
    xi = tangent_twists(rng, 100)
    x = xi.astype(dtype)
    Jr = f64(rb.se3_right_jacobian(x))
    # The rotation blocks are SO(3)'s, the translation-rotation block Q is zero in the lower left.
    close(Jr[:, 3:, 3:], so3_jr(xi[:, 3:]), dtype, scale=8)
    close(Jr[:, :3, :3], so3_jr(xi[:, 3:]), dtype, scale=8)
    close(Jr[:, 3:, :3], np.zeros((100, 3, 3)), dtype, scale=0)
    close(rb.se3_left_jacobian(x), rb.se3_right_jacobian(-x), dtype, scale=8)
    close(f64(rb.se3_right_jacobian_inv(x)) @ Jr, np.broadcast_to(np.eye(6), Jr.shape), dtype, scale=400)
    close(f64(rb.se3_left_jacobian_inv(x)) @ f64(rb.se3_left_jacobian(x)), np.broadcast_to(np.eye(6), Jr.shape),
          dtype, scale=400)
    # Jl = Ad_exp(xi) Jr, and exp(xi + d) ~ exp(xi) exp(Jr d) to first order.
    close(rb.se3_left_jacobian(x), ref.adjoint(ref.se3_exp(f64(x))) @ Jr, dtype, scale=64)
    if dtype == np.float64:
        d = rng.normal(size=(100, 6)) * 1e-6
        lhs = ref.se3_log(np.linalg.inv(ref.se3_exp(xi)) @ ref.se3_exp(xi + d))
        close(lhs / 1e-6, ref.mv(Jr, d) / 1e-6, np.float32, scale=1e4)


@covers("so3_rplus", "so3_rminus", "so3_between")
def test_so3_plus_minus_between(rng, dtype):
    X = SR.from_rotvec(random_rotvecs(rng, 100, np.float64)).as_matrix()
    Z = SR.from_rotvec(random_rotvecs(rng, 100, np.float64)).as_matrix()
    tau = random_rotvecs(rng, 100, np.float64, max_angle=1.0)
    Xd, Zd, td = X.astype(dtype), Z.astype(dtype), tau.astype(dtype)
    Y = rb.so3_rplus(Xd, td)
    close(Y, X @ SR.from_rotvec(tau).as_matrix(), dtype, scale=8)
    close(rb.so3_rminus(Y, Xd), tau, dtype, scale=32)
    Y2, JX, Jt = rb.so3_rplus(Xd, td, jacobians=True)
    close(Y2, Y, dtype, scale=0)
    close(JX, np.swapaxes(SR.from_rotvec(tau).as_matrix(), 1, 2), dtype, scale=8)
    close(Jt, so3_jr(tau), dtype, scale=8)
    Xj = (Xd @ Zd) @ SR.from_rotvec(tau * 0.1).as_matrix().astype(dtype)
    r = rb.so3_between(Zd, Xd, Xj)
    expected = SR.from_matrix(np.swapaxes(f64(Zd), 1, 2) @ np.swapaxes(f64(Xd), 1, 2) @ f64(Xj)).as_rotvec()
    close(r, expected, dtype, scale=32)
    r2, Ji, Jj = rb.so3_between(Zd, Xd, Xj, jacobians=True)
    close(r2, r, dtype, scale=0)
    close(Jj, rb.so3_right_jacobian_inv(r2), dtype, scale=4)
    # J_i = -Jr^-1(r) Ad_{Rj^-1 Ri}, and Ad of a rotation is the rotation.
    close(Ji, -f64(Jj) @ (np.swapaxes(f64(Xj), 1, 2) @ f64(Xd)), dtype, scale=16)


@covers("se3_rplus", "se3_rminus", "se3_between")
def test_se3_plus_minus_between(rng, dtype):
    X, Z = ref.random_poses(rng, 100, np.float64), ref.random_poses(rng, 100, np.float64)
    tau = tangent_twists(rng, 100) * 0.3
    Xd, Zd, td = X.astype(dtype), Z.astype(dtype), tau.astype(dtype)
    Y = rb.se3_rplus(Xd, td)
    close(Y, f64(Xd) @ ref.se3_exp(f64(td)), dtype, scale=32)
    tau_back, JY, JX = rb.se3_rminus(Y, Xd, jacobians=True)
    close(rb.se3_rminus(Y, Xd), td, dtype, scale=400)
    close(tau_back, rb.se3_rminus(Y, Xd), dtype, scale=0)
    close(JY, rb.se3_right_jacobian_inv(tau_back), dtype, scale=4)
    close(JX, -f64(rb.se3_left_jacobian_inv(tau_back)), dtype, scale=4)
    # The same through run() by entry name, and the plain form unchanged.
    close(rb.run("se3_rplus_jacobians", Xd, td)[2], rb.se3_rplus(Xd, td, jacobians=True)[2], dtype, scale=0)
    assert "jacobians=True also returns J_X, J_tau" in rb.se3_rplus.__doc__
    Y2, JX, Jt = rb.se3_rplus(Xd, td, jacobians=True)
    close(Y2, Y, dtype, scale=0)
    close(JX, ref.adjoint(ref.se3_exp(-f64(td))), dtype, scale=32)
    close(Jt, rb.se3_right_jacobian(td), dtype, scale=4)
    Xj = rb.se3_compose(rb.se3_compose(Xd, Zd), rb.se3_exp(td * 0.1))
    r = rb.se3_between(Zd, Xd, Xj)
    expected = ref.se3_log(np.linalg.inv(f64(Zd)) @ np.linalg.inv(f64(Xd)) @ f64(Xj))
    close(r, expected, dtype, scale=400)
    r2, Ji, Jj = rb.se3_between(Zd, Xd, Xj, jacobians=True)
    close(r2, r, dtype, scale=0)
    close(Jj, rb.se3_right_jacobian_inv(r2), dtype, scale=4)
    close(Ji, -f64(Jj) @ ref.adjoint(np.linalg.inv(f64(Xj)) @ f64(Xd)), dtype, scale=400)


@covers("so3_apply", "se3_transform_points")
def test_action_jacobians(rng, dtype):
    R = SR.from_rotvec(random_rotvecs(rng, 100, np.float64)).as_matrix()
    g = ref.random_poses(rng, 100, np.float64)
    p = rng.normal(size=(100, 3)) * 5
    Rd, gd, pd = R.astype(dtype), g.astype(dtype), p.astype(dtype)
    q, JR, Jp = rb.so3_apply(Rd, pd, jacobians=True)
    close(q, rb.so3_apply(Rd, pd), dtype, scale=0)
    close(JR, -f64(Rd) @ ref.hat(f64(pd)), dtype, scale=8)
    close(Jp, Rd, dtype, scale=0)
    q, Jg, Jp = rb.se3_transform_points(gd, pd, jacobians=True)
    assert Jg.shape == (100, 3, 6)
    close(q, rb.se3_transform_points(gd, pd), dtype, scale=0)
    close(Jg[:, :, :3], gd[:, :3, :3], dtype, scale=0)
    close(Jg[:, :, 3:], -f64(gd[:, :3, :3]) @ ref.hat(f64(pd)), dtype, scale=8)
    close(Jp, gd[:, :3, :3], dtype, scale=0)
    if dtype == np.float64:
        # First order: (g exp(d)) p - g p ~ J_g d.
        d = rng.normal(size=(100, 6)) * 1e-6
        moved = ref.mv(g @ ref.se3_exp(d), np.concatenate([p, np.ones((100, 1))], axis=1))[:, :3]
        close((moved - ref.mv(g[:, :3, :3], p) - g[:, :3, 3]) / 1e-6, ref.mv(Jg, d) / 1e-6, np.float32, scale=1e3)


@covers("so3_compose", "so3_inverse", "so3_exp", "so3_log")
def test_so3_group_jacobians(rng, dtype):
    A = SR.from_rotvec(random_rotvecs(rng, 100, np.float64)).as_matrix().astype(dtype)
    B = SR.from_rotvec(random_rotvecs(rng, 100, np.float64)).as_matrix().astype(dtype)
    C, JA = rb.so3_compose(A, B, jacobians=True)
    close(C, rb.so3_compose(A, B), dtype, scale=0)
    close(JA, np.swapaxes(B, 1, 2), dtype, scale=0)
    Ainv, J = rb.so3_inverse(A, jacobians=True)
    close(Ainv, np.swapaxes(A, 1, 2), dtype, scale=0)
    close(J, -f64(A), dtype, scale=0)
    phi = random_rotvecs(rng, 100, np.float64, max_angle=3.0).astype(dtype)
    R, Jr = rb.so3_exp(phi, jacobians=True)
    close(R, rb.so3_exp(phi), dtype, scale=0)
    close(Jr, rb.so3_right_jacobian(phi), dtype, scale=0)
    back, Jl = rb.so3_log(R, jacobians=True)
    close(back, rb.so3_log(R), dtype, scale=0)
    close(Jl, rb.so3_right_jacobian_inv(back), dtype, scale=0)
    # log(exp(phi)) = phi: the Jacobians are inverses of each other.
    close(f64(Jl) @ f64(Jr), np.broadcast_to(np.eye(3), Jr.shape), dtype, scale=64)


@covers("se3_compose", "se3_inverse", "se3_exp", "se3_log")
def test_se3_group_jacobians(rng, dtype):
    a, b = ref.random_poses(rng, 100, dtype), ref.random_poses(rng, 100, dtype)
    c, Ja = rb.se3_compose(a, b, jacobians=True)
    close(c, rb.se3_compose(a, b), dtype, scale=0)
    close(Ja, ref.adjoint(np.linalg.inv(f64(b))), dtype, scale=64)
    ainv, J = rb.se3_inverse(a, jacobians=True)
    close(ainv, rb.se3_inverse(a), dtype, scale=0)
    close(J, -ref.adjoint(f64(a)), dtype, scale=16)
    # d(a a^-1)/da = J_a(a, a^-1) + J_inv(a) = 0.
    _, Jc = rb.se3_compose(a, ainv, jacobians=True)
    close(f64(Jc) + f64(J), np.zeros_like(f64(J)), dtype, scale=400)
    xi = tangent_twists(rng, 100).astype(dtype)
    g, Jr = rb.se3_exp(xi, jacobians=True)
    close(g, rb.se3_exp(xi), dtype, scale=0)
    close(Jr, rb.se3_right_jacobian(xi), dtype, scale=0)
    back, Jl = rb.se3_log(g, jacobians=True)
    close(back, rb.se3_log(g), dtype, scale=0)
    close(Jl, rb.se3_right_jacobian_inv(back), dtype, scale=0)


def upper_roots(rng, n, k):
    L = np.triu(rng.uniform(-2, 2, size=(n, k, k)))
    idx = np.arange(k)
    L[:, idx, idx] = rng.uniform(0.5, 3, size=(n, k))
    return L


@covers("so3_between_whitened", "se3_between_whitened")
def test_between_whitened(rng, dtype):
    X, Z = ref.random_poses(rng, 100, np.float64), ref.random_poses(rng, 100, np.float64)
    tau = tangent_twists(rng, 100) * 0.03
    Xd, Zd = X.astype(dtype), Z.astype(dtype)
    Xj = rb.se3_compose(rb.se3_compose(Xd, Zd), rb.se3_exp(tau.astype(dtype)))
    r, Ji, Jj = rb.se3_between(Zd, Xd, Xj, jacobians=True)
    L = upper_roots(rng, 100, 6).astype(dtype)
    rw, Jwi, Jwj = rb.se3_between_whitened(Zd, Xd, Xj, L)
    close(rw, ref.mv(f64(L), f64(r)), dtype, scale=64)
    close(Jwi, f64(L) @ f64(Ji), dtype, scale=400)
    close(Jwj, f64(L) @ f64(Jj), dtype, scale=64)
    # A shared L ((6, 6)) is the same L in every factor.
    shared = rb.se3_between_whitened(Zd, Xd, Xj, L[0])
    per_factor = rb.se3_between_whitened(Zd, Xd, Xj, np.ascontiguousarray(np.broadcast_to(L[0], L.shape)))
    for s, f in zip(shared, per_factor):
        close(s, f, dtype, scale=0)
    # The cost |r_w|^2 = r^T (L^T L) r.
    cost = np.sum(f64(rw) ** 2, axis=1)
    omega = np.swapaxes(f64(L), 1, 2) @ f64(L)
    close(cost, np.einsum("ni,nij,nj->n", f64(r), omega, f64(r)), dtype, scale=64)
    Ri, Rz, Rj = Xd[:, :3, :3], Zd[:, :3, :3], np.ascontiguousarray(Xj[:, :3, :3])
    Ri, Rz = np.ascontiguousarray(Ri), np.ascontiguousarray(Rz)
    s, Ki, Kj = rb.so3_between(Rz, Ri, Rj, jacobians=True)
    L3 = upper_roots(rng, 100, 3).astype(dtype)
    sw, Kwi, Kwj = rb.so3_between_whitened(Rz, Ri, Rj, L3)
    close(sw, ref.mv(f64(L3), f64(s)), dtype, scale=16)
    close(Kwi, f64(L3) @ f64(Ki), dtype, scale=16)
    close(Kwj, f64(L3) @ f64(Kj), dtype, scale=16)
    close(rb.so3_between_whitened(Rz, Ri, Rj, L3[1])[0], ref.mv(f64(L3[1]), f64(s)), dtype, scale=16)
