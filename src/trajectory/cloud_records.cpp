// Binary point records (.npy rows, PLY vertices) transformed chunk by chunk.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

#include "cloud_detail.hpp"
#include "rigidbatch/cloud.hpp"
#include "rigidbatch/so3.hpp"

namespace rigidbatch::trajectory::detail {

cloud_pose::cloud_pose(const double (&g)[12]) {
  for (int k = 0; k < 12; ++k) {
    d[k] = g[k];
    f[k] = static_cast<float>(g[k]);
  }
  for (int k = 0; k < 9; ++k) {
    rd[k] = g[k];
    rf[k] = static_cast<float>(g[k]);
  }
}

input_file::input_file(const std::string& path) : f_(std::fopen(path.c_str(), "rb")) {
  if (!f_) throw io_error(path + ": cannot open for reading: " + std::strerror(errno));
}

input_file::~input_file() { std::fclose(f_); }

namespace {

// Runs f(points, stride) on the triple at offsets (a, b, c) of n records: in place when the
// triple is contiguous and aligned, else through a packed copy.
template <class T, class F>
void on_triple(unsigned char* base, std::size_t n, std::size_t bytes, std::size_t a, std::size_t b, std::size_t c,
               std::vector<T>& packed, F&& f) {
  constexpr std::size_t s = sizeof(T);
  const bool direct = b == a + s && c == a + 2 * s && bytes % s == 0 && a % s == 0 &&
                      reinterpret_cast<std::uintptr_t>(base) % alignof(T) == 0;
  if (direct) {
    f(reinterpret_cast<T*>(base + a), bytes / s);
    return;
  }
  packed.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char* r = base + i * bytes;
    std::memcpy(&packed[3 * i], r + a, s);
    std::memcpy(&packed[3 * i + 1], r + b, s);
    std::memcpy(&packed[3 * i + 2], r + c, s);
  }
  f(packed.data(), std::size_t(3));
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char* r = base + i * bytes;
    std::memcpy(r + a, &packed[3 * i], s);
    std::memcpy(r + b, &packed[3 * i + 1], s);
    std::memcpy(r + c, &packed[3 * i + 2], s);
  }
}

template <class T>
void transform_typed(unsigned char* base, std::size_t n, const record_layout& r, const T (&g)[12], const T (&R)[9]) {
  std::vector<T> packed;
  on_triple<T>(base, n, r.bytes, r.x, r.y, r.z, packed,
               [&](T* p, std::size_t stride) { se3_transform_points(g, p, p, n, stride); });
  if (r.normals)
    on_triple<T>(base, n, r.bytes, r.nx, r.ny, r.nz, packed,
                 [&](T* p, std::size_t stride) { so3_apply(R, p, p, n, stride); });
}

}  // namespace

void transform_records(unsigned char* base, std::size_t n, const record_layout& r, const cloud_pose& g) {
  if (n == 0) return;
  if (r.f32) transform_typed<float>(base, n, r, g.f, g.rf);
  else transform_typed<double>(base, n, r, g.d, g.rd);
}

void stream_records(std::FILE* in, const std::string& path, std::size_t count, const record_layout& r,
                    const cloud_pose& g, std::size_t chunk_points, atomic_file& out, cloud_stats& stats) {
  const std::size_t chunk = chunk_points == 0 ? 1 : chunk_points;
  // operator new's alignment (16) covers float and double records read into it.
  std::vector<unsigned char> buf(std::min(chunk, count) * r.bytes);
  for (std::size_t done = 0; done < count;) {
    const std::size_t n = std::min(chunk, count - done);
    const std::size_t want = n * r.bytes;
    const std::size_t got = std::fread(buf.data(), 1, want, in);
    if (got != want) {
      if (std::ferror(in)) throw io_error(path + ": read error: " + std::strerror(errno));
      throw io_error(path + ": truncated: the header declares " + std::to_string(count) + " points of " +
                     std::to_string(r.bytes) + " bytes, the data ends after " +
                     std::to_string(done + got / r.bytes) + " of them");
    }
    transform_records(buf.data(), n, r, g);
    out.write(reinterpret_cast<const char*>(buf.data()), want);
    done += n;
    stats.points += n;
    stats.bytes_read += want;
    stats.bytes_written += want;
    ++stats.chunks;
  }
}

}  // namespace rigidbatch::trajectory::detail
