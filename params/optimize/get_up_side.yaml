# Tuning the side get-up (learn/get_up_fitness.hpp): per repeat one fall onto the left or the
# right side (a push or the deliberate fall, standing or walking), scored by the time to stand;
# the roll onto the back (the upper arm and leg) and the back get-up's frames that follow. Its
# start values are the shipped params/motion/getup_side.yaml.
#   strider-optimize --config params/optimize/get_up_side.yaml --out runs/optimize/get-up-side
optimize:
  method: ga
  fitness: get-up-side
  seed: 1
  generations: 15
  repeats: 8
  threads: 2
  ga:
    population: 40
    elites: 2
    tournament_size: 3
    crossover: sbx
    crossover_rate: 0.9
    sbx_eta: 15
    mutation: polynomial
    mutation_rate: 0.15
    mutation_eta: 15
    initial_spread: 0.2
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    getup_side.servo_gain_per_s:                         {min: 10, max: 50, start: 11.0}
    getup_side.frames.0.duration_s:                      {min: 0.1, max: 0.8, start: 0.4}
    getup_side.frames.0.joints_deg.RShoulderPitch:       {min: -120, max: 120, start: -120.0}
    getup_side.frames.0.joints_deg.RShoulderRoll:        {min: -95, max: 0, start: -60.0}
    getup_side.frames.0.joints_deg.RHipPitch:            {min: -25, max: 100, start: -20.0}
    getup_side.frames.0.joints_deg.LShoulderPitch:       {min: -120, max: 120, start: -90.0}
    getup_side.frames.1.duration_s:                      {min: 0.1, max: 0.8, start: 0.3}
    getup_side.frames.2.duration_s:                      {min: 0.1, max: 0.8, start: 0.65}
    getup_side.frames.2.joints_deg.LShoulderPitch:       {min: -120, max: 90, start: -54.7}
    getup_side.frames.2.joints_deg.LHipYawPitch:         {min: -90, max: 0, start: -1.1}
    getup_side.frames.2.joints_deg.LHipPitch:            {min: -20, max: 100, start: 74.1}
    getup_side.frames.2.joints_deg.LKnee:                {min: -130, max: 0, start: -25.4}
    getup_side.frames.2.joints_deg.LAnklePitch:          {min: -45, max: 75, start: -38.2}
    getup_side.frames.3.duration_s:                      {min: 0.1, max: 0.8, start: 0.57}
    getup_side.frames.3.joints_deg.LShoulderPitch:       {min: -120, max: 90, start: -102.1}
    getup_side.frames.3.joints_deg.LHipYawPitch:         {min: -90, max: 0, start: -60.4}
    getup_side.frames.3.joints_deg.LHipPitch:            {min: -20, max: 100, start: 66.3}
    getup_side.frames.3.joints_deg.LKnee:                {min: -130, max: 0, start: -36.6}
    getup_side.frames.3.joints_deg.LAnklePitch:          {min: -45, max: 75, start: 11.6}
    getup_side.frames.4.duration_s:                      {min: 0.1, max: 0.8, start: 0.35}
    getup_side.frames.4.joints_deg.LShoulderPitch:       {min: -120, max: 90, start: 86.4}
    getup_side.frames.4.joints_deg.LHipYawPitch:         {min: -90, max: 0, start: -78.6}
    getup_side.frames.4.joints_deg.LHipPitch:            {min: -20, max: 100, start: 96.3}
    getup_side.frames.4.joints_deg.LKnee:                {min: -130, max: 0, start: -67.0}
    getup_side.frames.4.joints_deg.LAnklePitch:          {min: -45, max: 75, start: -6.4}
    getup_side.frames.5.duration_s:                      {min: 0.1, max: 0.8, start: 0.15}
    getup_side.frames.5.joints_deg.LShoulderPitch:       {min: -120, max: 90, start: 59.1}
    getup_side.frames.5.joints_deg.LHipYawPitch:         {min: -90, max: 0, start: -74.4}
    getup_side.frames.5.joints_deg.LHipPitch:            {min: -20, max: 100, start: 68.5}
    getup_side.frames.5.joints_deg.LKnee:                {min: -130, max: 0, start: -92.7}
    getup_side.frames.5.joints_deg.LAnklePitch:          {min: -45, max: 75, start: 0.0}
    getup_side.frames.6.duration_s:                      {min: 0.2, max: 1.0, start: 0.61}
