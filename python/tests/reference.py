"""numpy / scipy formulas for the operations scipy has no call for, in double precision, written
from the conventions of the README (twist (v, w), pose [[R, p], [0, 1]], quaternions x y z w here)."""

import numpy as np
from scipy.linalg import expm, logm
from scipy.spatial.transform import Rotation as SR


def hat(w):
    w = np.asarray(w, dtype=np.float64)
    z = np.zeros(w.shape[:-1])
    return np.stack([np.stack([z, -w[..., 2], w[..., 1]], -1),
                     np.stack([w[..., 2], z, -w[..., 0]], -1),
                     np.stack([-w[..., 1], w[..., 0], z], -1)], -2)


def quat_mul(p, q):
    """Hamilton product of x y z w quaternions."""
    pv, pw = p[..., :3], p[..., 3:]
    qv, qw = q[..., :3], q[..., 3:]
    v = pw * qv + qw * pv + np.cross(pv, qv)
    w = pw * qw - np.sum(pv * qv, axis=-1, keepdims=True)
    return np.concatenate([v, w], axis=-1)


def quat_matrix(q):
    return SR.from_quat(q).as_matrix()


def split(g):
    return g[..., :3, :3], g[..., :3, 3]


def pose(Rm, p):
    g = np.zeros(Rm.shape[:-2] + (4, 4))
    g[..., :3, :3] = Rm
    g[..., :3, 3] = p
    g[..., 3, 3] = 1
    return g


def random_poses(rng, n, dtype, scale=10.0):
    Rm = SR.random(n, random_state=rng.integers(1 << 31)).as_matrix()
    return pose(Rm, rng.normal(size=(n, 3)) * scale).astype(dtype)


def adjoint(g):
    Rm, p = split(np.asarray(g, dtype=np.float64))
    A = np.zeros(Rm.shape[:-2] + (6, 6))
    A[..., :3, :3] = Rm
    A[..., :3, 3:] = hat(p) @ Rm
    A[..., 3:, 3:] = Rm
    return A


def twist_hat(xi):
    xi = np.asarray(xi, dtype=np.float64)
    m = np.zeros(xi.shape[:-1] + (4, 4))
    m[..., :3, :3] = hat(xi[..., 3:])
    m[..., :3, 3] = xi[..., :3]
    return m


def se3_exp(xi):
    return np.array([expm(m) for m in twist_hat(xi)])


def se3_log(g):
    out = []
    for m in np.asarray(g, dtype=np.float64):
        L = np.real(logm(m))
        out.append(np.concatenate([L[:3, 3], [L[2, 1], L[0, 2], L[1, 0]]]))
    return np.array(out)


def mv(A, x):
    return np.einsum("...ij,...j->...i", A, x)
