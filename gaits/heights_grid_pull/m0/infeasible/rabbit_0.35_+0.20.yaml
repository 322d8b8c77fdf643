format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48408669774127377
  theta_minus: 0.054396622903818581
bezier:
  degree: 5
  coefficients:
    q31: [-1.2268304131829497, -1.8563236563944954, -0.1294942374462445, 0.32455684553621933, 0.30242793299036153, -0.27859643186081195]
    q32: [-0.27859643186081195, -1.0196646465178838, 1.4999999999989655, -1.1196308600638605, -1.4999999999999645, -1.2268304131829497]
    q41: [1.2000012, 1.4133450824857374, 0, 0, 0, 0.38049987864590901]
    q42: [0.38049987864590901, 0.81557300267117916, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 538483.32064509194
  speed: 6.499737068563369e-07
  max_abs_torque: 106.35131819901089
  min_normal_force_mg: 0.14003550765272688
  max_friction_ratio: 1.5265196047086367
  swing_clearance_mid: 0.24609464433443712
  cost_of_transport: 1.5301460065103596
  torque_cost: 6090017900.1997824
  zero_dynamics_eigenvalue: 0.44729895213380744
  impact_friction_ratio: 0.19939895537327446
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.65798e+09
  max_constraint_violation: 138.058
  feasible: false
  evaluations: 479
  seconds: 0.172217
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.52193
  constraint.eigenvalue: -0.452701
  constraint.phase_velocity: 138.058
  constraint.torque_q31: -0.501123
  constraint.torque_q32: -0.795505
  constraint.torque_q41: -0.646812
  constraint.torque_q42: -0.985252
  constraint.normal_force: 0.0568066
  constraint.friction+: -0.10854
  constraint.friction-: 0.25988
  constraint.torso: -0.444859
  constraint.contact_pull: -0.143193
  constraint.reach: -0.034167
  constraint.clearance: 0.229247
  constraint.corner_current_back: -4.84866
  constraint.corner_target_near: -2.15113
  constraint.clearance_mid: -3.92189
  constraint.swing_descent: -26.6901
  constraint.touchdown_forward: -12.0382
  constraint.impact_friction+: -0.294798
  constraint.impact_friction-: -0.685896
  constraint.liftoff: -0.213906
  constraint.speed_min: 0.999998
