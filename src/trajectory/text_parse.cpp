// Line parsing: lenient about whitespace, strict about values (std::from_chars, whole field,
// finite). Comments run from '#' to the end of the line.
#include "text_parse.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace rigidbatch::trajectory::detail {

namespace {

constexpr const char* tum_names[] = {"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
constexpr const char* kitti_names[] = {"r00", "r01", "r02", "tx", "r10", "r11", "r12", "ty",
                                       "r20", "r21", "r22", "tz"};
constexpr const char* euroc_names[] = {"timestamp", "px", "py", "pz", "qw", "qx", "qy", "qz"};
constexpr const char* csv_wxyz[] = {"t", "tx", "ty", "tz", "qw", "qx", "qy", "qz"};
constexpr const char* csv_xyzw[] = {"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
constexpr const char* csv_rotvec[] = {"t", "tx", "ty", "tz", "rx", "ry", "rz"};
constexpr const char* csv_matrix[] = {"t", "tx", "ty", "tz", "r00", "r01", "r02", "r10", "r11", "r12", "r20", "r21",
                                      "r22"};
constexpr const char* csv_euler_xyz[] = {"t", "tx", "ty", "tz", "euler_x", "euler_y", "euler_z"};
constexpr const char* csv_euler_zyx[] = {"t", "tx", "ty", "tz", "euler_z", "euler_y", "euler_x"};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// The line without its comment, its CR and surrounding blanks.
std::string_view content(const char* b, const char* e) {
  if (const void* hash = std::memchr(b, '#', static_cast<std::size_t>(e - b))) e = static_cast<const char*>(hash);
  if (e != b && e[-1] == '\r') --e;
  while (b != e && is_blank(*b)) ++b;
  while (e != b && is_blank(e[-1])) --e;
  return {b, static_cast<std::size_t>(e - b)};
}

// Up to max_fields fields of a line, split by blanks (sep == 0) or by sep with blanks trimmed;
// returns the number of fields found (counting past max_fields).
std::size_t split(std::string_view s, char sep, std::string_view* fields, std::size_t max_fields) {
  std::size_t n = 0;
  std::size_t i = 0;
  if (s.empty()) return 0;
  if (sep == 0) {
    while (i < s.size()) {
      std::size_t j = i;
      while (j < s.size() && !is_blank(s[j])) ++j;
      if (n < max_fields) fields[n] = s.substr(i, j - i);
      ++n;
      i = j;
      while (i < s.size() && is_blank(s[i])) ++i;
    }
    return n;
  }
  while (true) {
    std::size_t j = s.find(sep, i);
    std::size_t stop = j == std::string_view::npos ? s.size() : j;
    std::size_t a = i, b = stop;
    while (a < b && is_blank(s[a])) ++a;
    while (b > a && is_blank(s[b - 1])) --b;
    if (n < max_fields) fields[n] = s.substr(a, b - a);
    ++n;
    if (j == std::string_view::npos) return n;
    i = j + 1;
  }
}

template <class V>
bool read_number(std::string_view f, V& v, std::string& why) {
  if (f.empty()) {
    why = "expected a number, found an empty field";
    return false;
  }
  auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec == std::errc::result_out_of_range) {
    why = "the number " + quote(f.data(), f.data() + f.size()) + " is out of range";
    return false;
  }
  if (ec != std::errc() || p != f.data() + f.size()) {
    why = "expected a number, found " + quote(f.data(), f.data() + f.size());
    return false;
  }
  if constexpr (std::is_floating_point_v<V>) {
    if (!std::isfinite(v)) {
      why = "expected a finite number, found " + quote(f.data(), f.data() + f.size());
      return false;
    }
  }
  return true;
}

struct layout {
  const char* const* names;
  std::size_t fields;  // needed
  bool extra_allowed;  // EuRoC files carry velocities and biases after the pose
  char sep;
};

layout layout_of(format f, csv_rotation c) {
  if (f == format::csv) switch (c) {
      case csv_rotation::quat_wxyz: return {csv_wxyz, 8, false, ','};
      case csv_rotation::quat_xyzw: return {csv_xyzw, 8, false, ','};
      case csv_rotation::rotvec: return {csv_rotvec, 7, false, ','};
      case csv_rotation::matrix: return {csv_matrix, 13, false, ','};
      case csv_rotation::euler_xyz: return {csv_euler_xyz, 7, false, ','};
      case csv_rotation::euler_zyx: return {csv_euler_zyx, 7, false, ','};
    }
  switch (f) {
    case format::tum: return {tum_names, 8, false, 0};
    case format::kitti: return {kitti_names, 12, false, 0};
    case format::euroc: return {euroc_names, 8, true, ','};
    default: return {nullptr, 0, false, 0};
  }
}

std::string field_label(const layout& L, std::size_t k) {
  return "field " + std::to_string(k + 1) + " (" + L.names[k] + ")";
}

}  // namespace

bool read_finite(std::string_view field, double& v, std::string& why) { return read_number(field, v, why); }

std::string quote(const char* b, const char* e) {
  std::string s(b, e);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return "'" + s + "'";
}

template <class T>
void parsed_lines<T>::clear() {
  stamps.clear();
  stamps_ns.clear();
  for (auto& p : planes) p.clear();
  lines = normalised = first_pose_line = error_line = 0;
  failed = false;
  error.clear();
}

template <class T>
void parse_lines(format f, csv_rotation csv, const char* begin, const char* end, double quat_tolerance,
                 bool require_increasing, parsed_lines<T>& out) {
  const layout L = layout_of(f, csv);
  std::string_view fields[13];
  std::string why;
  T v[12];
  auto fail = [&](std::string msg) {
    out.failed = true;
    out.error_line = out.lines;
    out.error = std::move(msg);
  };
  // At most one pose a line: reserving that many up front saves the vectors' regrowth (whose
  // copies and page faults took a third of the time of reading a large file).
  std::size_t max_poses = 1;
  for (const char* q = begin; (q = static_cast<const char*>(std::memchr(q, '\n', static_cast<std::size_t>(end - q))));
       ++q)
    ++max_poses;
  out.stamps.reserve(out.stamps.size() + max_poses);
  if (f == format::euroc) out.stamps_ns.reserve(out.stamps_ns.size() + max_poses);
  for (std::size_t k = 0; k < (native_rotation(f, csv) == rotation::matrix ? 12u : 7u); ++k)
    out.planes[k].reserve(out.planes[k].size() + max_poses);
  const char* p = begin;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* e = nl ? nl : end;
    ++out.lines;
    std::string_view s = content(p, e);
    p = nl ? nl + 1 : end;
    if (s.empty()) continue;
    std::size_t n = split(s, L.sep, fields, L.fields);
    if (n < L.fields || (n > L.fields && !L.extra_allowed)) {
      std::string names;
      for (std::size_t k = 0; k < L.fields; ++k) names += std::string(k ? " " : "") + L.names[k];
      fail("expected " + std::string(L.extra_allowed ? "at least " : "") + std::to_string(L.fields) + " fields (" +
           names + "), found " + std::to_string(n));
      return;
    }
    double stamp = 0;
    std::int64_t ns = 0;
    std::size_t first_value = 0;
    if (f == format::euroc) {
      if (!read_number(fields[0], ns, why)) {
        fail(field_label(L, 0) + ": expected an integer of nanoseconds, found " +
             quote(fields[0].data(), fields[0].data() + fields[0].size()));
        return;
      }
      stamp = static_cast<double>(ns) / 1e9;
      first_value = 1;
    } else if (f == format::tum || f == format::csv) {
      if (!read_number(fields[0], stamp, why)) {
        fail(field_label(L, 0) + ": " + why);
        return;
      }
      first_value = 1;
    } else {
      stamp = 0;  // KITTI: the caller sets the frame index or the times file's stamp
    }
    for (std::size_t k = first_value; k < L.fields; ++k)
      if (!read_number(fields[k], v[k - first_value], why)) {
        fail(field_label(L, k) + ": " + why);
        return;
      }
    if (require_increasing && f != format::kitti && !out.stamps.empty() && !(stamp > out.stamps.back())) {
      fail(field_label(L, 0) + ": timestamps must increase, but " +
           quote(fields[0].data(), fields[0].data() + fields[0].size()) + " follows a stamp not smaller");
      return;
    }
    const bool csv_angles = f == format::csv && (csv == csv_rotation::rotvec || csv == csv_rotation::euler_xyz ||
                                                 csv == csv_rotation::euler_zyx);
    if (f == format::kitti) {
      // r00 r01 r02 tx r10 r11 r12 ty r20 r21 r22 tz -> R row-major, then p
      for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) out.planes[3 * r + c].push_back(v[4 * r + c]);
        out.planes[9 + r].push_back(v[4 * r + 3]);
      }
    } else if (f == format::csv && csv == csv_rotation::matrix) {
      for (std::size_t k = 0; k < 9; ++k) out.planes[k].push_back(v[3 + k]);
      for (std::size_t k = 0; k < 3; ++k) out.planes[9 + k].push_back(v[k]);
    } else if (csv_angles) {
      for (std::size_t k = 0; k < 6; ++k) out.planes[k].push_back(v[k]);
    } else {
      // t then q; TUM stores q scalar-last, EuRoC scalar-first; the planes are w x y z.
      T q[4];
      if (f == format::tum || (f == format::csv && csv == csv_rotation::quat_xyzw)) {
        q[0] = v[6], q[1] = v[3], q[2] = v[4], q[3] = v[5];
      } else {
        q[0] = v[3], q[1] = v[4], q[2] = v[5], q[3] = v[6];
      }
      double n2 = 0;
      for (T c : q) n2 += double(c) * double(c);
      if (n2 == 0) {
        fail(std::string(f == format::tum || csv == csv_rotation::quat_xyzw ? "fields 5-8 (qx qy qz qw)"
                                                                              : "fields 5-8 (qw qx qy qz)") +
             ": the quaternion is zero; expected a rotation");
        return;
      }
      if (std::fabs(n2 - 1) > quat_tolerance) {
        const double inv = 1 / std::sqrt(n2);
        for (T& c : q) c = static_cast<T>(c * inv);
        ++out.normalised;
      }
      for (std::size_t k = 0; k < 3; ++k) out.planes[k].push_back(v[k]);
      for (std::size_t k = 0; k < 4; ++k) out.planes[3 + k].push_back(q[k]);
    }
    if (out.stamps.empty()) out.first_pose_line = out.lines;
    out.stamps.push_back(stamp);
    if (f == format::euroc) out.stamps_ns.push_back(ns);
  }
}

void parse_stamp_lines(const char* begin, const char* end, bool require_increasing, parsed_lines<double>& out) {
  std::string_view fields[1];
  std::string why;
  const char* p = begin;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* e = nl ? nl : end;
    ++out.lines;
    std::string_view s = content(p, e);
    p = nl ? nl + 1 : end;
    if (s.empty()) continue;
    std::size_t n = split(s, 0, fields, 1);
    double t = 0;
    if (n != 1) why = "expected 1 field (t), found " + std::to_string(n);
    if (n != 1 || !read_number(fields[0], t, why)) {
      out.failed = true;
      out.error_line = out.lines;
      out.error = n != 1 ? why : "field 1 (t): " + why;
      return;
    }
    if (require_increasing && !out.stamps.empty() && !(t > out.stamps.back())) {
      out.failed = true;
      out.error_line = out.lines;
      out.error = "field 1 (t): timestamps must increase, but " + quote(fields[0].data(), fields[0].data() +
                  fields[0].size()) + " follows a stamp not smaller";
      return;
    }
    if (out.stamps.empty()) out.first_pose_line = out.lines;
    out.stamps.push_back(t);
  }
}

std::size_t count_fields_of_first_line(const char* begin, const char* end) {
  std::string_view fields[1];
  const char* p = begin;
  while (p < end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* e = nl ? nl : end;
    std::string_view s = content(p, e);
    if (!s.empty()) return split(s, 0, fields, 0);
    if (!nl) break;
    p = nl + 1;
  }
  return 0;
}

template struct parsed_lines<float>;
template struct parsed_lines<double>;
template void parse_lines(format, csv_rotation, const char*, const char*, double, bool, parsed_lines<float>&);
template void parse_lines(format, csv_rotation, const char*, const char*, double, bool, parsed_lines<double>&);

}  // namespace rigidbatch::trajectory::detail
