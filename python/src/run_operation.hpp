#pragma once
// The one generic call behind every Python function: an operation of rigidbatch::operations()
// run on numpy arrays through rigidbatch::run_strided, each array's strides becoming plane strides.
#include <pybind11/pybind11.h>

#include <string>

namespace rigidbatch_python {

// Runs operation `entry`. `args` holds the operation's non-output arguments in its parameter
// order, `outs` its outputs (None: a new (N, planes) array, (N,) for one plane); each item is an
// array or a tuple (array, plane_map), plane_map[k] naming the component (index into the array's
// trailing dimensions flattened in C order) that holds plane k. `name` prefixes error messages.
// Returns the tuple of output arrays.
pybind11::tuple run_operation(const std::string& entry, const pybind11::sequence& args, const pybind11::object& outs,
                              const std::string& name);

}  // namespace rigidbatch_python
