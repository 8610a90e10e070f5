# A second round of the open-loop walk's tuning (walk.lqg.enabled: false), from the default walk,
# with the command course's straight speed weighted as much as the stability course's path speed
# (docs/walk_tracking.md, "A second round on the courses: the speed walk"). This run made
# params/walk_ga_speed.yaml (the default) from the open-loop walk, the default of its time; the
# starts below are that walk's. Base file: a walk file with the LQG off (params/walk.yaml).
#   strider-optimize --config params/optimize/walk_open_loop_speed.yaml --out runs/optimize/open-loop-speed
optimize:
  method: ga
  fitness: command-course
  seed: 13
  generations: 40               # 30 + 39 x 28 = 1122 candidates
  repeats: 3
  threads: 2
  course:                       # f = -speed v + turn |e_turn| + lateral |e_lat| + emergency n - stability v_s (+ 100 if fallen)
    speed: 2.0                  # per m/s of forward speed in the command course's full-speed segments
    turn: 1.0                   # per rad/s of turn-rate error
    lateral: 1.0                # per m/s of sideways-speed error
    emergency: 1.0              # per Emergency (both courses)
    laps: 1                     # the 21 s command course once
    stability_s: 60             # then 60 s of the stability course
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
    initial_spread: 0.15
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:                   # start: the default walk (params/walk.yaml)
    walk.single_support_s:                   {min: 0.085,  max: 0.14,  start: 0.11094043366770388}
    walk.double_support_s:                   {min: 0.0,    max: 0.04,  start: 0.00906206093897978}
    walk.command.step_length_m:              {min: 0.06,   max: 0.14,  start: 0.10708378343685473}
    walk.swing.height_m:                     {min: 0.015,  max: 0.05,  start: 0.03505363445991933}
    walk.torso.inclination_deg:              {min: -3,     max: 8,     start: -0.13387118042684476}
    walk.torso.amplitude_deg:                {min: -3,     max: 3,     start: -0.9805939424699928}
    walk.torso.sway_amplitude_deg:           {min: -3,     max: 3,     start: 0.0}
    walk.com.amplitude_m:                    {min: -0.004, max: 0.004, start: -0.002602020966230363}
    walk.com.height_m:                       {min: 0.225,  max: 0.27,  start: 0.25017397764874066}
    walk.footstep.nominal_foot_distance_m:   {min: 0.08,   max: 0.12,  start: 0.10127119278336165}
    walk.footstep.turn_shortening_angle_deg: {min: 20,     max: 90,    start: 48.582876612115385}
    walk.arms.amplitude_deg:                 {min: -20,    max: 20,    start: 6.569205096690677}
