# The whole-cycles round (walk_whole_cycles.yaml) with 120 s of the stability course per repeat
# instead of 60 s: the fitness sees a whole episode of the stability scenario, where the 60 s
# round's faster best fell in 9 and 12 of 30.
# Starts: the default walk; base file: params/walk.yaml.
#   strider-optimize --config params/optimize/walk_long_course.yaml --out runs/optimize/long-course
# Its best (562 candidates x 3 repeats, 27 min on 2 threads) stays within 1 % of the default in every
# parameter and measures as it does: not shipped (docs/walk_tracking.md, "Around the default walk").
optimize:
  method: ga
  fitness: command-course
  seed: 23
  generations: 20               # 30 + 19 x 28 = 562 candidates
  repeats: 3
  threads: 2
  course:                       # f = -speed v + turn |e_turn| + lateral |e_lat| + emergency n - stability v_s (+ 100 if fallen)
    speed: 2.0                  # per m/s of forward speed in the command course's full-speed segments
    turn: 1.0                   # per rad/s of turn-rate error
    lateral: 1.0                # per m/s of sideways-speed error
    emergency: 1.0              # per Emergency (both courses)
    laps: 1                     # the 21 s command course once
    stability_s: 120            # then 120 s of the stability course (the scenario's episode)
    stability: 2.0              # per m/s of path speed on it
  ga:
    population: 30
    elites: 2
    tournament_size: 3
    crossover: sbx
    crossover_rate: 0.9
    sbx_eta: 15
    mutation: polynomial
    mutation_rate: 0.125
    mutation_eta: 20
    initial_spread: 0.2
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:                   # start: the speed walk (params/walk_ga_speed.yaml)
    walk.single_support_s:                   {min: 0.085,  max: 0.17,  start: 0.11094043366770391}
    walk.double_support_s:                   {min: 0.0,    max: 0.04,  start: 0.009062060938945283}
    walk.command.step_length_m:              {min: 0.08,   max: 0.18,  start: 0.12189877875672223}
    walk.swing.height_m:                     {min: 0.015,  max: 0.05,  start: 0.04172944617753563}
    walk.swing.ramp_fraction:                {min: 0.2,    max: 0.5,   start: 0.5}
    walk.torso.inclination_deg:              {min: -3,     max: 8,     start: 2.2101843975026143}
    walk.torso.amplitude_deg:                {min: -3,     max: 3,     start: -0.6063991507910117}
    walk.torso.sway_amplitude_deg:           {min: -3,     max: 3,     start: 0.24294897356964584}
    walk.com.amplitude_m:                    {min: -0.004, max: 0.004, start: -0.0035145191547457984}
    walk.com.height_m:                       {min: 0.225,  max: 0.275, start: 0.25897277294425913}
    walk.footstep.nominal_foot_distance_m:   {min: 0.08,   max: 0.12,  start: 0.09973461947745929}
    walk.footstep.turn_shortening_angle_deg: {min: 20,     max: 90,    start: 53.72403960928779}
    walk.arms.amplitude_deg:                 {min: -20,    max: 20,    start: 17.961719183170825}
