format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58139541712885945
  theta_minus: 0.07201246588796778
bezier:
  degree: 5
  coefficients:
    q31: [-1.3637682792448862, -2.2089029846636583, -0.79970910943238649, 0.32181858537500224, 0.20028414913638329, -0.28558416064747955]
    q32: [-0.28558416064747955, -1.0973589883673784, 1.4999988049187931, -1.4999900193314057, -1.4999999998565254, -1.3637682792448862]
    q41: [0.93216830121919558, 1.1530590446135327, 0, 0, 8.2912418274266553e-06, 0.082615830058036535]
    q42: [0.082615830058036535, 0.22593723263950738, 1.8, 1.8, 1.8, 0.93216830121919558]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999984
  step_height: 0.20000000000000001
  step_duration: 653407.88301682752
  speed: 6.8869692529927859e-07
  max_abs_torque: 173.65957993909842
  min_normal_force_mg: 0.47065906617718539
  max_friction_ratio: 1.5004693263880744
  swing_clearance_mid: 0.23204185269185953
  cost_of_transport: 1.8670829521604362
  torque_cost: 14029261782.188423
  zero_dynamics_eigenvalue: 0.48675859619498235
  impact_friction_ratio: 0.1419955911462705
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.218e+10
  max_constraint_violation: 318.434
  feasible: false
  evaluations: 1062
  seconds: 0.219949
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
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
  constraint.periodicity: -1.23787
  constraint.eigenvalue: -0.413241
  constraint.phase_velocity: 318.434
  constraint.torque_q31: 0.323841
  constraint.torque_q32: -0.345914
  constraint.torque_q41: -0.593274
  constraint.torque_q42: -0.974176
  constraint.normal_force: -0.284453
  constraint.friction+: -0.592958
  constraint.friction-: 0.509754
  constraint.torso: 0.100428
  constraint.contact_pull: -0.484453
  constraint.reach: -0.4
  constraint.clearance: 0.257234
  constraint.corner_current_back: -4.52145
  constraint.corner_target_near: -1.27119
  constraint.clearance_mid: -3.64084
  constraint.swing_descent: -17.9915
  constraint.touchdown_forward: 1.83556
  constraint.impact_friction+: -0.63562
  constraint.impact_friction-: -0.354449
  constraint.liftoff: -0.160834
  constraint.speed_min: 0.999997
