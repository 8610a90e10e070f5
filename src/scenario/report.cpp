// Reporting and I/O of the scenarios: the policy comparison and its tables, and every file the
// scenarios write (run.csv, metrics.json, the tables, comparison.csv and comparison.txt).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>

#include "strider/scenario/scenario.hpp"
#include "strider/scenario/stability_course.hpp"
#include "strider/walk/state_machine.hpp"

#include "scenarios/runner.hpp"
#include "scenarios/scenarios.hpp"

namespace strider::scenario {

namespace {

using detail::line;

// Opens `file` for writing, runs write(f) and closes it; throws std::runtime_error "cannot write
// FILE" if it cannot be opened, "error writing FILE" if a write failed.
void write_file(const std::filesystem::path& file, const std::function<void(std::FILE*)>& write) {
  const auto closer = [](std::FILE* f) { std::fclose(f); };
  const std::unique_ptr<std::FILE, decltype(closer)> f(std::fopen(file.c_str(), "w"), closer);
  if (!f) throw std::runtime_error("cannot write " + file.string());
  write(f.get());
  if (std::ferror(f.get()) != 0) throw std::runtime_error("error writing " + file.string());
}

std::optional<double> find_metric(const ScenarioResult& r, std::string_view key) {
  for (const auto& m : r.metrics)
    if (m.key == key) return m.value;
  return std::nullopt;
}

// "+12.3 %" for policy against baseline; beyond 100 times the baseline (an arm that does not
// move without the policy) "> x100".
std::string change(double baseline, double with_policy) {
  if (baseline == with_policy) return "+0.0 %";
  if (std::abs(with_policy) > 100.0 * std::abs(baseline)) return "> x100";
  return line("%+.1f %%", 100.0 * (with_policy / baseline - 1.0));
}

std::string arm_name(const PolicyComparison& c, bool baseline) {
  return baseline ? "baseline (no policy)" : "policy " + c.policy_source;
}

// The paper's Table 5.
std::vector<std::string> stability_table(const PolicyComparison& c, const detail::StabilityFigures& b,
                                         const detail::StabilityFigures& p) {
  std::vector<std::string> out;
  out.push_back(line("stability: %d episodes per arm over the same seeds, time cap %.1f s (the paper has none); an "
                     "episode ends with the torso below %.1f m, at a self-collision freeze%s",
                     b.episodes, b.time_cap_s, kStabilityEndHeight_m,
                     c.ends_at_emergency ? " or where the walk enters its emergency state" : ""));
  out.push_back("arm                        episodes   ep. length mean +- SD (s)   speed mean +- SD (m/s)   frozen"
                "   reached cap   stepping / emergency (s, mean)");
  for (const detail::StabilityFigures* r : {&b, &p})
    out.push_back(line("%-26.26s %8d   %10.2f +- %-10.2f    %7.3f +- %-7.3f   %6d   %6d        %7.2f / %.2f",
                       arm_name(c, r == &b).c_str(), r->episodes, r->length_s.mean, r->length_s.sd,
                       r->speed_m_s.mean, r->speed_m_s.sd, r->ended_frozen, r->reached_cap, r->stepping_s.mean,
                       r->emergency_s.mean));
  out.push_back(line("policy vs baseline: episode length %s, speed %s",
                     change(b.length_s.mean, p.length_s.mean).c_str(),
                     change(b.speed_m_s.mean, p.speed_m_s.mean).c_str()));
  out.push_back(line("ends per minute of episode time, first %.0f s / from %.0f s on: baseline %.2f / %.2f, policy "
                     "%.2f / %.2f (per window: end_rate.csv)",
                     b.early_until_s, b.late_from_s, 60.0 * b.early.rate_per_s, 60.0 * b.late.rate_per_s,
                     60.0 * p.early.rate_per_s, 60.0 * p.late.rate_per_s));
  return out;
}

// The paper's Figures 10 and 11.
std::vector<std::string> straight_table(const PolicyComparison& c, const detail::StraightFigures& b,
                                        const detail::StraightFigures& p) {
  std::vector<std::string> out;
  out.push_back(line("straight: %.1f m, %d episodes per arm over the same seeds; speed and displacement over the "
                     "successful episodes (the paper's Figures 10 and 11)",
                     b.length_m, b.episodes));
  out.push_back("arm                        success   speed mean +- SD (m/s)   arms (rad/m)   all joints (rad/m)");
  for (const detail::StraightFigures* r : {&b, &p}) {
    const std::string arm = arm_name(c, r == &b);
    if (r->successful)
      out.push_back(line("%-26.26s %3d/%-3d    %7.3f +- %-7.3f      %9.3f      %9.3f", arm.c_str(), r->successes,
                         r->episodes, r->successful->speed_m_s.mean, r->successful->speed_m_s.sd,
                         r->successful->arm_per_m.mean, r->successful->all_per_m.mean));
    else
      out.push_back(line("%-26.26s %3d/%-3d    (no successful episode)", arm.c_str(), r->successes, r->episodes));
  }
  if (!b.successful || !p.successful) return out;
  const detail::StraightSuccess &bs = *b.successful, &ps = *p.successful;
  if (b.successes > 1 && p.successes > 1 && bs.speed_range_m_s == 0.0 && ps.speed_range_m_s == 0.0)
    out.push_back("(the successful episodes of each arm are identical: every one starts at the same pose and this "
                  "world has no randomness that reaches the walk)");
  out.push_back(line("policy vs baseline: speed %s, arm displacement per metre %s, all joints %s",
                     change(bs.speed_m_s.mean, ps.speed_m_s.mean).c_str(),
                     change(bs.arm_per_m.mean, ps.arm_per_m.mean).c_str(),
                     change(bs.all_per_m.mean, ps.all_per_m.mean).c_str()));
  out.push_back("angular displacement per section (rad, mean over the successful episodes)");
  out.push_back("section (m)     arms: baseline    policy    change     all joints: baseline    policy    change");
  for (std::size_t k = 0; k < std::min(bs.sections.size(), ps.sections.size()); ++k) {
    const detail::StraightSection &bk = bs.sections[k], &pk = ps.sections[k];
    const double ba = bk.arm_rad.mean, pa = pk.arm_rad.mean, bj = bk.all_rad.mean, pj = pk.all_rad.mean;
    out.push_back(line("%5.1f-%-5.1f      %10.3f %9.3f %9s     %16.3f %9.3f %9s", bk.start_m, bk.end_m, ba, pa,
                       change(ba, pa).c_str(), bj, pj, change(bj, pj).c_str()));
  }
  return out;
}

// Both arms of the comparison over the same seeds, and the table of their figures.
template <typename Figures, typename Table>
void run_arms(PolicyComparison& c, detail::ScenarioRun<Figures> (*run)(const WorldFactory&, const RunOptions&, int),
              Table table, const WorldFactory& make_world, const RunOptions& options, int episodes) {
  RunOptions baseline = options;
  baseline.policy.reset();
  detail::ScenarioRun<Figures> b = run(make_world, baseline, episodes);
  detail::ScenarioRun<Figures> p = run(make_world, options, episodes);
  c.summary = table(c, b.figures, p.figures);
  c.baseline = std::move(b.result);
  c.with_policy = std::move(p.result);
}

}  // namespace

double ScenarioResult::value(std::string_view key) const {
  if (const auto v = find_metric(*this, key)) return *v;
  throw std::out_of_range("no metric " + std::string(key) + " in " + name);
}

PolicyComparison compare_policy(std::string_view name, const WorldFactory& make_world, const RunOptions& options,
                                std::string policy_source) {
  if (name != "stability" && name != "straight")
    throw std::invalid_argument("a policy comparison runs stability or straight, not " + std::string(name));
  if (!options.policy) throw std::invalid_argument("a policy comparison needs a policy (RunOptions::policy)");
  PolicyComparison c;
  c.scenario = std::string(name);
  c.ends_at_emergency = options.stability_end_at_emergency;
  c.policy_source = std::move(policy_source);
  const int episodes = detail::checked_episodes(name, options);
  if (name == "stability") run_arms(c, detail::run_stability, stability_table, make_world, options, episodes);
  else run_arms(c, detail::run_straight, straight_table, make_world, options, episodes);
  return c;
}

void write_csv(const RunLog& log, const std::filesystem::path& file) {
  write_file(file, [&](std::FILE* out) {
    std::fprintf(out, "%s\n", csv_header().c_str());
    for (const CycleRow& r : log.rows()) {
      const std::string_view state = walk::state_name(static_cast<walk::WalkState>(r.walk_state));
      const std::string_view cause = walk::cause_name(static_cast<walk::EmergencyCause>(r.emergency_cause));
      std::fprintf(out, "%.2f,%d,%.5f,%.5f,%.5f,%d,%.*s,%d,%.*s", r.time_s, r.episode, r.cmd_x_m, r.cmd_y_m,
                   r.cmd_alpha_rad, r.walk ? 1 : 0, static_cast<int>(state.size()), state.data(),
                   r.support_left, static_cast<int>(cause.size()), cause.data());
      for (double v : {r.com_ref_x_m, r.com_ref_y_m, r.com_ref_z_m, r.com_est_x_m, r.com_est_y_m,
                       r.com_est_z_m, r.zmp_ref_x_m, r.zmp_ref_y_m, r.zmp_cmd_x_m, r.zmp_cmd_y_m,
                       r.left_x_m, r.left_y_m, r.left_yaw_rad, r.right_x_m, r.right_y_m, r.right_yaw_rad})
        std::fprintf(out, ",%.5f", v);
      for (double v : r.joint_target_rad) std::fprintf(out, ",%.5f", v);
      for (double v : r.joint_angle_rad) std::fprintf(out, ",%.5f", v);
      for (double v : {r.torso_x_m, r.torso_y_m, r.torso_z_m, r.torso_yaw_rad, r.torso_tilt_rad,
                       r.com_x_m, r.com_y_m, r.com_z_m})
        std::fprintf(out, ",%.5f", v);
      std::fprintf(out, ",%d,%zu,%.5f,%.5f,%d", r.fallen ? 1 : 0, r.frozen_joints, r.tilt_error_x_rad,
                   r.tilt_error_y_rad, r.attitude_corrected ? 1 : 0);
      for (double v : {r.left_foot_x_m, r.left_foot_y_m, r.right_foot_x_m, r.right_foot_y_m}) std::fprintf(out, ",%.5f", v);
      std::fprintf(out, "\n");
    }
  });
}

void write_table_csv(const Table& table, const std::filesystem::path& file) {
  write_file(file, [&](std::FILE* f) {
    for (std::size_t i = 0; i < table.columns.size(); ++i)
      std::fprintf(f, "%s%s", i ? "," : "", table.columns[i].c_str());
    std::fprintf(f, "\n");
    for (const auto& row : table.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) std::fprintf(f, "%s%.9g", i ? "," : "", row[i]);
      std::fprintf(f, "\n");
    }
  });
}

void write_metrics_json(const ScenarioResult& result, const std::filesystem::path& file) {
  write_file(file, [&](std::FILE* f) {
    std::fprintf(f, "{\n  \"scenario\": \"%s\",\n  \"metrics\": {", result.name.c_str());
    for (std::size_t i = 0; i < result.metrics.size(); ++i) {
      const Metric& m = result.metrics[i];
      std::fprintf(f, "%s\n    \"%s\": {\"value\": %.9g, \"unit\": \"%s\"}", i ? "," : "", m.key.c_str(),
                   std::isfinite(m.value) ? m.value : 0.0, m.unit.c_str());
    }
    std::fprintf(f, "\n  },\n  \"segments\": [");
    for (std::size_t i = 0; i < result.segments.size(); ++i) {
      const SegmentResult& g = result.segments[i];
      std::fprintf(f,
                   "%s\n    {\"t0_s\": %.3f, \"t1_s\": %.3f, \"x_m\": %.4f, \"y_m\": %.4f, \"alpha_rad\": %.5f, "
                   "\"cmd_forward_m_s\": %.5f, \"cmd_lateral_m_s\": %.5f, \"cmd_yaw_rate_rad_s\": %.5f, "
                   "\"forward_m_s\": %.5f, \"lateral_m_s\": %.5f, \"yaw_rate_rad_s\": %.5f, \"covered_s\": %.3f}",
                   i ? "," : "", g.t0_s, g.t1_s, g.x_m, g.y_m, g.alpha_rad, g.cmd_forward_m_s, g.cmd_lateral_m_s,
                   g.cmd_yaw_rate_rad_s, g.forward_m_s, g.lateral_m_s, g.yaw_rate_rad_s, g.covered_s);
    }
    std::fprintf(f, "\n  ],\n  \"tables\": [");
    for (std::size_t i = 0; i < result.tables.size(); ++i)
      std::fprintf(f, "%s\"%s.csv\"", i ? ", " : "", result.tables[i].name.c_str());
    std::fprintf(f, "]\n}\n");
  });
}

void write_result(const ScenarioResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_csv(result.log, dir / "run.csv");
  write_metrics_json(result, dir / "metrics.json");
  for (const auto& t : result.tables) write_table_csv(t, dir / (t.name + ".csv"));
}

void write_comparison(const PolicyComparison& comparison, const std::filesystem::path& dir) {
  write_result(comparison.baseline, dir / "baseline");
  write_result(comparison.with_policy, dir / "policy");
  // Every metric of either arm, the baseline's order first; an arm without it leaves its field empty.
  std::vector<const Metric*> keys;
  for (const ScenarioResult* r : {&comparison.baseline, &comparison.with_policy})
    for (const Metric& m : r->metrics)
      if (std::none_of(keys.begin(), keys.end(), [&](const Metric* k) { return k->key == m.key; })) keys.push_back(&m);
  write_file(dir / "comparison.csv", [&](std::FILE* f) {
    std::fprintf(f, "metric,unit,baseline,policy\n");
    for (const Metric* k : keys) {
      std::fprintf(f, "%s,%s", k->key.c_str(), k->unit.c_str());
      for (const ScenarioResult* r : {&comparison.baseline, &comparison.with_policy}) {
        const auto v = find_metric(*r, k->key);
        if (v) std::fprintf(f, ",%.17g", *v);
        else std::fprintf(f, ",");
      }
      std::fprintf(f, "\n");
    }
  });
  write_file(dir / "comparison.txt", [&](std::FILE* f) {
    std::fprintf(f, "policy: %s\n", comparison.policy_source.c_str());
    for (const auto& l : comparison.summary) std::fprintf(f, "%s\n", l.c_str());
  });
}

}  // namespace strider::scenario
