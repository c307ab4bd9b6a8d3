"""rigidbatch.Rotation against scipy.spatial.transform.Rotation (scipy 1.10) on the same inputs."""

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as SR

import rigidbatch as rb
from rigidbatch import Rotation as RR
from rigidbatch._euler import AXIS_SEQUENCES, compiled_axes
from conftest import close, edge_rotvecs, random_quats, random_rotvecs

# All 24 of scipy's three-axis names: upper case intrinsic, lower case extrinsic.
SEQUENCES = [a.upper() for a in AXIS_SEQUENCES] + list(AXIS_SEQUENCES)


def f64(a):
    return np.asarray(a, dtype=np.float64)


def same_rotation(q_ours, q_scipy, dtype, scale=1):
    """Quaternions (x y z w) of the same rotation: equal up to sign."""
    q_ours, q_scipy = f64(q_ours), f64(q_scipy)
    sign = np.where(np.sum(q_ours * q_scipy, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    close(q_ours * sign, q_scipy, dtype, scale)


def rotvec_inputs(rng, dtype):
    return np.concatenate([random_rotvecs(rng, 300, dtype), edge_rotvecs(dtype)])


def test_from_rotvec_as_matrix(rng, dtype):
    r = rotvec_inputs(rng, dtype)
    close(RR.from_rotvec(r).as_matrix(), SR.from_rotvec(f64(r)).as_matrix(), dtype)
    assert RR.from_rotvec(r).as_matrix().dtype == dtype
    close(RR.from_rotvec(r[3]).as_matrix(), SR.from_rotvec(f64(r[3])).as_matrix(), dtype)
    assert RR.from_rotvec(r[3]).as_matrix().shape == (3, 3)
    deg = np.rad2deg(r[:50])
    close(RR.from_rotvec(deg, degrees=True).as_matrix(), SR.from_rotvec(f64(deg), degrees=True).as_matrix(), dtype,
          scale=4)


def test_from_rotvec_as_quat_and_back(rng, dtype):
    r = random_rotvecs(rng, 300, dtype)
    same_rotation(RR.from_rotvec(r).as_quat(), SR.from_rotvec(f64(r)).as_quat(), dtype)
    close(RR.from_rotvec(r).as_rotvec(), SR.from_rotvec(f64(r)).as_rotvec(), dtype, scale=4)
    close(RR.from_rotvec(r[:20]).as_rotvec(degrees=True),
          SR.from_rotvec(f64(r[:20])).as_rotvec(degrees=True), dtype, scale=100)


def test_from_matrix_as_quat(rng, dtype):
    m = SR.from_rotvec(rotvec_inputs(rng, np.float64)).as_matrix().astype(dtype)
    ours = RR.from_matrix(m).as_quat()
    assert (ours[:, 3] >= 0).all()  # w >= 0, documented
    same_rotation(ours, SR.from_matrix(f64(m)).as_quat(), dtype, scale=2)
    same_rotation(RR.from_matrix(m[0]).as_quat(), SR.from_matrix(f64(m[0])).as_quat(), dtype, scale=2)


def test_from_quat_normalises_and_scalar_first(rng, dtype):
    q = random_quats(rng, 200, dtype) * dtype.type(3)
    ours = RR.from_quat(q)
    close(ours.as_quat(), SR.from_quat(f64(q)).as_quat(), dtype)
    wxyz = np.ascontiguousarray(q[:, [3, 0, 1, 2]])
    close(RR.from_quat(wxyz, scalar_first=True).as_quat(), ours.as_quat(), dtype, scale=0)
    close(ours.as_quat(scalar_first=True), ours.as_quat()[:, [3, 0, 1, 2]], dtype, scale=0)
    with pytest.raises(ValueError, match="zero norm"):
        RR.from_quat(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"shape \(4,\) or \(N, 4\)"):
        RR.from_quat(np.zeros((2, 3)))


def test_inv_mul_apply(rng, dtype):
    a = random_quats(rng, 150, dtype)
    b = random_quats(rng, 150, dtype)
    p = rng.normal(size=(150, 3)).astype(dtype) * 10
    A, B = RR.from_quat(a), RR.from_quat(b)
    SA, SB = SR.from_quat(f64(a)), SR.from_quat(f64(b))
    same_rotation((A * B).as_quat(), (SA * SB).as_quat(), dtype, scale=2)
    same_rotation(A.inv().as_quat(), SA.inv().as_quat(), dtype)
    close(A.apply(p), SA.apply(f64(p)), dtype, scale=4)
    close(A.apply(p, inverse=True), SA.apply(f64(p), inverse=True), dtype, scale=4)
    # Broadcasting: one rotation and many, one vector and many.
    same_rotation((A[0] * B).as_quat(), (SA[0] * SB).as_quat(), dtype, scale=2)
    same_rotation((A * B[3]).as_quat(), (SA * SB[3]).as_quat(), dtype, scale=2)
    close(A[5].apply(p), SA[5].apply(f64(p)), dtype, scale=4)
    close(A.apply(p[7]), SA.apply(f64(p[7])), dtype, scale=4)
    close(A[5].apply(p[7]), SA[5].apply(f64(p[7])), dtype, scale=4)
    assert A[5].apply(p[7]).shape == (3,)
    with pytest.raises(ValueError, match="equal numbers"):
        A[:3] * B[:4]
    with pytest.raises(ValueError, match="equal numbers"):
        A[:3].apply(p[:4])


def test_container_behaviour(rng):
    A = RR.from_quat(random_quats(rng, 10, np.float64))
    assert len(A) == 10 and not A.single
    assert A[3].single and len(A[2:5]) == 3
    with pytest.raises(TypeError):
        len(A[3])
    assert len(RR.concatenate([A, A[:2]])) == 12
    close(RR.identity(4).as_matrix(), np.repeat(np.eye(3)[None], 4, axis=0), np.float64, scale=0)
    R1 = RR.random(5, random_state=3)
    close(np.linalg.norm(R1.as_quat(), axis=1), np.ones(5), np.float64)
    # Rotations made from rotation vectors keep them until quaternions are needed.
    r = random_rotvecs(rng, 10, np.float64)
    lazy = RR.from_rotvec(r)
    assert len(lazy) == 10 and len(lazy[2:5]) == 3 and lazy[4].single
    close(lazy[2:5].as_quat(), SR.from_rotvec(r[2:5]).as_quat(), np.float64)
    close(lazy[4].as_matrix(), SR.from_rotvec(r[4]).as_matrix(), np.float64)
    close(A.magnitude(), SR.from_quat(A.as_quat()).magnitude(), np.float64, scale=4)


def euler_inputs(rng, seq, dtype, n=300):
    """Angles in scipy's ranges away from gimbal lock: first and last in (-pi, pi), the middle in
    (-pi/2, pi/2) for Tait-Bryan sequences and (0, pi) for proper Euler ones."""
    proper = seq[0].lower() == seq[2].lower()
    a = rng.uniform(-np.pi + 1e-3, np.pi - 1e-3, size=(n, 3))
    a[:, 1] = rng.uniform(0.05, np.pi - 0.05, n) if proper else rng.uniform(-np.pi / 2 + 0.05, np.pi / 2 - 0.05, n)
    return a.astype(dtype)


def _require(seq, direction):
    axes = seq.lower() if seq.isupper() else seq[::-1]
    if axes not in compiled_axes(direction):
        pytest.skip(f"the Euler sequence '{seq}' (intrinsic '{axes}') is not compiled into this build")


@pytest.mark.parametrize("seq", SEQUENCES)
def test_from_euler(rng, dtype, seq):
    _require(seq, "to_quat")
    a = euler_inputs(rng, seq, dtype)
    close(RR.from_euler(seq, a).as_matrix(), SR.from_euler(seq, f64(a)).as_matrix(), dtype, scale=2)
    close(RR.from_euler(seq, a[0]).as_matrix(), SR.from_euler(seq, f64(a[0])).as_matrix(), dtype, scale=2)
    deg = np.rad2deg(a[:20])
    close(RR.from_euler(seq, deg, degrees=True).as_matrix(), SR.from_euler(seq, f64(deg), degrees=True).as_matrix(),
          dtype, scale=4)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_as_euler(rng, dtype, seq):
    _require(seq, "from_quat")
    q = SR.from_euler(seq, euler_inputs(rng, seq, np.float64)).as_quat().astype(dtype)
    ours = RR.from_quat(q).as_euler(seq)
    close(ours, SR.from_quat(f64(q)).as_euler(seq), dtype, scale=40)  # 1/cos(middle) up to 20
    # Round trip angles -> rotation -> angles -> rotation.
    close(SR.from_euler(seq, f64(ours)).as_matrix(), SR.from_quat(f64(q)).as_matrix(), dtype, scale=2)
    close(RR.from_quat(q[:10]).as_euler(seq, degrees=True), np.rad2deg(ours[:10]), dtype, scale=0)


@pytest.mark.parametrize("seq", SEQUENCES)
def test_as_euler_at_gimbal_lock_rebuilds_the_rotation(dtype, seq):
    _require(seq, "from_quat")
    proper = seq[0].lower() == seq[2].lower()
    middles = [0.0, np.pi] if proper else [np.pi / 2, -np.pi / 2]
    angles = np.array([[0.3, m, 0.2] for m in middles] + [[-2.0, m, 1.0] for m in middles])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns at lock
        m = SR.from_euler(seq, angles).as_matrix().astype(dtype)
    ours = RR.from_matrix(m).as_euler(seq)
    close(SR.from_euler(seq, f64(ours)).as_matrix(), f64(m), dtype, scale=4)


def test_one_and_two_axis_sequences(rng, dtype):
    a = rng.uniform(-3, 3, size=(20, 2)).astype(dtype)
    for seq in ["X", "Z", "z", "XY", "ZY", "yx", "xy"]:
        axes = seq.lower() if seq.isupper() else seq[::-1]
        if rb._euler.padded(axes) is None:
            continue
        angles = a[:, 0] if len(seq) == 1 else a
        close(RR.from_euler(seq, angles).as_matrix(), SR.from_euler(seq, f64(angles)).as_matrix(), dtype, scale=2)
    close(RR.from_euler("Z", 0.5).as_matrix(), SR.from_euler("Z", 0.5).as_matrix(), np.float64)


def test_euler_errors():
    with pytest.raises(ValueError, match="all from 'xyz'"):
        RR.from_euler("xYz", [0, 0, 0])
    with pytest.raises(ValueError, match="consecutive axes"):
        RR.from_euler("xxy", [0, 0, 0])
    with pytest.raises(ValueError, match="3 axes"):
        RR.identity().as_euler("xy")
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(N, 3\)"):
        RR.from_euler("XYZ", np.zeros((4, 2)))
    missing = [s for s in AXIS_SEQUENCES if s not in compiled_axes("to_quat")]
    if missing:
        with pytest.raises(NotImplementedError, match="not compiled"):
            RR.from_euler(missing[0].upper(), [0.1, 0.2, 0.3])
    assert "XYZ" in rb.euler_sequences() and "zyx" in rb.euler_sequences()


def test_extrinsic_reversal_costs_no_copy(rng):
    # 'zyx' extrinsic is 'XYZ' intrinsic with the angles reversed: same rotations.
    a = euler_inputs(rng, "XYZ", np.float64)
    close(RR.from_euler("zyx", a[:, ::-1]).as_matrix(), RR.from_euler("XYZ", a).as_matrix(), np.float64, scale=0)
    close(RR.from_euler("XYZ", a).as_euler("zyx"), RR.from_euler("XYZ", a).as_euler("XYZ")[:, ::-1], np.float64,
          scale=0)


def test_euler_sequences_come_from_the_operation_list(monkeypatch):
    from rigidbatch import _rigidbatch

    real = _rigidbatch.operations()
    extra = [{"entry": e, "function": e, "family": "quat", "arguments": []}
             for e in ("euler_zxz_to_quat", "quat_to_euler_zxz")]
    monkeypatch.setattr(_rigidbatch, "operations", lambda: real + extra)
    assert {"ZXZ", "zxz"} <= set(rb.euler_sequences())
    assert rb._euler.operation("zxz", "to_quat", "ZXZ") == "euler_zxz_to_quat"


# ---- modified Rodrigues parameters, the chordal mean and Slerp --------------------------------

def edge_quats(dtype):
    """Identity, half turns (w = 0, on and off the axes), near half turns on both sides of w = 0,
    and the quaternions' negatives."""
    c = np.sqrt(0.5)
    q = np.array([[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [c, c, 0, 0], [0, -c, c, 0],
                  [1, 0, 0, 1e-7], [1, 0, 0, -1e-7], [0, 0.6, 0.8, 1e-4], [0, 0, 0, -1], [-1, 0, 0, 0]])
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(dtype)


def test_as_mrp(rng, dtype):
    q = np.concatenate([random_quats(rng, 300, dtype), edge_quats(dtype)])
    ours = RR.from_quat(q).as_mrp()
    assert ours.dtype == dtype and ours.shape == (len(q), 3)
    # From the same stored quaternion scipy and rigidbatch pick the same one of p and its shadow,
    # including at w = 0 (the half turns: |p| = 1 exactly).
    close(ours, SR.from_quat(f64(q)).as_mrp(), dtype)
    assert np.all(np.linalg.norm(f64(ours), axis=1) <= 1 + 4 * np.finfo(dtype).eps)
    close(np.linalg.norm(f64(ours[301:306]), axis=1), np.ones(5), dtype)
    close(ours[300], np.zeros(3), dtype)  # identity, also from -identity
    close(ours[-2], np.zeros(3), dtype)
    close(RR.from_quat(q[5]).as_mrp(), SR.from_quat(f64(q[5])).as_mrp(), dtype)
    assert RR.from_quat(q[5]).as_mrp().shape == (3,)


def test_from_mrp(rng, dtype):
    # Inside, on and outside the unit ball (|p| > 1 is the shadow set: the same rotations again).
    p = np.concatenate([rng.normal(size=(300, 3)) * 0.5, rng.normal(size=(100, 3)) * 3,
                        [[0, 0, 0], [1, 0, 0], [0, -1, 0], [0.6, 0, 0.8], [1e-9, 0, 0], [0, 0, 1e4]]]).astype(dtype)
    ours = RR.from_mrp(p)
    same_rotation(ours.as_quat(), SR.from_mrp(f64(p)).as_quat(), dtype)
    close(np.linalg.norm(f64(ours.as_quat()), axis=1), np.ones(len(p)), dtype)
    # Back to |p| <= 1: p itself inside the ball, its shadow -p / |p|^2 outside.
    inside = np.linalg.norm(f64(p), axis=1) < 1 - 1e-3
    back = f64(ours.as_mrp())
    close(back[inside], f64(p)[inside], dtype, scale=4)
    outside = np.linalg.norm(f64(p), axis=1) > 1 + 1e-3
    shadow = -f64(p)[outside] / np.sum(f64(p)[outside] ** 2, axis=1, keepdims=True)
    close(back[outside], shadow, dtype, scale=4)
    close(RR.from_mrp(p[2]).as_matrix(), SR.from_mrp(f64(p[2])).as_matrix(), dtype)
    with pytest.raises(ValueError, match="`mrp`"):
        RR.from_mrp(np.zeros((3, 4)))


def test_mean(rng, dtype):
    q = random_quats(rng, 200, dtype)
    w = rng.uniform(0, 2, 200)
    same_rotation(RR.from_quat(q).mean().as_quat(), SR.from_quat(f64(q)).mean().as_quat(), dtype, scale=4)
    same_rotation(RR.from_quat(q).mean(w).as_quat(), SR.from_quat(f64(q)).mean(w).as_quat(), dtype, scale=4)
    assert RR.from_quat(q).mean().single and RR.from_quat(q).mean().as_quat().dtype == dtype
    # Concentrated rotations: the mean is near them and agrees with scipy's; the sign of each
    # quaternion does not matter.
    near = RR.from_rotvec(random_rotvecs(rng, 100, np.float64, max_angle=0.1)).as_quat()
    near[::3] *= -1
    near = near.astype(dtype)
    same_rotation(RR.from_quat(near).mean().as_quat(), SR.from_quat(f64(near)).mean().as_quat(), dtype, scale=4)
    # Edges: identities, one rotation, weights that keep only one, a half turn and its negative.
    same_rotation(RR.identity(5, dtype=dtype).mean().as_quat(), [0, 0, 0, 1], dtype)
    same_rotation(RR.from_quat(q[:1]).mean().as_quat(), q[0], dtype, scale=2)
    same_rotation(RR.from_quat(q[0]).mean().as_quat(), q[0], dtype, scale=2)  # scipy: TypeError (documented)
    keep = np.zeros(200)
    keep[17] = 3
    same_rotation(RR.from_quat(q).mean(keep).as_quat(), q[17], dtype, scale=2)
    half = edge_quats(dtype)[[1, 10]]  # (1, 0, 0, 0) and (-1, 0, 0, 0)
    same_rotation(RR.from_quat(half).mean().as_quat(), [1, 0, 0, 0], dtype)
    with pytest.raises(ValueError, match="non-negative"):
        RR.from_quat(q[:2]).mean([1, -1])
    with pytest.raises(ValueError, match="one value per rotation"):
        RR.from_quat(q[:2]).mean([1])
    with pytest.raises(ValueError, match="1 dimensional"):
        RR.from_quat(q[:2]).mean([[1, 1]])


def test_slerp(rng, dtype):
    from scipy.spatial.transform import Slerp as SSlerp
    times = np.cumsum(rng.uniform(0.1, 1, 40))
    q = random_quats(rng, 40, dtype)
    t = np.concatenate([rng.uniform(times[0], times[-1], 500), times, [times[0], times[-1]]])
    ours = rb.Slerp(times, RR.from_quat(q))(t)
    theirs = SSlerp(times, SR.from_quat(f64(q)))(t)
    assert ours.as_quat().dtype == dtype and len(ours) == len(t)
    same_rotation(ours.as_quat(), theirs.as_quat(), dtype, scale=4)
    one = rb.Slerp(times, RR.from_quat(q))(t[3])
    assert one.single
    same_rotation(one.as_quat(), theirs[3].as_quat(), dtype, scale=4)
    # Edges: equal neighbours (an angle of 0), an exact half turn (dot 0: both take the same arc),
    # neighbours given with opposite signs (the shorter arc either way), a key time itself.
    c = np.sqrt(0.5)
    keys = np.array([[0, 0, 0, 1], [0, 0, 0, 1], [1, 0, 0, 0], [-c, 0, 0, -c], [0, c, 0, c]], dtype)
    kt = np.array([0.0, 1, 2, 3, 4])
    tt = np.linspace(0, 4, 41)
    same_rotation(rb.Slerp(kt, RR.from_quat(keys))(tt).as_quat(), SSlerp(kt, SR.from_quat(f64(keys)))(tt).as_quat(),
                  dtype, scale=4)
    with pytest.raises(ValueError, match="within the range"):
        rb.Slerp(kt, RR.from_quat(keys))([4.5])
    with pytest.raises(ValueError, match="strictly increasing"):
        rb.Slerp([0, 1, 1, 2, 3], RR.from_quat(keys))
    with pytest.raises(ValueError, match="at least 2"):
        rb.Slerp([0], RR.from_quat(keys[:1]))
    with pytest.raises(ValueError, match="as many `times`"):
        rb.Slerp([0, 1], RR.from_quat(keys))
