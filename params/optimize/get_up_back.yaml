# Tuning the back get-up (learn/get_up_fitness.hpp): per repeat one fall onto the back (a push
# or the deliberate fall, standing or walking), scored by the time to stand; the servo gain and
# the frames' durations, arms, hip yaw-pitch, hip pitch, knees and ankles. Its start values are
# the shipped params/motion/getup_back.yaml.
#   strider-optimize --config params/optimize/get_up_back.yaml --out runs/optimize/get-up-back
optimize:
  method: ga
  fitness: get-up-back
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
    getup_back.servo_gain_per_s:                       {min: 10, max: 50, start: 14.2}
    getup_back.frames.1.duration_s:                    {min: 0.1, max: 0.8, start: 0.59}
    getup_back.frames.1.joints_deg.LShoulderPitch:     {min: -120, max: 90, start: -70.3}
    getup_back.frames.1.joints_deg.LHipYawPitch:       {min: -90, max: 0, start: -1.7}
    getup_back.frames.1.joints_deg.LHipPitch:          {min: -20, max: 100, start: 51.7}
    getup_back.frames.1.joints_deg.LKnee:              {min: -130, max: 0, start: -25.7}
    getup_back.frames.1.joints_deg.LAnklePitch:        {min: -45, max: 75, start: -41.6}
    getup_back.frames.2.duration_s:                    {min: 0.1, max: 0.8, start: 0.5}
    getup_back.frames.2.joints_deg.LShoulderPitch:     {min: -120, max: 90, start: -90.7}
    getup_back.frames.2.joints_deg.LHipYawPitch:       {min: -90, max: 0, start: -54.5}
    getup_back.frames.2.joints_deg.LHipPitch:          {min: -20, max: 100, start: 80.1}
    getup_back.frames.2.joints_deg.LKnee:              {min: -130, max: 0, start: -13.8}
    getup_back.frames.2.joints_deg.LAnklePitch:        {min: -45, max: 75, start: -20.8}
    getup_back.frames.3.duration_s:                    {min: 0.1, max: 0.8, start: 0.39}
    getup_back.frames.3.joints_deg.LShoulderPitch:     {min: -120, max: 90, start: 52.4}
    getup_back.frames.3.joints_deg.LHipYawPitch:       {min: -90, max: 0, start: -86.0}
    getup_back.frames.3.joints_deg.LHipPitch:          {min: -20, max: 100, start: 100.0}
    getup_back.frames.3.joints_deg.LKnee:              {min: -130, max: 0, start: -47.4}
    getup_back.frames.3.joints_deg.LAnklePitch:        {min: -45, max: 75, start: -12.1}
    getup_back.frames.4.duration_s:                    {min: 0.1, max: 0.8, start: 0.11}
    getup_back.frames.4.joints_deg.LShoulderPitch:     {min: -120, max: 90, start: 64.8}
    getup_back.frames.4.joints_deg.LHipYawPitch:       {min: -90, max: 0, start: -84.5}
    getup_back.frames.4.joints_deg.LHipPitch:          {min: -20, max: 100, start: 75.4}
    getup_back.frames.4.joints_deg.LKnee:              {min: -130, max: 0, start: -84.3}
    getup_back.frames.4.joints_deg.LAnklePitch:        {min: -45, max: 75, start: -11.7}
    getup_back.frames.5.duration_s:                    {min: 0.2, max: 1.0, start: 0.84}
