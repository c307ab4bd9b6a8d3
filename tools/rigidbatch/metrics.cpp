// ape and rpe: evo's metrics on two trajectories, with the time of each stage on request.
#include <cstdio>
#include <memory>

#include "common.hpp"

namespace rbtool {

namespace {

struct pair_args {
  std::string ref, est, ref_format = "auto", est_format = "auto", ref_times, est_times;
  double max_diff = 0.01;
  bool json = false, timing = false;
};

void add_pair_args(CLI::App* cmd, pair_args& a) {
  cmd->add_option("reference", a.ref, "the reference (ground truth) trajectory")->required();
  cmd->add_option("estimate", a.est, "the estimated trajectory")->required();
  add_format_option(cmd, "ref", a.ref_format, "the reference");
  add_format_option(cmd, "est", a.est_format, "the estimate");
  cmd->add_option("--ref-times", a.ref_times, "KITTI reference: a file of timestamps");
  cmd->add_option("--est-times", a.est_times, "KITTI estimate: a file of timestamps");
  cmd->add_option("--max-diff", a.max_diff, "largest stamp difference of an associated pair, seconds (0.01)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", a.json, "print one JSON object: pairs, rmse, mean, median, std, min, max");
  cmd->add_flag("--timing", a.timing, "print the seconds of each stage to stderr");
}

struct stage_log {
  explicit stage_log(bool enabled) : on(enabled) {}
  bool on;
  stopwatch clock;
  void mark(const char* stage) {
    if (on) std::fprintf(stderr, "rigidbatch: %-9s %.3f s\n", stage, clock.seconds());
    clock.restart();
  }
};

tr::format format_of(const std::string& path, const std::string& fmt) {
  return fmt == "auto" ? tr::detect_format(path) : tr::parse_format(fmt);
}

// Reads both (as repr) and associates them: by stamp, or by index when either has no stamps
// (KITTI without a times file).
std::pair<tr::pose_stream<double>, tr::pose_stream<double>> associated(const pair_args& a, stage_log& log,
                                                                       tr::rotation repr = tr::rotation::matrix) {
  auto ref = read_poses(a.ref, a.ref_format, a.ref_times, repr);
  auto est = read_poses(a.est, a.est_format, a.est_times, repr);
  log.mark("parse");
  auto unstamped = [](const std::string& path, const std::string& fmt, const std::string& times) {
    return format_of(path, fmt) == tr::format::kitti && times.empty();
  };
  const bool by_index = unstamped(a.ref, a.ref_format, a.ref_times) || unstamped(a.est, a.est_format, a.est_times);
  const tr::association p = by_index ? tr::associate_by_index(ref.size(), est.size())
                                     : tr::associate(ref.stamps, est.stamps, a.max_diff);
  auto out = std::make_pair(tr::select(ref, p.ref), tr::select(est, p.est));
  log.mark("associate");
  return out;
}

}  // namespace

command add_ape(CLI::App& app) {
  struct args : pair_args {
    std::string align = "none";
  };
  auto a = std::make_shared<args>();
  CLI::App* cmd = app.add_subcommand("ape", "absolute pose error of the translation part (evo_ape's semantics)");
  add_pair_args(cmd, *a);
  cmd->add_option("--align", a->align, "align the estimate to the reference first: none, se3, sim3 (none)")
      ->check(CLI::IsMember({"none", "se3", "sim3"}));
  return {cmd, [a] {
            stage_log log(a->timing);
            auto [ref, est] = associated(*a, log);
            const tr::alignment kind = a->align == "se3" ? tr::alignment::se3
                                       : a->align == "sim3" ? tr::alignment::sim3 : tr::alignment::none;
            const tr::similarity S = tr::align(ref, est, kind);
            const auto aligned = tr::apply(S, est);
            log.mark("align");
            const tr::statistics s = tr::compute_statistics(tr::ape_translation(ref, aligned));
            log.mark("metric");
            std::string title = "APE, translation part (m), alignment " + a->align;
            if (kind == tr::alignment::sim3) title += " (scale " + shortest(S.scale) + ")";
            print_statistics(title, s, a->json);
          }};
}

command add_rpe(CLI::App& app) {
  struct args : pair_args {
    std::size_t delta = 1;
    std::string relation = "trans";
  };
  auto a = std::make_shared<args>();
  CLI::App* cmd = app.add_subcommand("rpe", "relative pose error over frame pairs (k d, (k+1) d) (evo_rpe's semantics)");
  add_pair_args(cmd, *a);
  cmd->add_option("--delta,-d", a->delta, "frames between the poses of a pair (1)")->check(CLI::PositiveNumber);
  cmd->add_option("--relation,-r", a->relation, "trans (m), angle_deg or angle_rad (trans)")
      ->check(CLI::IsMember({"trans", "angle_deg", "angle_rad"}));
  return {cmd, [a] {
            stage_log log(a->timing);
            // Files that hold t + q (TUM, EuRoC) stay quaternions: rpe then runs on 7 planes
            // (tq_relative), which is faster than converting to 12-plane poses.
            const bool tq = holds_translation_quat(a->ref, a->ref_format) && holds_translation_quat(a->est, a->est_format);
            auto [ref, est] = associated(*a, log, tq ? tr::rotation::quaternion : tr::rotation::matrix);
            const tr::relation rel = a->relation == "trans" ? tr::relation::trans
                                     : a->relation == "angle_deg" ? tr::relation::angle_deg : tr::relation::angle_rad;
            const tr::statistics s = tr::compute_statistics(tr::rpe(ref, est, a->delta, rel));
            log.mark("metric");
            print_statistics("RPE, " + a->relation + ", delta " + std::to_string(a->delta) + " frames", s, a->json);
          }};
}

}  // namespace rbtool
