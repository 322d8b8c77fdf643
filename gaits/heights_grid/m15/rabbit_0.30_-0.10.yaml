format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095350675811360946
  theta_minus: 0.31163194546375672
bezier:
  degree: 5
  coefficients:
    q31: [-0.069049272802097064, 0.099029487822795734, -0.050301340235973747, 0.1864984650778955, 0.048177509304493375, -0.028382337961551277]
    q32: [-0.028382337961551277, -0.19171548760509471, -0.80724389049910539, -0.58131247221368909, -0.29670697295019571, -0.069049272802097064]
    q41: [0.10788293219559471, -0.08265404148146234, 0, 0.039377905113808946, 0.50673228755550992, 0.84051430506473834]
    q42: [0.84051430506473834, 1.2732941680531578, 1.7999999999999945, 1.7133192041117626, 0.8178393916639124, 0.10788293219559471]
properties:
  dtheta_plus: 0.63325337264084247
  step_length: 0.29999999999999988
  step_height: -0.10000000000000001
  step_duration: 0.59607976963645459
  speed: 0.50328834374460996
  max_abs_torque: 22.462975553162931
  min_normal_force_mg: 0.19985172390012573
  max_friction_ratio: 0.21718503057767646
  swing_clearance_mid: 0.20906337953576182
  cost_of_transport: 0.25148481154930002
  torque_cost: 149.26295326813459
  zero_dynamics_eigenvalue: 0.35661169485387628
  impact_friction_ratio: 0.14950293628477648
  liftoff_velocity: 0.71039979590879399
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.1 m, degree 5, started from gaits/heights_grid/m10/rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 149.262
  max_constraint_violation: 4.04796e-06
  feasible: true
  evaluations: 584
  seconds: 0.0962833
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.04796e-06
  constraint.eigenvalue: -0.543388
  constraint.phase_velocity: -4.04616
  constraint.torque_q31: -0.998975
  constraint.torque_q32: -0.994105
  constraint.torque_q41: -0.977574
  constraint.torque_q42: -0.995311
  constraint.normal_force: 2.17855e-06
  constraint.friction+: -0.0702848
  constraint.friction-: -0.129225
  constraint.torso: -0.866262
  constraint.reach: -0.4
  constraint.clearance: -5.56172e-11
  constraint.corner_previous_front: -0.258166
  constraint.corner_current_front: -2.78826
  constraint.clearance_mid: -3.18127
  constraint.swing_descent: -8.20874
  constraint.impact_friction+: -0.642364
  constraint.impact_friction-: -0.346645
  constraint.liftoff: -0.491979
  constraint.speed_min: -0.677634
