// The chunked reader: one block of text (or of .npy rows) at a time, text blocks split between
// threads at line boundaries, the pieces joined in file order.
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <optional>

#include "block_source.hpp"
#include "npy.hpp"
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/error.hpp"
#include "rigidbatch/euler.hpp"
#include "rigidbatch/quat.hpp"
#include "rigidbatch/trajectory/io.hpp"
#include "text_parse.hpp"

namespace rigidbatch::trajectory {

using detail::parsed_lines;

format parse_format(const std::string& name) {
  if (name == "auto") return format::automatic;
  if (name == "tum") return format::tum;
  if (name == "kitti") return format::kitti;
  if (name == "euroc") return format::euroc;
  if (name == "npy") return format::npy;
  if (name == "csv") return format::csv;
  throw error("rigidbatch::trajectory::parse_format: unknown format '" + name +
              "' (expected tum, kitti, euroc, npy, csv or auto)");
}

csv_rotation parse_csv_rotation(const std::string& name) {
  for (csv_rotation r : {csv_rotation::quat_wxyz, csv_rotation::quat_xyzw, csv_rotation::rotvec, csv_rotation::matrix,
                         csv_rotation::euler_xyz, csv_rotation::euler_zyx})
    if (name == csv_rotation_name(r)) return r;
  throw error("rigidbatch::trajectory::parse_csv_rotation: unknown rotation '" + name +
              "' (expected quat_wxyz, quat_xyzw, rotvec, matrix, euler_xyz or euler_zyx)");
}

const char* csv_rotation_name(csv_rotation r) {
  switch (r) {
    case csv_rotation::quat_wxyz: return "quat_wxyz";
    case csv_rotation::quat_xyzw: return "quat_xyzw";
    case csv_rotation::rotvec: return "rotvec";
    case csv_rotation::matrix: return "matrix";
    case csv_rotation::euler_xyz: return "euler_xyz";
    default: return "euler_zyx";
  }
}

const char* format_name(format f) {
  switch (f) {
    case format::tum: return "tum";
    case format::kitti: return "kitti";
    case format::euroc: return "euroc";
    case format::npy: return "npy";
    case format::csv: return "csv";
    default: return "auto";
  }
}

namespace {
bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}
}  // namespace

bool holds_translation_quat(const std::string& path, const std::string& fmt) {
  const format f = fmt.empty() || fmt == "auto" ? detect_format(path) : parse_format(fmt);
  return f == format::tum || f == format::euroc;
}

format detect_format(const std::string& path) {
  if (ends_with(path, ".npy")) return format::npy;
  if (ends_with(path, ".csv")) return format::euroc;
  std::string head = detail::read_prefix(path, 1 << 16);
  std::size_t n = detail::count_fields_of_first_line(head.data(), head.data() + head.size());
  if (n == 8) return format::tum;
  if (n == 12) return format::kitti;
  throw io_error(path + ": cannot tell the format: the first line of data has " + std::to_string(n) +
                 " fields (8 is TUM, 12 KITTI); name it with a format option");
}

template <class T>
struct reader<T>::impl {
  std::string path;
  read_options opt;
  format fmt = format::tum;
  read_stats stats;
  std::optional<detail::block_source> text;
  // KITTI times: a second block source, and the stamps parsed but not yet handed out.
  std::optional<detail::block_source> times;
  std::vector<double> pending_times;
  std::size_t pending_first = 0;
  std::optional<double> last_time_in_times;
  // .npy
  std::FILE* npy = nullptr;
  detail::npy_header npy_h;
  std::size_t npy_next_row = 0;
  std::vector<unsigned char> npy_buf;

  std::optional<double> last_stamp;  // of the previous chunk, for the order check
  std::vector<parsed_lines<T>> pieces;

  ~impl() {
    if (npy) std::fclose(npy);
  }

  int threads() const {
    int n = opt.threads > 0 ? opt.threads : rigidbatch::num_threads();
    return n > 0 ? n : omp_get_max_threads();
  }

  [[noreturn]] void fail_at(const std::string& file, std::size_t line, const std::string& what) const {
    throw io_error(file + ":" + std::to_string(line) + ": " + what);
  }

  // Fills pending_times until n are available past pending_first.
  void take_times(std::size_t n, std::vector<double>& out) {
    while (pending_times.size() - pending_first < n) {
      pending_times.erase(pending_times.begin(), pending_times.begin() + static_cast<std::ptrdiff_t>(pending_first));
      pending_first = 0;
      const char *b, *e;
      std::size_t line0;
      if (!times->next(b, e, line0))
        throw io_error(opt.times_path + ": has " + std::to_string(stats.poses + pending_times.size()) +
                       " timestamps, fewer than the poses of " + path);
      parsed_lines<double> p;
      detail::parse_stamp_lines(b, e, opt.require_increasing, p);
      if (p.failed) fail_at(opt.times_path, line0 + p.error_line - 1, p.error);
      if (opt.require_increasing && !p.stamps.empty() && last_time_in_times && !(p.stamps[0] > *last_time_in_times))
        fail_at(opt.times_path, line0 + p.first_pose_line - 1, "field 1 (t): timestamps must increase");
      if (!p.stamps.empty()) last_time_in_times = p.stamps.back();
      times->consumed_lines(p.lines);
      pending_times.insert(pending_times.end(), p.stamps.begin(), p.stamps.end());
    }
    out.assign(pending_times.begin() + static_cast<std::ptrdiff_t>(pending_first),
               pending_times.begin() + static_cast<std::ptrdiff_t>(pending_first + n));
    pending_first += n;
  }

  void check_times_exhausted() {
    if (!times) return;
    std::size_t extra = pending_times.size() - pending_first;
    const char *b, *e;
    std::size_t line0;
    while (times->next(b, e, line0)) {
      parsed_lines<double> p;
      detail::parse_stamp_lines(b, e, false, p);
      if (p.failed) fail_at(opt.times_path, line0 + p.error_line - 1, p.error);
      times->consumed_lines(p.lines);
      extra += p.stamps.size();
    }
    if (extra)
      throw io_error(opt.times_path + ": has " + std::to_string(stats.poses + extra) + " timestamps, but " + path +
                     " has " + std::to_string(stats.poses) + " poses");
  }

  // Planes 3-5 hold rotation vectors or Euler angles as parsed: the quaternions of planes 3-6
  // from them.
  void angles_to_quaternions(pose_stream<T>& dst, std::size_t n) {
    std::array<std::vector<T>, 3> a = {std::move(dst.planes[3]), std::move(dst.planes[4]), std::move(dst.planes[5])};
    for (std::size_t k = 3; k < 7; ++k) dst.planes[k].assign(n, T(0));
    const soa_view<const T, 3> angles({a[0].data(), a[1].data(), a[2].data()}, n);
    const soa_view<T, 4> q({dst.planes[3].data(), dst.planes[4].data(), dst.planes[5].data(), dst.planes[6].data()}, n);
    if (opt.csv == csv_rotation::rotvec) quat_from_rotvec(angles, q);
    else if (opt.csv == csv_rotation::euler_xyz) euler_xyz_to_quat(angles, q);
    else euler_zyx_to_quat(angles, q);
  }

  // Splits [b, e) at line starts into at most `parts` pieces and parses them in parallel.
  void parse_text_block(const char* b, const char* e) {
    const std::size_t len = static_cast<std::size_t>(e - b);
    std::size_t parts = static_cast<std::size_t>(std::max(1, threads()));
    parts = std::min(parts, std::max<std::size_t>(1, len / (64u << 10)));  // a piece of at least 64 KiB
    std::vector<const char*> cut(parts + 1);
    cut[0] = b;
    cut[parts] = e;
    for (std::size_t k = 1; k < parts; ++k) {
      const char* p = std::max(cut[k - 1], b + len * k / parts);
      const char* nl = p < e ? static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(e - p))) : nullptr;
      cut[k] = nl ? nl + 1 : e;
    }
    pieces.resize(parts);
    const auto n = static_cast<std::ptrdiff_t>(parts);
#pragma omp parallel for num_threads(static_cast<int>(parts)) schedule(static, 1) if (parts > 1)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      auto& piece = pieces[static_cast<std::size_t>(k)];
      piece.clear();
      detail::parse_lines(fmt, opt.csv, cut[k], cut[k + 1], opt.quat_tolerance, opt.require_increasing, piece);
    }
  }

  // Joins the pieces into chunk, checking their order and errors; returns the poses.
  std::size_t join(pose_stream<T>& chunk, std::size_t first_line, const std::string& where_prefix, bool text_lines) {
    std::size_t line = first_line;
    std::size_t total = 0;
    for (auto& p : pieces) {
      if (p.failed) {
        if (text_lines) fail_at(path, line + p.error_line - 1, p.error);
        throw io_error(where_prefix + ": " + p.error);
      }
      if (opt.require_increasing && fmt != format::kitti && !p.stamps.empty() && last_stamp &&
          !(p.stamps[0] > *last_stamp)) {
        if (text_lines) fail_at(path, line + p.first_pose_line - 1, "field 1: timestamps must increase");
        throw io_error(where_prefix + ": row " + std::to_string(stats.poses + total) + ": timestamps must increase");
      }
      if (!p.stamps.empty()) last_stamp = p.stamps.back();
      line += p.lines;
      total += p.stamps.size();
      stats.normalised += p.normalised;
    }
    stats.lines += line - first_line;
    const rotation native = detail::native_rotation(fmt, opt.csv) == rotation::matrix ||
                                    (fmt == format::npy && npy_h.cols == 12)
                                ? rotation::matrix : rotation::quaternion;
    pose_stream<T> native_chunk;
    pose_stream<T>& dst = native == opt.repr ? chunk : native_chunk;
    dst.clear();
    dst.repr = native;
    // The first piece's vectors become the chunk's (its capacity is its line count, no copy);
    // the others are appended.
    dst.stamps.swap(pieces[0].stamps);
    dst.stamps_ns.swap(pieces[0].stamps_ns);
    for (std::size_t k = 0; k < dst.plane_count(); ++k) dst.planes[k].swap(pieces[0].planes[k]);
    dst.reserve(total);
    for (std::size_t j = 1; j < pieces.size(); ++j) {
      auto& p = pieces[j];
      dst.stamps.insert(dst.stamps.end(), p.stamps.begin(), p.stamps.end());
      dst.stamps_ns.insert(dst.stamps_ns.end(), p.stamps_ns.begin(), p.stamps_ns.end());
      for (std::size_t k = 0; k < dst.plane_count(); ++k)
        dst.planes[k].insert(dst.planes[k].end(), p.planes[k].begin(), p.planes[k].end());
    }
    if (fmt == format::csv && (opt.csv == csv_rotation::rotvec || opt.csv == csv_rotation::euler_xyz ||
                               opt.csv == csv_rotation::euler_zyx))
      angles_to_quaternions(dst, total);
    if (fmt == format::kitti) {
      if (times) take_times(total, dst.stamps);
      else
        for (std::size_t i = 0; i < total; ++i) dst.stamps[i] = static_cast<double>(stats.poses + i);
    }
    if (native != opt.repr) chunk = native == rotation::matrix ? to_quaternion(dst) : to_matrix(dst);
    stats.poses += total;
    return total;
  }
};

template <class T>
reader<T>::reader(const std::string& path, const read_options& opt) : impl_(std::make_unique<impl>()) {
  impl_->path = path;
  impl_->opt = opt;
  impl_->fmt = opt.fmt == format::automatic ? detect_format(path) : opt.fmt;
  if (!opt.times_path.empty() && impl_->fmt != format::kitti)
    throw error("rigidbatch::trajectory::reader: a times file is only for KITTI poses, not " +
                std::string(format_name(impl_->fmt)));
  if (impl_->fmt == format::npy) {
    impl_->npy = std::fopen(path.c_str(), "rb");
    if (!impl_->npy) throw io_error(path + ": cannot open for reading: " + std::strerror(errno));
    impl_->npy_h = detail::read_npy_header(impl_->npy, path);
  } else {
    impl_->text.emplace(path, opt.block_bytes);
    if (!opt.times_path.empty()) impl_->times.emplace(opt.times_path, opt.block_bytes);
  }
}

template <class T>
reader<T>::~reader() = default;

template <class T>
std::size_t reader<T>::next(pose_stream<T>& chunk) {
  impl& m = *impl_;
  if (m.fmt == format::npy) {
    const auto& h = m.npy_h;
    const std::size_t row_bytes = h.cols * (h.f32 ? 4 : 8);
    const std::size_t rows = std::min(h.rows - m.npy_next_row, max_chunk_poses());
    chunk.clear();
    chunk.repr = m.opt.repr;
    if (rows == 0) return 0;
    m.npy_buf.resize(rows * row_bytes);
    if (std::fread(m.npy_buf.data(), 1, m.npy_buf.size(), m.npy) != m.npy_buf.size())
      throw io_error(m.path + ": the file ends before the " + std::to_string(h.rows) + " rows its header declares");
    m.pieces.resize(1);
    m.pieces[0].clear();
    detail::convert_npy_rows(h, m.npy_buf.data(), rows, m.npy_next_row, m.opt.quat_tolerance, m.opt.require_increasing,
                             m.pieces[0]);
    m.npy_next_row += rows;
    return m.join(chunk, 1, m.path, false);
  }
  const char *b, *e;
  std::size_t first_line;
  while (m.text->next(b, e, first_line)) {
    m.parse_text_block(b, e);
    std::size_t n = m.join(chunk, first_line, m.path, true);
    m.text->consumed_lines(m.stats.lines - (first_line - 1));
    if (n) return n;
  }
  m.check_times_exhausted();
  chunk.clear();
  chunk.repr = m.opt.repr;
  return 0;
}

template <class T>
format reader<T>::fmt() const { return impl_->fmt; }
template <class T>
const read_stats& reader<T>::stats() const { return impl_->stats; }

template <class T>
std::size_t reader<T>::max_chunk_poses() const {
  if (impl_->fmt == format::npy) {
    const std::size_t row_bytes = impl_->npy_h.cols * (impl_->npy_h.f32 ? 4 : 8);
    return std::max<std::size_t>(1, impl_->opt.block_bytes / row_bytes);
  }
  // Each field takes at least one character and one separator (or the newline).
  const std::size_t fields = impl_->fmt == format::kitti ? 12 : impl_->fmt == format::csv ? 7 : 8;
  return (std::max<std::size_t>(impl_->opt.block_bytes, 64) + 1) / (2 * fields);
}

template <class T>
std::size_t reader<T>::bytes_read() const {
  if (impl_->fmt == format::npy) {
    const auto& h = impl_->npy_h;
    return h.data_offset + impl_->npy_next_row * h.cols * (h.f32 ? 4 : 8);
  }
  return impl_->text->bytes_returned();
}

template <class T>
std::size_t reader<T>::file_bytes() const {
  if (impl_->fmt == format::npy) {
    const auto& h = impl_->npy_h;
    return h.data_offset + h.rows * h.cols * (h.f32 ? 4 : 8);
  }
  return impl_->text->file_bytes();
}

template <class T>
std::string reader<T>::warning() const {
  if (impl_->stats.normalised == 0) return "";
  return impl_->path + ": " + std::to_string(impl_->stats.normalised) + " of " + std::to_string(impl_->stats.poses) +
         " quaternions were not of unit norm and were normalised";
}

template <class T>
pose_stream<T> read_trajectory(const std::string& path, const read_options& opt, read_stats* stats) {
  reader<T> r(path, opt);
  pose_stream<T> all, chunk;
  all.repr = opt.repr;
  while (r.next(chunk)) {
    // After the first chunk, room for the whole file at the first chunk's bytes per pose (plus
    // 5%): one allocation instead of a regrowth every doubling.
    if (all.size() == 0 && r.bytes_read() && r.file_bytes() > r.bytes_read())
      all.reserve(static_cast<std::size_t>(1.05 * double(chunk.size()) * double(r.file_bytes()) / double(r.bytes_read())));
    all.append(chunk);
  }
  if (stats) *stats = r.stats();
  return all;
}

template class reader<float>;
template class reader<double>;
template pose_stream<float> read_trajectory(const std::string&, const read_options&, read_stats*);
template pose_stream<double> read_trajectory(const std::string&, const read_options&, read_stats*);

}  // namespace rigidbatch::trajectory
