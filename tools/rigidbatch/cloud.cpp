// transform-cloud: one pose applied to every point of a .xyz, .npy or PLY cloud, streamed
// (rigidbatch/trajectory/cloud_io.hpp).
#include <cstdio>
#include <memory>

#include "common.hpp"
#include "rigidbatch/dispatch.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/trajectory/cloud_io.hpp"

namespace rbtool {

command add_transform_cloud(CLI::App& app) {
  struct args {
    std::string in, out, pose, format = "auto";
    bool invert = false, timing = false;
    std::size_t chunk = std::size_t(1) << 16;
  };
  auto a = std::make_shared<args>();
  CLI::App* cmd = app.add_subcommand(
      "transform-cloud", "apply one pose to every point of a cloud: .xyz text (x y z, further columns kept), "
                         ".npy (N, 3) or (N, 4) float32/float64, binary little-endian PLY (float or double x y z; "
                         "other properties kept, normals rotated); streamed, written in the input's format");
  cmd->add_option("input", a->in, "the cloud to read")->required();
  cmd->add_option("output", a->out, "the file to write (replaced only when complete)")->required();
  cmd->add_option("--pose", a->pose, "the pose g (q = R p + t): \"tx ty tz qx qy qz qw\" or 12 numbers (row-major 3x4)")
      ->required();
  cmd->add_flag("--invert", a->invert, "apply g^-1 instead (e.g. world to sensor)");
  cmd->add_option("--format", a->format, "format of input and output (default: the input's extension: .xyz or .txt, "
                                         ".npy, .ply)")
      ->check(CLI::IsMember({"auto", "xyz", "npy", "ply"}));
  cmd->add_option("--chunk-points", a->chunk, "points read, transformed and written at a time (65536)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--timing", a->timing, "print points, bytes, seconds and throughput to stderr");
  return {cmd, [a] {
            const auto p = parse_pose(a->pose, "--pose");
            rigidbatch::pose_batch<double> g(1);
            for (std::size_t k = 0; k < 12; ++k) g.plane(k)[0] = p[k];
            if (a->invert) rigidbatch::se3_inverse(g, g);
            double pose[12];
            for (std::size_t k = 0; k < 12; ++k) pose[k] = g.plane(k)[0];
            tr::cloud_options opt;
            opt.fmt = tr::parse_cloud_format(a->format);
            opt.chunk_points = a->chunk;
            if (opt.fmt == tr::cloud_format::automatic) {
              opt.fmt = tr::cloud_format_of(a->in);
              if (opt.fmt == tr::cloud_format::automatic)
                throw usage_error("transform-cloud: cannot tell the format of " + a->in +
                                  " from its extension (.xyz, .txt, .npy, .ply): give --format");
              const auto out_fmt = tr::cloud_format_of(a->out);
              if (out_fmt != tr::cloud_format::automatic && out_fmt != opt.fmt)
                throw usage_error(std::string("transform-cloud writes the format it reads: ") + a->in + " is " +
                                  tr::cloud_format_name(opt.fmt) + ", " + a->out + " is named as " +
                                  tr::cloud_format_name(out_fmt) + " (give --format to write " +
                                  tr::cloud_format_name(opt.fmt) + " under that name)");
            }
            // One chunk is tens of microseconds of kernel work between a read and a write: a
            // parallel region per chunk costs more than it gives (on a loaded 2-core machine 10x
            // slower with OpenMP's spinning threads), so the kernels run on one thread unless
            // --threads asks otherwise.
            if (threads_option() == 0) rigidbatch::set_num_threads(1);
            stopwatch clock;
            const tr::cloud_stats s = tr::transform_cloud(a->in, a->out, pose, opt);
            if (a->timing) {
              const double t = clock.seconds();
              std::fprintf(stderr,
                           "rigidbatch: transform-cloud: %zu points (%s, %s) in %zu chunks, %.1f MB read, %.1f MB "
                           "written, %.3f s: %.1f MB/s read, %.2f M points/s\n",
                           s.points, tr::cloud_format_name(s.fmt), s.f32 ? "float" : "double", s.chunks,
                           double(s.bytes_read) / 1e6, double(s.bytes_written) / 1e6, t,
                           t > 0 ? double(s.bytes_read) / 1e6 / t : 0.0, t > 0 ? double(s.points) / 1e6 / t : 0.0);
            }
          }};
}

}  // namespace rbtool
