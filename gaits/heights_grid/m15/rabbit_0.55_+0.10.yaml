format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40986656494517876
  theta_minus: 0.33883157680129417
bezier:
  degree: 5
  coefficients:
    q31: [-1.2250901458489569, -1.8536205228029616, -0.75326121737455709, 0.57905400166663945, 0.19453995637067406, -0.036895276506009766]
    q32: [-0.036895276506009766, -0.53123021632886391, 1.1149408517634414, -1.5, -1.5, -1.2250901458489569]
    q41: [0.94009477187693802, 1.3178991606527188, 3.945651521877942e-22, 0, 2.6138907356675675e-22, 0.061101316683989389]
    q42: [0.061101316683989389, 0.18897461876219979, 1.7928200477041218, 1.6089754400901251, 1.8, 0.94009477187693802]
properties:
  dtheta_plus: 0.64596998620092827
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.4630956887907594
  speed: 0.37591526255850838
  max_abs_torque: 112.94678668109316
  min_normal_force_mg: 1.0774704943555642
  max_friction_ratio: 0.40114896818564572
  swing_clearance_mid: 0.23749261540279112
  cost_of_transport: 0.59827604101343768
  torque_cost: 6951.9824336740348
  zero_dynamics_eigenvalue: 0.45827334250380725
  impact_friction_ratio: 0.040429885425695783
  liftoff_velocity: 0.10140119260042732
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6951.98
  max_constraint_violation: 1.66403e-06
  feasible: true
  evaluations: 4206
  seconds: 0.673889
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: -1.66403e-06
  constraint.eigenvalue: -0.441727
  constraint.phase_velocity: -0.948699
  constraint.torque_q31: -0.745261
  constraint.torque_q32: -0.77946
  constraint.torque_q41: -0.433022
  constraint.torque_q42: -0.969014
  constraint.normal_force: -0.87747
  constraint.friction+: -0.18419
  constraint.friction-: -0.192209
  constraint.torso: 3.06422e-14
  constraint.reach: -0.4
  constraint.clearance: 3.58047e-14
  constraint.corner_current_back: -3.99451
  constraint.corner_target_near: -1.63597
  constraint.clearance_mid: -3.74985
  constraint.swing_descent: -14.9595
  constraint.impact_friction+: -0.539989
  constraint.impact_friction-: -0.459195
  constraint.liftoff: -0.111863
  constraint.speed_min: -0.253086
