# Tuning the front get-up (learn/get_up_fitness.hpp): per repeat one fall onto the front (a push
# or the deliberate fall, standing or walking), scored by the time to stand.
#   strider-optimize --config params/optimize/get_up_front.yaml --out runs/optimize/get-up-front
optimize:
  method: ga
  fitness: get-up-front
  seed: 1
  generations: 40
  repeats: 2
  threads: 2
  ga:
    population: 60
    elites: 2
    tournament_size: 3
    crossover: sbx
    crossover_rate: 0.9
    sbx_eta: 15
    mutation: polynomial
    mutation_rate: 0.15
    mutation_eta: 15
    initial_spread: 0.3
  cmaes:
    population: 0
    initial_sigma: 0.3
    bound_penalty: 1000
  parameters:
    getup_front.frames.1.duration_s:                 {min: 0.1, max: 0.8, start: 0.4}
    getup_front.frames.1.joints_deg.LShoulderPitch:  {min: -120, max: 60, start: 0}
    getup_front.frames.1.joints_deg.LHipPitch:       {min: -20, max: 100, start: 0}
    getup_front.frames.1.joints_deg.LKnee:           {min: -130, max: 0, start: 0}
    getup_front.frames.1.joints_deg.LAnklePitch:     {min: -45, max: 75, start: 0}
    getup_front.frames.2.duration_s:                 {min: 0.1, max: 0.8, start: 0.5}
    getup_front.frames.2.joints_deg.LShoulderPitch:  {min: -120, max: 60, start: 0}
    getup_front.frames.2.joints_deg.LHipPitch:       {min: -20, max: 100, start: 100}
    getup_front.frames.2.joints_deg.LKnee:           {min: -130, max: 0, start: -40}
    getup_front.frames.2.joints_deg.LAnklePitch:     {min: -45, max: 75, start: 74}
    getup_front.frames.3.duration_s:                 {min: 0.1, max: 0.8, start: 0.5}
    getup_front.frames.3.joints_deg.LShoulderPitch:  {min: -120, max: 60, start: -30}
    getup_front.frames.3.joints_deg.LHipPitch:       {min: -20, max: 100, start: 95}
    getup_front.frames.3.joints_deg.LKnee:           {min: -130, max: 0, start: -100}
    getup_front.frames.3.joints_deg.LAnklePitch:     {min: -45, max: 75, start: 70}
    getup_front.frames.4.duration_s:                 {min: 0.1, max: 0.8, start: 0.5}
    getup_front.frames.4.joints_deg.LShoulderPitch:  {min: -120, max: 60, start: -90}
    getup_front.frames.4.joints_deg.LHipPitch:       {min: -20, max: 100, start: 80}
    getup_front.frames.4.joints_deg.LKnee:           {min: -130, max: 0, start: -120}
    getup_front.frames.4.joints_deg.LAnklePitch:     {min: -45, max: 75, start: 45}
    getup_front.frames.5.duration_s:                 {min: 0.2, max: 1.0, start: 0.6}
