format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25334208838796529
  theta_minus: 0.13821761679087452
bezier:
  degree: 5
  coefficients:
    q31: [-0.84954363251662146, -0.86277107983867862, -0.32832598692321713, 0.075083370008470873, -0.22825410349947223, -0.26675293184112414]
    q32: [-0.26675293184112414, -0.54210411806688763, -0.40997869574618834, -1.5, -1.4999970000014995, -0.84954363251662146]
    q41: [0.6306826290424018, 0.55258024068390221, 1.3701604954785562e-17, 0, 0, 0.24822063804908676]
    q42: [0.24822063804908676, 0.66673424962807359, 1.8, 1.8, 1.8, 0.6306826290424018]
properties:
  dtheta_plus: 0.48985979975188576
  step_length: 0.3000000000000001
  step_height: 0.050000000000000003
  step_duration: 1.0000012735885282
  speed: 0.29999961792392826
  max_abs_torque: 60.377451111087943
  min_normal_force_mg: 0.7363021709514771
  max_friction_ratio: 0.32599947538867152
  swing_clearance_mid: 0.22250776987656967
  cost_of_transport: 0.60028997672288853
  torque_cost: 3566.0758881502679
  zero_dynamics_eigenvalue: 0.58935189545002375
  impact_friction_ratio: 0.037485354366137563
  liftoff_velocity: 0.32457256360235565
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3566.08
  max_constraint_violation: 5.06553e-06
  feasible: true
  evaluations: 2032
  seconds: 0.336953
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 8.50681e-07
  constraint.eigenvalue: -0.310648
  constraint.phase_velocity: -0.865266
  constraint.torque_q31: -0.839499
  constraint.torque_q32: -0.935418
  constraint.torque_q41: -0.845636
  constraint.torque_q42: -0.960151
  constraint.normal_force: -0.536303
  constraint.friction+: -0.128117
  constraint.friction-: -0.608186
  constraint.torso: -0.469978
  constraint.reach: -0.4
  constraint.clearance: 7.89003e-07
  constraint.corner_current_back: -4.13503
  constraint.corner_target_near: -1.60313
  constraint.clearance_mid: -3.45016
  constraint.swing_descent: -21.0044
  constraint.impact_friction+: -0.537108
  constraint.impact_friction-: -0.46219
  constraint.liftoff: -0.398184
  constraint.speed_min: 5.06553e-06
