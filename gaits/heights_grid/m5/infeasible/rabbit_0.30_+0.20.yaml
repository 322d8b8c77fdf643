format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52679770183134045
  theta_minus: -0.041444423374173756
bezier:
  degree: 5
  coefficients:
    q31: [-1.1961168131990201, -1.9717178769598527, -0.53858510081886635, 0.058599647358094968, 0.16783943973110571, -0.37890206553129357]
    q32: [-0.37890206553129357, -1.3161976250137724, -1.5, -0.60915442704220835, -1.4999999999996525, -1.1961168131990201]
    q41: [1.2000012, 1.6382938502791662, 0, 6.6144559583225862e-13, 2.6739063149386995e-13, 0.53627826157888037]
    q42: [0.53627826157888037, 1.3633342110092868, 1.8, 1.8, 1.7999999999999936, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999982
  step_height: 0.20000000000000001
  step_duration: 485353.27845716465
  speed: 6.1810646660023879e-07
  max_abs_torque: 79.942140935171565
  min_normal_force_mg: -0.059297995346232681
  max_friction_ratio: 115.18158549224691
  swing_clearance_mid: 0.24219316783777567
  cost_of_transport: 1.2942394559178592
  torque_cost: 4226966293.8473663
  zero_dynamics_eigenvalue: 0.40058099598292651
  impact_friction_ratio: 0.10726367565259808
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.77371e+09
  max_constraint_violation: 241.065
  feasible: false
  evaluations: 446
  seconds: 0.0900681
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -2.15871
  constraint.eigenvalue: -0.499419
  constraint.phase_velocity: 241.065
  constraint.torque_q31: -0.722863
  constraint.torque_q32: -0.927323
  constraint.torque_q41: -0.780024
  constraint.torque_q42: -0.996512
  constraint.normal_force: 0.257628
  constraint.friction+: -0.138917
  constraint.friction-: 0.227474
  constraint.torso: -0.426726
  constraint.reach: -0.326746
  constraint.clearance: 0.229241
  constraint.corner_current_back: -5.04399
  constraint.corner_target_near: -1.44601
  constraint.clearance_mid: -3.84386
  constraint.swing_descent: -29.5778
  constraint.impact_friction+: -0.390496
  constraint.impact_friction-: -0.6038
  constraint.liftoff: -0.189948
  constraint.speed_min: 0.999998
