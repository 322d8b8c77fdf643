format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1294156993532303
  theta_minus: 0.40558278842585332
bezier:
  degree: 5
  coefficients:
    q31: [-0.10750874668287917, 0.089985987524919112, 0.07922903657154845, 0.23528099503520811, 0.17486344713037139, 0.1470734706496451]
    q32: [0.1470734706496451, 0.015451989937570743, -0.46684685029812528, -0.64344539366375952, -0.35459477144424517, -0.10750874668287917]
    q41: [0.13045117138416945, -0.059850432599335923, 4.0993007914704026e-18, 4.9464285090670248e-17, 0.38742076899713074, 0.69128371227728824]
    q42: [0.69128371227728824, 1.1066235050037421, 1.8, 1.8, 0.90509143884248788, 0.13045117138416945]
properties:
  dtheta_plus: 0.8713147068905257
  step_length: 0.40000000000000008
  step_height: -0.10000000000000001
  step_duration: 0.60146648312210038
  speed: 0.66504121380741721
  max_abs_torque: 9.9397956889765204
  min_normal_force_mg: 0.19215660272075888
  max_friction_ratio: 0.32137679379963646
  swing_clearance_mid: 0.22226809392039112
  cost_of_transport: 0.15556470518444523
  torque_cost: 80.307033978258474
  zero_dynamics_eigenvalue: 0.35502850898759836
  impact_friction_ratio: 0.22451145341366707
  liftoff_velocity: 0.74616746862059746
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 80.3065
  max_constraint_violation: 6.74396e-06
  feasible: true
  evaluations: 766
  seconds: 0.123419
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -6.74396e-06
  constraint.eigenvalue: -0.544971
  constraint.phase_velocity: -9.20247
  constraint.torque_q31: -0.998861
  constraint.torque_q32: -0.996615
  constraint.torque_q41: -0.995609
  constraint.torque_q42: -0.995719
  constraint.normal_force: 2.69842e-06
  constraint.friction+: -0.051814
  constraint.friction-: -0.146964
  constraint.torso: -0.854779
  constraint.reach: -0.4
  constraint.clearance: -1.03079e-07
  constraint.corner_previous_front: -0.254292
  constraint.corner_current_front: -3.11079
  constraint.clearance_mid: -3.44536
  constraint.swing_descent: -5.86253
  constraint.impact_friction+: -0.706914
  constraint.impact_friction-: -0.268797
  constraint.liftoff: -0.40763
  constraint.speed_min: -1.21682
