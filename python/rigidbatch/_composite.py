"""The C++ functions written by hand over operations without one of their own: pose-stream
velocities (consecutive poses as two views of one array, as the C++ library does) and chains
(the chain's kernel constants as the operation's uniform)."""

import numpy as np

from ._functions import as_array, call, dtype_hint
from . import _rigidbatch


def _op(entry):
    return [op for op in _rigidbatch.operations() if op["entry"] == entry]


def _stream_velocity(function, entry, g, t, out):
    name = f"rigidbatch.{function}"
    dtype = dtype_hint([g, t])
    g = as_array(g, dtype)
    t = as_array(t, dtype)
    if g.ndim != 3:
        raise ValueError(f"{name}: 'g' (pose) must have shape (N, 4, 4) or (N, 3, 4), got {g.shape}")
    if t.ndim != 1 or t.shape[0] != g.shape[0]:
        raise ValueError(f"{name}: 't' must have shape ({g.shape[0]},) (one time per pose), got {t.shape}")
    if g.shape[0] < 2:
        return call(name, _op(entry), [g[:0], g[:0], t[:0], t[:0]], out)
    dt = t[1:] - t[:-1]
    bad = np.flatnonzero(~(dt > 0))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"{name}: 't' is not increasing at index {k}: t[{k + 1}] - t[{k}] = {dt[k]} (must be > 0)")
    return call(name, _op(entry), [g[:-1], g[1:], t[:-1], t[1:]], out)


def stream_body_velocity(g, t, *, out=None):
    """The N - 1 body twists log(g_k^-1 g_{k+1}) / (t_{k+1} - t_k) of N poses g ((N, 4, 4) or (N, 3, 4))
    at increasing times t ((N,)): an (N - 1, 6) array of (v, w). Non-increasing t raises ValueError
    naming the index."""
    return _stream_velocity("stream_body_velocity", "pose_pair_body_velocity", g, t, out)


def stream_spatial_velocity(g, t, *, out=None):
    """The N - 1 spatial twists log(g_{k+1} g_k^-1) / (t_{k+1} - t_k); see stream_body_velocity."""
    return _stream_velocity("stream_spatial_velocity", "pose_pair_spatial_velocity", g, t, out)


def _chain_call(function, prefix, chain, theta, out):
    name = f"rigidbatch.{function}"
    if not isinstance(chain, _rigidbatch.Chain):
        raise TypeError(f"{name}: 'c' must be a rigidbatch.Chain, not {type(chain).__name__}")
    theta = as_array(theta, dtype_hint([theta]))
    if theta.dtype not in (np.dtype(np.float32), np.dtype(np.float64)):
        raise TypeError(f"{name}: 'theta' has dtype {theta.dtype}; rigidbatch takes float32 or float64")
    return call(name, _op(f"{prefix}_{len(chain)}"), [theta, chain.kernel_constants(theta.dtype)], out)


def chain_forward_kinematics(c, theta, *, out=None):
    """g(theta) = exp(xi_1 theta_1) ... exp(xi_n theta_n) g(0) for N joint vectors theta ((N, n)): (N, 4, 4)."""
    return _chain_call("chain_forward_kinematics", "chain_fk", c, theta, out)


def chain_spatial_jacobian(c, theta, *, out=None):
    """Spatial Jacobians (N, 6, n): column i is Ad_{exp(xi_1 theta_1) ... exp(xi_(i-1) theta_(i-1))} xi_i."""
    return _chain_call("chain_spatial_jacobian", "chain_spatial_jacobian", c, theta, out)


def chain_body_jacobian(c, theta, *, out=None):
    """Body Jacobians (N, 6, n): column i is Ad_{g(theta)}^-1 (spatial column i)."""
    return _chain_call("chain_body_jacobian", "chain_body_jacobian", c, theta, out)


def chain_joint_frames(c, theta, *, out=None):
    """The joint frames (N, n, 4, 4): frame i is exp(xi_1 theta_1) ... exp(xi_i theta_i), the motion
    of link i (the body joint i moves) from its home placement; frame n times g(0) is
    chain_forward_kinematics."""
    return _chain_call("chain_joint_frames", "chain_frames", c, theta, out)
