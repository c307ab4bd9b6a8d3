"""The generic call: layouts, strides, out=, in place, errors, dtype handling, dispatch and threads."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation as R

import rigidbatch as rb
from conftest import close, random_quats, random_rotvecs


def test_every_operation_with_a_function_is_exposed():
    functions = {op["function"] for op in rb.operations() if op["function"]}
    assert functions, "the operation list is empty"
    for f in functions:
        assert callable(getattr(rb, f)), f
        assert f in rb.__all__
        assert getattr(rb, f).__doc__.startswith(f"rigidbatch::{f}")


def test_operation_list_matches_kinds():
    for op in rb.operations():
        for name, kind, planes, role in op["arguments"]:
            assert role in ("in", "out", "uniform", "in_array")
            assert planes >= 1, (op["entry"], name)


def test_so3_exp_matches_scipy(rng, dtype):
    phi = random_rotvecs(rng, 1001, dtype)
    Rm = rb.so3_exp(phi)
    assert Rm.shape == (1001, 3, 3) and Rm.dtype == dtype
    close(Rm, R.from_rotvec(phi.astype(np.float64)).as_matrix(), dtype)


def test_so3_log_round_trip(rng, dtype):
    phi = random_rotvecs(rng, 257, dtype)
    close(rb.so3_log(rb.so3_exp(phi)), phi, dtype, scale=4)


def test_quat_mul_xyzw_and_scalar_first(rng, dtype):
    p, q = random_quats(rng, 100, dtype), random_quats(rng, 100, dtype)
    expected = (R.from_quat(p.astype(np.float64)) * R.from_quat(q.astype(np.float64))).as_matrix()
    close(R.from_quat(rb.quat_mul(p, q).astype(np.float64)).as_matrix(), expected, dtype, scale=2)
    wxyz = lambda a: np.ascontiguousarray(a[:, [3, 0, 1, 2]])
    r = rb.quat_mul(wxyz(p), wxyz(q), scalar_first=True)
    close(r, wxyz(rb.quat_mul(p, q)), dtype)


def test_non_contiguous_views_are_read_in_place(rng, dtype):
    big = random_rotvecs(rng, 600, dtype).reshape(200, 9)
    view = big[::2, 3:6]  # every other row, the middle three columns
    assert not view.flags.c_contiguous
    close(rb.so3_exp(view), rb.so3_exp(np.ascontiguousarray(view)), dtype, scale=0)
    # Fortran order: planes contiguous, as the library's own batches.
    f = np.asfortranarray(big[:, :3])
    close(rb.so3_exp(f), rb.so3_exp(np.ascontiguousarray(f)), dtype, scale=0)


def test_reversed_components_are_read_in_place(rng, dtype):
    # Columns in reverse (a negative component stride) are plane pointers in reverse order.
    phi = random_rotvecs(rng, 40, dtype)
    close(rb.so3_exp(phi[:, ::-1]), rb.so3_exp(np.ascontiguousarray(phi[:, ::-1])), dtype, scale=0)
    out = np.empty((40, 3), dtype)
    rb.so3_log(rb.so3_exp(phi), out=out[:, ::-1])
    close(out[:, ::-1], rb.so3_log(rb.so3_exp(phi)), dtype, scale=0)


def test_reversed_rows_are_copied_and_give_the_same_result(rng, dtype):
    phi = random_rotvecs(rng, 50, dtype)
    close(rb.so3_exp(phi[::-1]), rb.so3_exp(phi)[::-1], dtype, scale=0)


def test_out_and_in_place(rng, dtype):
    phi = random_rotvecs(rng, 64, dtype)
    out = np.empty((64, 3, 3), dtype)
    assert rb.so3_exp(phi, out=out) is out
    close(out, rb.so3_exp(phi), dtype, scale=0)
    # A strided output: every other matrix of a larger array.
    big = np.zeros((128, 3, 3), dtype)
    rb.so3_exp(phi, out=big[::2])
    close(big[::2], out, dtype, scale=0)
    assert not big[1::2].any()
    # In place: the output is the input array itself.
    q = random_quats(rng, 64, dtype)
    expected = rb.quat_normalize(q * 3)
    q3 = q * 3
    assert rb.quat_normalize(q3, out=q3) is q3
    close(q3, expected, dtype, scale=0)


def test_partial_overlap_is_rejected(rng, dtype):
    q = random_quats(rng, 65, dtype)
    with pytest.raises(ValueError, match="overlap"):
        rb.quat_normalize(q[1:], out=q[:-1])
    # The same memory with another stride: the rows of a[::2] under those of a[:5].
    a = rng.normal(size=(10, 3)).astype(dtype)
    with pytest.raises(ValueError, match="partly overlaps input"):
        rb.so3_apply(np.eye(3, dtype=dtype), a[::2], out=a[:5])


def test_dtype_errors_name_the_argument(rng):
    phi = random_rotvecs(rng, 5, np.float64)
    with pytest.raises(TypeError, match="'phi' has dtype int64"):
        rb.so3_exp(phi.astype(np.int64))
    with pytest.raises(TypeError, match="'p'.*float32.*'R'.*float64"):
        rb.so3_apply(rb.so3_exp(phi), phi.astype(np.float32))
    with pytest.raises(TypeError, match="'R'"):
        rb.so3_exp(phi, out=np.empty((5, 3, 3), np.float32))
    with pytest.raises(TypeError, match="float32 or float64"):
        rb.so3_exp(phi.astype(np.float16))
    with pytest.raises(TypeError, match="float32 or float64"):
        rb.so3_exp(phi.astype(">f8"))


def test_shape_errors_name_the_argument(rng):
    phi = random_rotvecs(rng, 5, np.float64)
    with pytest.raises(ValueError, match=r"'phi' \(vec3\) must have shape \(N, 3\), got \(5, 4\)"):
        rb.so3_exp(np.zeros((5, 4)))
    with pytest.raises(ValueError, match=r"'R'.*\(N, 3, 3\) or \(3, 3\)"):
        rb.so3_apply(np.zeros((5, 3)), phi)
    with pytest.raises(ValueError, match="'p' has 4 elements but 'R' has 5"):
        rb.so3_apply(rb.so3_exp(phi), phi[:4])
    with pytest.raises(ValueError, match=r"out 'R'"):
        rb.so3_exp(phi, out=np.empty((5, 9)))
    with pytest.raises(ValueError, match="'R' has 4 elements but 'phi' has 5"):
        rb.so3_exp(phi, out=np.empty((4, 3, 3)))
    with pytest.raises(ValueError, match="read-only"):
        out = np.empty((5, 3, 3))
        out.setflags(write=False)
        rb.so3_exp(phi, out=out)
    with pytest.raises(TypeError, match="missing 1 required positional argument: 'p'"):
        rb.so3_apply(phi)


def test_lists_and_empty_batches():
    Rm = rb.so3_exp([[0.0, 0.0, np.pi / 2]])
    close(Rm[0], [[0, -1, 0], [1, 0, 0], [0, 0, 1]], np.float64)
    assert rb.so3_exp(np.zeros((0, 3))).shape == (0, 3, 3)


def test_uniform_forms_are_chosen_by_shape(rng, dtype):
    Rm = rb.so3_exp(random_rotvecs(rng, 1, dtype))[0]
    p = rng.normal(size=(33, 3)).astype(dtype)
    close(rb.so3_apply(Rm, p), p.astype(np.float64) @ Rm.T.astype(np.float64), dtype, scale=4)
    close(rb.so3_apply(np.repeat(Rm[None], 33, axis=0), p), rb.so3_apply(Rm, p), dtype, scale=0)


def test_pose_outputs_have_their_last_row(rng, dtype):
    xi = rng.normal(size=(10, 6)).astype(dtype)
    g = rb.se3_exp(xi)
    assert g.shape == (10, 4, 4)
    assert (g[:, 3] == np.array([0, 0, 0, 1], dtype)).all()
    g34 = np.empty((10, 3, 4), dtype)
    rb.se3_exp(xi, out=g34)
    close(g34, g[:, :3], dtype, scale=0)


def test_dispatch_control():
    isas = rb.available_isas()
    assert isas and isas[0] == "sse2" and set(isas) <= set(rb.compiled_isas())
    default = rb.active_isa()
    phi = np.random.default_rng(1).normal(size=(1000, 3))
    try:
        results = {}
        for isa in isas:
            rb.force_isa(isa)
            assert rb.active_isa() == isa
            results[isa] = rb.so3_exp(phi)
        for isa in isas:
            close(results[isa], results[isas[0]], np.float64, scale=4)
        with pytest.raises(ValueError, match="nosuchisa"):
            rb.force_isa("nosuchisa")
    finally:
        rb.reset_isa()
    assert rb.active_isa() == default


def test_thread_count():
    before = rb.num_threads()
    try:
        rb.set_num_threads(1)
        assert rb.num_threads() == 1
        phi = np.random.default_rng(2).normal(size=(100_003, 3))
        one = rb.so3_exp(phi)
        rb.set_num_threads(2)
        assert rb.num_threads() == 2
        assert np.array_equal(rb.so3_exp(phi), one)  # bit-identical across thread counts
    finally:
        rb.set_num_threads(before)


def test_compiled_call_allocates_plain_outputs(rng, dtype):
    from rigidbatch import _rigidbatch

    phi = random_rotvecs(rng, 9, dtype)
    (Rflat,) = _rigidbatch.run("so3_exp", [phi])
    assert Rflat.shape == (9, 9) and Rflat.dtype == dtype
    close(Rflat.reshape(9, 3, 3), rb.so3_exp(phi), dtype, scale=0)
    with pytest.raises(TypeError, match="takes 1 arguments, got 2"):
        _rigidbatch.run("so3_exp", [phi, phi])
    with pytest.raises(ValueError, match="plane map"):
        _rigidbatch.run("so3_exp", [(phi, (0, 1))])
    with pytest.raises(ValueError, match="no component 5"):
        _rigidbatch.run("so3_exp", [(phi, (0, 1, 5))])


def test_run_by_entry_name(rng, dtype):
    p = rng.normal(size=(7, 3)).astype(dtype)
    assert np.array_equal(rb.run("copy3", p), p)
    with pytest.raises(ValueError, match="unknown operation"):
        rb.run("no_such_op", p)


def test_new_operations_and_kinds_need_no_binding_change():
    # An operation of a kind the package has no layout for is a flat (N, planes) row.
    fake = {"entry": "widget_norm", "function": "widget_norm", "family": "widget",
            "arguments": [("w", "widget", 5, "in"), ("n", "scalar", 1, "out")]}
    f = rb._functions.make_function("widget_norm", [fake])
    assert "w: widget, (N, 5)" in f.__doc__ and "n: scalar, (N,)" in f.__doc__
    with pytest.raises(ValueError, match="unknown operation 'widget_norm'"):
        f(np.zeros((3, 5)))
