format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46641630785283261
  theta_minus: 0.067117340202228065
bezier:
  degree: 5
  coefficients:
    q31: [-1.1972983864666427, -1.807093130767258, -0.15132400638630342, 0.041394720047249235, 0.34040437251647621, -0.20945928424536345]
    q32: [-0.20945928424536345, -0.88777256375718028, 1.4999999999987643, -0.64385523473139461, -1.5, -1.1972983864666427]
    q41: [1.2000012, 1.3954504680101962, 0, 0, 0, 0.29139029166756281]
    q42: [0.29139029166756281, 0.61934539691988211, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999981
  step_height: 0.20000000000000001
  step_duration: 533533.64805505937
  speed: 6.5600361153581951e-07
  max_abs_torque: 86.6495191818085
  min_normal_force_mg: 0.48945034812078481
  max_friction_ratio: 0.446703443901251
  swing_clearance_mid: 0.30572407887401354
  cost_of_transport: 1.3550442990801805
  torque_cost: 5122788468.2464237
  zero_dynamics_eigenvalue: 0.51822342566832658
  impact_friction_ratio: 0.24056858835724293
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.00139e+09
  max_constraint_violation: 101.798
  feasible: false
  evaluations: 470
  seconds: 0.107406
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
  constraint.periodicity: -1.80368
  constraint.eigenvalue: -0.381777
  constraint.phase_velocity: 101.798
  constraint.torque_q31: -0.823103
  constraint.torque_q32: -0.878892
  constraint.torque_q41: -0.330238
  constraint.torque_q42: -0.991057
  constraint.normal_force: -0.28945
  constraint.friction+: -0.284702
  constraint.friction-: -0.045605
  constraint.torso: -0.447603
  constraint.contact_pull: -0.48945
  constraint.reach: -0.0728135
  constraint.clearance: 0.27039
  constraint.corner_current_back: -4.794
  constraint.corner_target_near: -1.48842
  constraint.clearance_mid: -5.11448
  constraint.swing_descent: -26.7467
  constraint.touchdown_forward: -14.8822
  constraint.impact_friction+: -0.252235
  constraint.impact_friction-: -0.720026
  constraint.liftoff: -0.137788
  constraint.speed_min: 0.999998
