"""Python functions built from the operation list at import time.

Every operation with a C++ function becomes a function of that name; operations sharing a name
(so3_apply and so3_apply_one) become one function that picks the operation from the arguments'
shapes (a single (3, 3) R is the uniform of so3_apply_one). New rows of kernels/*/ops.def appear
here without any change to this package.
"""

import numpy as np

from . import _rigidbatch
from ._layouts import describe, has_scalar_order, layouts

_FLOAT_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))


def _shape_text(shape):
    return "(" + ", ".join(str(d) for d in shape) + ("," if len(shape) == 1 else "") + ")"


def _unique(items):
    return list(dict.fromkeys(items))


def _accepted(kind, role, scalar_first, planes=None):
    prefix = () if role == "uniform" else ("N",)
    return " or ".join(_shape_text(prefix + shape) for shape, _ in layouts(kind, scalar_first, planes))


def as_array(x, dtype):
    """x as an ndarray: arrays pass unchanged (the compiled call checks their dtype), anything else
    (lists, Python floats) is converted to `dtype`."""
    if isinstance(x, np.ndarray):
        return x
    return np.asarray(x, dtype=dtype)


def dtype_hint(values):
    """The dtype non-array arguments are converted to: that of the first float array, else float64."""
    for v in values:
        if isinstance(v, np.ndarray) and v.dtype in _FLOAT_DTYPES:
            return v.dtype
    return np.dtype(np.float64)


def _row_stride_usable(a):
    return a.ndim == 0 or a.shape[0] <= 1 or (a.strides[0] > 0 and a.strides[0] % a.itemsize == 0)


def _match(a, kind, planes, role, scalar_first):
    """The (array, plane map) item for argument array `a`, or None if its shape does not fit."""
    for shape, plane_map in layouts(kind, scalar_first, planes):
        if role == "uniform":
            if a.shape == shape:
                return (a, plane_map)
        elif a.ndim == len(shape) + 1 and a.shape[1:] == shape:
            if not _row_stride_usable(a):
                # Reversed or broadcast rows (a[::-1], numpy.broadcast_to) have no positive stride:
                # the one case an input is copied.
                a = np.ascontiguousarray(a)
            return (a, plane_map)
    return None


def _out_items(name, out_args, out, n, dtype, scalar_first):
    """Items for the outputs: given arrays matched to their layouts, or new arrays."""
    if out is None:
        given = [None] * len(out_args)
    elif isinstance(out, (tuple, list)):
        given = list(out)
    else:
        given = [out]
    if len(given) != len(out_args):
        raise TypeError(f"{name}: out must hold {len(out_args)} arrays "
                        f"({', '.join(a[0] for a in out_args)}), got {len(given)}")
    items = []
    for (arg, kind, planes, _), g in zip(out_args, given):
        if g is None:
            shape, plane_map = layouts(kind, scalar_first, planes)[0]
            g = np.empty((n,) + shape, dtype=dtype)
            items.append((g, plane_map))
            continue
        if not isinstance(g, np.ndarray):
            raise TypeError(f"{name}: out '{arg}' must be a numpy array, not {type(g).__name__}")
        item = None
        for shape, plane_map in layouts(kind, scalar_first, planes):
            if g.ndim == len(shape) + 1 and g.shape[1:] == shape:
                item = (g, plane_map)
                break
        if item is None:
            raise ValueError(f"{name}: out '{arg}' ({kind}) must have shape "
                             f"{_accepted(kind, 'out', scalar_first, planes)}, got {_shape_text(g.shape)}")
        items.append(item)
    return items


def _finish_pose_rows(items, out_args):
    # The kernels write the 12 pose planes; a (4, 4) output gets its constant last row here.
    for (arr, _), (_, kind, _, _) in zip(items, out_args):
        if kind == "pose" and arr.shape[1:] == (4, 4):
            arr[:, 3, :3] = 0
            arr[:, 3, 3] = 1
        if kind.startswith("frames_") and arr.shape[2:] == (4, 4):
            arr[:, :, 3, :3] = 0
            arr[:, :, 3, 3] = 1


def _outputs(op):
    return sum(1 for a in op["arguments"] if a[3] == "out")


def _has_jacobian_form(ops):
    """One name with a form that returns more (its Jacobians) from the same inputs: se3_between,
    so3_rplus, ..."""
    return len({_outputs(o) for o in ops}) > 1


def call(name, ops, values, out=None, scalar_first=False, jacobians=None):
    """Runs the first operation of `ops` whose argument shapes fit `values` (the non-output arguments
    in parameter order). Returns the output array, or the tuple of them. jacobians (for names with
    a form that also returns Jacobians): True takes that form, False the other."""
    if jacobians is not None:
        want = (max if jacobians else min)(_outputs(o) for o in ops)
        ops = [o for o in ops if _outputs(o) == want]
    dtype = dtype_hint(values)
    arrays = [as_array(v, dtype) for v in values]
    first_failure = None
    for op in ops:
        args = [a for a in op["arguments"] if a[3] != "out"]
        items = []
        for (arg, kind, planes, role), a in zip(args, arrays):
            item = _match(a, kind, planes, role, scalar_first)
            if item is None:
                if first_failure is None:
                    first_failure = (arg, kind, a)
                break
            items.append(item)
        else:
            break
    else:
        arg, kind, a = first_failure
        shapes = " or ".join(_unique(
            _accepted(k, r, scalar_first, p)
            for op in ops for (n, k, p, r) in op["arguments"] if n == arg))
        raise ValueError(f"{name}: '{arg}' ({kind}) must have shape {shapes}, got {_shape_text(a.shape)}")
    out_args = [a for a in op["arguments"] if a[3] == "out"]
    batch = [it[0] for it, (_, _, _, role) in zip(items, args) if role != "uniform"]
    n = batch[0].shape[0] if batch else 0
    out_dtype = batch[0].dtype if batch and batch[0].dtype in _FLOAT_DTYPES else dtype
    out_items = _out_items(name, out_args, out, n, out_dtype, scalar_first)
    results = _rigidbatch.run(op["entry"], items, out_items, name)
    _finish_pose_rows(out_items, out_args)
    return results[0] if len(results) == 1 else tuple(results)


def _docstring(function, ops):
    op = ops[0]
    lines = [f"rigidbatch::{function} over a batch (C++ operation{'s' if len(ops) > 1 else ''} "
             f"{', '.join(o['entry'] for o in ops)}; family {op['family']}).", "", "Arguments:"]
    quats = False
    for arg, kind, planes, role in op["arguments"]:
        if role == "out":
            continue
        shapes = " or ".join(_unique(_accepted(k, r, False, p)
                                     for o in ops for (n, k, p, r) in o["arguments"] if n == arg))
        lines.append(f"  {arg}: {kind}, {shapes}: {describe(kind)}")
        quats = quats or has_scalar_order(kind)
    lines.append("Returns:")
    for arg, kind, planes, role in op["arguments"]:
        if role == "out":
            lines.append(f"  {arg}: {kind}, {_accepted(kind, 'out', False, planes)}: {describe(kind)}")
            quats = quats or has_scalar_order(kind)
    lines += [
        "",
        "Arrays are float32 or float64, all of one dtype, with any strides (planes are read in place, not",
        "copied; inputs whose rows run backwards or are broadcast are copied). out= takes the output",
        "array (a tuple for several); it may be an input array itself (in place), but not another view",
        "overlapping one. The GIL is released while the kernel runs.",
    ]
    if quats:
        lines.append("scalar_first=False: quaternions are x y z w (scipy's order); True: w x y z.")
    if _has_jacobian_form(ops):
        full = max(ops, key=_outputs)
        extra = [a[0] for a in full["arguments"] if a[3] == "out"][len(out_names(op)):]
        lines.append(f"jacobians=True also returns {', '.join(extra)} ({full['entry']}).")
    return "\n".join(lines)


def out_names(op):
    return [a[0] for a in op["arguments"] if a[3] == "out"]


def make_function(function, ops):
    """The Python function `function` running `ops` (the operations of that C++ name)."""
    params = [a[0] for a in ops[0]["arguments"] if a[3] != "out"]
    quats = any(has_scalar_order(a[1]) for o in ops for a in o["arguments"])
    # Written as source so that Python binds the arguments itself (inspect.Signature.bind cost
    # more than the compiled call on small batches) and the signature is a real one. The names
    # are C++ identifiers from the operation rows.
    names = ", ".join(params)
    keywords = "out=None, scalar_first=False" if quats else "out=None"
    order = "scalar_first" if quats else "False"
    jacobians = "None"
    if _has_jacobian_form(ops):
        keywords += ", jacobians=False"
        jacobians = "bool(jacobians)"
    source = (f"def {function}({names}, *, {keywords}):\n"
              f"    return _call(_name, _ops, [{names}], out, {order}, {jacobians})\n")
    namespace = {"_call": call, "_name": f"rigidbatch.{function}", "_ops": ops}
    exec(source, namespace)  # noqa: S102 - source built from identifiers only
    wrapper = namespace[function]
    wrapper.__doc__ = _docstring(function, ops)
    wrapper.__module__ = "rigidbatch"
    return wrapper


def operation_functions():
    """{C++ function name: Python function} for every operation that has a C++ function."""
    groups = {}
    for op in _rigidbatch.operations():
        if op["function"]:
            groups.setdefault(op["function"], []).append(op)
    # Where one name has a per-element and a uniform form, try the per-element one first: a
    # uniform's shape (3, 3) never fits a batch (N, 3, 3), so the order only decides error messages.
    for ops in groups.values():
        ops.sort(key=lambda o: any(a[3] == "uniform" for a in o["arguments"]))
    return {f: make_function(f, ops) for f, ops in groups.items()}


def run(entry, *args, out=None, scalar_first=False):
    """Runs any operation of operations() by its entry name, including those without a C++ function
    of their own (layout copies, pose-pair velocities, chains), with the layouts of the named
    functions: run('so3_apply_one', R, p)."""
    ops = [op for op in _rigidbatch.operations() if op["entry"] == entry]
    if not ops:
        raise ValueError(f"rigidbatch.run: unknown operation '{entry}'")
    return call(f"rigidbatch.run({entry})", ops, list(args), out, scalar_first)
