// The compiled part of the rigidbatch Python package: the operation list as data, the one generic
// call, dispatch control and threads, the chain object (its kernel constants are uniforms the
// generic call passes on) and the trajectory layer (the submodule trajectory). Every Python
// function is built from these in rigidbatch/_functions.py and rigidbatch/trajectory.py.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "chain_binding.hpp"
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/operations.hpp"
#include "run_operation.hpp"
#include "trajectory_binding.hpp"

namespace py = pybind11;

namespace {

const char* role_name(rigidbatch::argument_role r) {
  switch (r) {
    case rigidbatch::argument_role::in: return "in";
    case rigidbatch::argument_role::out: return "out";
    case rigidbatch::argument_role::uniform: return "uniform";
    case rigidbatch::argument_role::in_array: return "in_array";
  }
  return "?";
}

py::list operations() {
  py::list ops;
  for (const auto& op : rigidbatch::operations()) {
    py::list args;
    for (const auto& a : op.arguments) args.append(py::make_tuple(a.name, a.kind, a.planes, role_name(a.role)));
    py::dict d;
    d["entry"] = op.entry;
    d["function"] = op.function;
    d["family"] = op.family;
    d["arguments"] = args;
    ops.append(d);
  }
  return ops;
}

}  // namespace

PYBIND11_MODULE(_rigidbatch, m) {
  m.doc() = "rigidbatch's compiled core; use the rigidbatch package, not this module";
  m.def("operations", &operations,
        "Every operation as a dict: entry, function (the C++ name, '' if none), family, and arguments, a list of "
        "(name, kind, planes, role) in parameter order, role one of in, out, uniform, in_array.");
  m.def("run", &rigidbatch_python::run_operation, py::arg("entry"), py::arg("args"), py::arg("outs") = py::none(),
        py::arg("name") = "rigidbatch.run",
        "Runs operation `entry` on numpy arrays (see rigidbatch.run). Returns the tuple of outputs.");
  m.def("active_isa", &rigidbatch::active_isa, "Instruction set the kernels run on now.");
  m.def("available_isas", &rigidbatch::available_isas, "Instruction sets this CPU supports, baseline first.");
  m.def("compiled_isas", &rigidbatch::compiled_isas, "Instruction sets this build contains.");
  m.def("force_isa", [](const std::string& name) { rigidbatch::force_isa(name); }, py::arg("name"),
        "Run kernels on `name` from now on (ValueError for one the CPU lacks).");
  m.def("reset_isa", &rigidbatch::reset_isa, "Back to the default instruction set (RIGIDBATCH_ARCH or the best).");
  m.def("set_num_threads", &rigidbatch::set_num_threads, py::arg("n"),
        "Threads a large batch is split over; 0 follows OpenMP (OMP_NUM_THREADS).");
  m.def("num_threads", &rigidbatch::num_threads, "The thread setting (0: OpenMP's default).");
  rigidbatch_python::bind_chain(m);
  rigidbatch_python::bind_trajectory(m);
}
