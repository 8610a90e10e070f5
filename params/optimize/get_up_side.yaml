# Tuning the side get-up (learn/get_up_fitness.hpp): per repeat one fall onto the left or the
# right side (a push or the deliberate fall, standing or walking), scored by the time to stand:
# the roll (getup_side.yaml) and the get-up for whatever side it leaves the robot on. Its start
# values are the shipped params/motion/getup_side.yaml.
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
    getup_side.servo_gain_per_s:                         {min: 10, max: 50, start: 18.0}
    getup_side.frames.0.duration_s:                      {min: 0.1, max: 0.8, start: 0.1}
    getup_side.frames.0.joints_deg.RShoulderPitch:       {min: -120, max: 120, start: -117.0}
    getup_side.frames.0.joints_deg.RShoulderRoll:        {min: -95, max: 0, start: -76.9}
    getup_side.frames.0.joints_deg.RHipPitch:            {min: -25, max: 100, start: -19.6}
    getup_side.frames.0.joints_deg.LShoulderPitch:       {min: -120, max: 120, start: -75.0}
    getup_side.frames.0.joints_deg.LShoulderRoll:        {min: 0, max: 95, start: 42.7}
    getup_side.frames.1.duration_s:                      {min: 0.05, max: 0.8, start: 0.25}
    getup_side.frames.1.joints_deg.LShoulderPitch:       {min: -120, max: 120, start: -104.5}
    getup_side.frames.1.joints_deg.LHipPitch:            {min: -25, max: 100, start: 42.1}
    getup_side.frames.2.duration_s:                      {min: 0.02, max: 0.8, start: 0.06}
