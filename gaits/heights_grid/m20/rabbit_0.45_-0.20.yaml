format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10439815190820456
  theta_minus: 0.55282093356097595
bezier:
  degree: 5
  coefficients:
    q31: [-0.042112574604372968, 0.16345013906189509, -0.07590071555953054, 0.33909310383592228, 0.18378237819364651, 0.16103620223762599]
    q32: [0.16103620223762599, 0.0039122292848614015, -0.86877583203948061, -0.35694992250273616, -0.33400559061681206, -0.042112574604372968]
    q41: [0.11044801797489168, -0.16541449505255473, 5.9933341504027568e-17, 0.24284362326156619, 0.72435685783917292, 1.0185886352292548]
    q42: [1.0185886352292548, 1.4096988576203131, 1.8, 1.8, 1.1687589940119467, 0.11044801797489168]
properties:
  dtheta_plus: 0.72270488835235258
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 0.68544229609765139
  speed: 0.65651040585317311
  max_abs_torque: 35.694586546419281
  min_normal_force_mg: 0.19912708908288093
  max_friction_ratio: 0.27634864924181113
  swing_clearance_mid: 0.23994272770774244
  cost_of_transport: 0.34934442391066411
  torque_cost: 311.22093982084067
  zero_dynamics_eigenvalue: 0.22867265980992801
  impact_friction_ratio: 0.16089922288792796
  liftoff_velocity: 0.65655226719566162
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 311.221
  max_constraint_violation: 6.36622e-06
  feasible: true
  evaluations: 715
  seconds: 0.115852
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: -2.08553e-06
  constraint.eigenvalue: -0.671327
  constraint.phase_velocity: -6.54104
  constraint.torque_q31: -0.992016
  constraint.torque_q32: -0.989878
  constraint.torque_q41: -0.98727
  constraint.torque_q42: -0.943373
  constraint.normal_force: 6.36622e-06
  constraint.friction+: -0.100851
  constraint.friction-: -0.0495731
  constraint.torso: -0.798926
  constraint.reach: -0.4
  constraint.clearance: -1.24428e-06
  constraint.corner_previous_front: -0.0565482
  constraint.corner_current_front: -3.94952
  constraint.clearance_mid: -3.79885
  constraint.swing_descent: -6.69311
  constraint.impact_friction+: -0.652507
  constraint.impact_friction-: -0.334795
  constraint.liftoff: -0.271078
  constraint.speed_min: -1.18837
