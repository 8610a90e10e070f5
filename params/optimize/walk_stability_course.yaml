# Tuning the walk on the command course and then a minute of the stability course
# (learn/walk_fitness.hpp, command-course with optimize.course.stability_s): the course's turns,
# sideways walk and changes of command, then the paper's stability course from each repeat's own
# start, with falls at 100. Its start values are the eq. (10) walk (params/walk_ga_two_mass.yaml), from
# which it made the default walk (params/walk_ga_course.yaml, 17 min on 2 threads, over the
# base file of the time: params/walk.yaml was the eq. (10) walk then); it tunes the
# timing (double support too), step, swing, torso, COM height, arm swing and the turn shortening.
#   strider-optimize --config params/optimize/walk_stability_course.yaml --out runs/optimize/stability-course
# It ran with the LQG's corrections on (walk.lqg.enabled: true); the shipped params/walk.yaml has
# them off, so to run it as it ran, give a parameter folder whose walk.yaml is
# params/walk_ga_two_mass.yaml, the base of its run (--params DIR).
optimize:
  method: ga
  fitness: command-course
  seed: 1
  generations: 25               # 30 + 24 x 28 = 702 candidates
  repeats: 3
  threads: 2
  course:                       # f = -speed v + turn |e_turn| + lateral |e_lat| + emergency n - stability v_s (+ 100 if fallen)
    speed: 1.0                  # per m/s of forward speed in the command course's full-speed segments
    turn: 1.0                   # per rad/s of turn-rate error
    lateral: 1.0                # per m/s of sideways-speed error
    emergency: 1.0              # per Emergency (both courses)
    laps: 1                     # the 21 s command course once
    stability_s: 60             # then 60 s of the stability course
    stability: 1.0              # per m/s of path speed on it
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
    initial_spread: 0.1
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    walk.single_support_s:                   {min: 0.09,   max: 0.16,  start: 0.10666196219193735}
    walk.double_support_s:                   {min: 0.0,    max: 0.04,  start: 0.0}
    walk.command.step_length_m:              {min: 0.06,   max: 0.12,  start: 0.082628807249689337}
    walk.swing.height_m:                     {min: 0.015,  max: 0.05,  start: 0.030770951815108652}
    walk.torso.inclination_deg:              {min: -3,     max: 8,     start: 0.97698868890524526}
    walk.torso.amplitude_deg:                {min: -3,     max: 3,     start: -1.0998886901537444}
    walk.com.amplitude_m:                    {min: -0.003, max: 0.003, start: 0.00054692943361857142}
    walk.com.height_m:                       {min: 0.21,   max: 0.26,  start: 0.24}
    walk.footstep.nominal_foot_distance_m:   {min: 0.08,   max: 0.12,  start: 0.1}
    walk.footstep.turn_shortening_angle_deg: {min: 20,     max: 60,    start: 32}
    walk.arms.amplitude_deg:                 {min: -20,    max: 20,    start: 0.0}
