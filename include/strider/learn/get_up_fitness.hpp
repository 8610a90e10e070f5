#pragma once
// The get-up fitnesses of strider-optimize, on the in-process embedded simulator
// (scenario/get_up.hpp: knocked over, found down, up again, handed back to the walk):
//
//   get-up-front   falls onto the front (pushes from behind, the deliberate front fall);
//   get-up-back    falls onto the back;
//   get-up-side    falls onto either side (the side get-up: a roll onto the back, then up).
//
// Per seeded repeat one trial (knocked over again, up to four times, until it lies on the
// fitness's side): a push of 4-6 N s or the deliberate fall (alternating),
// standing or walking forward for 0.5-1.5 s before it, a random heading. A trial scores the
// time from down to the walk's hand-back (s) when the robot then stays upright for 2 s; else
// 15 - 5 x progress if it got up and fell again, 20 - 5 x progress if it never got up
// (progress: the highest COM over the walk's with the torso pointing up while the get-up plays,
// 0..1); 10 if it did not fall, or fell onto another side than the fitness's.
// Parameters are key paths into the motion files of params_dir/motion/, the file's stem first:
// getup_front.servo_gain_per_s, getup_front.frames.1.duration_s,
// getup_front.frames.2.joints_deg.LHipPitch (degrees, as in the file; a frame with mirror: true
// moves the right twin too).

#include <filesystem>
#include <map>
#include <span>
#include <string>

#include "strider/learn/fitness.hpp"
#include "strider/robot/robot_model.hpp"

namespace strider::learn {

struct GetUpFitnessSetup {
  std::filesystem::path params_dir{};  // motion/*.yaml, walk.yaml (or the type's), walk_machine.yaml
  robot::RobotModel robot{};
};

bool is_get_up_fitness(const std::string& name);
void register_get_up_fitnesses(const GetUpFitnessSetup& setup);

// The motion files (stem -> YAML text) with the candidate's values put at their key paths;
// throws std::invalid_argument for a name that is no number key of a motion file.
std::map<std::string, std::string> overlay_motion_parameters(const std::filesystem::path& params_dir,
                                                             std::span<const std::string> names,
                                                             std::span<const double> values);

}  // namespace strider::learn
