#include "chain_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <vector>

#include "rigidbatch/chain.hpp"

namespace py = pybind11;

namespace rigidbatch_python {
namespace {

rigidbatch::joint_type joint_type_of(const std::string& s) {
  if (s == "revolute") return rigidbatch::joint_type::revolute;
  if (s == "prismatic") return rigidbatch::joint_type::prismatic;
  if (s == "screw") return rigidbatch::joint_type::screw;
  throw py::value_error("rigidbatch.Chain: joint type '" + s + "' is not one of revolute, prismatic, screw");
}

const char* joint_type_name(rigidbatch::joint_type t) {
  switch (t) {
    case rigidbatch::joint_type::revolute: return "revolute";
    case rigidbatch::joint_type::prismatic: return "prismatic";
    case rigidbatch::joint_type::screw: return "screw";
  }
  return "?";
}

template <class T>
py::array_t<T> constants(const rigidbatch::chain& c) {
  const std::vector<T>& k = c.kernel_constants(T{});
  return py::array_t<T>(static_cast<py::ssize_t>(k.size()), k.data());
}

}  // namespace

void bind_chain(py::module_& m) {
  py::class_<rigidbatch::chain>(m, "Chain")
      .def(py::init([](const std::vector<std::pair<std::string, std::array<double, 6>>>& joints,
                       const std::array<double, 12>& home) {
             std::vector<rigidbatch::joint> js;
             for (const auto& [type, twist] : joints) js.push_back({joint_type_of(type), twist});
             return rigidbatch::chain(std::move(js), home);
           }),
           py::arg("joints"), py::arg("home"),
           "joints: a list of (type, twist), type 'revolute', 'prismatic' or 'screw', twist (v, w) in the base "
           "frame at the home configuration; home: the home pose's 12 values, R row-major then p.")
      .def("__len__", &rigidbatch::chain::size)
      .def_property_readonly("joints",
                             [](const rigidbatch::chain& c) {
                               py::list out;
                               for (const auto& j : c.joints()) out.append(py::make_tuple(joint_type_name(j.type), j.twist));
                               return out;
                             })
      .def_property_readonly("home", &rigidbatch::chain::home)
      .def("kernel_constants",
           [](const rigidbatch::chain& c, const py::dtype& dt) -> py::array {
             if (dt.kind() == 'f' && dt.itemsize() == 4) return constants<float>(c);
             if (dt.kind() == 'f' && dt.itemsize() == 8) return constants<double>(c);
             throw py::type_error("rigidbatch.Chain.kernel_constants: dtype must be float32 or float64");
           },
           py::arg("dtype"));
  m.def("revolute_joint", [](const std::array<double, 3>& w, const std::array<double, 3>& q) {
        const auto j = rigidbatch::revolute_joint(w, q);
        return py::make_tuple(joint_type_name(j.type), j.twist);
      }, py::arg("w"), py::arg("q"), "A revolute joint about the unit axis w through q: ('revolute', (-w x q, w)).");
  m.def("prismatic_joint", [](const std::array<double, 3>& v) {
        const auto j = rigidbatch::prismatic_joint(v);
        return py::make_tuple(joint_type_name(j.type), j.twist);
      }, py::arg("v"), "A prismatic joint along the unit direction v: ('prismatic', (v, 0)).");
  m.def("screw_joint", [](const std::array<double, 3>& w, const std::array<double, 3>& q, double h) {
        const auto j = rigidbatch::screw_joint(w, q, h);
        return py::make_tuple(joint_type_name(j.type), j.twist);
      }, py::arg("w"), py::arg("q"), py::arg("pitch"), "A screw joint: ('screw', (-w x q + h w, w)).");
}

}  // namespace rigidbatch_python
