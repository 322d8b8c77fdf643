format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58641747150676204
  theta_minus: 0.066549707714346193
bezier:
  degree: 5
  coefficients:
    q31: [-1.3577600269336565, -2.2525605377392148, -0.71328310457600497, 0.30361888028943962, 0.2229870533264684, -0.29293358543305587]
    q32: [-0.29293358543305587, -1.1678141876602641, 1.4999996121308297, -1.4999958167639527, -1.499999999998378, -1.3577600269336565]
    q41: [0.91824323412472497, 1.132792403863631, 0, 0, 3.5648051230486515e-09, 0.094524709565739967]
    q42: [0.094524709565739967, 0.25673344981056723, 1.8, 1.8, 1.8, 0.91824323412472497]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999984
  step_height: 0.20000000000000001
  step_duration: 652967.17922110821
  speed: 6.8916174398961721e-07
  max_abs_torque: 195.31046139537693
  min_normal_force_mg: 0.32225264913073581
  max_friction_ratio: 2.2668613269940803
  swing_clearance_mid: 0.22499310067922151
  cost_of_transport: 1.9954612979501729
  torque_cost: 16244926773.811653
  zero_dynamics_eigenvalue: 0.48696840686838877
  impact_friction_ratio: 0.13652544157454141
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.43973e+10
  max_constraint_violation: 350.627
  feasible: false
  evaluations: 822
  seconds: 0.183775
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.25261
  constraint.eigenvalue: -0.413032
  constraint.phase_velocity: 350.627
  constraint.torque_q31: 0.63378
  constraint.torque_q32: -0.238827
  constraint.torque_q41: -0.524416
  constraint.torque_q42: -0.9722
  constraint.normal_force: -0.139898
  constraint.friction+: -0.589138
  constraint.friction-: 0.63057
  constraint.torso: 0.10723
  constraint.reach: -0.4
  constraint.clearance: 0.255068
  constraint.corner_current_back: -4.51836
  constraint.corner_target_near: -1.42688
  constraint.clearance_mid: -3.49986
  constraint.swing_descent: -18.7723
  constraint.impact_friction+: -0.630675
  constraint.impact_friction-: -0.360134
  constraint.liftoff: -0.170592
  constraint.speed_min: 0.999997
