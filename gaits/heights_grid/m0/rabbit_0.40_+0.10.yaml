format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32363159045880696
  theta_minus: 0.22934326743614861
bezier:
  degree: 5
  coefficients:
    q31: [-1.1768923812363949, -1.8014640275829747, -0.76802286086933236, 0.57521252015711855, 0.11070784497316817, -0.32330527638351381]
    q32: [-0.32330527638351381, -1.0963442966441259, 0.12305316108099215, -1.4842007551842189, -1.5, -1.1768923812363949]
    q41: [1.0191657606651836, 1.321656650374754, 0, 0, 1.24090326772755e-19, 0.41794126674933241]
    q42: [0.41794126674933241, 1.0381879351763454, 1.8, 1.8, 1.8, 1.0191657606651836]
properties:
  dtheta_plus: 0.4496724189138912
  step_length: 0.39999999999999986
  step_height: 0.10000000000000001
  step_duration: 1.3074192795247461
  speed: 0.3059462303060132
  max_abs_torque: 80.525857817963583
  min_normal_force_mg: 0.47655757538214277
  max_friction_ratio: 0.30926873793194304
  swing_clearance_mid: 0.24376474390628514
  cost_of_transport: 0.64638942772956154
  torque_cost: 4503.4751826761694
  zero_dynamics_eigenvalue: 0.40007891376643273
  impact_friction_ratio: 0.16480197377331587
  liftoff_velocity: 0.16366141291944045
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4503.47
  max_constraint_violation: 5.30507e-06
  feasible: true
  evaluations: 3803
  seconds: 0.613137
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -5.30507e-06
  constraint.eigenvalue: -0.499921
  constraint.phase_velocity: -1.14787
  constraint.torque_q31: -0.897868
  constraint.torque_q32: -0.928476
  constraint.torque_q41: -0.711802
  constraint.torque_q42: -0.988325
  constraint.normal_force: -0.276556
  constraint.friction+: -0.169341
  constraint.friction-: -0.251987
  constraint.torso: -2.84152e-10
  constraint.reach: 4.83604e-10
  constraint.clearance: -1.54961e-09
  constraint.corner_current_back: -4.63173
  constraint.corner_target_near: -3.22775
  constraint.clearance_mid: -3.87529
  constraint.swing_descent: -22.2825
  constraint.impact_friction+: -0.330737
  constraint.impact_friction-: -0.655954
  constraint.liftoff: -0.233664
  constraint.speed_min: -0.0199065
