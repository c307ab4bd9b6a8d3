// The .npy container: a magic string, a Python-dict header, then the raw array.
#include "npy.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace rigidbatch::trajectory::detail {

namespace {
constexpr char magic[] = "\x93NUMPY";
constexpr const char* tum_cols[] = {"t", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
constexpr const char* kitti_cols[] = {"r00", "r01", "r02", "tx", "r10", "r11", "r12", "ty",
                                      "r20", "r21", "r22", "tz"};

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw io_error(path + ": .npy header: " + what);
}

// The text after "'key':" in the header dict, blanks skipped.
std::string after_key(const std::string& h, const std::string& key, const std::string& path) {
  std::size_t k = h.find("'" + key + "'");
  if (k == std::string::npos) bad(path, "no '" + key + "' entry");
  k = h.find(':', k);
  if (k == std::string::npos) bad(path, "no value for '" + key + "'");
  ++k;
  while (k < h.size() && h[k] == ' ') ++k;
  return h.substr(k);
}
}  // namespace

npy_array read_npy_array(std::FILE* f, const std::string& path) {
  unsigned char pre[12];
  if (std::fread(pre, 1, 10, f) != 10 || std::memcmp(pre, magic, 6) != 0)
    throw io_error(path + ": not a .npy file (no \\x93NUMPY magic string)");
  const unsigned major = pre[6];
  std::size_t len = 0, offset = 10;
  if (major == 1) {
    len = pre[8] | (std::size_t(pre[9]) << 8);
  } else if (major == 2 || major == 3) {
    if (std::fread(pre + 10, 1, 2, f) != 2) bad(path, "truncated");
    len = pre[8] | (std::size_t(pre[9]) << 8) | (std::size_t(pre[10]) << 16) | (std::size_t(pre[11]) << 24);
    offset = 12;
  } else {
    bad(path, "format version " + std::to_string(major) + " is not one of 1, 2, 3");
  }
  std::string h(len, '\0');
  if (std::fread(h.data(), 1, len, f) != len) bad(path, "truncated");
  npy_array out;
  out.data_offset = offset + len;
  std::string d = after_key(h, "descr", path);
  if (d.rfind("'<f8'", 0) == 0) out.f32 = false;
  else if (d.rfind("'<f4'", 0) == 0) out.f32 = true;
  else bad(path, "expected dtype '<f8' or '<f4', found " + d.substr(0, d.find(',')));
  if (after_key(h, "fortran_order", path).rfind("False", 0) != 0)
    bad(path, "expected C order (fortran_order False)");
  std::string s = after_key(h, "shape", path);
  std::size_t close = s.find(')');
  if (s.empty() || s[0] != '(' || close == std::string::npos) bad(path, "cannot read the shape");
  std::vector<std::size_t>& dims = out.dims;
  out.shape_text = "(" + s.substr(1, close - 1) + ")";
  std::string inner = s.substr(1, close - 1);
  for (std::size_t i = 0; i < inner.size();) {
    while (i < inner.size() && (inner[i] == ' ' || inner[i] == ',')) ++i;
    if (i >= inner.size()) break;
    std::size_t j = i;
    while (j < inner.size() && inner[j] >= '0' && inner[j] <= '9') ++j;
    if (j == i) bad(path, "cannot read the shape (" + inner + ")");
    dims.push_back(std::stoull(inner.substr(i, j - i)));
    i = j;
  }
  return out;
}

npy_header read_npy_header(std::FILE* f, const std::string& path) {
  const npy_array a = read_npy_array(f, path);
  if (a.dims.size() != 2 || (a.dims[1] != 8 && a.dims[1] != 12))
    bad(path, "expected shape (N, 8) (t tx ty tz qx qy qz qw) or (N, 12) (KITTI rows), found " + a.shape_text);
  npy_header out;
  out.f32 = a.f32;
  out.rows = a.dims[0];
  out.cols = a.dims[1];
  out.data_offset = a.data_offset;
  return out;
}

std::string npy_header_text(std::size_t rows, std::size_t cols) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                     std::to_string(cols) + "), }";
  const std::size_t total = 128;  // magic + version + length + dict, a multiple of 64 as numpy asks
  std::string out(magic, 6);
  out += '\x01';
  out += '\x00';
  const std::size_t len = total - 10;
  out += static_cast<char>(len & 0xff);
  out += static_cast<char>(len >> 8);
  dict.resize(len - 1, ' ');
  out += dict;
  out += '\n';
  return out;
}

template <class T>
void convert_npy_rows(const npy_header& h, const unsigned char* data, std::size_t count, std::size_t row_first,
                      double quat_tolerance, bool require_increasing, parsed_lines<T>& out) {
  const std::size_t bytes = h.f32 ? 4 : 8;
  double v[12];
  for (std::size_t r = 0; r < count; ++r) {
    const unsigned char* row = data + r * h.cols * bytes;
    ++out.lines;
    for (std::size_t c = 0; c < h.cols; ++c) {
      if (h.f32) {
        float x;
        std::memcpy(&x, row + 4 * c, 4);
        v[c] = x;
      } else {
        std::memcpy(&v[c], row + 8 * c, 8);
      }
      if (!std::isfinite(v[c])) {
        out.failed = true;
        out.error_line = out.lines;
        out.error = "row " + std::to_string(row_first + r) + ", column " + std::to_string(c) + " (" +
                    (h.cols == 8 ? tum_cols[c] : kitti_cols[c]) + "): expected a finite number, found " +
                    std::to_string(v[c]);
        return;
      }
    }
    double stamp = static_cast<double>(row_first + r);
    if (h.cols == 12) {
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) out.planes[3 * i + j].push_back(static_cast<T>(v[4 * i + j]));
        out.planes[9 + i].push_back(static_cast<T>(v[4 * i + 3]));
      }
    } else {
      stamp = v[0];
      if (require_increasing && !out.stamps.empty() && !(stamp > out.stamps.back())) {
        out.failed = true;
        out.error_line = out.lines;
        out.error = "row " + std::to_string(row_first + r) + ", column 0 (t): timestamps must increase";
        return;
      }
      T q[4] = {static_cast<T>(v[7]), static_cast<T>(v[4]), static_cast<T>(v[5]), static_cast<T>(v[6])};
      double n2 = 0;
      for (T c : q) n2 += double(c) * double(c);
      if (n2 == 0) {
        out.failed = true;
        out.error_line = out.lines;
        out.error = "row " + std::to_string(row_first + r) + ", columns 4-7 (qx qy qz qw): the quaternion is zero; "
                    "expected a rotation";
        return;
      }
      if (std::fabs(n2 - 1) > quat_tolerance) {
        const double s = 1 / std::sqrt(n2);
        for (T& c : q) c = static_cast<T>(c * s);
        ++out.normalised;
      }
      for (std::size_t k = 0; k < 3; ++k) out.planes[k].push_back(static_cast<T>(v[1 + k]));
      for (std::size_t k = 0; k < 4; ++k) out.planes[3 + k].push_back(q[k]);
    }
    if (out.stamps.empty()) out.first_pose_line = out.lines;
    out.stamps.push_back(stamp);
  }
}

template void convert_npy_rows(const npy_header&, const unsigned char*, std::size_t, std::size_t, double, bool,
                               parsed_lines<float>&);
template void convert_npy_rows(const npy_header&, const unsigned char*, std::size_t, std::size_t, double, bool,
                               parsed_lines<double>&);

}  // namespace rigidbatch::trajectory::detail
