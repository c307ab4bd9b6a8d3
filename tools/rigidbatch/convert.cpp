// convert, transform and relative: streams that go through chunk by chunk, file to file.
#include <memory>

#include "common.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/tq.hpp"

namespace rbtool {

namespace {

struct stream_args {
  std::string in, out, in_format = "auto", out_format = "auto", in_times, out_times;
  std::string in_rotation = "quat_wxyz", out_rotation = "quat_wxyz";
};

void add_stream_args(CLI::App* cmd, stream_args& a) {
  cmd->add_option("input", a.in, "the trajectory to read")->required();
  cmd->add_option("output", a.out, "the file to write (replaced only when complete)")->required();
  add_format_option(cmd, "in", a.in_format, "the input");
  add_format_option(cmd, "out", a.out_format, "the output (default: from the extension; .txt is TUM)");
  cmd->add_option("--in-times", a.in_times, "KITTI input: a file of one timestamp a line");
  cmd->add_option("--out-times", a.out_times, "KITTI output: also write the timestamps there");
  const auto rotations = CLI::IsMember({"quat_wxyz", "quat_xyzw", "rotvec", "matrix", "euler_xyz", "euler_zyx"});
  cmd->add_option("--in-rotation", a.in_rotation, "csv input: its rotation columns (quat_wxyz)")->check(rotations);
  cmd->add_option("--out-rotation", a.out_rotation,
                  "csv output: quat_wxyz, quat_xyzw, rotvec, matrix (row-major), euler_xyz or euler_zyx (radians)")
      ->check(rotations);
}

// Reads a.in chunk by chunk, passes each through f (which may change it), writes it to a.out.
template <class F>
void stream(const stream_args& a, tr::rotation repr, F&& f) {
  tr::read_options ro;
  ro.fmt = tr::parse_format(a.in_format);
  ro.repr = repr;
  ro.times_path = a.in_times;
  ro.csv = tr::parse_csv_rotation(a.in_rotation);
  ro.threads = threads_option();
  tr::reader<double> r(a.in, ro);
  tr::write_options wo;
  wo.fmt = tr::parse_format(a.out_format);
  wo.times_path = a.out_times;
  wo.csv = tr::parse_csv_rotation(a.out_rotation);
  tr::writer<double> w(a.out, wo);
  tr::pose_stream<double> chunk;
  {
    progress p(a.in);
    while (r.next(chunk)) {
      f(chunk);
      w.write(chunk);
      p.update(r.bytes_read(), r.file_bytes());
    }
  }
  w.commit();
  if (!r.warning().empty()) std::cerr << "rigidbatch: warning: " << r.warning() << "\n";
}

// n copies of one pose as a batch (the kernels take one pose per element).
rigidbatch::pose_batch<double> repeated(const std::array<double, 12>& g, std::size_t n) {
  rigidbatch::pose_batch<double> b(n);
  for (std::size_t k = 0; k < 12; ++k) std::fill(b.plane(k), b.plane(k) + n, g[k]);
  return b;
}

}  // namespace

command add_convert(CLI::App& app) {
  auto a = std::make_shared<stream_args>();
  CLI::App* cmd = app.add_subcommand("convert", "convert a trajectory between TUM, KITTI, EuRoC CSV, .npy and CSV of any rotation representation "
      "(--out-format csv --out-rotation rotvec, ...)");
  add_stream_args(cmd, *a);
  return {cmd, [a] {
            // Text formats with quaternions stay in t + q, KITTI in matrices: no conversion when
            // input and output agree.
            stream(*a, tr::rotation::quaternion, [](tr::pose_stream<double>&) {});
          }};
}

command add_transform(CLI::App& app) {
  struct args : stream_args {
    std::string left, right;
    bool invert = false;
  };
  auto a = std::make_shared<args>();
  CLI::App* cmd = app.add_subcommand(
      "transform", "multiply every pose by a fixed pose on the left (--left A: A g) or right (--right B: g B), "
                   "or invert every pose; applied in the order invert, left, right");
  add_stream_args(cmd, *a);
  cmd->add_option("--left", a->left, "pose A for A g: \"tx ty tz qx qy qz qw\" or 12 numbers (row-major 3x4)");
  cmd->add_option("--right", a->right, "pose B for g B (e.g. an extrinsic calibration), same forms");
  cmd->add_flag("--invert", a->invert, "replace every pose g by its inverse");
  return {cmd, [a] {
            if (a->left.empty() && a->right.empty() && !a->invert)
              throw usage_error("transform: give --left, --right or --invert");
            const auto L = a->left.empty() ? std::array<double, 12>{} : parse_pose(a->left, "--left");
            const auto R = a->right.empty() ? std::array<double, 12>{} : parse_pose(a->right, "--right");
            stream(*a, tr::rotation::matrix, [&](tr::pose_stream<double>& c) {
              auto g = c.poses();
              if (a->invert) rigidbatch::se3_inverse(g, g);
              if (!a->left.empty()) rigidbatch::se3_compose(repeated(L, c.size()), g, g);
              if (!a->right.empty()) rigidbatch::se3_compose(g, repeated(R, c.size()), g);
            });
          }};
}

command add_relative(CLI::App& app) {
  struct args : stream_args {
    std::size_t delta = 1;
  };
  auto a = std::make_shared<args>();
  CLI::App* cmd = app.add_subcommand("relative",
                                     "the deltas g_k^-1 g_{k+d} (stamped with t_{k+d}): odometry increments");
  add_stream_args(cmd, *a);
  cmd->add_option("--delta,-d", a->delta, "frames between the two poses of a delta (default 1)")
      ->check(CLI::PositiveNumber);
  return {cmd, [a] {
            // The last d poses of each chunk are kept to pair with the first of the next. TUM
            // and EuRoC files stay t + q (tq_relative on 7 planes), others 12-plane poses.
            const tr::rotation repr =
                holds_translation_quat(a->in, a->in_format) ? tr::rotation::quaternion : tr::rotation::matrix;
            tr::pose_stream<double> carry;
            carry.repr = repr;
            const std::size_t d = a->delta;
            stream(*a, repr, [&](tr::pose_stream<double>& c) {
              tr::pose_stream<double> window = carry;
              window.stamps_ns.clear();
              c.stamps_ns.clear();
              window.append(c);
              const std::size_t n = window.size() > d ? window.size() - d : 0;
              tr::pose_stream<double> out;
              out.repr = repr;
              out.stamps.assign(window.stamps.begin() + static_cast<std::ptrdiff_t>(window.size() - n),
                                window.stamps.end());
              for (std::size_t k = 0; k < window.plane_count(); ++k) out.planes[k].resize(n);
              if (n && repr == tr::rotation::quaternion) {
                const auto t = window.translation();
                const auto q = window.quaternion();
                const rigidbatch::tq_view<double> g({t.plane[0], t.plane[1], t.plane[2], q.plane[0], q.plane[1],
                                                     q.plane[2], q.plane[3]},
                                                    window.size());
                const auto ot = out.translation();
                const auto oq = out.quaternion();
                const rigidbatch::tq_view<double> o(
                    {ot.plane[0], ot.plane[1], ot.plane[2], oq.plane[0], oq.plane[1], oq.plane[2], oq.plane[3]}, n);
                rigidbatch::tq_relative(g.subview(0, n), g.subview(d, n), o);
                canonical_quaternions(out);
              } else if (n) {
                auto g = window.poses();
                rigidbatch::se3_relative(g.subview(0, n), g.subview(d, n), out.poses());
              }
              carry.clear();
              carry.append(window, window.size() - std::min(d, window.size()), std::min(d, window.size()));
              c = std::move(out);
            });
          }};
}

}  // namespace rbtool
