// rigidbatch.trajectory's compiled part: files to numpy arrays and back, evo's metrics on pose
// streams held in C++ (read from a file or made from arrays), and a pose applied to a point-cloud
// file. The Python layer
// (rigidbatch/trajectory.py) checks shapes and dtypes and passes C-contiguous arrays; this file
// copies between them and the pose_stream planes with the GIL released, as it does the reading,
// writing and metrics themselves.
#include "trajectory_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "rigidbatch/trajectory/cloud_io.hpp"
#include "rigidbatch/trajectory/io.hpp"
#include "rigidbatch/trajectory/metrics.hpp"

namespace py = pybind11;
namespace tr = rigidbatch::trajectory;

namespace rigidbatch_python {
namespace {

// Quaternion planes 3..6 (w x y z) from numpy columns: x y z w unless scalar_first.
constexpr std::size_t xyzw_column[4] = {3, 0, 1, 2};
std::size_t quat_column(std::size_t plane, bool scalar_first) { return scalar_first ? plane : xyzw_column[plane]; }

tr::read_options read_options_of(const std::string& fmt, const std::string& times, const std::string& csv,
                                 bool matrix) {
  tr::read_options opt;
  opt.fmt = tr::parse_format(fmt);
  opt.repr = matrix ? tr::rotation::matrix : tr::rotation::quaternion;
  opt.times_path = times;
  opt.csv = tr::parse_csv_rotation(csv);
  return opt;
}

template <class T>
py::dict to_arrays(const tr::pose_stream<T>& s, bool scalar_first) {
  const auto n = static_cast<py::ssize_t>(s.size());
  py::dict d;
  py::array_t<double> stamps(n);
  py::object stamps_ns = py::none();
  std::optional<py::array_t<std::int64_t>> ns;
  if (!s.stamps_ns.empty()) {
    ns.emplace(n);
    stamps_ns = *ns;
  }
  double* t = stamps.mutable_data();
  std::int64_t* t_ns = ns ? ns->mutable_data() : nullptr;
  const auto& P = s.planes;
  if (s.repr == tr::rotation::quaternion) {
    py::array_t<T> trans({n, py::ssize_t(3)}), quat({n, py::ssize_t(4)});
    T* p = trans.mutable_data();
    T* q = quat.mutable_data();
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < s.size(); ++i) {
        t[i] = s.stamps[i];
        if (t_ns) t_ns[i] = s.stamps_ns[i];
        for (std::size_t k = 0; k < 3; ++k) p[3 * i + k] = P[k][i];
        for (std::size_t k = 0; k < 4; ++k) q[4 * i + quat_column(k, scalar_first)] = P[3 + k][i];
      }
    }
    d["translations"] = trans;
    d["quaternions"] = quat;
  } else {
    py::array_t<T> poses({n, py::ssize_t(4), py::ssize_t(4)});
    T* g = poses.mutable_data();
    {
      py::gil_scoped_release release;
      for (std::size_t i = 0; i < s.size(); ++i) {
        t[i] = s.stamps[i];
        if (t_ns) t_ns[i] = s.stamps_ns[i];
        T* m = g + 16 * i;
        for (std::size_t r = 0; r < 3; ++r) {
          for (std::size_t c = 0; c < 3; ++c) m[4 * r + c] = P[3 * r + c][i];
          m[4 * r + 3] = P[9 + r][i];
        }
        m[12] = m[13] = m[14] = T(0);
        m[15] = T(1);
      }
    }
    d["poses"] = poses;
  }
  d["timestamps"] = stamps;
  d["timestamps_ns"] = stamps_ns;
  return d;
}

template <class T>
py::dict read_as(const std::string& path, const tr::read_options& opt, bool scalar_first) {
  tr::pose_stream<T> s;
  tr::read_stats stats;
  tr::format fmt;
  std::string warning;
  {
    py::gil_scoped_release release;
    tr::reader<T> r(path, opt);
    s.repr = opt.repr;
    tr::pose_stream<T> chunk;
    while (r.next(chunk)) s.append(chunk);
    stats = r.stats();
    fmt = r.fmt();
    warning = r.warning();
  }
  py::dict d = to_arrays(s, scalar_first);
  d["format"] = tr::format_name(fmt);
  d["normalised"] = stats.normalised;
  d["warning"] = warning;
  return d;
}

py::dict read(const std::string& path, const std::string& fmt, const std::string& times, const std::string& csv,
              bool matrix, bool scalar_first, bool single) {
  const tr::read_options opt = read_options_of(fmt, times, csv, matrix);
  return single ? read_as<float>(path, opt, scalar_first) : read_as<double>(path, opt, scalar_first);
}

// A pose stream of T from C-contiguous arrays: translations (N, 3) and quaternions (N, 4), or
// poses (N, 3, 4) (the other argument None). stamps (N,) float64; stamps_ns (N,) int64 or None.
template <class T>
tr::pose_stream<T> from_arrays(const py::array_t<double>& stamps, const py::object& stamps_ns,
                               const py::object& translations, const py::object& quaternions,
                               const py::object& poses, bool scalar_first) {
  tr::pose_stream<T> s;
  const std::size_t n = static_cast<std::size_t>(stamps.shape(0));
  const double* t = stamps.data();
  // Held here: a cast that had to convert would otherwise free its copy under the pointer.
  py::array_t<std::int64_t> ns_array;
  py::array_t<T> p_array, q_array, g_array;
  const std::int64_t* t_ns = nullptr;
  if (!stamps_ns.is_none()) t_ns = (ns_array = stamps_ns.cast<py::array_t<std::int64_t>>()).data();
  const T* p = nullptr;
  const T* q = nullptr;
  const T* g = nullptr;
  if (poses.is_none()) {
    p = (p_array = translations.cast<py::array_t<T>>()).data();
    q = (q_array = quaternions.cast<py::array_t<T>>()).data();
  } else {
    g = (g_array = poses.cast<py::array_t<T>>()).data();
  }
  py::gil_scoped_release release;
  s.repr = g ? tr::rotation::matrix : tr::rotation::quaternion;
  s.stamps.assign(t, t + n);
  if (t_ns) s.stamps_ns.assign(t_ns, t_ns + n);
  for (std::size_t k = 0; k < s.plane_count(); ++k) s.planes[k].resize(n);
  auto& P = s.planes;
  for (std::size_t i = 0; i < n; ++i) {
    if (g) {
      const T* m = g + 12 * i;
      for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) P[3 * r + c][i] = m[4 * r + c];
        P[9 + r][i] = m[4 * r + 3];
      }
    } else {
      for (std::size_t k = 0; k < 3; ++k) P[k][i] = p[3 * i + k];
      for (std::size_t k = 0; k < 4; ++k) P[3 + k][i] = q[4 * i + quat_column(k, scalar_first)];
    }
  }
  return s;
}

void write(const std::string& path, const std::string& fmt, const std::string& times, const std::string& csv,
           const py::array_t<double>& stamps, const py::object& stamps_ns, const py::object& translations,
           const py::object& quaternions, const py::object& poses, bool scalar_first, bool single) {
  tr::write_options opt;
  opt.fmt = tr::parse_format(fmt);
  opt.times_path = times;
  opt.csv = tr::parse_csv_rotation(csv);
  auto run = [&](auto zero) {
    using T = decltype(zero);
    const tr::pose_stream<T> s = from_arrays<T>(stamps, stamps_ns, translations, quaternions, poses, scalar_first);
    py::gil_scoped_release release;
    tr::write_trajectory(path, s, opt);
  };
  if (single) run(float{});
  else run(double{});
}

// A trajectory in the metrics' form: double, the matrix representation (or t + q, for rpe on two
// files that hold it, as the command-line tool reads them), and whether it has stamps (a KITTI
// file without a times file, or arrays given no timestamps, is paired by index).
struct stream {
  tr::pose_stream<double> poses;
  bool stamped = true;
  std::string warning;
};

stream load(const std::string& path, const std::string& fmt, const std::string& times, bool quaternion) {
  tr::read_options opt = read_options_of(fmt, times, "quat_wxyz", !quaternion);
  stream s;
  py::gil_scoped_release release;
  tr::reader<double> r(path, opt);
  s.poses.repr = opt.repr;
  tr::pose_stream<double> chunk;
  while (r.next(chunk)) s.poses.append(chunk);
  s.warning = r.warning();
  s.stamped = !(r.fmt() == tr::format::kitti && times.empty());
  return s;
}

stream stream_of_arrays(const py::object& stamps, const py::object& translations, const py::object& quaternions,
                        const py::object& poses, bool scalar_first) {
  stream s;
  s.stamped = !stamps.is_none();
  const std::size_t n =
      py::len(poses.is_none() ? translations : poses);  // the Python layer checked that the sizes agree
  py::array_t<double> t = s.stamped ? stamps.cast<py::array_t<double>>() : py::array_t<double>(py::ssize_t(n));
  if (!s.stamped) {
    double* d = t.mutable_data();
    for (std::size_t i = 0; i < n; ++i) d[i] = double(i);
  }
  s.poses = from_arrays<double>(t, py::none(), translations, quaternions, poses, scalar_first);
  if (s.poses.repr == tr::rotation::quaternion) {
    py::gil_scoped_release release;
    s.poses = tr::to_matrix(s.poses);
  }
  return s;
}

// The pairs of ref and est, as the command-line tool's ape and rpe take them.
std::pair<tr::pose_stream<double>, tr::pose_stream<double>> associated(const stream& ref, const stream& est,
                                                                       double max_diff) {
  const tr::association a = ref.stamped && est.stamped
                                ? tr::associate(ref.poses.stamps, est.poses.stamps, max_diff)
                                : tr::associate_by_index(ref.poses.size(), est.poses.size());
  return {tr::select(ref.poses, a.ref), tr::select(est.poses, a.est)};
}

py::dict statistics_dict(const tr::statistics& s) {
  py::dict d;
  d["pairs"] = s.pairs;
  d["rmse"] = s.rmse;
  d["mean"] = s.mean;
  d["median"] = s.median;
  d["std"] = s.std;
  d["min"] = s.min;
  d["max"] = s.max;
  return d;
}

py::dict ape(const stream& ref, const stream& est, const std::string& align, double max_diff) {
  tr::alignment kind;
  if (align == "none") kind = tr::alignment::none;
  else if (align == "se3") kind = tr::alignment::se3;
  else if (align == "sim3") kind = tr::alignment::sim3;
  else throw py::value_error("rigidbatch.trajectory.ape: align must be 'none', 'se3' or 'sim3', not '" + align + "'");
  tr::statistics s;
  {
    py::gil_scoped_release release;
    auto [r, e] = associated(ref, est, max_diff);
    const tr::similarity S = tr::align(r, e, kind);
    s = tr::compute_statistics(tr::ape_translation(r, tr::apply(S, e)));
  }
  return statistics_dict(s);
}

py::dict rpe(const stream& ref, const stream& est, std::size_t delta, const std::string& relation,
             double max_diff) {
  tr::relation rel;
  if (relation == "trans") rel = tr::relation::trans;
  else if (relation == "angle_deg") rel = tr::relation::angle_deg;
  else if (relation == "angle_rad") rel = tr::relation::angle_rad;
  else
    throw py::value_error("rigidbatch.trajectory.rpe: relation must be 'trans', 'angle_deg' or 'angle_rad', not '" +
                          relation + "'");
  tr::statistics s;
  {
    py::gil_scoped_release release;
    auto [r, e] = associated(ref, est, max_diff);
    s = tr::compute_statistics(tr::rpe(r, e, delta, rel));
  }
  return statistics_dict(s);
}

// One pose (12 doubles: R row-major, then t) applied to a point-cloud file, streamed.
py::dict transform_cloud(const std::string& in, const std::string& out, const std::array<double, 12>& pose,
                         const std::string& fmt, std::size_t chunk_points) {
  tr::cloud_options opt;
  opt.fmt = tr::parse_cloud_format(fmt);
  if (chunk_points == 0) throw py::value_error("rigidbatch.trajectory.transform_cloud: chunk_points must be positive");
  opt.chunk_points = chunk_points;
  double g[12];
  for (std::size_t k = 0; k < 12; ++k) g[k] = pose[k];
  tr::cloud_stats st;
  {
    py::gil_scoped_release release;
    st = tr::transform_cloud(in, out, g, opt);
  }
  py::dict d;
  d["format"] = tr::cloud_format_name(st.fmt);
  d["float32"] = st.f32;
  d["points"] = st.points;
  d["chunks"] = st.chunks;
  d["bytes_read"] = st.bytes_read;
  d["bytes_written"] = st.bytes_written;
  return d;
}

}  // namespace

void bind_trajectory(py::module_& parent) {
  py::module_ m = parent.def_submodule("trajectory", "rigidbatch::trajectory: files, association and metrics");
  // Bad data in a file, or a file that cannot be opened or written: both an OSError and a
  // ValueError, with the library's message (file, line, field).
  static py::exception<tr::io_error> file_error(
      m, "FileError", py::make_tuple(py::handle(PyExc_OSError), py::handle(PyExc_ValueError)));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tr::io_error& e) {
      file_error(e.what());
    }
  });
  m.def("read", &read, py::arg("path"), py::arg("format"), py::arg("times"), py::arg("csv_rotation"),
        py::arg("matrix"), py::arg("scalar_first"), py::arg("single"),
        "A whole file as a dict of arrays: timestamps, timestamps_ns (or None), translations and quaternions "
        "(or poses (N, 4, 4) when matrix), and format, normalised, warning.");
  m.def("write", &write, py::arg("path"), py::arg("format"), py::arg("times"), py::arg("csv_rotation"),
        py::arg("timestamps"), py::arg("timestamps_ns"), py::arg("translations"), py::arg("quaternions"),
        py::arg("poses"), py::arg("scalar_first"), py::arg("single"),
        "Writes C-contiguous arrays (translations + quaternions, or poses (N, 3, 4)) to a file, all or nothing.");
  py::class_<stream>(m, "Stream", "A trajectory as the metrics take it (double, matrix form).")
      .def("__len__", [](const stream& s) { return s.poses.size(); })
      .def_property_readonly("stamped", [](const stream& s) { return s.stamped; })
      .def_property_readonly("warning", [](const stream& s) { return s.warning; });
  m.def("load", &load, py::arg("path"), py::arg("format"), py::arg("times"), py::arg("quaternion") = false);
  // The tool's rpe keeps two files that hold t + q in that form (tq_relative); rpe here does the
  // same, for the same numbers.
  m.def("holds_translation_quat", &tr::holds_translation_quat, py::arg("path"), py::arg("format"));
  m.def("stream", &stream_of_arrays, py::arg("timestamps"), py::arg("translations"), py::arg("quaternions"),
        py::arg("poses"), py::arg("scalar_first"));
  m.def("ape", &ape, py::arg("ref"), py::arg("est"), py::arg("align"), py::arg("max_diff"));
  m.def("transform_cloud", &transform_cloud, py::arg("input"), py::arg("output"), py::arg("pose"), py::arg("format"),
        py::arg("chunk_points"));
  m.def("rpe", &rpe, py::arg("ref"), py::arg("est"), py::arg("delta"), py::arg("relation"), py::arg("max_diff"));
}

}  // namespace rigidbatch_python
