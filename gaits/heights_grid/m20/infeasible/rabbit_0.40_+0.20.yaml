format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57792200332895194
  theta_minus: 0.013964482070836018
bezier:
  degree: 5
  coefficients:
    q31: [-1.3322178615915741, -2.3390713076912832, -0.61984175296933897, 0.060307826165673532, 0.30467423645688657, -0.36227482376663139]
    q32: [-0.36227482376663139, -1.4370940273602371, 1.4999999978876493, -1.4999996721030566, -1.4999999748082051, -1.3322178615915741]
    q41: [0.94765137407163957, 1.1075936003203988, 0, 0, 2.2774128554878259e-07, 0.19153826922133033]
    q42: [0.19153826922133033, 0.4693513869849118, 1.8, 1.8, 1.799999993531193, 0.94765137407163957]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 591886.48539978685
  speed: 6.7580525973628537e-07
  max_abs_torque: 305.87514414281122
  min_normal_force_mg: -0.27242028985351563
  max_friction_ratio: 163.95836131589584
  swing_clearance_mid: 0.23007156688947622
  cost_of_transport: 2.9562423052272462
  torque_cost: 32390454210.154804
  zero_dynamics_eigenvalue: 0.504803938039317
  impact_friction_ratio: 0.032538249712579785
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.08894e+10
  max_constraint_violation: 804.059
  feasible: false
  evaluations: 454
  seconds: 0.0947295
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.53756
  constraint.eigenvalue: -0.395196
  constraint.phase_velocity: 804.059
  constraint.torque_q31: 3.12432
  constraint.torque_q32: 0.539458
  constraint.torque_q41: -0.0351265
  constraint.torque_q42: -0.950677
  constraint.normal_force: 0.47242
  constraint.friction+: -0.437761
  constraint.friction-: 1.18696
  constraint.torso: 0.130559
  constraint.clearance: 0.263479
  constraint.corner_current_back: -4.62133
  constraint.corner_target_near: -1.97612
  constraint.clearance_mid: -3.60143
  constraint.swing_descent: -24.9017
  constraint.impact_friction+: -0.532257
  constraint.impact_friction-: -0.467214
  constraint.liftoff: -0.20954
  constraint.speed_min: 0.999997
