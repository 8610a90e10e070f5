// get-up: the robot knocked over onto each side in turn (front, back, left, right), by a push or
// the deliberate fall, standing or walking; success rate and time to stand per side; table
// get_up.csv.
#include "scenarios/scenarios.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "strider/scenario/get_up.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

constexpr std::array<motion::FallDirection, 4> kSides{motion::FallDirection::Front, motion::FallDirection::Back,
                                                      motion::FallDirection::Left, motion::FallDirection::Right};
constexpr int kKnockAttempts = 4;  // knocked over again until it lies on the trial's side

struct GetUpEpisode {
  std::size_t side = 0;
  bool push = false, walking = false;
  int knocks = 0;  // knock-overs until it lay on the side
  GetUpOutcome outcome;
};

}  // namespace

ScenarioResult run_get_up(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  if (!o.motions) throw std::invalid_argument("get-up: no get-up motions given (RunOptions::motions)");
  // A world that cannot push (a SimSpark server) gets the deliberate falls only.
  bool can_push = true;
  try {
    make_world(episode_seed(o, 0))->push_torso(Eigen::Vector3d::Zero());
  } catch (const std::runtime_error&) {
    can_push = false;
  }
  const walk::WalkEngine prototype(make_world(episode_seed(o, 0))->model(), o.walk);
  const int n = episodes * static_cast<int>(kSides.size());  // episodes per side
  auto eps = run_episodes<GetUpEpisode>(n, o, "get-up", [&](int e) {
    GetUpEpisode r;
    r.side = static_cast<std::size_t>(e) % kSides.size();
    const int k = e / static_cast<int>(kSides.size());
    r.push = can_push && k % 2 == 0;
    r.walking = (k / 2) % 2 == 1;
    const KnockedOver ko = run_get_up_on_side(
        make_world, episode_seed(o, e), kKnockAttempts,
        [&](int attempt) {
          GetUpTrial t;
          t.direction = kSides[r.side];
          t.push = r.push;
          t.impulse_n_s = 4.0 + 0.5 * static_cast<double>((k + attempt) % 5);
          t.walking = r.walking;
          t.before_s = 0.5 + 0.1 * static_cast<double>(k % 10);
          t.yaw_rad = -3.0 + 0.6 * static_cast<double>(k % 10);
          t.want = motion::lying_after(t.direction);
          return t;
        },
        prototype, *o.motions, o.motion, o.walk.machine.servo);
    r.outcome = ko.outcome;
    r.knocks = ko.knocks;
    return r;
  });

  ScenarioResult res;
  res.name = "get-up";
  Table t{"get_up",
          {"side", "push", "walking", "knocks", "fell", "lying", "stood", "stayed_up", "time_to_stand_s", "get_ups",
           "progress", "frozen_cycles"},
          {}};
  res.summary.push_back(line("%-6s %6s %6s %8s %10s %10s %10s", "side", "trials", "stood", "stayed", "mean s", "max s",
                             "attempts"));
  int all_trials = 0, all_stayed = 0;
  for (std::size_t s = 0; s < kSides.size(); ++s) {
    int trials = 0, stood = 0, stayed = 0;
    std::uint64_t get_ups = 0;
    std::vector<double> times;
    for (const GetUpEpisode& r : eps) {
      if (r.side != s) continue;
      const GetUpOutcome& u = r.outcome;
      if (!(u.fell && u.lying == motion::lying_after(kSides[s]))) continue;  // never lay on this side: not a trial of it
      ++trials;
      stood += u.stood ? 1 : 0;
      stayed += u.stayed_up ? 1 : 0;
      get_ups += u.get_ups;
      if (u.stayed_up) times.push_back(u.time_to_stand_s);
    }
    const MeanSd ms = mean_sd(times);
    const double max_s = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
    const std::string name(motion::lying_name(motion::lying_after(kSides[s])));
    res.summary.push_back(line("%-6s %6d %6d %8d %10.2f %10.2f %10.2f", name.c_str(), trials, stood, stayed, ms.mean, max_s,
                               trials ? static_cast<double>(get_ups) / trials : 0.0));
    res.metrics.push_back({name + "_trials", static_cast<double>(trials), ""});
    res.metrics.push_back({name + "_stood_up", static_cast<double>(stayed), ""});
    res.metrics.push_back({name + "_success_rate", trials ? static_cast<double>(stayed) / trials : 0.0, ""});
    res.metrics.push_back({name + "_time_mean", ms.mean, "s"});
    res.metrics.push_back({name + "_time_max", max_s, "s"});
    all_trials += trials;
    all_stayed += stayed;
  }
  for (const GetUpEpisode& r : eps) {
    const GetUpOutcome& u = r.outcome;
    t.rows.push_back({static_cast<double>(r.side), r.push ? 1.0 : 0.0, r.walking ? 1.0 : 0.0, static_cast<double>(r.knocks),
                      u.fell ? 1.0 : 0.0, static_cast<double>(u.lying), u.stood ? 1.0 : 0.0, u.stayed_up ? 1.0 : 0.0,
                      u.time_to_stand_s, static_cast<double>(u.get_ups), u.progress, static_cast<double>(u.frozen_cycles)});
  }
  res.summary.push_back(line("%d trials: up and standing %d s later in %d (%.1f %%); side and lying codes: 0 front, 1 "
                             "back, 2 left, 3 right (lying +1)",
                             all_trials, 2, all_stayed, all_trials ? 100.0 * all_stayed / all_trials : 0.0));
  res.metrics.push_back({"trials", static_cast<double>(all_trials), ""});
  res.metrics.push_back({"stood_up", static_cast<double>(all_stayed), ""});
  res.tables.push_back(std::move(t));
  return res;
}

}  // namespace strider::scenario::detail
