format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26906845917258959
  theta_minus: 0.57919550457447477
bezier:
  degree: 5
  coefficients:
    q31: [-0.34713462862126848, -0.17767611685508727, 0.082218824367416246, 0.061045143370237434, 0.29265910828656033, 0.55296505160614129]
    q32: [0.55296505160614129, 0.45506507913332489, 0.50302330707086451, -0.94577687449659353, -0.84184483003039479, -0.34713462862126848]
    q41: [0.1358871200959825, -0.0048748681574444785, 2.5278639519620526e-21, 1.6286855388924094e-19, 0, 0.032215687135291673]
    q42: [0.032215687135291673, 0.33537469269879056, 0.4013188792991132, 1.8, 1.3478184878937463, 0.1358871200959825]
properties:
  dtheta_plus: 1.0719059562690108
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 0.88689917496176041
  speed: 0.73289052279028855
  max_abs_torque: 27.362013992195216
  min_normal_force_mg: 0.45631277374867896
  max_friction_ratio: 0.50001752666008026
  swing_clearance_mid: 0.12800240781283917
  cost_of_transport: 0.18055471186845118
  torque_cost: 203.5413917506726
  zero_dynamics_eigenvalue: 0.35755780836111001
  impact_friction_ratio: 0.35615329981420829
  liftoff_velocity: 0.60476681497912343
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 203.542
  max_constraint_violation: 8.06404e-06
  feasible: true
  evaluations: 4216
  seconds: 0.668356
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 7.99967e-07
  constraint.eigenvalue: -0.542442
  constraint.phase_velocity: -8.52554
  constraint.torque_q31: -0.981978
  constraint.torque_q32: -0.989556
  constraint.torque_q41: -0.999032
  constraint.torque_q42: -0.966725
  constraint.normal_force: -0.257707
  constraint.friction+: 8.06404e-06
  constraint.friction-: -0.433315
  constraint.torso: -0.833104
  constraint.reach: -0.4
  constraint.clearance: 1.19652e-06
  constraint.corner_previous_front: -0.208158
  constraint.corner_current_front: -1.88435
  constraint.clearance_mid: -1.56005
  constraint.swing_descent: -2.53201
  constraint.impact_friction+: -0.806528
  constraint.impact_friction-: -0.135509
  constraint.liftoff: -0.249868
  constraint.speed_min: -1.44297
