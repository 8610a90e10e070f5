# Tuning the kick (learn/get_up_fitness.hpp, fitness kick): per repeat one kick with a foot, a
# ball placement (0.13-0.19 m ahead of the foot's centre, +-0.02 m across), a heading and, every
# other kick, a walk of 1-2 s before it drawn from the seed, scored by the ball's forward travel,
# its direction, a fall and the kick's duration. The servo gain, the frames' durations, the weight
# shift and the kicking leg's swing. Its start values are the shipped params/motion/kick.yaml's
# (the last of the runs in docs/soccer.md).
#   strider-optimize --config params/optimize/kick.yaml --out runs/optimize/kick
optimize:
  method: ga
  fitness: kick
  seed: 1
  generations: 25
  repeats: 10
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
    initial_spread: 0.05
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    kick.servo_gain_per_s:                    {min: 15, max: 80, start: 40.322}
    kick.frames.1.duration_s:                 {min: 0.2, max: 1.0, start: 0.747}
    kick.frames.1.joints_deg.LHipRoll:        {min: 0, max: 25, start: 4.599}
    kick.frames.1.joints_deg.RHipRoll:        {min: 0, max: 25, start: 10.977}
    kick.frames.1.joints_deg.LAnkleRoll:      {min: -25, max: 0, start: -13.122}
    kick.frames.1.joints_deg.RAnkleRoll:      {min: -25, max: 0, start: -16.903}
    kick.frames.1.joints_deg.LHipPitch:       {min: -10, max: 40, start: 14.667}
    kick.frames.1.joints_deg.LKnee:           {min: -90, max: 0, start: -9.129}
    kick.frames.1.joints_deg.LAnklePitch:     {min: -10, max: 60, start: 10.087}
    kick.frames.1.joints_deg.RHipPitch:       {min: -10, max: 40, start: 6.514}
    kick.frames.1.joints_deg.RKnee:           {min: -90, max: 0, start: -11.177}
    kick.frames.1.joints_deg.RAnklePitch:     {min: -10, max: 60, start: 16.323}
    kick.frames.2.duration_s:                 {min: 0.1, max: 0.8, start: 0.192}
    kick.frames.2.joints_deg.LHipRoll:        {min: 0, max: 30, start: 9.934}
    kick.frames.2.joints_deg.LHipPitch:       {min: -25, max: 40, start: -4.142}
    kick.frames.2.joints_deg.LKnee:           {min: -130, max: -20, start: -92.404}
    kick.frames.2.joints_deg.LAnklePitch:     {min: -20, max: 70, start: 39.136}
    kick.frames.3.duration_s:                 {min: 0.04, max: 0.4, start: 0.146}
    kick.frames.3.joints_deg.LHipPitch:       {min: 0, max: 90, start: 68.477}
    kick.frames.3.joints_deg.LKnee:           {min: -100, max: 0, start: -38.032}
    kick.frames.3.joints_deg.LAnklePitch:     {min: -40, max: 60, start: 23.378}
    kick.frames.3.joints_deg.RHipPitch:       {min: -10, max: 40, start: -8.053}
    kick.frames.3.joints_deg.RAnklePitch:     {min: -10, max: 60, start: 11.048}
    kick.frames.4.duration_s:                 {min: 0.1, max: 0.8, start: 0.135}
    kick.frames.4.joints_deg.LHipPitch:       {min: -10, max: 60, start: 22.266}
    kick.frames.4.joints_deg.LKnee:           {min: -110, max: -10, start: -79.564}
    kick.frames.4.joints_deg.LAnklePitch:     {min: -10, max: 70, start: 62.134}
    kick.frames.5.duration_s:                 {min: 0.2, max: 1.2, start: 0.361}
