format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43049117142642457
  theta_minus: 0.35079705782507459
bezier:
  degree: 5
  coefficients:
    q31: [-1.4116426491946503, -1.8948348791339502, -0.65708985231831285, 0.3094326931966298, -0.28207056033368544, -0.088119902887986323]
    q32: [-0.088119902887986323, 0.049161784347827253, 1.4999999999959597, -1.4999999999999996, -1.5, -1.4116426491946503]
    q41: [1.2, 1.3984026173968582, 0, 0, 1.2418071956260621, 0.11553096588967002]
    q42: [0.11553096588967002, -0.9755639548383056, 1.8, 1.8, 1.7999999999967398, 1.2]
properties:
  dtheta_plus: 0.83560012317282106
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 391947.22598043014
  speed: 1.4032501406897605e-06
  max_abs_torque: 150.07900034583085
  min_normal_force_mg: 0.32610148111259191
  max_friction_ratio: 0.56175287797563211
  swing_clearance_mid: 0.25329166841888218
  cost_of_transport: 0.84946436046861573
  torque_cost: 1613807629.7084091
  zero_dynamics_eigenvalue: 0.50729974420009549
  impact_friction_ratio: 0.10154765342248401
  liftoff_velocity: 0.079650143151552014
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.15 m, degree 5, started from gaits/heights_grid/m5/rabbit_0.55_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.65365e+09
  max_constraint_violation: 33.8221
  feasible: false
  evaluations: 838
  seconds: 0.161385
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: 0.0109473
  constraint.eigenvalue: -0.3927
  constraint.phase_velocity: 33.8221
  constraint.torque_q31: -0.906871
  constraint.torque_q32: -0.559763
  constraint.torque_q41: -0.0286552
  constraint.torque_q42: -0.9002
  constraint.normal_force: -0.13228
  constraint.friction+: -0.24618
  constraint.friction-: 0.0126309
  constraint.torso: 2.97442e-07
  constraint.reach: -0.4
  constraint.clearance: 0.000293592
  constraint.corner_current_back: -3.82613
  constraint.corner_target_near: -1.09589
  constraint.clearance_mid: -4.06583
  constraint.swing_descent: -13.5962
  constraint.impact_friction+: -0.396414
  constraint.impact_friction-: -0.59847
  constraint.liftoff: -0.0973039
  constraint.speed_min: 0.999995
