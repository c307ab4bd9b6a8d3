// resample: poses at new timestamps on the geodesic between the two poses around each
// (a exp(f log(a^-1 b)), f the stamp's fraction of their interval). Files that hold t + q (TUM,
// EuRoC) stay 7 planes and go through tq_interpolate; the others are read as 12-plane poses for
// se3_interpolate. Both compute the same screw geodesic, so the output is the same to rounding.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "common.hpp"
#include "rigidbatch/se3.hpp"
#include "rigidbatch/tq.hpp"

namespace rbtool {

namespace {

// One number a line ('#' comments and blank lines skipped), increasing.
std::vector<double> read_times(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw tr::io_error(path + ": cannot open for reading");
  std::vector<double> t;
  std::string line;
  for (std::size_t no = 1; std::getline(in, line); ++no) {
    line = line.substr(0, line.find('#'));
    const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b == std::string::npos) continue;
    double v = 0;
    auto [p, ec] = std::from_chars(line.data() + b, line.data() + e + 1, v);
    if (ec != std::errc() || p != line.data() + e + 1 || !std::isfinite(v))
      throw tr::io_error(path + ":" + std::to_string(no) + ": expected one finite number of seconds, found '" +
                         line.substr(b, e + 1 - b) + "'");
    if (!t.empty() && !(v > t.back()))
      throw tr::io_error(path + ":" + std::to_string(no) + ": timestamps must increase");
    t.push_back(v);
  }
  return t;
}

}  // namespace

command add_resample(CLI::App& app) {
  struct args {
    std::string in, out, in_format = "auto", out_format = "auto", times;
    double rate = 0;
  };
  auto a = std::make_shared<args>();
  CLI::App* cmd = app.add_subcommand(
      "resample", "poses at new timestamps by geodesic interpolation (tq_interpolate for TUM and EuRoC, se3_interpolate for the others); stamps outside the "
                  "input's time span are dropped");
  cmd->add_option("input", a->in, "the trajectory (stamps must increase)")->required();
  cmd->add_option("output", a->out, "the resampled trajectory")->required();
  add_format_option(cmd, "in", a->in_format, "the input");
  add_format_option(cmd, "out", a->out_format, "the output");
  auto* times = cmd->add_option("--times", a->times, "a file of the new stamps, one a line");
  auto* rate = cmd->add_option("--rate", a->rate, "or: stamps at this rate (Hz) from the first input stamp")
                   ->check(CLI::PositiveNumber);
  times->excludes(rate);
  return {cmd, [a] {
            if (a->times.empty() && a->rate == 0) throw usage_error("resample: give --times or --rate");
            tr::read_options opt;
            opt.fmt = tr::parse_format(a->in_format);
            const bool tq = holds_translation_quat(a->in, a->in_format);
            opt.repr = tq ? tr::rotation::quaternion : tr::rotation::matrix;
            opt.require_increasing = true;
            opt.threads = threads_option();
            const auto src = tr::read_trajectory<double>(a->in, opt);
            if (src.size() < 2) throw tr::io_error(a->in + ": needs at least 2 poses to interpolate");
            std::vector<double> want;
            if (!a->times.empty()) {
              want = read_times(a->times);
            } else {
              const double t0 = src.stamps.front(), span = src.stamps.back() - t0;
              for (std::size_t i = 0; double(i) / a->rate <= span; ++i) want.push_back(t0 + double(i) / a->rate);
            }
            // The interval [t_k, t_k+1] around each wanted stamp (both sorted: one pass).
            std::vector<std::size_t> k0;
            std::vector<double> frac, stamps;
            std::size_t k = 0;
            for (double s : want) {
              if (s < src.stamps.front() || s > src.stamps.back()) continue;
              while (k + 2 < src.size() && src.stamps[k + 1] <= s) ++k;
              k0.push_back(k);
              frac.push_back((s - src.stamps[k]) / (src.stamps[k + 1] - src.stamps[k]));
              stamps.push_back(s);
            }
            const std::size_t n = k0.size(), planes = src.plane_count();
            std::array<std::vector<double>, 12> A, B;
            for (std::size_t j = 0; j < planes; ++j) {
              A[j].resize(n);
              B[j].resize(n);
              for (std::size_t i = 0; i < n; ++i) {
                A[j][i] = src.planes[j][k0[i]];
                B[j][i] = src.planes[j][k0[i] + 1];
              }
            }
            tr::pose_stream<double> out;
            out.repr = src.repr;
            out.stamps = stamps;
            for (std::size_t j = 0; j < planes; ++j) out.planes[j].resize(n);
            auto in_view = [n](std::array<std::vector<double>, 12>& x, auto view) {
              for (std::size_t j = 0; j < view.plane.size(); ++j) view.plane[j] = x[j].data();
              view.size = n;
              return view;
            };
            if (tq) {
              const rigidbatch::tq_view<double> va = in_view(A, rigidbatch::tq_view<double>{}),
                                                vb = in_view(B, rigidbatch::tq_view<double>{}),
                                                vc = in_view(out.planes, rigidbatch::tq_view<double>{});
              rigidbatch::tq_interpolate(va, vb, frac.data(), vc);
              canonical_quaternions(out);
            } else {
              const rigidbatch::pose_view<double> va = in_view(A, rigidbatch::pose_view<double>{}),
                                                  vb = in_view(B, rigidbatch::pose_view<double>{});
              rigidbatch::se3_interpolate(va, vb, frac.data(), out.poses());
            }
            tr::write_options wo;
            wo.fmt = tr::parse_format(a->out_format);
            tr::write_trajectory(a->out, out, wo);
            if (n < want.size())
              std::cerr << "rigidbatch: " << want.size() - n << " of " << want.size()
                        << " stamps were outside the input's time span and were dropped\n";
          }};
}

}  // namespace rbtool
