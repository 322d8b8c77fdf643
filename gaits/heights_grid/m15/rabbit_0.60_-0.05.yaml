format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29930132004572696
  theta_minus: 0.47368924801661538
bezier:
  degree: 5
  coefficients:
    q31: [-0.46455583656906024, -0.36076557993636715, 0.025030748373344191, 0.025629039376318944, 0.15324614892262675, 0.37848883715040244]
    q32: [0.37848883715040244, 0.30072135061353245, 0.37850062033766935, -0.93520811109823443, -0.89721507647055765, -0.46455583656906024]
    q41: [0.1641204986745162, 0.085841158897457609, 0, 7.220487957575451e-18, 0, 0.02401228736027556]
    q42: [0.02401228736027556, 0.238897518698375, 0.956073460876256, 1.7999999999999998, 1.2248395380255483, 0.1641204986745162]
properties:
  dtheta_plus: 1.0092111210149497
  step_length: 0.59999999999999987
  step_height: -0.050000000000000003
  step_duration: 1.0096246307265879
  speed: 0.59428027183548704
  max_abs_torque: 24.016095784652101
  min_normal_force_mg: 0.64216007371272099
  max_friction_ratio: 0.50001012469414108
  swing_clearance_mid: 0.16147017546464859
  cost_of_transport: 0.15202859478078404
  torque_cost: 262.74241059929648
  zero_dynamics_eigenvalue: 0.45519237084687258
  impact_friction_ratio: 0.40338918000273205
  liftoff_velocity: 0.54421496485072685
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 262.742
  max_constraint_violation: 6.50367e-06
  feasible: true
  evaluations: 784
  seconds: 0.122454
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -1.33366e-07
  constraint.eigenvalue: -0.444808
  constraint.phase_velocity: -4.32334
  constraint.torque_q31: -0.974425
  constraint.torque_q32: -0.990876
  constraint.torque_q41: -0.999144
  constraint.torque_q42: -0.986396
  constraint.normal_force: -0.44216
  constraint.friction+: 6.50367e-06
  constraint.friction-: -0.389227
  constraint.torso: -0.793349
  constraint.reach: -0.4
  constraint.clearance: 1.22738e-06
  constraint.corner_previous_front: -0.708022
  constraint.corner_current_front: -2.32392
  constraint.clearance_mid: -2.2294
  constraint.swing_descent: -2.06283
  constraint.impact_friction+: -0.837793
  constraint.impact_friction-: -0.0895958
  constraint.liftoff: -0.272411
  constraint.speed_min: -0.980935
