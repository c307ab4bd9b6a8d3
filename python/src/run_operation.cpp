// Arrays to strided planes. Nothing here copies an array: a row stride that run_strided cannot
// express (negative, zero, not a whole number of scalars) is an error the Python layer handles
// (it copies inputs; outputs must be writable with positive strides), so a copy is always visible.
#include "run_operation.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rigidbatch/error.hpp"
#include "rigidbatch/operations.hpp"

namespace py = pybind11;

namespace rigidbatch_python {
namespace {

std::string quoted(const char* s) { return std::string("'") + s + "'"; }

std::string text(const py::handle& h) { return py::str(h).cast<std::string>(); }

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// One argument as the array it came in and the planes taken from it.
struct bound_arg {
  py::array array;
  std::vector<std::ptrdiff_t> offsets;  // bytes from the array's data to element 0 of each plane
  std::size_t n = 0;                    // elements (rows); unused for uniforms
  std::ptrdiff_t row_stride = 0;        // bytes
};

struct call_context {
  const std::string& name;
  const rigidbatch::operation_info& op;
  std::optional<py::dtype> dtype;  // that of the first array
  const char* dtype_from = nullptr;
};

// Splits an item into its array and optional plane map.
std::pair<py::object, std::optional<std::vector<std::size_t>>> unpack(const py::handle& item) {
  if (py::isinstance<py::tuple>(item)) {
    auto t = py::reinterpret_borrow<py::tuple>(item);
    if (t.size() != 2) throw py::value_error("run: an argument tuple must be (array, plane_map)");
    if (t[1].is_none()) return {t[0], std::nullopt};
    return {t[0], t[1].cast<std::vector<std::size_t>>()};
  }
  return {py::reinterpret_borrow<py::object>(item), std::nullopt};
}

py::array checked_array(call_context& c, const rigidbatch::argument_info& a, const py::object& obj, bool writable) {
  if (!py::isinstance<py::array>(obj))
    throw py::type_error(c.name + ": " + quoted(a.name) + " must be a numpy array, not " +
                         text(py::type::of(obj).attr("__name__")));
  auto arr = py::reinterpret_borrow<py::array>(obj);
  const py::dtype dt = arr.dtype();
  if (dt.kind() != 'f' || (dt.itemsize() != 4 && dt.itemsize() != 8) || !dt.attr("isnative").cast<bool>())
    throw py::type_error(c.name + ": " + quoted(a.name) + " has dtype " + text(dt) +
                         "; rigidbatch takes float32 or float64");
  if (!c.dtype) {
    c.dtype = dt;
    c.dtype_from = a.name;
  } else if (dt.itemsize() != c.dtype->itemsize()) {
    throw py::type_error(c.name + ": " + quoted(a.name) + " is " + text(dt) + " but " +
                         quoted(c.dtype_from) + " is " + text(*c.dtype) +
                         "; all arguments must have one dtype");
  }
  if (writable && !arr.writeable())
    throw py::value_error(c.name + ": output " + quoted(a.name) + " is read-only");
  return arr;
}

// Component offsets (bytes) of the array's trailing dimensions, flattened in C order.
std::vector<std::ptrdiff_t> component_offsets(const py::array& arr, py::ssize_t first_dim) {
  std::vector<std::ptrdiff_t> offs{0};
  for (py::ssize_t d = first_dim; d < arr.ndim(); ++d) {
    std::vector<std::ptrdiff_t> next;
    next.reserve(offs.size() * static_cast<std::size_t>(arr.shape(d)));
    for (std::ptrdiff_t o : offs)
      for (py::ssize_t i = 0; i < arr.shape(d); ++i) next.push_back(o + i * arr.strides(d));
    offs.swap(next);
  }
  return offs;
}

std::vector<std::ptrdiff_t> plane_offsets(const call_context& c, const rigidbatch::argument_info& a,
                                          const py::array& arr, py::ssize_t first_dim,
                                          const std::optional<std::vector<std::size_t>>& map,
                                          const std::string& expected) {
  const std::vector<std::ptrdiff_t> comps = component_offsets(arr, first_dim);
  if (!map) {
    if (comps.size() != a.planes)
      throw py::value_error(c.name + ": " + quoted(a.name) + " (" + a.kind + ") must have shape " + expected +
                            ", got " + shape_text(arr));
    return comps;
  }
  if (map->size() != a.planes)
    throw py::value_error(c.name + ": the plane map of " + quoted(a.name) + " has " + std::to_string(map->size()) +
                          " entries; " + a.kind + " has " + std::to_string(a.planes) + " planes");
  std::vector<std::ptrdiff_t> offs;
  for (std::size_t k : *map) {
    if (k >= comps.size())
      throw py::value_error(c.name + ": " + quoted(a.name) + " of shape " + shape_text(arr) + " has no component " +
                            std::to_string(k) + " for plane " + std::to_string(offs.size()));
    offs.push_back(comps[k]);
  }
  return offs;
}

std::string batch_shape(const rigidbatch::argument_info& a) {
  return a.planes == 1 ? "(N,)" : "(N, " + std::to_string(a.planes) + ")";
}

bound_arg bind_batch(call_context& c, const rigidbatch::argument_info& a, const py::handle& item, bool writable) {
  auto [obj, map] = unpack(item);
  bound_arg b;
  b.array = checked_array(c, a, obj, writable);
  if (b.array.ndim() < 1)
    throw py::value_error(c.name + ": " + quoted(a.name) + " (" + a.kind + ") must have shape " + batch_shape(a) +
                          ", got a scalar");
  b.n = static_cast<std::size_t>(b.array.shape(0));
  b.row_stride = b.array.strides(0);
  b.offsets = plane_offsets(c, a, b.array, 1, map, batch_shape(a));
  const auto item_size = static_cast<std::ptrdiff_t>(b.array.itemsize());
  for (std::ptrdiff_t o : b.offsets)
    if (o % item_size)
      throw py::value_error(c.name + ": " + quoted(a.name) + " has strides that are not whole scalars");
  if (b.n > 1 && (b.row_stride <= 0 || b.row_stride % item_size))
    throw py::value_error(c.name + ": " + quoted(a.name) + " has a row stride of " + std::to_string(b.row_stride) +
                          " bytes; rigidbatch needs a positive whole number of scalars" +
                          (writable ? "" : " (copy it with numpy.ascontiguousarray)"));
  return b;
}

template <class T>
std::vector<T> bind_uniform(call_context& c, const rigidbatch::argument_info& a, const py::handle& item) {
  auto [obj, map] = unpack(item);
  const py::array arr = checked_array(c, a, obj, false);
  const std::string expected = a.planes == 1 ? "() (one scalar)" : "of " + std::to_string(a.planes) + " scalars";
  const std::vector<std::ptrdiff_t> offs = plane_offsets(c, a, arr, 0, map, expected);
  std::vector<T> values;
  const auto* base = static_cast<const char*>(arr.data());
  for (std::ptrdiff_t o : offs) values.push_back(*reinterpret_cast<const T*>(base + o));
  return values;
}

template <class T>
py::tuple run_typed(call_context& c, const std::vector<bound_arg>& ins, const std::vector<T>& uniform,
                    std::vector<bound_arg>& outs, std::size_t n) {
  std::vector<const T*> in_planes;
  std::vector<std::size_t> in_strides;
  std::vector<T*> out_planes;
  std::vector<std::size_t> out_strides;
  auto stride_of = [&](const bound_arg& b) {
    return b.n > 1 ? static_cast<std::size_t>(b.row_stride) / sizeof(T) : std::size_t(1);
  };
  for (const bound_arg& b : ins)
    for (std::ptrdiff_t o : b.offsets) {
      in_planes.push_back(reinterpret_cast<const T*>(static_cast<const char*>(b.array.data()) + o));
      in_strides.push_back(stride_of(b));
    }
  for (bound_arg& b : outs)
    for (std::ptrdiff_t o : b.offsets) {
      out_planes.push_back(reinterpret_cast<T*>(static_cast<char*>(b.array.mutable_data()) + o));
      out_strides.push_back(stride_of(b));
    }
  try {
    py::gil_scoped_release release;
    rigidbatch::run_strided(c.op.entry, n, in_planes.data(), in_strides.data(),
                            uniform.empty() ? nullptr : uniform.data(), out_planes.data(), out_strides.data());
  } catch (const rigidbatch::error& e) {
    // The library names run_strided(entry); the Python caller knows the function by its own name.
    std::string msg = e.what();
    const auto colon = msg.find(": ");
    throw py::value_error(c.name + ": " + (colon == std::string::npos ? msg : msg.substr(colon + 2)));
  }
  py::tuple result(outs.size());
  for (std::size_t i = 0; i < outs.size(); ++i) result[i] = outs[i].array;
  return result;
}

}  // namespace

py::tuple run_operation(const std::string& entry, const py::sequence& args, const py::object& outs_obj,
                        const std::string& name) {
  const rigidbatch::operation_info& op = rigidbatch::find_operation(entry);
  call_context c{name, op, std::nullopt, nullptr};
  std::vector<const rigidbatch::argument_info*> non_out, out_infos;
  for (const auto& a : op.arguments) (a.role == rigidbatch::argument_role::out ? out_infos : non_out).push_back(&a);
  if (args.size() != non_out.size())
    throw py::type_error(name + " takes " + std::to_string(non_out.size()) + " arguments, got " +
                         std::to_string(args.size()));
  py::list none_outs;
  for (std::size_t i = 0; outs_obj.is_none() && i < out_infos.size(); ++i) none_outs.append(py::none());
  const py::sequence outs = outs_obj.is_none() ? py::sequence(none_outs) : outs_obj.cast<py::sequence>();
  if (outs.size() != out_infos.size())
    throw py::type_error(name + ": out must hold " + std::to_string(out_infos.size()) + " arrays, got " +
                         std::to_string(outs.size()));

  // Inputs first: they fix N and the dtype of outputs to allocate.
  std::vector<bound_arg> ins;
  const rigidbatch::argument_info* uniform_info = nullptr;
  py::handle uniform_item;
  const char* n_from = nullptr;
  std::size_t n = 0;
  auto check_n = [&](const rigidbatch::argument_info& a, std::size_t size) {
    if (!n_from) {
      n = size;
      n_from = a.name;
    } else if (size != n) {
      throw py::value_error(name + ": " + quoted(a.name) + " has " + std::to_string(size) + " elements but " +
                            quoted(n_from) + " has " + std::to_string(n));
    }
  };
  for (std::size_t i = 0; i < non_out.size(); ++i) {
    const auto& a = *non_out[i];
    if (a.role == rigidbatch::argument_role::uniform) {
      uniform_info = &a;
      uniform_item = args[i];
      continue;
    }
    ins.push_back(bind_batch(c, a, args[i], false));
    check_n(a, ins.back().n);
  }
  std::vector<bound_arg> outs_bound;
  for (std::size_t i = 0; i < out_infos.size(); ++i) {
    const auto& a = *out_infos[i];
    py::object item = outs[i];
    if (item.is_none()) {
      if (!n_from) throw py::value_error(name + ": " + quoted(a.name) + " must be given (nothing fixes its size)");
      std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n)};
      if (a.planes > 1) shape.push_back(static_cast<py::ssize_t>(a.planes));
      item = py::array(c.dtype ? *c.dtype : py::dtype::of<double>(), shape);
    }
    outs_bound.push_back(bind_batch(c, a, item, true));
    check_n(a, outs_bound.back().n);
  }
  if (uniform_info) {
    (void)checked_array(c, *uniform_info, unpack(uniform_item).first, false);  // fixes the dtype if first
  }
  if (!c.dtype) throw py::type_error(name + ": no array argument");
  if (c.dtype->itemsize() == 4) {
    std::vector<float> u;
    if (uniform_info) u = bind_uniform<float>(c, *uniform_info, uniform_item);
    return run_typed<float>(c, ins, u, outs_bound, n);
  }
  std::vector<double> u;
  if (uniform_info) u = bind_uniform<double>(c, *uniform_info, uniform_item);
  return run_typed<double>(c, ins, u, outs_bound, n);
}

}  // namespace rigidbatch_python
