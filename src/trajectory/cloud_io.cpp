// transform_cloud: the format of a cloud, its output file, and the .npy form (whose header the
// trajectory reader shares).
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstring>

#include "cloud_detail.hpp"
#include "npy.hpp"
#include "rigidbatch/error.hpp"

namespace rigidbatch::trajectory {

cloud_format parse_cloud_format(const std::string& name) {
  if (name == "auto") return cloud_format::automatic;
  if (name == "xyz") return cloud_format::xyz;
  if (name == "npy") return cloud_format::npy;
  if (name == "ply") return cloud_format::ply;
  throw rigidbatch::error("unknown point-cloud format '" + name + "' (expected auto, xyz, npy or ply)");
}

const char* cloud_format_name(cloud_format f) {
  switch (f) {
    case cloud_format::xyz: return "xyz";
    case cloud_format::npy: return "npy";
    case cloud_format::ply: return "ply";
    default: return "auto";
  }
}

cloud_format cloud_format_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return cloud_format::automatic;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "xyz" || ext == "txt") return cloud_format::xyz;
  if (ext == "npy") return cloud_format::npy;
  if (ext == "ply") return cloud_format::ply;
  return cloud_format::automatic;
}

namespace detail {

void transform_npy(const std::string& in, atomic_file& out, const cloud_pose& g, const cloud_options& opt,
                   cloud_stats& stats) {
  input_file f(in);
  const npy_array a = read_npy_array(f.get(), in);
  if (a.dims.size() != 2 || (a.dims[1] != 3 && a.dims[1] != 4))
    throw io_error(in + ": .npy header: expected shape (N, 3) (x y z) or (N, 4) (x y z and one more), found " +
                   a.shape_text);
  stats.f32 = a.f32;
  // The header goes out as it came: same dtype, shape and padding.
  std::string header(a.data_offset, '\0');
  if (std::fseek(f.get(), 0, SEEK_SET) != 0 || std::fread(header.data(), 1, header.size(), f.get()) != header.size())
    throw io_error(in + ": read error: " + std::strerror(errno));
  out.write(header);
  stats.bytes_read += header.size();
  stats.bytes_written += header.size();
  record_layout r;
  r.f32 = a.f32;
  const std::size_t s = a.f32 ? 4 : 8;
  r.bytes = a.dims[1] * s;
  r.x = 0;
  r.y = s;
  r.z = 2 * s;
  stream_records(f.get(), in, a.dims[0], r, g, opt.chunk_points, out, stats);
  if (std::fgetc(f.get()) != EOF)
    throw io_error(in + ": .npy data: more bytes than the shape " + a.shape_text + " holds");
}

}  // namespace detail

cloud_stats transform_cloud(const std::string& in, const std::string& out, const double (&g)[12],
                            const cloud_options& opt) {
  cloud_stats stats;
  stats.fmt = opt.fmt == cloud_format::automatic ? cloud_format_of(in) : opt.fmt;
  if (stats.fmt == cloud_format::automatic)
    throw io_error(in + ": cannot tell the point-cloud format from the extension (.xyz, .txt, .npy, .ply); "
                        "name it (xyz, npy, ply)");
  for (double v : g)
    if (!std::isfinite(v)) throw rigidbatch::error("transform_cloud: the pose has a non-finite entry");
  const detail::cloud_pose pose(g);
  detail::atomic_file file(out);
  switch (stats.fmt) {
    case cloud_format::xyz: detail::transform_xyz(in, file, pose, opt, stats); break;
    case cloud_format::npy: detail::transform_npy(in, file, pose, opt, stats); break;
    default: detail::transform_ply(in, file, pose, opt, stats); break;
  }
  file.finish();
  file.rename_onto_target();
  return stats;
}

}  // namespace rigidbatch::trajectory
