format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42908025024712115
  theta_minus: 0.39561032001426805
bezier:
  degree: 5
  coefficients:
    q31: [-1.2251235953915767, -1.9790552017279719, -0.80897431812329379, 0.88568432158874399, 0.34515617436266094, 0.071496270380330795]
    q32: [0.071496270380330795, -0.49411546524204308, 0.74566230348299167, -1.5, -1.5, -1.2251235953915767]
    q41: [1.0030764450942726, 1.4730121694918459, 1.1040907346804065e-16, 3.2949905151666591e-17, 2.6227908143942082e-17, 0.059217854073235959]
    q42: [0.059217854073235959, 0.19130736751172434, 1.8, 1.7999999999999998, 1.7921287935894645, 1.0030764450942726]
properties:
  dtheta_plus: 0.68912382014004947
  step_length: 0.60000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.4207013470982253
  speed: 0.42232662144334332
  max_abs_torque: 105.29720013724213
  min_normal_force_mg: 0.88542308303235573
  max_friction_ratio: 0.41184970634676271
  swing_clearance_mid: 0.22045625434887758
  cost_of_transport: 0.58392939351380035
  torque_cost: 6025.6015213183009
  zero_dynamics_eigenvalue: 0.41031504033189636
  impact_friction_ratio: 0.022921698596254432
  liftoff_velocity: 0.1011207635927926
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6025.6
  max_constraint_violation: 2.79833e-06
  feasible: true
  evaluations: 648
  seconds: 0.165552
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: -2.79833e-06
  constraint.eigenvalue: -0.489685
  constraint.phase_velocity: -2.21609
  constraint.torque_q31: -0.79273
  constraint.torque_q32: -0.847657
  constraint.torque_q41: -0.50722
  constraint.torque_q42: -0.97855
  constraint.normal_force: -0.685423
  constraint.friction+: -0.13606
  constraint.friction-: -0.152266
  constraint.torso: -2.16635e-08
  constraint.contact_pull: -0.400836
  constraint.reach: -0.369555
  constraint.clearance: 2.65077e-08
  constraint.corner_current_back: -4.11003
  constraint.corner_target_near: -2.72898
  constraint.clearance_mid: -3.40913
  constraint.swing_descent: -15.6063
  constraint.touchdown_forward: 3.32765e-07
  constraint.impact_friction+: -0.476953
  constraint.impact_friction-: -0.522784
  constraint.liftoff: -0.100973
  constraint.speed_min: -0.407815
