format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27281568034813825
  theta_minus: 0.29966477469225095
bezier:
  degree: 5
  coefficients:
    q31: [-0.54352818212802811, -0.43662131560513917, -0.23898897639119954, 0.22890132587989287, -0.0025350133456859491, 0.14578615704717593]
    q32: [0.14578615704717593, 0.15584940965487629, 0.2458547789792222, -0.15043838063312936, -0.88609680442571359, -0.54352818212802811]
    q41: [0.2517571474909987, 0.18238574704867289, 0, 0, 0, 0.018089379221369033]
    q42: [0.018089379221369033, 0.10843585198092097, 0.19918947134468748, 0.99100454529854498, 1.1341514723228634, 0.2517571474909987]
properties:
  dtheta_plus: 0.9005465632819567
  step_length: 0.45000000000000007
  step_duration: 1.0197721251279601
  speed: 0.44127505440838999
  max_abs_torque: 38.334212793893698
  min_normal_force_mg: 0.68478848825913585
  max_friction_ratio: 0.43645468346953187
  swing_clearance_mid: 0.060308660714360918
  cost_of_transport: 0.13147186732099733
  torque_cost: 316.64849819553342
  zero_dynamics_eigenvalue: 0.64927802924818101
  impact_friction_ratio: 0.41525111495524031
  liftoff_velocity: 0.40254221510630572
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 316.647
  max_constraint_violation: 3.0303e-06
  feasible: true
  evaluations: 6232
  seconds: 1.91665
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.0303e-06
  constraint.eigenvalue: -0.250722
  constraint.phase_velocity: -2.35028
  constraint.torque_q31: -0.973546
  constraint.torque_q32: -0.934687
  constraint.torque_q41: -0.991996
  constraint.torque_q42: -0.980101
  constraint.normal_force: -0.484786
  constraint.friction+: -0.0435142
  constraint.friction-: -0.334148
  constraint.torso: -0.73172
  constraint.clearance: 1.32549e-06
  constraint.clearance_mid: -0.206173
  constraint.swing_descent: -2.45122
  constraint.impact_friction+: -0.845271
  constraint.impact_friction-: -0.078269
  constraint.liftoff: -0.302819
