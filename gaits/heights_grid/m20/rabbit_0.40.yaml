format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23980536663627106
  theta_minus: 0.26745653256447771
bezier:
  degree: 5
  coefficients:
    q31: [-0.43578373630648082, -0.23296594431847362, -0.036645553661709691, 0.039059218168372219, 0.013033284741086266, 0.17302650810301076]
    q32: [0.17302650810301076, 0.21812108070810377, 0.39115012852116909, -0.81490597417349542, -0.86635259700171752, -0.43578373630648082]
    q41: [0.24236806006721376, 0.064679453928154412, 1.8949564320434981e-17, 0, 1.9027944559223635e-17, 0.039271369649728126]
    q42: [0.039271369649728126, 0.14655397976523216, 0.19634061670421876, 1.8, 1.1861564945618708, 0.24236806006721376]
properties:
  dtheta_plus: 0.90435129807333425
  step_length: 0.39999999999999997
  step_duration: 0.97186759837045067
  speed: 0.41157869721213852
  max_abs_torque: 22.460099758277025
  min_normal_force_mg: 1.052034008745379
  max_friction_ratio: 0.35903268207001171
  swing_clearance_mid: 0.087925235207062469
  cost_of_transport: 0.17168262316270158
  torque_cost: 258.79733967858641
  zero_dynamics_eigenvalue: 0.68129537928040285
  impact_friction_ratio: 0.33131446172720574
  liftoff_velocity: 0.41467142801963008
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 258.796
  max_constraint_violation: 3.29403e-06
  feasible: true
  evaluations: 717
  seconds: 0.108955
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.29403e-06
  constraint.eigenvalue: -0.218705
  constraint.phase_velocity: -1.5091
  constraint.torque_q31: -0.977579
  constraint.torque_q32: -0.980801
  constraint.torque_q41: -0.993847
  constraint.torque_q42: -0.987817
  constraint.normal_force: -0.852031
  constraint.friction+: -0.148301
  constraint.friction-: -0.426309
  constraint.torso: -0.838217
  constraint.reach: -0.4
  constraint.clearance: -3.65529e-07
  constraint.clearance_mid: -0.758505
  constraint.swing_descent: -3.29104
  constraint.impact_friction+: -0.789131
  constraint.impact_friction-: -0.160126
  constraint.liftoff: -0.315229
  constraint.speed_min: -0.371954
