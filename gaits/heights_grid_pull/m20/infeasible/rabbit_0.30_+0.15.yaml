format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35172741112496464
  theta_minus: 0.09104287723940574
bezier:
  degree: 5
  coefficients:
    q31: [-1.022296341551395, -1.5536965467479027, 0.080360641687446221, 0.13718913158471396, 0.21916568103740164, -0.22644273647402535]
    q32: [-0.22644273647402535, -0.90191792357712941, 1.4858675828699233, -0.36470203256130063, -1.4999999999997415, -1.022296341551395]
    q41: [1.1767389112519986, 1.4983159228761371, 0, 0, 0, 0.47057227782600008]
    q42: [0.47057227782600008, 1.1146668852580242, 1.8, 1.8, 1.8, 1.1767389112519986]
properties:
  dtheta_plus: 0
  step_length: 0.30000000000000016
  step_height: 0.14999999999999999
  step_duration: 442770.28836436884
  speed: 6.7755223844902894e-07
  max_abs_torque: 97.110534972401865
  min_normal_force_mg: 0.42943937429093143
  max_friction_ratio: 0.25770662381451653
  swing_clearance_mid: 0.3515786252022583
  cost_of_transport: 1.2495430175261384
  torque_cost: 3731444829.3203845
  zero_dynamics_eigenvalue: 0.48377632613182253
  impact_friction_ratio: 0.33312122000457856
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.07934e+09
  max_constraint_violation: 30.0786
  feasible: false
  evaluations: 1503
  seconds: 0.318917
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.2071
  constraint.eigenvalue: -0.416224
  constraint.phase_velocity: 30.0786
  constraint.torque_q31: -0.910866
  constraint.torque_q32: -0.935355
  constraint.torque_q41: -0.150281
  constraint.torque_q42: -0.988168
  constraint.normal_force: -0.250352
  constraint.friction+: -0.182681
  constraint.friction-: -0.187502
  constraint.torso: -0.650055
  constraint.contact_pull: -0.450352
  constraint.reach: -0.0108303
  constraint.clearance: 0.14981
  constraint.corner_current_back: -4.81122
  constraint.corner_target_near: -1.59849
  constraint.clearance_mid: -6.03157
  constraint.swing_descent: -31.3481
  constraint.touchdown_forward: -20.1216
  constraint.impact_friction+: -0.158325
  constraint.impact_friction-: -0.790418
  constraint.liftoff: -0.163266
  constraint.speed_min: 0.999997
