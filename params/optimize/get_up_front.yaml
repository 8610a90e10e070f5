# Tuning the front get-up (learn/get_up_fitness.hpp): per repeat one fall onto the front (a push
# or the deliberate fall, standing or walking), scored by the time to stand; the servo gain and
# the frames' durations, arms, hip yaw-pitch, hip pitch, knees and ankles. Its start values are
# the front get-up shipped before the speed walk; this run (seed 2, 572 candidates, 5 min on 2
# threads) made the shipped params/motion/getup_front.yaml for the speed walk's stance
# (docs/get_up_and_world_model.md). The default walk of params/ gives the stance.
#   strider-optimize --config params/optimize/get_up_front.yaml --out runs/optimize/get-up-front
optimize:
  method: ga
  fitness: get-up-front
  seed: 2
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
    initial_spread: 0.1
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    getup_front.servo_gain_per_s:                      {min: 10, max: 50, start: 14.7}
    getup_front.frames.1.duration_s:                   {min: 0.1, max: 0.8, start: 0.45}
    getup_front.frames.1.joints_deg.LShoulderPitch:    {min: -120, max: 90, start: 25.0}
    getup_front.frames.1.joints_deg.LHipYawPitch:      {min: -90, max: 0, start: -11.0}
    getup_front.frames.1.joints_deg.LHipPitch:         {min: -20, max: 100, start: 45.9}
    getup_front.frames.1.joints_deg.LKnee:             {min: -130, max: 0, start: -40.7}
    getup_front.frames.1.joints_deg.LAnklePitch:       {min: -45, max: 75, start: -22.3}
    getup_front.frames.2.duration_s:                   {min: 0.1, max: 0.8, start: 0.18}
    getup_front.frames.2.joints_deg.LShoulderPitch:    {min: -120, max: 90, start: 65.7}
    getup_front.frames.2.joints_deg.LHipYawPitch:      {min: -90, max: 0, start: -88.8}
    getup_front.frames.2.joints_deg.LHipPitch:         {min: -20, max: 100, start: 92.9}
    getup_front.frames.2.joints_deg.LKnee:             {min: -130, max: 0, start: -19.6}
    getup_front.frames.2.joints_deg.LAnklePitch:       {min: -45, max: 75, start: 13.2}
    getup_front.frames.3.duration_s:                   {min: 0.1, max: 0.8, start: 0.16}
    getup_front.frames.3.joints_deg.LShoulderPitch:    {min: -120, max: 90, start: -105.6}
    getup_front.frames.3.joints_deg.LHipYawPitch:      {min: -90, max: 0, start: -68.5}
    getup_front.frames.3.joints_deg.LHipPitch:         {min: -20, max: 100, start: 79.0}
    getup_front.frames.3.joints_deg.LKnee:             {min: -130, max: 0, start: -76.0}
    getup_front.frames.3.joints_deg.LAnklePitch:       {min: -45, max: 75, start: -12.7}
    getup_front.frames.4.duration_s:                   {min: 0.2, max: 1.0, start: 0.47}
