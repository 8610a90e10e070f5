# Tuning the front get-up (learn/get_up_fitness.hpp): per repeat one fall onto the front (a push
# or the deliberate fall, standing or walking), scored by the time to stand; the servo gain and
# the frames' durations, arms, hip yaw-pitch, hip pitch, knees and ankles. Its start values are
# the shipped params/motion/getup_front.yaml.
#   strider-optimize --config params/optimize/get_up_front.yaml --out runs/optimize/get-up-front
optimize:
  method: ga
  fitness: get-up-front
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
    initial_spread: 0.1
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    getup_front.servo_gain_per_s:                      {min: 10, max: 50, start: 13.2}
    getup_front.frames.1.duration_s:                   {min: 0.1, max: 0.8, start: 0.37}
    getup_front.frames.1.joints_deg.LShoulderPitch:    {min: -120, max: 90, start: 4.4}
    getup_front.frames.1.joints_deg.LHipYawPitch:      {min: -90, max: 0, start: -7.5}
    getup_front.frames.1.joints_deg.LHipPitch:         {min: -20, max: 100, start: 36.6}
    getup_front.frames.1.joints_deg.LKnee:             {min: -130, max: 0, start: -41.1}
    getup_front.frames.1.joints_deg.LAnklePitch:       {min: -45, max: 75, start: -31.7}
    getup_front.frames.2.duration_s:                   {min: 0.1, max: 0.8, start: 0.19}
    getup_front.frames.2.joints_deg.LShoulderPitch:    {min: -120, max: 90, start: 70.2}
    getup_front.frames.2.joints_deg.LHipYawPitch:      {min: -90, max: 0, start: -83.3}
    getup_front.frames.2.joints_deg.LHipPitch:         {min: -20, max: 100, start: 84.5}
    getup_front.frames.2.joints_deg.LKnee:             {min: -130, max: 0, start: -46.3}
    getup_front.frames.2.joints_deg.LAnklePitch:       {min: -45, max: 75, start: 21.7}
    getup_front.frames.3.duration_s:                   {min: 0.1, max: 0.8, start: 0.13}
    getup_front.frames.3.joints_deg.LShoulderPitch:    {min: -120, max: 90, start: -105.6}
    getup_front.frames.3.joints_deg.LHipYawPitch:      {min: -90, max: 0, start: -67.7}
    getup_front.frames.3.joints_deg.LHipPitch:         {min: -20, max: 100, start: 95.7}
    getup_front.frames.3.joints_deg.LKnee:             {min: -130, max: 0, start: -84.4}
    getup_front.frames.3.joints_deg.LAnklePitch:       {min: -45, max: 75, start: -2.8}
    getup_front.frames.4.duration_s:                   {min: 0.2, max: 1.0, start: 0.61}
