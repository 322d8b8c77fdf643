format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15377073569252242
  theta_minus: 0.73059322017030193
bezier:
  degree: 5
  coefficients:
    q31: [-0.1104369807206909, 0.11988304805556511, 0.19165929305317322, 0.39615744829956351, 0.54543932425750175, 0.68551297112998788]
    q32: [0.68551297112998788, 0.58814923133382069, -0.06435155565782133, -0.54448344773222379, -0.47258194870994097, -0.1104369807206909]
    q41: [0.12669383739308035, -0.022730471436988059, 0, 6.6023640081939506e-16, 0.16063326101273059, 0.30352184541737154]
    q42: [0.30352184541737154, 0.68240631782731076, 1.8, 1.8, 1.355982471731602, 0.12669383739308035]
properties:
  dtheta_plus: 1.3610813011946477
  step_length: 0.65000000000000002
  step_height: -0.20000000000000001
  step_duration: 0.57846583559993747
  speed: 1.1236618655721875
  max_abs_torque: 41.637957301353211
  min_normal_force_mg: 0.19729768378205575
  max_friction_ratio: 0.41324007966762072
  swing_clearance_mid: 0.25468419361551031
  cost_of_transport: 0.19971836005117694
  torque_cost: 137.67001969576256
  zero_dynamics_eigenvalue: 0.30591669732080429
  impact_friction_ratio: 0.26787414973425994
  liftoff_velocity: 0.78680330440489532
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 137.67
  max_constraint_violation: 5.43675e-06
  feasible: true
  evaluations: 571
  seconds: 0.183501
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -4.97122e-06
  constraint.eigenvalue: -0.594083
  constraint.phase_velocity: -30.0154
  constraint.torque_q31: -0.996102
  constraint.torque_q32: -0.996704
  constraint.torque_q41: -0.997391
  constraint.torque_q42: -0.922946
  constraint.normal_force: 5.43675e-06
  constraint.friction+: -0.0278254
  constraint.friction-: -0.147815
  constraint.clearance: -2.15034e-07
  constraint.corner_previous_front: -0.0685495
  constraint.corner_current_front: -3.82355
  constraint.clearance_mid: -4.09368
  constraint.swing_descent: -4.39485
  constraint.impact_friction+: -0.741723
  constraint.impact_friction-: -0.224221
  constraint.liftoff: -0.268076
