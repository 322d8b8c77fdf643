format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16688388551018385
  theta_minus: 0.23990102306837807
bezier:
  degree: 5
  coefficients:
    q31: [-0.21387213200074048, -0.054477545166656621, -0.20817933224383589, 0.18711761571788751, -0.214231587568186, -0.20483778164153757]
    q32: [-0.20483778164153757, -0.22439379664306894, -1.199457027931248, -0.91585525511853549, -0.55886451147128269, -0.21387213200074048]
    q41: [0.18531729540994785, -0.016741527624106578, 0, 0.26105418137735886, 0.79600793637494782, 0.98081841184866592]
    q42: [0.98081841184866592, 1.1159545416197312, 1.8, 1.8, 0.70534246328121863, 0.18531729540994785]
properties:
  dtheta_plus: 0.57894281224054012
  step_length: 0.29999999999999988
  step_height: -0.10000000000000001
  step_duration: 0.99998750023315919
  speed: 0.30000374997692597
  max_abs_torque: 70.353829323822296
  min_normal_force_mg: 1.1047584179407737
  max_friction_ratio: 0.34281026666839881
  swing_clearance_mid: 0.19659145230970726
  cost_of_transport: 0.61693399105833802
  torque_cost: 3514.3288607341788
  zero_dynamics_eigenvalue: 0.502399623535421
  impact_friction_ratio: 0.083667538257800572
  liftoff_velocity: 0.38978535828467464
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3514.33
  max_constraint_violation: 7.56457e-06
  feasible: true
  evaluations: 2372
  seconds: 0.543293
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: 3.44046e-06
  constraint.eigenvalue: -0.3976
  constraint.phase_velocity: -0.508306
  constraint.torque_q31: -0.942758
  constraint.torque_q32: -0.932833
  constraint.torque_q41: -0.782688
  constraint.torque_q42: -0.99864
  constraint.normal_force: -0.905603
  constraint.friction+: -0.190145
  constraint.friction-: -0.589844
  constraint.torso: -0.889146
  constraint.contact_pull: 7.56457e-06
  constraint.reach: -0.4
  constraint.clearance: -4.41489e-07
  constraint.corner_previous_front: -1.72614e-07
  constraint.corner_current_front: -3.64605
  constraint.clearance_mid: -2.93183
  constraint.swing_descent: -8.21627
  constraint.touchdown_forward: 5.66924e-06
  constraint.impact_friction+: -0.581635
  constraint.impact_friction-: -0.414883
  constraint.liftoff: -0.330672
  constraint.speed_min: -9.36363e-07
